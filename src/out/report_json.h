/*
 * out/report_json.h - result.json of a requirement report: the allocate
 * --format json document, key for key, plus the inputs it came from
 * (embedded, with their SHA-256) and the report's own numbers; and the reader
 * that rebuilds the report from such a file alone.
 *
 *   {"feasible", "model", "arwalloc_version", "arw_deg_per_sqrt_h", ...,
 *    "requirements": [...], "sensitivity": [...]      (as allocate writes them)
 *    "inputs": {"profiles": [{"label", "sha256", "bytes", "base_dir", "text",
 *                             "attitude_csv": null | {"path", "sha256"}}],
 *               "requirements": null | {"label", "sha256", "bytes", "text"},
 *               "cost": null | {...}},
 *    "report": {"reference_model": "exact", "worse_factor": 1.1,
 *               "requirements": [{"profile", "id", "unit", "predicted", "exact",
 *                  "relative_difference", "worst_time_h", "share": {"x","y","z"},
 *                  "worse_predicted": {...}, "worse_time_h": {...},
 *                  "worse_margin_percent": {...}, "worse_linear_margin_percent": {...}}]}}
 *
 * Memory: render returns a string for arw__json_free(); parse returns a result
 * for arw__json_result_free() that owns all its strings.
 */
#ifndef ARW_JSON_REPORT_JSON_H
#define ARW_JSON_REPORT_JSON_H

#include <stddef.h>

#include "arwalloc/common.h"
#include "out/json_out.h"

/* One embedded input file. */
typedef struct arw_json_input {
    const char *label;    /* the path as given, or "default mission" */
    const char *text;     /* its bytes (NUL-terminated) */
    size_t len;
    const char *base_dir; /* profiles: directory that resolves a relative samples_csv (NULL: none) */
    /* profiles whose attitude is a "samples_csv" file (not embedded): the
     * path it was read from and the SHA-256 of its bytes; NULL otherwise */
    const char *csv_path, *csv_sha256;
} arw_json_input;

typedef struct arw_json_inputs {
    size_t profile_count;
    const arw_json_input *profiles;
    const arw_json_input *requirements; /* NULL: each profile's own */
    const arw_json_input *cost;         /* NULL: the first profile's that has one */
    int from_result; /* 1: read from a result.json (its CSV digests must hold) */
} arw_json_inputs;

/* The report's numbers for one requirement, in the unit of its limit. */
typedef struct arw_json_report_row {
    const char *profile, *id, *unit;
    double predicted, exact, relative_difference, worst_time_h;
    double share[3];
    double worse_predicted[3], worse_time_h[3], worse_margin_percent[3];
    double worse_linear_margin_percent[3];
} arw_json_report_row;

typedef struct arw_json_report {
    double worse_factor;
    size_t row_count;
    const arw_json_report_row *rows;
} arw_json_report;

arw_status arw__json_result_render(const arw_json_allocation *al, const arw_json_inputs *in,
                                   const arw_json_report *rep, char **text);

/* A parsed result.json: the allocation and the inputs (everything owned). */
typedef struct arw_json_result {
    arw_json_allocation alloc;
    arw_json_inputs inputs;
    char version[32]; /* arwalloc_version of the writer */
    void *storage_;   /* private */
} arw_json_result;

/* Parses and checks text[0..len) (text[len] must be NUL; label names it in
 * messages): the members present and typed, every embedded input's sha256
 * that of its text, the ARW > 0, the optimality certified.  Whether the
 * values agree with each other and with the inputs is the rebuild's check
 * (result_check.h): a "best_achievable" is read where present, a
 * "sensitivity" entry sets the cost_per_percent of the binding row it names
 * (if any), and specification entry i holds row i's values.  On error *out is NULL and err holds
 * one line "LABEL: $.path: what is wrong (allowed: ...)", or
 * "LABEL:LINE:COLUMN: ..." for malformed JSON.  ARW_ERR_NO_MEMORY when out
 * of memory, ARW_ERR_INVALID_ARGUMENT for a bad document. */
arw_status arw__json_result_parse(const char *text, size_t len, const char *label,
                                  arw_json_result **out, char *err, size_t err_size);
void arw__json_result_free(arw_json_result *r);

#endif
