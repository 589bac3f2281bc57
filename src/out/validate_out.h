/*
 * out/validate_out.h - the JSON text of a Monte Carlo validation report.
 *
 * Memory: arw__json_validation_render() returns a string the caller releases
 * with arw__json_free() (json_out.h); it keeps no pointer to its input.
 * Numbers read back exactly; NaN is written as null.  The report is in
 * output units (deg, h, m, m/s).  Keys (scripts depend on them):
 *
 *   {"arwalloc_version", "runs": N, "seed": S, "imu_rate_hz", "confidence",
 *    "latitude_deg", "noise": "body" | "navigation",
 *    "arw_deg_per_sqrt_h": {"x", "y", "z"} (or {"east", "north", "up"}),
 *    "completed": true | false, "times_h": [...],
 *    "monte_carlo": {"sigma": {...}, "lower": {...}, "upper": {...}},
 *    "model": {"name": "closed", "sigma": {...}},
 *    "inside_band_fraction": f}
 *
 * with the keys of predict's "sigma" (position_east_m, ..., tilt_north_deg)
 * under each "sigma", "lower" and "upper".  With a second model (the
 * paper's), "paper_model": {"name": "paper", "sigma": {...},
 * "inside_band_fraction": f} follows.  A paper report (--paper) is
 *   {"arwalloc_version", "paper": true, "runs", "seed", "imu_rate_hz",
 *    "confidence", "latitude_deg", "arw_deg_per_sqrt_h",
 *    "cases": {"east": {...}, "north": {...}, "up": {...}}}
 * each case with the members above from "completed" on.
 */
#ifndef ARW_JSON_VALIDATE_OUT_H
#define ARW_JSON_VALIDATE_OUT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "arwalloc/common.h"
#include "out/json_out.h"

typedef double arw_json_sigma_row[ARW_QUANTITY_COUNT];

typedef struct arw_json_validation {
    bool completed;                    /* false when stopped early */
    size_t n;                          /* report times */
    const double *times_h;
    const arw_json_sigma_row *mc_sigma, *mc_lower, *mc_upper;
    const char *model;                 /* "closed", "exact", "paper" */
    const arw_json_sigma_row *model_sigma;
    double inside_band_fraction;
    const arw_json_sigma_row *paper_sigma; /* NULL: no second model */
    double paper_inside_band_fraction;
} arw_json_validation;

typedef struct arw_json_validation_head {
    size_t runs;
    uint64_t seed;
    double imu_rate_hz, confidence, latitude_deg;
    bool navigation_axes;
    double arw_deg_per_sqrt_h[3];
} arw_json_validation_head;

/* One validation. */
arw_status arw__json_validation_render(const arw_json_validation_head *head,
                                       const arw_json_validation *v, char **text);
/* The paper's three cases (east, north, up). */
arw_status arw__json_validation_paper_render(const arw_json_validation_head *head,
                                             const arw_json_validation cases[3], char **text);
/* the CLI's names for them */

#endif
