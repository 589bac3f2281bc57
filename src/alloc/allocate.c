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
#include "arwalloc/allocate.h"

#include <float.h>
#include <math.h>
#include <nlopt.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "alloc/allocate_internal.h"
#include "reqs/evaluate_internal.h"
#include "arwalloc/statistics.h"
#include "eval/mission_eval.h"
#include "core/core_internal.h"

#define MAX_EXCHANGE_ROUNDS 40
#define VIOLATION_TOL 1e-10  /* relative, a window's worst value over its limit */
#define FEASIBLE_TOL 1e-12   /* relative: a limit met up to round-off */
#define BINDING_TOL 1e-6     /* relative margin below which a limit binds */
#define POSTCHECK_TOL 1e-6   /* closed against exact */
#define WINDOW_SEED_STEP_S 5070.0 /* a Schuler period */

typedef arw__mission_eval mission;

/* One constraint: requirement r of mission m at time t, with the
 * sensitivities there. */
typedef struct {
    size_t m, r;
    double t;
    double s[ARW_MOMENT_COUNT][3];
    double l[3];  /* linear statistics: ln(k^2 U0 S_i / L^2) (-inf for S_i = 0) */
    int circle;   /* a CEP-type limit */
    int trivial;  /* no sensitivity (t = 0): met at any ARW */
} point;

struct arw_allocator {
    mission *missions;
    size_t n_missions;
    arw_cost_model *cost; /* a copy */
    /* solution */
    int ran, feasible;
    double arw[3], total_cost;
    arw_alloc_requirement *results;
    size_t n_results;
    /* problem */
    int group[3], n_var, var_of_axis[3];
    double u0, lo[3], hi[3];
    point *pts;
    size_t n_pts, cap_pts;
    double *lambda; /* per point, after a feasible run */
    /* the worst value and time of every requirement at the ARW of the last
     * evaluate_all(), and the factor that takes that ARW to the result */
    double *worst_v, *worst_t;
    size_t n_worst;
    double worst_scale;
    int worst_valid;
    int catalog;
    size_t grade[3];
    size_t n_alt;
    size_t alt_grade[ARW_ALLOC_MAX_ALTERNATIVES][3];
    double alt_cost[ARW_ALLOC_MAX_ALTERNATIVES];
    double postcheck_tol; /* relative; 0: POSTCHECK_TOL */
    int refuse_certificates; /* tests: no point certifies */
    /* the geometric program: objective terms ln c_i (K_ref,i^2 / U0)^(p_i/2)
     * (-inf for a free axis) and exponents */
    double ob[3], op[3];
    int oom;
    /* the last evaluate_all(): its ARW, results and the point set it saw */
    double eval_k[3], eval_excess, eval_wexcess;
    unsigned long pts_version, eval_version;
    char attempt_note[128];
    arw_alloc_optimality opt;
    char errmsg[512];
};

#define fail(h, st, ...) ARW__FAIL((h)->errmsg, (st), __VA_ARGS__)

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
                                     const arw_attitude_history *h, const arw_requirement_set *reqs)
{
    if (!a || !h || !reqs)
        return ARW_ERR_INVALID_ARGUMENT;
    mission m;
    char err[256];
    arw_status st = arw__mission_eval_init(&m, a->n_missions, earth, latitude_rad, h, reqs, err,
                                           sizeof err);
    if (st != ARW_OK)
        return fail(a, st, "%s", err);
    for (size_t i = 0; i < a->n_missions; i++) /* the array may move */
        arw__mission_eval_drop_caches(&a->missions[i]);
    mission *grown = realloc(a->missions, (a->n_missions + 1) * sizeof *grown);
    if (!grown) {
        arw__mission_eval_release(&m);
        return fail(a, ARW_ERR_NO_MEMORY, "out of memory adding a mission");
    }
    a->missions = grown;
    a->missions[a->n_missions++] = m;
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

typedef arw__mission_eval_ctx sens_ctx;
#define sens_cb arw__mission_eval_fn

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

static arw_status point_prepare(const arw_allocator *a, point *pt);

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
                    st = point_prepare(a, &a->pts[i]);
            }
    }
    free(t);
    free(s);
    return st;
}

/* ---- the geometric program in w ----
 *
 * Variables w_j = ln(u_g / U0) for each group g of tied axes (u = K^2).
 * Objective, the log of the cost (a log-sum-exp of affine terms, convex):
 *   F(w) = ln sum_i exp(b_i - p_i w_j(i) / 2),  b_i = ln c_ref,i + (p_i / 2) ln(K_ref,i^2 / U0)
 * Constraints at each point (a requirement at one time):
 *   sigma, probability, DRMS:  G(w) = ln sum_i exp(l_i + w_j(i)) <= 0,
 *     l_i = ln(k^2 U0 S_i / L^2)   (value^2 = k^2 sum_i u_i S_i; convex)
 *   CEP, CEP95:  G(w) = 2 ln(r_p(P(u)) / L) <= 0   (need not be convex)
 * Both sides are scale-free: a cost multiplied by any factor shifts F by a
 * constant and leaves its gradient, and so the whole solve, unchanged; a
 * limit written in other units gives the same l_i. */

/* ln sum_i exp(x_i) over n <= 3 terms (-inf terms allowed; all -inf gives
 * -inf), and the weights exp(x_i - result). */
static double lse(const double *x, int n, double *wt)
{
    double mx = -INFINITY;
    for (int i = 0; i < n; i++)
        mx = fmax(mx, x[i]);
    if (mx == -INFINITY) {
        for (int i = 0; wt && i < n; i++)
            wt[i] = 0.0;
        return -INFINITY;
    }
    double sum = 0.0;
    for (int i = 0; i < n; i++)
        sum += exp(x[i] - mx);
    double v = mx + log(sum);
    for (int i = 0; wt && i < n; i++)
        wt[i] = exp(x[i] - v);
    return v;
}

static void arw_of_w(const arw_allocator *a, const double *w, double k[3])
{
    for (int i = 0; i < 3; i++)
        k[i] = sqrt(a->u0 * exp(w[a->var_of_axis[i]]));
}

/* F(w), its gradient and (hess != NULL) its Hessian, n x n row-major. */
static double objective_full(const arw_allocator *a, const double *w, double *grad, double *hess)
{
    double x[3], wt[3];
    int n = a->n_var;
    for (int i = 0; i < 3; i++)
        x[i] = a->ob[i] - 0.5 * a->op[i] * w[a->var_of_axis[i]];
    double f = lse(x, 3, wt);
    double g[3] = {0, 0, 0};
    for (int i = 0; i < 3; i++)
        g[a->var_of_axis[i]] += -0.5 * a->op[i] * wt[i];
    for (int j = 0; grad && j < n; j++)
        grad[j] = g[j];
    if (hess) {
        for (int p = 0; p < n * n; p++)
            hess[p] = 0.0;
        for (int i = 0; i < 3; i++) {
            int j = a->var_of_axis[i];
            double d = -0.5 * a->op[i];
            hess[j * n + j] += wt[i] * d * d;
        }
        for (int p = 0; p < n; p++)
            for (int q = 0; q < n; q++)
                hess[p * n + q] -= g[p] * g[q];
    }
    return f;
}

static double objective(unsigned n, const double *w, double *grad, void *data)
{
    (void)n;
    return objective_full(data, w, grad, NULL);
}

/* The cost at w, in the user's unit. */
static double cost_of_w(const arw_allocator *a, const double *w)
{
    double c = 0.0;
    for (int i = 0; i < 3; i++)
        if (a->ob[i] > -INFINITY)
            c += exp(a->ob[i] - 0.5 * a->op[i] * w[a->var_of_axis[i]]);
    return c;
}

/* The statistic's multiplier k of a linear requirement (value^2 = k^2 sum u S). */
static arw_status linear_k(const arw_requirement *r, double *kk)
{
    switch (r->statistic.kind) {
    case ARW_STATISTIC_K_SIGMA:
    case ARW_STATISTIC_DRMS: *kk = r->statistic.value; return ARW_OK;
    case ARW_STATISTIC_PROBABILITY: return arw_stat_two_sided_quantile(r->statistic.value, kk);
    default: return ARW_ERR_INVALID_ARGUMENT;
    }
}

/* The quantity's variance per unit u_i (the sum of east and north for the
 * horizontal ones). */
static double quantity_sensitivity(const arw_requirement *r, double s[ARW_MOMENT_COUNT][3], int i)
{
    int e, n;
    arw__quantity_outputs(r->quantity, &e, &n);
    return s[e][i] + (n != e ? s[n][i] : 0.0);
}

/* The point's constant terms l_i (linear) and whether it can bind at all
 * (a point with no sensitivity, at t = 0, cannot). */
static arw_status point_prepare(const arw_allocator *a, point *pt)
{
    const arw_requirement *r = arw_requirements_get(a->missions[pt->m].reqs, pt->r);
    pt->circle = r->statistic.kind == ARW_STATISTIC_CIRCLE;
    pt->trivial = 1;
    if (pt->circle) {
        int e = r->quantity == ARW_Q_POSITION_HORIZONTAL ? ARW_OUT_POSITION_EAST : ARW_OUT_VELOCITY_EAST;
        for (int i = 0; i < 3; i++)
            if (pt->s[e][i] + pt->s[e + 1][i] > 0.0)
                pt->trivial = 0;
        return ARW_OK;
    }
    double kk;
    arw_status st = linear_k(r, &kk);
    if (st != ARW_OK)
        return st;
    for (int i = 0; i < 3; i++) {
        double q = quantity_sensitivity(r, pt->s, i);
        /* ln(k^2 U0 q / L^2), each factor in logs (no overflow) */
        pt->l[i] = q > 0.0 ? 2.0 * log(kk) + log(a->u0) + log(q) - 2.0 * log(r->limit_si) : -INFINITY;
        if (q > 0.0)
            pt->trivial = 0;
    }
    return ARW_OK;
}

/* G at w, its gradient, and (hess != NULL, linear points only) its Hessian. */
static arw_status constraint_full(const arw_allocator *a, const point *pt, const double *w,
                                  double *g, double *grad, double *hess)
{
    int n = a->n_var;
    double gr[3] = {0, 0, 0};
    if (pt->circle) {
        const arw_requirement *r = arw_requirements_get(a->missions[pt->m].reqs, pt->r);
        int cov = r->quantity == ARW_Q_POSITION_HORIZONTAL ? ARW_MOMENT_POSITION_EN : ARW_MOMENT_VELOCITY_EN;
        int e = r->quantity == ARW_Q_POSITION_HORIZONTAL ? ARW_OUT_POSITION_EAST : ARW_OUT_VELOCITY_EAST;
        double P[2][2] = {{0, 0}, {0, 0}}, Pi[3][2][2], u[3];
        for (int i = 0; i < 3; i++) {
            u[i] = a->u0 * exp(w[a->var_of_axis[i]]);
            Pi[i][0][0] = fmax(pt->s[e][i], 0.0);
            Pi[i][1][1] = fmax(pt->s[e + 1][i], 0.0);
            Pi[i][0][1] = Pi[i][1][0] = pt->s[cov][i];
            for (int x = 0; x < 2; x++)
                for (int y = 0; y < 2; y++)
                    P[x][y] += u[i] * Pi[i][x][y];
        }
        double cmax = sqrt(P[0][0] * P[1][1]);
        P[0][1] = P[1][0] = fmax(-cmax, fmin(cmax, P[0][1]));
        double rad, dr[2][2];
        arw_status st = arw_stat_circular_radius_grad(P, r->statistic.value, &rad, dr);
        if (st != ARW_OK)
            return st;
        if (!(rad > 0.0))
            return ARW_ERR_NUMERICAL;
        *g = 2.0 * log(rad / r->limit_si);
        for (int i = 0; i < 3; i++) {
            double d = 0.0; /* dr/du_i */
            for (int x = 0; x < 2; x++)
                for (int y = 0; y < 2; y++)
                    d += dr[x][y] * Pi[i][x][y];
            gr[a->var_of_axis[i]] += 2.0 * d * u[i] / rad;
        }
        for (int j = 0; grad && j < n; j++)
            grad[j] = gr[j];
        return ARW_OK;
    }
    double x[3], wt[3];
    for (int i = 0; i < 3; i++)
        x[i] = pt->l[i] + w[a->var_of_axis[i]];
    *g = lse(x, 3, wt);
    for (int i = 0; i < 3; i++)
        gr[a->var_of_axis[i]] += wt[i];
    for (int j = 0; grad && j < n; j++)
        grad[j] = gr[j];
    if (hess) {
        for (int p = 0; p < n * n; p++)
            hess[p] = 0.0;
        for (int i = 0; i < 3; i++) {
            int j = a->var_of_axis[i];
            hess[j * n + j] += wt[i];
        }
        for (int p = 0; p < n; p++)
            for (int q = 0; q < n; q++)
                hess[p * n + q] -= gr[p] * gr[q];
    }
    return ARW_OK;
}

typedef struct {
    arw_allocator *a;
    const size_t *idx; /* the points that can bind */
    arw_status st;
} mc_data;

static void mconstraint(unsigned m, double *result, unsigned n, const double *w, double *grad, void *data)
{
    mc_data *d = data;
    for (unsigned k = 0; k < m; k++) {
        arw_status st = constraint_full(d->a, &d->a->pts[d->idx[k]], w, &result[k],
                                        grad ? &grad[k * n] : NULL, NULL);
        if (st != ARW_OK || !isfinite(result[k])) {
            d->st = st != ARW_OK ? st : ARW_ERR_NOT_FINITE;
            result[k] = HUGE_VAL;
            for (unsigned j = 0; grad && j < n; j++)
                grad[k * n + j] = 0.0;
        }
    }
}

/* One optimiser run from w (updated in place).  0 when it produced a finite
 * point, else -1 (with the reason in a->attempt_note). */
static int solve_with(arw_allocator *a, nlopt_algorithm alg, double *w)
{
    size_t m = 0;
    size_t *idx = malloc((a->n_pts ? a->n_pts : 1) * sizeof *idx);
    double *tol = malloc((a->n_pts ? a->n_pts : 1) * sizeof *tol);
    nlopt_opt opt = nlopt_create(alg, (unsigned)a->n_var);
    int ok = -1;
    if (!idx || !tol || !opt) {
        a->oom = 1;
        goto cleanup;
    }
    for (size_t k = 0; k < a->n_pts; k++)
        if (!a->pts[k].trivial) {
            tol[m] = 1e-14;
            idx[m++] = k;
        }
    mc_data d = {a, idx, ARW_OK};
    double xtol[3] = {1e-13, 1e-13, 1e-13};
    if (nlopt_set_lower_bounds(opt, a->lo) < 0 || nlopt_set_upper_bounds(opt, a->hi) < 0 ||
        nlopt_set_min_objective(opt, objective, a) < 0 ||
        (m > 0 && nlopt_add_inequality_mconstraint(opt, (unsigned)m, mconstraint, &d, tol) < 0) ||
        nlopt_set_xtol_abs(opt, xtol) < 0 ||
        nlopt_set_maxeval(opt, 3000) < 0) {
        snprintf(a->attempt_note, sizeof a->attempt_note, "set-up failed");
        goto cleanup;
    }
    double w0[3], f;
    memcpy(w0, w, sizeof w0);
    nlopt_result res = nlopt_optimize(opt, w, &f);
    int finite = 1;
    for (int j = 0; j < a->n_var; j++)
        finite = finite && isfinite(w[j]) && w[j] >= a->lo[j] && w[j] <= a->hi[j];
    if (d.st == ARW_ERR_NO_MEMORY)
        a->oom = 1;
    if (!finite || res == NLOPT_OUT_OF_MEMORY || res == NLOPT_INVALID_ARGS) {
        memcpy(w, w0, sizeof w0);
        snprintf(a->attempt_note, sizeof a->attempt_note, "no usable point");
        goto cleanup;
    }
    ok = 0;
cleanup:
    free(idx);
    free(tol);
    nlopt_destroy(opt);
    return ok;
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
        sens_ctx sc = {ms, 0};
        return arw__requirement_peaks_grid(req, sens_cb, &sc, k, ms->grid[r],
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
static arw_status evaluate_all(arw_allocator *a, const double k[3], int add, double *excess,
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

/* ---- the certificate ---- */

/* Solves the small symmetric system M x = b (n <= NNLS_MAX) by Gaussian
 * elimination with partial pivoting; a ridge keeps dependent columns
 * solvable.  Returns -1 when it is singular even so. */
#define NNLS_MAX 12
static int small_solve(int n, double M[NNLS_MAX][NNLS_MAX], double *b, double *x)
{
    for (int p = 0; p < n; p++) {
        int piv = p;
        for (int q = p + 1; q < n; q++)
            if (fabs(M[q][p]) > fabs(M[piv][p]))
                piv = q;
        if (!(fabs(M[piv][p]) > 0.0))
            return -1;
        for (int q = 0; q < n; q++) {
            double t = M[p][q];
            M[p][q] = M[piv][q];
            M[piv][q] = t;
        }
        double t = b[p];
        b[p] = b[piv];
        b[piv] = t;
        for (int q = p + 1; q < n; q++) {
            double f = M[q][p] / M[p][p];
            for (int c = p; c < n; c++)
                M[q][c] -= f * M[p][c];
            b[q] -= f * b[p];
        }
    }
    for (int p = n; p-- > 0;) {
        double v = b[p];
        for (int q = p + 1; q < n; q++)
            v -= M[p][q] * x[q];
        x[p] = v / M[p][p];
    }
    return 0;
}

/* Lawson-Hanson non-negative least squares: minimise |C lam - b| over
 * lam >= 0, C with n <= 3 rows and nc columns (col[c]).  The residual norm
 * is returned. */
static double nnls(int n, size_t nc, double (*col)[3], const double *b, double *lam)
{
    size_t P[NNLS_MAX];
    int np = 0;
    for (size_t c = 0; c < nc; c++)
        lam[c] = 0.0;
    double bn = 0.0;
    for (int j = 0; j < n; j++)
        bn += b[j] * b[j];
    bn = sqrt(bn);
    for (int outer = 0; outer < 4 * NNLS_MAX; outer++) {
        double r[3];
        for (int j = 0; j < n; j++) {
            r[j] = b[j];
            for (int p = 0; p < np; p++)
                r[j] -= col[P[p]][j] * lam[P[p]];
        }
        /* the most promising column not in P */
        size_t best = SIZE_MAX;
        double bw = 1e-15 * fmax(bn, 1e-300);
        for (size_t c = 0; c < nc; c++) {
            int inP = 0;
            for (int p = 0; p < np; p++)
                inP = inP || P[p] == c;
            if (inP)
                continue;
            double wv = 0.0, cn = 0.0;
            for (int j = 0; j < n; j++) {
                wv += col[c][j] * r[j];
                cn += col[c][j] * col[c][j];
            }
            wv /= fmax(sqrt(cn), 1e-300);
            if (wv > bw) {
                bw = wv;
                best = c;
            }
        }
        if (best == SIZE_MAX || np == NNLS_MAX)
            break;
        P[np++] = best;
        for (int inner = 0; inner < 4 * NNLS_MAX; inner++) {
            /* least squares on P: (C_P' C_P + ridge) z = C_P' b */
            double M[NNLS_MAX][NNLS_MAX], rhs[NNLS_MAX], z[NNLS_MAX];
            for (int p = 0; p < np; p++) {
                rhs[p] = 0.0;
                for (int j = 0; j < n; j++)
                    rhs[p] += col[P[p]][j] * b[j];
                for (int q = 0; q < np; q++) {
                    double v = 0.0;
                    for (int j = 0; j < n; j++)
                        v += col[P[p]][j] * col[P[q]][j];
                    M[p][q] = v;
                }
            }
            for (int p = 0; p < np; p++)
                M[p][p] *= 1.0 + 1e-13;
            if (small_solve(np, M, rhs, z) != 0) {
                np--; /* a dependent column: drop it */
                break;
            }
            int allpos = 1;
            for (int p = 0; p < np; p++)
                allpos = allpos && z[p] > 0.0;
            if (allpos) {
                for (int p = 0; p < np; p++)
                    lam[P[p]] = z[p];
                break;
            }
            double alpha = 1.0;
            for (int p = 0; p < np; p++)
                if (z[p] <= 0.0)
                    alpha = fmin(alpha, lam[P[p]] / (lam[P[p]] - z[p]));
            for (int p = 0; p < np; p++)
                lam[P[p]] += alpha * (z[p] - lam[P[p]]);
            int keep = 0;
            for (int p = 0; p < np; p++) {
                if (lam[P[p]] > 1e-300)
                    P[keep++] = P[p];
                else
                    lam[P[p]] = 0.0;
            }
            np = keep;
        }
    }
    double rn = 0.0;
    for (int j = 0; j < n; j++) {
        double r = b[j];
        for (size_t c = 0; c < nc; c++)
            r -= col[c][j] * lam[c];
        rn += r * r;
    }
    return sqrt(rn);
}

/* L(w) = F(w) + sum lam_k G_k(w) over the linear points with lam_k > 0,
 * with its gradient and Hessian. */
static arw_status lagrangian(const arw_allocator *a, const double *lam, const double *w, double *L,
                             double *grad, double *hess)
{
    int n = a->n_var;
    double g[3], h[9], gk[3], hk[9];
    *L = objective_full(a, w, g, h);
    for (size_t k = 0; k < a->n_pts; k++) {
        if (!(lam[k] > 0.0))
            continue;
        double gv;
        arw_status st = constraint_full(a, &a->pts[k], w, &gv, gk, hk);
        if (st != ARW_OK)
            return st;
        *L += lam[k] * gv;
        for (int p = 0; p < n; p++) {
            g[p] += lam[k] * gk[p];
            for (int q = 0; q < n; q++)
                h[p * n + q] += lam[k] * hk[p * n + q];
        }
    }
    memcpy(grad, g, (size_t)n * sizeof *g);
    memcpy(hess, h, (size_t)n * (size_t)n * sizeof *h);
    return ARW_OK;
}

/* The norm of the gradient g at v with the components that push against
 * an active bound dropped. */
static double projected_norm(const arw_allocator *a, const double *v, const double *g)
{
    double s = 0.0;
    for (int j = 0; j < a->n_var; j++)
        if (!((v[j] <= a->lo[j] && g[j] > 0.0) || (v[j] >= a->hi[j] && g[j] < 0.0)))
            s += g[j] * g[j];
    return sqrt(s);
}

/* A lower bound on min over the box of the convex L(., lam): projected
 * Newton from w, then the bound from the tangent plane at the last iterate,
 *   L(x) >= L(v) + grad L(v) . (x - v)  for every x in the box. */
static arw_status dual_bound(const arw_allocator *a, const double *lam, const double *w0, double *bound)
{
    int n = a->n_var;
    double v[3], L, g[3], H[9];
    memcpy(v, w0, (size_t)n * sizeof *v);
    arw_status st = lagrangian(a, lam, v, &L, g, H);
    for (int it = 0; st == ARW_OK && it < 100; it++) {
        int fr[3], nf = 0;
        for (int j = 0; j < n; j++)
            if (!((v[j] <= a->lo[j] && g[j] > 0.0) || (v[j] >= a->hi[j] && g[j] < 0.0)))
                fr[nf++] = j;
        if (nf == 0)
            break;
        double M[NNLS_MAX][NNLS_MAX], rhs[NNLS_MAX], d[NNLS_MAX], tr = 0.0;
        for (int p = 0; p < nf; p++)
            tr += H[fr[p] * n + fr[p]];
        for (int p = 0; p < nf; p++) {
            rhs[p] = -g[fr[p]];
            for (int q = 0; q < nf; q++)
                M[p][q] = H[fr[p] * n + fr[q]];
            M[p][p] += 1e-12 * fmax(tr, 1e-300);
        }
        if (small_solve(nf, M, rhs, d) != 0)
            break;
        /* a step is taken when L decreases, or (near the minimum, where L
         * no longer resolves the change) when L holds and the projected
         * gradient shrinks */
        double pg = projected_norm(a, v, g), step = 1.0;
        double x[3], Lx = L, gx[3], Hx[9];
        int moved = 0;
        for (int ls = 0; ls < 60; ls++, step *= 0.5) {
            memcpy(x, v, sizeof x);
            for (int p = 0; p < nf; p++)
                x[fr[p]] = fmin(a->hi[fr[p]], fmax(a->lo[fr[p]], v[fr[p]] + step * d[p]));
            st = lagrangian(a, lam, x, &Lx, gx, Hx);
            if (st != ARW_OK)
                return st;
            if (Lx < L || (Lx <= L + 4.0 * DBL_EPSILON * fabs(L) && projected_norm(a, x, gx) < pg)) {
                moved = 1;
                break;
            }
        }
        if (!moved)
            break;
        memcpy(v, x, sizeof v);
        L = Lx;
        memcpy(g, gx, sizeof g);
        memcpy(H, Hx, sizeof H);
        if (projected_norm(a, v, g) <= 1e-15)
            break;
    }
    if (st != ARW_OK)
        return st;
    double lb = L;
    for (int j = 0; j < n; j++)
        lb += fmin(g[j] * (a->lo[j] - v[j]), g[j] * (a->hi[j] - v[j]));
    *bound = lb;
    return ARW_OK;
}

/* The multipliers at w (non-negative least squares on the KKT conditions
 * over the nearly active points and bounds), the KKT residual and, for a
 * convex problem, the duality gap. */
#define ACTIVE_TOL 1e-7 /* in G = ln(value^2 / limit^2) */
static arw_status certify(arw_allocator *a, const double *w, int convex, double *lambda_pt,
                          double *kkt, double *gap)
{
    int n = a->n_var;
    size_t cap = a->n_pts + 6;
    double (*col)[3] = malloc(cap * sizeof *col);
    size_t *which = malloc(cap * sizeof *which); /* point index, or SIZE_MAX for a bound */
    double *lam = malloc(cap * sizeof *lam);
    arw_status st = (!col || !which || !lam) ? ARW_ERR_NO_MEMORY : ARW_OK;
    double gf[3] = {0, 0, 0}, b[3] = {0, 0, 0};
    size_t nc = 0;
    *kkt = NAN;
    *gap = NAN;
    if (st == ARW_OK) {
        objective_full(a, w, gf, NULL);
        for (int j = 0; j < n; j++)
            b[j] = -gf[j];
        for (size_t k = 0; st == ARW_OK && k < a->n_pts; k++) {
            double g, gr[3];
            lambda_pt[k] = 0.0;
            if (a->pts[k].trivial)
                continue;
            st = constraint_full(a, &a->pts[k], w, &g, gr, NULL);
            if (st == ARW_OK && g > -ACTIVE_TOL) {
                memcpy(col[nc], gr, sizeof gr);
                which[nc++] = k;
            }
        }
        for (int j = 0; j < n; j++) {
            if (w[j] - a->lo[j] <= 1e-9) {
                memset(col[nc], 0, sizeof col[nc]);
                col[nc][j] = -1.0;
                which[nc++] = SIZE_MAX;
            }
            if (a->hi[j] - w[j] <= 1e-9) {
                memset(col[nc], 0, sizeof col[nc]);
                col[nc][j] = 1.0;
                which[nc++] = SIZE_MAX;
            }
        }
    }
    if (st == ARW_OK) {
        double gn = 0.0;
        for (int j = 0; j < n; j++)
            gn += gf[j] * gf[j];
        double res = nnls(n, nc, col, b, lam);
        *kkt = res / fmax(sqrt(gn), 1e-300);
        for (size_t c = 0; c < nc; c++)
            if (which[c] != SIZE_MAX)
                lambda_pt[which[c]] = lam[c];
    }
    if (st == ARW_OK && convex) {
        double lb;
        st = dual_bound(a, lambda_pt, w, &lb);
        if (st == ARW_OK)
            *gap = fmax(0.0, expm1(objective_full(a, w, NULL, NULL) - lb));
    }
    free(col);
    free(which);
    free(lam);
    return st;
}

static arw_status results(arw_allocator *a, const double k[3], const double kbest[3])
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
        sens_ctx se = {&a->missions[m], 1};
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
            st = sens_cb(&se, tw, nr, sx);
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
static arw_status seed_points(arw_allocator *a)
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

static arw_status run_catalog(arw_allocator *a)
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
    arw_status st = evaluate_all(a, best_k, 0, &excess, &wex);
    int found = 0;
    size_t tried = 0;
    a->n_alt = 0;
    for (size_t q = 0; st == ARW_OK && excess <= 0.0 && q < m && a->n_alt < ARW_ALLOC_MAX_ALTERNATIVES; q++) {
        double k[3], ex;
        for (int i = 0; i < 3; i++)
            k[i] = c[i]->grades[cb[q].g[i]].arw_rad_per_sqrt_s;
        st = evaluate_all(a, k, 0, &ex, &wex);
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
    st = evaluate_all(a, a->arw, 0, &excess, &wex); /* the worst values, for the results */
    a->opt.max_violation = excess;
    if (st == ARW_OK)
        st = results(a, a->arw, best_k);
    a->ran = st == ARW_OK;
    return st;
}


/* The Hessian of G at w: exact for a linear point, by central differences of
 * the exact gradient for a CEP one. */
static arw_status constraint_hessian(const arw_allocator *a, const point *pt, const double *w,
                                     double *hess)
{
    int n = a->n_var;
    double g, gr[3];
    if (!pt->circle)
        return constraint_full(a, pt, w, &g, gr, hess);
    for (int j = 0; j < n; j++) {
        double wp[3], wm[3], gp[3], gm[3], h = 1e-5;
        memcpy(wp, w, sizeof wp);
        memcpy(wm, w, sizeof wm);
        wp[j] += h;
        wm[j] -= h;
        arw_status st = constraint_full(a, pt, wp, &g, gp, NULL);
        if (st == ARW_OK)
            st = constraint_full(a, pt, wm, &g, gm, NULL);
        if (st != ARW_OK)
            return st;
        for (int q = 0; q < n; q++)
            hess[q * n + j] = (gp[q] - gm[q]) / (2.0 * h);
    }
    for (int p = 0; p < n; p++) /* symmetric */
        for (int q = 0; q < p; q++)
            hess[p * n + q] = hess[q * n + p] = 0.5 * (hess[p * n + q] + hess[q * n + p]);
    return ARW_OK;
}

/* Newton on the KKT equations of the active set found at w (the points with
 * a positive multiplier, at most one per free variable, and the variables at
 * a bound):  grad F + J' lam = 0, G_A(w) = 0.  An optimiser stops at about
 * 1e-8 in w; this takes the point to round-off, so that the answer does not
 * depend on the optimiser's path (or on the cost's scale).  w changes only
 * when every point still meets its limit and the KKT equations improved. */
static arw_status polish(arw_allocator *a, double *w, const double *lambda_pt)
{
    int n = a->n_var, fr[3], nf = 0;
    for (int j = 0; j < n; j++)
        if (w[j] - a->lo[j] > 1e-9 && a->hi[j] - w[j] > 1e-9)
            fr[nf++] = j;
    size_t act[3];
    double lam[3];
    int na = 0;
    for (size_t k = 0; k < a->n_pts; k++) { /* the largest multipliers, at most nf */
        if (!(lambda_pt[k] > 0.0))
            continue;
        /* a limit whose gradient is that of one already held is the same
         * equation (the same time twice): its multiplier joins that one's */
        double gk[3], g;
        arw_status sp = constraint_full(a, &a->pts[k], w, &g, gk, NULL);
        if (sp != ARW_OK)
            return sp;
        int dup = -1;
        for (int q = 0; q < na && dup < 0; q++) {
            double gq[3], d = 0.0, nq = 0.0;
            sp = constraint_full(a, &a->pts[act[q]], w, &g, gq, NULL);
            if (sp != ARW_OK)
                return sp;
            for (int j = 0; j < n; j++) {
                d += (gk[j] - gq[j]) * (gk[j] - gq[j]);
                nq += gq[j] * gq[j];
            }
            if (d <= 1e-24 * nq)
                dup = q;
        }
        if (dup >= 0) {
            lam[dup] += lambda_pt[k];
            continue;
        }
        if (na < nf) {
            act[na] = k;
            lam[na++] = lambda_pt[k];
        } else if (na > 0) {
            int lo = 0;
            for (int q = 1; q < na; q++)
                if (lam[q] < lam[lo])
                    lo = q;
            if (lambda_pt[k] > lam[lo]) {
                act[lo] = k;
                lam[lo] = lambda_pt[k];
            }
        }
    }
    if (nf == 0 || na == 0)
        return ARW_OK;
    double v[3];
    memcpy(v, w, sizeof v);
    double first = INFINITY, last = INFINITY;
    for (int it = 0; it < 60; it++) {
        double gf[3], H[9], M[NNLS_MAX][NNLS_MAX], rhs[NNLS_MAX], d[NNLS_MAX];
        objective_full(a, v, gf, H);
        double gl[3], J[3][3], Gv[3];
        memcpy(gl, gf, sizeof gl);
        for (int q = 0; q < na; q++) {
            double gk[3], hk[9];
            arw_status st = constraint_full(a, &a->pts[act[q]], v, &Gv[q], gk, NULL);
            if (st == ARW_OK)
                st = constraint_hessian(a, &a->pts[act[q]], v, hk);
            if (st != ARW_OK)
                return st;
            for (int p = 0; p < n; p++) {
                gl[p] += lam[q] * gk[p];
                J[q][p] = gk[p];
                for (int r = 0; r < n; r++)
                    H[p * n + r] += lam[q] * hk[p * n + r];
            }
        }
        double res = 0.0;
        for (int p = 0; p < nf; p++)
            res += gl[fr[p]] * gl[fr[p]];
        for (int q = 0; q < na; q++)
            res += Gv[q] * Gv[q];
        res = sqrt(res);
        if (it == 0)
            first = res;
        last = res;
        if (!isfinite(res) || res <= 1e-14)
            break;
        int sz = nf + na;
        for (int p = 0; p < sz; p++)
            for (int q = 0; q < sz; q++)
                M[p][q] = 0.0;
        for (int p = 0; p < nf; p++) {
            for (int q = 0; q < nf; q++)
                M[p][q] = H[fr[p] * n + fr[q]];
            for (int q = 0; q < na; q++)
                M[p][nf + q] = M[nf + q][p] = J[q][fr[p]];
            rhs[p] = -gl[fr[p]];
        }
        for (int q = 0; q < na; q++)
            rhs[nf + q] = -Gv[q];
        if (small_solve(sz, M, rhs, d) != 0)
            break;
        /* a flat cost (small exponents) can leave the optimiser far from
         * the optimum along the limits: steps are capped at 0.5 in ln u */
        double big = 0.0;
        for (int p = 0; p < nf; p++)
            big = fmax(big, fabs(d[p]));
        if (!isfinite(big))
            return ARW_OK;
        double scale = big > 0.5 ? 0.5 / big : 1.0;
        int keep = 0;
        for (int p = 0; p < nf; p++) {
            double x = v[fr[p]] + scale * d[p];
            v[fr[p]] = fmin(a->hi[fr[p]], fmax(a->lo[fr[p]], x));
            if (x > a->lo[fr[p]] && x < a->hi[fr[p]])
                fr[keep++] = fr[p];
            /* else: at its bound from now on */
        }
        for (int q = 0; q < na; q++)
            lam[q] += scale * d[nf + q];
        if (keep < nf) {
            nf = keep;
            while (na > nf) { /* no more limits held than free variables */
                int lo = 0;
                for (int q = 1; q < na; q++)
                    if (lam[q] < lam[lo])
                        lo = q;
                act[lo] = act[na - 1];
                lam[lo] = lam[na - 1];
                na--;
            }
            first = INFINITY; /* a new system */
            if (nf == 0)
                break;
            continue;
        }
        if (big <= 1e-16)
            break;
    }
    if (!(last < first))
        return ARW_OK;
    for (int q = 0; q < na; q++)
        if (!(lam[q] > 0.0))
            return ARW_OK;
    /* every point still meets its limit (to the optimiser's own tolerance) */
    for (size_t k = 0; k < a->n_pts; k++) {
        if (a->pts[k].trivial)
            continue;
        double g;
        arw_status st = constraint_full(a, &a->pts[k], v, &g, NULL, NULL);
        if (st != ARW_OK)
            return st;
        if (!(g <= 1e-12))
            return ARW_OK;
    }
    memcpy(w, v, sizeof v);
    return ARW_OK;
}

/* ---- power-law costs ---- */

/* Scales w down until every limit is met (every statistic grows like
 * sqrt(u), so a common shift of 2 ln(1 + excess) meets the worst one; axes
 * at their lower bound or fixed stay, and the loop goes on for the others). */
static arw_status onto_limits(arw_allocator *a, double *w, double *excess)
{
    double k[3], wex;
    arw_of_w(a, w, k);
    arw_status st = evaluate_all(a, k, 0, excess, &wex);
    for (int it = 0; st == ARW_OK && *excess > 0.0 && it < 8; it++) {
        double shift = 2.0 * log1p(*excess) * (1.0 + 1e-12) + 1e-15;
        int moved = 0;
        for (int j = 0; j < a->n_var; j++) {
            double nw = fmax(a->lo[j], w[j] - shift);
            moved = moved || nw != w[j];
            w[j] = nw;
        }
        if (!moved)
            break;
        arw_of_w(a, w, k);
        st = evaluate_all(a, k, 0, excess, &wex);
    }
    return st;
}

/* One attempt: the exchange rounds with the given methods from w, then the
 * point onto the limits.  0 when the windows settled. */
static int attempt(arw_allocator *a, nlopt_algorithm first, int polish, double *w, arw_status *st)
{
    for (int round = 0; round < MAX_EXCHANGE_ROUNDS; round++) {
        if (solve_with(a, first, w) != 0)
            return -1;
        if (polish && solve_with(a, NLOPT_LD_SLSQP, w) != 0)
            return -1;
        if (a->oom) {
            *st = ARW_ERR_NO_MEMORY;
            return -1;
        }
        double k[3], excess, wexcess;
        arw_of_w(a, w, k);
        *st = evaluate_all(a, k, 1, &excess, &wexcess);
        if (*st != ARW_OK)
            return -1;
        if (!(wexcess > VIOLATION_TOL))
            return 0;
    }
    snprintf(a->attempt_note, sizeof a->attempt_note,
             "the window limits still moved after %d rounds", MAX_EXCHANGE_ROUNDS);
    return -1;
}

static arw_status run_power(arw_allocator *a)
{
    const arw_axis_cost *c0 = arw_cost_axis(a->cost, 0);
    a->u0 = c0->reference_arw_rad_per_sqrt_s * c0->reference_arw_rad_per_sqrt_s;
    int has_cost[3] = {0, 0, 0};
    for (int j = 0; j < a->n_var; j++) {
        a->lo[j] = -HUGE_VAL;
        a->hi[j] = HUGE_VAL;
    }
    for (int i = 0; i < 3; i++) {
        const arw_axis_cost *c = arw_cost_axis(a->cost, i);
        double kmin = c->bounds_rad_per_sqrt_s[0], kmax = c->bounds_rad_per_sqrt_s[1];
        /* the defaults give way to a bound beyond them */
        if (!(kmin > 0.0))
            kmin = fmin(ARW_ALLOC_DEFAULT_MIN_DEG_PER_SQRT_H * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S, kmax);
        if (!isfinite(kmax))
            kmax = fmax(ARW_ALLOC_DEFAULT_MAX_DEG_PER_SQRT_H * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S, kmin);
        if (!(kmin <= kmax))
            return fail(a, ARW_ERR_OUT_OF_RANGE,
                        "the %c gyro's ARW bounds allow nothing: [%.6g, %.6g] deg/sqrt(h)", "xyz"[i],
                        kmin / ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S,
                        kmax / ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S);
        int j = a->var_of_axis[i];
        a->lo[j] = fmax(a->lo[j], log(kmin * kmin / a->u0));
        a->hi[j] = fmin(a->hi[j], log(kmax * kmax / a->u0));
        double kr2 = c->reference_arw_rad_per_sqrt_s * c->reference_arw_rad_per_sqrt_s;
        if (c->reference_cost > 0.0) {
            a->ob[i] = log(c->reference_cost) + 0.5 * c->exponent * log(kr2 / a->u0);
            a->op[i] = c->exponent;
            has_cost[j] = 1;
        } else { /* a free gyro: it takes its best allowed */
            a->ob[i] = -INFINITY;
            a->op[i] = 0.0;
        }
        if (!isfinite(c->reference_cost) || !(c->exponent > 0.0) || !isfinite(c->exponent) ||
            !(kr2 > 0.0) || (c->reference_cost > 0.0 && !isfinite(a->ob[i])))
            return fail(a, ARW_ERR_OUT_OF_RANGE, "the %c gyro's cost model is out of range",
                        "xyz"[i]);
    }
    for (int j = 0; j < a->n_var; j++) {
        if (!(a->lo[j] <= a->hi[j]))
            return fail(a, ARW_ERR_OUT_OF_RANGE,
                        "tied axes have ARW bounds that do not overlap (they need a common ARW)");
        if (!has_cost[j])
            a->hi[j] = a->lo[j];
    }
    int convex = 1;
    for (size_t m = 0; m < a->n_missions; m++)
        for (size_t r = 0; r < arw_requirements_count(a->missions[m].reqs); r++)
            if (arw_requirements_get(a->missions[m].reqs, r)->statistic.kind == ARW_STATISTIC_CIRCLE)
                convex = 0;
    arw_status st = seed_points(a);
    if (st != ARW_OK)
        return st;
    /* feasible at all?  the best gyros allowed */
    double w[3], kbest[3], excess, wexcess;
    for (int j = 0; j < a->n_var; j++)
        w[j] = a->lo[j];
    arw_of_w(a, w, kbest);
    st = evaluate_all(a, kbest, 0, &excess, &wexcess);
    if (st != ARW_OK)
        return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
    memset(&a->opt, 0, sizeof a->opt);
    a->opt.kkt_residual = NAN;
    a->opt.duality_gap = NAN;
    if (excess > VIOLATION_TOL) {
        memcpy(a->arw, kbest, sizeof a->arw);
        a->total_cost = cost_of_w(a, w);
        a->feasible = 0;
        a->opt.certified = 1;
        a->opt.guarantee = ARW_ALLOC_INFEASIBLE;
        a->opt.max_violation = excess;
        snprintf(a->opt.method, sizeof a->opt.method, "the best gyros allowed fail a requirement");
        return results(a, kbest, kbest);
    }
    int all_fixed = 1;
    for (int j = 0; j < a->n_var; j++)
        all_fixed = all_fixed && a->lo[j] == a->hi[j];
    free(a->lambda);
    a->lambda = calloc(a->n_pts + 1, sizeof *a->lambda);
    if (!a->lambda)
        return fail(a, ARW_ERR_NO_MEMORY, "out of memory for the multipliers");
    double best_w[3], best_cost = INFINITY, best_kkt = NAN, best_gap = NAN;
    int certified = 0, have_ok = 0, n_attempts = 0;
    if (all_fixed) { /* one point: the best gyros allowed */
        st = onto_limits(a, w, &excess);
        if (st != ARW_OK)
            return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
        memcpy(best_w, w, sizeof w);
        best_cost = cost_of_w(a, w);
        certified = 1;
        best_kkt = 0.0;
        best_gap = 0.0;
        snprintf(a->opt.method, sizeof a->opt.method, "every ARW fixed by its bounds or free");
    }
    /* start where every limit is met with room: the best gyros scaled until
     * the worst requirement is at about half its limit (statistics grow like
     * sqrt(u)) */
    double lift = 2.0 * (log(0.5) - log1p(fmax(excess, -1.0 + 1e-300)));
    double start[3];
    for (int j = 0; j < a->n_var; j++)
        start[j] = fmin(a->hi[j], a->lo[j] + fmax(0.0, lift));
    static const struct {
        nlopt_algorithm alg;
        int polish, warm;
        const char *name;
    } plan[] = {
        {NLOPT_LD_SLSQP, 0, 0, "SLSQP"},
        {NLOPT_LD_SLSQP, 0, 1, "SLSQP restarted"},
        {NLOPT_LD_SLSQP, 0, 1, "SLSQP restarted twice"},
        {NLOPT_LD_CCSAQ, 1, 0, "CCSA and SLSQP"},
        {NLOPT_LD_SLSQP, 0, 1, "CCSA and SLSQP restarted"},
        {NLOPT_LD_CCSAQ, 0, 0, "CCSA"},
    };
    for (size_t p = 0; !certified && p < sizeof plan / sizeof plan[0]; p++) {
        if (plan[p].warm)
            memcpy(w, isfinite(best_cost) ? best_w : start, sizeof w);
        else
            memcpy(w, start, sizeof w);
        a->attempt_note[0] = '\0';
        n_attempts++;
        if (attempt(a, plan[p].alg, plan[p].polish, w, &st) != 0) {
            if (st != ARW_OK)
                return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
            continue;
        }
        st = onto_limits(a, w, &excess);
        if (st != ARW_OK)
            return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
        if (!(excess <= FEASIBLE_TOL))
            continue;
        double *lam = realloc(a->lambda, (a->n_pts + 1) * sizeof *lam);
        if (!lam)
            return fail(a, ARW_ERR_NO_MEMORY, "out of memory for the multipliers");
        a->lambda = lam;
        double kkt, gap;
        st = certify(a, w, convex, a->lambda, &kkt, &gap);
        if (st == ARW_OK)
            st = polish(a, w, a->lambda);
        if (st == ARW_OK)
            st = onto_limits(a, w, &excess);
        if (st == ARW_OK && !(excess <= FEASIBLE_TOL))
            continue;
        if (st == ARW_OK)
            st = certify(a, w, convex, a->lambda, &kkt, &gap);
        if (st != ARW_OK)
            return fail(a, st, "checking optimality: %s", arw_status_to_string(st));
        double cost = cost_of_w(a, w);
        /* certified: within the tolerances; the search stops at once only
         * when the point is at round-off (then it does not depend on the
         * path, or on the cost's scale), else the next method may do better */
        double tol_scale = a->refuse_certificates ? -1.0 : 1.0;
        int ok = kkt <= tol_scale * ARW_ALLOC_KKT_TOL && (!convex || gap <= tol_scale * ARW_ALLOC_GAP_TOL);
        int sharp = ok && kkt <= 1e-10 && (!convex || gap <= 1e-10);
        int better = ok ? (!have_ok || (convex ? gap < best_gap : kkt < best_kkt)) : (!have_ok && cost < best_cost);
        if (better) {
            memcpy(best_w, w, sizeof w);
            best_cost = cost;
            best_kkt = kkt;
            best_gap = gap;
            snprintf(a->opt.method, sizeof a->opt.method,
                     "%s (NLopt) on the geometric program in ln K^2, Newton-polished; %s",
                     plan[p].name, convex ? "KKT and dual bound" : "KKT");
        }
        have_ok = have_ok || ok;
        if (sharp)
            break;
    }
    certified = certified || have_ok;
    if (!certified) {
        if (!isfinite(best_cost))
            return fail(a, ARW_ERR_NUMERICAL,
                        "no allocation could be certified: %d solver starts found no point that "
                        "meets every limit%s%s; nothing is reported as an optimum (limits or "
                        "bounds many orders of magnitude apart can cause this)",
                        n_attempts, a->attempt_note[0] ? ": " : "", a->attempt_note);
        char gap_text[96] = "";
        if (convex)
            snprintf(gap_text, sizeof gap_text, " and is proved within %.2g of the least cost (needed %.0g)",
                     best_gap, ARW_ALLOC_GAP_TOL);
        return fail(a, ARW_ERR_NUMERICAL,
                    "no allocation could be certified as the least cost: the best found (cost %.6g) "
                    "meets the optimality conditions to %.2g (needed %.0g)%s after %d solver starts; "
                    "nothing is reported as an optimum (limits or bounds many orders of magnitude "
                    "apart can cause this)",
                    best_cost, best_kkt, ARW_ALLOC_KKT_TOL, gap_text, n_attempts);
    }
    memcpy(w, best_w, sizeof w);
    st = onto_limits(a, w, &excess); /* the worst values at the answer */
    if (st != ARW_OK)
        return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
    arw_of_w(a, w, a->arw);
    a->total_cost = cost_of_w(a, w);
    a->feasible = 1;
    if (all_fixed) {
        for (size_t k = 0; k < a->n_pts; k++)
            a->lambda[k] = 0.0;
    } else {
        st = certify(a, w, convex, a->lambda, &best_kkt, &best_gap);
        if (st != ARW_OK)
            return fail(a, st, "checking optimality: %s", arw_status_to_string(st));
    }
    a->opt.certified = 1;
    a->opt.guarantee = convex ? ARW_ALLOC_GLOBAL : ARW_ALLOC_LOCAL;
    a->opt.kkt_residual = best_kkt;
    a->opt.duality_gap = convex ? best_gap : NAN;
    a->opt.max_violation = excess;
    return results(a, a->arw, kbest);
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
        arw_status sc = seed_points(a);
        return sc != ARW_OK ? sc : run_catalog(a);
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
    arw_status st = run_power(a);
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
