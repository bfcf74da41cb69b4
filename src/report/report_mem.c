/* report_mem.c -- the objects a report owns until it is written (report_int.h, "owned objects").
 *
 * Apart from report.c so that the readers of the results (report_data.c) and the sections can
 * own what they make without depending on the driver that calls them: report.c uses
 * report_data.c, and report_data.c uses only this file. */
#include <stdlib.h>
#include <string.h>

#include "report_int.h"

static cu_status nomem(cu_error *err) { return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory"); }

int cu_rp_own(cu_rp *r, void *p, void (*free_fn)(void *))
{
    if (!p)
        return 0;
    if (r->nowned == r->capowned) {
        size_t nc = r->capowned ? 2 * r->capowned : 64;
        cu_rp_owned *q = realloc(r->owned, nc * sizeof *q);
        if (!q) {
            free_fn(p);
            return 0;
        }
        r->owned = q;
        r->capowned = nc;
    }
    r->owned[r->nowned++] = (cu_rp_owned){p, free_fn};
    return 1;
}

static void free_chart(void *p) { cu_chart_free(p); }
static void free_table(void *p) { cu_table_free(p); }

cu_chart *cu_rp_chart(cu_rp *r, cu_error *err)
{
    cu_chart *c = cu_chart_new();
    if (!c || !cu_rp_own(r, c, free_chart)) {
        nomem(err);
        return NULL;
    }
    return c;
}

cu_table *cu_rp_table(cu_rp *r, int ncols, cu_error *err)
{
    cu_table *t = cu_table_new(ncols);
    if (!t || !cu_rp_own(r, t, free_table)) {
        nomem(err);
        return NULL;
    }
    return t;
}

void *cu_rp_alloc(cu_rp *r, size_t bytes, cu_error *err)
{
    void *p = calloc(1, bytes ? bytes : 1);
    if (!p || !cu_rp_own(r, p, free)) {
        nomem(err);
        return NULL;
    }
    return p;
}

char *cu_rp_strdup(cu_rp *r, const char *s)
{
    char *d = strdup(s ? s : "");
    if (!d || !cu_rp_own(r, d, free))
        return NULL;
    return d;
}

const char *cu_rp_esc(cu_rp *r, const char *text)
{
    char *e = cu_markup_escape(text);
    if (!e || !cu_rp_own(r, e, free))
        return "";
    return e;
}
