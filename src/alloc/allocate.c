/*
 * allocate.c - the least-cost per-axis ARW that meets every requirement:
 * power-law costs as a geometric program solved with NLopt and certified
 * here (KKT conditions and a Lagrangian dual bound), catalog costs by
 * enumeration.
 *
 * Variables: one per group of tied axes (same_for), w = ln(u / U0), u = K^2
 * in rad^2/s, U0 = the first axis's reference ARW squared.  Variances are
 * linear in u (docs/models.md), so every sigma, probability and DRMS limit
 * is a log-sum-exp constraint in w, and so is the log of the power cost:
 * a convex problem, whose KKT point is the global optimum, proved by the
 * dual bound.  CEP limits use ln(r_p(P(u))^2 / L^2) <= 0 with the exact
 * radius and its gradient (statistics.h); that set need not be convex, and
 * the certificate is then the KKT conditions alone.
 *
 * Windows: the exchange method - sample each window, solve, add every local
 * maximum above the limit (arw__requirement_peaks_grid) while one is, then
 * scale the ARW onto the limits.  At constant attitude a window is met at
 * its end: every variance grows with time there.
 */
#include "alloc/alloc_state.h"

arw_allocator *arw_allocator_create(void)
{
    return calloc(1, sizeof(arw_allocator));
}

void arw_allocator_destroy(arw_allocator *a)
{
    if (!a)
        return;
    for (size_t i = 0; i < a->n_missions; i++)
        arw__mission_eval_release(&a->missions[i]);
    free(a->missions);
    arw_cost_destroy(a->cost);
    free(a->results);
    free(a->pts);
    free(a->lambda);
    free(a->worst_v);
    free(a->worst_t);
    free(a);
}

arw_status arw_allocator_add_mission(arw_allocator *a, const arw_earth *earth, double latitude_rad,
                                     const arw_history *h, const arw_requirements *reqs)
{
    if (!a || !h || !reqs)
        return ARW_ERR_INVALID_ARGUMENT;
    char err[256];
    arw_status st = arw__mission_evals_add(&a->missions, &a->n_missions, earth, latitude_rad, h,
                                           reqs, err, sizeof err);
    if (st != ARW_OK)
        return fail(a, st, "%s", err);
    a->ran = 0;
    return ARW_OK;
}

arw_status arw_allocator_set_cost(arw_allocator *a, const arw_cost_model *cost)
{
    if (!a || !cost)
        return ARW_ERR_INVALID_ARGUMENT;
    int catalog = arw_cost_axis(cost, 0)->kind == ARW_COST_CATALOG;
    for (int i = 1; i < 3; i++)
        if ((arw_cost_axis(cost, i)->kind == ARW_COST_CATALOG) != catalog)
            return fail(a, ARW_ERR_INVALID_ARGUMENT,
                        "the cost model mixes catalog and power-law axes (allowed: one kind "
                        "for all three)");
    arw_cost_model *copy = arw_cost_copy(cost);
    if (!copy)
        return fail(a, ARW_ERR_NO_MEMORY, "out of memory copying the cost model");
    arw_cost_destroy(a->cost);
    a->cost = copy;
    a->ran = 0;
    return ARW_OK;
}

/* ---- sensitivities at the constraint points ---- */

/* The caches of every mission: the checkpointed closed pass for a varying
 * attitude, then the grid sensitivities of every window. */
static arw_status build_caches(arw_allocator *a)
{
    for (size_t i = 0; i < a->n_missions; i++) {
        arw_status st = arw__mission_eval_prepare(&a->missions[i], 1);
        if (st != ARW_OK)
            return st;
    }
    return ARW_OK;
}

static arw_status add_point(arw_allocator *a, size_t m, size_t r, double t)
{
    if (a->n_pts == a->cap_pts) {
        size_t cap = a->cap_pts ? 2 * a->cap_pts : 256;
        point *p = realloc(a->pts, cap * sizeof *p);
        if (!p)
            return ARW_ERR_NO_MEMORY;
        a->pts = p;
        a->cap_pts = cap;
    }
    a->pts_version++;
    a->pts[a->n_pts].m = m;
    a->pts[a->n_pts].r = r;
    a->pts[a->n_pts].t = t;
    a->n_pts++;
    return ARW_OK;
}


/* Fills s for points [from, n_pts). */
static arw_status fill_points(arw_allocator *a, size_t from)
{
    size_t n = a->n_pts - from;
    double *t = malloc((n ? n : 1) * sizeof *t);
    double (*s)[ARW_MOMENT_COUNT][3] = malloc((n ? n : 1) * sizeof *s);
    arw_status st = (!t || !s) ? ARW_ERR_NO_MEMORY : ARW_OK;
    for (size_t m = 0; st == ARW_OK && m < a->n_missions; m++) {
        size_t k = 0;
        for (size_t i = from; i < a->n_pts; i++)
            if (a->pts[i].m == m)
                t[k++] = a->pts[i].t;
        if (k == 0)
            continue;
        st = arw__mission_eval_sensitivity(&a->missions[m], 0, t, k, s);
        k = 0;
        for (size_t i = from; st == ARW_OK && i < a->n_pts; i++)
            if (a->pts[i].m == m) {
                memcpy(a->pts[i].s, s[k++], sizeof a->pts[i].s);
                if (!a->catalog)
                    st = arw__al_point_prepare(a, &a->pts[i]);
            }
    }
    free(t);
    free(s);
    return st;
}

/* The worst value of requirement r of mission m at ARW k, and its time:
 * listed times from the constraint points, a window at constant attitude at
 * its end (every variance grows with time there), otherwise the window
 * search; with peaks, also the window's local maxima above the limit. */
static arw_status requirement_worst(const arw_allocator *a, size_t m, size_t r, const double k[3],
                                    double *v, double *t, size_t max_peaks, double *peak_t,
                                    double *peak_v, size_t *n_peaks)
{
    const mission *ms = &a->missions[m];
    const arw_requirement *req = arw_requirements_get(ms->reqs, r);
    if (n_peaks)
        *n_peaks = 0;
    if (req->window && !ms->constant) {
        arw__mission_eval_ctx sc = {ms, 0};
        return arw__requirement_peaks_grid(req, arw__mission_eval_fn, &sc, k, ms->grid[r],
                                           req->limit_si * (1.0 + VIOLATION_TOL), max_peaks, peak_t,
                                           peak_v, n_peaks, v, t);
    }
    *v = -INFINITY;
    *t = 0.0;
    for (size_t q = 0; q < a->n_pts; q++)
        if (a->pts[q].m == m && a->pts[q].r == r) {
            double x;
            arw_status st = arw_requirement_value(req, a->pts[q].s, k, &x);
            if (st != ARW_OK)
                return st;
            if (x > *v) {
                *v = x;
                *t = a->pts[q].t;
            }
        }
    return ARW_OK;
}

#define MAX_PEAKS_PER_ROUND 64

/* The worst value of every requirement at ARW k and the largest relative
 * excess: over all requirements, and over the searched windows only; with
 * add, each searched window's local maxima above its limit join the
 * constraint points. */
arw_status arw__al_evaluate_all(arw_allocator *a, const double k[3], int add, double *excess,
                                double *window_excess)
{
    if (!add && a->worst_valid && a->eval_version == a->pts_version &&
        memcmp(k, a->eval_k, sizeof a->eval_k) == 0) { /* the same evaluation again */
        *excess = a->eval_excess;
        *window_excess = a->eval_wexcess;
        a->worst_scale = 1.0;
        return ARW_OK;
    }
    *excess = -INFINITY;
    *window_excess = -INFINITY;
    size_t from = a->n_pts, n = 0;
    for (size_t m = 0; m < a->n_missions; m++)
        n += arw_requirements_count(a->missions[m].reqs);
    if (n > a->n_worst) {
        double *v = realloc(a->worst_v, n * sizeof *v);
        if (v)
            a->worst_v = v;
        double *t = realloc(a->worst_t, n * sizeof *t);
        if (t)
            a->worst_t = t;
        if (!v || !t)
            return ARW_ERR_NO_MEMORY;
        a->n_worst = n;
    }
    a->worst_valid = 0;
    double peak_t[MAX_PEAKS_PER_ROUND], peak_v[MAX_PEAKS_PER_ROUND];
    size_t j = 0;
    for (size_t m = 0; m < a->n_missions; m++) {
        for (size_t r = 0; r < arw_requirements_count(a->missions[m].reqs); r++, j++) {
            const arw_requirement *req = arw_requirements_get(a->missions[m].reqs, r);
            int searched = req->window && !a->missions[m].constant;
            double v, t;
            size_t np = 0;
            arw_status st = requirement_worst(a, m, r, k, &v, &t, add && searched ? MAX_PEAKS_PER_ROUND : 0,
                                              peak_t, peak_v, &np);
            if (st != ARW_OK)
                return st;
            a->worst_v[j] = v;
            a->worst_t[j] = t;
            double ex = v / req->limit_si - 1.0;
            *excess = fmax(*excess, ex);
            if (searched)
                *window_excess = fmax(*window_excess, ex);
            /* two brackets can close on the same peak: keep it once */
            size_t nu = 0;
            for (size_t q = 0; q < np; q++) {
                size_t u = 0;
                while (u < nu && !(fabs(peak_t[u] - peak_t[q]) < 1.0))
                    u++;
                if (u == nu) {
                    peak_t[nu] = peak_t[q];
                    peak_v[nu++] = peak_v[q];
                } else if (peak_v[q] > peak_v[u]) {
                    peak_t[u] = peak_t[q];
                    peak_v[u] = peak_v[q];
                }
            }
            np = nu;
            if (np > 0) {
                /* a new peak replaces the points of the same window near it
                 * (the peak of the last round moved a little): the points
                 * stay a relaxation of the window, and no two of them
                 * stand for the same peak */
                size_t keep = 0, gone = 0;
                for (size_t q = 0; q < a->n_pts; q++) {
                    int near = 0;
                    for (size_t p = 0; !near && p < np && a->pts[q].m == m && a->pts[q].r == r; p++)
                        near = fabs(a->pts[q].t - peak_t[p]) < ARW_WINDOW_STEP_S;
                    if (!near)
                        a->pts[keep++] = a->pts[q];
                    else if (q < from)
                        gone++;
                }
                a->n_pts = keep;
                a->pts_version++;
                from -= gone;
                for (size_t q = 0; q < np; q++) {
                    st = add_point(a, m, r, peak_t[q]);
                    if (st != ARW_OK)
                        return st;
                }
            }
        }
    }
    a->worst_scale = 1.0;
    arw_status st = a->n_pts > from ? fill_points(a, from) : ARW_OK;
    if (st == ARW_OK) {
        a->worst_valid = 1;
        memcpy(a->eval_k, k, sizeof a->eval_k);
        a->eval_excess = *excess;
        a->eval_wexcess = *window_excess;
        a->eval_version = a->pts_version;
    }
    return st;
}

arw_status arw__al_results(arw_allocator *a, const double k[3], const double kbest[3])
{
    size_t n = 0;
    for (size_t m = 0; m < a->n_missions; m++)
        n += arw_requirements_count(a->missions[m].reqs);
    free(a->results);
    a->results = calloc(n ? n : 1, sizeof *a->results);
    if (!a->results)
        return ARW_ERR_NO_MEMORY;
    a->n_results = n;
    size_t j = 0;
    for (size_t m = 0; m < a->n_missions; m++) {
        const mission *me = &a->missions[m];
        size_t nr = arw_requirements_count(a->missions[m].reqs), j0 = j;
        double *tw = malloc((nr ? nr : 1) * sizeof *tw);
        double (*sx)[ARW_MOMENT_COUNT][3] = malloc((nr ? nr : 1) * sizeof *sx);
        arw_status st = (!tw || !sx) ? ARW_ERR_NO_MEMORY : ARW_OK;
        for (size_t r = 0; st == ARW_OK && r < nr; r++, j++) {
            const arw_requirement *req = arw_requirements_get(a->missions[m].reqs, r);
            arw_alloc_requirement *o = &a->results[j];
            o->mission = m;
            o->requirement = r;
            o->limit_si = req->limit_si;
            if (a->worst_valid) { /* from the last evaluation, scaled to k */
                o->predicted_si = a->worst_v[j] * a->worst_scale;
                o->worst_time_s = a->worst_t[j];
            } else {
                st = requirement_worst(a, m, r, k, &o->predicted_si, &o->worst_time_s, 0, NULL,
                                       NULL, NULL);
            }
            double tb;
            if (st == ARW_OK && !a->feasible) /* only an infeasible run reports it */
                st = requirement_worst(a, m, r, kbest, &o->best_si, &tb, 0, NULL, NULL, NULL);
            tw[r] = o->worst_time_s;
            o->margin_percent = 100.0 * (o->limit_si - o->predicted_si) / o->limit_si;
            /* the multiplier of value^2 / L^2 - 1 <= 0 against the cost is
             * the cost times that of ln(value^2 / L^2) <= 0 against ln(cost) */
            for (size_t q = 0; a->feasible && a->lambda && q < a->n_pts; q++)
                if (a->pts[q].m == m && a->pts[q].r == r)
                    o->multiplier += a->lambda[q] * a->total_cost;
            o->cost_per_percent = 0.02 * o->multiplier;
            o->binding = fabs(o->margin_percent) <= 100.0 * BINDING_TOL;
        }
        /* the independent exact model, in one pass at every worst time */
        if (st == ARW_OK)
            st = arw__mission_eval_sensitivity(me, 1, tw, nr, sx);
        for (size_t r = 0; st == ARW_OK && r < nr; r++) {
            arw_alloc_requirement *o = &a->results[j0 + r];
            st = arw_requirement_value(arw_requirements_get(a->missions[m].reqs, r), sx[r], k,
                                       &o->exact_si);
            if (st == ARW_OK &&
                !(fabs(o->exact_si - o->predicted_si) <=
                  (a->postcheck_tol != 0.0 ? a->postcheck_tol : POSTCHECK_TOL) * fabs(o->predicted_si) +
                      1e-300)) {
                free(tw);
                free(sx);
                return fail(a, ARW_ERR_NUMERICAL,
                            "post-check failed: requirement %zu of mission %zu is %.9g by the closed "
                            "model and %.9g by the exact one at t = %g s",
                            r, m, o->predicted_si, o->exact_si, o->worst_time_s);
            }
        }
        free(tw);
        free(sx);
        if (st != ARW_OK)
            return st;
    }
    return ARW_OK;
}

/* Constraint points: the listed times, and seeds in every window. */
arw_status arw__al_seed_points(arw_allocator *a)
{
    a->n_pts = 0;
    a->pts_version++;
    arw_status st = ARW_OK;
    for (size_t m = 0; st == ARW_OK && m < a->n_missions; m++)
        for (size_t r = 0; st == ARW_OK && r < arw_requirements_count(a->missions[m].reqs); r++) {
            const arw_requirement *req = arw_requirements_get(a->missions[m].reqs, r);
            if (!req->window) {
                for (size_t k = 0; st == ARW_OK && k < req->time_count; k++)
                    st = add_point(a, m, r, req->times_s[k]);
            } else if (a->missions[m].constant) {
                st = add_point(a, m, r, req->window_s[1]); /* the worst time */
            } else {
                /* a coarse start (the exchange rounds add the worst times):
                 * the window's ends and a point every Schuler period */
                double t0 = req->window_s[0], t1 = req->window_s[1];
                size_t n = (size_t)ceil((t1 - t0) / WINDOW_SEED_STEP_S) + 1;
                for (size_t k = 0; st == ARW_OK && k < n; k++)
                    st = add_point(a, m, r, k + 1 == n ? t1 : t0 + (t1 - t0) * (double)k / (double)(n - 1));
            }
        }
    if (st == ARW_OK)
        st = fill_points(a, 0);
    if (st != ARW_OK)
        return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
    return ARW_OK;
}

arw_status arw_allocator_run(arw_allocator *a)
{
    if (!a)
        return ARW_ERR_INVALID_ARGUMENT;
    a->ran = 0;
    a->errmsg[0] = '\0';
    if (!a->cost || a->n_missions == 0)
        return fail(a, ARW_ERR_STATE, "give at least one mission and a cost model before run");
    /* variables: one per group of tied axes */
    arw_cost_same_for(a->cost, a->group);
    a->catalog = arw_cost_axis(a->cost, 0)->kind == ARW_COST_CATALOG;
    free(a->lambda);
    a->lambda = NULL;
    arw_status sb = build_caches(a);
    if (sb != ARW_OK)
        return fail(a, sb, "evaluating the requirements: %s", arw_status_to_string(sb));
    if (a->catalog) {
        arw_status sc = arw__al_seed_points(a);
        return sc != ARW_OK ? sc : arw__al_run_catalog(a);
    }
    a->n_var = 0;
    int var_of_group[3] = {-1, -1, -1};
    for (int i = 0; i < 3; i++) {
        int g = a->group[i];
        if (var_of_group[g] < 0)
            var_of_group[g] = a->n_var++;
        a->var_of_axis[i] = var_of_group[g];
    }
    a->u0 = 0.0; /* the catalog path prepares no points */
    arw_status st = arw__al_run_power(a);
    a->ran = st == ARW_OK;
    return st;
}

arw_status arw_allocator_grades(const arw_allocator *a, size_t grade[3])
{
    if (!a || !grade)
        return ARW_ERR_INVALID_ARGUMENT;
    if (!a->ran || !a->catalog || !a->feasible)
        return ARW_ERR_STATE;
    memcpy(grade, a->grade, sizeof a->grade);
    return ARW_OK;
}

size_t arw_allocator_alternative_count(const arw_allocator *a)
{
    return a && a->ran && a->catalog ? a->n_alt : 0;
}

arw_status arw_allocator_alternative(const arw_allocator *a, size_t k, size_t grade[3], double *cost)
{
    if (!a || !grade || !cost)
        return ARW_ERR_INVALID_ARGUMENT;
    if (k >= arw_allocator_alternative_count(a))
        return ARW_ERR_OUT_OF_RANGE;
    memcpy(grade, a->alt_grade[k], sizeof a->alt_grade[k]);
    *cost = a->alt_cost[k];
    return ARW_OK;
}

arw_status arw_allocator_evaluate(const arw_allocator *a, const double arw_rad_per_sqrt_s[3],
                                  size_t k, double *value_si, double *worst_time_s)
{
    if (!a || !arw_rad_per_sqrt_s || !value_si || !worst_time_s)
        return ARW_ERR_INVALID_ARGUMENT;
    if (!a->ran)
        return ARW_ERR_STATE;
    if (k >= a->n_results)
        return ARW_ERR_OUT_OF_RANGE;
    for (int i = 0; i < 3; i++)
        if (!isfinite(arw_rad_per_sqrt_s[i]) || !(arw_rad_per_sqrt_s[i] >= 0.0))
            return ARW_ERR_OUT_OF_RANGE;
    const arw_alloc_requirement *o = &a->results[k];
    return requirement_worst(a, o->mission, o->requirement, arw_rad_per_sqrt_s, value_si,
                             worst_time_s, 0, NULL, NULL, NULL);
}

double arw_allocator_kkt_residual(const arw_allocator *a)
{
    return a && a->ran && a->feasible && !a->catalog ? a->opt.kkt_residual : NAN;
}

arw_status arw_allocator_optimality(const arw_allocator *a, arw_alloc_optimality *out)
{
    if (!a || !out)
        return ARW_ERR_INVALID_ARGUMENT;
    if (!a->ran)
        return ARW_ERR_STATE;
    *out = a->opt;
    return ARW_OK;
}

const char *arw_alloc_guarantee_name(arw_alloc_guarantee g)
{
    switch (g) {
    case ARW_ALLOC_GLOBAL: return "global";
    case ARW_ALLOC_LOCAL: return "local";
    case ARW_ALLOC_EXHAUSTIVE: return "exhaustive";
    case ARW_ALLOC_INFEASIBLE: return "infeasible";
    }
    return "unknown";
}

int arw_allocator_feasible(const arw_allocator *a)
{
    return a && a->ran && a->feasible;
}

arw_status arw_allocator_arw(const arw_allocator *a, double arw_rad_per_sqrt_s[3])
{
    if (!a || !arw_rad_per_sqrt_s)
        return ARW_ERR_INVALID_ARGUMENT;
    if (!a->ran)
        return ARW_ERR_STATE;
    memcpy(arw_rad_per_sqrt_s, a->arw, sizeof a->arw);
    return ARW_OK;
}

double arw_allocator_cost(const arw_allocator *a)
{
    return a && a->ran ? a->total_cost : NAN;
}

size_t arw_allocator_requirement_count(const arw_allocator *a)
{
    return a && a->ran ? a->n_results : 0;
}

arw_status arw_allocator_requirement(const arw_allocator *a, size_t k, arw_alloc_requirement *out)
{
    if (!a || !out)
        return ARW_ERR_INVALID_ARGUMENT;
    if (!a->ran)
        return ARW_ERR_STATE;
    if (k >= a->n_results)
        return ARW_ERR_OUT_OF_RANGE;
    *out = a->results[k];
    return ARW_OK;
}

void arw__allocator_refuse_certificates(arw_allocator *a, int refuse)
{
    if (a)
        a->refuse_certificates = refuse;
}

void arw__allocator_set_postcheck_tol(arw_allocator *a, double rel_tol)
{
    if (a)
        a->postcheck_tol = rel_tol;
}

const char *arw_allocator_errmsg(const arw_allocator *a)
{
    return a ? a->errmsg : "no allocator";
}
