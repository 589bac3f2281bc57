/*
 * arwalloc/predict.h - navigation errors caused by gyro ARW over a mission.
 *
 * arw_predictor is an opaque handle: create, set, run, read, destroy.  A
 * predictor is not thread safe; distinct predictors are independent.
 * Defaults after create: the paper's case (latitude 39.9121 deg, default
 * Earth, CLOSED model, level attitude with heading 0, body gyros), no times.
 */
#ifndef ARWALLOC_PREDICT_H
#define ARWALLOC_PREDICT_H

#include <stddef.h>

#include "arwalloc/common.h"
#include "arwalloc/mission.h"
#include "arwalloc/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Errors at one time.  share[m][i] is the fraction of the variance of output
 * m caused by gyro axis i (x, y, z; or E, N, U in navigation-axis mode); the
 * three add up to 1, or are all 0 where the variance is 0. */
typedef struct arw_errors {
    double time_s;
    double position_east_m, position_north_m, position_horizontal_m;
    double velocity_east_mps, velocity_north_mps, velocity_horizontal_mps;
    double heading_rad, tilt_east_rad, tilt_north_rad;
    double position_cov_m2[2][2];          /* east-north covariance of position */
    double velocity_cov_m2ps2[2][2];       /* east-north covariance of velocity, (m/s)^2 */
    double share[ARW_OUTPUT_COUNT][3];
} arw_errors;

/* 1-sigma of output m from an arw_errors (SI units as in arw_output). */
ARW_API double arw_errors_sigma(const arw_errors *e, arw_output m);

/* Errors from sensitivities s (arw_moments_body_sensitivity) and per-axis
 * ARW coefficients in rad/sqrt(s) (finite, >= 0; not checked here). */
ARW_API void arw_errors_from_sensitivity(double time_s, double s[ARW_MOMENT_COUNT][3],
                                         const double arw_rad_per_sqrt_s[3], arw_errors *out);

/* The paper's Section 3 case, the defaults of a new predictor and of the
 * CLI: latitude 39.9121 deg, 0.003 deg/sqrt(h) on each axis. */
#define ARW_PAPER_LATITUDE_DEG 39.9121
#define ARW_PAPER_ARW_DEG_PER_SQRT_H 0.003

typedef struct arw_predictor arw_predictor;

/* NULL when out of memory. */
ARW_API arw_predictor *arw_predictor_create(void);
ARW_API void arw_predictor_destroy(arw_predictor *p);

/* Setters check their values; on error the predictor keeps its old value and
 * arw_predictor_errmsg() says what was wrong. */
ARW_API arw_status arw_predictor_set_earth(arw_predictor *p, const arw_earth *earth);
ARW_API arw_status arw_predictor_set_latitude(arw_predictor *p, double latitude_rad);
ARW_API arw_status arw_predictor_set_model(arw_predictor *p, arw_model_kind kind);
/* A constant attitude (angles in rad). */
ARW_API arw_status arw_predictor_set_attitude(arw_predictor *p, double heading_rad,
                                              double pitch_rad, double roll_rad);
/* A time-varying attitude (copied; see mission.h).  Report times must then
 * lie within its duration.  A later set_attitude or set_navigation_axes
 * replaces it. */
ARW_API arw_status arw_predictor_set_attitude_history(arw_predictor *p,
                                                      const arw_history *h);
/* Navigation-axis mode: the three "gyros" are equivalent east, north and up
 * ARW sources, independent of each other (the paper's Eq. 15 / Eq. 17 view);
 * attitude is then irrelevant. */
ARW_API arw_status arw_predictor_set_navigation_axes(arw_predictor *p);
/* Report times in s (finite, >= 0); copied. */
ARW_API arw_status arw_predictor_set_times(arw_predictor *p, const double *times_s, size_t n);

/* Computes the sensitivities at every report time.  ARW_ERR_NUMERICAL when
 * a result is not finite (report times far beyond any mission). */
ARW_API arw_status arw_predictor_run(arw_predictor *p);

ARW_API size_t arw_predictor_time_count(const arw_predictor *p);
/* Sensitivities at report time k (after run): variance per unit K_i^2. */
ARW_API arw_status arw_predictor_sensitivity(const arw_predictor *p, size_t k,
                                             double s[ARW_MOMENT_COUNT][3]);
/* Errors at report time k for per-axis ARW in rad/sqrt(s) (finite, >= 0). */
ARW_API arw_status arw_predictor_errors(const arw_predictor *p, size_t k,
                                        const double arw_rad_per_sqrt_s[3], arw_errors *out);

/* The last error's message; "" when there is none.  Never NULL. */
ARW_API const char *arw_predictor_errmsg(const arw_predictor *p);

#ifdef __cplusplus
}
#endif
#endif
