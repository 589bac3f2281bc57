/*
 * cli/sweep_cli.h - what the two halves of 'arwalloc sweep' share: the
 * command line and the run (sweep_cmd.c), and the outputs (sweep_write.c:
 * the results in output units, the table, the CSV, the charts and the
 * output directory).
 */
#ifndef ARW_CLI_SWEEP_CLI_H
#define ARW_CLI_SWEEP_CLI_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include <arwalloc/arwalloc.h>
#include <arwalloc/sweep.h>

#include "cli/alloc_inputs.h"
#include "cli/args.h"
#include "cli/outdir.h"
#include "out/sweep_out.h"

#define SWEEP_MAX_PROFILES ALLOC_MAX_PROFILES

/* The options (--out: the old spelling of --output-dir). */
enum {
    OPT_LATITUDE, OPT_DURATION, OPT_HEADING, OPT_ROTATION, OPT_RATE, OPT_REQUIREMENTS,
    OPT_COST, OPT_ARW, OPT_THREADS, OPT_FORMAT, OPT_OUTPUT, OPT_OUTPUT_DIR, OPT_FORCE, OPT_HELP,
    OPT_OLD_OUT, OPT_COUNT
};
_Static_assert(OPT_COUNT <= CLI_MAX_OPTIONS, "cli_common.given holds every option");

/* The grid parameters in case order. */
enum { G_LATITUDE, G_DURATION, G_HEADING, G_ROTATION, G_COUNT };

typedef struct sweep_options {
    cli_common c;      /* --help, --format, -o, --force, --output-dir DIR; the options given */
    alloc_sources src; /* the profiles (the base missions), --requirements, --cost */
    bool predict;      /* --arw */
    double *grid[G_COUNT]; /* user units: deg, h, deg, 0/1 */
    size_t n_grid[G_COUNT];
    double rotation_rate_deg_per_s;
    double arw_deg_per_sqrt_h[3];
    int threads;
    arw_inputs *in; /* loaded: the base missions, their requirements, the cost model */
} sweep_options;

/* The results, in output units. */
typedef struct sweep_results {
    size_t n;
    arw_json_sweep_case *cases;
    arw_json_sweep_req *reqs;   /* all cases' */
    char (*ids)[72];            /* per base requirement, "#N" when it has no id */
    size_t *id_offset;          /* per base */
    char (*errors)[400];
    double *min_margin;         /* per case, NaN for errors */
    const char **worst_id;      /* per case */
    size_t n_ok, n_infeasible, n_error, first_error;
    const char *parameters[1 + G_COUNT];
    size_t n_parameters;
} sweep_results;

/* The base missions (one per profile, or the default mission), base b,
 * and its requirements (its own, or the shared --requirements). */
size_t sweep_base_count(const sweep_options *o);
const arw_mission *sweep_base(const sweep_options *o, size_t b);
const arw_requirements *sweep_base_reqs(const sweep_options *o, size_t b);

/* The cases of a finished sweep in output units, into *r (freed with
 * sweep_free_results, also on failure). */
cli_exit sweep_collect(const sweep_options *o, const arw_sweep *sw, sweep_results *r,
                       cli_error *err);
void sweep_free_results(sweep_results *r);

/* The CSV (header and a row per case), and the table. */
void sweep_write_csv(FILE *f, const sweep_results *r);
void sweep_write_table(FILE *f, const sweep_options *o, const sweep_results *r);

/* What --output-dir holds: sweep.csv, sweep.json, the charts. */
extern const cli_outdir_kind sweep_dir_kind;

/* --output-dir DIR: sweep.csv, sweep.json (json and a newline) and the SVG
 * charts, written through od and put in place (the caller ends od with
 * cli_outdir_done, or cli_outdir_discard to undo it). */
cli_exit sweep_write_dir(const sweep_options *o, const sweep_results *r, const char *json,
                         cli_outdir *od, cli_error *err);

#endif
