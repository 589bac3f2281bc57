/*
 * bench_validate.c - speed of the Monte Carlo validation (arwalloc/validate.h).
 *
 * Medians over 5 repetitions of 16 runs x 0.5 h at 20 Hz:
 *   - strapdown steps per second per core, as runs x steps / CPU time of the
 *     process (which other programs on the machine do not inflate), for the
 *     stationary case (held attitude: one constant ideal increment) with 1
 *     and with 2 threads, and for continuous rotation at 6 deg/s (the ideal
 *     IMU computed for every step and shared by the runs) with 1 thread;
 *   - the speed-up with 2 threads, as the ratio of wall times (it needs two
 *     idle cores to reach 2).
 * Target: >= 5 million steps per second per core in the stationary case.
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>

#include "arwalloc/arwalloc.h"
#include "bench_util.h"

#define REPS 5
#define RUNS 16
#define HOURS 0.5
#define RATE_HZ 20.0

static double cpu_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct speed {
    double per_core; /* steps per CPU second */
    double wall_s;   /* median wall time */
} speed;

static speed measure(const arw_history *h, int threads)
{
    double wall[REPS], cpu[REPS];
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
        double w0 = bench_now_s(), c0 = cpu_now_s();
        arw_status st = arw_montecarlo_run(mc);
        cpu[rep] = cpu_now_s() - c0;
        wall[rep] = bench_now_s() - w0;
        if (st != ARW_OK) {
            fprintf(stderr, "bench_validate: %s\n", arw_montecarlo_errmsg(mc));
            exit(1);
        }
        steps = (double)arw_montecarlo_step_count(mc) * RUNS;
        arw_montecarlo_destroy(mc);
    }
    speed s = {steps / bench_median(cpu, REPS), bench_median(wall, REPS)};
    return s;
}

int main(void)
{
    printf("bench_validate: %d runs x %g h at %g Hz, median of %d\n", RUNS, HOURS, RATE_HZ, REPS);
    speed s1 = measure(NULL, 1);
    speed s2 = measure(NULL, 2);
    printf("  stationary, 1 thread:   %6.2f million steps/s per core (target >= 5)\n",
           s1.per_core / 1e6);
    printf("  stationary, 2 threads:  %6.2f million steps/s per core\n", s2.per_core / 1e6);
    printf("  speed-up with 2 threads (wall time): %.2f\n", s1.wall_s / s2.wall_s);
    arw_rotation rot = {0};
    rot.kind = ARW_ROTATION_CONTINUOUS;
    rot.axis_count = 1;
    rot.axes[0] = 2;
    rot.rate_rad_per_s[0] = 6.0 * ARW_DEG_TO_RAD;
    arw_history *h = NULL;
    if (arw_history_from_rotation(&rot, HOURS * 3600.0, &h, NULL, 0) != ARW_OK)
        return 1;
    speed r1 = measure(h, 1);
    printf("  rotation 6 deg/s, 1 thread: %6.2f million steps/s per core\n", r1.per_core / 1e6);
    arw_history_destroy(h);
    return 0;
}
