/*
 * bench_validate.c - speed of the Monte Carlo validation (arwalloc/validate.h).
 *
 * Prints the median over 5 repetitions of strapdown steps per second per
 * core (runs x steps / wall time / threads) for:
 *   - the stationary case (held attitude: the ideal IMU is one constant
 *     increment), with 1 and with 2 threads, and the 2-thread speed-up;
 *   - continuous rotation at 6 deg/s (the ideal IMU computed for every step,
 *     shared by the runs), with 1 thread.
 * Target: >= 5 million steps per second per core in the stationary case.
 */
#include <stdio.h>

#include "arwalloc/arwalloc.h"
#include "bench_util.h"

#define REPS 5
#define RUNS 16
#define HOURS 0.5
#define RATE_HZ 20.0

static double steps_per_s(const arw_attitude_history *h, int threads)
{
    double wall[REPS];
    double steps = 0.0;
    for (int rep = 0; rep < REPS; rep++) {
        arw_montecarlo *mc = arw_montecarlo_create();
        const double t[2] = {0.0, HOURS * 3600.0};
        if (!mc || arw_montecarlo_set_times(mc, t, 2) != ARW_OK ||
            arw_montecarlo_set_runs(mc, RUNS, 1) != ARW_OK ||
            arw_montecarlo_set_imu_rate(mc, RATE_HZ) != ARW_OK ||
            arw_montecarlo_set_threads(mc, threads) != ARW_OK ||
            arw_montecarlo_set_attitude_history(mc, h) != ARW_OK) {
            fprintf(stderr, "bench_validate: setup failed\n");
            exit(1);
        }
        double t0 = bench_now_s();
        arw_status st = arw_montecarlo_run(mc);
        wall[rep] = bench_now_s() - t0;
        if (st != ARW_OK) {
            fprintf(stderr, "bench_validate: %s\n", arw_montecarlo_errmsg(mc));
            exit(1);
        }
        steps = (double)arw_montecarlo_step_count(mc) * RUNS;
        arw_montecarlo_destroy(mc);
    }
    return steps / bench_median(wall, REPS);
}

int main(void)
{
    printf("bench_validate: %d runs x %g h at %g Hz, median of %d\n", RUNS, HOURS, RATE_HZ, REPS);
    double s1 = steps_per_s(NULL, 1);
    double s2 = steps_per_s(NULL, 2);
    printf("  stationary, 1 thread:   %6.2f million steps/s per core (target >= 5)\n", s1 / 1e6);
    printf("  stationary, 2 threads:  %6.2f million steps/s per core\n", s2 / 2e6);
    printf("  speed-up with 2 threads: %.2f\n", s2 / s1);
    arw_rotation rot = {0};
    rot.kind = ARW_ROTATION_CONTINUOUS;
    rot.axis_count = 1;
    rot.axes[0] = 2;
    rot.rate_rad_per_s[0] = 6.0 * ARW_DEG_TO_RAD;
    arw_attitude_history *h = NULL;
    if (arw_history_from_rotation(&rot, HOURS * 3600.0, &h, NULL, 0) != ARW_OK)
        return 1;
    double r1 = steps_per_s(h, 1);
    printf("  rotation 6 deg/s, 1 thread: %6.2f million steps/s per core\n", r1 / 1e6);
    arw_history_destroy(h);
    return 0;
}
