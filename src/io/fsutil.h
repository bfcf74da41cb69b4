/* fsutil.h -- files that are never seen half-written.
 *
 * An output is written to "<path>.tmp.<pid>" in the same directory and renamed over <path>
 * only on commit, so a crash or an error leaves either the old file or none.
 */
#ifndef CU_FSUTIL_H
#define CU_FSUTIL_H

#include <stdio.h>

#include "error.h"

typedef struct {
    FILE *fp;
    char tmp_path[CU_ERR_PATH + 32];
    char final_path[CU_ERR_PATH];
} cu_atomic_file;

/* Create the parent directories of path, open a temp file next to it. */
cu_status cu_atomic_open(cu_atomic_file *af, const char *path, cu_error *err);
/* Flush, close and rename the temp file onto the final path. */
cu_status cu_atomic_commit(cu_atomic_file *af, cu_error *err);
/* Close and remove the temp file; the final path is untouched. Safe to call twice. */
void cu_atomic_abort(cu_atomic_file *af);

/* ---- output sets ------------------------------------------------------------------------
 *
 * A run's outputs appear together or not at all.  Each output directory (or single file) of a
 * run is staged: the run writes into "<dir>/.cushion-staging.<pid>/" instead, with the usual
 * file names, and cu_outset_commit() moves everything staged onto the final names only after
 * every file was written.  On an error cu_outset_abort() removes the staging directories and
 * any output directory the set created, so a failed run leaves the tree as it found it.
 * Library writers need not know: they are given the staged path.
 *
 * Leftovers of a killed run (SIGKILL cannot be handled) are ".cushion-staging.<pid>/"
 * directories (the temporaries are inside them): the name never collides with an output, and
 * the next set staged in the same directory removes those whose process no longer exists.  A
 * single file written outside a set (cu_atomic_open alone) may leave "<path>.tmp.<pid>", which
 * shadows nothing and is replaced by the next write of the same path from that pid. */

#define CU_OUTSET_MAX 8
#define CU_OUTSET_MAX_CREATED 16

typedef struct {
    int n;
    struct {
        char final_dir[CU_ERR_PATH];
        char stage[CU_ERR_PATH + 48];
    } area[CU_OUTSET_MAX];
    int n_created;                                  /* output directories this set created */
    char created[CU_OUTSET_MAX_CREATED][CU_ERR_PATH];
} cu_outset;

void cu_outset_begin(cu_outset *set);
/* Stage the directory dir (created when missing): staged gets the directory to write into. */
cu_status cu_outset_add_dir(cu_outset *set, const char *dir, char *staged, size_t size, cu_error *err);
/* Stage one file: staged gets the path to write instead of path (same name, staged directory). */
cu_status cu_outset_add(cu_outset *set, const char *path, char *staged, size_t size, cu_error *err);
/* Stage path and write it with fn(fp, user) (through an atomic temporary in the staging
 * directory).  The common case of a verb writing one file of its set. */
cu_status cu_outset_write(cu_outset *set, const char *path, void (*fn)(FILE *fp, const void *user),
                          const void *user, cu_error *err);
/* Move every staged file onto its final path; CU_EIO naming the file when one cannot be moved
 * (the set is then aborted; nothing has been moved unless a rename failed after the checks). */
cu_status cu_outset_commit(cu_outset *set, cu_error *err);
/* Errors of writers name the staged paths: name the final ones (err->file and the message). */
void cu_outset_unstage(const cu_outset *set, cu_error *err);
/* Remove everything staged and the directories the set created.  Safe after a commit. */
void cu_outset_abort(cu_outset *set);

/* ---- signals ------------------------------------------------------------------------------
 *
 * The one process-wide table of the library (signals are process-wide): temporaries and
 * staging directories in flight.  cu_cleanup_on_signals() installs handlers for SIGINT,
 * SIGTERM and SIGHUP that remove them (unlink/rmdir only: async-signal-safe) and then die of
 * the same signal.  It also ignores SIGXFSZ so that a file size limit is a write error
 * (EFBIG) and not a kill.  Called once by the CLI. */
void cu_cleanup_on_signals(void);

/* mkdir -p */
cu_status cu_mkdir_p(const char *dir, cu_error *err);

/* SHA-256 of a file as 64 lowercase hex digits + NUL. */
cu_status cu_sha256_file(const char *path, char hex[65], cu_error *err);

#endif
