/* datapath.c -- the search path for shipped data files (datapath.h). */
#include "datapath.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "yamlio.h"

/* Set by the Makefile from PREFIX; the default matches the Makefile's. */
#ifndef CU_DATADIR
#define CU_DATADIR "/usr/local/share/cushion"
#endif

#define ROOT_MAX 12   /* directories of steps 2-4; $CUSHION_DATA beyond 8 entries is ignored */
#define ROOT_LEN 1024

typedef struct {
    char dir[ROOT_MAX][ROOT_LEN];
    int n;
} roots;

const char *cu_datapath_share_dir(void) { return CU_DATADIR; }

static int is_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static void add_root(roots *r, const char *dir, size_t len)
{
    if (r->n >= ROOT_MAX || len == 0 || len >= ROOT_LEN)
        return;
    memcpy(r->dir[r->n], dir, len);
    r->dir[r->n][len] = '\0';
    r->n++;
}

static void add_rootf(roots *r, const char *a, const char *b)
{
    char buf[ROOT_LEN];
    int k = snprintf(buf, sizeof buf, "%s%s", a, b);
    if (k > 0 && (size_t)k < sizeof buf)
        add_root(r, buf, (size_t)k);
}

static void collect_roots(roots *r)
{
    r->n = 0;
    const char *env = getenv(CU_DATA_ENV);
    for (const char *p = env; p && *p && r->n < ROOT_MAX - 4;) {
        const char *colon = strchr(p, ':');
        size_t len = colon ? (size_t)(colon - p) : strlen(p);
        add_root(r, p, len);
        p = colon ? colon + 1 : p + len;
    }
    char exe[ROOT_LEN];
    ssize_t k = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (k > 0) {
        exe[k] = '\0';
        char *slash = strrchr(exe, '/');
        if (slash) {
            *slash = '\0';
            add_root(r, exe[0] ? exe : "/", exe[0] ? strlen(exe) : 1);
            add_rootf(r, exe, "/..");
            add_rootf(r, exe, "/../share/cushion");
        }
    }
    add_root(r, CU_DATADIR, strlen(CU_DATADIR));
}

/* 0 when the joined path fits. */
static int join(char *out, size_t size, const char *a, const char *b, const char *c)
{
    int n = c ? snprintf(out, size, "%s/%s/%s", a, b, c) : snprintf(out, size, "%s/%s", a, b);
    return n < 0 || (size_t)n >= size ? -1 : 0;
}

static int find_in_roots(const roots *r, const char *subdir, const char *name, char *out, size_t size)
{
    char cand[2 * ROOT_LEN];
    int too_long = 0;
    for (int i = 0; i < r->n; i++) {
        if (subdir) {
            if (join(cand, sizeof cand, r->dir[i], subdir, name))
                too_long = 1;
            else if (is_file(cand))
                goto found;
        }
        if (join(cand, sizeof cand, r->dir[i], name, NULL))
            too_long = 1;
        else if (is_file(cand))
            goto found;
    }
    return too_long ? -1 : 1;
found:
    if (strlen(cand) >= size)
        return -1;
    memcpy(out, cand, strlen(cand) + 1);
    return 0;
}

int cu_datapath_find(const char *subdir, const char *name, char *out, size_t size)
{
    roots r;
    collect_roots(&r);
    return find_in_roots(&r, subdir, name, out, size);
}

int cu_datapath_resolve(const char *base_file, const char *rel, const char *subdir, char *out, size_t size)
{
    if (cu_yaml_resolve_path(base_file, rel, out, size))
        return -1;
    if (rel[0] == '/' || is_file(out))
        return 0;
    char found[2 * ROOT_LEN];
    roots r;
    collect_roots(&r);
    int st = find_in_roots(&r, subdir, rel, found, sizeof found);
    if (st != 0)
        return 1; /* out keeps the step-1 candidate */
    if (strlen(found) >= size)
        return -1;
    memcpy(out, found, strlen(found) + 1);
    return 0;
}

void cu_datapath_describe(char *out, size_t size)
{
    roots r;
    collect_roots(&r);
    size_t used = 0;
    if (size)
        out[0] = '\0';
    for (int i = 0; i < r.n && used < size; i++) {
        int k = snprintf(out + used, size - used, "%s%s", i ? ":" : "", r.dir[i]);
        if (k < 0)
            break;
        used += (size_t)k;
    }
}
