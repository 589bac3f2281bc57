/*
 * cli/report_out.h - writing a report directory (report.html, report.md,
 * result.json, sigma.csv), shared by 'arwalloc allocate --output-dir DIR'
 * and 'arwalloc report RESULT.json --output-dir DIR'.
 *
 * The directory is written as every output directory is (cli/outdir.h): a
 * reader sees no report or a whole one, and with --force only a directory
 * holding nothing but those four files is ever replaced.
 */
#ifndef ARW_CLI_REPORT_OUT_H
#define ARW_CLI_REPORT_OUT_H

#include <stdbool.h>
#include <stddef.h>

#include "cli/args.h"
#include "cli/outdir.h"
#include "out/report_json.h"

/* A report directory: the four files, for cli_outdir_check before any work. */
extern const cli_outdir_kind cli_report_dir_kind;

/* Rebuilds the missions and requirements from the embedded inputs, computes
 * the report for the allocation's gyros and writes DIR through od (opened
 * and committed here; the caller ends it with cli_outdir_done, or with
 * cli_outdir_discard to undo it).  source names the allocation in messages
 * (the RESULT.json path). */
cli_exit cli_report_write(const arw_json_allocation *al, const arw_json_inputs *in, const char *source,
                          const char *dir, bool force, cli_outdir *od, cli_error *err);

/* For allocate: reads the inputs as given (profile paths, or the built-in
 * default mission when n_profiles is 0; the --requirements and --cost files
 * or NULL), then cli_report_write. */
cli_exit cli_report_from_files(const arw_json_allocation *al, const char *const *profiles,
                               size_t n_profiles, const unsigned char *default_mission,
                               size_t default_len, const char *requirements_path,
                               const char *cost_path, const char *dir, bool force, cli_outdir *od,
                               cli_error *err);

#endif
