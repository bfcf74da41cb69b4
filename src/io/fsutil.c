/* fsutil.c -- atomic output files and sets, cleanup on signals, mkdir -p, SHA-256 (FIPS 180-4). */
#include "fsutil.h"

#include <dirent.h>
#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdint.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- the cleanup table ------------------------------------------------------------------
 *
 * Paths a signal handler must remove: temporaries being written (FILE), staging directories
 * (STAGE), and what was moved or created inside a staging directory (FILE, DIR).  The handler
 * reads a slot only when its state says it is complete; writers fill a slot under a mutex and
 * publish it with an atomic store, so the handler never waits for a lock. */

#define CLEAN_SLOTS 512
enum { SLOT_FREE = 0, SLOT_FILE = 1, SLOT_DIR = 2, SLOT_STAGE = 3 };

typedef struct {
    atomic_int kind;
    char path[CU_ERR_PATH + 64];
} clean_slot;

static clean_slot clean_table[CLEAN_SLOTS];
static pthread_mutex_t clean_lock = PTHREAD_MUTEX_INITIALIZER;

static void clean_add(const char *path, int kind)
{
    pthread_mutex_lock(&clean_lock);
    for (int i = 0; i < CLEAN_SLOTS; i++)
        if (atomic_load(&clean_table[i].kind) == SLOT_FREE) {
            snprintf(clean_table[i].path, sizeof clean_table[i].path, "%s", path);
            atomic_store(&clean_table[i].kind, kind);
            break;
        }
    /* a full table only means a temporary may survive a signal: named so it is harmless */
    pthread_mutex_unlock(&clean_lock);
}

/* Forget path, or (prefix = 1) everything under the directory path. */
static void clean_forget(const char *path, int prefix)
{
    size_t n = strlen(path);
    pthread_mutex_lock(&clean_lock);
    for (int i = 0; i < CLEAN_SLOTS; i++) {
        if (atomic_load(&clean_table[i].kind) == SLOT_FREE)
            continue;
        const char *q = clean_table[i].path;
        if (!strcmp(q, path) || (prefix && !strncmp(q, path, n) && q[n] == '/'))
            atomic_store(&clean_table[i].kind, SLOT_FREE);
    }
    pthread_mutex_unlock(&clean_lock);
}

/* 1 when path lies inside a registered staging directory. */
static int clean_in_stage(const char *path)
{
    int in = 0;
    pthread_mutex_lock(&clean_lock);
    for (int i = 0; i < CLEAN_SLOTS && !in; i++) {
        if (atomic_load(&clean_table[i].kind) != SLOT_STAGE)
            continue;
        size_t n = strlen(clean_table[i].path);
        in = !strncmp(path, clean_table[i].path, n) && path[n] == '/';
    }
    pthread_mutex_unlock(&clean_lock);
    return in;
}

static void on_signal(int sig)
{
    int saved = errno;
    for (int i = 0; i < CLEAN_SLOTS; i++)
        if (atomic_load(&clean_table[i].kind) == SLOT_FILE)
            unlink(clean_table[i].path);
    /* directories empty from the inside out: a few passes cover any nesting the runs make */
    for (int pass = 0; pass < 8; pass++)
        for (int i = CLEAN_SLOTS - 1; i >= 0; i--) {
            int k = atomic_load(&clean_table[i].kind);
            if ((k == SLOT_DIR || k == SLOT_STAGE) && rmdir(clean_table[i].path) == 0)
                atomic_store(&clean_table[i].kind, SLOT_FREE);
        }
    errno = saved;
    /* SA_RESETHAND restored the default action; the signal is delivered when we return */
    raise(sig);
}

void cu_cleanup_on_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
    signal(SIGXFSZ, SIG_IGN);
}

/* ---- directories and atomic files --------------------------------------------------------- */

/* mkdir -p that reports the directories it made (when made != NULL) in order. */
static cu_status mkdir_p_noting(const char *dir, cu_outset *made, cu_error *err)
{
    char buf[CU_ERR_PATH];
    if (snprintf(buf, sizeof buf, "%s", dir) >= (int)sizeof buf)
        return cu_error_set(err, CU_EIO, dir, 0, 0, NULL, "path too long");
    size_t n = strlen(buf);
    for (char *p = buf + 1; p <= buf + n; p++) {
        if (*p != '/' && *p != '\0')
            continue;
        char c = *p;
        *p = '\0';
        if (mkdir(buf, 0777) == 0) {
            if (made && made->n_created < CU_OUTSET_MAX_CREATED) {
                snprintf(made->created[made->n_created++], CU_ERR_PATH, "%s", buf);
                clean_add(buf, SLOT_DIR);
            } else if (clean_in_stage(buf)) {
                clean_add(buf, SLOT_DIR);
            }
        } else if (errno != EEXIST) {
            return cu_error_set(err, CU_EIO, buf, 0, 0, NULL, "cannot create directory: %s", strerror(errno));
        }
        *p = c;
    }
    struct stat sb;
    if (stat(dir, &sb) != 0 || !S_ISDIR(sb.st_mode))
        return cu_error_set(err, CU_EIO, dir, 0, 0, NULL, "cannot create directory: %s",
                            "a file of that name is in the way");
    return CU_OK;
}

cu_status cu_mkdir_p(const char *dir, cu_error *err)
{
    return mkdir_p_noting(dir, NULL, err);
}

cu_status cu_atomic_open(cu_atomic_file *af, const char *path, cu_error *err)
{
    memset(af, 0, sizeof *af);
    if (snprintf(af->final_path, sizeof af->final_path, "%s", path) >= (int)sizeof af->final_path)
        return cu_error_set(err, CU_EIO, path, 0, 0, NULL, "path too long");
    char dir[CU_ERR_PATH];
    snprintf(dir, sizeof dir, "%s", path);
    char *slash = strrchr(dir, '/');
    if (slash && slash != dir) {
        *slash = '\0';
        cu_status st = cu_mkdir_p(dir, err);
        if (st)
            return st;
    }
    snprintf(af->tmp_path, sizeof af->tmp_path, "%s.tmp.%ld", path, (long)getpid());
    clean_add(af->tmp_path, SLOT_FILE);
    af->fp = fopen(af->tmp_path, "wb");
    if (!af->fp) {
        int e = errno;
        clean_forget(af->tmp_path, 0);
        return cu_error_set(err, CU_EIO, path, 0, 0, NULL, "cannot write: %s", strerror(e));
    }
    return CU_OK;
}

cu_status cu_atomic_commit(cu_atomic_file *af, cu_error *err)
{
    if (!af->fp)
        return cu_error_set(err, CU_EIO, af->final_path, 0, 0, NULL, "file was not open");
    int e = ferror(af->fp) ? EIO : 0;
    errno = 0;
    if (fflush(af->fp) != 0 && !e)
        e = errno ? errno : EIO;
    if (fclose(af->fp) != 0 && !e)
        e = errno ? errno : EIO;
    af->fp = NULL;
    if (e) {
        unlink(af->tmp_path);
        clean_forget(af->tmp_path, 0);
        return cu_error_set(err, CU_EIO, af->final_path, 0, 0, NULL, "write failed: %s",
                            e == EIO ? "not all data could be written (disk full or file size limit?)" : strerror(e));
    }
    /* inside a staging directory the finished file is still the run's to remove on a signal */
    if (clean_in_stage(af->final_path))
        clean_add(af->final_path, SLOT_FILE);
    if (rename(af->tmp_path, af->final_path) != 0) {
        e = errno;
        unlink(af->tmp_path);
        clean_forget(af->tmp_path, 0);
        return cu_error_set(err, CU_EIO, af->final_path, 0, 0, NULL, "cannot rename: %s", strerror(e));
    }
    clean_forget(af->tmp_path, 0);
    return CU_OK;
}

void cu_atomic_abort(cu_atomic_file *af)
{
    if (af->fp) {
        fclose(af->fp);
        af->fp = NULL;
        unlink(af->tmp_path);
        clean_forget(af->tmp_path, 0);
    }
}

/* ---- output sets ------------------------------------------------------------------------- */

#define STAGE_PREFIX ".cushion-staging."

/* rm -r of a tree this program made (no symlinks are followed: lstat). */
static void remove_tree(const char *path)
{
    struct stat sb;
    if (lstat(path, &sb) != 0)
        return;
    if (S_ISDIR(sb.st_mode)) {
        DIR *d = opendir(path);
        if (d) {
            struct dirent *e;
            while ((e = readdir(d)) != NULL) {
                if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
                    continue;
                char sub[CU_ERR_PATH + 320];
                snprintf(sub, sizeof sub, "%s/%s", path, e->d_name);
                remove_tree(sub);
            }
            closedir(d);
        }
        rmdir(path);
    } else {
        unlink(path);
    }
}

/* The pid in "<prefix><digits>" at the end of name, or 0. */
static long trailing_pid(const char *name, const char *marker)
{
    const char *m = strstr(name, marker);
    if (!m)
        return 0;
    const char *p = m + strlen(marker);
    if (!*p)
        return 0;
    long pid = 0;
    for (; *p; p++) {
        if (*p < '0' || *p > '9' || pid > 100000000L)
            return 0;
        pid = pid * 10 + (*p - '0');
    }
    return pid;
}

/* Remove what killed runs left in dir: staging directories whose process is gone (a live pid
 * may be another run writing there right now).  Only ".cushion-staging." names: a file of the
 * user's that merely looks like a temporary is never touched. */
static void remove_stale(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        long pid = !strncmp(e->d_name, STAGE_PREFIX, strlen(STAGE_PREFIX)) ? trailing_pid(e->d_name, STAGE_PREFIX) : 0;
        if (pid <= 0 || pid == (long)getpid() || !(kill((pid_t)pid, 0) != 0 && errno == ESRCH))
            continue;
        char sub[CU_ERR_PATH + 320];
        snprintf(sub, sizeof sub, "%s/%s", dir, e->d_name);
        remove_tree(sub);
    }
    closedir(d);
}

void cu_outset_begin(cu_outset *set)
{
    memset(set, 0, sizeof *set);
}

cu_status cu_outset_add_dir(cu_outset *set, const char *dir, char *staged, size_t size, cu_error *err)
{
    if (!dir || !*dir)
        dir = ".";
    for (int i = 0; i < set->n; i++)
        if (!strcmp(set->area[i].final_dir, dir)) {
            snprintf(staged, size, "%s", set->area[i].stage);
            return CU_OK;
        }
    if (set->n >= CU_OUTSET_MAX)
        return cu_error_set(err, CU_EINTERNAL, dir, 0, 0, NULL, "more than %d output directories in one run",
                            CU_OUTSET_MAX);
    if (strlen(dir) + 48 >= size || strlen(dir) >= CU_ERR_PATH)
        return cu_error_set(err, CU_EIO, dir, 0, 0, NULL, "path too long");
    cu_status st = mkdir_p_noting(dir, set, err);
    if (st)
        return st;
    remove_stale(dir);
    char *stage = set->area[set->n].stage;
    snprintf(set->area[set->n].final_dir, CU_ERR_PATH, "%s", dir);
    snprintf(stage, CU_ERR_PATH + 48, "%s/" STAGE_PREFIX "%ld", dir, (long)getpid());
    remove_tree(stage); /* our own pid's leftover: a previous run of a reused pid */
    clean_add(stage, SLOT_STAGE);
    if (mkdir(stage, 0777) != 0) {
        int e = errno;
        clean_forget(stage, 0);
        return cu_error_set(err, CU_EIO, dir, 0, 0, NULL, "cannot write in this directory: %s", strerror(e));
    }
    set->n++;
    snprintf(staged, size, "%s", stage);
    return CU_OK;
}

cu_status cu_outset_add(cu_outset *set, const char *path, char *staged, size_t size, cu_error *err)
{
    char dir[CU_ERR_PATH];
    if (snprintf(dir, sizeof dir, "%s", path) >= (int)sizeof dir)
        return cu_error_set(err, CU_EIO, path, 0, 0, NULL, "path too long");
    char *slash = strrchr(dir, '/');
    const char *base = path;
    if (slash) {
        base = path + (slash - dir) + 1;
        if (slash == dir)
            slash[1] = '\0';
        else
            *slash = '\0';
    } else {
        snprintf(dir, sizeof dir, ".");
    }
    if (!*base)
        return cu_error_set(err, CU_EINPUT, path, 0, 0, NULL, "expected a file name, got a directory");
    char stage[CU_ERR_PATH + 48];
    cu_status st = cu_outset_add_dir(set, dir, stage, sizeof stage, err);
    if (st)
        return st;
    if (snprintf(staged, size, "%s/%s", stage, base) >= (int)size)
        return cu_error_set(err, CU_EIO, path, 0, 0, NULL, "path too long");
    return CU_OK;
}

cu_status cu_outset_write(cu_outset *set, const char *path, void (*fn)(FILE *fp, const void *user),
                          const void *user, cu_error *err)
{
    char staged[CU_ERR_PATH + 64];
    cu_status st = cu_outset_add(set, path, staged, sizeof staged, err);
    if (st)
        return st;
    cu_atomic_file af;
    if ((st = cu_atomic_open(&af, staged, err)) != CU_OK) {
        cu_outset_unstage(set, err);
        return st;
    }
    fn(af.fp, user);
    st = cu_atomic_commit(&af, err);
    if (st)
        cu_outset_unstage(set, err);
    return st;
}

/* Check (move = 0) or do (move = 1) the moves of the tree src onto dst. */
static cu_status move_tree(const char *src, const char *dst, int move, cu_error *err)
{
    DIR *d = opendir(src);
    if (!d)
        return cu_error_set(err, CU_EIO, src, 0, 0, NULL, "cannot read the staged outputs: %s", strerror(errno));
    cu_status st = CU_OK;
    struct dirent *e;
    while (st == CU_OK && (e = readdir(d)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        char s[CU_ERR_PATH + 320], t[CU_ERR_PATH + 320];
        snprintf(s, sizeof s, "%s/%s", src, e->d_name);
        snprintf(t, sizeof t, "%s/%s", dst, e->d_name);
        struct stat ss, ts;
        if (lstat(s, &ss) != 0)
            continue;
        int have = lstat(t, &ts) == 0;
        if (S_ISDIR(ss.st_mode)) {
            if (have && !S_ISDIR(ts.st_mode))
                st = cu_error_set(err, CU_EIO, t, 0, 0, NULL, "cannot write: a file is in the way of this directory");
            else if (move && !have && mkdir(t, 0777) != 0)
                st = cu_error_set(err, CU_EIO, t, 0, 0, NULL, "cannot create directory: %s", strerror(errno));
            if (!st && (have || move))
                st = move_tree(s, t, move, err);
        } else if (have && S_ISDIR(ts.st_mode)) {
            st = cu_error_set(err, CU_EIO, t, 0, 0, NULL, "cannot write: a directory of that name is in the way");
        } else if (move && rename(s, t) != 0) {
            st = cu_error_set(err, CU_EIO, t, 0, 0, NULL, "cannot rename: %s", strerror(errno));
        }
    }
    closedir(d);
    return st;
}

cu_status cu_outset_commit(cu_outset *set, cu_error *err)
{
    cu_status st = CU_OK;
    for (int i = 0; i < set->n && !st; i++)
        st = move_tree(set->area[i].stage, set->area[i].final_dir, 0, err);
    for (int i = 0; i < set->n && !st; i++)
        st = move_tree(set->area[i].stage, set->area[i].final_dir, 1, err);
    if (st) {
        cu_outset_abort(set);
        return st;
    }
    for (int i = 0; i < set->n; i++) {
        remove_tree(set->area[i].stage);
        clean_forget(set->area[i].stage, 1);
        clean_forget(set->area[i].stage, 0);
    }
    for (int i = 0; i < set->n_created; i++)
        clean_forget(set->created[i], 0);
    set->n = set->n_created = 0;
    return CU_OK;
}

static void replace_all(char *text, size_t size, const char *from, const char *to)
{
    size_t fl = strlen(from), tl = strlen(to);
    char *p = text;
    while (fl && (p = strstr(p, from)) != NULL) {
        size_t rest = strlen(p + fl);
        if ((size_t)(p - text) + tl + rest + 1 > size)
            return;
        memmove(p + tl, p + fl, rest + 1);
        memcpy(p, to, tl);
        p += tl;
    }
}

void cu_outset_unstage(const cu_outset *set, cu_error *err)
{
    if (!err)
        return;
    for (int i = 0; i < set->n; i++) {
        replace_all(err->file, sizeof err->file, set->area[i].stage, set->area[i].final_dir);
        replace_all(err->message, sizeof err->message, set->area[i].stage, set->area[i].final_dir);
    }
}

void cu_outset_abort(cu_outset *set)
{
    for (int i = 0; i < set->n; i++) {
        remove_tree(set->area[i].stage);
        clean_forget(set->area[i].stage, 1);
        clean_forget(set->area[i].stage, 0);
    }
    for (int i = set->n_created - 1; i >= 0; i--) {
        rmdir(set->created[i]); /* only when empty: someone else may have written there */
        clean_forget(set->created[i], 0);
    }
    set->n = set->n_created = 0;
}

/* ---- SHA-256 ---------------------------------------------------------------------------- */

typedef struct {
    uint32_t h[8];
    uint64_t len;
    unsigned char buf[64];
    size_t nbuf;
} sha256;

static const uint32_t K[64] = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

static uint32_t rotr(uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

static void sha_block(sha256 *s, const unsigned char *p)
{
    uint32_t w[64];
    for (int i = 0; i < 16; i++)
        w[i] = (uint32_t)p[4 * i] << 24 | (uint32_t)p[4 * i + 1] << 16 | (uint32_t)p[4 * i + 2] << 8 | p[4 * i + 3];
    for (int i = 16; i < 64; i++) {
        uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
        uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
        w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    uint32_t a = s->h[0], b = s->h[1], c = s->h[2], d = s->h[3], e = s->h[4], f = s->h[5], g = s->h[6], h = s->h[7];
    for (int i = 0; i < 64; i++) {
        uint32_t t1 = h + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + K[i] + w[i];
        uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
        h = g; g = f; f = e; e = d + t1; d = c; c = b; b = a; a = t1 + t2;
    }
    s->h[0] += a; s->h[1] += b; s->h[2] += c; s->h[3] += d;
    s->h[4] += e; s->h[5] += f; s->h[6] += g; s->h[7] += h;
}

static void sha_init(sha256 *s)
{
    static const uint32_t h0[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                   0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
    memcpy(s->h, h0, sizeof h0);
    s->len = 0;
    s->nbuf = 0;
}

static void sha_update(sha256 *s, const unsigned char *p, size_t n)
{
    s->len += n;
    while (n > 0) {
        size_t take = 64 - s->nbuf < n ? 64 - s->nbuf : n;
        memcpy(s->buf + s->nbuf, p, take);
        s->nbuf += take;
        p += take;
        n -= take;
        if (s->nbuf == 64) {
            sha_block(s, s->buf);
            s->nbuf = 0;
        }
    }
}

static void sha_final(sha256 *s, unsigned char out[32])
{
    uint64_t bits = s->len * 8;
    unsigned char pad = 0x80;
    sha_update(s, &pad, 1);
    unsigned char zero = 0;
    while (s->nbuf != 56)
        sha_update(s, &zero, 1);
    unsigned char lenb[8];
    for (int i = 0; i < 8; i++)
        lenb[i] = (unsigned char)(bits >> (56 - 8 * i));
    sha_update(s, lenb, 8);
    for (int i = 0; i < 8; i++) {
        out[4 * i] = (unsigned char)(s->h[i] >> 24);
        out[4 * i + 1] = (unsigned char)(s->h[i] >> 16);
        out[4 * i + 2] = (unsigned char)(s->h[i] >> 8);
        out[4 * i + 3] = (unsigned char)s->h[i];
    }
}

cu_status cu_sha256_file(const char *path, char hex[65], cu_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return cu_error_set(err, CU_EINPUT, path, 0, 0, NULL, "cannot read: %s", strerror(errno));
    sha256 s;
    sha_init(&s);
    unsigned char buf[8192];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0)
        sha_update(&s, buf, n);
    int bad = ferror(f);
    fclose(f);
    if (bad)
        return cu_error_set(err, CU_EINPUT, path, 0, 0, NULL, "read error");
    unsigned char d[32];
    sha_final(&s, d);
    for (int i = 0; i < 32; i++)
        snprintf(hex + 2 * i, 3, "%02x", d[i]);
    return CU_OK;
}
