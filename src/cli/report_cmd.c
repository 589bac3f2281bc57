/*
 * cli/report_cmd.c - 'arwalloc report RESULT.json --output-dir DIR': a
 * requirement report rebuilt from a result.json alone; and the report that
 * 'arwalloc allocate --output-dir DIR' writes too (cli/report_out.h).
 *
 * The texts are the library's (arwalloc/report_files.h); the directory they
 * go into is written here (cli/outdir.h).
 */
#define _XOPEN_SOURCE 700 /* realpath, strdup, strndup */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <arwalloc/arwalloc.h>
#include <arwalloc/report_files.h>

#include "cli/args.h"
#include "cli/cli.h"
#include "cli/files.h"
#include "cli/outdir.h"
#include "cli/report_out.h"

#define PREFIX CLI_PROGRAM " report"
#define MAX_BYTES (64u * 1024u * 1024u)

/* ---- reading files ---- */

/* The whole file, NUL-terminated, or NULL with err set ("OPT: 'PATH': ..."):
 * a file of 2 * max - 1 bytes or more is refused as larger than max. */
static char *slurp(const char *path, size_t max, size_t *len, const char *what, cli_error *err)
{
    return cli_read_file(path, CLI_FILE_PATH_FIRST, what, 2 * max, max >> 20, len, err);
}

/* ---- the report directory ---- */

static bool is_report_file(const char *name)
{
    for (size_t i = 0; i < ARW_REPORT_FILE_COUNT; i++)
        if (strcmp(name, arw_report_file_name(i)) == 0)
            return true;
    return false;
}

const cli_outdir_kind cli_report_dir_kind = {
    "a report directory", "report.html, report.md, result.json and sigma.csv", is_report_file};

/* The four files of f into a new DIR, put in place. */
static cli_exit write_dir(const char *dir, bool force, const arw_report_files *f, cli_outdir *od,
                          cli_error *err)
{
    cli_exit status = cli_outdir_open(od, dir, force, &cli_report_dir_kind, err);
    for (size_t i = 0; i < ARW_REPORT_FILE_COUNT && status == CLI_EXIT_OK; i++) {
        const char *name = arw_report_file_name(i);
        status = cli_outdir_put(od, name, arw_report_files_text(f, name, NULL), err);
    }
    if (status == CLI_EXIT_OK)
        status = cli_outdir_commit(od, err);
    if (status != CLI_EXIT_OK)
        cli_outdir_discard(od);
    return status;
}

/* A status of the report library as an exit status: a bad input is the
 * user's (exit 2), anything else a runtime failure. */
static cli_exit exit_of(arw_status st)
{
    return st == ARW_OK                     ? CLI_EXIT_OK
           : st == ARW_ERR_INVALID_ARGUMENT ? CLI_EXIT_USAGE
                                            : CLI_EXIT_FAILURE;
}

/* ---- the inputs as given, for allocate ---- */

typedef struct given_files {
    arw_report_input *p;
    arw_report_input req, cost;
    char **texts, **dirs; /* n + 2 texts, n directories */
    size_t n;
    arw_report_inputs in;
} given_files;

static void given_free(given_files *g)
{
    for (size_t i = 0; g->texts && i < g->n + 2; i++)
        free(g->texts[i]);
    for (size_t i = 0; g->dirs && i < g->n; i++)
        free(g->dirs[i]);
    free(g->texts);
    free(g->dirs);
    free(g->p);
}

/* Reads the inputs as given (profile paths, or the built-in default mission
 * when n_profiles is 0; the --requirements and --cost files or NULL). */
static cli_exit given_read(given_files *g, const char *const *profiles, size_t n_profiles,
                           const unsigned char *default_mission, size_t default_len,
                           const char *requirements_path, const char *cost_path, cli_error *err)
{
    size_t n = n_profiles ? n_profiles : 1;
    memset(g, 0, sizeof *g);
    g->n = n;
    g->p = calloc(n, sizeof *g->p);
    g->texts = calloc(n + 2, sizeof *g->texts);
    g->dirs = calloc(n, sizeof *g->dirs);
    cli_exit status = (g->p && g->texts && g->dirs) ? CLI_EXIT_OK : CLI_EXIT_FAILURE;
    if (status != CLI_EXIT_OK)
        cli_error_set(err, "out of memory");
    if (status == CLI_EXIT_OK && n_profiles == 0) {
        g->texts[0] = malloc(default_len + 1);
        if (!g->texts[0]) {
            cli_error_set(err, "out of memory");
            status = CLI_EXIT_FAILURE;
        } else {
            memcpy(g->texts[0], default_mission, default_len);
            g->texts[0][default_len] = '\0';
            g->p[0] = (arw_report_input){"default mission", g->texts[0], default_len, NULL};
        }
    }
    for (size_t i = 0; status == CLI_EXIT_OK && i < n_profiles; i++) {
        size_t len = 0;
        g->texts[i] = slurp(profiles[i], ARW_PROFILE_MAX_BYTES, &len, "", err);
        if (!g->texts[i]) {
            status = CLI_EXIT_USAGE;
            break;
        }
        /* a relative samples_csv is resolved against the profile's directory, by absolute path */
        char *sl = strrchr(profiles[i], '/');
        char *d = sl ? strndup(profiles[i], (size_t)(sl - profiles[i]) + (sl == profiles[i])) : strdup(".");
        g->dirs[i] = d ? realpath(d, NULL) : NULL;
        free(d);
        g->p[i] = (arw_report_input){profiles[i], g->texts[i], len, g->dirs[i]};
    }
    const char *paths[2] = {requirements_path, cost_path};
    arw_report_input *slots[2] = {&g->req, &g->cost};
    static const char *const opts[2] = {"--requirements: ", "--cost: "};
    for (int j = 0; status == CLI_EXIT_OK && j < 2; j++) {
        if (!paths[j])
            continue;
        size_t len = 0;
        g->texts[n + (size_t)j] = slurp(paths[j], ARW_PROFILE_MAX_BYTES, &len, opts[j], err);
        if (!g->texts[n + (size_t)j]) {
            status = CLI_EXIT_USAGE;
            break;
        }
        *slots[j] = (arw_report_input){paths[j], g->texts[n + (size_t)j], len, NULL};
    }
    g->in = (arw_report_inputs){n, g->p, requirements_path ? &g->req : NULL,
                                cost_path ? &g->cost : NULL};
    return status;
}

cli_exit cli_report_from_allocator(const arw_allocator *a, double margin_percent,
                                   const char *const *profiles, size_t n_profiles,
                                   const unsigned char *default_mission, size_t default_len,
                                   const char *requirements_path, const char *cost_path,
                                   const char *dir, bool force, cli_outdir *od, cli_error *err)
{
    given_files g;
    arw_report_files *f = NULL;
    cli_exit status = given_read(&g, profiles, n_profiles, default_mission, default_len,
                                 requirements_path, cost_path, err);
    if (status == CLI_EXIT_OK)
        status = exit_of(arw_report_files_create(a, &g.in, margin_percent, &f, err->msg,
                                                 sizeof err->msg));
    if (status == CLI_EXIT_OK)
        status = write_dir(dir, force, f, od, err);
    arw_report_files_destroy(f);
    given_free(&g);
    return status;
}

/* ---- the subcommand ---- */

/* -o and --output: the old spellings of --output-dir (a directory here,
 * unlike -o elsewhere) */
enum { OPT_OUTPUT_DIR, OPT_OLD_O, OPT_OLD_OUTPUT, OPT_FORCE, OPT_HELP, OPT_COUNT };

static const cli_option_spec specs[OPT_COUNT] = {
    [OPT_OUTPUT_DIR] = {CLI_OUTDIR_OPTION, NULL, true, CLI_OUTDIR_ALLOWED},
    [OPT_OLD_O] = {"-o", NULL, true, CLI_OUTDIR_ALLOWED},
    [OPT_OLD_OUTPUT] = {"--output", NULL, true, CLI_OUTDIR_ALLOWED},
    [OPT_FORCE] = {"--force", NULL, false, NULL},
    [OPT_HELP] = {"--help", "-h", false, NULL},
};

static void print_usage(FILE *f)
{
    fputs("Usage: arwalloc report RESULT.json --output-dir DIR [--force]\n"
          "\n"
          "Rebuild a requirement report from the result.json of an earlier\n"
          "'arwalloc allocate --output-dir DIR' alone: it embeds its inputs (their SHA-256\n"
          "is checked), the allocation is run again from them, and a file whose values are\n"
          "not those they give is refused, naming the first that differs.  It writes\n"
          "DIR/report.html (plots, prints on A4), report.md, result.json, sigma.csv.\n"
          "\n"
          "Options (each also as --option=value):\n"
          "  --output-dir DIR   the report directory to create (new, in an existing\n"
          "                     directory; it appears whole or not at all)\n"
          "  --force            allow replacing an existing DIR that holds only a report\n"
          "  -h, --help         show this help\n"
          "\n"
          "Exit status: 0 success, 1 runtime failure, 2 bad command line or input.\n",
          f);
}

cli_exit cli_report(int argc, char **argv)
{
    cli_error err = {{0}};
    cli_args it;
    const char *input = NULL, *dir = NULL, *old = NULL;
    bool force = false, help = false, given[OPT_COUNT] = {false};
    cli_exit status = CLI_EXIT_OK;
    char q[CLI_QUOTE_SIZE];
    cli_args_init(&it, argc, argv, PREFIX " --help");
    for (;;) {
        const char *value = NULL;
        int opt = cli_args_next(&it, specs, OPT_COUNT, &value, &err);
        if (opt == CLI_ARGS_DONE)
            break;
        if (opt == CLI_ARGS_ERROR) {
            status = CLI_EXIT_USAGE;
            break;
        }
        if (opt == CLI_ARGS_POSITIONAL) {
            if (input) {
                cli_error_set(&err, "'%s': more than one result file (allowed: one RESULT.json)",
                              cli_quote(q, value, strlen(value)));
                status = CLI_EXIT_USAGE;
                break;
            }
            input = value;
            continue;
        }
        if (opt == OPT_HELP) {
            help = true;
            break;
        }
        if (opt == OPT_OLD_O || opt == OPT_OLD_OUTPUT) {
            if (!old)
                old = specs[opt].name;
            opt = OPT_OUTPUT_DIR;
        }
        if (cli_set_once(given, specs, opt, &err) != CLI_EXIT_OK) {
            status = CLI_EXIT_USAGE;
            break;
        }
        if (opt == OPT_OUTPUT_DIR)
            dir = value;
        else
            force = true;
    }
    if (old)
        cli_outdir_note_old(PREFIX, old);
    if (status == CLI_EXIT_OK && help) {
        print_usage(stdout);
        return CLI_EXIT_OK;
    }
    if (status == CLI_EXIT_OK && !input) {
        cli_error_set(&err, "no RESULT.json given (allowed: the result.json of 'arwalloc allocate "
                      "--output-dir DIR')");
        status = CLI_EXIT_USAGE;
    }
    if (status == CLI_EXIT_OK && !dir) {
        cli_error_set(&err, "%s: missing (allowed: %s)", CLI_OUTDIR_OPTION, CLI_OUTDIR_ALLOWED);
        status = CLI_EXIT_USAGE;
    }
    if (status == CLI_EXIT_OK)
        status = cli_outdir_check(dir, force, &cli_report_dir_kind, &err);
    char *text = NULL;
    size_t len = 0;
    arw_result *res = NULL;
    arw_report_files *f = NULL;
    if (status == CLI_EXIT_OK) {
        text = slurp(input, MAX_BYTES, &len, "", &err);
        if (!text)
            status = CLI_EXIT_USAGE;
    }
    if (status == CLI_EXIT_OK) {
        arw_status st = arw_result_parse(text, len, input, &res, err.msg, sizeof err.msg);
        status = st == ARW_OK ? CLI_EXIT_OK : st == ARW_ERR_NO_MEMORY ? CLI_EXIT_FAILURE : CLI_EXIT_USAGE;
    }
    /* rebuilt from the embedded inputs, allocating again: a file whose values
     * are not those they give is refused */
    if (status == CLI_EXIT_OK)
        status = exit_of(arw_report_files_from_result(res, &f, err.msg, sizeof err.msg));
    cli_outdir od = {0};
    if (status == CLI_EXIT_OK)
        status = write_dir(dir, force, f, &od, &err);
    cli_outdir_done(&od);
    if (status != CLI_EXIT_OK)
        fprintf(stderr, PREFIX ": %s\n", err.msg);
    arw_report_files_destroy(f);
    arw_result_destroy(res);
    free(text);
    return status;
}
