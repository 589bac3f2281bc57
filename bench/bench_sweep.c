/*
 * bench_sweep.c - a 20 x 20 latitude x duration sweep of the default mission
 * (mission_profiles/default.json), each of the 400 cases allocated: median
 * of 3 runs on 1 thread and on 2 threads, and their ratio.  Target: <= 5 s
 * on 2 threads.  Then the same grid predicted with given gyros (sweep --arw)
 * on 1 thread: target no slower per case than the allocation (ratio <= 1).
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>

#include "arwalloc/arwalloc.h"
#include "bench_util.h"

#ifndef ARW_PROFILE_DIR
#error "ARW_PROFILE_DIR must name mission_profiles/"
#endif

#define N 20
#define REPS 3

static double time_sweep(const arw_mission *m, const arw_requirements *rs,
                         const arw_cost_model *c, int threads, const double *gyros, size_t *ok)
{
    double lat[N], dur[N], t[REPS];
    for (int i = 0; i < N; i++) {
        lat[i] = (-85.0 + 170.0 * i / (N - 1)) * ARW_DEG_TO_RAD; /* -85 to 85 deg */
        dur[i] = (1.0 + 1.5 * i) * ARW_HOUR_S;                   /* 1 to 29.5 h */
    }
    for (int r = 0; r < REPS; r++) {
        arw_sweep *sw = arw_sweep_create();
        arw_earth e = arw_mission_earth(m);
        double t0 = bench_now_s();
        if (!sw || arw_sweep_add_base(sw, &e, arw_mission_latitude_rad(m), arw_mission_history(m), rs) ||
            arw_sweep_set_values(sw, ARW_SWEEP_LATITUDE, lat, N) ||
            arw_sweep_set_values(sw, ARW_SWEEP_DURATION, dur, N) ||
            (gyros ? arw_sweep_set_gyros(sw, gyros) : arw_sweep_set_cost(sw, c)) ||
            arw_sweep_set_threads(sw, threads) || arw_sweep_run(sw)) {
            fprintf(stderr, "bench_sweep: the sweep failed\n");
            arw_sweep_destroy(sw);
            return -1.0;
        }
        t[r] = bench_now_s() - t0;
        *ok = 0;
        for (size_t k = 0; k < arw_sweep_case_count(sw); k++) {
            arw_sweep_case cs;
            arw_sweep_get_case(sw, k, &cs);
            *ok += cs.outcome != ARW_SWEEP_ERROR;
        }
        arw_sweep_destroy(sw);
    }
    return bench_median(t, REPS);
}

int main(void)
{
    char err[512];
    /* the default mission with its requirements and cost, as 'arwalloc sweep' reads it */
    const char *profile[1] = {ARW_PROFILE_DIR "/default.json"};
    const arw_inputs_spec spec = {.profiles = profile, .n_profiles = 1};
    arw_inputs *in = NULL;
    if (arw_inputs_load(&spec, &in, err, sizeof err)) {
        fprintf(stderr, "bench_sweep: %s\n", err);
        return 1;
    }
    const arw_mission *m = arw_inputs_mission(in, 0);
    const arw_requirements *rs = arw_inputs_requirements(in, 0);
    const arw_cost_model *cost = arw_inputs_cost(in);
    size_t ok1 = 0, ok2 = 0;
    double t1 = time_sweep(m, rs, cost, 1, NULL, &ok1);
    double t2 = time_sweep(m, rs, cost, 2, NULL, &ok2);
    const double gyros[3] = {0.003 * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S,
                             0.003 * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S,
                             0.003 * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S};
    size_t okp = 0;
    double tp = time_sweep(m, rs, cost, 1, gyros, &okp);
    int status = t1 < 0 || t2 < 0 || tp < 0;
    if (!status) {
        printf("sweep %dx%d latitude x duration, default mission, allocation (%zu of %d cases ran):\n",
               N, N, ok2, N * N);
        printf("  1 thread:  median %.3f s (%.2f ms per case)\n", t1, 1e3 * t1 / (N * N));
        printf("  2 threads: median %.3f s (%.2f ms per case)   target <= 5 s\n", t2,
               1e3 * t2 / (N * N));
        printf("  1-thread / 2-thread time ratio: %.2f\n", t1 / t2);
        printf("the same grid predicted with 0.003 deg/sqrt(h) gyros (sweep --arw), 1 thread:\n");
        printf("  median %.4f s (%.3f ms per case); per case against allocation: %.3f (target <= 1)\n",
               tp, 1e3 * tp / (N * N), tp / t1);
    }
    arw_inputs_destroy(in);
    return status;
}
