/*
 * cli/args.h - helpers every subcommand uses: option matching, strict number
 * parsing with one-line error messages, and the output target (stdout, or a
 * file written atomically).
 *
 * Nothing here prints but cli_args_parse (a command's usage for --help, and
 * the note for an old spelling): failures are described in a cli_error that
 * the subcommand prints once, prefixed with its name.  No global state.
 */
#ifndef ARW_CLI_ARGS_H
#define ARW_CLI_ARGS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include <arwalloc/common.h>

#include "cli/cli.h"

/* ---- error messages ---- */

/* One message line, without program prefix or newline. */
typedef struct cli_error {
    char msg[512];
} cli_error;

#if defined(__GNUC__)
#define CLI_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define CLI_PRINTF(f, a)
#endif

void cli_error_set(cli_error *err, const char *fmt, ...) CLI_PRINTF(2, 3);

/* A user-supplied string made safe to echo inside a one-line message: at most
 * CLI_QUOTE_MAX characters of text[0..len) (then "..."), every byte that is
 * not printable ASCII replaced by '?'.  Returns buf. */
#define CLI_QUOTE_MAX 60
#define CLI_QUOTE_SIZE (CLI_QUOTE_MAX + 4)
const char *cli_quote(char buf[CLI_QUOTE_SIZE], const char *text, size_t len);

/* ---- options ---- */

/* A report's format (--format). */
typedef enum cli_format { CLI_FORMAT_TABLE, CLI_FORMAT_CSV, CLI_FORMAT_JSON } cli_format;

/* One option.  Spelled "--name value" or "--name=value" ("-x value" for an
 * alias); flags take no value.  allowed says, with units, what the value may
 * be ("-89 to 89 deg"); it ends every message about that option. */
typedef struct cli_option_spec {
    const char *name;    /* "--latitude-deg" */
    const char *alias;   /* "-o", or NULL */
    bool takes_value;
    const char *allowed; /* NULL for flags */
} cli_option_spec;

/* The entries of the options every command spells alike. */
#define CLI_HELP_SPEC {"--help", "-h", false, NULL}
#define CLI_OUTPUT_SPEC {"-o", "--output", true, "a file name"}
#define CLI_FORCE_SPEC {"--force", NULL, false, NULL}

/* Walks argv[1..argc-1]. */
typedef struct cli_args {
    int argc;
    char **argv;
    int index;             /* next argv element to look at */
    const char *help_hint; /* "arwalloc predict --help", used in messages */
} cli_args;

void cli_args_init(cli_args *it, int argc, char **argv, const char *help_hint);

/* CLI_ARGS_POSITIONAL: a word that is not an option, in *value. */
enum { CLI_ARGS_DONE = -1, CLI_ARGS_ERROR = -2, CLI_ARGS_POSITIONAL = -3 };

/* Returns the index in specs[0..count) of the next option, with *value its
 * value (NULL for a flag); CLI_ARGS_DONE after the last one; CLI_ARGS_ERROR
 * with *err set for an unknown option, a stray argument, a missing value
 * (end of argv, or a next word that starts with "--") or a value given to a
 * flag.  A value may start with a single '-' (a negative number). */
int cli_args_next(cli_args *it, const cli_option_spec *specs, size_t count,
                  const char **value, cli_error *err);

/* The most options a command's table may hold (cli_common.given). */
#define CLI_MAX_OPTIONS 32

/* What cli_args_parse keeps of a command line: which options were given,
 * --help, and the options that every command spells alike. */
typedef struct cli_common {
    bool given[CLI_MAX_OPTIONS]; /* by index in the table (an old spelling as the new one) */
    bool help;                   /* --help: the rest was not looked at */
    bool force;                  /* --force */
    cli_format format;           /* --format; CLI_FORMAT_TABLE when not given */
    const char *output_path;     /* -o FILE, or NULL for stdout */
    const char *output_dir;      /* --output-dir DIR, or NULL */
    const char *old;             /* the old spelling used for --output-dir, or NULL */
} cli_common;

/* A command's whole command line, walked by cli_args_parse.  The options
 * every command spells alike are named by their index in specs (-1 for one
 * the command does not take); cli_args_parse takes them itself. */
typedef struct cli_parser {
    const cli_option_spec *specs;
    size_t count;          /* at most CLI_MAX_OPTIONS */
    const char *prefix;    /* "arwalloc predict", for the note about an old spelling */
    const char *help_hint; /* as in cli_args */
    const char *usage;     /* the command's --help text */
    int help_opt;          /* --help */
    int format_opt;        /* --format: table, json and, with csv_ok, csv */
    bool csv_ok;
    int output_opt;        /* -o FILE */
    int force_opt;         /* --force */
    int dir_opt;           /* --output-dir DIR */
    int old_dir_opt;       /* an old spelling of it, taken as dir_opt */
    /* any other option (its index in specs) with its value (NULL for a
     * flag); NULL when there is none */
    cli_exit (*take)(void *ctx, int opt, const char *value, cli_error *err);
    /* a word that is not an option, with the positional context */
    cli_exit (*positional)(void *ctx, const char *value, cli_error *err);
} cli_parser;

/* Zeroes *c, then hands each option and each positional word of
 * argv[1..argc-1] to the parser, in order, until the end (c->help false) or
 * --help (c->help true, the rest not looked at, p->usage written to stdout).
 * An option given a second time is refused before its value is looked at
 * ("<opt>: given more than once"); the common ones go into *c, the others to
 * p->take with ctx, the words to p->positional with positional_ctx.  When
 * the old spelling of --output-dir was used, its note goes to stderr
 * (cli_outdir_note_old), failure or not.  The first failure is returned:
 * CLI_EXIT_USAGE from cli_args_next, from the common options or from a
 * repeat, or what a callback returned. */
cli_exit cli_args_parse(const cli_parser *p, int argc, char **argv, void *ctx,
                        void *positional_ctx, cli_common *c, cli_error *err);

/* Marks option opt as given; CLI_EXIT_USAGE ("<opt>: given more than once")
 * when given[opt] already is. */
cli_exit cli_set_once(bool *given, const cli_option_spec *specs, int opt, cli_error *err);

/* Options a and b given together: CLI_EXIT_USAGE with "<a> conflicts with
 * <b> (<why>)". */
cli_exit cli_conflict(const cli_option_spec *specs, int a, int b, const char *why,
                      cli_error *err);

/* ---- numbers ---- */

/* Accepted values lo..hi (lo excluded when lo_open); HUGE_VAL for no bound. */
typedef struct cli_range {
    double lo, hi;
    bool lo_open;
} cli_range;

/* Parses the whole of text as one finite number (strtod, C locale) within
 * range; CLI_EXIT_USAGE with *err set when it is not one.  Rejected: "",
 * leading blanks, trailing characters, NaN, infinity, overflow (underflow to
 * 0 or a subnormal is accepted; -0 becomes 0).
 * Messages: "<opt>: 'abc' is not a number (allowed: <spec->allowed>)",
 * "<opt>: 'inf' is not a finite number (...)", "<opt>: 95 is out of range (...)". */
/* text for a terminal table: control characters (escape sequences,
 * newlines) as '?', cut to size - 1 bytes; buf is returned. */
const char *cli_text(char *buf, size_t size, const char *text);

cli_exit cli_parse_number(const cli_option_spec *spec, const char *text, cli_range range,
                          double *out, cli_error *err);

/* As cli_parse_number, for a whole number: "<opt>: '2.5' is not a whole
 * number (allowed: <spec->allowed>)" for one that is not. */
cli_exit cli_parse_whole(const cli_option_spec *spec, const char *text, cli_range range,
                         double *out, cli_error *err);

/* --threads N, the same in every command that takes it (sweep, validate):
 * 0 for automatic (OMP_NUM_THREADS, or the number of cores, and never more
 * than the cores) or 1 to CLI_THREADS_MAX worker threads; the results do not
 * depend on it.  CLI_THREADS_SPEC is its entry in an option table. */
#define CLI_THREADS_MAX 64
#define CLI_THREADS_SPEC {"--threads", NULL, true, "a whole number from 0 (automatic) to 64"}
cli_exit cli_parse_threads(const cli_option_spec *spec, const char *text, int *threads,
                           cli_error *err);

/* Parses a comma-separated list of numbers within range, each value checked
 * as by cli_parse_number (an empty one: "<opt>: empty value in '1,,2'
 * (allowed: ...)"), then the count.  expected > 0: exactly that many, into
 * fixed[] (else "<opt>: expected <expected> comma-separated values <what>, got
 * <n>"); expected == 0: one or more, into a malloc'd array *list that the
 * caller frees (NULL on error).  CLI_EXIT_USAGE for bad text,
 * CLI_EXIT_FAILURE when out of memory. */
cli_exit cli_parse_number_list(const cli_option_spec *spec, const char *text, cli_range range,
                               size_t expected, const char *what, double *fixed,
                               double **list, size_t *n, cli_error *err);

/* As cli_parse_number_list with expected == 0, where an item may also be a
 * range START:STEP:END (STEP > 0, START <= END): START, START + STEP, ...,
 * each value START + k STEP (no accumulated round-off), up to END (END
 * itself when it is within 1e-9 STEP of a multiple); at most
 * CLI_GRID_MAX_VALUES values in all.  "0,10:10:30" is 0, 10, 20, 30. */
#define CLI_GRID_MAX_VALUES 10000
cli_exit cli_parse_grid_list(const cli_option_spec *spec, const char *text, cli_range range,
                             const char *what, double **list, size_t *n, cli_error *err);

/* ---- report format ---- */

/* "table", "csv" (when csv_ok) or "json" -> *out; anything else is
 * CLI_EXIT_USAGE with "<opt>: unknown format 'xml' (allowed: <spec->allowed>)". */
cli_exit cli_parse_format(const cli_option_spec *spec, const char *text, bool csv_ok,
                          cli_format *out, cli_error *err);

/* A JSON report as rendered (an arw__json_*_render returned st and text):
 * CLI_EXIT_FAILURE with "cannot write JSON: <status>" when the render
 * failed.  cli_write_json then writes text and a newline to f and releases
 * text (either way). */
cli_exit cli_json_rendered(arw_status st, cli_error *err);
cli_exit cli_write_json(FILE *f, arw_status st, char *text, cli_error *err);

/* ---- output target ---- */

/* Where a report goes: stdout, or a file.  A new file, or a regular file
 * replaced with force, is written to a temporary file in the target's
 * directory and renamed into place at commit, so a failure leaves nothing
 * behind and a reader never sees half a report.  Without force an existing
 * path is refused, at open and again at commit (the final step links rather
 * than renames, so a file that appeared in the meantime is not overwritten).
 * With force, a symbolic link is followed (the file it names is replaced, the
 * link stays), and a device or FIFO is written directly (never replaced). */
typedef struct cli_output {
    FILE *stream;    /* where to write */
    char *path;      /* as the user gave it, for messages; NULL for stdout */
    char *target;    /* the file that commit puts in place */
    char *temp_path; /* NULL for stdout, direct writes, and after commit or discard */
    bool force;
} cli_output;

/* path NULL: stdout.  CLI_EXIT_USAGE for "", a directory, or an existing path
 * without force; CLI_EXIT_FAILURE when the file cannot be created. */
cli_exit cli_output_open(cli_output *out, const char *path, bool force, cli_error *err);
/* Flushes, checks for write errors, closes and puts the file in place.  For
 * stdout it does nothing: main() checks ferror and fclose once, at exit.
 * Releases out (on failure too, removing the temporary file). */
cli_exit cli_output_commit(cli_output *out, cli_error *err);
/* Closes and removes the temporary file, releases out.  Safe after commit and
 * on a zeroed cli_output. */
void cli_output_discard(cli_output *out);

#endif
