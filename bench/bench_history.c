/*
 * bench_history.c - a 72-h profile of 1 Hz attitude samples (259,200), sigma
 * and sensitivities at 1-min report times: the one-pass closed evaluation
 * against the exact Van Loan chain at the same resolution.
 * Target: closed <= 50 ms on one core.  The chain was once to be 10x
 * slower; it now sums runs of equal steps in blocks and is about as fast as
 * the closed pass (docs/models.md), so the ratio is printed, not targeted.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "arwalloc/arwalloc.h"
#include "bench_util.h"
#include "model/model_internal.h"


int main(void)
{
    const size_t ns = 72 * 3600, nt = 72 * 60 + 1;
    arw_attitude_sample *s = malloc(ns * sizeof *s);
    double *t = malloc(nt * sizeof *t);
    double (*sc)[ARW_MOMENT_COUNT][3] = malloc(nt * sizeof *sc);
    double (*se)[ARW_MOMENT_COUNT][3] = malloc(nt * sizeof *se);
    if (!s || !t || !sc || !se) {
        fprintf(stderr, "bench_history: out of memory\n");
        return 1;
    }
    for (size_t i = 0; i < ns; i++) { /* a ship: yaw drift, roll and pitch waves */
        double ti = (double)i;
        s[i].time_s = ti;
        s[i].heading_rad = 0.4 * sin(ti / 5000.0) + 1e-5 * ti;
        s[i].pitch_rad = 0.03 * sin(ti / 7.0);
        s[i].roll_rad = 0.1 * sin(ti / 11.0);
    }
    for (size_t i = 0; i < nt; i++)
        t[i] = 60.0 * (double)i;
    arw_history *h = NULL;
    char err[256];
    if (arw_history_from_samples(s, ns, 72 * 3600.0, &h, err, sizeof err) != ARW_OK) {
        fprintf(stderr, "bench_history: %s\n", err);
        return 1;
    }
    arw_model mc, me;
    arw__model_init(&mc, ARW_MODEL_CLOSED, NULL, 40.0 * ARW_DEG_TO_RAD);
    arw__model_init(&me, ARW_MODEL_EXACT, NULL, 40.0 * ARW_DEG_TO_RAD);
    enum { REPS = 7 };
    double tc[REPS], te[3];
    for (int r = 0; r < REPS; r++) {
        double t0 = bench_now_s();
        if (arw_model_sensitivity_history(&mc, h, t, nt, sc) != ARW_OK)
            return 1;
        tc[r] = bench_now_s() - t0;
    }
    for (int r = 0; r < 3; r++) {
        double t0 = bench_now_s();
        if (arw_model_sensitivity_history(&me, h, t, nt, se) != ARW_OK)
            return 1;
        te[r] = bench_now_s() - t0;
    }
    double tc_med = bench_median(tc, REPS), te_med = bench_median(te, 3);
    double worst = 0.0;
    for (size_t i = 1; i < nt; i++)
        for (int o = 0; o < ARW_OUTPUT_COUNT; o++) {
            double a = sc[i][o][0] + sc[i][o][1] + sc[i][o][2], b = se[i][o][0] + se[i][o][1] + se[i][o][2];
            worst = fmax(worst, fabs(sqrt(a) / sqrt(b) - 1.0));
        }
    printf("arwalloc %s history benchmark: %zu attitude samples (1 Hz, 72 h), %zu report times\n",
           arw_version(), ns, nt);
    printf("  closed one-pass %8.1f ms (median of %d)   exact chain %8.1f ms (median of 3)\n",
           1e3 * tc_med, REPS, 1e3 * te_med);
    printf("  exact/closed %.1f   (target: closed <= 50 ms; the exact chain sums equal steps in "
           "blocks, docs/models.md)\n", te_med / tc_med);
    printf("  worst relative sigma difference closed vs exact: %.2g\n", worst);
    arw_history_destroy(h);
    free(s);
    free(t);
    free(sc);
    free(se);
    return 0;
}
