/* test_montecarlo.c - the Monte Carlo check itself: the closed model's sigma
 * lies inside the runs' 99 % chi-square band at >= 97 % of the points; a
 * model with doubled ARW does not; the numbers do not depend on the thread
 * count; a stopped run keeps what it did. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "arwalloc/arwalloc.h"
#include "testutil.h"

#define D2R ARW_DEG_TO_RAD
#define KU ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S

/* The acceptance check of the Monte Carlo: 300 runs of 3 h with a fixed seed,
 * and the closed model inside the 99 % band at >= 97 % of the points.  It
 * runs in every build.  The points of one curve are correlated in time, so
 * the fraction varies from seed to seed much more than a binomial count
 * would: over seeds 1 to 24 of this case (3 h, IMU 5 Hz) it was 0.932 to 1,
 * mean 0.986, with 5 of the 24 below 0.97 for 300 runs, and 3 of 24 for 100
 * runs (docs/validation.md).  The rotation and Eq. 17 cases run smaller in the
 * sanitizer build, where only a sanity bound applies to them. */
#define RUNS 300
#define HOURS 3.0
#ifdef ARW_TEST_REDUCED
#define SMALL_RUNS 40
#define SMALL_HOURS (2.0 / 3.0)
#define SMALL_INSIDE 0.85
#else
#define SMALL_RUNS 200
#define SMALL_HOURS 2.0
#define SMALL_INSIDE REQUIRED_INSIDE
#endif
#define SEED 20130501u
#define REQUIRED_INSIDE 0.97

typedef struct mc_case {
    size_t n;
    double *times_s;
    arw_montecarlo_estimate *pts;
} mc_case;

static void case_free(mc_case *c)
{
    free(c->times_s);
    free(c->pts);
    memset(c, 0, sizeof *c);
}

/* Report times every 10 min up to hours. */
static double *grid(double hours, size_t *n)
{
    *n = (size_t)(hours * 6.0 + 0.5) + 1;
    double *t = malloc(*n * sizeof *t);
    assert_non_null(t);
    for (size_t k = 0; k < *n; k++)
        t[k] = 600.0 * (double)k;
    return t;
}

static void run_mc(arw_montecarlo *mc, double hours, mc_case *out)
{
    out->times_s = grid(hours, &out->n);
    assert_int_equal(arw_montecarlo_set_times(mc, out->times_s, out->n), ARW_OK);
    arw_status st = arw_montecarlo_run(mc);
    if (st != ARW_OK)
        print_error("%s\n", arw_montecarlo_errmsg(mc));
    assert_int_equal(st, ARW_OK);
    assert_int_equal(arw_montecarlo_time_count(mc), out->n);
    out->pts = calloc(out->n, sizeof *out->pts);
    assert_non_null(out->pts);
    for (size_t k = 0; k < out->n; k++)
        assert_int_equal(arw_montecarlo_point(mc, k, &out->pts[k]), ARW_OK);
}

/* The model's sigma at the Monte Carlo's step times, for ARW scaled by
 * `scale`: body gyros k (or navigation axes when nav). */
static double inside_fraction(const mc_case *c, double lat, const arw_history *h,
                              int nav, const double k[3], double scale, arw_model_kind kind)
{
    double *t = malloc(c->n * sizeof *t);
    double(*model)[ARW_QUANTITY_COUNT] = malloc(c->n * sizeof *model);
    assert_non_null(t);
    assert_non_null(model);
    for (size_t i = 0; i < c->n; i++)
        t[i] = c->pts[i].time_s;
    arw_predictor *p = arw_predictor_create();
    assert_non_null(p);
    assert_int_equal(arw_predictor_set_latitude(p, lat), ARW_OK);
    assert_int_equal(arw_predictor_set_model(p, kind), ARW_OK);
    if (nav)
        assert_int_equal(arw_predictor_set_navigation_axes(p), ARW_OK);
    else if (h)
        assert_int_equal(arw_predictor_set_attitude_history(p, h), ARW_OK);
    assert_int_equal(arw_predictor_set_times(p, t, c->n), ARW_OK);
    assert_int_equal(arw_predictor_run(p), ARW_OK);
    const double ks[3] = {k[0] * scale, k[1] * scale, k[2] * scale};
    for (size_t i = 0; i < c->n; i++) {
        arw_errors e;
        assert_int_equal(arw_predictor_errors(p, i, ks, &e), ARW_OK);
        for (int m = 0; m < ARW_OUTPUT_COUNT; m++)
            model[i][arw_output_quantity((arw_output)m)] = arw_errors_sigma(&e, (arw_output)m);
        model[i][ARW_Q_POSITION_HORIZONTAL] = e.position_horizontal_m;
        model[i][ARW_Q_VELOCITY_HORIZONTAL] = e.velocity_horizontal_mps;
    }
    double f = arw_montecarlo_inside_fraction(c->pts, (const double(*)[ARW_QUANTITY_COUNT])model, c->n);
    arw_predictor_destroy(p);
    free(model);
    free(t);
    return f;
}

/* ---- body gyros, constant tilted attitude with heading 30 deg, unequal
 * gyros: the cross terms of Eq. 16 matter ---- */

static const double body_k[3] = {0.002 * KU, 0.003 * KU, 0.0045 * KU};
static const double body_lat = 39.9121 * D2R;

static void body_case(mc_case *c, arw_history **h_out)
{
    arw_history *h = NULL;
    assert_int_equal(arw_history_constant(30 * D2R, 5 * D2R, -4 * D2R, HOURS * 3600, &h), ARW_OK);
    arw_montecarlo *mc = arw_montecarlo_create();
    assert_non_null(mc);
    assert_int_equal(arw_montecarlo_set_latitude(mc, body_lat), ARW_OK);
    assert_int_equal(arw_montecarlo_set_attitude_history(mc, h), ARW_OK);
    assert_int_equal(arw_montecarlo_set_gyros(mc, body_k), ARW_OK);
    assert_int_equal(arw_montecarlo_set_runs(mc, RUNS, SEED), ARW_OK);
    run_mc(mc, HOURS, c);
    arw_montecarlo_destroy(mc);
    *h_out = h;
}

static void closed_model_lies_inside_the_99_percent_band(void **state)
{
    (void)state;
    mc_case c;
    arw_history *h;
    body_case(&c, &h);
    double f = inside_fraction(&c, body_lat, h, 0, body_k, 1.0, ARW_MODEL_CLOSED);
    double fe = inside_fraction(&c, body_lat, h, 0, body_k, 1.0, ARW_MODEL_EXACT);
    double f2 = inside_fraction(&c, body_lat, h, 0, body_k, 2.0, ARW_MODEL_CLOSED);
    double fh = inside_fraction(&c, body_lat, h, 0, body_k, 1.15, ARW_MODEL_CLOSED);
    print_message("%d runs, %g h: inside the 99 %% band: closed %.4f, exact %.4f; "
                  "ARW x1.15 %.4f, ARW x2 %.4f\n",
                  RUNS, HOURS, f, fe, fh, f2);
    assert_true(f >= REQUIRED_INSIDE);
    assert_true(fe >= REQUIRED_INSIDE);
    /* the same check fails for a wrong model */
    assert_true(f2 < REQUIRED_INSIDE);
    assert_true(f2 < 0.05);
    /* the band: at 99 % with N runs, about sigma (1 -+ 2.58 / sqrt(2N)) */
    const arw_montecarlo_estimate *p = &c.pts[c.n - 1];
    double lo = sqrt(RUNS / arw_stat_chi2_quantile(0.995, RUNS));
    double hi = sqrt(RUNS / arw_stat_chi2_quantile(0.005, RUNS));
    assert_close(p->lower[ARW_OUT_HEADING], p->sigma[ARW_OUT_HEADING] * lo, 1e-14, 0.0, "lower");
    assert_close(p->upper[ARW_OUT_HEADING], p->sigma[ARW_OUT_HEADING] * hi, 1e-14, 0.0, "upper");
    assert_close(lo, 1.0 - 2.5758 / sqrt(2.0 * RUNS), 0.02, 0.0, "band width, lower");
    assert_true(p->dof[ARW_Q_POSITION_HORIZONTAL] > 1.0 * RUNS &&
                p->dof[ARW_Q_POSITION_HORIZONTAL] <= 2.0 * RUNS);
    /* time 0: perfect alignment, no error, not counted */
    assert_close(c.pts[0].sigma[ARW_OUT_POSITION_EAST], 0.0, 0.0, 1e-9, "sigma at t = 0");
    arw_history_destroy(h);
    case_free(&c);
}

/* The runs of mc over SMALL_HOURS (what names them in the message): the
 * closed model (inside_fraction's lat, h, nav, k) lies inside the band, and
 * with the ARW doubled it does not. */
static void expect_inside_the_band(arw_montecarlo *mc, const char *what, double lat,
                                   const arw_history *h, int nav, const double k[3])
{
    mc_case c;
    run_mc(mc, SMALL_HOURS, &c);
    double f = inside_fraction(&c, lat, h, nav, k, 1.0, ARW_MODEL_CLOSED);
    double f2 = inside_fraction(&c, lat, h, nav, k, 2.0, ARW_MODEL_CLOSED);
    print_message("%s: inside the band: closed %.4f, ARW x2 %.4f\n", what, f, f2);
    assert_true(f >= SMALL_INSIDE);
    assert_true(f2 < REQUIRED_INSIDE);
    case_free(&c);
}

/* ---- continuous rotation modulation (the bundled single-axis profile) ---- */

static void rotation_profile_lies_inside_the_band(void **state)
{
    (void)state;
    arw_mission *m = NULL;
    char err[512];
    assert_int_equal(arw_mission_load(ARW_PROFILE_DIR "/rotation_single_axis.json", &m, err,
                                      sizeof err),
                     ARW_OK);
    double k[3];
    assert_true(arw_mission_gyros(m, k));
    const arw_history *h = arw_mission_history(m);
    double lat = arw_mission_latitude_rad(m);
    arw_montecarlo *mc = arw_montecarlo_create();
    assert_non_null(mc);
    assert_int_equal(arw_montecarlo_set_latitude(mc, lat), ARW_OK);
    assert_int_equal(arw_montecarlo_set_attitude_history(mc, h), ARW_OK);
    assert_int_equal(arw_montecarlo_set_gyros(mc, k), ARW_OK);
    assert_int_equal(arw_montecarlo_set_runs(mc, SMALL_RUNS, SEED + 1), ARW_OK);
    expect_inside_the_band(mc, "rotation", lat, h, 0, k);
    arw_montecarlo_destroy(mc);
    arw_mission_destroy(m);
}

/* ---- the paper's Eq. 17: noise in navigation directions ---- */

static void navigation_noise_matches_navigation_axis_model(void **state)
{
    (void)state;
    /* east and up sources only, on a turning vehicle: attitude plays no part */
    const double k[3] = {0.003 * KU, 0.0, 0.002 * KU};
    arw_rotation rot = {.kind = ARW_ROTATION_CONTINUOUS, .axis_count = 1, .axes = {2},
                        .rate_rad_per_s = {3 * D2R}, .base_pitch_rad = 15 * D2R};
    arw_history *h = NULL;
    assert_int_equal(arw_history_from_rotation(&rot, HOURS * 3600, &h, NULL, 0), ARW_OK);
    arw_montecarlo *mc = arw_montecarlo_create();
    assert_non_null(mc);
    assert_int_equal(arw_montecarlo_set_attitude_history(mc, h), ARW_OK);
    assert_int_equal(arw_montecarlo_set_navigation_noise(mc, k), ARW_OK);
    assert_int_equal(arw_montecarlo_set_runs(mc, SMALL_RUNS, SEED + 2), ARW_OK);
    expect_inside_the_band(mc, "Eq. 17 noise", ARW_PAPER_LATITUDE_DEG * D2R, NULL, 1, k);
    arw_montecarlo_destroy(mc);
    arw_history_destroy(h);
}

/* ---- reproducibility ---- */

static void one_small_run(int threads, uint64_t seed, mc_case *c, double **samples)
{
    arw_montecarlo *mc = arw_montecarlo_create();
    assert_non_null(mc);
    assert_int_equal(arw_montecarlo_set_runs(mc, 9, seed), ARW_OK);
    assert_int_equal(arw_montecarlo_set_threads(mc, threads), ARW_OK);
    run_mc(mc, 0.5, c);
    *samples = malloc(9 * c->n * ARW_OUTPUT_COUNT * sizeof **samples);
    assert_non_null(*samples);
    for (size_t r = 0; r < 9; r++)
        for (size_t k = 0; k < c->n; k++)
            assert_int_equal(arw_montecarlo_sample(mc, r, k, *samples + (r * c->n + k) * ARW_OUTPUT_COUNT),
                             ARW_OK);
    arw_montecarlo_destroy(mc);
}

static void same_seed_gives_the_same_numbers_for_any_thread_count(void **state)
{
    (void)state;
    mc_case a, b, c, d;
    double *sa, *sb, *sc, *sd;
    one_small_run(1, 99, &a, &sa);
    one_small_run(2, 99, &b, &sb);
    one_small_run(3, 99, &c, &sc);
    one_small_run(2, 100, &d, &sd);
    size_t bytes = 9 * a.n * ARW_OUTPUT_COUNT * sizeof *sa;
    assert_memory_equal(sa, sb, bytes);
    assert_memory_equal(sa, sc, bytes);
    assert_memory_equal(a.pts, b.pts, a.n * sizeof *a.pts);
    assert_memory_equal(a.pts, c.pts, a.n * sizeof *a.pts);
    /* another seed: other numbers */
    assert_true(memcmp(sa, sd, bytes) != 0);
    assert_true(sa[ARW_OUTPUT_COUNT * 3] != 0.0);
    free(sa);
    free(sb);
    free(sc);
    free(sd);
    case_free(&a);
    case_free(&b);
    case_free(&c);
    case_free(&d);
}

/* ---- stopping ---- */

typedef struct stopper {
    int calls;
    int stop_after;
    double last_fraction;
} stopper;

static int stop_cb(void *user, double fraction)
{
    stopper *s = user;
    s->calls++;
    assert_true(fraction > s->last_fraction && fraction <= 1.0);
    s->last_fraction = fraction;
    return s->calls >= s->stop_after;
}

static void a_stopped_run_keeps_the_times_it_reached(void **state)
{
    (void)state;
    size_t n;
    double *t = grid(1.0, &n); /* 7 times, 72000 steps at 20 Hz: more than one block */
    arw_montecarlo *mc = arw_montecarlo_create();
    assert_non_null(mc);
    assert_int_equal(arw_montecarlo_set_runs(mc, 4, 5), ARW_OK);
    assert_int_equal(arw_montecarlo_set_times(mc, t, n), ARW_OK);
    stopper s = {0, 1000, 0.0};
    assert_int_equal(arw_montecarlo_set_progress(mc, stop_cb, &s), ARW_OK);
    assert_int_equal(arw_montecarlo_run(mc), ARW_OK);
    assert_false(arw_montecarlo_cancelled(mc));
    assert_close(s.last_fraction, 1.0, 0.0, 0.0, "last progress");
    assert_int_equal(arw_montecarlo_time_count(mc), n);
    arw_montecarlo_estimate full[7];
    for (size_t k = 0; k < n; k++)
        assert_int_equal(arw_montecarlo_point(mc, k, &full[k]), ARW_OK);

    /* stop at the first call: the times up to the steps done are kept */
    stopper s2 = {0, 1, 0.0};
    assert_int_equal(arw_montecarlo_set_progress(mc, stop_cb, &s2), ARW_OK);
    assert_int_equal(arw_montecarlo_run(mc), ARW_OK);
    assert_true(arw_montecarlo_cancelled(mc));
    assert_int_equal(s2.calls, 1);
    assert_true(s2.last_fraction < 1.0);
    double reached_s = s2.last_fraction * 3600.0; /* the last report time is 1 h */
    size_t kept = 0;
    while (kept < n && t[kept] <= reached_s + 1e-6)
        kept++;
    assert_true(kept >= 1 && kept < n);
    assert_int_equal(arw_montecarlo_time_count(mc), kept);
    for (size_t k = 0; k < kept; k++) {
        arw_montecarlo_estimate q;
        assert_int_equal(arw_montecarlo_point(mc, k, &q), ARW_OK);
        assert_memory_equal(&q, &full[k], sizeof q);
    }
    arw_montecarlo_estimate p;
    assert_int_equal(arw_montecarlo_point(mc, kept, &p), ARW_ERR_OUT_OF_RANGE);
    arw_montecarlo_destroy(mc);
    free(t);
}

/* ---- bad input ---- */

static void setters_reject_bad_values(void **state)
{
    (void)state;
    arw_montecarlo *mc = arw_montecarlo_create();
    assert_non_null(mc);
    arw_montecarlo_estimate p;
    assert_int_equal(arw_montecarlo_point(mc, 0, &p), ARW_ERR_STATE);
    assert_int_equal(arw_montecarlo_run(mc), ARW_ERR_STATE);
    assert_string_equal(arw_montecarlo_errmsg(mc), "no report times set");
    assert_int_equal(arw_montecarlo_set_runs(mc, 0, 1), ARW_ERR_OUT_OF_RANGE);
    assert_string_equal(arw_montecarlo_errmsg(mc), "0 runs (allowed: 1 to 1000000)");
    assert_int_equal(arw_montecarlo_set_imu_rate(mc, 0.5), ARW_ERR_OUT_OF_RANGE);
    assert_int_equal(arw_montecarlo_set_imu_rate(mc, NAN), ARW_ERR_NOT_FINITE);
    assert_int_equal(arw_montecarlo_set_latitude(mc, 90 * D2R), ARW_ERR_LATITUDE);
    assert_int_equal(arw_montecarlo_set_confidence(mc, 1.0), ARW_ERR_OUT_OF_RANGE);
    assert_int_equal(arw_montecarlo_set_threads(mc, -1), ARW_ERR_OUT_OF_RANGE);
    const double neg[3] = {0.001, -1e-9, 0};
    assert_int_equal(arw_montecarlo_set_gyros(mc, neg), ARW_ERR_OUT_OF_RANGE);
    const double t_bad[2] = {100.0, 50.0};
    assert_int_equal(arw_montecarlo_set_times(mc, t_bad, 2), ARW_ERR_OUT_OF_RANGE);
    assert_int_equal(arw_montecarlo_set_times(mc, t_bad, 0), ARW_ERR_INVALID_ARGUMENT);
    /* a time beyond the history */
    arw_history *h = NULL;
    assert_int_equal(arw_history_constant(0, 0, 0, 60.0, &h), ARW_OK);
    assert_int_equal(arw_montecarlo_set_attitude_history(mc, h), ARW_OK);
    const double t_far[1] = {61.0};
    assert_int_equal(arw_montecarlo_set_times(mc, t_far, 1), ARW_OK);
    assert_int_equal(arw_montecarlo_run(mc), ARW_ERR_OUT_OF_RANGE);
    arw_history_destroy(h);
    arw_montecarlo_destroy(mc);
    arw_montecarlo_destroy(NULL);
    assert_true(isnan(arw_montecarlo_inside_fraction(NULL, NULL, 0)));
}


/* ---- out of memory ---- */

#ifdef ARW_TEST_WRAP_MALLOC
#include "oom_wrap.h"

/* Fails allocation k = 0, 1, ... of create, set and run (with an attitude
 * history, so that its copy is made too) until the whole sequence succeeds:
 * each failure is ARW_ERR_NO_MEMORY (or NULL from create), and nothing leaks. */
static void out_of_memory_is_reported_without_leaks(void **state)
{
    (void)state;
    arw_history *h = NULL;
    assert_int_equal(arw_history_constant(0.3, 0.0, 0.0, 600.0, &h), ARW_OK);
    const double t[3] = {0.0, 300.0, 600.0};
    long k;
    for (k = 0; k < 1000; k++) {
        long before = live;
        countdown = k;
        arw_status st = ARW_ERR_NO_MEMORY;
        arw_montecarlo *mc = arw_montecarlo_create();
        if (mc) {
            st = arw_montecarlo_set_attitude_history(mc, h);
            if (st == ARW_OK)
                st = arw_montecarlo_set_runs(mc, 3, 1);
            if (st == ARW_OK)
                st = arw_montecarlo_set_threads(mc, 1);
            if (st == ARW_OK)
                st = arw_montecarlo_set_times(mc, t, 3);
            if (st == ARW_OK)
                st = arw_montecarlo_run(mc);
        }
        countdown = -1;
        if (st == ARW_OK) {
            assert_int_equal(arw_montecarlo_time_count(mc), 3);
            arw_montecarlo_destroy(mc);
            assert_int_equal(live, before);
            break;
        }
        if (st != ARW_ERR_NO_MEMORY) {
            print_error("allocation %ld fails: status %d: %s\n", k, (int)st,
                        arw_montecarlo_errmsg(mc));
            fail();
        }
        if (mc)
            assert_int_equal(arw_montecarlo_time_count(mc), 0);
        arw_montecarlo_destroy(mc);
        if (live != before) {
            print_error("allocation %ld fails: %ld blocks leaked\n", k, live - before);
            fail();
        }
    }
    assert_true(k > 5);
    arw_history_destroy(h);
}
#endif

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(closed_model_lies_inside_the_99_percent_band),
        cmocka_unit_test(rotation_profile_lies_inside_the_band),
        cmocka_unit_test(navigation_noise_matches_navigation_axis_model),
        cmocka_unit_test(same_seed_gives_the_same_numbers_for_any_thread_count),
        cmocka_unit_test(a_stopped_run_keeps_the_times_it_reached),
        cmocka_unit_test(setters_reject_bad_values),
#ifdef ARW_TEST_WRAP_MALLOC
        cmocka_unit_test(out_of_memory_is_reported_without_leaks),
#endif
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
