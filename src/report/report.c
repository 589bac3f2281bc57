/*
 * report/report.c - the numbers of a requirement report (arwalloc/report.h).
 *
 * For each mission a mission evaluator (eval/mission_eval.h, the one the
 * allocator uses): a CLOSED and an EXACT model at its latitude, and the
 * sensitivities S_mi(t) at the requirement times and on a uniform grid
 * (Eq. 13 with Eq. 16's time-varying Q).  The variance of every output is linear in
 * u_i = K_i^2, var_m = sum_i u_i S_mi (docs/derivations.md, section 2), so each gyro's share
 * is u_i S_mi / var_m.  The 10 %-worse values are recomputed with
 * arw_requirement_worst (a new search of the times or window), and also
 * estimated from the shares.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "arwalloc/attitude.h"
#include "arwalloc/report.h"
#include "eval/mission_eval.h"
#include "reqs/evaluate_internal.h"
#include "core/core_internal.h"

/* A mission's curve: the points on the grid of the last run. */
typedef struct rep_curve {
    size_t n_points;
    arw_report_point *points;
} rep_curve;

struct arw_report {
    arw__mission_eval *missions; /* models, history, requirements, caches */
    rep_curve *curve;             /* per mission, after a run */
    size_t n_missions;
    arw_report_row *reqs;
    double **curves; /* one per requirement */
    size_t n_reqs;
    char errmsg[256];
};

#define fail(h, st, ...) ARW__FAIL((h)->errmsg, (st), __VA_ARGS__)

arw_report *arw_report_create(void)
{
    return calloc(1, sizeof(arw_report));
}

static void clear_results(arw_report *r)
{
    for (size_t m = 0; m < r->n_missions; m++) {
        free(r->curve[m].points);
        r->curve[m].points = NULL;
        r->curve[m].n_points = 0;
    }
    for (size_t k = 0; k < r->n_reqs; k++)
        free(r->curves[k]);
    free(r->curves);
    free(r->reqs);
    r->curves = NULL;
    r->reqs = NULL;
    r->n_reqs = 0;
}

void arw_report_destroy(arw_report *r)
{
    if (!r)
        return;
    clear_results(r);
    for (size_t m = 0; m < r->n_missions; m++)
        arw__mission_eval_release(&r->missions[m]);
    free(r->missions);
    free(r->curve);
    free(r);
}

arw_status arw_report_add_mission(arw_report *r, const arw_earth *earth, double latitude_rad,
                                  const arw_history *h, const arw_requirements *reqs)
{
    if (!r || !h || !reqs)
        return ARW_ERR_INVALID_ARGUMENT;
    rep_curve *grown = realloc(r->curve, (r->n_missions + 1) * sizeof *grown);
    if (!grown)
        return fail(r, ARW_ERR_NO_MEMORY, "out of memory adding a mission");
    r->curve = grown;
    r->curve[r->n_missions] = (rep_curve){0, NULL};
    char err[256];
    arw_status st = arw__mission_evals_add(&r->missions, &r->n_missions, earth, latitude_rad, h,
                                           reqs, err, sizeof err);
    if (st != ARW_OK)
        return fail(r, st, "%s", err);
    return ARW_OK;
}

static double margin(double limit, double v)
{
    return 100.0 * (limit - v) / limit;
}

static arw_status run_requirement(arw_report *r, const arw__mission_eval *ms, const arw_requirement *q,
                                  const double k[3], arw_report_row *out)
{
    arw__mission_eval_ctx closed = {ms, 0};
    out->limit_si = q->limit_si;
    arw_status st = arw_requirement_worst(q, arw__mission_eval_fn, &closed, k, &out->predicted_si,
                                          &out->worst_time_s);
    if (st != ARW_OK)
        return fail(r, st, "requirement %zu of mission %zu: %s", out->requirement + 1,
                    out->mission, arw_status_to_string(st));
    out->margin_percent = margin(q->limit_si, out->predicted_si);
    double s[1][ARW_MOMENT_COUNT][3];
    double t = out->worst_time_s;
    st = arw__mission_eval_sensitivity(ms, 1, &t, 1, s);
    if (st == ARW_OK)
        st = arw_requirement_value(q, s[0], k, &out->exact_si);
    if (st == ARW_OK)
        st = arw__mission_eval_sensitivity(ms, 0, &t, 1, s);
    if (st != ARW_OK)
        return fail(r, st, "requirement %zu of mission %zu at %.10g h: %s", out->requirement + 1,
                    out->mission, t / ARW_HOUR_S, arw_status_to_string(st));
    int e, n;
    arw__quantity_outputs(q->quantity, &e, &n);
    double part[3], total = 0.0;
    for (int i = 0; i < 3; i++) {
        double u = k[i] * k[i];
        part[i] = fmax(0.0, u * s[0][e][i]) + (n != e ? fmax(0.0, u * s[0][n][i]) : 0.0);
        total += part[i];
    }
    const double f = ARW_REPORT_WORSE_FACTOR;
    for (int i = 0; i < 3; i++) {
        out->share[i] = total > 0.0 ? part[i] / total : 0.0;
        double kw[3] = {k[0], k[1], k[2]};
        kw[i] *= f;
        st = arw_requirement_worst(q, arw__mission_eval_fn, &closed, kw, &out->worse_si[i], &out->worse_time_s[i]);
        if (st != ARW_OK)
            return fail(r, st, "requirement %zu of mission %zu, gyro %c 10 %% worse: %s",
                        out->requirement + 1, out->mission, "xyz"[i], arw_status_to_string(st));
        out->worse_margin_percent[i] = margin(q->limit_si, out->worse_si[i]);
        out->worse_linear_margin_percent[i] =
            margin(q->limit_si, out->predicted_si * sqrt(1.0 + (f * f - 1.0) * out->share[i]));
    }
    return ARW_OK;
}

static arw_status run_curves(arw_report *r, const arw__mission_eval *ms, rep_curve *cv, size_t m,
                             const double k[3], size_t n)
{
    double dur = arw_history_duration_s(ms->h);
    double *t = malloc(n * sizeof *t);
    double (*s)[ARW_MOMENT_COUNT][3] = malloc(n * sizeof *s);
    cv->points = calloc(n, sizeof *cv->points);
    arw_status st = (!t || !s || !cv->points) ? ARW_ERR_NO_MEMORY : ARW_OK;
    if (st != ARW_OK) {
        fail(r, st, "out of memory for the curves");
        goto cleanup;
    }
    for (size_t i = 0; i < n; i++)
        t[i] = i + 1 == n ? dur : dur * (double)i / (double)(n - 1);
    st = arw__mission_eval_sensitivity(ms, 0, t, n, s);
    if (st != ARW_OK) {
        fail(r, st, "mission %zu curves: %s", m, arw_status_to_string(st));
        goto cleanup;
    }
    cv->n_points = n;
    for (size_t i = 0; i < n; i++) {
        arw_report_point *p = &cv->points[i];
        double c[3][3];
        p->time_s = t[i];
        st = arw_history_dcm(ms->h, t[i], c);
        if (st != ARW_OK) {
            fail(r, st, "mission %zu attitude at %.10g h: %s", m, t[i] / ARW_HOUR_S,
                 arw_status_to_string(st));
            goto cleanup;
        }
        arw_attitude_angles(c, &p->heading_rad, &p->pitch_rad, &p->roll_rad);
        arw_errors_from_sensitivity(t[i], s[i], k, &p->errors);
    }
    /* the requirement statistics along the same grid */
    for (size_t q = 0; q < r->n_reqs; q++) {
        if (r->reqs[q].mission != m)
            continue;
        const arw_requirement *rq = arw_requirements_get(ms->reqs, r->reqs[q].requirement);
        r->curves[q] = malloc(n * sizeof **r->curves);
        if (!r->curves[q]) {
            st = fail(r, ARW_ERR_NO_MEMORY, "out of memory for the curves");
            goto cleanup;
        }
        for (size_t i = 0; st == ARW_OK && i < n; i++)
            st = arw_requirement_value(rq, s[i], k, &r->curves[q][i]);
        if (st != ARW_OK) {
            fail(r, st, "requirement curve: %s", arw_status_to_string(st));
            goto cleanup;
        }
    }
cleanup:
    free(t);
    free(s);
    return st;
}

arw_status arw_report_run(arw_report *r, const double arw_rad_per_sqrt_s[3], size_t curve_points)
{
    if (!r || !arw_rad_per_sqrt_s)
        return ARW_ERR_INVALID_ARGUMENT;
    r->errmsg[0] = '\0';
    clear_results(r);
    if (r->n_missions == 0)
        return fail(r, ARW_ERR_STATE, "add at least one mission before run");
    if (curve_points == 0)
        curve_points = ARW_REPORT_DEFAULT_CURVE_POINTS;
    if (curve_points < 2 || curve_points > 1000000)
        return fail(r, ARW_ERR_OUT_OF_RANGE, "curve points %zu (allowed: 2 to 1000000)", curve_points);
    for (int i = 0; i < 3; i++) {
        if (!isfinite(arw_rad_per_sqrt_s[i]))
            return fail(r, ARW_ERR_NOT_FINITE, "ARW of gyro %c is not finite", "xyz"[i]);
        if (!(arw_rad_per_sqrt_s[i] > 0.0))
            return fail(r, ARW_ERR_OUT_OF_RANGE, "ARW of gyro %c must be > 0", "xyz"[i]);
    }
    size_t n = 0;
    for (size_t m = 0; m < r->n_missions; m++)
        n += arw_requirements_count(r->missions[m].reqs);
    r->reqs = calloc(n ? n : 1, sizeof *r->reqs);
    r->curves = calloc(n ? n : 1, sizeof *r->curves);
    if (!r->reqs || !r->curves) {
        clear_results(r);
        return fail(r, ARW_ERR_NO_MEMORY, "out of memory");
    }
    r->n_reqs = n;
    arw_status st = ARW_OK;
    for (size_t m = 0; st == ARW_OK && m < r->n_missions; m++) {
        st = arw__mission_eval_prepare(&r->missions[m], 0);
        if (st != ARW_OK) {
            clear_results(r);
            return fail(r, st, "mission %zu: %s", m, arw_status_to_string(st));
        }
    }
    size_t k = 0;
    for (size_t m = 0; st == ARW_OK && m < r->n_missions; m++) {
        const arw__mission_eval *ms = &r->missions[m];
        for (size_t i = 0; st == ARW_OK && i < arw_requirements_count(ms->reqs); i++, k++) {
            r->reqs[k].mission = m;
            r->reqs[k].requirement = i;
            st = run_requirement(r, ms, arw_requirements_get(ms->reqs, i), arw_rad_per_sqrt_s,
                                 &r->reqs[k]);
        }
    }
    for (size_t m = 0; st == ARW_OK && m < r->n_missions; m++)
        st = run_curves(r, &r->missions[m], &r->curve[m], m, arw_rad_per_sqrt_s, curve_points);
    if (st != ARW_OK)
        clear_results(r);
    return st;
}

size_t arw_report_requirement_count(const arw_report *r)
{
    return r ? r->n_reqs : 0;
}

arw_status arw_report_requirement(const arw_report *r, size_t k, arw_report_row *out)
{
    if (!r || !out || k >= r->n_reqs)
        return ARW_ERR_INVALID_ARGUMENT;
    *out = r->reqs[k];
    return ARW_OK;
}

const double *arw_report_requirement_curve(const arw_report *r, size_t k)
{
    return (r && k < r->n_reqs) ? r->curves[k] : NULL;
}

size_t arw_report_mission_count(const arw_report *r)
{
    return r ? r->n_missions : 0;
}

size_t arw_report_curve_length(const arw_report *r, size_t mission)
{
    return (r && mission < r->n_missions) ? r->curve[mission].n_points : 0;
}

arw_status arw_report_curve_point(const arw_report *r, size_t mission, size_t k,
                                  arw_report_point *out)
{
    if (!r || !out || mission >= r->n_missions || k >= r->curve[mission].n_points)
        return ARW_ERR_INVALID_ARGUMENT;
    *out = r->curve[mission].points[k];
    return ARW_OK;
}

const char *arw_report_errmsg(const arw_report *r)
{
    return r ? r->errmsg : "";
}
