/*
 * out/alloc_view.h - internal: what the outputs of an allocation show, in
 * output units, read from a run allocator: every requirement in the unit of
 * its limit, the grades of a catalog answer, the stated specification and
 * the certificate (arw_json_allocation, json_out.h).
 *
 * This is the allocation part of result.json: 'arwalloc report' makes it
 * again from the embedded inputs and compares it with the file's.
 */
#ifndef ARW_OUT_ALLOC_VIEW_H
#define ARW_OUT_ALLOC_VIEW_H

#include <stddef.h>

#include "arwalloc/allocate.h"
#include "arwalloc/requirements.h"
#include "out/json_out.h"

typedef struct arw__alloc_view {
    size_t n;                 /* requirement rows */
    arw_json_alloc_row *rows;
    char (*ids)[72];          /* each row's id, "#N" when it has none */
    double *stated_pred;      /* per row: the value and margin at the stated ARW */
    double *stated_margin;
    double k[3];              /* the ARW, rad/sqrt(s) */
    const char *grade[3];     /* catalog costs: each axis's grade; NULL for power laws */
    const char *alt_grade[ARW_ALLOC_MAX_ALTERNATIVES][3];
    double alt_cost[ARW_ALLOC_MAX_ALTERNATIVES];
    size_t n_alt;
    arw_alloc_optimality opt;
    arw_json_allocation al;   /* points into this struct: never copy it */
} arw__alloc_view;

/* The view of run allocator a, whose mission i has the requirements reqs[i]
 * and is named labels[i] in the rows, cost the cost model it ran with (for
 * the grade names), margin_percent the design margin of the stated
 * specification of a feasible power-law answer (each ARW times
 * 1 - margin/100, rounded down to 2 significant digits; a catalog's grades
 * are stated as they are, with margin 0).  Releases with
 * arw__alloc_view_free, on failure too.  ARW_ERR_INVALID_ARGUMENT when a's
 * grades are not cost's, ARW_ERR_NUMERICAL when the stated specification
 * cannot be evaluated, ARW_ERR_NO_MEMORY; err holds one line. */
arw_status arw__alloc_view_make(const arw_allocator *a, const char *const *labels,
                                const arw_requirements *const *reqs,
                                const arw_cost_model *cost, double margin_percent,
                                arw__alloc_view *v, char *err, size_t err_size);
void arw__alloc_view_free(arw__alloc_view *v);

#endif
