/*
 * test_allocate_property.c - randomized properties of the allocator against
 * an independent solver (tests/alloc_reference.h), with fixed seeds.
 *
 * Groups (one cmocka test each; problems drawn over the whole input space a
 * user can type: costs 1e-6..1e9 with per-axis models, exponents 0.25..4,
 * reference ARW 1e-4..1 deg/sqrt(h), bounds that bind or not, tied axes,
 * 1..50 requirements of every quantity and statistic at listed times and
 * over windows, constant and varying attitude, 1..100 h, latitudes
 * -80..80, 1..8 missions):
 *   power_constant  constant attitude, sigma/probability/DRMS limits
 *   power_varying   held segments and rotations, windows
 *   power_multi     2..8 missions in one allocator
 *   cep             CEP / CEP95 limits (only a local optimum is promised)
 *   catalog         1..6 grades per axis, brute force over every combination
 *   infeasible      limits no allowed gyro meets (power law and catalog)
 *
 * Properties (each failure prints group, case, seed and the values, %.17g):
 *   run       arw_allocator_run() returns ARW_OK (every problem here is valid)
 *   feasflag  the allocator's feasible flag agrees with the reference
 *   bounds    the ARW lies within the allowed bounds (tied axes equal)
 *   costcons  arw_allocator_cost() is the cost model at the returned ARW (1e-9)
 *   feasible  the returned ARW meets every requirement, evaluated
 *             independently (samples + refined window peaks): value <=
 *             limit (1 + 1e-7)
 *   cost_lb   convex: cost >= reference lower bound (1 - 1e-6).  The
 *             reference's windows are sampled, so its feasible set is a
 *             little larger and its optimum cost_lb a lower bound: a lower
 *             allocator cost than that, at a point that passes 'feasible',
 *             means the reference is wrong.
 *   cost_ub   convex: cost <= reference upper bound (1 + 1e-6): the
 *             reference's point scaled down to meet the refined window
 *             maxima (cost_ub / cost_lb - 1 is printed: the sampling's
 *             share of the tolerance, typically < 1e-9).
 *   arw       convex: every axis within 1e-4 (relative) of the reference
 *             where the optimum is unique at the resolution of the
 *             allocator's cost: where the set of feasible points within
 *             max(1e-10, cost / cost_lb - 1) of the least cost is narrower
 *             than 1e-4 on that axis (ref_extent; computed only when the
 *             ARW differ).  Elsewhere the ARW is not determined by the cost
 *             to 1e-4 (an axis whose cost is negligible, a flat optimum).
 *   cert      arw_allocator_optimality(): certified, guarantee GLOBAL
 *             (convex) / LOCAL (CEP) / EXHAUSTIVE (catalog) / INFEASIBLE,
 *             kkt_residual <= ARW_ALLOC_KKT_TOL, duality_gap <=
 *             ARW_ALLOC_GAP_TOL (convex; NaN for CEP), kkt_residual NaN
 *             (catalog, infeasible), max_violation <= 0 (> 0 when infeasible).
 *   scale     every reference_cost times 10^k (k in -6..6, k != 0, costs
 *             kept <= 1e15): the same ARW to 1e-9 on every axis where the
 *             optimum is unique (as for 'arw', with the worse of the two
 *             runs' costs), the cost times 10^k to 1e-9.
 *   cep_neigh CEP: no feasible point in a neighbourhood is cheaper: random
 *             perturbations of ln K (1e-4..1e-2), each scaled onto the
 *             boundary (every statistic is homogeneous in K), cost >=
 *             allocator cost (1 - 1e-7).
 *   cep_local CEP: cost within 1e-5 of the reference's local optimum
 *             started near the allocator's point.  Only a local optimum is
 *             promised for CEP limits: a cheaper one from the best gyros
 *             is printed, not failed.
 *   choice    catalog: the chosen grades are a cheapest feasible
 *             combination by brute force (tied axes at equal ARW, bounds),
 *             cost equal; a combination within 1e-7 of a limit is
 *             ambiguous and accepted either way.  (A combination whose
 *             samples are all below 99 % of the limits is feasible without
 *             refining its windows: refining raises a sampled maximum by far
 *             less.)
 *   alts      catalog: the alternatives are the next feasible combinations
 *             in order of cost.
 *   infeas    infeasible problems: the allocator says infeasible.
 *   best_si   infeasible: best_si of every requirement is its value with
 *             the best gyros allowed (1e-6; grades within the bounds, tied
 *             axes at a common ARW).
 *
 * Environment: ARW_PROPERTY_SCALE (multiplies the number of problems; case n
 * has the same seed whatever the scale), ARW_PROPERTY_CASE (only that case of
 * every group), ARW_PROPERTY_GROUP (only the groups whose name contains it),
 * ARW_PROPERTY_VERBOSE (1: a line per problem with its times; 2: every
 * problem's JSON and the reference's work).
 * Built with ARW_TEST_REDUCED (the sanitizer build) a fifth of the problems
 * run.  ARW_PROPTEST_NO_CERT leaves out arw_allocator_optimality (for an
 * allocator without it: 'cert' then checks arw_allocator_kkt_residual only).
 *
 * Reference and tolerances: tests/alloc_reference.h.  Windows are sampled
 * every 20 s for held segments and indexed rotation, at most 1/40 of the
 * rotation period for continuous rotation, every 600 s for a constant
 * attitude (every variance grows with time there), plus the ends and the
 * attitude switch times, then refined around the sampled maxima; the
 * sampled optimum is a lower bound and the refined point an upper bound of
 * the least cost, typically 1e-10 apart, well inside the 1e-6 of
 * 'cost_lb'/'cost_ub'.  The CEP group's reference solves use the samples
 * and the peaks refined at the allocator's point (a local optimum, 1e-5).
 */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "alloc_reference.h"
#include "arwalloc/arwalloc.h"
#include "testutil.h"

#define D2R ARW_DEG_TO_RAD
#define KU ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S
#define MAX_MISSIONS 8
#define MAX_REQS 50

#define TOL_COST 1e-6
#define TOL_ARW 1e-4
#define TOL_FEAS 1e-7
#define TOL_SCALE 1e-9
#define TOL_CEP_LOCAL 1e-5
#define TOL_NEIGH 1e-7
#define TOL_BEST 1e-6
#define TOL_AMBIG 1e-7
#define UNIQUE_DELTA 1e-10 /* the least resolution of 'unique' (the reference's is 1e-12) */

/* ---- PRNG: splitmix64 seeding xoshiro256** ---- */

typedef struct {
    uint64_t s[4];
} rng;

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static void rng_seed(rng *r, uint64_t seed)
{
    for (int i = 0; i < 4; i++)
        r->s[i] = splitmix64(&seed);
}

static uint64_t rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

static uint64_t rng_next(rng *r)
{
    uint64_t res = rotl(r->s[1] * 5, 7) * 9, t = r->s[1] << 17;
    r->s[2] ^= r->s[0];
    r->s[3] ^= r->s[1];
    r->s[1] ^= r->s[2];
    r->s[0] ^= r->s[3];
    r->s[2] ^= t;
    r->s[3] = rotl(r->s[3], 45);
    return res;
}

static double u01(rng *r)
{
    return (double)(rng_next(r) >> 11) * 0x1.0p-53;
}

static double unif(rng *r, double a, double b)
{
    return a + (b - a) * u01(r);
}

static double logu(rng *r, double a, double b)
{
    return exp(unif(r, log(a), log(b)));
}

static int irand(rng *r, int a, int b) /* a..b inclusive */
{
    return a + (int)(rng_next(r) % (uint64_t)(b - a + 1));
}

static int chance(rng *r, double p)
{
    return u01(r) < p;
}

static double gauss(rng *r)
{
    double a = u01(r), b = u01(r);
    return sqrt(-2.0 * log(a + 1e-300)) * cos(2.0 * M_PI * b);
}

/* ---- a growing string ---- */

typedef struct {
    char *s;
    size_t n, cap;
} sbuf;

static void sb_printf(sbuf *b, const char *fmt, ...)
{
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        size_t room = b->cap - b->n;
        int w = b->s ? vsnprintf(b->s + b->n, room, fmt, ap) : -1;
        va_end(ap);
        if (w >= 0 && (size_t)w < room) {
            b->n += (size_t)w;
            return;
        }
        size_t cap = b->cap ? 2 * b->cap : 1024;
        while (w >= 0 && cap < b->n + (size_t)w + 1)
            cap *= 2;
        char *ns = realloc(b->s, cap);
        assert_non_null(ns);
        b->s = ns;
        b->cap = cap;
    }
}

static void sb_reset(sbuf *b)
{
    b->n = 0;
    if (b->s)
        b->s[0] = '\0';
}

/* ---- the problem ---- */

static const char *const qname[ARW_QUANTITY_COUNT] = {
    "position_east", "position_north", "position_horizontal", "velocity_east", "velocity_north",
    "velocity_horizontal", "heading", "tilt_east", "tilt_north"};

/* quantity kind: 0 position, 1 velocity, 2 angle */
static int qkind(int q)
{
    return q <= 2 ? 0 : q <= 5 ? 1 : 2;
}

static int qhorizontal(int q)
{
    return q == ARW_Q_POSITION_HORIZONTAL || q == ARW_Q_VELOCITY_HORIZONTAL;
}

typedef struct {
    const char *key;
    double si;
} unit;

static const unit units[3][4] = {
    {{"limit_m", 1.0}, {"limit_km", 1000.0}, {"limit_nmi", 1852.0}, {NULL, 0}},
    {{"limit_mps", 1.0}, {NULL, 0}, {NULL, 0}, {NULL, 0}},
    {{"limit_deg", M_PI / 180.0}, {"limit_arcmin", M_PI / 10800.0}, {"limit_arcsec", M_PI / 648000.0},
     {"limit_mrad", 1e-3}}};
static const int n_units[3] = {3, 1, 4};

typedef struct {
    int q;
    char stat[48]; /* JSON fragment; "" to leave it out */
    int cep;
    int unit;
    int window;
    double w[2];
    int nt;
    double at[3];
    double factor;
    double limit_value; /* in the unit */
    int has_id;
} req_spec;

enum { ATT_CONSTANT = 0, ATT_SEGMENTS, ATT_ROTATION, ATT_INDEXED };
static const char *const att_name[] = {"constant", "segments", "rotation", "indexed"};

typedef struct {
    int kind;
    double lat_deg, dur_h, dur_s;
    double hdg, pitch, roll;
    arw_attitude_sample seg[8];
    size_t nseg;
    double kinks[8];
    size_t nkinks;
    double pos[4][2];
    arw_rotation rot;
    double step;
    double c_bn[3][3];
    arw_history *h;
    int nreq;
    req_spec req[MAX_REQS];
    sbuf json;
    arw_requirements *rs;
} gen_mission;

typedef struct {
    int catalog;
    /* power */
    int per_axis, omit_shared;
    double kref[3], cref[3], expo[3]; /* deg/sqrt(h); shared model: [0] */
    /* catalog */
    int shared_catalog;
    int ng[3];
    char garw[3][6][24]; /* as written */
    double gcost[3][6];
    /* bounds (deg/sqrt(h), as written) */
    int bounds_mode; /* 0 none, 1 shared, 2 per axis */
    char bmin[3][32], bmax[3][32];
    /* ties */
    int ntie, tie[3];
} cost_spec;

typedef struct {
    const char *group;
    int index;
    uint64_t seed;
    int nm;
    gen_mission m[MAX_MISSIONS];
    cost_spec cs;
    sbuf cost_json;
    arw_cost_model *cost;
    ref_problem *ref;
    double kd[3]; /* the design point (rad/sqrt(s)) */
    int want_cep;
} problem;

/* ---- statistics of a group ---- */

enum {
    P_RUN, P_FEASFLAG, P_BOUNDS, P_COSTCONS, P_FEASIBLE, P_COST_LB, P_COST_UB, P_ARW, P_CERT,
    P_SCALE, P_CEP_NEIGH, P_CEP_LOCAL, P_CHOICE, P_ALTS, P_INFEAS, P_BEST_SI, NPROP
};
static const char *const prop_name[NPROP] = {
    "run", "feasflag", "bounds", "costcons", "feasible", "cost_lb", "cost_ub", "arw", "cert",
    "scale", "cep_neigh", "cep_local", "choice", "alts", "infeas", "best_si"};

#define MAX_PRINTED 4

typedef struct {
    const char *name;
    long problems, ref_failures, nonunique_axes, ambiguous;
    long checks[NPROP], fails[NPROP];
    double worst[NPROP];
    char worst_where[NPROP][64];
    int printed[NPROP];
    double *times;
    size_t nt, capt;
    double max_sampling_gap; /* max cost_ub / cost_lb - 1 */
    double max_cost_err;     /* max |cost / reference - 1| over convex problems */
    double max_arw_err;
    long local_cheaper; /* CEP: the reference from the best gyros found a cheaper optimum */
    /* coverage */
    long tied, bounded, at_min, at_max, requirements, windows, varying_missions, missions;
} gstats;

static int verbose;

static void where_of(const problem *pb, char *out, size_t n)
{
    snprintf(out, n, "%s case %d seed 0x%016llx", pb->group, pb->index, (unsigned long long)pb->seed);
}

/* One check: ok, or a failure with its badness (for the worst) and message. */
static int check(gstats *g, int prop, const problem *pb, int ok, double badness, const char *fmt, ...)
{
    g->checks[prop]++;
    if (ok)
        return 1;
    g->fails[prop]++;
    char w[64];
    where_of(pb, w, sizeof w);
    if (g->fails[prop] == 1 || badness > g->worst[prop] || isnan(badness)) {
        g->worst[prop] = badness;
        snprintf(g->worst_where[prop], sizeof g->worst_where[prop], "%s", w);
    }
    if (g->printed[prop] < MAX_PRINTED || verbose) {
        g->printed[prop]++;
        char msg[1024];
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(msg, sizeof msg, fmt, ap);
        va_end(ap);
        printf("FAIL [%s] %s: %s\n", w, prop_name[prop], msg);
    }
    return 0;
}

static void add_time(gstats *g, double s)
{
    if (g->nt == g->capt) {
        g->capt = g->capt ? 2 * g->capt : 256;
        g->times = realloc(g->times, g->capt * sizeof *g->times);
        assert_non_null(g->times);
    }
    g->times[g->nt++] = s;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static long total_checks(const gstats *g)
{
    long f = 0;
    for (int p = 0; p < NPROP; p++)
        f += g->checks[p];
    return f;
}

static long total_fails(const gstats *g)
{
    long f = 0;
    for (int p = 0; p < NPROP; p++)
        f += g->fails[p];
    return f;
}

/* every group's line, for the summary at the end */
static char summary[8][160];
static int n_summary;

static void report(gstats *g, double seconds)
{
    double med = 0.0;
    if (g->nt) {
        qsort(g->times, g->nt, sizeof *g->times, cmp_d);
        med = g->nt % 2 ? g->times[g->nt / 2] : 0.5 * (g->times[g->nt / 2 - 1] + g->times[g->nt / 2]);
    }
    double sum = 0.0;
    for (size_t i = 0; i < g->nt; i++)
        sum += g->times[i];
    printf("== %s: %ld problems, %.1f s (allocator %.1f s); allocator median %.3g ms per run (%zu runs)\n",
           g->name, g->problems, seconds, sum, 1e3 * med, g->nt);
    if (n_summary < 8)
        snprintf(summary[n_summary++], sizeof summary[0],
                 "%-20s %4ld problems %6ld checks %5ld failed  allocator median %8.3f ms  %6.1f s",
                 g->name, g->problems, total_checks(g), total_fails(g), 1e3 * med, seconds);
    printf("   reference failures %ld, non-unique axes %ld (ARW not compared), ambiguous %ld\n",
           g->ref_failures, g->nonunique_axes, g->ambiguous);
    if (g->max_sampling_gap > 0.0 || g->max_cost_err > 0.0)
        printf("   max cost_ub/cost_lb - 1 %.3g, max |cost/ref - 1| %.3g, max arw diff %.3g\n",
               g->max_sampling_gap, g->max_cost_err, g->max_arw_err);
    printf("   coverage: %ld missions (%ld varying), %ld requirements (%ld windows); %ld problems with tied "
           "axes, %ld with bounds\n",
           g->missions, g->varying_missions, g->requirements, g->windows, g->tied, g->bounded);
    if (g->at_min || g->at_max)
        printf("   the reference's optimum at a minimum bound on %ld axes, at a maximum on %ld\n", g->at_min,
               g->at_max);
    if (g->local_cheaper)
        printf("   CEP: %ld problems where the reference from the best gyros found a cheaper local "
               "optimum (informative)\n", g->local_cheaper);
    for (int p = 0; p < NPROP; p++)
        if (g->checks[p])
            printf("   %-10s %6ld checks %6ld failed%s%s%s\n", prop_name[p], g->checks[p],
                   g->fails[p], g->fails[p] ? "; worst " : "",
                   g->fails[p] ? "" : "", g->fails[p] ? g->worst_where[p] : "");
    for (int p = 0; p < NPROP; p++)
        if (g->fails[p])
            printf("   %-10s worst badness %.3g (%s)\n", prop_name[p], g->worst[p], g->worst_where[p]);
    fflush(stdout);
}

/* ---- generation ---- */

static void make_history(rng *r, gen_mission *m)
{
    double T = m->dur_s;
    char err[256] = "";
    arw_status st = ARW_OK;
    m->nkinks = 0;
    m->hdg = unif(r, -M_PI, M_PI);
    m->pitch = chance(r, 0.5) ? 0.0 : unif(r, -30, 30) * D2R;
    m->roll = chance(r, 0.5) ? 0.0 : unif(r, -30, 30) * D2R;
    switch (m->kind) {
    case ATT_CONSTANT: /* every variance grows with time: coarse samples do */
        m->step = 600.0;
        st = arw_history_constant(m->hdg, m->pitch, m->roll, T, &m->h);
        arw_attitude_dcm(m->hdg, m->pitch, m->roll, m->c_bn);
        break;
    case ATT_SEGMENTS: {
        m->step = 20.0;
        m->nseg = (size_t)irand(r, 2, 6);
        double t[8];
        for (size_t i = 1; i < m->nseg; i++)
            t[i] = unif(r, 0.02, 0.98) * T;
        qsort(t + 1, m->nseg - 1, sizeof *t, cmp_d);
        t[0] = 0.0;
        size_t n = 1;
        for (size_t i = 1; i < m->nseg; i++)
            if (t[i] - t[n - 1] >= 60.0)
                t[n++] = t[i];
        m->nseg = n;
        for (size_t i = 0; i < n; i++) {
            m->seg[i].time_s = t[i];
            m->seg[i].heading_rad = unif(r, -M_PI, M_PI);
            m->seg[i].pitch_rad = chance(r, 0.5) ? 0.0 : unif(r, -10, 10) * D2R;
            m->seg[i].roll_rad = chance(r, 0.5) ? 0.0 : unif(r, -10, 10) * D2R;
            if (i > 0)
                m->kinks[m->nkinks++] = t[i];
        }
        st = arw_history_from_segments(m->seg, n, T, &m->h, err, sizeof err);
        break;
    }
    case ATT_ROTATION: {
        memset(&m->rot, 0, sizeof m->rot);
        m->rot.kind = ARW_ROTATION_CONTINUOUS;
        m->rot.base_heading_rad = m->hdg;
        m->rot.base_pitch_rad = m->pitch;
        m->rot.base_roll_rad = m->roll;
        m->rot.axis_count = chance(r, 0.75) ? 1 : 2;
        double period = logu(r, 300.0, 7200.0);
        m->rot.axes[0] = chance(r, 0.7) ? 2 : irand(r, 0, 1);
        m->rot.axes[1] = (m->rot.axes[0] + irand(r, 1, 2)) % 3;
        m->rot.rate_rad_per_s[0] = (chance(r, 0.5) ? 1 : -1) * 2.0 * M_PI / period;
        m->rot.rate_rad_per_s[1] = (chance(r, 0.5) ? 1 : -1) * 2.0 * M_PI / logu(r, 600.0, 7200.0);
        m->step = fmin(20.0, period / 40.0);
        if (m->rot.axis_count == 2)
            m->step = fmin(m->step, 2.0 * M_PI / fabs(m->rot.rate_rad_per_s[1]) / 40.0);
        st = arw_history_from_rotation(&m->rot, T, &m->h, err, sizeof err);
        break;
    }
    default: { /* indexed */
        memset(&m->rot, 0, sizeof m->rot);
        m->rot.kind = ARW_ROTATION_INDEXED;
        m->rot.base_heading_rad = m->hdg;
        m->rot.base_pitch_rad = m->pitch;
        m->rot.base_roll_rad = m->roll;
        m->rot.axis_count = 1;
        m->rot.axes[0] = chance(r, 0.7) ? 2 : irand(r, 0, 1);
        m->rot.position_count = (size_t)irand(r, 2, 4);
        for (size_t i = 0; i < m->rot.position_count; i++) {
            m->pos[i][0] = unif(r, -M_PI, M_PI);
            m->pos[i][1] = 0.0;
        }
        m->rot.positions_rad = (const double (*)[2])m->pos;
        m->rot.dwell_s = logu(r, 300.0, 3600.0);
        m->rot.slew_rate_rad_per_s = logu(r, 1.0, 20.0) * D2R;
        m->step = 20.0;
        st = arw_history_from_rotation(&m->rot, T, &m->h, err, sizeof err);
        break;
    }
    }
    if (st != ARW_OK)
        print_error("history (%s): %s %s\n", att_name[m->kind], arw_status_to_string(st), err);
    assert_int_equal(st, ARW_OK);
}

static void make_req(rng *r, const gen_mission *m, req_spec *q, int cep_group, int window_share)
{
    memset(q, 0, sizeof *q);
    if (cep_group && chance(r, 0.6))
        q->q = chance(r, 0.75) ? ARW_Q_POSITION_HORIZONTAL : ARW_Q_VELOCITY_HORIZONTAL;
    else
        q->q = irand(r, 0, ARW_QUANTITY_COUNT - 1);
    if (qhorizontal(q->q)) {
        if (cep_group && chance(r, 0.7)) {
            q->cep = 1;
            snprintf(q->stat, sizeof q->stat, "%s", chance(r, 0.5) ? "\"cep\"" : "\"cep95\"");
        } else {
            int s = irand(r, 0, 2);
            snprintf(q->stat, sizeof q->stat, "%s", s == 0 ? "" : s == 1 ? "\"drms\"" : "\"2drms\"");
        }
    } else {
        int s = irand(r, 0, 4);
        if (s == 4) {
            double p = chance(r, 0.8) ? unif(r, 0.5, 0.9999) : unif(r, 0.01, 0.5);
            snprintf(q->stat, sizeof q->stat, "{\"probability\": %.10g}", p);
        } else {
            static const char *const k[] = {"", "\"1sigma\"", "\"2sigma\"", "\"3sigma\""};
            snprintf(q->stat, sizeof q->stat, "%s", k[s]);
        }
    }
    q->unit = irand(r, 0, n_units[qkind(q->q)] - 1);
    q->has_id = chance(r, 0.3);
    q->window = chance(r, window_share / 100.0);
    double T = m->dur_h;
    if (q->window) {
        q->w[0] = chance(r, 0.2) ? 0.0 : unif(r, 0.0, 0.8) * T;
        q->w[1] = chance(r, 0.3) ? T : q->w[0] + unif(r, 0.05, 1.0) * (T - q->w[0]);
        if (q->w[1] - q->w[0] < 0.01)
            q->w[1] = T;
    } else {
        q->nt = irand(r, 1, 3);
        for (int i = 0; i < q->nt; i++)
            q->at[i] = chance(r, 0.3) ? T : unif(r, 0.02, 1.0) * T;
    }
    q->factor = chance(r, 0.5) ? unif(r, 1.02, 1.3) : logu(r, 1.02, 5.0);
}

/* The requirements of mission m as JSON, with the limits of the specs
 * (placeholder: every limit 1 in its unit). */
static void write_reqs(gen_mission *m, int placeholder)
{
    sb_reset(&m->json);
    sb_printf(&m->json, "[");
    for (int i = 0; i < m->nreq; i++) {
        const req_spec *q = &m->req[i];
        sb_printf(&m->json, "%s{", i ? ", " : "");
        if (q->has_id)
            sb_printf(&m->json, "\"id\": \"req%d\", ", i);
        sb_printf(&m->json, "\"quantity\": \"%s\", ", qname[q->q]);
        if (q->stat[0])
            sb_printf(&m->json, "\"statistic\": %s, ", q->stat);
        sb_printf(&m->json, "\"%s\": %.17g, ", units[qkind(q->q)][q->unit].key,
                  placeholder ? 1.0 : q->limit_value);
        if (q->window) {
            sb_printf(&m->json, "\"window_h\": [%.17g, %.17g]}", q->w[0], q->w[1]);
        } else {
            sb_printf(&m->json, "\"at_h\": [");
            for (int t = 0; t < q->nt; t++)
                sb_printf(&m->json, "%s%.17g", t ? ", " : "", q->at[t]);
            sb_printf(&m->json, "]}");
        }
    }
    sb_printf(&m->json, "]");
}

static void parse_reqs(gen_mission *m)
{
    char err[512];
    arw_requirements_destroy(m->rs);
    m->rs = NULL;
    arw_status st = arw_requirements_parse(m->json.s, m->json.n, "gen.json", m->dur_s, &m->rs, err, sizeof err);
    if (st != ARW_OK)
        print_error("requirements: %s\n%s\n", err, m->json.s);
    assert_int_equal(st, ARW_OK);
}

static void write_cost(const cost_spec *c, double scale, sbuf *b)
{
    static const char *const ax[3] = {"x", "y", "z"};
    sb_reset(b);
    sb_printf(b, "{");
    int first = 1;
#define SEP() (first ? (first = 0, "") : ", ")
    if (!c->catalog) {
        if (!c->omit_shared)
            sb_printf(b, "%s\"model\": \"power\", \"reference_arw_deg_per_sqrt_h\": %.17g, "
                         "\"reference_cost\": %.17g, \"exponent\": %.17g",
                      SEP(), c->kref[0], c->cref[0] * scale, c->expo[0]);
    } else if (c->shared_catalog || !c->omit_shared) {
        sb_printf(b, "%s\"model\": \"catalog\", \"grades\": [", SEP());
        for (int g = 0; g < c->ng[0]; g++)
            sb_printf(b, "%s{\"name\": \"G%d\", \"arw_deg_per_sqrt_h\": %s, \"cost\": %.17g}",
                      g ? ", " : "", g, c->garw[0][g], c->gcost[0][g]);
        sb_printf(b, "]");
    }
    if (c->bounds_mode == 1)
        sb_printf(b, "%s\"arw_bounds_deg_per_sqrt_h\": [%s, %s]", SEP(), c->bmin[0], c->bmax[0]);
    for (int i = 0; i < 3; i++) {
        int own_model = c->catalog ? !c->shared_catalog : c->per_axis;
        if (!own_model && c->bounds_mode != 2)
            continue;
        sb_printf(b, "%s\"%s\": {", SEP(), ax[i]);
        int m = own_model ? i : 0;
        if (!c->catalog) {
            sb_printf(b, "\"model\": \"power\", \"reference_arw_deg_per_sqrt_h\": %.17g, "
                         "\"reference_cost\": %.17g, \"exponent\": %.17g",
                      c->kref[m], c->cref[m] * scale, c->expo[m]);
        } else {
            sb_printf(b, "\"model\": \"catalog\", \"grades\": [");
            for (int g = 0; g < c->ng[m]; g++)
                sb_printf(b, "%s{\"name\": \"G%d\", \"arw_deg_per_sqrt_h\": %s, \"cost\": %.17g}",
                          g ? ", " : "", g, c->garw[m][g], c->gcost[m][g]);
            sb_printf(b, "]");
        }
        if (c->bounds_mode == 2)
            sb_printf(b, ", \"arw_bounds_deg_per_sqrt_h\": [%s, %s]", c->bmin[i], c->bmax[i]);
        sb_printf(b, "}");
    }
    if (c->ntie) {
        sb_printf(b, "%s\"same_for\": [", SEP());
        for (int k = 0; k < c->ntie; k++)
            sb_printf(b, "%s\"%s\"", k ? ", " : "", ax[c->tie[k]]);
        sb_printf(b, "]");
    }
#undef SEP
    sb_printf(b, "}");
}

static arw_cost_model *parse_cost(const sbuf *b, int must)
{
    arw_cost_model *c = NULL;
    char err[512];
    arw_status st = arw_cost_parse(b->s, b->n, "cost.json", &c, err, sizeof err);
    if (st != ARW_OK && must)
        print_error("cost: %s\n%s\n", err, b->s);
    if (must)
        assert_int_equal(st, ARW_OK);
    return st == ARW_OK ? c : NULL;
}

/* group of each axis (as arw_cost_same_for) */
static void tie_groups(const cost_spec *c, int g[3])
{
    for (int i = 0; i < 3; i++)
        g[i] = i;
    if (c->ntie) {
        int m = 3;
        for (int k = 0; k < c->ntie; k++)
            m = c->tie[k] < m ? c->tie[k] : m;
        for (int k = 0; k < c->ntie; k++)
            g[c->tie[k]] = m;
    }
}

static void make_ties(rng *r, cost_spec *c)
{
    c->ntie = 0;
    double x = u01(r);
    if (x < 0.15) {
        c->ntie = 3;
        c->tie[0] = 0;
        c->tie[1] = 1;
        c->tie[2] = 2;
    } else if (x < 0.35) {
        c->ntie = 2;
        int a = irand(r, 0, 2), b = (a + irand(r, 1, 2)) % 3;
        c->tie[0] = chance(r, 0.5) ? a : b; /* any order */
        c->tie[1] = c->tie[0] == a ? b : a;
    }
}

static void fmt_num(char *out, size_t n, double v)
{
    snprintf(out, n, "%.17g", v);
}

/* A power-law cost model, the design point and bounds around it. */
static void make_power_cost(rng *r, problem *pb)
{
    cost_spec *c = &pb->cs;
    memset(c, 0, sizeof *c);
    /* the ends of the ranges a sixth of the time each */
    double x0 = u01(r);
    double base = x0 < 1.0 / 6 ? 1e-6 : x0 < 2.0 / 6 ? 1e9 : logu(r, 1e-6, 1e9);
    c->per_axis = chance(r, 0.6);
    c->omit_shared = c->per_axis && chance(r, 0.3);
    for (int i = 0; i < 3; i++) {
        c->kref[i] = logu(r, 1e-4, 1.0);
        c->cref[i] = base * (i == 0 || c->per_axis ? logu(r, 0.1, 10.0) : 1.0);
        if (c->per_axis && i > 0 && chance(r, 0.04))
            c->cref[i] = 0.0; /* a free axis (reference_cost 0 is allowed) */
        double xe = u01(r);
        c->expo[i] = xe < 0.1 ? 0.25 : xe < 0.2 ? 4.0 : unif(r, 0.25, 4.0);
    }
    make_ties(r, c);
    int g[3];
    tie_groups(c, g);
    double kd[3] = {0, 0, 0}; /* g[i] <= i: set before use */
    for (int i = 0; i < 3; i++)
        kd[i] = g[i] == i ? logu(r, 1e-4, 0.3) : kd[g[i]];
    for (int i = 0; i < 3; i++)
        pb->kd[i] = kd[i] * KU;
    double x = u01(r);
    c->bounds_mode = x < 0.4 ? 0 : x < 0.7 ? 1 : 2;
    if (c->bounds_mode == 1) {
        double lo = fmin(kd[0], fmin(kd[1], kd[2])), hi = fmax(kd[0], fmax(kd[1], kd[2]));
        fmt_num(c->bmin[0], sizeof c->bmin[0], lo * (chance(r, 0.3) ? unif(r, 0.8, 1.0) : logu(r, 0.01, 1.0)));
        fmt_num(c->bmax[0], sizeof c->bmax[0], hi * (chance(r, 0.3) ? unif(r, 1.0, 1.3) : logu(r, 1.0, 30.0)));
    } else if (c->bounds_mode == 2) {
        for (int i = 0; i < 3; i++) {
            if (chance(r, 0.04)) { /* a fixed axis */
                fmt_num(c->bmin[i], sizeof c->bmin[i], kd[i]);
                fmt_num(c->bmax[i], sizeof c->bmax[i], kd[i]);
                continue;
            }
            fmt_num(c->bmin[i], sizeof c->bmin[i], kd[i] * (chance(r, 0.3) ? unif(r, 0.8, 1.0) : logu(r, 0.01, 1.0)));
            fmt_num(c->bmax[i], sizeof c->bmax[i], kd[i] * (chance(r, 0.3) ? unif(r, 1.0, 1.3) : logu(r, 1.0, 30.0)));
        }
    }
    write_cost(c, 1.0, &pb->cost_json);
    pb->cost = parse_cost(&pb->cost_json, 1);
}

static void free_problem(problem *pb)
{
    for (int i = 0; i < pb->nm; i++) {
        arw_history_destroy(pb->m[i].h);
        arw_requirements_destroy(pb->m[i].rs);
        free(pb->m[i].json.s);
    }
    arw_cost_destroy(pb->cost);
    free(pb->cost_json.s);
    ref_destroy(pb->ref);
    memset(pb, 0, sizeof *pb);
}

static void build_ref(problem *pb)
{
    ref_mission_spec sp[MAX_MISSIONS];
    for (int i = 0; i < pb->nm; i++) {
        gen_mission *m = &pb->m[i];
        memset(&sp[i], 0, sizeof sp[i]);
        sp[i].latitude_rad = m->lat_deg * D2R;
        sp[i].history = m->h;
        sp[i].constant = m->kind == ATT_CONSTANT;
        memcpy(sp[i].c_bn, m->c_bn, sizeof m->c_bn);
        sp[i].duration_s = m->dur_s;
        sp[i].kinks_s = m->kinks;
        sp[i].n_kinks = m->nkinks;
        sp[i].step_s = m->step;
        sp[i].reqs = m->rs;
    }
    char err[256];
    pb->ref = ref_create(sp, (size_t)pb->nm, err, sizeof err);
    if (!pb->ref)
        print_error("reference: %s\n", err);
    assert_non_null(pb->ref);
}

/* Limits: each requirement's value at the design point times its factor
 * (rewritten JSON, parsed again, rebound in the reference). */
static void set_limits(problem *pb, const double k[3])
{
    size_t nr = ref_requirement_count(pb->ref);
    double *ratio = malloc(nr * sizeof *ratio);
    assert_non_null(ratio);
    ref_eval(pb->ref, k, 0, ratio, NULL);
    size_t j = 0;
    for (int i = 0; i < pb->nm; i++) {
        gen_mission *m = &pb->m[i];
        for (int r = 0; r < m->nreq; r++, j++) {
            req_spec *q = &m->req[r];
            double v = ratio[j] * ref_requirement_limit(pb->ref, j);
            if (!(v > 1e-300) || !isfinite(v))
                v = 1.0; /* a zero value (t = 0): any limit */
            q->limit_value = v * q->factor / units[qkind(q->q)][q->unit].si;
        }
        write_reqs(m, 0);
        parse_reqs(m);
    }
    free(ratio);
    const arw_requirements *sets[MAX_MISSIONS];
    for (int i = 0; i < pb->nm; i++)
        sets[i] = pb->m[i].rs;
    if (ref_rebind(pb->ref, sets) != 0)
        print_error("rebind: %s\n", ref_errmsg(pb->ref));
    assert_int_equal(ref_rebind(pb->ref, sets), 0);
}

/* Missions and requirements (placeholder limits), then the reference. */
static void make_missions(rng *r, problem *pb, int nm, int kind_mode, int nreq_total, int window_share,
                          int cep_group)
{
    pb->nm = nm;
    int left = nreq_total;
    for (int i = 0; i < nm; i++) {
        gen_mission *m = &pb->m[i];
        memset(m, 0, sizeof *m);
        /* varying: held segments half the time, else a rotation (continuous
         * or indexed); any: a quarter constant */
        static const int varying[4] = {ATT_SEGMENTS, ATT_SEGMENTS, ATT_ROTATION, ATT_INDEXED};
        m->kind = kind_mode >= 0 ? kind_mode : varying[irand(r, 0, 3)];
        if (kind_mode == -2 && chance(r, 0.25))
            m->kind = ATT_CONSTANT;
        m->lat_deg = unif(r, -80.0, 80.0);
        m->dur_h = logu(r, 1.0, 100.0);
        m->dur_s = m->dur_h * ARW_HOUR_S;
        make_history(r, m);
        int share = i + 1 == nm ? left : 1 + irand(r, 0, (left - (nm - i)) / (nm - i) * 2);
        if (share > left - (nm - i - 1))
            share = left - (nm - i - 1);
        if (share < 1)
            share = 1;
        if (share > MAX_REQS)
            share = MAX_REQS;
        m->nreq = share;
        left -= share;
        for (int q = 0; q < m->nreq; q++)
            make_req(r, m, &m->req[q], cep_group, window_share);
        write_reqs(m, 1);
        parse_reqs(m);
    }
    if (cep_group) { /* at least one CEP limit */
        int any = 0;
        for (int i = 0; i < nm; i++)
            for (int q = 0; q < pb->m[i].nreq; q++)
                any |= pb->m[i].req[q].cep;
        if (!any) {
            req_spec *q = &pb->m[0].req[0];
            q->q = ARW_Q_POSITION_HORIZONTAL;
            q->cep = 1;
            snprintf(q->stat, sizeof q->stat, "\"cep\"");
            q->unit = 0;
            write_reqs(&pb->m[0], 1);
            parse_reqs(&pb->m[0]);
        }
    }
    build_ref(pb);
}

/* a random index with ratio[j] > 0 (every value here is positive; the
 * first one if none is) */
static size_t pick_positive(rng *r, const double *ratio, size_t n)
{
    size_t cnt = 0;
    for (size_t j = 0; j < n; j++)
        cnt += ratio[j] > 0.0;
    if (cnt == 0)
        return 0;
    size_t k = (size_t)irand(r, 0, (int)cnt - 1);
    for (size_t j = 0; j < n; j++)
        if (ratio[j] > 0.0 && k-- == 0)
            return j;
    return 0;
}

static int draw_nreq(rng *r, int nm)
{
    int n = chance(r, 0.5) ? irand(r, 1, 8) : (int)lround(logu(r, 1.0, 50.0));
    if (n < nm)
        n = nm;
    return n > MAX_REQS ? MAX_REQS : n;
}

/* ---- running the allocator ---- */

typedef struct {
    arw_status st;
    char msg[512];
    int feasible;
    double k[3], cost;
    size_t nres;
    arw_alloc_requirement *res;
    arw_status opt_st;
    arw_alloc_optimality opt;
    double kkt; /* arw_allocator_kkt_residual */
    int have_grades;
    size_t grade[3];
    size_t nalt;
    size_t alt[ARW_ALLOC_MAX_ALTERNATIVES][3];
    double altc[ARW_ALLOC_MAX_ALTERNATIVES];
    double seconds;
} alloc_out;

static void run_alloc(const problem *pb, const arw_cost_model *cost, alloc_out *o, gstats *g)
{
    memset(o, 0, sizeof *o);
    double t0 = wall();
    arw_allocator *a = arw_allocator_create();
    assert_non_null(a);
    arw_status st = ARW_OK;
    for (int i = 0; i < pb->nm && st == ARW_OK; i++)
        st = arw_allocator_add_mission(a, NULL, pb->m[i].lat_deg * D2R, pb->m[i].h, pb->m[i].rs);
    if (st == ARW_OK)
        st = arw_allocator_set_cost(a, cost);
    if (st == ARW_OK)
        st = arw_allocator_run(a);
    o->seconds = wall() - t0;
    add_time(g, o->seconds);
    o->st = st;
    snprintf(o->msg, sizeof o->msg, "%s", arw_allocator_errmsg(a));
    if (st == ARW_OK) {
        o->feasible = arw_allocator_feasible(a);
        arw_allocator_arw(a, o->k);
        o->cost = arw_allocator_cost(a);
        o->nres = arw_allocator_requirement_count(a);
        o->res = calloc(o->nres ? o->nres : 1, sizeof *o->res);
        assert_non_null(o->res);
        for (size_t k = 0; k < o->nres; k++)
            arw_allocator_requirement(a, k, &o->res[k]);
#ifndef ARW_PROPTEST_NO_CERT
        o->opt_st = arw_allocator_optimality(a, &o->opt);
#else
        o->opt_st = ARW_ERR_STATE;
#endif
        o->kkt = arw_allocator_kkt_residual(a);
        o->have_grades = arw_allocator_grades(a, o->grade) == ARW_OK;
        o->nalt = arw_allocator_alternative_count(a);
        for (size_t k = 0; k < o->nalt && k < ARW_ALLOC_MAX_ALTERNATIVES; k++)
            arw_allocator_alternative(a, k, o->alt[k], &o->altc[k]);
    }
    arw_allocator_destroy(a);
}

static void free_out(alloc_out *o)
{
    free(o->res);
    o->res = NULL;
}

static int check_run(gstats *g, const problem *pb, const alloc_out *o, const ref_solution *rs)
{
    if (rs && rs->ok && rs->feasible)
        return check(g, P_RUN, pb, o->st == ARW_OK, 1.0,
                     "arw_allocator_run: %s: %s (the reference's optimum: cost %.17g at ARW %.17g %.17g "
                     "%.17g deg/sqrt(h))",
                     arw_status_to_string(o->st), o->msg, rs->cost, rs->k[0] / KU, rs->k[1] / KU,
                     rs->k[2] / KU);
    return check(g, P_RUN, pb, o->st == ARW_OK, 1.0, "arw_allocator_run: %s: %s",
                 arw_status_to_string(o->st), o->msg);
}

/* the certificate of a run */
static void check_cert(gstats *g, const problem *pb, const alloc_out *o, arw_alloc_guarantee want)
{
#ifdef ARW_PROPTEST_NO_CERT
    /* without the certificate: the KKT residual of the older API only */
    if (want == ARW_ALLOC_GLOBAL || want == ARW_ALLOC_LOCAL)
        check(g, P_CERT, pb, o->kkt <= ARW_ALLOC_KKT_TOL, o->kkt,
              "arw_allocator_kkt_residual %.17g > %.17g", o->kkt, ARW_ALLOC_KKT_TOL);
#else
    if (!check(g, P_CERT, pb, o->opt_st == ARW_OK, 1.0, "arw_allocator_optimality: %s",
               arw_status_to_string(o->opt_st)))
        return;
    const arw_alloc_optimality *c = &o->opt;
    check(g, P_CERT, pb, c->certified == 1, 1.0, "certified %d (method '%s')", c->certified, c->method);
    check(g, P_CERT, pb, c->guarantee == want, 1.0, "guarantee %s, expected %s (method '%s')",
          arw_alloc_guarantee_name(c->guarantee), arw_alloc_guarantee_name(want), c->method);
    if (want == ARW_ALLOC_GLOBAL || want == ARW_ALLOC_LOCAL)
        check(g, P_CERT, pb, c->kkt_residual <= ARW_ALLOC_KKT_TOL, c->kkt_residual,
              "kkt_residual %.17g > %.17g (method '%s')", c->kkt_residual, ARW_ALLOC_KKT_TOL, c->method);
    if (want == ARW_ALLOC_GLOBAL)
        check(g, P_CERT, pb, c->duality_gap <= ARW_ALLOC_GAP_TOL, c->duality_gap,
              "duality_gap %.17g > %.17g (method '%s')", c->duality_gap, ARW_ALLOC_GAP_TOL, c->method);
    if (want == ARW_ALLOC_LOCAL)
        check(g, P_CERT, pb, isnan(c->duality_gap), c->duality_gap,
              "duality_gap %.17g for a CEP problem (NaN expected)", c->duality_gap);
    if (want == ARW_ALLOC_EXHAUSTIVE || want == ARW_ALLOC_INFEASIBLE)
        check(g, P_CERT, pb, isnan(c->kkt_residual), c->kkt_residual,
              "kkt_residual %.17g for a %s answer (NaN expected)", c->kkt_residual,
              arw_alloc_guarantee_name(want));
    if (want != ARW_ALLOC_INFEASIBLE) /* certified: every requirement met */
        check(g, P_CERT, pb, c->max_violation <= 0.0, c->max_violation,
              "max_violation %.17g > 0 in a certified answer", c->max_violation);
    else
        check(g, P_CERT, pb, c->max_violation > 0.0, -c->max_violation,
              "infeasible but max_violation %.17g <= 0", c->max_violation);
#endif
}

/* bounds, tied axes, cost consistency, independent feasibility */
static void check_point(gstats *g, problem *pb, const alloc_out *o)
{
    double kmin[3], kmax[3];
    if (pb->cs.catalog) /* the bounds as given (grades outside them are not offered) */
        for (int i = 0; i < 3; i++) {
            kmin[i] = arw_cost_axis(pb->cost, i)->bounds_rad_per_sqrt_s[0];
            kmax[i] = arw_cost_axis(pb->cost, i)->bounds_rad_per_sqrt_s[1];
        }
    else
        ref_bounds(pb->ref, kmin, kmax);
    int groups[3];
    arw_cost_same_for(pb->cost, groups);
    for (int i = 0; i < 3; i++) {
        check(g, P_BOUNDS, pb, o->k[i] >= kmin[i] * (1 - 1e-12) && o->k[i] <= kmax[i] * (1 + 1e-12),
              o->k[i] / KU, "axis %d: ARW %.17g outside [%.17g, %.17g] deg/sqrt(h)", i, o->k[i] / KU,
              kmin[i] / KU, kmax[i] / KU);
        if (groups[i] != i) /* equal (to a few ulp) */
            check(g, P_BOUNDS, pb, arw_rel_diff(o->k[i], o->k[groups[i]]) <= 1e-15,
                  arw_rel_diff(o->k[i], o->k[groups[i]]),
                  "tied axes %d and %d: ARW %.17g and %.17g", i, groups[i], o->k[i] / KU,
                  o->k[groups[i]] / KU);
    }
    if (!pb->cs.catalog) {
        double c = ref_cost(pb->ref, o->k);
        check(g, P_COSTCONS, pb, arw_rel_diff(o->cost, c) <= 1e-9, arw_rel_diff(o->cost, c),
              "reported cost %.17g, cost model at the returned ARW %.17g", o->cost, c);
    }
    size_t nr = ref_requirement_count(pb->ref);
    double *ratio = malloc(nr * sizeof *ratio), *when = malloc(nr * sizeof *when);
    assert_non_null(ratio);
    assert_non_null(when);
    /* refined; the peaks found join the reference's samples */
    double worst = ref_eval(pb->ref, o->k, 2, ratio, when);
    for (size_t j = 0; j < nr; j++) {
        size_t mi, ri;
        ref_requirement_where(pb->ref, j, &mi, &ri);
        check(g, P_FEASIBLE, pb, ratio[j] <= 1.0 + TOL_FEAS, ratio[j] - 1.0,
              "requirement %zu of mission %zu: value %.17g > limit %.17g (ratio - 1 = %.3g) at t = "
              "%.17g s, ARW %.17g %.17g %.17g deg/sqrt(h)",
              ri, mi, ratio[j] * ref_requirement_limit(pb->ref, j), ref_requirement_limit(pb->ref, j),
              ratio[j] - 1.0, when[j], o->k[0] / KU, o->k[1] / KU, o->k[2] / KU);
    }
    (void)worst;
    free(ratio);
    free(when);
}

/* Is axis i's optimum unique at the resolution of the allocator's cost:
 * is the set of feasible points that cost at most the least cost times
 * 1 + delta narrower than TOL_ARW on that axis?  delta: the allocator's
 * own excess over the reference's least cost, at least UNIQUE_DELTA (a
 * point of that cost lies in the set, so its ARW can be anywhere in it).
 * -1 when the extent could not be computed. */
typedef struct {
    int done, ok;
    double delta;
    double klo[3], khi[3];
} extent;

static int axis_unique(problem *pb, const ref_solution *rs, extent *e, int i, double excess)
{
    double delta = fmax(UNIQUE_DELTA, excess);
    if (!e->done || delta > e->delta) {
        e->done = 1;
        e->delta = delta;
        e->ok = ref_extent(pb->ref, rs, delta, e->klo, e->khi) == 0;
        if (!e->ok && verbose >= 2)
            printf("  extent failed: %s\n", ref_errmsg(pb->ref));
    }
    if (!e->ok)
        return -1;
    return (e->khi[i] - e->klo[i]) <= TOL_ARW * rs->k[i];
}

/* Is axis i's optimum unique (axis_unique)?  A failed extent counts as a
 * failure of the reference, and an axis that is not unique (or not known to
 * be) as a non-unique one. */
static int unique_axis(gstats *g, problem *pb, const ref_solution *rs, extent *e, int i,
                       double excess)
{
    int u = axis_unique(pb, rs, e, i, excess);
    if (u < 0)
        g->ref_failures++;
    if (u <= 0)
        g->nonunique_axes++;
    return u > 0;
}

static void print_problem(const problem *pb)
{
    printf("---- %s case %d seed 0x%016llx\n", pb->group, pb->index, (unsigned long long)pb->seed);
    printf("cost: %s\n", pb->cost_json.s);
    for (int i = 0; i < pb->nm; i++) {
        const gen_mission *m = &pb->m[i];
        printf("mission %d: %s, lat %.6g deg, %.6g h, step %g s, heading %.4g pitch %.4g roll %.4g deg\n", i,
               att_name[m->kind], m->lat_deg, m->dur_h, m->step, m->hdg / D2R, m->pitch / D2R, m->roll / D2R);
        printf("  requirements: %s\n", m->json.s);
    }
}

static void count_coverage(gstats *g, const problem *pb)
{
    g->tied += pb->cs.ntie > 0;
    g->bounded += pb->cs.bounds_mode != 0;
    g->missions += pb->nm;
    for (int i = 0; i < pb->nm; i++) {
        g->varying_missions += pb->m[i].kind != ATT_CONSTANT;
        g->requirements += pb->m[i].nreq;
        for (int q = 0; q < pb->m[i].nreq; q++)
            g->windows += pb->m[i].req[q].window;
    }
}

/* one line per problem (ARW_PROPERTY_VERBOSE=1) */
static void problem_summary(const problem *pb, const gstats *g, size_t nt0, double seconds)
{
    double ta = 0.0;
    for (size_t i = nt0; i < g->nt; i++)
        ta += g->times[i];
    int nreq = 0, nwin = 0;
    char kinds[128] = "";
    size_t len = 0;
    for (int i = 0; i < pb->nm; i++) {
        nreq += pb->m[i].nreq;
        for (int q = 0; q < pb->m[i].nreq; q++)
            nwin += pb->m[i].req[q].window;
        int w = snprintf(kinds + len, sizeof kinds - len, "%s%s %.3gh", i ? ", " : "", att_name[pb->m[i].kind],
                         pb->m[i].dur_h);
        if (w > 0 && (size_t)w < sizeof kinds - len)
            len += (size_t)w;
    }
    printf("  %s case %d: %d missions (%s), %d requirements (%d windows): %.1f ms, allocator %.1f ms "
           "(%zu runs)\n", pb->group, pb->index, pb->nm, kinds, nreq, nwin, 1e3 * seconds, 1e3 * ta, g->nt - nt0);
}

/* ---- the power-law groups ---- */

typedef struct {
    const char *name;
    int count;
    uint64_t seed;
    int kind;  /* mission attitude: ATT_*, -1 varying, -2 any */
    int nm_lo, nm_hi;
    int window_share;
    int cep;
    int infeasible;
    double scale_share; /* share of problems also run with scaled costs */
} power_group;

static int env_int(const char *name, int dflt)
{
    const char *s = getenv(name);
    return s && *s ? atoi(s) : dflt;
}

/* ARW_PROPERTY_GROUP: run only the groups whose name contains it */
static int group_selected(const char *name)
{
    const char *s = getenv("ARW_PROPERTY_GROUP");
    return !s || !*s || strstr(name, s) != NULL;
}

static int group_count(int n)
{
    const char *s = getenv("ARW_PROPERTY_SCALE");
    double f = s && *s ? atof(s) : 1.0;
#ifdef ARW_TEST_REDUCED
    f *= 0.2;
#endif
    int c = (int)lround(n * f);
    return c < 1 ? 1 : c;
}

static void scale_check(gstats *g, problem *pb, rng *r, const alloc_out *o, const ref_solution *rs,
                        extent *e)
{
    /* k in -6..6, k != 0, keeping every reference_cost within the 1e15 the
     * cost model accepts */
    double cmax = 0.0;
    for (int i = 0; i < 3; i++)
        cmax = fmax(cmax, pb->cs.cref[i]);
    int khi = (int)floor(log10(1e15 / cmax));
    if (khi > 6)
        khi = 6;
    int k = khi >= 1 && chance(r, 0.5) ? irand(r, 1, khi) : -irand(r, 1, 6);
    double f = pow(10.0, k);
    sbuf b = {NULL, 0, 0};
    write_cost(&pb->cs, f, &b);
    arw_cost_model *c2 = parse_cost(&b, 1);
    alloc_out o2;
    run_alloc(pb, c2, &o2, g);
    if (check(g, P_SCALE, pb, o2.st == ARW_OK && o2.feasible, 1.0,
              "costs x 1e%d: run %s, feasible %d: %s", k, arw_status_to_string(o2.st), o2.feasible, o2.msg)) {
        for (int i = 0; i < 3; i++) {
            double d = arw_rel_diff(o2.k[i], o->k[i]);
            if (d <= TOL_SCALE) {
                g->checks[P_SCALE]++;
                continue;
            }
            double ex = fmax(o->cost / rs->cost_lb - 1.0, o2.cost / f / rs->cost_lb - 1.0);
            if (!unique_axis(g, pb, rs, e, i, ex))
                continue;
            check(g, P_SCALE, pb, 0, d,
                  "costs x 1e%d: axis %d ARW %.17g, unscaled %.17g deg/sqrt(h) (rel diff %.3g > %.0e; the "
                  "optimum is unique: near-optimal set %.17g..%.17g)",
                  k, i, o2.k[i] / KU, o->k[i] / KU, d, TOL_SCALE, e->klo[i] / KU, e->khi[i] / KU);
        }
        double dc = arw_rel_diff(o2.cost / f, o->cost);
        check(g, P_SCALE, pb, dc <= TOL_SCALE, dc, "costs x 1e%d: cost / 1e%d = %.17g, unscaled %.17g", k,
              k, o2.cost / f, o->cost);
    }
    free_out(&o2);
    arw_cost_destroy(c2);
    free(b.s);
}

/* CEP: local optimality by perturbation, and the local reference. */
static void cep_checks(gstats *g, problem *pb, rng *r, const alloc_out *o, const ref_solution *glob,
                       int glob_ok)
{
    /* the allocator's refined peaks join the reference's samples */
    ref_solution loc;
    double k0[3];
    int groups[3];
    arw_cost_same_for(pb->cost, groups);
    double d0[3];
    for (int i = 0; i < 3; i++)
        d0[i] = 0.02 * gauss(r);
    for (int i = 0; i < 3; i++)
        k0[i] = o->k[i] * exp(d0[groups[i]]);
    double kmin[3], kmax[3];
    ref_bounds(pb->ref, kmin, kmax);
    for (int i = 0; i < 3; i++)
        k0[i] = fmin(kmax[i], fmax(kmin[i], k0[i]));
    double tl = wall();
    int lst = ref_solve_local(pb->ref, k0, &loc);
    if (verbose >= 2)
        printf("  local reference: %.3f s, %d rounds, %ld Newton steps\n", wall() - tl, loc.rounds,
               loc.newton_steps);
    if (lst != 0) {
        g->ref_failures++;
        printf("  [%s case %d] reference (local) failed: %s\n", pb->group, pb->index, ref_errmsg(pb->ref));
    } else {
        double d = o->cost / loc.cost - 1.0;
        check(g, P_CEP_LOCAL, pb, fabs(d) <= TOL_CEP_LOCAL, fabs(d),
              "cost %.17g, reference local optimum from the allocator's neighbourhood %.17g (rel %.3g); "
              "ARW %.17g %.17g %.17g vs %.17g %.17g %.17g deg/sqrt(h)",
              o->cost, loc.cost, d, o->k[0] / KU, o->k[1] / KU, o->k[2] / KU, loc.k[0] / KU, loc.k[1] / KU,
              loc.k[2] / KU);
        g->max_cost_err = fmax(g->max_cost_err, fabs(d));
    }
    if (glob_ok && glob->feasible && glob->cost < o->cost * (1.0 - TOL_CEP_LOCAL)) {
        g->local_cheaper++;
        if (verbose)
            printf("  [%s case %d] reference from the best gyros: cost %.17g < allocator %.17g (another "
                   "local optimum)\n", pb->group, pb->index, glob->cost, o->cost);
    }
    /* perturbations, scaled onto the boundary of the sampled constraints
     * (with the peaks refined at the allocator's point: check_point) */
    double worst = 0.0;
    int bad = 0;
    char msg[512] = "";
    for (int trial = 0; trial < 24; trial++) {
        double sigma = trial < 8 ? 1e-4 : trial < 16 ? 1e-3 : 1e-2;
        double d[3], kp[3];
        for (int i = 0; i < 3; i++)
            d[i] = sigma * gauss(r);
        for (int i = 0; i < 3; i++)
            kp[i] = fmin(kmax[i], fmax(kmin[i], o->k[i] * exp(d[groups[i]])));
        double G = ref_max_g(pb->ref, kp);
        int clamped = 0;
        for (int i = 0; i < 3; i++) {
            double v = kp[i] * exp(-G);
            double cv = fmin(kmax[i], fmax(kmin[i], v));
            clamped |= cv != v;
            kp[i] = cv;
        }
        if (clamped && ref_max_g(pb->ref, kp) > 1e-12)
            continue;
        double c = ref_cost(pb->ref, kp);
        double rel = 1.0 - c / o->cost;
        if (rel > TOL_NEIGH && rel > worst) {
            worst = rel;
            bad = 1;
            snprintf(msg, sizeof msg,
                     "a feasible neighbour (perturbation %.0e) costs %.17g < %.17g (rel %.3g): ARW %.17g %.17g "
                     "%.17g deg/sqrt(h)",
                     sigma, c, o->cost, rel, kp[0] / KU, kp[1] / KU, kp[2] / KU);
        }
    }
    check(g, P_CEP_NEIGH, pb, !bad, worst, "%s", msg);
}

/* One limit below its value at k (the best gyros allowed): the requirement
 * picked at random among those with a positive ratio there gets its factor
 * times that ratio times a uniform draw from 0.3 to hi; then the limits for
 * kd again. */
static void make_one_limit_infeasible(rng *r, problem *pb, const double k[3], double hi,
                                      const double kd[3])
{
    size_t nr = ref_requirement_count(pb->ref);
    double *ratio = malloc(nr * sizeof *ratio);
    assert_non_null(ratio);
    ref_eval(pb->ref, k, 0, ratio, NULL);
    size_t j = pick_positive(r, ratio, nr), jj = 0;
    for (int i = 0; i < pb->nm; i++)
        for (int q = 0; q < pb->m[i].nreq; q++, jj++)
            if (jj == j)
                pb->m[i].req[q].factor *= ratio[j] * unif(r, 0.3, hi);
    free(ratio);
    set_limits(pb, kd);
}

/* An infeasible answer: every requirement's best_si is its value at kb, the
 * best ARW allowed (what names it in the message). */
static void check_best_values(gstats *g, const problem *pb, const alloc_out *o, const double kb[3],
                              const char *what)
{
    size_t nr = ref_requirement_count(pb->ref);
    double *v = malloc(nr * sizeof *v);
    assert_non_null(v);
    ref_values(pb->ref, kb, v);
    for (size_t j = 0; j < nr && j < o->nres; j++) {
        double d = arw_rel_diff(o->res[j].best_si, v[j]);
        check(g, P_BEST_SI, pb, d <= TOL_BEST, d,
              "requirement %zu: best_si %.17g, value with %s %.17g (ARW %.17g %.17g %.17g "
              "deg/sqrt(h))",
              j, o->res[j].best_si, what, v[j], kb[0] / KU, kb[1] / KU, kb[2] / KU);
    }
    free(v);
}

static void power_problem(const power_group *pg, gstats *g, int index)
{
    double tp0 = wall();
    size_t nt0 = g->nt;
    problem *pb = calloc(1, sizeof *pb);
    assert_non_null(pb);
    pb->group = pg->name;
    pb->index = index;
    uint64_t sx = pg->seed + (uint64_t)index;
    pb->seed = splitmix64(&sx);
    rng r;
    rng_seed(&r, pb->seed);
    int nm = irand(&r, pg->nm_lo, pg->nm_hi);
    make_missions(&r, pb, nm, pg->kind, draw_nreq(&r, nm), pg->window_share, pg->cep);
    make_power_cost(&r, pb);
    if (ref_set_cost(pb->ref, pb->cost) != 0) {
        print_problem(pb);
        print_error("reference cost: %s\n", ref_errmsg(pb->ref));
        fail();
    }
    set_limits(pb, pb->kd);
    if (pg->infeasible) { /* one limit below its value with the best gyros allowed */
        double kmin[3], kmax[3];
        ref_bounds(pb->ref, kmin, kmax);
        make_one_limit_infeasible(&r, pb, kmin, 0.9, pb->kd);
    }
    g->problems++;
    count_coverage(g, pb);
    if (verbose >= 2)
        print_problem(pb);
    ref_solution rs;
    double tr0 = wall();
    /* CEP: the samples, and (from check_point) the peaks refined at the
     * allocator's point, for the local solves */
    ref_set_refine(pb->ref, !pg->cep);
    int ref_ok = ref_solve(pb->ref, &rs) == 0;
    if (verbose >= 2)
        printf("  reference: %.3f s, %d rounds, %ld Newton steps, cost %.17g (ub %.17g)\n", wall() - tr0,
               rs.rounds, rs.newton_steps, rs.cost, rs.cost_ub);
    if (!ref_ok) {
        g->ref_failures++;
        printf("  [%s case %d] reference failed: %s\n", pb->group, pb->index, ref_errmsg(pb->ref));
    }
    alloc_out o;
    run_alloc(pb, pb->cost, &o, g);
    if (!check_run(g, pb, &o, ref_ok ? &rs : NULL)) {
        if (g->printed[P_RUN] <= MAX_PRINTED)
            print_problem(pb);
        goto done;
    }
    if (ref_ok)
        check(g, P_FEASFLAG, pb, o.feasible == rs.feasible, 1.0,
              "allocator feasible %d, reference %d (reference max ratio at its point %.17g)", o.feasible,
              rs.feasible, rs.max_ratio);
    if (pg->infeasible) {
        if (ref_ok && rs.feasible) { /* the generator's promise failed */
            g->ref_failures++;
            printf("  [%s case %d] the reference finds the 'infeasible' problem feasible\n", pb->group, pb->index);
        }
        check(g, P_INFEAS, pb, !o.feasible, 1.0, "feasible %d for an infeasible problem", o.feasible);
        check_cert(g, pb, &o, ARW_ALLOC_INFEASIBLE);
        if (!o.feasible) {
            double kmin[3], kmax[3];
            ref_bounds(pb->ref, kmin, kmax);
            check_best_values(g, pb, &o, kmin, "the best gyros allowed");
        }
        goto done;
    }
    if (!o.feasible || (ref_ok && !rs.feasible))
        goto done;
    check_point(g, pb, &o);
    check_cert(g, pb, &o, pg->cep ? ARW_ALLOC_LOCAL : ARW_ALLOC_GLOBAL);
    if (pg->cep) {
        cep_checks(g, pb, &r, &o, &rs, ref_ok);
        goto done;
    }
    if (!ref_ok)
        goto done;
    {
        double kmin[3], kmax[3];
        ref_bounds(pb->ref, kmin, kmax);
        for (int i = 0; i < 3; i++) {
            g->at_min += rs.k[i] <= kmin[i] * (1.0 + 1e-9);
            g->at_max += rs.k[i] >= kmax[i] * (1.0 - 1e-9);
        }
    }
    double lb = rs.cost_lb, ub = rs.cost_ub;
    if (isfinite(ub))
        g->max_sampling_gap = fmax(g->max_sampling_gap, ub / lb - 1.0);
    g->max_cost_err = fmax(g->max_cost_err, fabs(o.cost / rs.cost - 1.0));
    check(g, P_COST_LB, pb, o.cost >= lb * (1.0 - TOL_COST), 1.0 - o.cost / lb,
          "cost %.17g below the reference's lower bound %.17g (rel %.3g): the reference is wrong if the "
          "point is feasible", o.cost, lb, o.cost / lb - 1.0);
    if (isfinite(ub))
        check(g, P_COST_UB, pb, o.cost <= ub * (1.0 + TOL_COST), o.cost / ub - 1.0,
              "cost %.17g above the reference optimum %.17g (upper bound %.17g; rel %.3g); ARW %.17g %.17g "
              "%.17g, reference %.17g %.17g %.17g deg/sqrt(h)",
              o.cost, rs.cost, ub, o.cost / ub - 1.0, o.k[0] / KU, o.k[1] / KU, o.k[2] / KU,
              rs.k[0] / KU, rs.k[1] / KU, rs.k[2] / KU);
    extent e;
    memset(&e, 0, sizeof e);
    for (int i = 0; i < 3; i++) {
        double d = fabs(o.k[i] / rs.k[i] - 1.0);
        g->max_arw_err = fmax(g->max_arw_err, d);
        if (d <= TOL_ARW) {
            g->checks[P_ARW]++;
            continue;
        }
        if (!unique_axis(g, pb, &rs, &e, i, o.cost / rs.cost_lb - 1.0))
            continue;
        check(g, P_ARW, pb, 0, d,
              "axis %d: ARW %.17g, reference %.17g deg/sqrt(h) (rel %.3g; near-optimal set %.17g..%.17g); "
              "cost %.17g vs %.17g",
              i, o.k[i] / KU, rs.k[i] / KU, d, e.klo[i] / KU, e.khi[i] / KU, o.cost, rs.cost);
    }
    if (u01(&r) < pg->scale_share)
        scale_check(g, pb, &r, &o, &rs, &e);
done:
    if (verbose)
        problem_summary(pb, g, nt0, wall() - tp0);
    free_out(&o);
    free_problem(pb);
    free(pb);
}

static void run_power_group(const power_group *pg)
{
    if (!group_selected(pg->name))
        skip();
    gstats g;
    memset(&g, 0, sizeof g);
    g.name = pg->name;
    verbose = env_int("ARW_PROPERTY_VERBOSE", 0);
    int only = env_int("ARW_PROPERTY_CASE", -1);
    int n = group_count(pg->count);
    double t0 = wall();
    for (int i = 0; i < n; i++)
        if (only < 0 || only == i)
            power_problem(pg, &g, i);
    report(&g, wall() - t0);
    long f = total_fails(&g);
    free(g.times);
    if (f)
        fail_msg("%s: %ld property failures (see above; one case again: ARW_PROPERTY_GROUP=%s "
                 "ARW_PROPERTY_CASE=n ARW_PROPERTY_VERBOSE=2)", pg->name, f, pg->name);
}

ARW_TEST(power_constant, run_power_group(&(const power_group){"power_constant", 150, 0x1001,
                                                              ATT_CONSTANT, 1, 2, 25, 0, 0, 0.5}))

ARW_TEST(power_varying, run_power_group(&(const power_group){"power_varying", 45, 0x2002,
                                                             -1, 1, 2, 60, 0, 0, 0.3}))

ARW_TEST(power_multi, run_power_group(&(const power_group){"power_multi", 20, 0x3003,
                                                           -2, 2, 8, 40, 0, 0, 0.3}))

ARW_TEST(cep_local, run_power_group(&(const power_group){"cep", 40, 0x4004,
                                                         -2, 1, 2, 35, 1, 0, 0.0}))

ARW_TEST(infeasible_power, run_power_group(&(const power_group){"infeasible_power", 25, 0x5005,
                                                                -2, 1, 3, 40, 0, 1, 0.0}))

/* ---- catalog costs ---- */

static double grade_k(const arw_cost_model *c, int axis, size_t gr)
{
    return arw_cost_axis(c, axis)->grades[gr].arw_rad_per_sqrt_s;
}

static int grade_allowed(const arw_cost_model *c, int axis, size_t gr)
{
    const arw_axis_cost *a = arw_cost_axis(c, axis);
    double k = a->grades[gr].arw_rad_per_sqrt_s;
    return k >= a->bounds_rad_per_sqrt_s[0] && k <= a->bounds_rad_per_sqrt_s[1];
}

typedef struct {
    size_t g[3];
    double cost;
    int state; /* 0 unknown, 1 feasible, 2 infeasible, 3 ambiguous */
} combo;

static int cmp_combo(const void *a, const void *b)
{
    const combo *x = a, *y = b;
    if (x->cost != y->cost)
        return (x->cost > y->cost) - (x->cost < y->cost);
    for (int i = 0; i < 3; i++)
        if (x->g[i] != y->g[i])
            return (x->g[i] > y->g[i]) - (x->g[i] < y->g[i]);
    return 0;
}

/* every allowed combination (bounds, ties), by cost */
static size_t combos(const arw_cost_model *c, combo *out)
{
    int grp[3];
    arw_cost_same_for(c, grp);
    size_t n = 0, ng[3];
    for (int i = 0; i < 3; i++)
        ng[i] = arw_cost_axis(c, i)->grade_count;
    for (size_t x = 0; x < ng[0]; x++)
        for (size_t y = 0; y < ng[1]; y++)
            for (size_t z = 0; z < ng[2]; z++) {
                size_t g[3] = {x, y, z};
                int ok = 1;
                for (int i = 0; i < 3; i++) {
                    ok &= grade_allowed(c, i, g[i]);
                    if (grp[i] != i)
                        ok &= grade_k(c, i, g[i]) == grade_k(c, grp[i], g[grp[i]]);
                }
                if (!ok)
                    continue;
                memcpy(out[n].g, g, sizeof g);
                out[n].cost = arw_cost_axis(c, 0)->grades[x].cost + arw_cost_axis(c, 1)->grades[y].cost +
                              arw_cost_axis(c, 2)->grades[z].cost;
                out[n].state = 0;
                n++;
            }
    qsort(out, n, sizeof *out, cmp_combo);
    return n;
}

static void combo_k(const arw_cost_model *c, const size_t g[3], double k[3])
{
    for (int i = 0; i < 3; i++)
        k[i] = grade_k(c, i, g[i]);
}

/* 1 feasible, 2 infeasible, 3 within TOL_AMBIG of a limit */
static int combo_state(problem *pb, combo *cb)
{
    if (cb->state)
        return cb->state;
    double k[3];
    combo_k(pb->cost, cb->g, k);
    double r = ref_eval(pb->ref, k, 0, NULL, NULL);
    if (r > 1.0 + TOL_AMBIG) /* a sample violates a limit */
        return cb->state = 2;
    if (r < 0.99) /* refining raises a window's sampled maximum by far less than 1 % */
        return cb->state = 1;
    r = ref_eval(pb->ref, k, 1, NULL, NULL);
    cb->state = r > 1.0 + TOL_AMBIG ? 2 : r < 1.0 - TOL_AMBIG ? 1 : 3;
    return cb->state;
}

/* the best allowed gyros: per group the smallest ARW every tied axis offers */
static void best_allowed(const arw_cost_model *c, double k[3])
{
    int grp[3];
    arw_cost_same_for(c, grp);
    for (int i = 0; i < 3; i++) {
        if (grp[i] != i) {
            k[i] = k[grp[i]];
            continue;
        }
        double best = INFINITY;
        const arw_axis_cost *a = arw_cost_axis(c, i);
        for (size_t gr = 0; gr < a->grade_count; gr++) {
            if (!grade_allowed(c, i, gr))
                continue;
            double v = a->grades[gr].arw_rad_per_sqrt_s;
            int common = 1;
            for (int j = i + 1; j < 3; j++) {
                if (grp[j] != i)
                    continue;
                int found = 0;
                const arw_axis_cost *b = arw_cost_axis(c, j);
                for (size_t h = 0; h < b->grade_count; h++)
                    found |= b->grades[h].arw_rad_per_sqrt_s == v && grade_allowed(c, j, h);
                common &= found;
            }
            if (common)
                best = fmin(best, v);
        }
        k[i] = best;
    }
}

static void fmt_arw(char *out, size_t n, double v)
{
    snprintf(out, n, "%.4g", v);
}

static void make_catalog_cost(rng *r, problem *pb)
{
    for (int attempt = 0; attempt < 50; attempt++) {
        cost_spec *c = &pb->cs;
        memset(c, 0, sizeof *c);
        c->catalog = 1;
        c->shared_catalog = chance(r, 0.35);
        c->omit_shared = !c->shared_catalog && chance(r, 0.5);
        make_ties(r, c);
        int nlists = c->shared_catalog ? 1 : 3;
        int monotone = chance(r, 0.7);
        for (int i = 0; i < nlists; i++) {
            c->ng[i] = irand(r, 1, 6);
            double a[6], cc[6];
            for (int gr = 0; gr < c->ng[i]; gr++) {
                a[gr] = logu(r, 1e-4, 0.1);
                cc[gr] = round(logu(r, 1.0, 1e6) * 100.0) / 100.0;
            }
            if (monotone) {
                qsort(a, (size_t)c->ng[i], sizeof *a, cmp_d);
                qsort(cc, (size_t)c->ng[i], sizeof *cc, cmp_d);
                for (int gr = 0; gr < c->ng[i]; gr++) { /* better gyros cost more */
                    char t[24];
                    fmt_arw(t, sizeof t, a[gr]);
                    snprintf(c->garw[i][gr], sizeof c->garw[i][gr], "%s", t);
                    c->gcost[i][c->ng[i] - 1 - gr] = cc[gr];
                }
                /* order as given: shuffle */
                for (int gr = c->ng[i] - 1; gr > 0; gr--) {
                    int s = irand(r, 0, gr);
                    char t[24];
                    double tc;
                    memcpy(t, c->garw[i][gr], sizeof t);
                    memcpy(c->garw[i][gr], c->garw[i][s], sizeof t);
                    memcpy(c->garw[i][s], t, sizeof t);
                    tc = c->gcost[i][gr];
                    c->gcost[i][gr] = c->gcost[i][s];
                    c->gcost[i][s] = tc;
                }
            } else {
                for (int gr = 0; gr < c->ng[i]; gr++) {
                    fmt_arw(c->garw[i][gr], sizeof c->garw[i][gr], a[gr]);
                    c->gcost[i][gr] = cc[gr];
                }
            }
        }
        if (c->shared_catalog)
            for (int i = 1; i < 3; i++) {
                c->ng[i] = c->ng[0];
                memcpy(c->garw[i], c->garw[0], sizeof c->garw[0]);
                memcpy(c->gcost[i], c->gcost[0], sizeof c->gcost[0]);
            }
        else if (c->ntie) { /* tied axes share some ARW values (other costs) */
            int a0 = c->tie[0];
            for (int k = 1; k < c->ntie; k++) {
                int b = c->tie[k];
                int share = irand(r, 1, c->ng[a0] < c->ng[b] ? c->ng[a0] : c->ng[b]);
                for (int s = 0; s < share; s++)
                    memcpy(c->garw[b][s], c->garw[a0][irand(r, 0, c->ng[a0] - 1)], sizeof c->garw[b][s]);
            }
        }
        double x = u01(r);
        c->bounds_mode = x < 0.5 ? 0 : x < 0.75 ? 1 : 2;
        for (int i = 0; i < (c->bounds_mode == 1 ? 1 : 3) && c->bounds_mode; i++) {
            int li = c->shared_catalog || c->bounds_mode == 1 ? 0 : i;
            int a = irand(r, 0, c->ng[li] - 1), b = irand(r, 0, c->ng[li] - 1);
            double va = atof(c->garw[li][a]), vb = atof(c->garw[li][b]);
            if (va > vb) {
                double t = va;
                va = vb;
                vb = t;
                int ti = a;
                a = b;
                b = ti;
            }
            if (chance(r, 0.4))
                memcpy(c->bmin[i], c->garw[li][a], sizeof c->garw[li][a]); /* exactly a grade */
            else
                fmt_num(c->bmin[i], sizeof c->bmin[i], chance(r, 0.3) ? 0.0 : va * 0.9);
            if (chance(r, 0.4))
                memcpy(c->bmax[i], c->garw[li][b], sizeof c->garw[li][b]);
            else
                fmt_num(c->bmax[i], sizeof c->bmax[i], vb * (chance(r, 0.5) ? 1.1 : 5.0));
        }
        write_cost(c, 1.0, &pb->cost_json);
        pb->cost = parse_cost(&pb->cost_json, 0);
        if (!pb->cost)
            continue; /* e.g. tied axes without a common grade: draw again */
        double kb[3];
        best_allowed(pb->cost, kb);
        if (isfinite(kb[0]) && isfinite(kb[1]) && isfinite(kb[2]))
            return;
        arw_cost_destroy(pb->cost);
        pb->cost = NULL;
    }
    fail_msg("no valid catalog in 50 draws (case %d)", pb->index);
}

static void catalog_problem(gstats *g, int index, int infeasible, uint64_t base)
{
    double tp0 = wall();
    size_t nt0 = g->nt;
    problem *pb = calloc(1, sizeof *pb);
    assert_non_null(pb);
    pb->group = infeasible ? "infeasible_catalog" : "catalog";
    pb->index = index;
    uint64_t sx = base + (uint64_t)index;
    pb->seed = splitmix64(&sx);
    rng r;
    rng_seed(&r, pb->seed);
    int nm = irand(&r, 1, 2);
    int nreq = chance(&r, 0.7) ? irand(&r, nm, 6) : draw_nreq(&r, nm);
    make_missions(&r, pb, nm, -2, nreq, 35, chance(&r, 0.4));
    make_catalog_cost(&r, pb);
    combo *cb = malloc(216 * sizeof *cb);
    assert_non_null(cb);
    size_t n = combos(pb->cost, cb);
    assert_true(n > 0);
    /* limits: the values at a random allowed combination times factors */
    size_t pick = (size_t)irand(&r, 0, (int)n - 1);
    double kd[3];
    combo_k(pb->cost, cb[pick].g, kd);
    for (int i = 0; i < pb->nm; i++)
        for (int q = 0; q < pb->m[i].nreq; q++)
            pb->m[i].req[q].factor = chance(&r, 0.5) ? unif(&r, 1.0001, 1.2) : logu(&r, 1.0001, 3.0);
    set_limits(pb, kd);
    double kb[3];
    best_allowed(pb->cost, kb);
    if (infeasible)
        make_one_limit_infeasible(&r, pb, kb, 0.95, kd);
    g->problems++;
    count_coverage(g, pb);
    if (verbose >= 2)
        print_problem(pb);
    alloc_out o;
    run_alloc(pb, pb->cost, &o, g);
    if (!check_run(g, pb, &o, NULL)) {
        if (g->printed[P_RUN] <= MAX_PRINTED)
            print_problem(pb);
        goto done;
    }
    /* brute force in order of cost: the cheapest feasible, its equals, the
     * ambiguous ones before it, and the next feasible ones */
    size_t first = SIZE_MAX, nfeas = 0;
    double feas_cost[1 + ARW_ALLOC_MAX_ALTERNATIVES];
    int ambiguous_before_alts = 0;
    for (size_t q = 0; q < n && nfeas < 1 + ARW_ALLOC_MAX_ALTERNATIVES; q++) {
        int s = combo_state(pb, &cb[q]);
        if (s == 3) {
            g->ambiguous++;
            ambiguous_before_alts = 1;
        }
        if (s == 1) {
            if (first == SIZE_MAX)
                first = q;
            feas_cost[nfeas++] = cb[q].cost;
        }
    }
    if (first != SIZE_MAX) /* every combination of the cheapest feasible cost */
        for (size_t q = first + 1; q < n && cb[q].cost == cb[first].cost; q++)
            combo_state(pb, &cb[q]);
    int ref_feasible = first != SIZE_MAX;
    int amb_any = 0;
    for (size_t q = 0; q < n && (first == SIZE_MAX || cb[q].cost <= cb[first].cost); q++)
        amb_any |= cb[q].state == 3;
    if (!amb_any)
        check(g, P_FEASFLAG, pb, o.feasible == ref_feasible, 1.0,
              "allocator feasible %d, brute force %d (%zu combinations)", o.feasible, ref_feasible, n);
    if (infeasible) {
        check(g, P_INFEAS, pb, !o.feasible, 1.0, "feasible %d for an infeasible problem", o.feasible);
        check_cert(g, pb, &o, ARW_ALLOC_INFEASIBLE);
        if (!o.feasible)
            check_best_values(g, pb, &o, kb, "the best allowed grades");
        goto done;
    }
    if (!o.feasible)
        goto done;
    check_cert(g, pb, &o, ARW_ALLOC_EXHAUSTIVE);
    check_point(g, pb, &o);
    if (!check(g, P_CHOICE, pb, o.have_grades, 1.0, "no grades reported"))
        goto done;
    /* the allocator's combination: allowed, and a cheapest feasible one */
    size_t at = SIZE_MAX;
    for (size_t q = 0; q < n; q++)
        if (!memcmp(cb[q].g, o.grade, sizeof o.grade))
            at = q;
    if (!check(g, P_CHOICE, pb, at != SIZE_MAX, 1.0, "grades %zu %zu %zu are not an allowed combination",
               o.grade[0], o.grade[1], o.grade[2]))
        goto done;
    double gc = cb[at].cost;
    check(g, P_CHOICE, pb, arw_rel_diff(o.cost, gc) <= 1e-12, arw_rel_diff(o.cost, gc),
          "cost %.17g, sum of the grades' costs %.17g", o.cost, gc);
    int st = combo_state(pb, &cb[at]);
    if (first == SIZE_MAX) {
        check(g, P_CHOICE, pb, st == 3, 1.0, "chose %zu %zu %zu (state %d) but no combination is feasible",
              o.grade[0], o.grade[1], o.grade[2], st);
    } else {
        int ok = (st == 1 && gc == cb[first].cost) || (st == 3 && gc <= cb[first].cost);
        check(g, P_CHOICE, pb, ok, gc / cb[first].cost - 1.0,
              "chose grades %zu %zu %zu, cost %.17g (%s); brute force: grades %zu %zu %zu, cost %.17g", o.grade[0],
              o.grade[1], o.grade[2], gc, st == 1 ? "feasible" : st == 2 ? "infeasible" : "ambiguous",
              cb[first].g[0], cb[first].g[1], cb[first].g[2], cb[first].cost);
    }
    /* alternatives: the next feasible costs in order */
    if (first != SIZE_MAX && !ambiguous_before_alts) {
        size_t want = nfeas - 1;
        check(g, P_ALTS, pb, o.nalt == want, fabs((double)o.nalt - (double)want),
              "%zu alternatives, brute force %zu", o.nalt, want);
        for (size_t a = 0; a < o.nalt && a < want; a++)
            check(g, P_ALTS, pb, arw_rel_diff(o.altc[a], feas_cost[a + 1]) <= 1e-12,
                  arw_rel_diff(o.altc[a], feas_cost[a + 1]),
                  "alternative %zu: cost %.17g, brute force %.17g", a, o.altc[a], feas_cost[a + 1]);
    }
done:
    if (verbose)
        problem_summary(pb, g, nt0, wall() - tp0);
    free(cb);
    free_out(&o);
    free_problem(pb);
    free(pb);
}

static void run_catalog_group(const char *name, int count, int infeasible, uint64_t seed)
{
    if (!group_selected(name))
        skip();
    gstats g;
    memset(&g, 0, sizeof g);
    g.name = name;
    verbose = env_int("ARW_PROPERTY_VERBOSE", 0);
    int only = env_int("ARW_PROPERTY_CASE", -1);
    int n = group_count(count);
    double t0 = wall();
    for (int i = 0; i < n; i++)
        if (only < 0 || only == i)
            catalog_problem(&g, i, infeasible, seed);
    report(&g, wall() - t0);
    long f = total_fails(&g);
    free(g.times);
    if (f)
        fail_msg("%s: %ld property failures (see above; one case again: ARW_PROPERTY_GROUP=%s "
                 "ARW_PROPERTY_CASE=n ARW_PROPERTY_VERBOSE=2)", name, f, name);
}

static void catalog(void **state)
{
    (void)state;
    run_catalog_group("catalog", 80, 0, 0x6006);
}

static void infeasible_catalog(void **state)
{
    (void)state;
    run_catalog_group("infeasible_catalog", 25, 1, 0x7007);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(power_constant), cmocka_unit_test(power_varying),
        cmocka_unit_test(power_multi),    cmocka_unit_test(cep_local),
        cmocka_unit_test(catalog),        cmocka_unit_test(infeasible_power),
        cmocka_unit_test(infeasible_catalog),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    printf("\nproperty suite summary (median: arw_allocator_create..run per run, informative):\n");
    for (int i = 0; i < n_summary; i++)
        printf("  %s\n", summary[i]);
    return rc;
}
