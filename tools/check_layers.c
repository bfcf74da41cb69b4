/* check_layers.c -- the include rule of the library's layers (docs/design.md, "Layers").
 *
 *   check-layers [ROOT]      ROOT defaults to src; the layers are read from ROOT/LAYERS
 *
 * ROOT/LAYERS lists the layers bottom first, one a line: a folder ("model/") or a single file
 * directly in ROOT ("cushion.h", the public header).  A file may include the headers of its own
 * layer and of the layers listed before it, never one listed after it.  Headers are included by
 * name alone (the Makefile puts every layer folder on the include path), so a name must be
 * unique across ROOT.  Inside a layer the modules (foo.c with foo.h) must not include each other
 * in a cycle; a line "known-cycle a b" in LAYERS accepts the cycle of exactly those modules until
 * it is broken (and is itself an error once the cycle is gone, so the list cannot go stale).
 *
 * Every problem is printed as "path:line: ..." and the exit status is 1; a file in no layer
 * (a new file added flat in src/, or a folder LAYERS does not list) is a problem too, named so
 * that whoever merges it knows to move it into its folder.  Exit 2: LAYERS or ROOT unreadable.
 */
#include <dirent.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define MAX_LAYERS 32
#define MAX_FILES 2048
#define MAX_INCS 96
#define MAX_KNOWN 16
#define MAX_CYCLE 16
#define NAME 256
#define PATH 1024

typedef struct {
    char name[NAME]; /* "model" for a folder, "cushion.h" for a file */
    int is_dir;
} layer;

typedef struct {
    char path[PATH];  /* ROOT/model/solver.c */
    char dir[PATH];   /* ROOT/model */
    char base[NAME];  /* solver.c */
    char stem[NAME];  /* solver: the module */
    int level;        /* index into layers, -1 when in no layer */
    int module;       /* index into modules */
    int ninc;
    struct {
        char name[NAME];
        int line;
        int target;   /* index into files, -1 when not a header of ROOT */
    } inc[MAX_INCS];
} file;

typedef struct {
    int nmembers;
    char member[MAX_CYCLE][NAME];
    int seen; /* matched by a cycle found in the tree */
} known_cycle;

typedef struct {
    char root[PATH];
    layer layers[MAX_LAYERS];
    int nlayers;
    known_cycle known[MAX_KNOWN];
    int nknown;
    file files[MAX_FILES];
    int nfiles;
    int problems;
    /* modules: one per (folder, stem); Tarjan's strongly connected components over them */
    int nmodules;
    int mod_file[MAX_FILES]; /* a file of the module (for its name and level) */
    int index[MAX_FILES], low[MAX_FILES], on_stack[MAX_FILES], stack[MAX_FILES], nstack, counter;
} checker;

static void problem(checker *c, const char *path, int line, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
static void problem(checker *c, const char *path, int line, const char *fmt, ...)
{
    if (line > 0)
        printf("%s:%d: ", path, line);
    else
        printf("%s: ", path);
    va_list ap;
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    putchar('\n');
    c->problems++;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && strcmp(s + n - m, suffix) == 0;
}

static int is_source(const char *name) { return ends_with(name, ".c") || ends_with(name, ".h"); }

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\n' || s[n - 1] == '\r'))
        s[--n] = '\0';
    return s;
}

/* 0 on success; 2 when LAYERS cannot be read or says something this program does not understand. */
static int read_layers(checker *c)
{
    char path[PATH + 16];
    snprintf(path, sizeof path, "%s/LAYERS", c->root);
    FILE *fp = fopen(path, "r");
    if (!fp) {
        fprintf(stderr, "check-layers: %s: %s\n", path, strerror(errno));
        return 2;
    }
    char buf[1024];
    int line = 0, bad = 0;
    while (fgets(buf, sizeof buf, fp)) {
        line++;
        char *hash = strchr(buf, '#');
        if (hash)
            *hash = '\0';
        char *s = trim(buf);
        if (!*s)
            continue;
        if (strncmp(s, "known-cycle", 11) == 0 && (s[11] == ' ' || s[11] == '\t')) {
            if (c->nknown == MAX_KNOWN) {
                fprintf(stderr, "%s:%d: more than %d known cycles\n", path, line, MAX_KNOWN);
                bad = 1;
                continue;
            }
            known_cycle *k = &c->known[c->nknown++];
            for (char *tok = strtok(s + 11, " \t"); tok; tok = strtok(NULL, " \t"))
                if (k->nmembers < MAX_CYCLE)
                    snprintf(k->member[k->nmembers++], NAME, "%s", tok);
            if (k->nmembers < 2) {
                fprintf(stderr, "%s:%d: a known cycle names at least two modules\n", path, line);
                bad = 1;
            }
            continue;
        }
        if (strchr(s, ' ') || strchr(s, '\t') || strchr(s, '/') != strrchr(s, '/') ||
            (strchr(s, '/') && !ends_with(s, "/"))) {
            fprintf(stderr, "%s:%d: expected a folder (\"model/\"), a file of %s or \"known-cycle a b\": %s\n", path,
                    line, c->root, s);
            bad = 1;
            continue;
        }
        if (c->nlayers == MAX_LAYERS) {
            fprintf(stderr, "%s:%d: more than %d layers\n", path, line, MAX_LAYERS);
            bad = 1;
            continue;
        }
        layer *l = &c->layers[c->nlayers++];
        l->is_dir = ends_with(s, "/");
        snprintf(l->name, sizeof l->name, "%.*s", (int)strlen(s) - l->is_dir, s);
    }
    fclose(fp);
    if (!bad && c->nlayers == 0) {
        fprintf(stderr, "%s: no layers\n", path);
        bad = 1;
    }
    return bad ? 2 : 0;
}

static int level_of(const checker *c, const char *top, int in_subdir)
{
    for (int i = 0; i < c->nlayers; i++)
        if (c->layers[i].is_dir == in_subdir && strcmp(c->layers[i].name, top) == 0)
            return i;
    return -1;
}

static int add_file(checker *c, const char *dir, const char *name, int level)
{
    if (c->nfiles == MAX_FILES) {
        fprintf(stderr, "check-layers: more than %d files\n", MAX_FILES);
        return 2;
    }
    file *f = &c->files[c->nfiles++];
    memset(f, 0, sizeof *f);
    snprintf(f->dir, sizeof f->dir, "%s", dir);
    snprintf(f->base, sizeof f->base, "%s", name);
    snprintf(f->path, sizeof f->path, "%s/%s", dir, name);
    snprintf(f->stem, sizeof f->stem, "%.*s", (int)strlen(name) - 2, name);
    f->level = level;
    return 0;
}

/* The .c and .h files of dir and of every folder below it; level is that of the top folder. */
static int scan(checker *c, const char *dir, int level, int depth)
{
    DIR *d = opendir(dir);
    if (!d) {
        fprintf(stderr, "check-layers: %s: %s\n", dir, strerror(errno));
        return 2;
    }
    struct dirent *e;
    int rc = 0;
    while (!rc && (e = readdir(d))) {
        if (e->d_name[0] == '.')
            continue;
        char sub[PATH];
        snprintf(sub, sizeof sub, "%s/%s", dir, e->d_name);
        struct stat st;
        if (stat(sub, &st) != 0)
            continue;
        if (S_ISDIR(st.st_mode))
            rc = scan(c, sub, depth == 0 ? level_of(c, e->d_name, 1) : level, depth + 1);
        else if (is_source(e->d_name))
            rc = add_file(c, dir, e->d_name, depth == 0 ? level_of(c, e->d_name, 0) : level);
    }
    closedir(d);
    return rc;
}

static int by_path(const void *a, const void *b) { return strcmp(((const file *)a)->path, ((const file *)b)->path); }

/* The quoted includes of f, outside comments, with their lines. */
static int read_includes(checker *c, file *f)
{
    FILE *fp = fopen(f->path, "r");
    if (!fp) {
        fprintf(stderr, "check-layers: %s: %s\n", f->path, strerror(errno));
        return 2;
    }
    char buf[4096];
    int line = 0, in_comment = 0;
    while (fgets(buf, sizeof buf, fp)) {
        line++;
        /* blank out comments, so that an include quoted in a comment does not count */
        for (char *p = buf; *p; p++) {
            if (in_comment) {
                if (p[0] == '*' && p[1] == '/') {
                    in_comment = 0;
                    *p++ = ' ';
                }
                *p = ' ';
            } else if (p[0] == '/' && p[1] == '*') {
                in_comment = 1;
                *p++ = ' ';
                *p = ' ';
            } else if (p[0] == '/' && p[1] == '/') {
                *p = '\0';
                break;
            } else if (*p == '"' || *p == '\'') {
                /* a literal: a comment opener inside it opens nothing */
                char q = *p;
                while (p[1] && p[1] != q)
                    p += (p[1] == '\\' && p[2]) ? 2 : 1;
                if (p[1])
                    p++;
            }
        }
        char *s = trim(buf);
        if (*s != '#')
            continue;
        s = trim(s + 1);
        if (strncmp(s, "include", 7) != 0)
            continue;
        s = trim(s + 7);
        if (*s != '"')
            continue;
        char *end = strchr(s + 1, '"');
        if (!end)
            continue;
        if (f->ninc == MAX_INCS) {
            problem(c, f->path, line, "more than %d includes", MAX_INCS);
            break;
        }
        snprintf(f->inc[f->ninc].name, NAME, "%.*s", (int)(end - s - 1), s + 1);
        f->inc[f->ninc].line = line;
        f->inc[f->ninc].target = -1;
        f->ninc++;
    }
    fclose(fp);
    return 0;
}

static int find_path(const checker *c, const char *path)
{
    for (int i = 0; i < c->nfiles; i++)
        if (strcmp(c->files[i].path, path) == 0)
            return i;
    return -1;
}

/* As the compiler finds it: next to the including file, then by name in every layer folder. */
static int resolve(const checker *c, const file *f, const char *name)
{
    char path[2 * PATH];
    snprintf(path, sizeof path, "%s/%s", f->dir, name);
    int i = find_path(c, path);
    if (i >= 0 || strchr(name, '/'))
        return i;
    for (i = 0; i < c->nfiles; i++)
        if (c->files[i].level >= 0 && strcmp(c->files[i].base, name) == 0)
            return i;
    /* a header in no layer is found too: it is reported once, as a file to move */
    for (i = 0; i < c->nfiles; i++)
        if (strcmp(c->files[i].base, name) == 0)
            return i;
    return -1;
}

static const char *layer_name(const checker *c, int level) { return c->layers[level].name; }

static void check_names(checker *c)
{
    for (int l = 0; l < c->nlayers; l++) {
        int used = 0;
        for (int i = 0; i < c->nfiles && !used; i++)
            used = c->files[i].level == l;
        if (!used) {
            char path[PATH + 16];
            snprintf(path, sizeof path, "%s/LAYERS", c->root);
            problem(c, path, 0, "layer %s%s has no .c or .h file in %s", c->layers[l].name, c->layers[l].is_dir ? "/" : "",
                    c->root);
        }
    }
    for (int i = 0; i < c->nfiles; i++) {
        const file *f = &c->files[i];
        if (f->level < 0) {
            problem(c, f->path, 0, "in no layer of %s/LAYERS: move it (git mv) into the folder of its layer", c->root);
            continue;
        }
        for (int j = 0; j < i; j++)
            if (c->files[j].level >= 0 && strcmp(c->files[j].base, f->base) == 0)
                problem(c, f->path, 0, "the same name as %s: headers are included by name alone, so names are unique",
                        c->files[j].path);
    }
}

static void check_directions(checker *c)
{
    for (int i = 0; i < c->nfiles; i++) {
        file *f = &c->files[i];
        if (f->level < 0)
            continue;
        for (int k = 0; k < f->ninc; k++) {
            int t = resolve(c, f, f->inc[k].name);
            f->inc[k].target = t;
            if (t < 0) {
                problem(c, f->path, f->inc[k].line,
                        "includes \"%s\", which is no header of the layers (a system header is included with <>)",
                        f->inc[k].name);
            } else if (c->files[t].level < 0) {
                continue; /* named by check_names already */
            } else if (c->files[t].level > f->level) {
                problem(c, f->path, f->inc[k].line,
                        "upward include: \"%s\" is in layer %s, above this file's layer %s (%s/LAYERS, bottom first)",
                        f->inc[k].name, layer_name(c, c->files[t].level), layer_name(c, f->level), c->root);
            }
        }
    }
}

/* ---- cycles among the modules of a layer ---------------------------------------------------- */

static void number_modules(checker *c)
{
    for (int i = 0; i < c->nfiles; i++) {
        file *f = &c->files[i];
        f->module = -1;
        if (f->level < 0)
            continue;
        for (int m = 0; m < c->nmodules && f->module < 0; m++) {
            const file *g = &c->files[c->mod_file[m]];
            if (strcmp(g->dir, f->dir) == 0 && strcmp(g->stem, f->stem) == 0)
                f->module = m;
        }
        if (f->module < 0) {
            c->mod_file[c->nmodules] = i;
            f->module = c->nmodules++;
        }
    }
}

/* Whether module a includes a header of module b, both in one layer (the edges of the graph). */
static int edge(const checker *c, int a, int b, const file **from, int *k_out)
{
    for (int i = 0; i < c->nfiles; i++) {
        const file *f = &c->files[i];
        if (f->module != a)
            continue;
        for (int k = 0; k < f->ninc; k++) {
            int t = f->inc[k].target;
            if (t >= 0 && c->files[t].module == b && c->files[t].level == f->level) {
                if (from)
                    *from = f;
                if (k_out)
                    *k_out = k;
                return 1;
            }
        }
    }
    return 0;
}

static int cmp_str(const void *a, const void *b) { return strcmp(*(const char *const *)a, *(const char *const *)b); }

static void report_cycle(checker *c, const int *members, int n)
{
    const char *names[MAX_FILES];
    for (int i = 0; i < n; i++)
        names[i] = c->files[c->mod_file[members[i]]].stem;
    qsort(names, (size_t)n, sizeof names[0], cmp_str);
    for (int k = 0; k < c->nknown; k++) {
        known_cycle *kc = &c->known[k];
        int same = kc->nmembers == n;
        for (int i = 0; same && i < n; i++) {
            int found = 0;
            for (int j = 0; j < kc->nmembers; j++)
                found |= strcmp(kc->member[j], names[i]) == 0;
            same = found;
        }
        if (same) {
            kc->seen = 1;
            printf("note: known cycle in layer %s (%s/LAYERS):", layer_name(c, c->files[c->mod_file[members[0]]].level),
                   c->root);
            for (int i = 0; i < n; i++)
                printf(" %s", names[i]);
            putchar('\n');
            return;
        }
    }
    /* one include of every edge inside the cycle, so the reader sees where to cut it */
    char list[1024] = "";
    for (int i = 0; i < n; i++)
        snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? " " : "", names[i]);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            const file *from;
            int k;
            if (i != j && edge(c, members[i], members[j], &from, &k))
                problem(c, from->path, from->inc[k].line, "include cycle in layer %s among %s: this include of \"%s\" is one of its edges",
                        layer_name(c, from->level), list, from->inc[k].name);
        }
}

static void strongconnect(checker *c, int v)
{
    c->index[v] = c->low[v] = ++c->counter;
    c->stack[c->nstack++] = v;
    c->on_stack[v] = 1;
    for (int w = 0; w < c->nmodules; w++) {
        if (w == v || !edge(c, v, w, NULL, NULL))
            continue;
        if (!c->index[w]) {
            strongconnect(c, w);
            if (c->low[w] < c->low[v])
                c->low[v] = c->low[w];
        } else if (c->on_stack[w] && c->index[w] < c->low[v]) {
            c->low[v] = c->index[w];
        }
    }
    if (c->low[v] != c->index[v])
        return;
    int members[MAX_FILES], n = 0, w;
    do {
        w = c->stack[--c->nstack];
        c->on_stack[w] = 0;
        members[n++] = w;
    } while (w != v);
    if (n > 1)
        report_cycle(c, members, n);
}

static void check_cycles(checker *c)
{
    number_modules(c);
    for (int v = 0; v < c->nmodules; v++)
        if (!c->index[v])
            strongconnect(c, v);
    for (int k = 0; k < c->nknown; k++)
        if (!c->known[k].seen) {
            char path[PATH + 16];
            snprintf(path, sizeof path, "%s/LAYERS", c->root);
            problem(c, path, 0, "known-cycle %s %s ...: no such cycle any more, remove the line", c->known[k].member[0],
                    c->known[k].member[1]);
        }
}

int main(int argc, char **argv)
{
    if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
        fprintf(stderr, "usage: check-layers [ROOT]   (ROOT defaults to src; layers in ROOT/LAYERS)\n");
        return 2;
    }
    checker *c = calloc(1, sizeof *c);
    if (!c) {
        fprintf(stderr, "check-layers: out of memory\n");
        return 2;
    }
    snprintf(c->root, sizeof c->root, "%s", argc == 2 ? argv[1] : "src");
    size_t n = strlen(c->root);
    while (n > 1 && c->root[n - 1] == '/')
        c->root[--n] = '\0';
    int rc = read_layers(c);
    if (!rc)
        rc = scan(c, c->root, -1, 0);
    if (!rc) {
        qsort(c->files, (size_t)c->nfiles, sizeof c->files[0], by_path);
        for (int i = 0; i < c->nfiles && !rc; i++)
            rc = read_includes(c, &c->files[i]);
    }
    if (!rc) {
        check_names(c);
        check_directions(c);
        check_cycles(c);
        if (c->problems) {
            printf("check-layers: %d problem%s in %s (the layers, bottom first, are in %s/LAYERS)\n", c->problems,
                   c->problems == 1 ? "" : "s", c->root, c->root);
            rc = 1;
        } else {
            printf("check-layers: %d files in %d layers of %s; every include points down or within its layer, no "
                   "include cycle besides the %d known ones\n",
                   c->nfiles, c->nlayers, c->root, c->nknown);
        }
    }
    free(c);
    return rc;
}
