/*
 * arwalloc/report_files.h - a requirement report as files: the texts of
 * result.json, sigma.csv, report.md and report.html that
 * 'arwalloc allocate --output-dir DIR' writes, made from an allocation and
 * the inputs as given; and a result.json read back, from which the same
 * texts are made again (docs/reports.md).
 *
 * The library hands out texts; writing them into a directory is the
 * caller's (the CLI writes them atomically, cli/outdir.c).
 *
 *   arw_report_files *f;
 *   arw_report_files_create(allocator, &inputs, 10.0, &f, err, sizeof err);
 *   size_t n;
 *   const char *html = arw_report_files_text(f, "report.html", &n);
 *   ...
 *   arw_report_files_destroy(f);
 *
 *   arw_result *r;
 *   arw_result_parse(text, len, "result.json", &r, err, sizeof err);
 *   arw_report_files_from_result(r, &f, err, sizeof err);  (allocates again)
 *
 * Messages are one line naming the input (a label the caller gives), the
 * JSON path, the value and what is allowed.  Status: ARW_ERR_INVALID_ARGUMENT
 * for a bad input (or a result.json whose numbers are not those its inputs
 * give), ARW_ERR_NUMERICAL when a computation fails, ARW_ERR_NO_MEMORY when
 * out of memory.  On error *out is NULL.
 *
 * Both objects are immutable once made: threads may read one at the same
 * time.  Every pointer they return is owned by them and valid until their
 * *_destroy.
 */
#ifndef ARWALLOC_REPORT_FILES_H
#define ARWALLOC_REPORT_FILES_H

#include <stddef.h>

#include "arwalloc/allocate.h"
#include "arwalloc/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- the inputs, as result.json embeds them ---- */

/* One input file as given. */
typedef struct arw_report_input {
    const char *label;    /* its name in the report: the path as given ("default mission"
                           * for the built-in profile) */
    const char *text;     /* its bytes (no NUL among them) */
    size_t len_bytes;
    /* profiles: the directory a relative "samples_csv" is read from (best
     * absolute, as the CLI gives it: result.json records it); NULL: none
     * (the current directory).  Not used for requirements and cost. */
    const char *base_dir;
} arw_report_input;

/* The inputs of an allocation: its profiles in order, and the requirements
 * and cost files when they were given instead of the profiles' own. */
typedef struct arw_report_inputs {
    size_t profile_count;               /* at least 1 */
    const arw_report_input *profiles;
    const arw_report_input *requirements; /* NULL: each profile's "requirements" */
    const arw_report_input *cost;         /* NULL: the "cost" of the first profile that has one */
} arw_report_inputs;

/* ---- the four files ---- */

#define ARW_REPORT_FILE_COUNT 4

/* The files' names, in the order they are written: 0 "result.json",
 * 1 "sigma.csv", 2 "report.md", 3 "report.html"; NULL for i >= 4. */
ARW_API const char *arw_report_file_name(size_t i);

typedef struct arw_report_files arw_report_files;

/* The report of allocator a, run (arw_allocator_run returned ARW_OK) on the
 * missions and requirements that in describes, in that order: each profile
 * parsed from its text (arw_mission_parse with its base_dir; an attitude
 * CSV is read again and recorded by path and SHA-256), its requirements (in
 * ->requirements for every mission, or its own), the cost model (in ->cost,
 * or the first profile's).  design_margin_percent, 0 <= m < 100, is the
 * design margin of the stated specification of a feasible power-law
 * answer ('arwalloc allocate --margin-percent', default 10): each ARW times
 * (1 - m/100), rounded down to 2 significant digits.  The texts are byte for
 * byte those 'arwalloc allocate --output-dir' writes for the same inputs.
 * Errors: the readers' messages, and
 *   "design_margin_percent: M is out of range (allowed: 0 <= m < 100 %)",
 *   "profiles[I] (LABEL): a NUL byte at offset K (allowed: JSON text)",
 *   "no cost model: no cost input, and no profile has a \"cost\" (...)",
 *   "the allocator has not run (allowed: one after arw_allocator_run)",
 *   "the allocator has N requirements, but the inputs hold M",
 *   "requirement K of the allocator is not requirement J of mission I of the
 *    inputs (allowed: the allocator of these inputs, missions in order)". */
ARW_API arw_status arw_report_files_create(const arw_allocator *a, const arw_report_inputs *in,
                                           double design_margin_percent, arw_report_files **out,
                                           char *err, size_t err_size);
ARW_API void arw_report_files_destroy(arw_report_files *f);

/* The text of the file named name (arw_report_file_name), NUL-terminated,
 * its length in *len_bytes when len_bytes is not NULL; NULL for another
 * name. */
ARW_API const char *arw_report_files_text(const arw_report_files *f, const char *name,
                                          size_t *len_bytes);

/* ---- result.json read back ---- */

typedef struct arw_result arw_result;

/* Parses result.json text[0..len_bytes) (label names it in messages): the
 * allocate keys present and typed, every embedded input's SHA-256 that of
 * its text.  Whether the numbers are those the inputs give is checked by
 * arw_report_files_from_result, not here.  Messages:
 *   "LABEL:LINE:COLUMN: malformed JSON (allowed: ...)",
 *   "LABEL: $.PATH: what is wrong (allowed: ...)". */
ARW_API arw_status arw_result_parse(const char *text, size_t len_bytes, const char *label,
                                    arw_result **out, char *err, size_t err_size);
ARW_API void arw_result_destroy(arw_result *r);

/* The label it was parsed with, and the arwalloc_version that wrote it. */
ARW_API const char *arw_result_label(const arw_result *r);
ARW_API const char *arw_result_version(const arw_result *r);
/* The embedded inputs (pointers into r). */
ARW_API void arw_result_inputs(const arw_result *r, arw_report_inputs *out);

/* The allocation as written. */
ARW_API int arw_result_feasible(const arw_result *r);
ARW_API const char *arw_result_model(const arw_result *r);
ARW_API void arw_result_arw_deg_per_sqrt_h(const arw_result *r, double arw_deg_per_sqrt_h[3]);
ARW_API double arw_result_cost(const arw_result *r);
/* The stated specification: its design margin and ARW; ARW_ERR_STATE when
 * the result has none (an infeasible one). */
ARW_API arw_status arw_result_specification(const arw_result *r, double *design_margin_percent,
                                            double stated_arw_deg_per_sqrt_h[3]);

/* One requirement row as written, values in limit_unit. */
typedef struct arw_result_row {
    const char *profile;   /* the mission's name, or its input's label */
    const char *id;        /* the requirement's id, or "#N" */
    const char *quantity;  /* "position_horizontal", ... */
    const char *statistic; /* "cep", "1sigma", "p=0.95", ... */
    const char *limit_unit;
    double limit_value, predicted_value, margin_percent, worst_time_h;
    int binding;
    double best_value;            /* an infeasible result: with the best gyros allowed; else NaN */
    double cost_per_percent;      /* a binding row of a feasible result: the cost increase per
                                   * 1 % tighter limit; else 0 */
    double stated_value;          /* at the stated specification; NaN without one */
    double stated_margin_percent; /* NaN without one */
} arw_result_row;

ARW_API size_t arw_result_requirement_count(const arw_result *r);
/* ARW_ERR_OUT_OF_RANGE for k >= the count. */
ARW_API arw_status arw_result_requirement(const arw_result *r, size_t k,
                                          arw_result_row *out);

/* The report again from r's embedded inputs alone: the missions,
 * requirements and cost model rebuilt from them, the allocation run again
 * (as 'arwalloc allocate' runs it, with the design margin of
 * $.specification.design_margin_percent), and every value r holds compared
 * with the one computed: numbers exactly (both are written in the
 * shortest form that reads back, and the computation is deterministic),
 * strings and flags as they are.  What the texts show is what was
 * computed.  Not compared: arwalloc_version (the texts name this build);
 * the inputs' label and base_dir are taken as written (given, not
 * computed).  Errors, besides those of the readers:
 *   "LABEL: $.inputs.profiles[I].attitude_csv: ..." and
 *   "PROFILE: attitude CSV 'PATH': sha256 ... is not the recorded ...: the
 *    file changed after the report was made" for an attitude CSV,
 *   "LABEL: $.requirements: N rows, but the embedded inputs hold M
 *    requirements",
 *   "LABEL: $.requirements[K].id: 'ID' of profile 'P' is not the inputs'
 *    requirement 'ID2' of 'P2'" (or .profile),
 *   "LABEL: $.PATH: VALUE is not what the embedded inputs give (VALUE2): the
 *    file was changed after it was written" for the first value (in the
 *    order the writer writes them) that differs; with a power-law cost,
 *    fields of the specification add "at design_margin_percent M" after
 *    "give"; a member missing, one too many or given twice, and an array
 *    of another length, are named the same way. */
ARW_API arw_status arw_report_files_from_result(const arw_result *r, arw_report_files **out,
                                                char *err, size_t err_size);

#ifdef __cplusplus
}
#endif
#endif
