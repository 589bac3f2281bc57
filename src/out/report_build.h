/*
 * out/report_build.h - internal: a report made from its inputs as given.
 *
 * The embedded inputs of result.json (report_json.h) are parsed again: the
 * missions (each profile's text with its base_dir; an attitude CSV read
 * again, and for inputs read from a result.json checked against its
 * recorded digest), the requirements (the shared file's, or each
 * profile's), the cost model.  Then the four texts of a report of an
 * allocation (arw_json_allocation) of those inputs: result.json, sigma.csv,
 * report.md and report.html.
 *
 * Messages are one line; status ARW_ERR_INVALID_ARGUMENT for a bad input,
 * ARW_ERR_NUMERICAL when a computation or a writer fails, ARW_ERR_NO_MEMORY.
 */
#ifndef ARW_OUT_REPORT_BUILD_H
#define ARW_OUT_REPORT_BUILD_H

#include <stddef.h>

#include "arwalloc/mission.h"
#include "arwalloc/requirements.h"
#include "out/report_json.h"
#include "out/report_write.h"

typedef struct arw__report_build {
    size_t n;                   /* missions */
    arw_mission **missions;
    arw_requirements **reqs; /* per mission (the shared set, when there is one) */
    arw_requirements *shared;
    arw_cost_model *cost;       /* with need_cost */
    arw__report_mission *info;  /* label: the mission's name, or its input's label */
    const char **labels;        /* info[i].label, as an array */
    arw_json_input *written;    /* the profiles as result.json records them */
    arw_json_inputs inputs;     /* the inputs as given, profiles = written */
} arw__report_build;

/* Parses in (which must outlive b) into *b (zeroed first; release with
 * arw__report_build_free, on failure too); the cost model too with
 * need_cost.  With in->from_result, every attitude CSV must be the one
 * recorded. */
arw_status arw__report_build_load(arw__report_build *b, const arw_json_inputs *in, int need_cost,
                                  char *err, size_t err_size);
void arw__report_build_free(arw__report_build *b);

/* The requirements of the inputs in order, b's n missions: each sets'
 * count. */
size_t arw__report_build_total(const arw__report_build *b);

/* al's rows must be the inputs' requirements, in order: "SOURCE:
 * $.requirements: N rows, but ...", "SOURCE: $.requirements[K].id: ..."
 * (or .profile). */
arw_status arw__report_build_check_rows(const arw__report_build *b, const arw_json_allocation *al,
                                        const char *source, char *err, size_t err_size);

/* The four texts of the report of al (rows checked as above), each
 * malloc'd and NUL-terminated, with its length, in the order of
 * arw__report_file_names; on failure all NULL. */
#define ARW__REPORT_FILES 4
extern const char *const arw__report_file_names[ARW__REPORT_FILES];
arw_status arw__report_build_texts(const arw__report_build *b, const arw_json_allocation *al,
                                   const char *source, char *text[ARW__REPORT_FILES],
                                   size_t len[ARW__REPORT_FILES], char *err, size_t err_size);

#endif
