/*
 * reqs/evaluate_internal.h - private pieces of the requirement evaluation
 * (not installed).
 */
#ifndef ARW_ALLOC_EVALUATE_INTERNAL_H
#define ARW_ALLOC_EVALUATE_INTERNAL_H

#include <stddef.h>

#include "arwalloc/requirements.h"

/* The library outputs behind quantity q: east and north for a horizontal
 * one, the output twice for a scalar one. */
void arw__quantity_outputs(arw_quantity q, int *east, int *north);

/* The first sampling of a window (arw_requirement_worst, step 1): returns
 * the number of grid times, and writes them to t unless t is NULL. */
size_t arw__window_grid(const arw_requirement *r, double *t);

/* arw_requirement_worst, with the sensitivities at the window's grid times
 * given (grid_s[i] at the i-th time of arw__window_grid), or NULL to have fn
 * compute them.  The sensitivities do not depend on the ARW, so a caller
 * that evaluates one window at many ARW computes them once. */
arw_status arw__requirement_worst_grid(const arw_requirement *r, arw_sensitivity_fn fn, void *ctx,
                                       const double arw_rad_per_sqrt_s[3],
                                       double (*grid_s)[ARW_MOMENT_COUNT][3],
                                       double *worst_value_si, double *worst_time_s);

/* The same search, which also returns (at most max_peaks of) the refined
 * local maxima of the window above threshold_si, the highest ones when
 * there are more: every grid maximum within 5 % of the threshold is
 * refined.  A listed-times requirement returns no peaks. */
arw_status arw__requirement_peaks_grid(const arw_requirement *r, arw_sensitivity_fn fn, void *ctx,
                                       const double arw_rad_per_sqrt_s[3],
                                       double (*grid_s)[ARW_MOMENT_COUNT][3], double threshold_si,
                                       size_t max_peaks, double *peak_t, double *peak_v,
                                       size_t *n_peaks, double *worst_value_si, double *worst_time_s);

#endif
