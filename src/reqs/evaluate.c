/*
 * evaluate.c - a requirement's statistic from predicted sensitivities, and
 * its worst case over a time window.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "reqs/evaluate_internal.h"
#include "arwalloc/requirements.h"
#include "arwalloc/statistics.h"

void arw__quantity_outputs(arw_quantity q, int *east, int *north)
{
    arw_output e = ARW_OUT_POSITION_EAST, n = ARW_OUT_POSITION_EAST;
    (void)arw_quantity_outputs(q, &e, &n);
    *east = (int)e;
    *north = (int)n;
}

static double weighted(double s[ARW_MOMENT_COUNT][3], int m, const double u[3])
{
    return u[0] * s[m][0] + u[1] * s[m][1] + u[2] * s[m][2];
}

arw_status arw_requirement_value(const arw_requirement *r, double s[ARW_MOMENT_COUNT][3],
                                 const double arw_rad_per_sqrt_s[3], double *value_si)
{
    if (!r || !s || !arw_rad_per_sqrt_s || !value_si || (unsigned)r->quantity >= ARW_QUANTITY_COUNT)
        return ARW_ERR_INVALID_ARGUMENT;
    double u[3];
    for (int i = 0; i < 3; i++) {
        if (!isfinite(arw_rad_per_sqrt_s[i]))
            return ARW_ERR_NOT_FINITE;
        if (arw_rad_per_sqrt_s[i] < 0.0)
            return ARW_ERR_OUT_OF_RANGE;
        u[i] = arw_rad_per_sqrt_s[i] * arw_rad_per_sqrt_s[i];
    }
    int e, n;
    arw__quantity_outputs(r->quantity, &e, &n);
    /* variances are >= 0: clamp round-off at t ~ 0 */
    double ve = fmax(weighted(s, e, u), 0.0), vn = fmax(weighted(s, n, u), 0.0);
    double v;
    switch (r->statistic.kind) {
    case ARW_STATISTIC_K_SIGMA:
        if (e != n)
            return ARW_ERR_INVALID_ARGUMENT;
        v = r->statistic.value * sqrt(ve);
        break;
    case ARW_STATISTIC_PROBABILITY: {
        if (e != n)
            return ARW_ERR_INVALID_ARGUMENT;
        double k;
        arw_status st = arw_stat_two_sided_quantile(r->statistic.value, &k);
        if (st != ARW_OK)
            return st;
        v = k * sqrt(ve);
        break;
    }
    case ARW_STATISTIC_DRMS:
        if (e == n)
            return ARW_ERR_INVALID_ARGUMENT;
        v = r->statistic.value * sqrt(ve + vn);
        break;
    case ARW_STATISTIC_CIRCLE: {
        if (e == n)
            return ARW_ERR_INVALID_ARGUMENT;
        int cov = r->quantity == ARW_Q_POSITION_HORIZONTAL ? ARW_MOMENT_POSITION_EN
                                                           : ARW_MOMENT_VELOCITY_EN;
        double c = weighted(s, cov, u), cmax = sqrt(ve * vn);
        c = fmax(-cmax, fmin(cmax, c)); /* |correlation| <= 1 up to round-off */
        double p[2][2] = {{ve, c}, {c, vn}};
        if (ve + vn == 0.0) {
            v = 0.0;
            break;
        }
        arw_status st = arw_stat_circular_radius(p, r->statistic.value, &v);
        if (st != ARW_OK)
            return st;
        break;
    }
    default:
        return ARW_ERR_INVALID_ARGUMENT;
    }
    *value_si = v;
    return ARW_OK;
}

/* Values at n times through fn. */
static arw_status values_at(const arw_requirement *r, arw_sensitivity_fn fn, void *ctx,
                            const double k[3], const double *t, size_t n, double *val)
{
    double (*s)[ARW_MOMENT_COUNT][3] = malloc((n ? n : 1) * sizeof *s);
    if (!s)
        return ARW_ERR_NO_MEMORY;
    arw_status st = fn(ctx, t, n, s);
    for (size_t i = 0; st == ARW_OK && i < n; i++)
        st = arw_requirement_value(r, s[i], k, &val[i]);
    free(s);
    return st;
}

#define REFINE_POINTS 9
#define MAX_CANDIDATES 4096

/* Refines nc window candidates together: REFINE_POINTS samples across each
 * bracket [lo, hi], then the bracket shrinks around the best one (best_t,
 * best_v), until every bracket is within ARW_WINDOW_TOL_S. */
static arw_status refine_candidates(const arw_requirement *r, arw_sensitivity_fn fn, void *ctx,
                                    const double arw_rad_per_sqrt_s[3], size_t nc, double *lo,
                                    double *hi, double *best_t, double *best_v)
{
    double *t = malloc((nc ? nc : 1) * REFINE_POINTS * sizeof *t);
    double *val = malloc((nc ? nc : 1) * REFINE_POINTS * sizeof *val);
    arw_status st = (!t || !val) ? ARW_ERR_NO_MEMORY : ARW_OK;
    for (int round = 0; st == ARW_OK && round < 60; round++) {
        double widest = 0.0;
        for (size_t c = 0; c < nc; c++)
            widest = fmax(widest, hi[c] - lo[c]);
        if (widest <= ARW_WINDOW_TOL_S)
            break;
        for (size_t c = 0; c < nc; c++)
            for (int j = 0; j < REFINE_POINTS; j++)
                t[c * REFINE_POINTS + (size_t)j] =
                    lo[c] + (hi[c] - lo[c]) * (j + 1.0) / (REFINE_POINTS + 1.0);
        st = values_at(r, fn, ctx, arw_rad_per_sqrt_s, t, nc * REFINE_POINTS, val);
        for (size_t c = 0; st == ARW_OK && c < nc; c++) {
            double step = (hi[c] - lo[c]) / (REFINE_POINTS + 1.0);
            for (int j = 0; j < REFINE_POINTS; j++) {
                size_t q = c * REFINE_POINTS + (size_t)j;
                if (val[q] > best_v[c]) {
                    best_v[c] = val[q];
                    best_t[c] = t[q];
                }
            }
            lo[c] = fmax(r->window_s[0], best_t[c] - step);
            hi[c] = fmin(r->window_s[1], best_t[c] + step);
        }
    }
    free(t);
    free(val);
    return st;
}

size_t arw__window_grid(const arw_requirement *r, double *t)
{
    double t0 = r->window_s[0], t1 = r->window_s[1];
    size_t n = (size_t)ceil((t1 - t0) / ARW_WINDOW_STEP_S) + 1;
    if (n < 3)
        n = 3;
    double h = (t1 - t0) / (double)(n - 1);
    for (size_t i = 0; t && i < n; i++)
        t[i] = i + 1 == n ? t1 : t0 + h * (double)i;
    return n;
}

arw_status arw_requirement_worst(const arw_requirement *r, arw_sensitivity_fn fn, void *ctx,
                                 const double arw_rad_per_sqrt_s[3], double *worst_value_si,
                                 double *worst_time_s)
{
    return arw__requirement_worst_grid(r, fn, ctx, arw_rad_per_sqrt_s, NULL, worst_value_si,
                                       worst_time_s);
}

arw_status arw__requirement_worst_grid(const arw_requirement *r, arw_sensitivity_fn fn, void *ctx,
                                       const double arw_rad_per_sqrt_s[3],
                                       double (*grid_s)[ARW_MOMENT_COUNT][3],
                                       double *worst_value_si, double *worst_time_s)
{
    return arw__requirement_peaks_grid(r, fn, ctx, arw_rad_per_sqrt_s, grid_s, INFINITY, 0, NULL,
                                       NULL, NULL, worst_value_si, worst_time_s);
}

arw_status arw__requirement_peaks_grid(const arw_requirement *r, arw_sensitivity_fn fn, void *ctx,
                                       const double arw_rad_per_sqrt_s[3],
                                       double (*grid_s)[ARW_MOMENT_COUNT][3], double threshold_si,
                                       size_t max_peaks, double *peak_t, double *peak_v,
                                       size_t *n_peaks, double *worst_value_si, double *worst_time_s)
{
    if (n_peaks)
        *n_peaks = 0;
    if (!r || !fn || !arw_rad_per_sqrt_s || !worst_value_si || !worst_time_s ||
        (max_peaks && (!peak_t || !peak_v || !n_peaks)))
        return ARW_ERR_INVALID_ARGUMENT;
    arw_status st = ARW_OK;
    double *t = NULL, *val = NULL, *lo = NULL, *hi = NULL, *best_t = NULL, *best_v = NULL;
    double wv = -INFINITY, wt = NAN;
    size_t n;
    if (!r->window) {
        n = r->time_count;
        if (n == 0 || !r->times_s)
            return ARW_ERR_INVALID_ARGUMENT;
        val = malloc(n * sizeof *val);
        if (!val)
            return ARW_ERR_NO_MEMORY;
        st = values_at(r, fn, ctx, arw_rad_per_sqrt_s, r->times_s, n, val);
        for (size_t i = 0; st == ARW_OK && i < n; i++)
            if (val[i] > wv) {
                wv = val[i];
                wt = r->times_s[i];
            }
        goto done;
    }
    if (!(r->window_s[1] > r->window_s[0]) || !(r->window_s[0] >= 0.0))
        return ARW_ERR_OUT_OF_RANGE;
    /* 1. a grid at most ARW_WINDOW_STEP_S apart */
    n = arw__window_grid(r, NULL);
    t = malloc(n * sizeof *t);
    val = malloc(n * sizeof *val);
    if (!t || !val) {
        st = ARW_ERR_NO_MEMORY;
        goto done;
    }
    arw__window_grid(r, t);
    if (grid_s) {
        for (size_t i = 0; st == ARW_OK && i < n; i++)
            st = arw_requirement_value(r, grid_s[i], arw_rad_per_sqrt_s, &val[i]);
    } else {
        st = values_at(r, fn, ctx, arw_rad_per_sqrt_s, t, n, val);
    }
    if (st != ARW_OK)
        goto done;
    double gmax = -INFINITY;
    for (size_t i = 0; i < n; i++)
        if (val[i] > gmax) {
            gmax = val[i];
            wv = val[i];
            wt = t[i];
        }
    /* 2. the local maxima that could hold the peak, or exceed the
     * threshold: between grid points a sigma curve rises by far less than
     * 5 % at this spacing */
    size_t nc = 0;
    double floor_v = 0.95 * gmax;
    if (max_peaks)
        floor_v = fmin(floor_v, 0.95 * threshold_si);
    lo = malloc(MAX_CANDIDATES * sizeof *lo);
    hi = malloc(MAX_CANDIDATES * sizeof *hi);
    best_t = malloc(MAX_CANDIDATES * sizeof *best_t);
    best_v = malloc(MAX_CANDIDATES * sizeof *best_v);
    if (!lo || !hi || !best_t || !best_v) {
        st = ARW_ERR_NO_MEMORY;
        goto done;
    }
    for (size_t i = 0; i < n && nc < MAX_CANDIDATES; i++) {
        int left = i == 0 || val[i] >= val[i - 1], right = i + 1 == n || val[i] >= val[i + 1];
        if (left && right && val[i] >= floor_v) {
            lo[nc] = i == 0 ? t[0] : t[i - 1];
            hi[nc] = i + 1 == n ? t[n - 1] : t[i + 1];
            best_t[nc] = t[i];
            best_v[nc] = val[i];
            nc++;
        }
    }
    /* 3. refine every candidate together */
    st = refine_candidates(r, fn, ctx, arw_rad_per_sqrt_s, nc, lo, hi, best_t, best_v);
    if (st != ARW_OK)
        goto done;
    for (size_t c = 0; c < nc; c++) {
        if (best_v[c] > wv) {
            wv = best_v[c];
            wt = best_t[c];
        }
        if (max_peaks && best_v[c] > threshold_si) {
            size_t q = *n_peaks;
            if (q == max_peaks) { /* full: replace the lowest kept peak */
                q = 0;
                for (size_t j = 1; j < max_peaks; j++)
                    if (peak_v[j] < peak_v[q])
                        q = j;
                if (!(best_v[c] > peak_v[q]))
                    continue;
            } else {
                (*n_peaks)++;
            }
            peak_t[q] = best_t[c];
            peak_v[q] = best_v[c];
        }
    }
done:
    free(t);
    free(val);
    free(lo);
    free(hi);
    free(best_t);
    free(best_v);
    if (st == ARW_OK) {
        *worst_value_si = wv;
        *worst_time_s = wt;
    }
    return st;
}
