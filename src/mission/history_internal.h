/* history_internal.h - what the evaluators need from an attitude history. */
#ifndef ARW_HISTORY_INTERNAL_H
#define ARW_HISTORY_INTERNAL_H

#include "arwalloc/mission.h"

/* A stretch of time over which the attitude is either constant (held) or
 * changes continuously (a rotation or a slew). */
typedef struct arw__piece {
    double t0, t1; /* s */
    int held;      /* 1: c_bn constant on [t0, t1) */
    double c_bn[3][3];
    double max_rate_rad_per_s; /* continuous pieces: the fastest axis rate */
} arw__piece;

/* The piece that contains time t (0 <= t < duration; t >= duration gives the
 * last piece).  *hint speeds up sequential calls; start it at 0. */
void arw__history_piece_at(const arw_history *h, double t, size_t *hint,
                           arw__piece *out);

/* 1 and the rotation a rotation history was made from (positions_rad points
 * into h, valid while h lives); 0 for a held history (out untouched). */
int arw__history_rotation(const arw_history *h, arw_rotation *out);

#endif
