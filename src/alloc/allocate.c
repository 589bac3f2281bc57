/*
 * allocate.c - the least-cost per-axis ARW that meets every requirement
 * (power-law costs), with NLopt's SLSQP.
 *
 * Variables: one per group of tied axes (same_for), w = ln(u / U0), u = K^2
 * in rad^2/s, U0 = the first axis's reference ARW squared.  Then
 *   cost  = sum_i c_ref,i (K_ref,i^2 / U0)^(p_i/2) exp(-p_i w_g(i) / 2)      convex
 *   sigma and DRMS limits:  sum_i a_i exp(w_g(i)) <= 1,  a_i = U0 k^2 S_i / L^2   convex
 * (DESIGN.md fact 1: variances are linear in u).  CEP limits use
 * (r_p(P(u)) / L)^2 <= 1 with the exact radius and its gradient
 * (statistics.h); that set need not be convex.
 *
 * Windows: the exchange method - sample each window, solve, add every
 * window's worst time (arw_requirement_worst) while one is violated.
 */
#include "arwalloc/allocate.h"

#include <math.h>
#include <nlopt.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "alloc/allocate_internal.h"
#include "alloc/evaluate_internal.h"
#include "arwalloc/statistics.h"
#include "model/model_internal.h"

#define MAX_EXCHANGE_ROUNDS 30
#define VIOLATION_TOL 1e-9   /* relative, for a window's worst time */
#define BINDING_TOL 1e-6     /* relative margin below which a limit binds */
#define POSTCHECK_TOL 1e-6   /* closed against exact */
#define WINDOW_SEED_STEP_S 5070.0 /* a Schuler period */

typedef struct {
    arw_model closed, exact;
    arw_attitude_history *h;
    int constant;      /* the history holds one attitude, c_bn */
    double c_bn[3][3];
    const arw_requirement_set *reqs;
    /* built at run: the closed pass with checkpoints (a varying attitude),
     * and each window's sensitivities at its grid times (NULL otherwise) */
    arw__history_eval *ev;
    double (**grid)[ARW_MOMENT_COUNT][3];
} mission;

/* One constraint: requirement r of mission m at time t, with the
 * sensitivities there. */
typedef struct {
    size_t m, r;
    double t;
    double s[ARW_MOMENT_COUNT][3];
} point;

struct arw_allocator {
    mission *missions;
    size_t n_missions;
    const arw_cost_model *cost;
    /* solution */
    int ran, feasible;
    double arw[3], total_cost, kkt_residual;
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
    char errmsg[512];
};

static arw_status fail(arw_allocator *a, arw_status st, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(a->errmsg, sizeof a->errmsg, fmt, ap);
    va_end(ap);
    return st;
}

arw_allocator *arw_allocator_create(void)
{
    return calloc(1, sizeof(arw_allocator));
}

/* The run-time caches of a mission (they point into the mission). */
static void mission_drop_caches(mission *ms)
{
    arw__history_eval_destroy(ms->ev);
    ms->ev = NULL;
    if (ms->grid) {
        for (size_t r = 0; r < arw_requirements_count(ms->reqs); r++)
            free(ms->grid[r]);
        free(ms->grid);
        ms->grid = NULL;
    }
}

void arw_allocator_destroy(arw_allocator *a)
{
    if (!a)
        return;
    for (size_t i = 0; i < a->n_missions; i++) {
        mission_drop_caches(&a->missions[i]);
        arw_history_destroy(a->missions[i].h);
    }
    free(a->missions);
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
    memset(&m, 0, sizeof m);
    arw_status st = arw_model_init(&m.closed, ARW_MODEL_CLOSED, earth, latitude_rad);
    if (st == ARW_OK)
        st = arw_model_init(&m.exact, ARW_MODEL_EXACT, earth, latitude_rad);
    if (st != ARW_OK)
        return fail(a, st, "mission %zu: %s", a->n_missions, arw_status_to_string(st));
    char err[256];
    st = arw_requirements_check_duration(reqs, arw_history_duration_s(h), "requirements", err,
                                         sizeof err);
    if (st != ARW_OK)
        return fail(a, st, "%s", err);
    m.h = arw_history_copy(h);
    m.constant = arw_history_is_constant(h, m.c_bn);
    for (size_t i = 0; i < a->n_missions; i++) /* the array may move */
        mission_drop_caches(&a->missions[i]);
    mission *grown = realloc(a->missions, (a->n_missions + 1) * sizeof *grown);
    if (!m.h || !grown) {
        arw_history_destroy(m.h);
        if (grown)
            a->missions = grown;
        return fail(a, ARW_ERR_NO_MEMORY, "out of memory adding a mission");
    }
    a->missions = grown;
    m.reqs = reqs;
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
    a->cost = cost;
    a->ran = 0;
    return ARW_OK;
}

/* ---- sensitivities at the constraint points ---- */

static arw_status mission_sensitivities(const mission *ms, int exact, const double *t, size_t n,
                                        double (*s)[ARW_MOMENT_COUNT][3])
{
    const arw_model *m = exact ? &ms->exact : &ms->closed;
    if (ms->constant)
        return arw_model_sensitivity(m, (double (*)[3])ms->c_bn, t, n, s);
    if (!exact && ms->ev)
        return arw__history_eval_sensitivity(ms->ev, t, n, s);
    return arw_model_sensitivity_history(m, ms->h, t, n, s);
}

/* The caches of every mission: the checkpointed closed pass for a varying
 * attitude, then the grid sensitivities of every window (all the windows of
 * a mission in one call). */
static arw_status build_caches(arw_allocator *a)
{
    for (size_t i = 0; i < a->n_missions; i++) {
        mission *ms = &a->missions[i];
        arw_status st = ARW_OK;
        if (!ms->ev && !ms->constant)
            st = arw__history_eval_create(&ms->closed, ms->h, &ms->ev);
        if (st != ARW_OK)
            return st;
        if (ms->grid)
            continue;
        size_t nr = arw_requirements_count(ms->reqs), total = 0;
        ms->grid = calloc(nr ? nr : 1, sizeof *ms->grid);
        if (!ms->grid)
            return ARW_ERR_NO_MEMORY;
        for (size_t r = 0; r < nr; r++) {
            const arw_requirement *req = arw_requirements_get(ms->reqs, r);
            if (req->window)
                total += arw__window_grid(req, NULL);
        }
        if (total == 0)
            continue;
        double *t = malloc(total * sizeof *t);
        double (*s)[ARW_MOMENT_COUNT][3] = malloc(total * sizeof *s);
        st = (!t || !s) ? ARW_ERR_NO_MEMORY : ARW_OK;
        size_t k = 0;
        for (size_t r = 0; st == ARW_OK && r < nr; r++) {
            const arw_requirement *req = arw_requirements_get(ms->reqs, r);
            if (req->window)
                k += arw__window_grid(req, t + k);
        }
        if (st == ARW_OK)
            st = mission_sensitivities(ms, 0, t, total, s);
        k = 0;
        for (size_t r = 0; st == ARW_OK && r < nr; r++) {
            const arw_requirement *req = arw_requirements_get(ms->reqs, r);
            if (!req->window)
                continue;
            size_t n = arw__window_grid(req, NULL);
            ms->grid[r] = malloc(n * sizeof *ms->grid[r]);
            if (!ms->grid[r]) {
                st = ARW_ERR_NO_MEMORY;
                break;
            }
            memcpy(ms->grid[r], s + k, n * sizeof *s);
            k += n;
        }
        free(t);
        free(s);
        if (st != ARW_OK)
            return st;
    }
    return ARW_OK;
}

typedef struct {
    const mission *ms;
    int exact;
} sens_ctx;

static arw_status sens_cb(void *ctx, const double *t, size_t n, double (*s)[ARW_MOMENT_COUNT][3])
{
    const sens_ctx *c = ctx;
    return mission_sensitivities(c->ms, c->exact, t, n, s);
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
        st = mission_sensitivities(&a->missions[m], 0, t, k, s);
        k = 0;
        for (size_t i = from; st == ARW_OK && i < a->n_pts; i++)
            if (a->pts[i].m == m)
                memcpy(a->pts[i].s, s[k++], sizeof a->pts[i].s);
    }
    free(t);
    free(s);
    return st;
}

/* ---- the optimisation problem in w ---- */

static void arw_of_w(const arw_allocator *a, const double *w, double k[3])
{
    for (int i = 0; i < 3; i++)
        k[i] = sqrt(a->u0 * exp(w[a->var_of_axis[i]]));
}

static double objective(unsigned n, const double *w, double *grad, void *data)
{
    const arw_allocator *a = data;
    double f = 0.0;
    for (unsigned j = 0; grad && j < n; j++)
        grad[j] = 0.0;
    for (int i = 0; i < 3; i++) {
        const arw_axis_cost *c = arw_cost_axis(a->cost, i);
        double p = c->exponent, kr2 = c->reference_arw_rad_per_sqrt_s * c->reference_arw_rad_per_sqrt_s;
        /* c_ref (K_ref^2 / u)^(p/2), u = U0 e^w */
        double v = c->reference_cost * exp(0.5 * p * (log(kr2 / a->u0) - w[a->var_of_axis[i]]));
        f += v;
        if (grad)
            grad[a->var_of_axis[i]] += -0.5 * p * v;
    }
    return f;
}

/* g = value^2 / limit^2 - 1 and its gradient in w. */
static arw_status constraint_value(const arw_allocator *a, const point *pt, const double *w,
                                   double *g, double *grad)
{
    const arw_requirement *r = arw_requirements_get(a->missions[pt->m].reqs, pt->r);
    double k[3], u[3];
    arw_of_w(a, w, k);
    for (int i = 0; i < 3; i++)
        u[i] = k[i] * k[i];
    double L2 = r->limit_si * r->limit_si;
    if (grad)
        for (int j = 0; j < a->n_var; j++)
            grad[j] = 0.0;
    if (r->statistic.kind == ARW_STATISTIC_CIRCLE) {
        int cov = r->quantity == ARW_Q_POSITION_HORIZONTAL ? ARW_MOMENT_POSITION_EN : ARW_MOMENT_VELOCITY_EN;
        int e = r->quantity == ARW_Q_POSITION_HORIZONTAL ? ARW_OUT_POSITION_EAST : ARW_OUT_VELOCITY_EAST;
        double P[2][2] = {{0, 0}, {0, 0}}, Pi[3][2][2];
        for (int i = 0; i < 3; i++) {
            Pi[i][0][0] = pt->s[e][i];
            Pi[i][1][1] = pt->s[e + 1][i];
            Pi[i][0][1] = Pi[i][1][0] = pt->s[cov][i];
            for (int x = 0; x < 2; x++)
                for (int y = 0; y < 2; y++)
                    P[x][y] += u[i] * Pi[i][x][y];
        }
        double cmax = sqrt(fmax(P[0][0], 0.0) * fmax(P[1][1], 0.0));
        P[0][1] = P[1][0] = fmax(-cmax, fmin(cmax, P[0][1]));
        if (!(P[0][0] + P[1][1] > 0.0)) { /* t = 0: no error yet */
            *g = -1.0;
            return ARW_OK;
        }
        double rad, dr[2][2];
        arw_status st = arw_stat_circular_radius_grad(P, r->statistic.value, &rad, dr);
        if (st != ARW_OK)
            return st;
        *g = rad * rad / L2 - 1.0;
        if (grad)
            for (int i = 0; i < 3; i++) {
                double d = 0.0; /* dr/du_i */
                for (int x = 0; x < 2; x++)
                    for (int y = 0; y < 2; y++)
                        d += dr[x][y] * Pi[i][x][y];
                grad[a->var_of_axis[i]] += 2.0 * rad / L2 * d * u[i];
            }
        return ARW_OK;
    }
    /* linear in u: value^2 = sum_i u_i q_i */
    double q[3], kk;
    switch (r->statistic.kind) {
    case ARW_STATISTIC_K_SIGMA: kk = r->statistic.value; break;
    case ARW_STATISTIC_DRMS: kk = r->statistic.value; break;
    default: {
        arw_status st = arw_stat_two_sided_quantile(r->statistic.value, &kk);
        if (st != ARW_OK)
            return st;
    }
    }
    static const int outs[ARW_QUANTITY_COUNT][2] = {
        {ARW_OUT_POSITION_EAST, -1}, {ARW_OUT_POSITION_NORTH, -1}, {ARW_OUT_POSITION_EAST, ARW_OUT_POSITION_NORTH},
        {ARW_OUT_VELOCITY_EAST, -1}, {ARW_OUT_VELOCITY_NORTH, -1}, {ARW_OUT_VELOCITY_EAST, ARW_OUT_VELOCITY_NORTH},
        {ARW_OUT_HEADING, -1},       {ARW_OUT_TILT_EAST, -1},      {ARW_OUT_TILT_NORTH, -1}};
    double v = 0.0;
    for (int i = 0; i < 3; i++) {
        q[i] = pt->s[outs[r->quantity][0]][i] + (outs[r->quantity][1] >= 0 ? pt->s[outs[r->quantity][1]][i] : 0.0);
        v += u[i] * q[i];
        if (grad)
            grad[a->var_of_axis[i]] += kk * kk * u[i] * q[i] / L2;
    }
    *g = kk * kk * v / L2 - 1.0;
    return ARW_OK;
}

typedef struct {
    arw_allocator *a;
    arw_status st;
} mc_data;

static void mconstraint(unsigned m, double *result, unsigned n, const double *w, double *grad, void *data)
{
    mc_data *d = data;
    for (unsigned k = 0; k < m; k++) {
        arw_status st = constraint_value(d->a, &d->a->pts[k], w, &result[k], grad ? &grad[k * n] : NULL);
        if (st != ARW_OK) {
            d->st = st;
            result[k] = HUGE_VAL;
        }
    }
}

static arw_status solve_with(arw_allocator *a, nlopt_algorithm alg, double *w)
{
    nlopt_opt opt = nlopt_create(alg, (unsigned)a->n_var);
    if (!opt)
        return fail(a, ARW_ERR_NO_MEMORY, "out of memory creating the optimiser");
    arw_status st = ARW_OK;
    mc_data d = {a, ARW_OK};
    double *tol = calloc(a->n_pts ? a->n_pts : 1, sizeof *tol);
    nlopt_result res = NLOPT_SUCCESS;
    if (!tol) {
        st = fail(a, ARW_ERR_NO_MEMORY, "out of memory for %zu constraints", a->n_pts);
        goto cleanup;
    }
    for (size_t k = 0; k < a->n_pts; k++)
        tol[k] = 1e-12;
    if (nlopt_set_lower_bounds(opt, a->lo) < 0 || nlopt_set_upper_bounds(opt, a->hi) < 0 ||
        nlopt_set_min_objective(opt, objective, a) < 0 ||
        nlopt_add_inequality_mconstraint(opt, (unsigned)a->n_pts, mconstraint, &d, tol) < 0 ||
        nlopt_set_xtol_rel(opt, 1e-10) < 0 || nlopt_set_ftol_rel(opt, 1e-12) < 0 ||
        nlopt_set_maxeval(opt, 2000) < 0) {
        const char *m = nlopt_get_errmsg(opt);
        st = fail(a, ARW_ERR_NUMERICAL, "optimiser set-up failed: %s", m ? m : "unknown");
        goto cleanup;
    }
    double f;
    res = nlopt_optimize(opt, w, &f);
    if (d.st != ARW_OK) {
        st = fail(a, d.st, "a constraint could not be evaluated: %s", arw_status_to_string(d.st));
    } else if (res < 0 && res != NLOPT_ROUNDOFF_LIMITED) {
        const char *m = nlopt_get_errmsg(opt), *r = nlopt_result_to_string(res);
        st = fail(a, ARW_ERR_NUMERICAL, "the optimiser failed: %s%s%s", r ? r : "unknown",
                  m ? ": " : "", m ? m : "");
    } else if (res == NLOPT_ROUNDOFF_LIMITED || res == NLOPT_MAXEVAL_REACHED) {
        const char *r = nlopt_result_to_string(res);
        fail(a, ARW_OK, "warning: the optimiser stopped with %s", r ? r : "a warning");
    }
cleanup:
    free(tol);
    nlopt_destroy(opt);
    return st;
}

/* SLSQP converges fast and to high accuracy; when it fails (its inner
 * least-squares iterations can stall on badly scaled constraints), the
 * conservative CCSA method, which is robust on convex problems, finishes
 * from the same start. */
static arw_status solve(arw_allocator *a, double *w)
{
    double w0[3];
    memcpy(w0, w, sizeof w0);
    arw_status st = solve_with(a, NLOPT_LD_SLSQP, w);
    if (st == ARW_ERR_NUMERICAL) {
        char first[sizeof a->errmsg];
        memcpy(first, a->errmsg, sizeof first);
        memcpy(w, w0, sizeof w0);
        st = solve_with(a, NLOPT_LD_CCSAQ, w);
        if (st == ARW_OK)
            st = solve_with(a, NLOPT_LD_SLSQP, w); /* polish */
        if (st == ARW_ERR_NUMERICAL) {
            memcpy(w, w0, sizeof w0);
            st = solve_with(a, NLOPT_LD_CCSAQ, w);
        }
        if (st == ARW_OK)
            fail(a, ARW_OK, "warning: SLSQP stopped (%.200s); the CCSA method finished", first);
    }
    return st;
}

/* The worst value of every requirement at ARW k and the largest relative
 * excess: over all requirements, or (add) over the windows only, adding
 * each violated window's worst time as a constraint point. */
static arw_status evaluate_all(arw_allocator *a, const double k[3], int add, double *excess,
                               double *window_excess)
{
    *excess = 0.0;
    *window_excess = 0.0;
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
    size_t j = 0;
    for (size_t m = 0; m < a->n_missions; m++) {
        sens_ctx sc = {&a->missions[m], 0};
        for (size_t r = 0; r < arw_requirements_count(a->missions[m].reqs); r++, j++) {
            const arw_requirement *req = arw_requirements_get(a->missions[m].reqs, r);
            double v = -INFINITY, t = 0.0;
            arw_status st = ARW_OK;
            if (req->window) {
                st = arw__requirement_worst_grid(req, sens_cb, &sc, k, a->missions[m].grid[r], &v, &t);
            } else { /* the listed times are constraint points already */
                for (size_t q = 0; st == ARW_OK && q < from; q++)
                    if (a->pts[q].m == m && a->pts[q].r == r) {
                        double x;
                        st = arw_requirement_value(req, a->pts[q].s, k, &x);
                        if (x > v) {
                            v = x;
                            t = a->pts[q].t;
                        }
                    }
            }
            if (st != ARW_OK)
                return st;
            a->worst_v[j] = v;
            a->worst_t[j] = t;
            double ex = v / req->limit_si - 1.0;
            *excess = fmax(*excess, ex);
            if (req->window)
                *window_excess = fmax(*window_excess, ex);
            if (add && req->window && ex > VIOLATION_TOL) {
                st = add_point(a, m, r, t);
                if (st != ARW_OK)
                    return st;
            }
        }
    }
    a->worst_valid = 1;
    a->worst_scale = 1.0;
    return a->n_pts > from ? fill_points(a, from) : ARW_OK;
}

/* Multipliers at w: active constraint points (g > -ACTIVE_TOL) and bounds,
 * non-negative least squares on grad f + sum lambda grad g = 0 (active-set
 * iterations; a handful of columns in at most 3 dimensions). */
#define ACTIVE_TOL 1e-7
static arw_status multipliers(arw_allocator *a, const double *w, double *lambda_pt, double *residual)
{
    int n = a->n_var;
    size_t cap = a->n_pts + 6;
    double (*col)[3] = malloc(cap * sizeof *col);
    size_t *which = malloc(cap * sizeof *which); /* point index, or SIZE_MAX - bound */
    double *lam = calloc(cap, sizeof *lam);
    int *on = calloc(cap, sizeof *on);
    arw_status st = (!col || !which || !lam || !on) ? ARW_ERR_NO_MEMORY : ARW_OK;
    double gf[3] = {0};
    size_t nc = 0;
    if (st == ARW_OK) {
        objective((unsigned)n, w, gf, a);
        for (size_t k = 0; st == ARW_OK && k < a->n_pts; k++) {
            double g, gr[3];
            st = constraint_value(a, &a->pts[k], w, &g, gr);
            lambda_pt[k] = 0.0;
            if (st == ARW_OK && g > -ACTIVE_TOL) {
                memcpy(col[nc], gr, sizeof gr);
                which[nc++] = k;
            }
        }
        for (int j = 0; j < n; j++) {
            double range = fmax(1.0, fabs(a->hi[j] - a->lo[j]));
            if (w[j] - a->lo[j] <= 1e-9 * range) {
                memset(col[nc], 0, sizeof col[nc]);
                col[nc][j] = -1.0;
                which[nc++] = SIZE_MAX - (size_t)j;
            } else if (a->hi[j] - w[j] <= 1e-9 * range) {
                memset(col[nc], 0, sizeof col[nc]);
                col[nc][j] = 1.0;
                which[nc++] = SIZE_MAX - (size_t)j;
            }
        }
    }
    /* active-set NNLS: minimise |gf + C lam| over lam >= 0 */
    for (size_t c = 0; c < nc; c++)
        on[c] = 1;
    for (int iter = 0; st == ARW_OK && iter < 50; iter++) {
        /* least squares on the columns that are on: normal equations, at most
         * n independent columns matter; solve by Gram-Schmidt-free small
         * normal equations with a ridge for dependent columns */
        size_t m = 0, idx[64];
        for (size_t c = 0; c < nc && m < 64; c++)
            if (on[c])
                idx[m++] = c;
        double G[64][64], b[64];
        for (size_t p = 0; p < m; p++) {
            b[p] = 0.0;
            for (int j = 0; j < n; j++)
                b[p] -= col[idx[p]][j] * gf[j];
            for (size_t q = 0; q < m; q++) {
                double v = 0.0;
                for (int j = 0; j < n; j++)
                    v += col[idx[p]][j] * col[idx[q]][j];
                G[p][q] = v + (p == q ? 1e-14 : 0.0);
            }
        }
        /* Gaussian elimination with partial pivoting */
        for (size_t p = 0; p < m; p++) {
            size_t piv = p;
            for (size_t q = p + 1; q < m; q++)
                if (fabs(G[q][p]) > fabs(G[piv][p]))
                    piv = q;
            for (size_t q = 0; q < m; q++) {
                double t = G[p][q];
                G[p][q] = G[piv][q];
                G[piv][q] = t;
            }
            double t = b[p];
            b[p] = b[piv];
            b[piv] = t;
            for (size_t q = p + 1; q < m; q++) {
                double f = G[q][p] / G[p][p];
                for (size_t r2 = p; r2 < m; r2++)
                    G[q][r2] -= f * G[p][r2];
                b[q] -= f * b[p];
            }
        }
        for (size_t p = m; p-- > 0;) {
            double v = b[p];
            for (size_t q = p + 1; q < m; q++)
                v -= G[p][q] * lam[idx[q]];
            lam[idx[p]] = v / G[p][p];
        }
        int neg = 0;
        for (size_t p = 0; p < m; p++)
            if (lam[idx[p]] < 0.0) {
                on[idx[p]] = 0;
                lam[idx[p]] = 0.0;
                neg = 1;
            }
        if (!neg)
            break;
    }
    if (st == ARW_OK) {
        double r[3], nf = 0.0, nr = 0.0;
        for (int j = 0; j < n; j++) {
            r[j] = gf[j];
            for (size_t c = 0; c < nc; c++)
                if (on[c])
                    r[j] += lam[c] * col[c][j];
            nf += gf[j] * gf[j];
            nr += r[j] * r[j];
        }
        *residual = sqrt(nr) / fmax(sqrt(nf), 1e-300);
        for (size_t c = 0; c < nc; c++)
            if (on[c] && which[c] < a->n_pts)
                lambda_pt[which[c]] = lam[c];
    }
    free(col);
    free(which);
    free(lam);
    free(on);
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
        sens_ctx sc = {&a->missions[m], 0}, se = {&a->missions[m], 1};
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
                st = arw__requirement_worst_grid(req, sens_cb, &sc, k, a->missions[m].grid[r],
                                                 &o->predicted_si, &o->worst_time_s);
            }
            double tb;
            if (st == ARW_OK && !a->feasible) /* only an infeasible run reports it */
                st = arw__requirement_worst_grid(req, sens_cb, &sc, kbest, a->missions[m].grid[r],
                                                 &o->best_si, &tb);
            tw[r] = o->worst_time_s;
            o->margin_percent = 100.0 * (o->limit_si - o->predicted_si) / o->limit_si;
            for (size_t q = 0; a->feasible && a->lambda && q < a->n_pts; q++)
                if (a->pts[q].m == m && a->pts[q].r == r)
                    o->multiplier += a->lambda[q];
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
    arw_status st = ARW_OK;
    for (size_t m = 0; st == ARW_OK && m < a->n_missions; m++)
        for (size_t r = 0; st == ARW_OK && r < arw_requirements_count(a->missions[m].reqs); r++) {
            const arw_requirement *req = arw_requirements_get(a->missions[m].reqs, r);
            if (!req->window) {
                for (size_t k = 0; st == ARW_OK && k < req->time_count; k++)
                    st = add_point(a, m, r, req->times_s[k]);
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
    qsort(cb, m, sizeof *cb, cmp_combo);
    arw_status st = ARW_OK;
    int found = 0;
    a->n_alt = 0;
    double best_k[3] = {INFINITY, INFINITY, INFINITY};
    for (size_t q = 0; q < m && st == ARW_OK && a->n_alt < ARW_ALLOC_MAX_ALTERNATIVES; q++) {
        double k[3], excess;
        for (int i = 0; i < 3; i++) {
            k[i] = c[i]->grades[cb[q].g[i]].arw_rad_per_sqrt_s;
            best_k[i] = fmin(best_k[i], k[i]);
        }
        double wex;
        st = evaluate_all(a, k, 0, &excess, &wex);
        if (st != ARW_OK || excess > 0.0)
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
    /* the best gyros the catalogs offer (the smallest ARW of each axis),
     * for an infeasible run */
    double best_cost = 0.0;
    for (int i = 0; i < 3; i++) {
        size_t bg = 0;
        for (size_t g = 1; g < c[i]->grade_count; g++)
            if (c[i]->grades[g].arw_rad_per_sqrt_s < c[i]->grades[bg].arw_rad_per_sqrt_s)
                bg = g;
        best_k[i] = c[i]->grades[bg].arw_rad_per_sqrt_s;
        best_cost += c[i]->grades[bg].cost;
    }
    free(cb);
    if (st != ARW_OK)
        return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
    if (m == 0)
        return fail(a, ARW_ERR_OUT_OF_RANGE, "no grade combination lies within the ARW bounds");
    a->feasible = found;
    if (!found) {
        memcpy(a->arw, best_k, sizeof a->arw);
        a->total_cost = best_cost;
    }
    double ex, wex; /* the worst values at the chosen gyros, for the report */
    st = evaluate_all(a, a->arw, 0, &ex, &wex);
    if (st == ARW_OK)
        st = results(a, a->arw, best_k);
    a->ran = st == ARW_OK;
    return st;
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
    const arw_axis_cost *c0 = arw_cost_axis(a->cost, 0);
    a->u0 = c0->reference_arw_rad_per_sqrt_s * c0->reference_arw_rad_per_sqrt_s;
    for (int j = 0; j < a->n_var; j++) {
        a->lo[j] = -HUGE_VAL;
        a->hi[j] = HUGE_VAL;
    }
    for (int i = 0; i < 3; i++) {
        const arw_axis_cost *c = arw_cost_axis(a->cost, i);
        double kmin = c->bounds_rad_per_sqrt_s[0], kmax = c->bounds_rad_per_sqrt_s[1];
        if (!(kmin > 0.0))
            kmin = ARW_ALLOC_DEFAULT_MIN_DEG_PER_SQRT_H * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S;
        if (!isfinite(kmax))
            kmax = ARW_ALLOC_DEFAULT_MAX_DEG_PER_SQRT_H * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S;
        int j = a->var_of_axis[i];
        a->lo[j] = fmax(a->lo[j], log(kmin * kmin / a->u0));
        a->hi[j] = fmin(a->hi[j], log(kmax * kmax / a->u0));
    }
    for (int j = 0; j < a->n_var; j++)
        if (!(a->lo[j] <= a->hi[j]))
            return fail(a, ARW_ERR_OUT_OF_RANGE, "tied axes have bounds that do not overlap");
    arw_status st = seed_points(a);
    if (st != ARW_OK)
        return st;
    /* feasible at all?  the best gyros allowed */
    double w[3], kbest[3], excess;
    for (int j = 0; j < a->n_var; j++)
        w[j] = a->lo[j];
    arw_of_w(a, w, kbest);
    double wexcess;
    st = evaluate_all(a, kbest, 0, &excess, &wexcess);
    if (st != ARW_OK)
        return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
    if (excess > VIOLATION_TOL) {
        memcpy(a->arw, kbest, sizeof a->arw);
        a->total_cost = objective((unsigned)a->n_var, w, NULL, a);
        a->feasible = 0;
        st = results(a, kbest, kbest);
        a->ran = st == ARW_OK;
        return st;
    }
    /* start from the best gyros (feasible), then exchange window points */
    /* start where every limit is met with room: the best gyros scaled
     * until the worst requirement is at about half its limit (variances are
     * homogeneous of degree 1 in u) */
    double lift = -log(fmax(excess + 1.0, 1e-300)) + log(0.25);
    for (int j = 0; j < a->n_var; j++)
        w[j] = fmin(a->hi[j], a->lo[j] + fmax(0.0, lift));
    for (int round = 0; round < MAX_EXCHANGE_ROUNDS; round++) {
        st = solve(a, w);
        if (st != ARW_OK)
            return st;
        double k[3];
        arw_of_w(a, w, k);
        st = evaluate_all(a, k, 1, &excess, &wexcess);
        if (st != ARW_OK)
            return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
        if (wexcess <= VIOLATION_TOL)
            break;
        if (round + 1 == MAX_EXCHANGE_ROUNDS)
            return fail(a, ARW_ERR_NUMERICAL, "the window constraints did not settle in %d rounds",
                        MAX_EXCHANGE_ROUNDS);
    }
    /* The optimiser meets its constraints to its own tolerance.  Every
     * statistic scales like K (variances are linear in K^2), so dividing all
     * ARW by 1 + excess meets every limit exactly at a cost change of the
     * same relative order. */
    if (excess > 0.0) {
        double shift = 2.0 * log1p(excess);
        for (int j = 0; j < a->n_var; j++) {
            if (w[j] - shift < a->lo[j])
                a->worst_valid = 0; /* not a common factor: evaluate again */
            w[j] = fmax(a->lo[j], w[j] - shift);
        }
        a->worst_scale = 1.0 / (1.0 + excess);
    }
    arw_of_w(a, w, a->arw);
    a->total_cost = objective((unsigned)a->n_var, w, NULL, a);
    a->feasible = 1;
    free(a->lambda);
    a->lambda = malloc((a->n_pts ? a->n_pts : 1) * sizeof *a->lambda);
    if (!a->lambda)
        return fail(a, ARW_ERR_NO_MEMORY, "out of memory for the multipliers");
    st = multipliers(a, w, a->lambda, &a->kkt_residual);
    if (st != ARW_OK)
        return fail(a, st, "computing the multipliers: %s", arw_status_to_string(st));
    st = results(a, a->arw, kbest);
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

double arw_allocator_kkt_residual(const arw_allocator *a)
{
    return a && a->ran && a->feasible && !a->catalog ? a->kkt_residual : NAN;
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

void arw__allocator_set_postcheck_tol(arw_allocator *a, double rel_tol)
{
    if (a)
        a->postcheck_tol = rel_tol;
}

const char *arw_allocator_errmsg(const arw_allocator *a)
{
    return a ? a->errmsg : "no allocator";
}
