/* datapath.h -- where the program finds the data files it ships: standards and templates.
 *
 * A data file named relatively in an input file (`standard: din14151-3.yaml` in a case file) is
 * looked up, in this order (README.md, "Installation"; cushion(1), FILES):
 *   1. the directory of the file that names it (the case's directory);
 *   2. every directory of $CUSHION_DATA (a ':'-separated list);
 *   3. next to the program: its own directory and the one above it (an uninstalled build, where
 *      ./cushion sits beside standards/ and templates/);
 *   4. the installed share directory: <program directory>/../share/cushion (so a relocated or
 *      DESTDIR installation finds its own data), then the compiled-in $(PREFIX)/share/cushion.
 * In each directory D of 2-4 the kind's subdirectory comes first: D/standards/NAME, then D/NAME.
 */
#ifndef CU_DATAPATH_H
#define CU_DATAPATH_H

#include <stddef.h>

/* The environment variable of step 2. */
#define CU_DATA_ENV "CUSHION_DATA"

/* The share directory compiled in at build time ($(PREFIX)/share/cushion). */
const char *cu_datapath_share_dir(void);

/* Resolve rel, named in the file base_file (NULL: named on the command line; step 1 is then the
 * working directory), of the kind whose subdirectory is subdir ("standards", "templates"; NULL:
 * none).  An absolute rel is kept as it is.  Returns 0 with the first existing candidate in out;
 * 1 when none exists, with out = the step-1 candidate (the file the user wrote, for the caller's
 * "cannot read" message); -1 when a path does not fit in size. */
int cu_datapath_resolve(const char *base_file, const char *rel, const char *subdir, char *out, size_t size);

/* Steps 2-4 only: a bundled data file by name (the template "inspector-verification.yaml").
 * 0 found (path in out), 1 not found, -1 too long. */
int cu_datapath_find(const char *subdir, const char *name, char *out, size_t size);

/* The search path of steps 2-4 as text, "DIR:DIR:...", for messages. */
void cu_datapath_describe(char *out, size_t size);

#endif
