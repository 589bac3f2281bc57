/*
 * out/report_write.h - internal: the text of report.html (XHTML with
 * inline SVG plots, print CSS for A4), report.md and sigma.csv.
 *
 * The writers only format: every number comes from the allocation
 * (arw_json_allocation: the allocate keys), the report rows
 * (arw_json_report, in the unit of each limit) and the report content
 * (arw_report: curves).  Nothing is dated, so a report rebuilt from its
 * result.json is byte for byte the same.
 *
 * Memory: each function returns a malloc'd string the caller free()s; NULL
 * when out of memory.  No global state; "C"-locale numbers whatever the
 * process locale.
 *
 * In report.html every reported number is in an element with data-field
 * (its place in result.json: "requirements.predicted",
 * "report.requirements.share", "arw_deg_per_sqrt_h", ...; for the missions
 * "inputs.profiles.latitude_deg", a key of the embedded profile), data-req
 * (the index in that array: a requirement, a profile, or for
 * "inputs.sha256" the input in the order profiles, requirements, cost),
 * data-axis (x, y, z) and data-value (the number with 17 significant
 * digits, which reads back exactly), so that tests can compare the page
 * with result.json.
 */
#ifndef ARW_REPORT_REPORT_WRITE_H
#define ARW_REPORT_REPORT_WRITE_H

#include <stddef.h>

#include "arwalloc/report.h"
#include "arwalloc/requirements.h"
#include "out/report_json.h"

typedef struct arw__report_mission {
    const char *label;       /* as allocate names it: the profile's name, its path, or "default" */
    const char *description; /* "" if none */
    double latitude_deg, duration_h;
} arw__report_mission;

typedef struct arw__report_doc {
    const arw_json_allocation *alloc;
    const arw_json_report *rows;   /* one per alloc row, same order */
    const arw_report *content;
    size_t n_missions;
    const arw__report_mission *missions;
    const arw_requirements *const *reqs; /* per mission */
    const arw_json_inputs *inputs;          /* for the digests */
} arw__report_doc;

char *arw__report_html(const arw__report_doc *d);
char *arw__report_markdown(const arw__report_doc *d);
char *arw__report_csv(const arw__report_doc *d);

#endif
