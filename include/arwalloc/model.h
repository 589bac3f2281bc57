/*
 * arwalloc/model.h - the ARW error-propagation model (Ren, Du & Shao 2013).
 *
 * Conventions (stated once; docs/conventions.md repeats them with tests):
 *   navigation frame n: local level East-North-Up;
 *   state X = [psiE psiN psiU dvE dvN dL dlambda] (Eq. 8), Xdot = A X + B w,
 *   B = [I3; 0], w the navigation-frame angular-rate white noise of
 *   intensity Q (rad^2/s, a symmetric 3x3 matrix; Q = K^2 I for K in
 *   rad/sqrt(s) on every axis).
 *
 * The model turns a time t into moments
 *   gamma[m][a][b](t) = integral_0^t F_{m,a}(s) F'_{m,b}(s) ds         (Eq. 13)
 * where F = H exp(A s) B is the impulse response (weight function, Eq. 9) of
 * output m to a unit rate impulse on navigation axis a (0=E, 1=N, 2=U).  The
 * variance of output m under noise intensity Q is sum_ab Q_ab gamma[m][a][b].
 * For the two covariance entries (ARW_MOMENT_POSITION_EN, _VELOCITY_EN) F and
 * F' are the east and north rows and gamma is symmetrised over (a, b).
 *
 * Units of gamma: (SI unit of the output)^2 per (rad^2/s); outputs are in
 * m (position), m/s (velocity), rad (heading psiU and tilts psiE, psiN).
 *
 * arw_model is opaque: made by arw_model_create, immutable, and safe to share
 * between threads.
 */
#ifndef ARWALLOC_MODEL_H
#define ARWALLOC_MODEL_H

#include <stddef.h>

#include "arwalloc/common.h"
#include "arwalloc/earth.h"
#include "arwalloc/quantity.h"
#include "arwalloc/mission.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Three fidelity levels.
 *   CLOSED (default): the complete response matrix in closed form, exact modal
 *     frequencies, every output to every axis, cross terms included.
 *   EXACT: linear covariance of Eq. 8 by Van Loan's matrix exponential; the
 *     independent reference.
 *   PAPER: Eq. 14 weights and Eq. 15 closed forms as printed (errata replaced
 *     by the integral); responses the paper does not print, and all cross-axis
 *     terms, are zero. */
typedef enum arw_model_kind {
    ARW_MODEL_CLOSED = 0,
    ARW_MODEL_EXACT = 1,
    ARW_MODEL_PAPER = 2
} arw_model_kind;

/* "closed", "exact", "paper"; "unknown" for other values (never NULL). */
ARW_API const char *arw_model_kind_name(arw_model_kind kind);
/* Parses those names; ARW_ERR_INVALID_ARGUMENT for anything else. */
ARW_API arw_status arw_model_kind_parse(const char *name, arw_model_kind *kind);


/* Moment index: the seven outputs, then two east-north covariances. */
enum {
    ARW_MOMENT_POSITION_EN = ARW_OUTPUT_COUNT, /* cov(position E, N), m^2 */
    ARW_MOMENT_VELOCITY_EN,                    /* cov(velocity E, N), (m/s)^2 */
    ARW_MOMENT_COUNT
};


typedef struct arw_moments {
    double time_s;
    double gamma[ARW_MOMENT_COUNT][3][3];
} arw_moments;

/* A model at one latitude over one Earth: opaque, immutable once made, and
 * safe to share between threads. */
typedef struct arw_model arw_model;

/* Given: kind, earth (NULL for the default), latitude_rad (|L| <= 89 deg).
 * Returned: *out, a new model (arw_model_destroy), or NULL on error.
 * Status: ARW_ERR_LATITUDE beyond 89 deg; ARW_ERR_NOT_FINITE for a latitude
 * or earth parameters that are not finite, ARW_ERR_OUT_OF_RANGE for those
 * outside the ranges of arwalloc/earth.h; ARW_ERR_NO_MEMORY. */
ARW_API arw_status arw_model_create(arw_model_kind kind, const arw_earth *earth,
                                    double latitude_rad, arw_model **out);
ARW_API void arw_model_destroy(arw_model *model);
/* What the model was made with. */
ARW_API arw_model_kind arw_model_kind_of(const arw_model *model);
ARW_API double arw_model_latitude_rad(const arw_model *model);
ARW_API arw_earth arw_model_earth(const arw_model *model);

/* Moments at n times (seconds, finite, >= 0; any order, repeats allowed).
 * out[k] belongs to times_s[k].  The EXACT model chains Van Loan steps between
 * sorted times, so a grid costs one step per time. */
ARW_API arw_status arw_model_moments(const arw_model *model, const double *times_s,
                                     size_t n, arw_moments *out);

/* Body-gyro sensitivities at n times for a constant attitude c_bn (C_b^n,
 * rows E, N, U; columns x, y, z): s[k][m][i] is the variance of moment m per
 * unit K_i^2 (rad^2/s) of body gyro i at times_s[k] (Eq. 16):
 *   var_m(t) = sum_i K_i^2 s[k][m][i].
 * With c_bn = I the "gyros" are the navigation axes E, N, U. */
ARW_API arw_status arw_model_sensitivity(const arw_model *model, double c_bn[3][3],
                                         const double *times_s, size_t n,
                                         double (*s)[ARW_MOMENT_COUNT][3]);

/* Variance (and the two covariances) for a navigation-frame noise intensity
 * q_rad2_per_s (symmetric 3x3, ENU).  var[m] in SI units squared. */
ARW_API void arw_moments_variance(const arw_moments *mom, double q_rad2_per_s[3][3],
                                  double var[ARW_MOMENT_COUNT]);

/* Sensitivities S[m][i] = c_i' gamma[m] c_i with c_i column i of C_b^n: the
 * variance of moment m per unit ARW^2 (rad^2/s) of body gyro i (Eq. 16):
 *   var_m = sum_i K_i^2 S[m][i]. */
ARW_API void arw_moments_body_sensitivity(const arw_moments *mom, double c_bn[3][3],
                                          double s[ARW_MOMENT_COUNT][3]);

/* Eq. 8 system matrix at this model's latitude (for callers that want it). */
ARW_API void arw_model_system_matrix(const arw_model *model, double a[7][7]);

/* Body-gyro sensitivities (as arw_model_sensitivity) for a time-varying
 * attitude: s[k][m][i] = variance of moment m per unit K_i^2 at times_s[k]
 * (0 <= t <= duration).  One pass over the history (Eq. 13 with Eq. 16's
 * time-varying Q).  CLOSED: exact for held attitude; EXACT: Van Loan chained
 * over the held pieces (continuous rotation held at each sub-step's
 * midpoint); PAPER: ARW_ERR_INVALID_ARGUMENT (the paper's Eq. 15 assumes a
 * constant attitude). */
ARW_API arw_status arw_model_sensitivity_history(const arw_model *model,
                                                 const arw_history *h,
                                                 const double *times_s, size_t n,
                                                 double (*s)[ARW_MOMENT_COUNT][3]);

#ifdef __cplusplus
}
#endif
#endif
