/*
 * eval/mission_eval.h - one mission evaluated for its requirements: the
 * sensitivities S_mi(t) (variance of moment m per unit K_i^2) by the closed
 * or the exact model, at any times, by the fastest way the attitude allows
 * (not installed).  The allocator and the report each hold one per mission.
 *
 * A mission evaluator copies the history and the requirement set it is
 * given.  Its caches (built by prepare, dropped by drop_caches) point into
 * it: move the struct only after drop_caches.
 */
#ifndef ARW_EVAL_MISSION_EVAL_H
#define ARW_EVAL_MISSION_EVAL_H

#include <stddef.h>

#include "arwalloc/model.h"
#include "arwalloc/requirements.h"
#include "model/model_internal.h"
#include "mission/history_internal.h"

typedef struct arw__mission_eval {
    arw_model closed, exact;
    arw_history *h;
    int constant; /* the history holds one attitude, c_bn */
    double c_bn[3][3];
    arw_requirements *reqs;
    /* a history of at most 64 held attitudes (else n_held = 0): the closed
     * sensitivities by superposition of constant-attitude ones */
    size_t n_held;
    arw__piece *held;
    /* caches: the closed pass with checkpoints (a varying attitude that is
     * not a few held ones), and each window's sensitivities at its grid
     * times (arw__window_grid; NULL for listed times and constant attitude) */
    arw__history_eval *ev;
    double (**grid)[ARW_MOMENT_COUNT][3];
} arw__mission_eval;

/* A CLOSED and an EXACT model at the latitude, the history and the
 * requirements (every time within the history's duration).  index names
 * the mission in a message ("mission 2: ...").  On error nothing is held. */
arw_status arw__mission_eval_init(arw__mission_eval *ms, size_t index, const arw_earth *earth,
                                  double latitude_rad, const arw_history *h,
                                  const arw_requirements *reqs, char *err, size_t err_size);
void arw__mission_eval_release(arw__mission_eval *ms);
/* Appends one, as init (its index *n), to the array list of *n (which may
 * move: the caches of those already there are dropped first). */
arw_status arw__mission_evals_add(arw__mission_eval **list, size_t *n, const arw_earth *earth,
                                  double latitude_rad, const arw_history *h,
                                  const arw_requirements *reqs, char *err, size_t err_size);

/* Builds the caches: the checkpointed pass where it serves, and with
 * window_grids the windows' grid sensitivities too. */
arw_status arw__mission_eval_prepare(arw__mission_eval *ms, int window_grids);
void arw__mission_eval_drop_caches(arw__mission_eval *ms);

/* s[k] = the sensitivities at t[k] (0 <= t <= duration) by the closed
 * (exact 0) or the exact model (exact 1). */
arw_status arw__mission_eval_sensitivity(const arw__mission_eval *ms, int exact, const double *t,
                                         size_t n, double (*s)[ARW_MOMENT_COUNT][3]);

/* The same as an arw_sensitivity_fn, with ctx an arw__mission_eval_ctx. */
typedef struct arw__mission_eval_ctx {
    const arw__mission_eval *ms;
    int exact;
} arw__mission_eval_ctx;
arw_status arw__mission_eval_fn(void *ctx, const double *t, size_t n,
                                double (*s)[ARW_MOMENT_COUNT][3]);

#endif
