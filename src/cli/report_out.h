/*
 * cli/report_out.h - writing a report directory (report.html, report.md,
 * result.json, sigma.csv), shared by 'arwalloc allocate --report DIR' and
 * 'arwalloc report RESULT.json -o DIR'.
 *
 * The four files are written into a new temporary directory beside DIR
 * (each under a temporary name, flushed, synced and renamed), and that
 * directory is then renamed to DIR in one step: a reader sees no report or a
 * whole one, never some of the files.  With --force an existing report
 * directory is exchanged with the new one in one step (renameat2
 * RENAME_EXCHANGE) and the old files removed; only a directory holding
 * nothing but those four files is ever replaced.
 */
#ifndef ARW_CLI_REPORT_OUT_H
#define ARW_CLI_REPORT_OUT_H

#include <stdbool.h>
#include <stddef.h>

#include "cli/args.h"
#include "out/report_json.h"

/* Before any work: CLI_EXIT_USAGE when dir exists (without force), or is not
 * a report directory (with force), or is not a usable name.  opt names the
 * option in messages ("--report", "-o"). */
cli_exit cli_report_check_dir(const char *dir, bool force, const char *opt, cli_error *err);

/* Rebuilds the missions and requirements from the embedded inputs, computes
 * the report for the allocation's gyros and writes DIR.  source names the
 * allocation in messages (the RESULT.json path). */
cli_exit cli_report_write(const arw_json_allocation *al, const arw_json_inputs *in, const char *source,
                          const char *dir, bool force, const char *opt, cli_error *err);

/* For allocate: reads the inputs as given (profile paths, or the built-in
 * default mission when n_profiles is 0; the --requirements and --cost files
 * or NULL), then cli_report_write. */
cli_exit cli_report_from_files(const arw_json_allocation *al, const char *const *profiles,
                               size_t n_profiles, const unsigned char *default_mission,
                               size_t default_len, const char *requirements_path,
                               const char *cost_path, const char *dir, bool force, cli_error *err);

#endif
