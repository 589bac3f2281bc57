/*
 * bench_model.c - timing of the closed and exact models (medians of repeated
 * runs; the machine is shared, so read ratios, not single numbers).
 *
 *   1. all 7 outputs x 3 body axes (+ the 2 east-north covariances) at one
 *      time, closed vs exact;
 *   2. the same over a 72-h grid at 1-min spacing (4321 times).
 * Target: (1) closed <= 2 us; closed faster than exact in both.
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "arwalloc/arwalloc.h"
#include "bench_util.h"
#include "model/model_internal.h"


#define SAMPLES 15
static double sink;

/* median over SAMPLES of the time per call of `reps` calls */
static double time_sensitivity(const arw_model *m, double c[3][3], const double *t, size_t n,
                               double (*s)[ARW_MOMENT_COUNT][3], int reps)
{
    double med[SAMPLES];
    for (int k = 0; k < SAMPLES; k++) {
        double t0 = bench_now_s();
        for (int r = 0; r < reps; r++) {
            if (arw_model_sensitivity(m, c, t, n, s) != ARW_OK) {
                fprintf(stderr, "bench_model: model evaluation failed\n");
                exit(1);
            }
            sink += s[0][0][0];
        }
        med[k] = (bench_now_s() - t0) / reps;
    }
    return bench_median(med, SAMPLES);
}

int main(void)
{
    arw_model mc, me;
    double c[3][3];
    arw_attitude_dcm(30 * ARW_DEG_TO_RAD, 10 * ARW_DEG_TO_RAD, -5 * ARW_DEG_TO_RAD, c);
    double lat = 39.9121 * ARW_DEG_TO_RAD;
    double t0 = bench_now_s();
    for (int r = 0; r < 1000; r++)
        arw__model_init(&mc, ARW_MODEL_CLOSED, NULL, lat);
    double init_s = (bench_now_s() - t0) / 1000;
    arw__model_init(&me, ARW_MODEL_EXACT, NULL, lat);

    double t1 = 10.0 * ARW_HOUR_S, s1[1][ARW_MOMENT_COUNT][3];
    double c1 = time_sensitivity(&mc, c, &t1, 1, s1, 20000);
    double e1 = time_sensitivity(&me, c, &t1, 1, s1, 200);

    size_t n = 72 * 60 + 1;
    double *grid = malloc(n * sizeof *grid);
    double (*sg)[ARW_MOMENT_COUNT][3] = malloc(n * sizeof *sg);
    if (!grid || !sg) {
        fprintf(stderr, "bench_model: out of memory\n");
        return 1;
    }
    for (size_t i = 0; i < n; i++)
        grid[i] = 60.0 * (double)i;
    double cg = time_sensitivity(&mc, c, grid, n, sg, 3);
    double eg = time_sensitivity(&me, c, grid, n, sg, 3);

    printf("arwalloc %s model benchmark (median of %d samples)\n", arw_version(), SAMPLES);
    printf("closed model init (coefficients, once per latitude): %10.3f us\n", 1e6 * init_s);
    printf("one time, 7 outputs x 3 axes + 2 covariances:\n");
    printf("  closed %10.3f us   exact %10.3f us   exact/closed %8.1f   (target closed <= 2 us)\n",
           1e6 * c1, 1e6 * e1, e1 / c1);
    printf("72-h grid at 1 min (%zu times):\n", n);
    printf("  closed %10.3f ms   exact %10.3f ms   exact/closed %8.1f   (%.3f us per time closed)\n",
           1e3 * cg, 1e3 * eg, eg / cg, 1e6 * cg / (double)n);
    free(grid);
    free(sg);
    return sink == 12345.0;
}
