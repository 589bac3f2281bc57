/*
 * out/sweep_out.h - a sweep's results as a plain struct, and its JSON text.
 *
 * Memory: arw__json_sweep_render() returns a string the caller releases with
 * arw__json_free() (json_out.h); it keeps no pointer to its input.  Numbers
 * read back exactly; NaN is written as null.  Key names are fixed (scripts
 * depend on them):
 *
 *   {"arwalloc_version": "0.1.0", "mode": "allocate" | "predict",
 *    "bases": [{"profile": "a.json" | null, "name": "...", "latitude_deg": 40,
 *               "duration_h": 72}, ...],
 *    "parameters": ["profile", "latitude_deg", ...],   (the swept ones)
 *    "cases": [{"profile": "a.json", "latitude_deg": 40, "duration_h": 24,
 *               "heading_deg": 90, "rotation": true,   (the swept ones only)
 *               "status": "ok" | "infeasible" | "error", "feasible": true,
 *               "error": null | "why",
 *               "arw_deg_per_sqrt_h": {"x", "y", "z"} | null, "cost": 1.2 | null,
 *               "requirements": [{"id", "quantity", "statistic", "unit", "limit",
 *                                 "predicted", "margin_percent", "binding",
 *                                 "worst_time_h"}, ...]}, ...]}
 */
#ifndef ARW_JSON_SWEEP_OUT_H
#define ARW_JSON_SWEEP_OUT_H

#include <stdbool.h>
#include <stddef.h>

#include "arwalloc/common.h"

typedef struct arw_json_sweep_req {
    const char *id, *quantity, *statistic, *unit;
    double limit, predicted, margin_percent, worst_time_h; /* limit, predicted in unit */
    bool binding;
} arw_json_sweep_req;

typedef struct arw_json_sweep_case {
    const char *profile; /* NULL: no "profile" key */
    bool has_latitude, has_duration, has_heading, has_rotation;
    double latitude_deg, duration_h, heading_deg;
    bool rotation;
    const char *status;  /* "ok", "infeasible", "error" */
    bool feasible;
    const char *error;   /* NULL: null */
    double arw_deg_per_sqrt_h[3]; /* NaN: "arw_deg_per_sqrt_h": null */
    double cost;                  /* NaN: null */
    size_t requirement_count;
    const arw_json_sweep_req *requirements;
} arw_json_sweep_case;

/* A base mission, as loaded. */
typedef struct arw_json_sweep_base {
    const char *profile; /* the path; NULL (null) for the built-in default mission */
    const char *name;
    double latitude_deg, duration_h;
} arw_json_sweep_base;

typedef struct arw_json_sweep {
    const char *mode; /* "allocate" or "predict" */
    size_t base_count;
    const arw_json_sweep_base *bases;
    size_t parameter_count;
    const char *const *parameters;
    size_t case_count;
    const arw_json_sweep_case *cases;
} arw_json_sweep;

/* ARW_ERR_INVALID_ARGUMENT for NULL pointers, ARW_ERR_NO_MEMORY; on error
 * *text is NULL. */
arw_status arw__json_sweep_render(const arw_json_sweep *s, char **text);

#endif
