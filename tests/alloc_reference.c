/* alloc_reference.c - the independent solver of tests/alloc_reference.h. */
#include "alloc_reference.h"
#include "model/model_internal.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define KU ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S
#define MAX_PEAKS 8        /* refined local maxima per window and evaluation */
#define PEAK_WINDOW 0.01   /* refine sampled maxima within 1 % of the largest */
#define REFINE_POINTS 20   /* interior points per side and level */
#define REFINE_LEVELS 2
#define ADD_TOL 1e-13      /* ln(value / limit) above which a sample joins the working set */
#define GAP_EPS 1e-12      /* barrier: m / t at the end (ln cost) */
#define MAX_ROUNDS 8       /* refinement rounds */
#define MAX_CUTS 400       /* cutting-plane rounds per solve */
#define RHO_N 64           /* CEP bound table */

typedef double sens_t[ARW_MOMENT_COUNT][3];

typedef struct {
    size_t n, cap;
    double *t;
    sens_t *s;
} extra_list;

typedef struct {
    const arw_requirement *r;
    size_t mission, index;
    double limit;
    int cep;
    double k2;          /* linear statistics: value^2 = k2 sum_i u_i (S_out0 + S_out1) */
    int out0, out1;     /* out1 < 0: one output */
    int e, n, cov;      /* CEP moments */
    double rho[RHO_N + 1]; /* CEP: r(diag(1, k / RHO_N)), for bounds (see cep_bounds) */
    int window;
    size_t i0, i1;      /* window: samples i0..i1 */
    size_t *idx, nidx;  /* listed times: sample indices */
    extra_list ex;      /* refined peak times added by the solver */
} rreq;

typedef struct {
    arw_model model;
    const arw_history *h;
    int constant;
    double c_bn[3][3];
    double duration;
    size_t n;
    double *t;
    sens_t *s;
    unsigned char *kink;
    double step;
} rmission;

struct ref_problem {
    size_t nm;
    rmission *m;
    size_t nr;
    rreq *q;
    int have_cost;
    int group[3], nvar, var_of_axis[3];
    double kmin[3], kmax[3];     /* per axis */
    double lo[3], hi[3], mid[3]; /* per variable: x = ln u - mid */
    int fixed[3];
    double lc[3], pw[3];         /* per axis: cost term exp(lc - pw ln K) */
    int has_term[3];
    long newton;
    int no_refine;
    char err[256];
};

static int set_err(ref_problem *p, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(p->err, sizeof p->err, fmt, ap);
    va_end(ap);
    return -1;
}

const char *ref_errmsg(const ref_problem *p)
{
    return p ? p->err : "no problem";
}

/* ---- statistics (own formulas) ---- */

/* k with erf(k / sqrt 2) = p, by bisection on erf / erfc. */
static double two_sided_quantile(double prob)
{
    double a = 0.0, b = 40.0;
    for (int it = 0; it < 2000; it++) {
        double m = 0.5 * (a + b);
        if (m <= a || m >= b)
            break;
        int below = prob <= 0.5 ? erf(m / sqrt(2.0)) < prob : erfc(m / sqrt(2.0)) > 1.0 - prob;
        if (below)
            a = m;
        else
            b = m;
    }
    return 0.5 * (a + b);
}

static int set_requirement(rreq *q, const arw_requirement *r)
{
    q->r = r;
    q->limit = r->limit_si;
    q->cep = 0;
    q->out1 = -1;
    q->window = r->window;
    switch (r->quantity) {
    case ARW_Q_POSITION_EAST: q->out0 = ARW_OUT_POSITION_EAST; break;
    case ARW_Q_POSITION_NORTH: q->out0 = ARW_OUT_POSITION_NORTH; break;
    case ARW_Q_VELOCITY_EAST: q->out0 = ARW_OUT_VELOCITY_EAST; break;
    case ARW_Q_VELOCITY_NORTH: q->out0 = ARW_OUT_VELOCITY_NORTH; break;
    case ARW_Q_HEADING: q->out0 = ARW_OUT_HEADING; break;
    case ARW_Q_TILT_EAST: q->out0 = ARW_OUT_TILT_EAST; break;
    case ARW_Q_TILT_NORTH: q->out0 = ARW_OUT_TILT_NORTH; break;
    case ARW_Q_POSITION_HORIZONTAL:
        q->out0 = ARW_OUT_POSITION_EAST;
        q->out1 = ARW_OUT_POSITION_NORTH;
        q->cov = ARW_MOMENT_POSITION_EN;
        break;
    case ARW_Q_VELOCITY_HORIZONTAL:
        q->out0 = ARW_OUT_VELOCITY_EAST;
        q->out1 = ARW_OUT_VELOCITY_NORTH;
        q->cov = ARW_MOMENT_VELOCITY_EN;
        break;
    default: return -1;
    }
    double k;
    switch (r->statistic.kind) {
    case ARW_STATISTIC_K_SIGMA:
    case ARW_STATISTIC_DRMS: k = r->statistic.value; break;
    case ARW_STATISTIC_PROBABILITY: k = two_sided_quantile(r->statistic.value); break;
    case ARW_STATISTIC_CIRCLE:
        q->cep = 1;
        q->e = q->out0;
        q->n = q->out1;
        /* r(P) = sqrt(l1) rho(l2 / l1), rho increasing (the radius grows
         * with the covariance): tabulated, it brackets r cheaply */
        for (int i = 0; i <= RHO_N; i++) {
            double pc[2][2] = {{1.0, 0.0}, {0.0, (double)i / RHO_N}};
            if (arw_stat_circular_radius(pc, r->statistic.value, &q->rho[i]) != ARW_OK)
                return -1;
        }
        k = 0.0;
        break;
    default: return -1;
    }
    q->k2 = k * k;
    return 0;
}

/* sum_i u_i (S_out0 + S_out1)_i: the variance behind a linear statistic,
 * the trace for a CEP. */
static double req_var(const rreq *q, sens_t s, const double u[3])
{
    double v = 0.0;
    for (int i = 0; i < 3; i++)
        v += u[i] * (s[q->out0][i] + (q->out1 >= 0 ? s[q->out1][i] : 0.0));
    return fmax(v, 0.0);
}

/* lo <= CEP radius <= hi, from the eigenvalues and the table */
static void cep_bounds(const rreq *q, sens_t s, const double u[3], double *lo, double *hi)
{
    double a = 0.0, b = 0.0, c = 0.0;
    for (int i = 0; i < 3; i++) {
        a += u[i] * s[q->e][i];
        b += u[i] * s[q->n][i];
        c += u[i] * s[q->cov][i];
    }
    a = fmax(a, 0.0);
    b = fmax(b, 0.0);
    double m = 0.5 * (a + b), d = hypot(0.5 * (a - b), c);
    double l1 = m + d, l2 = fmax(0.0, m - d);
    if (!(l1 > 0.0)) {
        *lo = *hi = 0.0;
        return;
    }
    double x = fmin(1.0, l2 / l1) * RHO_N;
    int i = (int)floor(x);
    if (i >= RHO_N)
        i = RHO_N - 1;
    double sq = sqrt(l1);
    *lo = (1.0 - 1e-9) * sq * q->rho[i];
    *hi = (1.0 + 1e-9) * sq * q->rho[i + 1];
}

static double req_value(const rreq *q, sens_t s, const double u[3], const double k[3])
{
    if (!q->cep)
        return sqrt(q->k2 * req_var(q, s, u));
    double v = NAN;
    if (arw_requirement_value(q->r, s, k, &v) != ARW_OK)
        return NAN;
    return v;
}

/* ---- construction ---- */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static size_t find_time(const rmission *m, double t)
{
    size_t a = 0, b = m->n;
    while (a < b) {
        size_t c = a + (b - a) / 2;
        if (m->t[c] < t)
            a = c + 1;
        else
            b = c;
    }
    return a;
}

void ref_destroy(ref_problem *p)
{
    if (!p)
        return;
    for (size_t i = 0; i < p->nm; i++) {
        free(p->m[i].t);
        free(p->m[i].s);
        free(p->m[i].kink);
    }
    for (size_t k = 0; k < p->nr; k++) {
        free(p->q[k].idx);
        free(p->q[k].ex.t);
        free(p->q[k].ex.s);
    }
    free(p->m);
    free(p->q);
    free(p);
}

static int mission_sens(const rmission *m, const double *t, size_t n, sens_t *s)
{
    if (n == 0)
        return 0;
    arw_status st = m->constant ? arw_model_sensitivity(&m->model, (double (*)[3])m->c_bn, t, n, s)
                                : arw_model_sensitivity_history(&m->model, m->h, t, n, s);
    return st == ARW_OK ? 0 : -1;
}

ref_problem *ref_create(const ref_mission_spec *spec, size_t nm, char *err, size_t err_size)
{
    ref_problem *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    p->nm = nm;
    p->m = calloc(nm, sizeof *p->m);
    for (size_t i = 0; i < nm; i++)
        p->nr += arw_requirements_count(spec[i].reqs);
    p->q = calloc(p->nr ? p->nr : 1, sizeof *p->q);
    if (!p->m || !p->q) {
        snprintf(err, err_size, "out of memory");
        ref_destroy(p);
        return NULL;
    }
    size_t k = 0;
    for (size_t i = 0; i < nm; i++) {
        rmission *m = &p->m[i];
        const ref_mission_spec *ms = &spec[i];
        if (arw__model_init(&m->model, ARW_MODEL_CLOSED, NULL, ms->latitude_rad) != ARW_OK) {
            snprintf(err, err_size, "mission %zu: model init failed", i);
            ref_destroy(p);
            return NULL;
        }
        m->h = ms->history;
        m->constant = ms->constant;
        memcpy(m->c_bn, ms->c_bn, sizeof m->c_bn);
        m->duration = ms->duration_s;
        m->step = ms->step_s;
        /* every time: listed, window ends, window grids, kinks in windows */
        size_t nreq = arw_requirements_count(ms->reqs), cap = 16, n = 0;
        for (size_t r = 0; r < nreq; r++) {
            const arw_requirement *q = arw_requirements_get(ms->reqs, r);
            cap += q->window ? (size_t)ceil((q->window_s[1] - q->window_s[0]) / m->step) + 2 + ms->n_kinks
                             : q->time_count;
        }
        double *t = malloc(cap * sizeof *t);
        if (!t) {
            snprintf(err, err_size, "out of memory");
            ref_destroy(p);
            return NULL;
        }
        for (size_t r = 0; r < nreq; r++) {
            const arw_requirement *q = arw_requirements_get(ms->reqs, r);
            if (!q->window) {
                for (size_t j = 0; j < q->time_count; j++)
                    t[n++] = q->times_s[j];
                continue;
            }
            double t0 = q->window_s[0], t1 = q->window_s[1];
            t[n++] = t0;
            for (size_t j = 1;; j++) {
                double x = t0 + (double)j * m->step;
                if (x >= t1)
                    break;
                t[n++] = x;
            }
            t[n++] = t1;
            for (size_t j = 0; j < ms->n_kinks; j++)
                if (ms->kinks_s[j] > t0 && ms->kinks_s[j] < t1)
                    t[n++] = ms->kinks_s[j];
        }
        qsort(t, n, sizeof *t, cmp_double);
        size_t u = 0;
        for (size_t j = 0; j < n; j++)
            if (u == 0 || t[j] != t[u - 1])
                t[u++] = t[j];
        m->n = u;
        m->t = t;
        m->s = malloc((u ? u : 1) * sizeof *m->s);
        m->kink = calloc(u ? u : 1, 1);
        if (!m->s || !m->kink || mission_sens(m, m->t, m->n, m->s) != 0) {
            snprintf(err, err_size, "mission %zu: sensitivities failed", i);
            ref_destroy(p);
            return NULL;
        }
        for (size_t j = 0; j < ms->n_kinks; j++) {
            size_t a = find_time(m, ms->kinks_s[j]);
            if (a < m->n && m->t[a] == ms->kinks_s[j])
                m->kink[a] = 1;
        }
        for (size_t r = 0; r < nreq; r++, k++) {
            rreq *q = &p->q[k];
            const arw_requirement *rq = arw_requirements_get(ms->reqs, r);
            q->mission = i;
            q->index = r;
            if (set_requirement(q, rq) != 0) {
                snprintf(err, err_size, "requirement %zu of mission %zu: unknown kind", r, i);
                ref_destroy(p);
                return NULL;
            }
            if (rq->window) {
                q->i0 = find_time(m, rq->window_s[0]);
                q->i1 = find_time(m, rq->window_s[1]);
            } else {
                q->nidx = rq->time_count;
                q->idx = malloc((q->nidx ? q->nidx : 1) * sizeof *q->idx);
                if (!q->idx) {
                    snprintf(err, err_size, "out of memory");
                    ref_destroy(p);
                    return NULL;
                }
                for (size_t j = 0; j < q->nidx; j++)
                    q->idx[j] = find_time(m, rq->times_s[j]);
            }
        }
    }
    if (ref_rebind(p, NULL) != 0) {
        snprintf(err, err_size, "%s", p->err);
        ref_destroy(p);
        return NULL;
    }
    return p;
}

/* The statistics of this file against arw_requirement_value, at the last
 * sample of every requirement (the library's evaluation is the contract). */
static int self_check(ref_problem *p)
{
    const double k[3] = {0.003 * KU, 0.011 * KU, 0.0007 * KU};
    double u[3];
    for (int i = 0; i < 3; i++)
        u[i] = k[i] * k[i];
    for (size_t j = 0; j < p->nr; j++) {
        const rreq *q = &p->q[j];
        if (q->cep)
            continue;
        const rmission *m = &p->m[q->mission];
        size_t i = q->window ? q->i1 : q->idx[q->nidx - 1];
        double mine = req_value(q, m->s[i], u, k), lib;
        if (arw_requirement_value(q->r, m->s[i], k, &lib) != ARW_OK)
            return set_err(p, "arw_requirement_value failed on requirement %zu", j);
        if (!(fabs(mine - lib) <= 1e-12 * fabs(lib) + 1e-300))
            return set_err(p, "requirement %zu: own value %.17g, arw_requirement_value %.17g", j,
                           mine, lib);
    }
    return 0;
}

int ref_rebind(ref_problem *p, const arw_requirements *const *sets)
{
    for (size_t j = 0; j < p->nr; j++) {
        rreq *q = &p->q[j];
        if (sets) {
            const arw_requirement *r = arw_requirements_get(sets[q->mission], q->index);
            if (!r)
                return set_err(p, "requirement %zu missing", j);
            if (set_requirement(q, r) != 0)
                return set_err(p, "requirement %zu: unknown kind", j);
        }
        q->ex.n = 0;
    }
    return self_check(p);
}

size_t ref_requirement_count(const ref_problem *p)
{
    return p->nr;
}

void ref_requirement_where(const ref_problem *p, size_t k, size_t *mission, size_t *index)
{
    *mission = p->q[k].mission;
    *index = p->q[k].index;
}

int ref_requirement_is_cep(const ref_problem *p, size_t k)
{
    return p->q[k].cep;
}

double ref_requirement_limit(const ref_problem *p, size_t k)
{
    return p->q[k].limit;
}

/* ---- cost ---- */

int ref_set_cost(ref_problem *p, const arw_cost_model *cost)
{
    arw_cost_same_for(cost, p->group);
    p->nvar = 0;
    int var_of_group[3] = {-1, -1, -1};
    for (int i = 0; i < 3; i++) {
        int g = p->group[i];
        if (g < 0 || g > 2)
            return set_err(p, "bad group");
        if (var_of_group[g] < 0)
            var_of_group[g] = p->nvar++;
        p->var_of_axis[i] = var_of_group[g];
    }
    double vmin[3] = {0, 0, 0}, vmax[3] = {INFINITY, INFINITY, INFINITY};
    for (int i = 0; i < 3; i++) {
        const arw_axis_cost *c = arw_cost_axis(cost, i);
        double a = c->bounds_rad_per_sqrt_s[0], b = c->bounds_rad_per_sqrt_s[1];
        /* absent: the defaults, which give way to a given bound beyond them */
        if (!(a > 0.0))
            a = fmin(ARW_ALLOC_DEFAULT_MIN_DEG_PER_SQRT_H * KU, b);
        if (!isfinite(b))
            b = fmax(ARW_ALLOC_DEFAULT_MAX_DEG_PER_SQRT_H * KU, a);
        int v = p->var_of_axis[i];
        vmin[v] = fmax(vmin[v], a);
        vmax[v] = fmin(vmax[v], b);
        p->has_term[i] = 0;
        if (c->kind == ARW_COST_POWER && c->reference_cost > 0.0) {
            p->has_term[i] = 1;
            p->pw[i] = c->exponent;
            p->lc[i] = log(c->reference_cost) + c->exponent * log(c->reference_arw_rad_per_sqrt_s);
        }
    }
    for (int i = 0; i < 3; i++) {
        p->kmin[i] = vmin[p->var_of_axis[i]];
        p->kmax[i] = vmax[p->var_of_axis[i]];
    }
    for (int v = 0; v < p->nvar; v++) {
        if (!(vmin[v] <= vmax[v]))
            return set_err(p, "tied bounds do not overlap");
        double a = 2.0 * log(vmin[v]), b = 2.0 * log(vmax[v]);
        p->mid[v] = 0.5 * (a + b);
        p->lo[v] = a - p->mid[v];
        p->hi[v] = b - p->mid[v];
        p->fixed[v] = !(p->hi[v] - p->lo[v] > 1e-9);
    }
    p->have_cost = 1;
    return 0;
}

void ref_bounds(const ref_problem *p, double kmin[3], double kmax[3])
{
    memcpy(kmin, p->kmin, sizeof p->kmin);
    memcpy(kmax, p->kmax, sizeof p->kmax);
}

double ref_cost(const ref_problem *p, const double k[3])
{
    double f = 0.0;
    for (int i = 0; i < 3; i++)
        if (p->has_term[i])
            f += exp(p->lc[i] - p->pw[i] * log(k[i]));
    return f;
}

static void k_of_x(const ref_problem *p, const double *x, double k[3], double u[3])
{
    for (int i = 0; i < 3; i++) {
        int v = p->var_of_axis[i];
        double lu = x[v] + p->mid[v];
        u[i] = exp(lu);
        k[i] = exp(0.5 * lu);
    }
}

static void x_of_k(const ref_problem *p, const double k[3], double *x)
{
    double s[3] = {0, 0, 0};
    int n[3] = {0, 0, 0};
    for (int i = 0; i < 3; i++) {
        int v = p->var_of_axis[i];
        s[v] += 2.0 * log(k[i]);
        n[v]++;
    }
    for (int v = 0; v < p->nvar; v++)
        x[v] = s[v] / n[v] - p->mid[v];
}

/* The exponents z_i = ln c_i(x) of the cost terms (-inf for an axis
 * without one), and the largest. */
static double cost_exponents(const ref_problem *p, const double *x, double z[3])
{
    double zmax = -INFINITY;
    for (int i = 0; i < 3; i++) {
        z[i] = -INFINITY;
        if (p->has_term[i]) {
            int v = p->var_of_axis[i];
            z[i] = p->lc[i] - 0.5 * p->pw[i] * (x[v] + p->mid[v]);
            zmax = fmax(zmax, z[i]);
        }
    }
    return zmax;
}

/* F = ln cost and its derivatives in x. */
static double logcost(const ref_problem *p, const double *x, double *grad, double h[3][3])
{
    double z[3], zmax = cost_exponents(p, x, z);
    double w[3], sw = 0.0;
    for (int i = 0; i < 3; i++) {
        w[i] = p->has_term[i] ? exp(z[i] - zmax) : 0.0;
        sw += w[i];
    }
    if (grad) {
        double a[3] = {0, 0, 0};
        for (int i = 0; i < 3; i++)
            a[p->var_of_axis[i]] += -0.5 * p->pw[i] * w[i] / sw;
        for (int v = 0; v < p->nvar; v++)
            grad[v] = a[v];
        if (h) {
            for (int v = 0; v < p->nvar; v++)
                for (int q = 0; q < p->nvar; q++)
                    h[v][q] = -a[v] * a[q];
            for (int i = 0; i < 3; i++) {
                int v = p->var_of_axis[i];
                h[v][v] += 0.25 * p->pw[i] * p->pw[i] * w[i] / sw;
            }
        }
    }
    return zmax + log(sw);
}

/* F(x + a d) - F(x), without cancellation. */
static double logcost_delta(const ref_problem *p, const double *x, const double *d, double a)
{
    double z[3], zmax = cost_exponents(p, x, z);
    double num = 0.0, den = 0.0; /* num: sum w (e^dz - 1), for log1p */
    for (int i = 0; i < 3; i++)
        if (p->has_term[i]) {
            double w = exp(z[i] - zmax);
            den += w;
            num += w * expm1(-0.5 * p->pw[i] * a * d[p->var_of_axis[i]]);
        }
    return log1p(num / den);
}

/* ---- constraints ---- */

typedef struct {
    size_t req;
    int cep;
    double t;
    double la[3]; /* linear: ln A_v + mid_v (or -inf) */
    sens_t s;     /* CEP */
} wcon;

typedef struct {
    wcon *c;
    size_t n, cap;
} wset;

static void wcon_make(const ref_problem *p, size_t req, double t, sens_t s, wcon *c)
{
    const rreq *q = &p->q[req];
    c->req = req;
    c->cep = q->cep;
    c->t = t;
    memcpy(c->s, s, sizeof c->s);
    double a[3] = {0, 0, 0};
    for (int i = 0; i < 3; i++)
        a[p->var_of_axis[i]] +=
            fmax(0.0, q->k2 * (s[q->out0][i] + (q->out1 >= 0 ? s[q->out1][i] : 0.0))) /
            (q->limit * q->limit);
    for (int v = 0; v < 3; v++)
        c->la[v] = v < p->nvar && a[v] > 0.0 ? log(a[v]) + p->mid[v] : -INFINITY;
}

static double cep_g(const ref_problem *p, const wcon *c, const double *x)
{
    double k[3], u[3];
    k_of_x(p, x, k, u);
    double v = req_value(&p->q[c->req], (double (*)[3])c->s, u, k);
    return log(v / p->q[c->req].limit);
}

/* A linear constraint's exponents z_v = la_v + x_v, and the largest. */
static double linear_exponents(const wcon *c, int n, const double *x, double z[3])
{
    double zmax = -INFINITY;
    for (int v = 0; v < n; v++) {
        z[v] = c->la[v] + x[v];
        zmax = fmax(zmax, z[v]);
    }
    return zmax;
}

/* g = ln(value / limit) with its gradient and Hessian (may be NULL). */
static double con_eval(const ref_problem *p, const wcon *c, const double *x, double *grad,
                       double h[3][3])
{
    int n = p->nvar;
    if (!c->cep) {
        double z[3], zmax = linear_exponents(c, n, x, z);
        if (zmax == -INFINITY) {
            if (grad)
                for (int v = 0; v < n; v++)
                    grad[v] = 0.0;
            if (h)
                memset(h, 0, 9 * sizeof(double));
            return -INFINITY;
        }
        double w[3], sw = 0.0;
        for (int v = 0; v < n; v++) {
            w[v] = exp(z[v] - zmax);
            sw += w[v];
        }
        for (int v = 0; v < n; v++)
            w[v] /= sw;
        if (grad)
            for (int v = 0; v < n; v++)
                grad[v] = 0.5 * w[v];
        if (h)
            for (int v = 0; v < n; v++)
                for (int q = 0; q < n; q++)
                    h[v][q] = 0.5 * ((v == q ? w[v] : 0.0) - w[v] * w[q]);
        return 0.5 * (zmax + log(sw));
    }
    double g0 = cep_g(p, c, x);
    if (!grad)
        return g0;
    /* Central differences along e_i - e_j only: g(x + s 1) = g(x) + s / 2
     * gives sum_i dg/dx_i = 1/2 and H 1 = 0, which fix the rest (n + 1 =
     * 1, 3 or 7 evaluations instead of 1 + 2n + 2n(n - 1)). */
    const double hs = 1e-4;
    double dd[3][3] = {{0}}, sd[3][3] = {{0}}, xx[3];
    for (int a = 0; a < n; a++)
        for (int b = a + 1; b < n; b++) {
            memcpy(xx, x, sizeof xx);
            xx[a] += hs;
            xx[b] -= hs;
            double gp = cep_g(p, c, xx);
            xx[a] -= 2.0 * hs;
            xx[b] += 2.0 * hs;
            double gm = cep_g(p, c, xx);
            dd[a][b] = (gp - gm) / (2.0 * hs);               /* g_a - g_b */
            sd[a][b] = (gp - 2.0 * g0 + gm) / (hs * hs);      /* H_aa + H_bb - 2 H_ab */
        }
    if (n == 1) {
        grad[0] = 0.5;
    } else if (n == 2) {
        grad[0] = 0.5 * (0.5 + dd[0][1]);
        grad[1] = 0.5 - grad[0];
    } else {
        grad[0] = (0.5 + dd[0][1] + dd[0][2]) / 3.0;
        grad[1] = grad[0] - dd[0][1];
        grad[2] = grad[0] - dd[0][2];
    }
    if (h) {
        memset(h, 0, 9 * sizeof(double));
        if (n == 2) { /* H = a [[1, -1], [-1, 1]], sd01 = 4 a */
            double a = sd[0][1] / 4.0;
            h[0][0] = h[1][1] = a;
            h[0][1] = h[1][0] = -a;
        } else if (n == 3) {
            /* unknowns H01, H02, H12 (H_ii = -sum_j H_ij):
             * sd01 = -4 H01 - H02 - H12, sd02 = -H01 - 4 H02 - H12, sd12 = -H01 - H02 - 4 H12 */
            double s1 = sd[0][1], s2 = sd[0][2], s3 = sd[1][2];
            double tot = -(s1 + s2 + s3) / 6.0; /* H01 + H02 + H12 */
            double h01 = -(s1 + tot) / 3.0, h02 = -(s2 + tot) / 3.0, h12 = -(s3 + tot) / 3.0;
            h[0][1] = h[1][0] = h01;
            h[0][2] = h[2][0] = h02;
            h[1][2] = h[2][1] = h12;
            h[0][0] = -h01 - h02;
            h[1][1] = -h01 - h12;
            h[2][2] = -h02 - h12;
        }
    }
    return g0;
}

/* g(x + a d) - g(x) */
static double con_delta(const ref_problem *p, const wcon *c, const double *x, double g0,
                        const double *d, double a)
{
    int n = p->nvar;
    if (!c->cep) {
        double z[3], zmax = linear_exponents(c, n, x, z);
        if (zmax == -INFINITY)
            return 0.0;
        double num = 0.0, den = 0.0;
        for (int v = 0; v < n; v++) {
            double w = exp(z[v] - zmax);
            den += w;
            num += w * expm1(a * d[v]);
        }
        return 0.5 * log1p(num / den);
    }
    double xx[3];
    for (int v = 0; v < n; v++)
        xx[v] = x[v] + a * d[v];
    return cep_g(p, c, xx) - g0;
}

/* ---- the barrier method ---- */

typedef struct {
    int linear; /* 0: minimise F; 1: minimise sgn x_j */
    int j;
    double sgn;
    int cap; /* the constraint F(x) <= fcap */
    double fcap;
    double eps; /* m / t at the end */
} objective;

static double obj_eval(const ref_problem *p, const objective *o, const double *x, double *grad,
                       double h[3][3])
{
    if (!o->linear)
        return logcost(p, x, grad, h);
    for (int v = 0; v < p->nvar; v++) {
        grad[v] = v == o->j ? o->sgn : 0.0;
        for (int q = 0; q < p->nvar; q++)
            h[v][q] = 0.0;
    }
    return o->sgn * x[o->j];
}

static double obj_delta(const ref_problem *p, const objective *o, const double *x,
                        const double *d, double a)
{
    return o->linear ? o->sgn * a * d[o->j] : logcost_delta(p, x, d, a);
}

static int strictly_inside(const ref_problem *p, const wset *ws, const objective *o,
                           const double *x)
{
    for (int v = 0; v < p->nvar; v++)
        if (!p->fixed[v] && !(x[v] > p->lo[v] && x[v] < p->hi[v]))
            return 0;
    for (size_t k = 0; k < ws->n; k++)
        if (!(con_eval(p, &ws->c[k], x, NULL, NULL) < 0.0))
            return 0;
    if (o->cap && !(logcost(p, x, NULL, NULL) < o->fcap))
        return 0;
    return 1;
}

/* Solves H d = -g on the free variables: Cholesky of the Jacobi-scaled H
 * (so that a tiny curvature next to a huge one is kept), shifted by tau I
 * where it is not positive definite (a nonconvex CEP constraint). */
static void newton_dir(int n, const int *fixed, double h[3][3], const double *g, double *d)
{
    int idx[3], m = 0;
    for (int v = 0; v < n; v++) {
        d[v] = 0.0;
        if (!fixed[v])
            idx[m++] = v;
    }
    double sc[3], hs[3][3], gs[3];
    for (int a = 0; a < m; a++) {
        double hv = h[idx[a]][idx[a]];
        sc[a] = hv > 0.0 ? sqrt(hv) : 1.0;
    }
    for (int a = 0; a < m; a++) {
        gs[a] = g[idx[a]] / sc[a];
        for (int b = 0; b < m; b++)
            hs[a][b] = h[idx[a]][idx[b]] / (sc[a] * sc[b]);
    }
    double tau = 0.0;
    for (int attempt = 0; attempt < 80; attempt++) {
        double l[3][3] = {{0}};
        int ok = 1;
        for (int a = 0; a < m && ok; a++)
            for (int b = 0; b <= a; b++) {
                double s = hs[a][b] + (a == b ? tau : 0.0);
                for (int c = 0; c < b; c++)
                    s -= l[a][c] * l[b][c];
                if (a == b) {
                    if (!(s > 1e-13 * (1.0 + tau))) {
                        ok = 0;
                        break;
                    }
                    l[a][a] = sqrt(s);
                } else {
                    l[a][b] = s / l[b][b];
                }
            }
        if (ok) {
            double y[3], z[3];
            for (int a = 0; a < m; a++) {
                double s = -gs[a];
                for (int c = 0; c < a; c++)
                    s -= l[a][c] * y[c];
                y[a] = s / l[a][a];
            }
            for (int a = m; a-- > 0;) {
                double s = y[a];
                for (int c = a + 1; c < m; c++)
                    s -= l[c][a] * z[c];
                z[a] = s / l[a][a];
            }
            for (int a = 0; a < m; a++)
                d[idx[a]] = z[a] / sc[a];
            return;
        }
        tau = tau == 0.0 ? 1e-10 : 4.0 * tau;
    }
}

/* Barrier path-following from a strictly feasible x.  0 on success. */
static int barrier(ref_problem *p, const wset *ws, const objective *o, double *x, double *t_io)
{
    int n = p->nvar, nfree = 0;
    for (int v = 0; v < n; v++)
        nfree += !p->fixed[v];
    if (nfree == 0)
        return 0;
    double m = (double)ws->n + (o->cap ? 1.0 : 0.0) + 2.0 * nfree;
    double *gk = malloc((ws->n + 1) * sizeof *gk);
    if (!gk)
        return -1;
    double t = fmax(1.0, *t_io);
    for (;; t *= 20.0) {
        double prev_dec = INFINITY;
        int stall = 0;
        for (int it = 0; it < 200; it++) {
            double gr[3], h[3][3], go[3], ho[3][3];
            obj_eval(p, o, x, go, ho);
            for (int v = 0; v < n; v++) {
                gr[v] = t * go[v];
                for (int q = 0; q < n; q++)
                    h[v][q] = t * ho[v][q];
            }
            for (size_t k = 0; k < ws->n; k++) {
                double cg[3], ch[3][3];
                double g = con_eval(p, &ws->c[k], x, cg, ch);
                gk[k] = g;
                if (g == -INFINITY)
                    continue;
                double ig = -1.0 / g;
                for (int v = 0; v < n; v++) {
                    gr[v] += cg[v] * ig;
                    for (int q = 0; q < n; q++)
                        h[v][q] += cg[v] * cg[q] * ig * ig + ch[v][q] * ig;
                }
            }
            double fc = 0.0;
            if (o->cap) {
                double cg[3], ch[3][3];
                fc = logcost(p, x, cg, ch) - o->fcap;
                double ig = -1.0 / fc;
                for (int v = 0; v < n; v++) {
                    gr[v] += cg[v] * ig;
                    for (int q = 0; q < n; q++)
                        h[v][q] += cg[v] * cg[q] * ig * ig + ch[v][q] * ig;
                }
            }
            for (int v = 0; v < n; v++) {
                if (p->fixed[v])
                    continue;
                double a = x[v] - p->lo[v], b = p->hi[v] - x[v];
                gr[v] += -1.0 / a + 1.0 / b;
                h[v][v] += 1.0 / (a * a) + 1.0 / (b * b);
            }
            double d[3];
            newton_dir(n, p->fixed, h, gr, d);
            p->newton++;
            double dec = 0.0;
            for (int v = 0; v < n; v++)
                dec -= gr[v] * d[v];
            /* dec / 2 bounds the barrier's excess over its minimum, which is
             * t times the excess in the objective: 1e-9 / t is plenty */
            if (!(dec > 1e-9))
                break;
            /* backtracking: strictly feasible, then Armijo on the barrier */
            double a = 1.0, xn[3];
            int moved = 0;
            for (int ls = 0; ls < 80; ls++, a *= 0.5) {
                for (int v = 0; v < n; v++)
                    xn[v] = x[v] + a * d[v];
                if (!strictly_inside(p, ws, o, xn))
                    continue;
                double dphi = t * obj_delta(p, o, x, d, a);
                for (size_t k = 0; k < ws->n; k++) {
                    if (gk[k] == -INFINITY)
                        continue;
                    double dg = con_delta(p, &ws->c[k], x, gk[k], d, a);
                    dphi -= log1p(dg / gk[k]);
                }
                if (o->cap)
                    dphi -= log1p(logcost_delta(p, x, d, a) / fc);
                for (int v = 0; v < n; v++) {
                    if (p->fixed[v])
                        continue;
                    dphi -= log1p(a * d[v] / (x[v] - p->lo[v])) + log1p(-a * d[v] / (p->hi[v] - x[v]));
                }
                if (dphi <= -0.25 * a * dec) {
                    moved = 1;
                    break;
                }
            }
            if (!moved)
                break;
            /* the rounding (or difference) noise floor: the step is below
             * the rounding of x, or the decrement has stopped falling */
            int tiny = 1;
            for (int v = 0; v < n; v++)
                tiny &= fabs(xn[v] - x[v]) <= 1e-14 * fmax(1.0, fabs(x[v]));
            stall = dec < 1e-6 && dec > 0.9 * prev_dec ? stall + 1 : 0;
            prev_dec = dec;
            memcpy(x, xn, (size_t)n * sizeof *x);
            if (tiny || stall >= 5)
                break;
        }
        if (m / t < o->eps)
            break;
    }
    *t_io = t;
    free(gk);
    return 0;
}

static int wset_push(wset *ws, const wcon *c)
{
    for (size_t k = 0; k < ws->n; k++)
        if (ws->c[k].req == c->req && ws->c[k].t == c->t)
            return 0;
    if (ws->n == ws->cap) {
        size_t cap = ws->cap ? 2 * ws->cap : 64;
        wcon *nc = realloc(ws->c, cap * sizeof *nc);
        if (!nc)
            return -1;
        ws->c = nc;
        ws->cap = cap;
    }
    ws->c[ws->n++] = *c;
    return 1;
}

/* The largest value of requirement j over its samples and extras at u, k:
 * returns the value, *where the sample index (or n + extra index). */
static double req_sample_max(const ref_problem *p, size_t j, const double u[3], const double k[3],
                             size_t *where)
{
    const rreq *q = &p->q[j];
    const rmission *m = &p->m[q->mission];
    double best = -INFINITY;
    size_t bi = 0;
    size_t a = q->window ? q->i0 : 0, b = q->window ? q->i1 + 1 : q->nidx;
    if (!q->cep) {
        double bv = -INFINITY;
        for (size_t i = a; i < b; i++) {
            size_t s = q->window ? i : q->idx[i];
            double v = req_var(q, m->s[s], u);
            if (v > bv) {
                bv = v;
                bi = s;
            }
        }
        for (size_t e = 0; e < q->ex.n; e++) {
            double v = req_var(q, q->ex.s[e], u);
            if (v > bv) {
                bv = v;
                bi = m->n + e;
            }
        }
        best = sqrt(q->k2 * fmax(bv, 0.0));
    } else {
        /* screened by the bounds of cep_bounds */
        double lbmax = 0.0, lo, hi;
        for (size_t i = a; i < b; i++) {
            size_t s = q->window ? i : q->idx[i];
            cep_bounds(q, m->s[s], u, &lo, &hi);
            lbmax = fmax(lbmax, lo);
        }
        for (size_t e = 0; e < q->ex.n; e++) {
            cep_bounds(q, q->ex.s[e], u, &lo, &hi);
            lbmax = fmax(lbmax, lo);
        }
        for (size_t i = a; i < b; i++) {
            size_t s = q->window ? i : q->idx[i];
            cep_bounds(q, m->s[s], u, &lo, &hi);
            if (hi < lbmax || hi < best)
                continue;
            double v = req_value(q, m->s[s], u, k);
            if (v > best) {
                best = v;
                bi = s;
            }
        }
        for (size_t e = 0; e < q->ex.n; e++) {
            double v = req_value(q, q->ex.s[e], u, k);
            if (v > best) {
                best = v;
                bi = m->n + e;
            }
        }
        if (best == -INFINITY) {
            best = 0.0;
            bi = q->window ? q->i1 : q->idx[0];
        }
    }
    *where = bi;
    return best;
}

static const double *sample_time(const ref_problem *p, size_t j, size_t where)
{
    const rreq *q = &p->q[j];
    const rmission *m = &p->m[q->mission];
    return where < m->n ? &m->t[where] : &q->ex.t[where - m->n];
}

static sens_t *sample_sens(const ref_problem *p, size_t j, size_t where)
{
    const rreq *q = &p->q[j];
    const rmission *m = &p->m[q->mission];
    return where < m->n ? &m->s[where] : &q->ex.s[where - m->n];
}

/* Adds the most violated sample of every requirement (g > tol) to ws;
 * returns the largest g. */
static double scan(ref_problem *p, wset *ws, const double *x, double tol, int *added)
{
    double k[3], u[3], gmax = -INFINITY;
    k_of_x(p, x, k, u);
    *added = 0;
    for (size_t j = 0; j < p->nr; j++) {
        size_t w;
        double v = req_sample_max(p, j, u, k, &w);
        double g = log(v / p->q[j].limit);
        gmax = fmax(gmax, g);
        if (ws && g > tol && v > 0.0) {
            wcon c;
            wcon_make(p, j, *sample_time(p, j, w), *sample_sens(p, j, w), &c);
            int r = wset_push(ws, &c);
            if (r < 0)
                return NAN;
            *added += r;
        }
    }
    return gmax;
}

double ref_max_g(ref_problem *p, const double k[3])
{
    double u[3], gmax = -INFINITY;
    for (int i = 0; i < 3; i++)
        u[i] = k[i] * k[i];
    for (size_t j = 0; j < p->nr; j++) {
        size_t w;
        gmax = fmax(gmax, log(req_sample_max(p, j, u, k, &w) / p->q[j].limit));
    }
    return gmax;
}

static double ws_max_g(const ref_problem *p, const wset *ws, const double *x)
{
    double g = -INFINITY;
    for (size_t k = 0; k < ws->n; k++)
        g = fmax(g, con_eval(p, &ws->c[k], x, NULL, NULL));
    return g;
}

/* A strictly feasible point for ws near x: x shifted down by the excess
 * (every g drops by c/2 when every x drops by c), clamped into the bounds;
 * else the best gyros allowed, slightly inside.  0 on success. */
static int make_feasible(const ref_problem *p, const wset *ws, const objective *o, double *x,
                         double margin)
{
    int n = p->nvar;
    double g = ws_max_g(p, ws, x);
    double c = g > -margin ? 2.0 * (g + margin) : 0.0;
    double xs[3];
    for (int v = 0; v < n; v++) {
        double r = p->hi[v] - p->lo[v];
        xs[v] = p->fixed[v] ? p->lo[v] : fmin(p->hi[v] - 1e-9 * r, fmax(p->lo[v] + 1e-9 * r, x[v] - c));
    }
    if (strictly_inside(p, ws, o, xs)) {
        memcpy(x, xs, (size_t)n * sizeof *x);
        return 0;
    }
    for (double e = 1e-2; e >= 1e-12; e *= 0.01) {
        for (int v = 0; v < n; v++)
            xs[v] = p->fixed[v] ? p->lo[v] : p->lo[v] + e * (p->hi[v] - p->lo[v]);
        if (strictly_inside(p, ws, o, xs)) {
            memcpy(x, xs, (size_t)n * sizeof *x);
            return 0;
        }
    }
    return -1;
}

/* Cutting planes: solve on ws, add the most violated samples, again. */
static int cut_solve(ref_problem *p, wset *ws, const objective *o, double *x)
{
    double t = 1.0;
    for (int round = 0; round < MAX_CUTS; round++) {
        if (make_feasible(p, ws, o, x, 1e-6) != 0)
            return set_err(p, "no strictly feasible start (round %d, %zu constraints)", round,
                           ws->n);
        /* each round from t = 1 (a warm start at a larger t can crawl: the
         * old active constraints start 1/t_old from their boundaries) */
        t = 1.0;
        if (barrier(p, ws, o, x, &t) != 0)
            return set_err(p, "out of memory");
        int added;
        double g = scan(p, ws, x, ADD_TOL, &added);
        if (isnan(g))
            return set_err(p, "out of memory");
        if (g <= ADD_TOL || added == 0)
            return 0;
    }
    return set_err(p, "the cutting planes did not settle in %d rounds", MAX_CUTS);
}

/* ---- windows: refinement around the sampled maxima ---- */

typedef struct {
    size_t req;
    double ta, tc, tb; /* bracket: left, centre (best so far), right */
    double va, vc, vb;
    int has_a, has_b, kink;
    sens_t sc;
    double peak;
} cand;

static int extra_push(rreq *q, double t, sens_t s)
{
    for (size_t e = 0; e < q->ex.n; e++)
        if (q->ex.t[e] == t)
            return 0;
    if (q->ex.n == q->ex.cap) {
        size_t cap = q->ex.cap ? 2 * q->ex.cap : 8;
        double *nt = realloc(q->ex.t, cap * sizeof *nt);
        if (nt)
            q->ex.t = nt;
        sens_t *ns = realloc(q->ex.s, cap * sizeof *ns);
        if (ns)
            q->ex.s = ns;
        if (!nt || !ns)
            return -1;
        q->ex.cap = cap;
    }
    q->ex.t[q->ex.n] = t;
    memcpy(q->ex.s[q->ex.n], s, sizeof(sens_t));
    q->ex.n++;
    return 1;
}

static int cmp_cand(const void *a, const void *b)
{
    double x = ((const cand *)a)->vc, y = ((const cand *)b)->vc;
    return (x < y) - (x > y);
}

/* vmax[j] (in: the sampled maximum; out: refined) and tmax[j] for every
 * window requirement of mission mi at k; add: the best refined time of a
 * requirement joins its extras when its value exceeds the limit by add_tol
 * (relative).  Returns the number added, or -1. */
static int refine_mission(ref_problem *p, size_t mi, const double k[3], double *vmax,
                          double *tmax, int add, double add_tol)
{
    rmission *m = &p->m[mi];
    double u[3];
    for (int i = 0; i < 3; i++)
        u[i] = k[i] * k[i];
    size_t nc = 0, capc = 0;
    cand *cs = NULL;
    double *val = NULL;
    int st = 0, added = 0;
    for (size_t j = 0; j < p->nr && st == 0; j++) {
        const rreq *q = &p->q[j];
        if (q->mission != mi || !q->window || q->i1 <= q->i0)
            continue;
        size_t len = q->i1 - q->i0 + 1;
        double *nv = realloc(val, len * sizeof *val);
        if (!nv) {
            st = -1;
            break;
        }
        val = nv;
        double vm = 0.0;
        if (!q->cep) {
            for (size_t i = 0; i < len; i++) {
                val[i] = sqrt(q->k2 * req_var(q, m->s[q->i0 + i], u));
                vm = fmax(vm, val[i]);
            }
        } else {
            size_t w;
            vm = req_sample_max(p, j, u, k, &w);
            for (size_t i = 0; i < len; i++) {
                double lb, ub;
                cep_bounds(q, m->s[q->i0 + i], u, &lb, &ub);
                val[i] = ub < (1.0 - PEAK_WINDOW) * vm ? -INFINITY : req_value(q, m->s[q->i0 + i], u, k);
            }
        }
        size_t first = nc;
        for (size_t i = 0; i < len; i++) {
            if (!(val[i] >= (1.0 - PEAK_WINDOW) * vm) || val[i] <= 0.0)
                continue;
            if ((i > 0 && val[i - 1] > val[i]) || (i + 1 < len && val[i + 1] > val[i]))
                continue;
            if (i > 0 && val[i - 1] == val[i])
                continue; /* a plateau: its first sample */
            if (nc == capc) {
                capc = capc ? 2 * capc : 32;
                cand *ncs = realloc(cs, capc * sizeof *ncs);
                if (!ncs) {
                    st = -1;
                    break;
                }
                cs = ncs;
            }
            cand *c = &cs[nc++];
            memset(c, 0, sizeof *c);
            size_t s = q->i0 + i;
            c->req = j;
            c->tc = m->t[s];
            c->vc = val[i];
            c->kink = m->kink[s];
            memcpy(c->sc, m->s[s], sizeof c->sc);
            c->has_a = i > 0;
            c->has_b = i + 1 < len;
            if (c->has_a) {
                c->ta = m->t[s - 1];
                c->va = val[i - 1] == -INFINITY ? req_value(q, m->s[s - 1], u, k) : val[i - 1];
            }
            if (c->has_b) {
                c->tb = m->t[s + 1];
                c->vb = val[i + 1] == -INFINITY ? req_value(q, m->s[s + 1], u, k) : val[i + 1];
            }
        }
        if (st == 0 && nc - first > MAX_PEAKS) { /* the highest ones */
            qsort(cs + first, nc - first, sizeof *cs, cmp_cand);
            nc = first + MAX_PEAKS;
        }
    }
    free(val);
    const size_t per = 2 * REFINE_POINTS;
    double *t = NULL;
    sens_t *s = NULL;
    if (st == 0 && nc > 0) {
        t = malloc(nc * per * sizeof *t);
        s = malloc(nc * per * sizeof *s);
        if (!t || !s)
            st = -1;
    }
    for (int level = 0; st == 0 && nc > 0 && level < REFINE_LEVELS; level++) {
        for (size_t c = 0; c < nc; c++) {
            cand *cd = &cs[c];
            for (int i = 0; i < REFINE_POINTS; i++) {
                double f = (double)(i + 1) / (REFINE_POINTS + 1);
                t[c * per + (size_t)i] = cd->has_a ? cd->ta + (cd->tc - cd->ta) * f : cd->tc;
                t[c * per + REFINE_POINTS + (size_t)i] = cd->has_b ? cd->tc + (cd->tb - cd->tc) * f : cd->tc;
            }
        }
        if (mission_sens(m, t, nc * per, s) != 0) {
            st = -1;
            break;
        }
        for (size_t c = 0; c < nc; c++) {
            cand *cd = &cs[c];
            const rreq *q = &p->q[cd->req];
            /* the local grid: a, left points, c, right points, b */
            double gt[2 * REFINE_POINTS + 3], gv[2 * REFINE_POINTS + 3];
            int have[2 * REFINE_POINTS + 3], src[2 * REFINE_POINTS + 3];
            int ng = 0;
            gt[ng] = cd->ta; gv[ng] = cd->va; have[ng] = cd->has_a; src[ng++] = -1;
            for (int i = 0; i < REFINE_POINTS; i++) {
                gt[ng] = t[c * per + (size_t)i];
                gv[ng] = req_value(q, s[c * per + (size_t)i], u, k);
                have[ng] = cd->has_a;
                src[ng++] = i;
            }
            gt[ng] = cd->tc; gv[ng] = cd->vc; have[ng] = 1; src[ng++] = -2;
            for (int i = 0; i < REFINE_POINTS; i++) {
                gt[ng] = t[c * per + REFINE_POINTS + (size_t)i];
                gv[ng] = req_value(q, s[c * per + REFINE_POINTS + (size_t)i], u, k);
                have[ng] = cd->has_b;
                src[ng++] = REFINE_POINTS + i;
            }
            gt[ng] = cd->tb; gv[ng] = cd->vb; have[ng] = cd->has_b; src[ng++] = -3;
            int bm = REFINE_POINTS + 1;
            for (int i = 0; i < ng; i++)
                if (have[i] && gv[i] > gv[bm])
                    bm = i;
            if (bm != REFINE_POINTS + 1) { /* else the centre stays (a kink stays one) */
                cd->kink = 0;
                if (src[bm] >= 0)
                    memcpy(cd->sc, s[c * per + (size_t)src[bm]], sizeof cd->sc);
            }
            double ntc = gt[bm], nvc = gv[bm];
            int la = -1, rb = -1;
            for (int i = bm - 1; i >= 0; i--)
                if (have[i]) {
                    la = i;
                    break;
                }
            for (int i = bm + 1; i < ng; i++)
                if (have[i]) {
                    rb = i;
                    break;
                }
            if (src[bm] == -1 || src[bm] == -3) { /* keep the old centre's data consistent */
                la = rb = -1;
            }
            cd->has_a = la >= 0 && gt[la] < ntc;
            cd->has_b = rb >= 0 && gt[rb] > ntc;
            if (cd->has_a) {
                cd->ta = gt[la];
                cd->va = gv[la];
            }
            if (cd->has_b) {
                cd->tb = gt[rb];
                cd->vb = gv[rb];
            }
            cd->tc = ntc;
            cd->vc = nvc;
        }
    }
    free(t);
    free(s);
    /* a parabola through the best three (within one smooth piece) */
    for (size_t c = 0; st == 0 && c < nc; c++) {
        cand *cd = &cs[c];
        cd->peak = cd->vc;
        if (!cd->kink && cd->has_a && cd->has_b) {
            double x0 = cd->ta - cd->tc, x2 = cd->tb - cd->tc;
            double y0 = cd->va - cd->vc, y2 = cd->vb - cd->vc;
            /* y = b x + a x^2 through (x0, y0), (0, 0), (x2, y2) */
            double den = x0 * x2 * (x0 - x2);
            double a2 = (y0 * x2 - y2 * x0) / den, b1 = (y2 * x0 * x0 - y0 * x2 * x2) / den;
            if (a2 < 0.0) {
                double xv = -b1 / (2.0 * a2);
                if (xv > x0 && xv < x2)
                    cd->peak = fmax(cd->vc, cd->vc + b1 * xv + a2 * xv * xv);
            }
        }
        if (cd->peak > vmax[cd->req]) {
            vmax[cd->req] = cd->peak;
            if (tmax)
                tmax[cd->req] = cd->tc;
        }
    }
    /* the best refined time of each requirement joins its extras */
    for (size_t c = 0; add && st == 0 && c < nc; c++) {
        cand *cd = &cs[c];
        int best = 1;
        for (size_t d = 0; d < nc; d++)
            if (cs[d].req == cd->req && (cs[d].vc > cd->vc || (cs[d].vc == cd->vc && d < c)))
                best = 0;
        if (!best || !(cd->vc > p->q[cd->req].limit * (1.0 + add_tol)))
            continue;
        int r = extra_push(&p->q[cd->req], cd->tc, cd->sc);
        if (r < 0)
            st = -1;
        else
            added += r;
    }
    free(cs);
    return st == 0 ? added : -1;
}

/* values at k of every requirement (refined or not), and times */
static int eval_all(ref_problem *p, const double k[3], int refine, double *v, double *when,
                    int add, double add_tol, int *added)
{
    double u[3];
    for (int i = 0; i < 3; i++)
        u[i] = k[i] * k[i];
    for (size_t j = 0; j < p->nr; j++) {
        size_t w;
        v[j] = req_sample_max(p, j, u, k, &w);
        if (when)
            when[j] = *sample_time(p, j, w);
    }
    if (added)
        *added = 0;
    if (!refine)
        return 0;
    for (size_t mi = 0; mi < p->nm; mi++) {
        int r = refine_mission(p, mi, k, v, when, add, add_tol);
        if (r < 0)
            return -1;
        if (added)
            *added += r;
    }
    return 0;
}

double ref_eval(ref_problem *p, const double k[3], int refine, double *ratio, double *when)
{
    double *v = malloc((p->nr ? p->nr : 1) * sizeof *v);
    if (!v)
        return NAN;
    double worst = -INFINITY;
    if (eval_all(p, k, refine != 0, v, when, refine == 2, -1.0, NULL) != 0) {
        free(v);
        return NAN;
    }
    for (size_t j = 0; j < p->nr; j++) {
        double r = v[j] / p->q[j].limit;
        if (ratio)
            ratio[j] = r;
        worst = fmax(worst, r);
    }
    free(v);
    return worst;
}

void ref_set_refine(ref_problem *p, int refine)
{
    p->no_refine = !refine;
}

void ref_values(ref_problem *p, const double k[3], double *value_si)
{
    if (eval_all(p, k, 1, value_si, NULL, 0, 0.0, NULL) != 0)
        for (size_t j = 0; j < p->nr; j++)
            value_si[j] = NAN;
}

/* ---- solving ---- */

static void lower_corner(const ref_problem *p, double k[3])
{
    for (int i = 0; i < 3; i++)
        k[i] = p->kmin[i];
}

/* The cutting-plane solve from x, then rounds of window refinement at the
 * solution until the refined maxima are met. */
static int solve_from(ref_problem *p, double *x, ref_solution *out)
{
    int any_cep = 0;
    for (size_t j = 0; j < p->nr; j++)
        any_cep |= p->q[j].cep;
    /* CEP limits: a local optimum, to 1e-10 (its constraints are differenced) */
    objective o = {0, 0, 0.0, 0, 0.0, any_cep ? 1e-10 : GAP_EPS};
    wset ws = {NULL, 0, 0};
    int added, st = 0;
    long n0 = p->newton;
    if (isnan(scan(p, &ws, x, -INFINITY, &added)))
        st = set_err(p, "out of memory");
    double k[3], u[3], ratio = NAN, xprev[3];
    int round = 0;
    for (; st == 0 && round < MAX_ROUNDS; round++) {
        st = cut_solve(p, &ws, &o, x);
        if (st != 0)
            break;
        k_of_x(p, x, k, u);
        double moved = 0.0;
        for (int v = 0; v < p->nvar; v++)
            moved = fmax(moved, round ? fabs(x[v] - xprev[v]) : INFINITY);
        memcpy(xprev, x, sizeof xprev);
        if (moved < 1e-3 || p->no_refine) {
            /* the refined peak times of the last round hold (the point has
             * barely moved): the samples with them give the maxima */
            ratio = ref_eval(p, k, 0, NULL, NULL);
            break;
        }
        double *v = malloc((p->nr ? p->nr : 1) * sizeof *v);
        if (!v || eval_all(p, k, 1, v, NULL, 1, 1e-12, &added) != 0) {
            free(v);
            st = set_err(p, "refinement failed");
            break;
        }
        ratio = 0.0;
        for (size_t j = 0; j < p->nr; j++)
            ratio = fmax(ratio, v[j] / p->q[j].limit);
        free(v);
        if (added == 0)
            break;
    }
    free(ws.c);
    if (st != 0)
        return st;
    out->ok = 1;
    out->feasible = 1;
    memcpy(out->k, k, sizeof k);
    memcpy(out->x, x, (size_t)p->nvar * sizeof *x);
    out->cost = ref_cost(p, k);
    double m = (double)ws.n + 6.0;
    out->cost_lb = out->cost * exp(-fmin(m * GAP_EPS, 1e-9));
    out->max_ratio = ratio;
    out->rounds = round + 1;
    out->newton_steps = p->newton - n0;
    out->cost_ub = out->cost;
    if (ratio > 1.0) {
        double ku[3];
        int ok = 1;
        for (int i = 0; i < 3; i++) {
            ku[i] = k[i] / ratio;
            ok &= ku[i] >= p->kmin[i] * (1.0 - 1e-15);
        }
        out->cost_ub = ok ? ref_cost(p, ku) : INFINITY;
    }
    return 0;
}

int ref_solve(ref_problem *p, ref_solution *out)
{
    memset(out, 0, sizeof *out);
    if (!p->have_cost)
        return set_err(p, "no cost model");
    double k[3];
    lower_corner(p, k);
    /* the samples decide unless within 1 % of a limit (refining raises a
     * window's maximum by far less) */
    double r = ref_eval(p, k, 0, NULL, NULL);
    if (r > 0.99 && r <= 1.0 && !p->no_refine)
        r = ref_eval(p, k, 1, NULL, NULL);
    if (isnan(r))
        return set_err(p, "evaluation failed");
    if (r > 1.0) {
        out->ok = 1;
        out->feasible = 0;
        memcpy(out->k, k, sizeof k);
        out->cost = ref_cost(p, k);
        out->max_ratio = r;
        return 0;
    }
    double x[3];
    x_of_k(p, k, x);
    return solve_from(p, x, out);
}

int ref_solve_local(ref_problem *p, const double k0[3], ref_solution *out)
{
    memset(out, 0, sizeof *out);
    if (!p->have_cost)
        return set_err(p, "no cost model");
    double x[3];
    x_of_k(p, k0, x);
    for (int v = 0; v < p->nvar; v++)
        x[v] = fmin(p->hi[v], fmax(p->lo[v], x[v]));
    return solve_from(p, x, out);
}

int ref_extent(ref_problem *p, const ref_solution *sol, double delta, double klo[3], double khi[3])
{
    memcpy(klo, sol->k, 3 * sizeof *klo);
    memcpy(khi, sol->k, 3 * sizeof *khi);
    double lo_x[3], hi_x[3];
    for (int v = 0; v < p->nvar; v++)
        lo_x[v] = hi_x[v] = sol->x[v];
    double fstar = log(sol->cost_lb), fcap = fstar + log1p(delta);
    for (int v = 0; v < p->nvar; v++) {
        if (p->fixed[v])
            continue;
        for (int sgn = -1; sgn <= 1; sgn += 2) {
            objective o = {1, v, (double)sgn, 1, fcap, 1e-9};
            wset ws = {NULL, 0, 0};
            double x[3];
            memcpy(x, sol->x, sizeof x);
            int added;
            if (isnan(scan(p, &ws, x, -INFINITY, &added))) {
                free(ws.c);
                return set_err(p, "out of memory");
            }
            /* strictly inside: shift down by less than the cost cap allows */
            double pmax = 0.0;
            for (int i = 0; i < 3; i++)
                if (p->has_term[i])
                    pmax = fmax(pmax, p->pw[i]);
            double c = 0.5 * log1p(delta) / (0.5 * pmax + 1e-300);
            for (int w = 0; w < p->nvar; w++)
                if (!p->fixed[w])
                    x[w] = fmax(p->lo[w] + 1e-12 * (p->hi[w] - p->lo[w]), x[w] - c);
            int st = 0;
            for (int round = 0; round < MAX_CUTS; round++) {
                if (!strictly_inside(p, &ws, &o, x)) {
                    st = set_err(p, "extent: no strictly feasible start");
                    break;
                }
                double t = 1.0;
                if (barrier(p, &ws, &o, x, &t) != 0) {
                    st = set_err(p, "out of memory");
                    break;
                }
                double g = scan(p, &ws, x, ADD_TOL, &added);
                if (g <= ADD_TOL || added == 0)
                    break;
                /* back inside: towards the optimum, which meets every sample */
                /* back inside: a convex combination with the shifted
                 * optimum, which meets every sample with room */
                static const double mix[] = {0.5, 0.9, 0.99, 1.0};
                double xs[3];
                for (size_t q = 0; q < sizeof mix / sizeof mix[0]; q++) {
                    double a = mix[q];
                    for (int w = 0; w < p->nvar; w++)
                        xs[w] = p->fixed[w] ? x[w]
                                            : a * fmax(p->lo[w] + 1e-12 * (p->hi[w] - p->lo[w]),
                                                       sol->x[w] - c) + (1.0 - a) * x[w];
                    if (strictly_inside(p, &ws, &o, xs))
                        break;
                }
                memcpy(x, xs, sizeof xs);
            }
            free(ws.c);
            if (st != 0)
                return st;
            if (sgn < 0)
                hi_x[v] = fmax(hi_x[v], x[v]);
            else
                lo_x[v] = fmin(lo_x[v], x[v]);
        }
    }
    for (int i = 0; i < 3; i++) {
        int v = p->var_of_axis[i];
        klo[i] = exp(0.5 * (lo_x[v] + p->mid[v]));
        khi[i] = exp(0.5 * (hi_x[v] + p->mid[v]));
    }
    return 0;
}
