/*
 * arwalloc/io.h - missions, requirement sets and cost models read from JSON:
 * mission profiles (docs/profiles.md, mission_profiles/schema.json), their
 * "requirements" and "cost" members, and files that hold those alone.
 *
 * Every reader builds its objects with the builders of arwalloc/mission.h and
 * arwalloc/requirements.h, so what it accepts is what they accept.  Messages
 * are one line naming the input, the JSON path (or FILE:LINE:COLUMN for
 * malformed JSON, CSV:LINE for an attitude CSV), the value and what is
 * allowed.
 */
#ifndef ARWALLOC_IO_H
#define ARWALLOC_IO_H

#include <stddef.h>

#include "arwalloc/common.h"
#include "arwalloc/mission.h"
#include "arwalloc/requirements.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- mission profiles ---- */

/* Limits on input size. */
#define ARW_PROFILE_MAX_BYTES (16u * 1024u * 1024u)   /* a profile JSON file */
#define ARW_SAMPLES_CSV_MAX_BYTES (512u * 1024u * 1024u) /* an attitude CSV */

/* Reads and validates a profile.  A relative "samples_csv" path is taken
 * relative to the profile's directory.  On error *out is NULL and err holds
 * one line: "FILE: $.json.path: what is wrong (allowed: ...)" or
 * "FILE:LINE:COLUMN: ..." for malformed JSON, "CSV:LINE: ..." for the CSV. */
ARW_API arw_status arw_mission_load(const char *path, arw_mission **out, char *err,
                                    size_t err_size);
/* The same from memory; label names the input in messages, base_dir resolves
 * a relative "samples_csv" (NULL: the current directory). */
ARW_API arw_status arw_mission_parse(const char *json, size_t len, const char *label,
                                     const char *base_dir, arw_mission **out, char *err,
                                     size_t err_size);

/* ---- requirements ---- */

/* Parses a JSON array of requirements (the "requirements" member of a
 * profile, or a --requirements file that holds that array or an object
 * {"requirements": [...]}).  duration_s > 0 is the mission duration that
 * every time must respect (0 to skip that check, for a set meant for several
 * profiles: then arw_requirements_check_duration()).  On error *out is NULL
 * and err holds one line naming label, the JSON path, the value and what is
 * allowed. */
ARW_API arw_status arw_requirements_parse(const char *json, size_t len, const char *label,
                                          double duration_s, arw_requirement_set **out,
                                          char *err, size_t err_size);
/* The "requirements" member of a mission profile, parsed with the
 * mission's duration: messages name label and the paths as they are in the
 * profile ($.requirements[i]...).  A profile without requirements:
 * ARW_ERR_INVALID_ARGUMENT, "LABEL: $.requirements: missing (...)". */
ARW_API arw_status arw_requirements_parse_mission(const arw_mission *m, const char *label,
                                                  arw_requirement_set **out, char *err,
                                                  size_t err_size);
/* ---- cost models ---- */

/* Parses a "cost" object:
 *   {"model": "power", "reference_arw_deg_per_sqrt_h": 0.01, "reference_cost": 1.0,
 *    "exponent": 1.0}
 *   {"model": "catalog", "grades": [{"name": "FOG-A", "arw_deg_per_sqrt_h": 0.0005,
 *    "cost": 120000}, ...]}
 * with optional per-axis overrides {"x": {...}, "y": {...}, "z": {...}} (each
 * a complete power or catalog object), "arw_bounds_deg_per_sqrt_h": [min,
 * max] (shared, or inside an axis object), and "same_for": ["x", "y"] (or all
 * three): axes that must get the same ARW.  Values outside the ranges above
 * are refused, and so, once the whole object is read, are a catalog axis
 * with no grade within its bounds, tied axes whose bounds do not overlap and
 * tied catalog axes with no grade ARW in common within their bounds.
 * Errors as for requirements. */
ARW_API arw_status arw_cost_parse(const char *json, size_t len, const char *label,
                                  arw_cost_model **out, char *err, size_t err_size);
#ifdef __cplusplus
}
#endif
#endif
