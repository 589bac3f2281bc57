/*
 * alloc_catalog.c - catalog costs: the cheapest feasible combination of
 * grades, exactly, by enumerating the combinations in order of cost.
 */
#include "alloc/alloc_state.h"

/* ---- catalog costs: exact enumeration ---- */

typedef struct {
    size_t g[3];
    double cost;
} combo;

static int cmp_combo(const void *pa, const void *pb)
{
    const combo *x = pa, *y = pb;
    if (x->cost != y->cost)
        return (x->cost > y->cost) - (x->cost < y->cost);
    for (int i = 0; i < 3; i++)
        if (x->g[i] != y->g[i])
            return (x->g[i] > y->g[i]) - (x->g[i] < y->g[i]);
    return 0;
}

#define MAX_COMBOS 1000000

arw_status arw__al_run_catalog(arw_allocator *a)
{
    const arw_axis_cost *c[3];
    size_t n = 1;
    for (int i = 0; i < 3; i++) {
        c[i] = arw_cost_axis(a->cost, i);
        n *= c[i]->grade_count;
        if (n > MAX_COMBOS)
            return fail(a, ARW_ERR_OUT_OF_RANGE, "the catalogs give more than %d combinations",
                        MAX_COMBOS);
    }
    combo *cb = malloc(n * sizeof *cb);
    if (!cb)
        return fail(a, ARW_ERR_NO_MEMORY, "out of memory for %zu grade combinations", n);
    size_t m = 0;
    for (size_t x = 0; x < c[0]->grade_count; x++)
        for (size_t y = 0; y < c[1]->grade_count; y++)
            for (size_t z = 0; z < c[2]->grade_count; z++) {
                size_t g[3] = {x, y, z};
                int ok = 1;
                for (int i = 0; i < 3 && ok; i++) {
                    double k = c[i]->grades[g[i]].arw_rad_per_sqrt_s;
                    ok = k >= c[i]->bounds_rad_per_sqrt_s[0] && k <= c[i]->bounds_rad_per_sqrt_s[1];
                    for (int j = 0; j < i && ok; j++) /* tied axes: equal ARW */
                        if (a->group[i] == a->group[j])
                            ok = c[j]->grades[g[j]].arw_rad_per_sqrt_s == k;
                }
                if (!ok)
                    continue;
                memcpy(cb[m].g, g, sizeof g);
                cb[m].cost = c[0]->grades[x].cost + c[1]->grades[y].cost + c[2]->grades[z].cost;
                m++;
            }
    if (m == 0) {
        free(cb);
        return fail(a, ARW_ERR_OUT_OF_RANGE,
                    "no combination of grades lies within the ARW bounds (with tied axes on equal ARW)");
    }
    qsort(cb, m, sizeof *cb, cmp_combo);
    /* the best gyros allowed: the smallest ARW of each axis over the allowed
     * combinations (itself one, since ties pair equal values), at its
     * cheapest.  Every statistic grows with every ARW, so when these fail
     * every combination does. */
    double best_k[3] = {INFINITY, INFINITY, INFINITY}, best_cost = NAN;
    for (size_t q = 0; q < m; q++)
        for (int i = 0; i < 3; i++)
            best_k[i] = fmin(best_k[i], c[i]->grades[cb[q].g[i]].arw_rad_per_sqrt_s);
    for (size_t q = 0; q < m && isnan(best_cost); q++) {
        int same = 1;
        for (int i = 0; i < 3; i++)
            same = same && c[i]->grades[cb[q].g[i]].arw_rad_per_sqrt_s == best_k[i];
        if (same)
            best_cost = cb[q].cost;
    }
    double excess, wex;
    arw_status st = arw__al_evaluate_all(a, best_k, 0, &excess, &wex);
    int found = 0;
    size_t tried = 0;
    a->n_alt = 0;
    for (size_t q = 0; st == ARW_OK && excess <= 0.0 && q < m && a->n_alt < ARW_ALLOC_MAX_ALTERNATIVES; q++) {
        double k[3], ex;
        for (int i = 0; i < 3; i++)
            k[i] = c[i]->grades[cb[q].g[i]].arw_rad_per_sqrt_s;
        st = arw__al_evaluate_all(a, k, 0, &ex, &wex);
        tried++;
        if (st != ARW_OK || ex > 0.0)
            continue;
        if (!found) {
            found = 1;
            memcpy(a->grade, cb[q].g, sizeof a->grade);
            memcpy(a->arw, k, sizeof a->arw);
            a->total_cost = cb[q].cost;
        } else {
            memcpy(a->alt_grade[a->n_alt], cb[q].g, sizeof cb[q].g);
            a->alt_cost[a->n_alt++] = cb[q].cost;
        }
    }
    free(cb);
    if (st != ARW_OK)
        return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
    a->feasible = found;
    if (!found) {
        memcpy(a->arw, best_k, sizeof a->arw);
        a->total_cost = best_cost;
    }
    memset(&a->opt, 0, sizeof a->opt);
    a->opt.certified = 1;
    a->opt.guarantee = found ? ARW_ALLOC_EXHAUSTIVE : ARW_ALLOC_INFEASIBLE;
    a->opt.kkt_residual = NAN;
    a->opt.duality_gap = found ? 0.0 : NAN;
    if (found)
        snprintf(a->opt.method, sizeof a->opt.method,
                 "enumeration: %zu of %zu grade combinations, in order of cost", tried, m);
    else
        snprintf(a->opt.method, sizeof a->opt.method,
                 "the best grades allowed fail a requirement");
    st = arw__al_evaluate_all(a, a->arw, 0, &excess, &wex); /* the worst values, for the arw__al_results */
    a->opt.max_violation = excess;
    if (st == ARW_OK)
        st = arw__al_results(a, a->arw, best_k);
    a->ran = st == ARW_OK;
    return st;
}
