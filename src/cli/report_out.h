/*
 * cli/report_out.h - writing a report directory (report.html, report.md,
 * result.json, sigma.csv), shared by 'arwalloc allocate --output-dir DIR'
 * and 'arwalloc report RESULT.json --output-dir DIR': the texts are the
 * library's (arwalloc/report_files.h), the directory is written here.
 *
 * The directory is written as every output directory is (cli/outdir.h): a
 * reader sees no report or a whole one, and with --force only a directory
 * holding nothing but those four files is ever replaced.
 */
#ifndef ARW_CLI_REPORT_OUT_H
#define ARW_CLI_REPORT_OUT_H

#include <stdbool.h>
#include <stddef.h>

#include <arwalloc/allocate.h>

#include "cli/args.h"
#include "cli/outdir.h"
#include "out/json_out.h"

/* A report directory: the four files, for cli_outdir_check before any work. */
extern const cli_outdir_kind cli_report_dir_kind;

/* allocate --output-dir: reads the inputs as given (profile paths, or the
 * built-in default mission when n_profiles is 0; the --requirements and
 * --cost files or NULL) and writes DIR through od (opened and committed
 * here; the caller ends it with cli_outdir_done, or with cli_outdir_discard
 * to undo it).  The texts are the library's (arw_report_files_create), of
 * run allocator a and the design margin margin_percent. */
cli_exit cli_report_from_allocator(const arw_allocator *a, double margin_percent,
                                   const char *const *profiles, size_t n_profiles,
                                   const unsigned char *default_mission, size_t default_len,
                                   const char *requirements_path, const char *cost_path,
                                   const char *dir, bool force, cli_outdir *od, cli_error *err);

#endif
