/*
 * statistics.c - from a predicted Gaussian error to the number a requirement
 * limits: two-sided sigma multipliers, DRMS, and the exact circular radius
 * (CEP and its relatives) of a 2x2 east-north covariance.
 *
 * Derivations, accuracy and cost are given at each function and in
 * statistics.h; the measured accuracy table is in tests/test_statistics.c.
 */
#include "arwalloc/statistics.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

#define PI_ 3.14159265358979323846
#define SQRT1_2_ 0.70710678118654752440    /* 1/sqrt(2) */
#define SQRT_2_OVER_PI_ 0.79788456080286535588 /* sqrt(2/pi) */
#define SQRT_2PI_ 2.50662827463100050242   /* sqrt(2 pi) */

/* Tolerances on the covariance (documented in statistics.h). */
#define SYMMETRY_TOL 1e-12
#define PSD_TOL 1e-12

/* Quadrature parameters; the derivation of each is at its use.  They can be
 * overridden at compile time only to measure convergence. */
#ifndef ARW_STAT_Q_SWITCH
#define ARW_STAT_Q_SWITCH (1.0 / 256.0) /* below: conditional form, above: polar form */
#endif
#ifndef ARW_STAT_POLAR_C
#define ARW_STAT_POLAR_C 22.0 /* N = C / atanh(sqrt(q)) nodes per period */
#endif
#ifndef ARW_STAT_POLAR_NMIN
#define ARW_STAT_POLAR_NMIN 32
#endif
#ifndef ARW_STAT_COND_DT
#define ARW_STAT_COND_DT 0.5 /* node spacing in units of sqrt(l2) / r */
#endif
#ifndef ARW_STAT_COND_NMIN
#define ARW_STAT_COND_NMIN 32.0
#endif
#define COND_T2_CUT 100.0 /* exp(-t^2/2) < 2e-22: later nodes are dropped */
#define MAX_NEWTON 100

/* ------------------------------------------------------------------------
 * Two-sided Gaussian quantile k = sqrt(2) erfinv(p).
 */

/* erfinv(x) to about 4e-7 relative: M. Giles, "Approximating the erfinv
 * function", GPU Computing Gems Jade Edition, 2011, single-precision version
 * (w = -ln((1-x)(1+x)), a polynomial in w - 2.5 for w < 5, in sqrt(w) - 3
 * beyond).  Only a starting value here: the caller refines it on libm's erf. */
static double erfinv_start(double x)
{
    double w = -log((1.0 - x) * (1.0 + x)), p;
    if (w < 5.0) {
        w -= 2.5;
        p = 2.81022636e-08;
        p = 3.43273939e-07 + p * w;
        p = -3.5233877e-06 + p * w;
        p = -4.39150654e-06 + p * w;
        p = 0.00021858087 + p * w;
        p = -0.00125372503 + p * w;
        p = -0.00417768164 + p * w;
        p = 0.246640727 + p * w;
        p = 1.50140941 + p * w;
    } else {
        w = sqrt(w) - 3.0;
        p = -0.000200214257;
        p = 0.000100950558 + p * w;
        p = 0.00134934322 + p * w;
        p = -0.00367342844 + p * w;
        p = 0.00573950773 + p * w;
        p = -0.0076224613 + p * w;
        p = 0.00943887047 + p * w;
        p = 1.00167406 + p * w;
        p = 2.83297682 + p * w;
    }
    return p * x;
}

/* k > 0 with P(|X| <= k sigma) = p, 0 < p < 1.  Returns 0 if the iteration
 * does not settle (it always does: it is capped). */
static int quantile(double p, double *k_out)
{
    /* Halley's method on f(k) = erf(k/sqrt2) - p, written as (1 - p) -
     * erfc(k/sqrt2) for p > 1/2 (1 - p is exact there) so that the residual
     * keeps its relative accuracy in both tails:
     *   f'(k) = sqrt(2/pi) exp(-k^2/2),  f''/f' = -k,
     *   k <- k - (f/f') / (1 + k (f/f') / 2).
     * The start is good to ~4e-7 where Giles's fit applies (1 - p > 6e-8)
     * and poorer beyond, where it is extrapolated; Halley triples the
     * digits each step, so 2 to 4 steps suffice (capped at 12). */
    double k = erfinv_start(p) / SQRT1_2_, comp = 1.0 - p;
    for (int it = 0; it < 12; it++) {
        double z = k * SQRT1_2_;
        double f = p <= 0.5 ? erf(z) - p : comp - erfc(z);
        double fp = SQRT_2_OVER_PI_ * exp(-0.5 * k * k);
        double newton = f / fp, den = 1.0 + 0.5 * k * newton;
        double step = den > 0.5 ? newton / den : newton;
        double next = k - step;
        if (!(next > 0.0))
            next = 0.5 * k;
        k = next;
        if (fabs(step) <= 4.0 * DBL_EPSILON * k) {
            *k_out = k;
            return 1;
        }
    }
    return 0;
}

arw_status arw_stat_two_sided_quantile(double probability, double *k_sigma)
{
    if (!k_sigma)
        return ARW_ERR_INVALID_ARGUMENT;
    if (!isfinite(probability))
        return ARW_ERR_NOT_FINITE;
    if (!(probability > 0.0 && probability < 1.0))
        return ARW_ERR_OUT_OF_RANGE;
    double k;
    if (!quantile(probability, &k))
        return ARW_ERR_NUMERICAL;
    *k_sigma = k;
    return ARW_OK;
}

/* ------------------------------------------------------------------------
 * The east-north covariance: checks, scaling and eigen-decomposition.
 */

typedef struct en_eigen {
    int zero;          /* P = 0 */
    int half_exp;      /* P = 2^(2 half_exp) Ps, Ps with max diagonal in [1/4, 1) */
    double l1s;        /* largest eigenvalue of Ps */
    double q;          /* l2 / l1 in [0, 1]; exactly 1 when P is a multiple of I */
    double trace_s;    /* trace Ps */
    double cos2, sin2; /* direction of the l1 eigenvector v1 = (cos t, sin t): cos 2t, sin 2t */
} en_eigen;

static arw_status en_eigen_of(double cov[2][2], en_eigen *g)
{
    double a = cov[0][0], b = cov[1][1], c01 = cov[0][1], c10 = cov[1][0];
    if (!isfinite(a) || !isfinite(b) || !isfinite(c01) || !isfinite(c10))
        return ARW_ERR_NOT_FINITE;
    if (!(a >= 0.0 && b >= 0.0))
        return ARW_ERR_OUT_OF_RANGE;
    double m = fmax(a, b);
    if (m == 0.0) {
        if (c01 != 0.0 || c10 != 0.0)
            return ARW_ERR_OUT_OF_RANGE;
        g->zero = 1;
        g->half_exp = 0;
        g->l1s = g->q = g->trace_s = 0.0;
        g->cos2 = 1.0;
        g->sin2 = 0.0;
        return ARW_OK;
    }
    /* Scale by an even power of two (exact) so that nothing overflows or
     * underflows below and sqrt of the scale is exact. */
    int e;
    (void)frexp(m, &e);
    if (e & 1)
        e++;
    a = ldexp(a, -e);
    b = ldexp(b, -e);
    c01 = ldexp(c01, -e);
    c10 = ldexp(c10, -e);
    if (!(fabs(c01 - c10) <= SYMMETRY_TOL * (a + b)))
        return ARW_ERR_OUT_OF_RANGE;
    double c = 0.5 * (c01 + c10), lim = sqrt(a * b);
    if (fabs(c) > lim) {
        if (!(fabs(c) <= lim * (1.0 + PSD_TOL) + PSD_TOL * DBL_MIN))
            return ARW_ERR_OUT_OF_RANGE;
        c = copysign(lim, c); /* correlation 1 within rounding */
    }
    /* l1,2 = (a+b)/2 +- hypot((a-b)/2, c); l2 = det / l1 to avoid the
     * cancellation of the minus sign; det = ab - c^2 with Kahan's fma
     * evaluation (error a few ulp of max(ab, c^2)). */
    double d = 0.5 * (a - b), h = hypot(d, c);
    double l1 = 0.5 * (a + b) + h;
    double w = c * c;
    double det = fma(a, b, -w) + fma(-c, c, w);
    double q = h == 0.0 ? 1.0 : fmin(1.0, fmax(0.0, det) / l1 / l1);
    g->zero = 0;
    g->half_exp = e / 2;
    g->l1s = l1;
    g->q = q;
    g->trace_s = a + b;
    g->cos2 = h == 0.0 ? 1.0 : d / h;
    g->sin2 = h == 0.0 ? 0.0 : c / h;
    return ARW_OK;
}

arw_status arw_stat_drms(double cov_en_m2[2][2], double *drms_m)
{
    if (!cov_en_m2 || !drms_m)
        return ARW_ERR_INVALID_ARGUMENT;
    en_eigen g;
    arw_status st = en_eigen_of(cov_en_m2, &g);
    if (st != ARW_OK)
        return st;
    /* DRMS = sqrt(trace P) = sqrt(sigma_E^2 + sigma_N^2) */
    *drms_m = ldexp(sqrt(g.trace_s), g.half_exp);
    return ARW_OK;
}

arw_status arw_stat_2drms(double cov_en_m2[2][2], double *two_drms_m)
{
    double r;
    arw_status st = arw_stat_drms(cov_en_m2, two_drms_m ? &r : NULL);
    if (st != ARW_OK)
        return st;
    *two_drms_m = 2.0 * r;
    return ARW_OK;
}

/* ------------------------------------------------------------------------
 * The distribution of R = |X|, X ~ N(0, diag(l1, l2)), l1 >= l2 >= 0, in
 * units where l1 = 1: l2 = q, radius rho = r / sqrt(l1).
 *
 * Two exact one-dimensional forms are used; both are smooth pi-periodic
 * integrals, on which the trapezoid rule converges geometrically.
 *
 * (A) Polar form.  Write X = (sqrt(l1) Z1, sqrt(l2) Z2) with Z standard
 * normal, Z = rho_z (cos t, sin t): t is uniform on [0, 2 pi) and
 * rho_z^2 ~ chi^2_2 (P(rho_z^2 > u) = exp(-u/2)) independently of t.  Then
 * R^2 = rho_z^2 s(t) with s(t) = l1 cos^2 t + l2 sin^2 t, so
 *   Q(r) = P(R > r) = (1/pi) int_0^pi exp(-r^2 / (2 s(t))) dt,
 *   F(r) = 1 - Q(r) = (1/pi) int_0^pi [1 - exp(-r^2 / (2 s(t)))] dt,
 * the single-integral form of the Nakagami-q (Hoyt) CDF, cf. M. K. Simon and
 * M.-S. Alouini, "Digital Communication over Fading Channels", 2nd ed.,
 * Wiley, 2005 (written there with the Hoyt parameters; the section was not
 * re-checked here), derived above from the chi^2_2 radius and verified
 * against a 2-D quadrature of the density (tests).  (The form 1 - (1/pi) int exp(-r^2 (cos^2 t /
 * (2 l1) + sin^2 t / (2 l2))) dt is polar in X itself and lacks the angular
 * density 1 / (2 pi sqrt(l1 l2) a(t)), a = cos^2/l1 + sin^2/l2: it is wrong.)
 * s vanishes at t = pi/2 +- i atanh(sqrt(q)), so on Im t < that distance
 * Re s > 0 and |exp(-r^2/(2s))| <= 1: with N nodes per period the error is
 * O(exp(-2 N atanh(sqrt q))).  N ~ ARW_STAT_POLAR_C / atanh(sqrt q), at least
 * ARW_STAT_POLAR_NMIN, raised for large r (polar_nodes()): 32 nodes for
 * q >= 0.75, 352 at q = 1/256.  Measured: C = 18 gives 2.5e-14 relative in F,
 * Q and the gradient ratios over q in [1/256, 1), p in [1e-12, 1 - 1e-12];
 * C = 22 gives rounding level (4e-15, differences of sums).  Used for
 * q >= ARW_STAT_Q_SWITCH.  F is summed from -expm1() terms and Q from exp()
 * terms: both keep their relative accuracy in the tails.
 *
 * (B) Conditional form, for strongly elliptical errors (q < 1/256), where
 * (A) would need ~22 / sqrt(q) nodes.  Condition on X2 = x = r sin(phi):
 *   F(r) = int_{-r}^{r} phi_l2(x) erf(sqrt((r^2 - x^2) / (2 l1))) dx
 *        = int_{-pi/2}^{pi/2} r cos(phi) / sqrt(2 pi l2)
 *              exp(-r^2 sin^2 phi / (2 l2)) erf(r cos phi / sqrt(2 l1)) dphi.
 * cos(phi) erf(a cos(phi)) is even in cos(phi), so the integrand is an entire
 * pi-periodic function; in t = r sin(phi) / sqrt(l2) it is exp(-t^2/2) times
 * a factor that varies on the scale sqrt(l1/l2) >= 16.  The trapezoid rule
 * with spacing dt = ARW_STAT_COND_DT in t has error ~ 2 exp(-2 pi^2 / dt^2)
 * = 2e-34 (measured: dt = 0.7 already gives 3e-13, dt = 0.5 rounding
 * level, 6e-15), and nodes with t^2 > 100 (weight < 2e-22) are dropped,
 * so a sum has at most ~45 terms whatever q.  The complement is summed directly,
 *   Q(r) = erfc(r / sqrt(2 l2)) + int ... erfc(r cos phi / sqrt(2 l1)) dphi;
 * its integrand has a kink of height ~exp(-r^2 / (2 l2)) at phi = +-pi/2,
 * which is < 1e-25 of Q in the only place it is used (p > 1/2, q < 1/256,
 * so r^2 / l2 > 0.45 * 256).
 *
 * The density and the eigenvalue derivatives use the same nodes:
 *   dF/dr = (r / (pi sqrt(l1 l2))) int_{-pi/2}^{pi/2} E(phi) dphi,
 *   E(phi) = exp(-r^2 sin^2 phi / (2 l2) - r^2 cos^2 phi / (2 l1)),
 *   dr/dl1 = -(dF/dl1)/(dF/dr) = (r / (2 l1)) int cos^2 E / int E,
 *   dr/dl2 = (r / (2 l2)) int sin^2 E / int E      (form B, t^2 = r^2 sin^2 / l2)
 *   dr/dl1 = (r / 2) int e cos^2 t / s^2 / int e / s,  e = exp(-r^2/(2s)),
 *   dr/dl2 = (r / 2) int e sin^2 t / s^2 / int e / s    (form A),
 * from differentiating under the integral and implicit differentiation of
 * F(r; l1, l2) = p.  Both satisfy Euler's relation l1 dr/dl1 + l2 dr/dl2 =
 * r/2 (r is homogeneous of degree 1/2 in the variances).
 */

typedef struct radial_eval {
    double val;    /* F(rho) or Q(rho) */
    double dens;   /* dF/drho */
    double g1, g2; /* drho/dl1, drho/dl2 at (l1, l2) = (1, q) */
} radial_eval;

/* Nodes per period for form A.  The trapezoid error over a strip |Im t| < y
 * is ~ M(y) exp(-2 N y), y < atanh(sqrt q).  Relative to the integrand's
 * largest value exp(-c) (c = r^2 / (2 l1), at t = 0) the integrand grows
 * along the strip by at most ~exp(c (1 - q) y^2) (s(iy) = 1 + (1-q) sinh^2 y),
 * so N = (C + c (1-q) y^2) / y with y = min(atanh(sqrt q), sqrt(C / (c (1-q))))
 * keeps the relative error near exp(-2C) whatever p. */
static int polar_nodes(double q, double c)
{
    double d = atanh(sqrt(q)), cq = c * (1.0 - q);
    double y = cq > 0.0 ? fmin(d, sqrt(ARW_STAT_POLAR_C / cq)) : d;
    double n = ceil(0.5 * (ARW_STAT_POLAR_C + cq * y * y) / y) * 2.0;
    return (int)fmin(fmax(n, (double)ARW_STAT_POLAR_NMIN), 100000.0);
}

/* Form A.  upper: val = Q, else val = F. */
static void eval_polar(double rho, double q, int upper, radial_eval *o)
{
    double r2h = 0.5 * rho * rho;
    int n = polar_nodes(q, r2h), half = n / 2;
    double sv = 0.0, sd = 0.0, sc = 0.0, ss = 0.0;
    /* nodes t_j = (j + 1/2) pi / N; s(t) = s(pi - t), so sum half the period */
    for (int j = 0; j < half; j++) {
        double t = ((double)j + 0.5) * PI_ / (double)n;
        double c = cos(t), s = sin(t), c2 = c * c, s2 = s * s;
        double st = c2 + q * s2, x = r2h / st, e = exp(-x);
        sv += upper ? e : -expm1(-x);
        sd += e / st;
        sc += e * c2 / (st * st);
        ss += e * s2 / (st * st);
    }
    /* (1/pi) * (pi/N) * 2 * half-sum */
    o->val = 2.0 * sv / (double)n;
    o->dens = 2.0 * rho * sd / (double)n;
    o->g1 = 0.5 * rho * sc / sd;
    o->g2 = 0.5 * rho * ss / sd;
}

/* Form B, 0 < q < 1. */
static void eval_conditional(double rho, double q, int upper, radial_eval *o)
{
    double sq = sqrt(q), rs = rho / sq; /* t = rs sin(phi) */
    double n = ceil(0.5 * PI_ * rs / ARW_STAT_COND_DT) * 2.0;
    n = fmax(n, ARW_STAT_COND_NMIN);
    double h = PI_ / n, halfn = 0.5 * n;
    double sv = 0.0, se = 0.0, sc = 0.0, st2 = 0.0;
    /* trapezoid over one period, folded with the evenness in phi:
     * g(0) + 2 sum_{0<j<N/2} g(jh) + g(pi/2) */
    for (int j = 0; (double)j <= halfn; j++) {
        double phi = (double)j * h;
        double wgt = (j == 0 || (double)j == halfn) ? 1.0 : 2.0;
        double t = rs * sin(phi), cphi = cos(phi);
        if (t * t > COND_T2_CUT && j > 0)
            break;
        double gauss = exp(-0.5 * t * t), a = rho * cphi * SQRT1_2_;
        sv += wgt * cphi * gauss * (upper ? erfc(a) : erf(a));
        double en = gauss * exp(-a * a);
        se += wgt * en;
        sc += wgt * cphi * cphi * en;
        st2 += wgt * t * t * en;
    }
    double hrs = h * rs;
    o->val = hrs / SQRT_2PI_ * sv + (upper ? erfc(rs * SQRT1_2_) : 0.0);
    o->dens = hrs / PI_ * se;
    o->g1 = 0.5 * rho * sc / se;
    o->g2 = 0.5 / rho * st2 / se;
}

static void eval_radial(double rho, double q, int upper, radial_eval *o)
{
    if (q >= ARW_STAT_Q_SWITCH)
        eval_polar(rho, q, upper, o);
    else
        eval_conditional(rho, q, upper, o);
}

/* rho (r in units of sqrt(l1)) with F(rho) = p, and drho/dl1, drho/dl2 at
 * (1, q).  Cases: q = 0 is the 1-D Gaussian, rho = k(p); q = 1 is Rayleigh,
 * rho = sqrt(-2 ln(1 - p)); otherwise a safeguarded Newton iteration inside
 * the bracket [k(p), sqrt(-2 ln(1-p))] (F decreases with l2, so the radius
 * lies between its q = 0 and q = 1 values). */
static arw_status solve_radius(double q, double p, double *rho_out, double *g1, double *g2)
{
    double k1;
    if (!quantile(p, &k1))
        return ARW_ERR_NUMERICAL;
    double kr = sqrt(-2.0 * log1p(-p));
    if (q == 0.0) {
        /* r = sqrt(l1) k(p); dr/dl2 = 1/(2r) is the one-sided derivative:
         * F ~ erf(r/sqrt(2 l1)) - l2 (dF/dr) / (2 r) for small l2 */
        *rho_out = k1;
        *g1 = 0.5 * k1;
        *g2 = 0.5 / k1;
        return ARW_OK;
    }
    if (q == 1.0) {
        /* Rayleigh: F = 1 - exp(-r^2 / (2 l)), r = sqrt(-2 l ln(1 - p)) */
        *rho_out = kr;
        *g1 = *g2 = 0.25 * kr;
        return ARW_OK;
    }
    /* p <= 1/2: Newton on ln F(rho) - ln p in ln rho (exact for F ~ c rho^2);
     * p > 1/2: Newton on ln Q(rho) - ln(1 - p) in rho.  A step leaving the
     * bracket is replaced by bisection (geometric for p <= 1/2). */
    int upper = p > 0.5;
    double target = upper ? 1.0 - p : p; /* exact */
    double lo = k1 * (1.0 - 1e-12), hi = kr * (1.0 + 1e-12);
    /* start: r^2 interpolated linearly in q between the ends (no underflow) */
    double ratio = kr / k1, rho = k1 * sqrt(1.0 + q * (ratio - 1.0) * (ratio + 1.0));
    radial_eval ev;
    for (int it = 0; it < MAX_NEWTON; it++) {
        eval_radial(rho, q, upper, &ev);
        if (!(ev.val > 0.0 && ev.dens > 0.0))
            return ARW_ERR_NUMERICAL;
        double y = log(ev.val / target), next; /* not log - log: |ln p| ~ 690 */
        int too_small = upper ? y > 0.0 : y < 0.0;
        if (too_small)
            lo = rho;
        else
            hi = rho;
        if (upper)
            next = rho + y * ev.val / ev.dens;
        else
            next = rho * exp(-y * ev.val / (rho * ev.dens));
        if (fabs(next - rho) <= 0x1p-48 * rho) {
            eval_radial(next, q, upper, &ev);
            *rho_out = next;
            *g1 = ev.g1;
            *g2 = ev.g2;
            return ARW_OK;
        }
        if (!(next >= lo && next <= hi))
            next = upper ? 0.5 * (lo + hi) : sqrt(lo * hi);
        rho = next;
    }
    return ARW_ERR_NUMERICAL;
}

static arw_status check_probability(double probability)
{
    if (!isfinite(probability))
        return ARW_ERR_NOT_FINITE;
    if (!(probability >= ARW_STAT_RADIUS_MIN_PROBABILITY && probability < 1.0))
        return ARW_ERR_OUT_OF_RANGE;
    return ARW_OK;
}

arw_status arw_stat_circular_radius_grad(double cov_en_m2[2][2], double probability,
                                         double *radius_m, double dr_dp[2][2])
{
    if (!cov_en_m2 || !radius_m)
        return ARW_ERR_INVALID_ARGUMENT;
    en_eigen g;
    arw_status st = en_eigen_of(cov_en_m2, &g);
    if (st == ARW_OK)
        st = check_probability(probability);
    if (st != ARW_OK)
        return st;
    if (g.zero) {
        if (dr_dp)
            return ARW_ERR_OUT_OF_RANGE; /* r = 0 is not differentiable at P = 0 */
        *radius_m = 0.0;
        return ARW_OK;
    }
    double rho, g1, g2;
    st = solve_radius(g.q, probability, &rho, &g1, &g2);
    if (st != ARW_OK)
        return st;
    double sl1 = sqrt(g.l1s);
    double r = ldexp(rho * sl1, g.half_exp);
    if (dr_dp) {
        /* r(P) = sqrt(l1) rho(l2/l1): dr/dl_k = g_k / sqrt(l1), and
         * dl_k/dP = v_k v_k' (distinct eigenvalues; at l1 = l2 the gradient
         * is g I whatever the eigenvectors), so
         *   dr/dP = g1 v1 v1' + g2 v2 v2'
         *         = (g1 + g2)/2 I + (g1 - g2)/2 [[cos 2t, sin 2t], [sin 2t, -cos 2t]]. */
        double d1 = ldexp(g1 / sl1, -g.half_exp), d2 = ldexp(g2 / sl1, -g.half_exp);
        double mean = 0.5 * (d1 + d2), dif = 0.5 * (d1 - d2);
        dr_dp[0][0] = mean + dif * g.cos2;
        dr_dp[1][1] = mean - dif * g.cos2;
        dr_dp[0][1] = dr_dp[1][0] = dif * g.sin2;
    }
    *radius_m = r;
    return ARW_OK;
}

arw_status arw_stat_circular_radius(double cov_en_m2[2][2], double probability,
                                    double *radius_m)
{
    return arw_stat_circular_radius_grad(cov_en_m2, probability, radius_m, NULL);
}

arw_status arw_stat_circular_probability(double cov_en_m2[2][2], double radius_m,
                                         double *probability)
{
    if (!cov_en_m2 || !probability)
        return ARW_ERR_INVALID_ARGUMENT;
    en_eigen g;
    arw_status st = en_eigen_of(cov_en_m2, &g);
    if (st != ARW_OK)
        return st;
    if (!isfinite(radius_m))
        return ARW_ERR_NOT_FINITE;
    if (!(radius_m >= 0.0))
        return ARW_ERR_OUT_OF_RANGE;
    if (g.zero) {
        *probability = 1.0;
        return ARW_OK;
    }
    double rho = ldexp(radius_m, -g.half_exp) / sqrt(g.l1s), f;
    if (rho == 0.0) {
        f = 0.0;
    } else if (g.q == 0.0) {
        f = erf(rho * SQRT1_2_);
    } else if (g.q == 1.0) {
        f = -expm1(-0.5 * rho * rho);
    } else {
        radial_eval ev;
        eval_radial(rho, g.q, 0, &ev);
        f = fmin(1.0, ev.val);
    }
    *probability = f;
    return ARW_OK;
}
