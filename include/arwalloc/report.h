/*
 * arwalloc/report.h - the content of a requirement report: for an allocated
 * set of gyros, every requirement's value by the closed and the exact model,
 * each gyro's share of it, what a gyro 10 % worse does to its margin, and the
 * sigma curves over each mission.
 *
 * The SHA-256 digests of the inputs are those of arwalloc/sha256.h.
 *
 * arw_report is an opaque handle: create, add missions, run, read, destroy.
 * It copies the attitude histories and the requirement sets it is given.
 * Arrays it returns are owned by it and valid until the next run or destroy.
 * A report is not thread safe; distinct reports are independent.  arw_report_destroy(NULL) is a no-op.
 */
#ifndef ARWALLOC_REPORT_H
#define ARWALLOC_REPORT_H

#include <stddef.h>

#include "arwalloc/attitude.h"
#include "arwalloc/common.h"
#include "arwalloc/mission.h"
#include "arwalloc/model.h"
#include "arwalloc/predict.h"
#include "arwalloc/requirements.h"
#include "arwalloc/sha256.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- report content ---- */

/* "10 % worse": a gyro's ARW coefficient times this factor. */
#define ARW_REPORT_WORSE_FACTOR 1.1
/* Default number of points of the sigma curves (0 to the mission duration). */
#define ARW_REPORT_DEFAULT_CURVE_POINTS 241

/* One requirement at the given gyros.  Values in SI (m, m/s, rad), times in s,
 * margins 100 (limit - value) / limit. */
typedef struct arw_report_row {
    size_t mission;      /* index in the order missions were added */
    size_t requirement;  /* index in that mission's set */
    double limit_si;
    double predicted_si; /* CLOSED model: the worst value over its times or window */
    double worst_time_s; /* where it occurs */
    double exact_si;     /* EXACT model (Van Loan) at worst_time_s */
    double margin_percent;
    /* Each gyro's part of the variance at worst_time_s: u_i S_i / sum_j u_j S_j
     * (u = K^2).  Exact for a scalar quantity (the variance is linear in u).
     * For a horizontal one, the share of the trace of the 2x2 covariance:
     * exact for DRMS^2, and the split used for CEP too (CEP is not a sum of
     * per-gyro parts).  All 0 where the variance is 0. */
    double share[3];
    /* Gyro i's ARW times ARW_REPORT_WORSE_FACTOR, the others unchanged:
     * recomputed worst value (a new search of the times or window), its
     * time and margin. */
    double worse_si[3];
    double worse_time_s[3];
    double worse_margin_percent[3];
    /* The linear estimate from the shares at worst_time_s:
     * value * sqrt(1 + (f^2 - 1) share_i), f = ARW_REPORT_WORSE_FACTOR; exact
     * for sigma and DRMS at a fixed worst time. */
    double worse_linear_margin_percent[3];
} arw_report_row;

/* One point of a mission's curves. */
typedef struct arw_report_point {
    double time_s;
    double heading_rad, pitch_rad, roll_rad; /* attitude from the history (arw_history_dcm) */
    arw_errors errors;                       /* CLOSED model, 1-sigma and shares */
} arw_report_point;

typedef struct arw_report arw_report;

/* NULL when out of memory. */
ARW_API arw_report *arw_report_create(void);
ARW_API void arw_report_destroy(arw_report *r);

/* As arw_allocator_add_mission: Earth (NULL: default), latitude, history
 * (copied), requirements (copied; times within the history's duration). */
ARW_API arw_status arw_report_add_mission(arw_report *r, const arw_earth *earth,
                                          double latitude_rad, const arw_history *h,
                                          const arw_requirements *reqs);

/* Evaluates everything for per-axis ARW in rad/sqrt(s) (finite, > 0), with
 * curve_points >= 2 points per mission from 0 to its duration (0: the
 * default). */
ARW_API arw_status arw_report_run(arw_report *r, const double arw_rad_per_sqrt_s[3],
                                  size_t curve_points);

/* In mission order, each mission's requirements in their order. */
ARW_API size_t arw_report_requirement_count(const arw_report *r);
ARW_API arw_status arw_report_requirement(const arw_report *r, size_t k,
                                          arw_report_row *out);
/* The statistic of requirement k at every curve point of its mission (SI),
 * arw_report_curve_length(r, that mission) values; NULL before run or for a
 * bad k. */
ARW_API const double *arw_report_requirement_curve(const arw_report *r, size_t k);

ARW_API size_t arw_report_mission_count(const arw_report *r);
ARW_API size_t arw_report_curve_length(const arw_report *r, size_t mission);
ARW_API arw_status arw_report_curve_point(const arw_report *r, size_t mission, size_t k,
                                          arw_report_point *out);

/* The last error's message; "" when there is none.  Never NULL. */
ARW_API const char *arw_report_errmsg(const arw_report *r);

#ifdef __cplusplus
}
#endif
#endif
