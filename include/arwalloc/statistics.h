/*
 * arwalloc/statistics.h - from a predicted Gaussian error to the number a
 * requirement limits.
 *
 * A requirement rarely limits a standard deviation: it limits "the 95 %
 * heading error", "CEP" or "2DRMS".  These functions turn a predicted
 * zero-mean Gaussian error (a variance, or a 2x2 east-north position
 * covariance) into such a number, and give the allocator the derivative of
 * the circular radius with respect to the covariance.
 *
 * Conventions.  All quantities are SI: covariances in m^2, radii in m (any
 * unit U works consistently: U^2 in, U out).  The covariance is
 * P = [[var_E, cov_EN], [cov_NE, var_N]], written double p[2][2] without
 * const (see common.h).  Every function returns an arw_status and writes
 * its result through a pointer; on any status other than ARW_OK the outputs
 * are left untouched.  No global state; nothing is printed.
 *
 * Accepted covariances: finite (else ARW_ERR_NOT_FINITE); var_E, var_N >= 0;
 * |cov_EN - cov_NE| <= 1e-12 (var_E + var_N) (their mean is used);
 * cov_EN^2 <= var_E var_N to a relative 1e-12 (a correlation of 1 + 1e-12 is
 * taken as 1: positive semi-definite within rounding).  Anything else is
 * ARW_ERR_OUT_OF_RANGE.  P = 0 is accepted where the answer is 0.
 */
#ifndef ARWALLOC_STATISTICS_H
#define ARWALLOC_STATISTICS_H

#include "arwalloc/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Probabilities of the named statistics.  The "k sigma" values are
 * P(|X| <= k sigma) = erf(k / sqrt 2) for a 1-D Gaussian. */
#define ARW_STAT_P_1SIGMA 0.68268949213708590 /* "1sigma": k = 1 */
#define ARW_STAT_P_2SIGMA 0.95449973610364158 /* "2sigma": k = 2 */
#define ARW_STAT_P_3SIGMA 0.99730020393673979 /* "3sigma": k = 3 */
#define ARW_STAT_P_CEP 0.5                    /* circular error probable */
#define ARW_STAT_P_CEP95 0.95                 /* "cep95": the 95 % circle */

/* The smallest probability arw_stat_circular_radius() accepts (below it
 * r^2 / (2 l) underflows). */
#define ARW_STAT_RADIUS_MIN_PROBABILITY 1e-300

/*
 * arw_stat_two_sided_quantile - two-sided Gaussian multiplier k(p).
 *
 * Given:
 *   probability  p, 0 < p < 1
 * Returned:
 *   *k_sigma     k > 0 with P(|X| <= k sigma) = p for X ~ N(0, sigma^2),
 *                i.e. k = sqrt(2) erfinv(p) (dimensionless)
 * Status: ARW_ERR_INVALID_ARGUMENT for k_sigma NULL; ARW_ERR_NOT_FINITE for
 *   NaN or infinite p; ARW_ERR_OUT_OF_RANGE for p <= 0 or p >= 1.
 * Notes:
 *   1. k(0.5) = 0.6744897501960817; k(ARW_STAT_P_1SIGMA) = 1, and 2, 3 for
 *      the 2sigma and 3sigma probabilities.
 *   2. Accuracy: Giles's single-precision erfinv as a start, then Halley
 *      steps on libm's erf (or erfc for p > 1/2, so both tails keep their
 *      relative accuracy) until the step is below 4 DBL_EPSILON.  Measured
 *      relative error against 50-digit values, p in [1e-12, 1 - 1e-12]:
 *      < 2.3e-16 (tests/test_statistics.c).  Cost: 2 to 4 erf/exp calls.
 *   3. For p below DBL_MIN (subnormal) the result has the precision of p.
 * References:
 *   M. Giles, "Approximating the erfinv function", GPU Computing Gems, Jade
 *   Edition, Morgan Kaufmann, 2011, pp. 109-116.
 */
ARW_API arw_status arw_stat_two_sided_quantile(double probability, double *k_sigma);

/*
 * arw_stat_drms, arw_stat_2drms - distance root mean square.
 *
 * Given:
 *   cov_en_m2    P, 2x2 east-north covariance (m^2), accepted as above
 * Returned:
 *   *drms_m      DRMS = sqrt(trace P) (m)
 *   *two_drms_m  2DRMS = 2 sqrt(trace P) (m)
 * Status: ARW_ERR_INVALID_ARGUMENT for a NULL pointer; ARW_ERR_NOT_FINITE,
 *   ARW_ERR_OUT_OF_RANGE for a P that is not accepted.
 * Notes:
 *   DRMS is not a fixed-probability radius: the probability inside 2DRMS
 *   runs from 0.954 (l2 = 0) to 0.982 (l1 = l2).  Use
 *   arw_stat_circular_radius() for a radius at a stated probability.
 */
ARW_API arw_status arw_stat_drms(double cov_en_m2[2][2], double *drms_m);
ARW_API arw_status arw_stat_2drms(double cov_en_m2[2][2], double *two_drms_m);

/*
 * arw_stat_circular_radius - exact radius of the circle, centred on the
 * truth, that holds a 2-D Gaussian error with probability p (CEP at p = 0.5).
 *
 * Given:
 *   cov_en_m2    P, 2x2 east-north covariance (m^2), accepted as above
 *   probability  p, ARW_STAT_RADIUS_MIN_PROBABILITY <= p < 1
 * Returned:
 *   *radius_m    r with P(|x| <= r) = p for x ~ N(0, P) (m); 0 for P = 0
 * Status: ARW_ERR_INVALID_ARGUMENT for a NULL pointer; ARW_ERR_NOT_FINITE for
 *   NaN/inf in P or p; ARW_ERR_OUT_OF_RANGE for p outside the range or a P
 *   that is not accepted; ARW_ERR_NUMERICAL if the capped iteration fails
 *   (not seen in testing).
 * Notes:
 *   1. Computed from the eigenvalues l1 >= l2 >= 0 of P, exactly (not the
 *      0.59 (s1 + s2) rule, which is 2.36 % high at l2/l1 = 0.1).
 *      l2 = 0: r = sqrt(l1) k(p) (1-D Gaussian); l1 = l2 = l (P a multiple
 *      of I): r = sqrt(-2 l ln(1 - p)) (Rayleigh).  Otherwise F(r) = p is
 *      solved by safeguarded Newton (bracket [k(p), sqrt(-2 ln(1-p))]
 *      sqrt(l1), at most 100 iterations, 3 to 6 in practice, on ln F or ln(1 - F)
 *      so that both tails keep their relative accuracy) with F from an
 *      exact one-dimensional integral evaluated by the trapezoid rule:
 *        q = l2/l1 >= 1/256: Q(r) = 1 - F(r) =
 *          (1/pi) int_0^pi exp(-r^2 / (2 (l1 cos^2 t + l2 sin^2 t))) dt,
 *          32 to ~360 nodes (more for q near 1/256);
 *        q < 1/256: F conditioned on the minor-axis error,
 *          F(r) = int_{-r}^{r} phi_l2(x) erf(sqrt((r^2 - x^2) / (2 l1))) dx,
 *          at most ~45 nodes past the first few Newton steps.
 *      The cases join continuously (each is exact to rounding).  Derivation
 *      and node counts: src/alloc/statistics.c.
 *   2. Accuracy: relative error in r at most 5.6e-16 for p in [1e-12,
 *      1 - 1e-12] and l2/l1 from 0 to 1 (measured against 40-digit values
 *      on a 16 x 11 grid: tests/test_statistics.c); F(r) = p holds to
 *      1.2e-15 by an independent 2-D quadrature.  Plus the conditioning of
 *      the eigenvalues of P itself: l2 is computed to a few ulp of l1.
 *   3. Cost (x86-64, -O2, radius and gradient): 1.5-3 us for l2/l1 < 1/256
 *      or near 1, up to 19 us just above l2/l1 = 1/256; no allocation.
 *   4. r scales as sqrt(P); it is invariant under rotation of P.
 * References:
 *   M. K. Simon, M.-S. Alouini, "Digital Communication over Fading
 *   Channels", 2nd ed., Wiley, 2005 (the polar integral, as the
 *   Nakagami-q (Hoyt) distribution; derived independently in statistics.c);
 *   the conditional form by conditioning on the minor-axis component.
 */
ARW_API arw_status arw_stat_circular_radius(double cov_en_m2[2][2], double probability,
                                            double *radius_m);

/*
 * arw_stat_circular_radius_grad - the radius and its gradient with respect to P.
 *
 * Given:
 *   cov_en_m2    P (m^2), accepted as above, P != 0
 *   probability  p, as for arw_stat_circular_radius()
 * Returned:
 *   *radius_m    r (m), as arw_stat_circular_radius()
 *   dr_dp        symmetric gradient (1/m): dr = sum_ij dr_dp[i][j] dP_ij
 *                for a symmetric perturbation dP, so dr_dp[0][0] = dr/dvar_E,
 *                dr_dp[1][1] = dr/dvar_N, and a change c in cov_EN (and
 *                cov_NE with it) changes r by 2 c dr_dp[0][1].
 *                NULL: the radius only.
 * Status: as arw_stat_circular_radius(); ARW_ERR_OUT_OF_RANGE for P = 0
 *   (r = 0 there is not differentiable) when dr_dp is not NULL.
 * Notes:
 *   1. By implicit differentiation of F(r; l1, l2) = p:
 *      dr/dl_k = -(dF/dl_k) / (dF/dr), from integrals at the same nodes as
 *      F; then dr/dP = sum_k (dr/dl_k) v_k v_k' with v_k the unit
 *      eigenvectors.  The gradient satisfies trace(P dr_dp) = r/2.
 *   2. At l2 = 0, dr/dl2 = 1/(2r) is the one-sided derivative (P + dP must
 *      stay positive semi-definite).
 *   3. Accuracy: dr/dl2 agrees with 40-digit values to 1e-15 relative;
 *      central differences of the radius agree to their own error (< 1e-7).
 */
ARW_API arw_status arw_stat_circular_radius_grad(double cov_en_m2[2][2], double probability,
                                                 double *radius_m, double dr_dp[2][2]);

/*
 * arw_stat_circular_probability - P(|x| <= r) for x ~ N(0, P): the inverse
 * of arw_stat_circular_radius().
 *
 * Given:
 *   cov_en_m2    P (m^2), accepted as above
 *   radius_m     r >= 0 (m)
 * Returned:
 *   *probability F(r) in [0, 1] (1 for P = 0)
 * Status: ARW_ERR_INVALID_ARGUMENT for a NULL pointer; ARW_ERR_NOT_FINITE for
 *   NaN/inf in P or r; ARW_ERR_OUT_OF_RANGE for r < 0 or a P not accepted.
 * Notes:
 *   Same integrals as arw_stat_circular_radius() (the F form: relative
 *   accuracy ~1e-15 for small F, absolute ~1e-16 near 1).
 */
ARW_API arw_status arw_stat_circular_probability(double cov_en_m2[2][2], double radius_m,
                                                 double *probability);

/* ---- the chi-square distribution (the Monte Carlo bands) ---- */

/* The p-quantile of the chi-square distribution with nu > 0 degrees of
 * freedom (nu need not be an integer), 0 < p < 1: Wilson-Hilferty start,
 * Newton on the regularized lower incomplete gamma P(nu/2, x/2) (series and
 * continued fraction, Numerical Recipes 6.2), relative accuracy ~1e-13.
 * NaN for arguments out of range. */
ARW_API double arw_stat_chi2_quantile(double p, double nu);
/* The CDF P(chi2_nu <= x). */
ARW_API double arw_stat_chi2_cdf(double x, double nu);

#ifdef __cplusplus
}
#endif
#endif
