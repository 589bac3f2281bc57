/*
 * out/report_files_internal.h - internal: the report files of an allocation
 * the caller has in output units already (arw_json_allocation, as
 * 'arwalloc allocate' shows it), for the CLI.
 */
#ifndef ARW_OUT_REPORT_FILES_INTERNAL_H
#define ARW_OUT_REPORT_FILES_INTERNAL_H

#include <stddef.h>

#include "arwalloc/report_files.h"
#include "out/json_out.h"

/* As arw_report_files_create, for the allocation al of the inputs in (its
 * rows those of the inputs' requirements, in order: else "SOURCE:
 * $.requirements...", source naming al). */
arw_status arw__report_files_from_allocation(const arw_json_allocation *al,
                                             const arw_report_inputs *in, const char *source,
                                             arw_report_files **out, char *err, size_t err_size);

#endif
