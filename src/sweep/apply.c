/*
 * sweep/apply.c - a grid point applied to a base mission: the case's
 * attitude history and its requirements (rules in arwalloc/sweep.h and
 * docs/sweeps.md).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "arwalloc/attitude.h"
#include "arwalloc/sweep.h"
#include "core/core_internal.h"
#include "mission/history_internal.h"

/* The held pieces of base that start before end_s, as segments. */
static arw_status held_segments(const arw_history *base, double end_s,
                                arw_attitude_sample **out, size_t *n, int *constant)
{
    size_t cap = 16, m = 0, hint = 0;
    arw_attitude_sample *seg = malloc(cap * sizeof *seg);
    double first[3][3];
    double dur = arw_history_duration_s(base);
    *constant = 1;
    if (!seg)
        return ARW_ERR_NO_MEMORY;
    double t = 0.0;
    for (;;) {
        arw__piece pc;
        arw__history_piece_at(base, t, &hint, &pc);
        if (m == cap) {
            arw_attitude_sample *g = realloc(seg, 2 * cap * sizeof *seg);
            if (!g) {
                free(seg);
                return ARW_ERR_NO_MEMORY;
            }
            seg = g;
            cap *= 2;
        }
        seg[m].time_s = pc.t0;
        arw_attitude_angles(pc.c_bn, &seg[m].heading_rad, &seg[m].pitch_rad, &seg[m].roll_rad);
        if (m == 0)
            memcpy(first, pc.c_bn, sizeof first);
        else if (memcmp(first, pc.c_bn, sizeof first) != 0)
            *constant = 0;
        m++;
        if (!(pc.t1 < end_s && pc.t1 < dur && pc.t1 > t))
            break;
        t = pc.t1;
    }
    *out = seg;
    *n = m;
    return ARW_OK;
}

arw_status arw_sweep_apply_history(const arw_history *base, const arw_sweep_point *p,
                                   double rotation_rate_rad_per_s, arw_history **out,
                                   char *err, size_t err_size)
{
    if (!out)
        return ARW_ERR_INVALID_ARGUMENT;
    *out = NULL;
    if (!base || !p) {
        arw__set_err(err, err_size, "no base history or point given");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    double dur = (p->set & ARW_SWEEP_DURATION) ? p->duration_s : arw_history_duration_s(base);
    if (!isfinite(dur) || !(dur > 0.0)) {
        arw__set_err(err, err_size, "duration %s h (allowed: finite, > 0 h)", arw__num(dur / ARW_HOUR_S).s);
        return ARW_ERR_OUT_OF_RANGE;
    }
    if ((p->set & ARW_SWEEP_HEADING) && !isfinite(p->heading_rad)) {
        arw__set_err(err, err_size, "heading is not finite (allowed: any finite angle)");
        return ARW_ERR_NOT_FINITE;
    }
    arw_rotation rot;
    int rotating = arw__history_rotation(base, &rot);
    int want = (p->set & ARW_SWEEP_ROTATION) ? p->rotation != 0 : rotating;
    if (dur == arw_history_duration_s(base) && !(p->set & ARW_SWEEP_HEADING) && want == rotating) {
        /* nothing changes: the base itself, exactly */
        *out = arw_history_copy(base);
        if (!*out) {
            arw__set_err(err, err_size, "out of memory (copying the attitude history)");
            return ARW_ERR_NO_MEMORY;
        }
        return ARW_OK;
    }
    if (rotating) {
        if (p->set & ARW_SWEEP_HEADING)
            rot.base_heading_rad = p->heading_rad;
        if (!want) /* stationary at the base (vehicle) attitude */
            return arw_history_constant(rot.base_heading_rad, rot.base_pitch_rad,
                                        rot.base_roll_rad, dur, out);
        return arw_history_from_rotation(&rot, dur, out, err, err_size);
    }
    arw_attitude_sample *seg = NULL;
    size_t n = 0;
    int constant = 1;
    arw_status st = held_segments(base, dur, &seg, &n, &constant);
    if (st != ARW_OK) {
        arw__set_err(err, err_size, "out of memory (copying the attitude history)");
        return st;
    }
    if (p->set & ARW_SWEEP_HEADING) {
        double turn = p->heading_rad - seg[0].heading_rad;
        seg[0].heading_rad = p->heading_rad;
        for (size_t k = 1; k < n; k++)
            seg[k].heading_rad += turn;
    }
    if (want) {
        if (!constant) {
            arw__set_err(err, err_size, "rotation on: the base attitude varies (%zu held attitudes "
                    "within the %s h; allowed: a base with a constant attitude or its own "
                    "rotation)", n, arw__num(dur / ARW_HOUR_S).s);
            st = ARW_ERR_INVALID_ARGUMENT;
        } else if (!isfinite(rotation_rate_rad_per_s) || rotation_rate_rad_per_s == 0.0) {
            arw__set_err(err, err_size, "rotation rate %s deg/s (allowed: nonzero, up to %g deg/s)",
                    arw__num(rotation_rate_rad_per_s / ARW_DEG_TO_RAD).s,
                    ARW_ROTATION_MAX_RATE_DEG_PER_S);
            st = ARW_ERR_OUT_OF_RANGE;
        } else {
            arw_rotation r = {.kind = ARW_ROTATION_CONTINUOUS,
                              .base_heading_rad = seg[0].heading_rad,
                              .base_pitch_rad = seg[0].pitch_rad,
                              .base_roll_rad = seg[0].roll_rad,
                              .axis_count = 1,
                              .axes = {2, 0},
                              .rate_rad_per_s = {rotation_rate_rad_per_s, 0.0}};
            st = arw_history_from_rotation(&r, dur, out, err, err_size);
        }
    } else {
        st = arw_history_from_segments(seg, n, dur, out, err, err_size);
    }
    free(seg);
    return st;
}

/* ---- requirements ---- */

static int is_end(double t_s, double base_s)
{
    return fabs(t_s - base_s) <= ARW_SWEEP_END_TOL * base_s;
}

static void req_name(const arw_requirement *q, size_t i, char buf[80])
{
    if (q->id[0])
        snprintf(buf, 80, "'%s'", q->id);
    else
        snprintf(buf, 80, "#%zu", i + 1);
}

/* The case's copy of base: every requirement as it is, with its times
 * moved or cut (the rules in sweep.h), built with arw_requirements_add. */
arw_status arw_sweep_apply_requirements(const arw_requirements *base, double base_duration_s,
                                        double duration_s, const char *label,
                                        arw_requirements **out, char *err, size_t err_size)
{
    if (!out)
        return ARW_ERR_INVALID_ARGUMENT;
    *out = NULL;
    if (!base) {
        arw__set_err(err, err_size, "no requirements given");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    if (!(base_duration_s > 0.0) || !isfinite(base_duration_s) || !(duration_s > 0.0) ||
        !isfinite(duration_s)) {
        arw__set_err(err, err_size, "durations %s s and %s s (allowed: finite, > 0 s)",
                arw__num(base_duration_s).s, arw__num(duration_s).s);
        return ARW_ERR_OUT_OF_RANGE;
    }
    if (!label || !label[0])
        label = "requirements";
    size_t n = arw_requirements_count(base), most = 0;
    if (n == 0) {
        arw__set_err(err, err_size, "%s: no requirements (the set is empty)", label);
        return ARW_ERR_INVALID_ARGUMENT;
    }
    for (size_t i = 0; i < n; i++)
        if (arw_requirements_get(base, i)->time_count > most)
            most = arw_requirements_get(base, i)->time_count;
    arw_requirements *set = NULL;
    double *times = most ? malloc(most * sizeof *times) : NULL;
    char msg[256] = "", name[80] = "";
    int own = 0; /* err holds this function's own message */
    arw_status st = (most && !times) ? ARW_ERR_NO_MEMORY
                                     : arw_requirements_create(duration_s, &set, msg, sizeof msg);
    for (size_t i = 0; st == ARW_OK && i < n; i++) {
        const arw_requirement *q = arw_requirements_get(base, i);
        arw_requirement r = *q; /* id, quantity, statistic and limit as they are */
        req_name(q, i, name);
        if (q->window) {
            if (is_end(r.window_s[1], base_duration_s) || r.window_s[1] > duration_s)
                r.window_s[1] = duration_s;
            if (!(r.window_s[0] < r.window_s[1])) {
                arw__set_err(err, err_size, "%s: requirement %s: its window starts at %s h, not before "
                        "the case's end at %s h (allowed: windows that start before the end; "
                        "a window's end is cut to the case's duration)", label, name,
                        arw__num(r.window_s[0] / ARW_HOUR_S).s, arw__num(duration_s / ARW_HOUR_S).s);
                st = ARW_ERR_OUT_OF_RANGE;
                own = 1;
                break;
            }
        } else {
            for (size_t j = 0; j < q->time_count; j++) {
                double ts = q->times_s[j];
                if (is_end(ts, base_duration_s)) {
                    ts = duration_s;
                } else if (ts > duration_s) {
                    arw__set_err(err, err_size, "%s: requirement %s: at_h %s h is beyond the case's "
                            "%s h (allowed: times up to the duration; a time equal to the base "
                            "duration %s h moves to the case's end)", label, name,
                            arw__num(ts / ARW_HOUR_S).s, arw__num(duration_s / ARW_HOUR_S).s,
                            arw__num(base_duration_s / ARW_HOUR_S).s);
                    st = ARW_ERR_OUT_OF_RANGE;
                    own = 1;
                    break;
                }
                times[j] = ts;
            }
            r.times_s = times;
        }
        if (st == ARW_OK)
            st = arw_requirements_add(set, &r, msg, sizeof msg);
    }
    free(times);
    if (st != ARW_OK) {
        if (st == ARW_ERR_NO_MEMORY)
            arw__set_err(err, err_size, "%s: out of memory (copying the requirements)", label);
        else if (!own) /* the builder refused the copy */
            arw__set_err(err, err_size, "%s: requirement %s: %s", label, name, msg);
        arw_requirements_destroy(set);
        return st;
    }
    arw__set_err(err, err_size, "%s", "");
    *out = set;
    return ARW_OK;
}
