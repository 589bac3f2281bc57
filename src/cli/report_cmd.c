/*
 * cli/report_cmd.c - 'arwalloc report RESULT.json --output-dir DIR': a
 * requirement report rebuilt from a result.json alone; and the report that
 * 'arwalloc allocate --output-dir DIR' writes too (cli/report_out.h).
 */
#define _XOPEN_SOURCE 700 /* realpath, strdup, strndup */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <arwalloc/arwalloc.h>

#include "cli/args.h"
#include "cli/cli.h"
#include "cli/files.h"
#include "cli/outdir.h"
#include "cli/report_out.h"
#include "out/report_json.h"
#include "out/report_write.h"

#define PREFIX CLI_PROGRAM " report"
#define MAX_BYTES (64u * 1024u * 1024u)

static const char *const report_files[4] = {"result.json", "sigma.csv", "report.md", "report.html"};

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
    for (int i = 0; i < 4; i++)
        if (strcmp(name, report_files[i]) == 0)
            return true;
    return false;
}

const cli_outdir_kind cli_report_dir_kind = {
    "a report directory", "report.html, report.md, result.json and sigma.csv", is_report_file};

/* The four files into a new DIR, put in place. */
static cli_exit write_dir(const char *dir, bool force, char *const text[4], cli_outdir *od,
                          cli_error *err)
{
    cli_exit status = cli_outdir_open(od, dir, force, &cli_report_dir_kind, err);
    for (int i = 0; i < 4 && status == CLI_EXIT_OK; i++)
        status = cli_outdir_put(od, report_files[i], text[i], err);
    if (status == CLI_EXIT_OK)
        status = cli_outdir_commit(od, err);
    if (status != CLI_EXIT_OK)
        cli_outdir_discard(od);
    return status;
}

/* ---- building the report ---- */

typedef struct built {
    arw_mission **missions;
    arw_requirement_set **reqs; /* per mission (shared points to the same set) */
    arw_requirement_set *shared;
    arw__report_mission *info;
    size_t n;
    arw_report *content;
    arw_json_report_row *rows;
    char (*ids)[72];
} built;

static void built_free(built *b)
{
    for (size_t i = 0; i < b->n; i++) {
        if (b->reqs && b->reqs[i] != b->shared)
            arw_requirements_destroy(b->reqs[i]);
        if (b->missions)
            arw_mission_destroy(b->missions[i]);
    }
    arw_requirements_destroy(b->shared);
    free(b->missions);
    free(b->reqs);
    free(b->info);
    free(b->rows);
    free(b->ids);
    arw_report_destroy(b->content);
}

static cli_exit load(built *b, const arw_json_inputs *in, cli_error *err)
{
    char msg[512];
    size_t n = in->profile_count;
    b->missions = calloc(n, sizeof *b->missions);
    b->reqs = calloc(n, sizeof *b->reqs);
    b->info = calloc(n, sizeof *b->info);
    if (!b->missions || !b->reqs || !b->info) {
        cli_error_set(err, "out of memory");
        return CLI_EXIT_FAILURE;
    }
    if (in->requirements) {
        arw_status st = arw_requirements_parse(in->requirements->text, in->requirements->len,
                                               in->requirements->label, 0.0, &b->shared, msg, sizeof msg);
        if (st != ARW_OK) {
            cli_error_set(err, "%s", msg);
            return st == ARW_ERR_NO_MEMORY ? CLI_EXIT_FAILURE : CLI_EXIT_USAGE;
        }
    }
    for (size_t i = 0; i < n; i++) {
        const arw_json_input *p = &in->profiles[i];
        arw_status st = arw_mission_parse(p->text, p->len, p->label, p->base_dir, &b->missions[i], msg,
                                          sizeof msg);
        if (st != ARW_OK) {
            cli_error_set(err, "%s", msg);
            return st == ARW_ERR_NO_MEMORY ? CLI_EXIT_FAILURE : CLI_EXIT_USAGE;
        }
        b->n = i + 1;
        const arw_mission *m = b->missions[i];
        /* an attitude CSV recorded by digest must be the same bytes now */
        const char *now = arw_mission_attitude_csv_sha256(m);
        const char *was = p->csv_sha256 ? p->csv_sha256 : "";
        if (in->from_result && strcmp(was, now) != 0) {
            char q1[CLI_QUOTE_SIZE], q2[CLI_QUOTE_SIZE];
            const char *path = arw_mission_attitude_csv_path(m);
            if (!now[0] || !was[0])
                cli_error_set(err, "%s: $.inputs.profiles[%zu].attitude_csv: %s (allowed: the "
                                   "record that 'arwalloc allocate --output-dir' writes)",
                              p->label, i, now[0] ? "missing, but the profile reads an attitude CSV"
                                                  : "given, but the profile reads no attitude CSV");
            else
                cli_error_set(err, "%s: attitude CSV '%s': sha256 %.16s... is not the recorded %s...: "
                                   "the file changed after the report was made",
                              p->label, cli_quote(q1, path, strlen(path)), now,
                              cli_quote(q2, was, strlen(was) < 16 ? strlen(was) : 16));
            return CLI_EXIT_USAGE;
        }
        double dur = arw_mission_duration_s(m);
        if (b->shared) {
            st = arw_requirements_check_duration(b->shared, dur, in->requirements->label, msg, sizeof msg);
            b->reqs[i] = b->shared;
        } else {
            if (!arw_mission_requirements_json(m)) {
                cli_error_set(err, "%s: no requirements", p->label);
                return CLI_EXIT_USAGE;
            }
            st = arw_requirements_parse_mission(m, p->label, &b->reqs[i], msg, sizeof msg);
        }
        if (st != ARW_OK) {
            cli_error_set(err, "%s", msg);
            return st == ARW_ERR_NO_MEMORY ? CLI_EXIT_FAILURE : CLI_EXIT_USAGE;
        }
        const char *name = arw_mission_name(m);
        b->info[i] = (arw__report_mission){name[0] ? name : p->label, arw_mission_description(m),
                                           arw_mission_latitude_rad(m) / ARW_DEG_TO_RAD, dur / ARW_HOUR_S};
    }
    return CLI_EXIT_OK;
}

cli_exit cli_report_write(const arw_json_allocation *al, const arw_json_inputs *in, const char *source,
                          const char *dir, bool force, cli_outdir *od, cli_error *err)
{
    built b;
    memset(&b, 0, sizeof b);
    char *text[4] = {NULL, NULL, NULL, NULL};
    cli_exit status = load(&b, in, err);
    /* the allocation's rows must be the inputs' requirements, in order */
    size_t total = 0;
    for (size_t i = 0; status == CLI_EXIT_OK && i < b.n; i++)
        total += arw_requirements_count(b.reqs[i]);
    if (status == CLI_EXIT_OK && total != al->row_count) {
        cli_error_set(err, "%s: $.requirements: %zu rows, but the embedded inputs hold %zu requirements",
                      source, al->row_count, total);
        status = CLI_EXIT_USAGE;
    }
    if (status == CLI_EXIT_OK) {
        b.content = arw_report_create();
        b.rows = calloc(total ? total : 1, sizeof *b.rows);
        b.ids = calloc(total ? total : 1, sizeof *b.ids);
        if (!b.content || !b.rows || !b.ids) {
            cli_error_set(err, "out of memory");
            status = CLI_EXIT_FAILURE;
        }
    }
    for (size_t i = 0, k = 0; status == CLI_EXIT_OK && i < b.n; i++) {
        arw_earth e = arw_mission_earth(b.missions[i]);
        if (arw_report_add_mission(b.content, &e, arw_mission_latitude_rad(b.missions[i]),
                                   arw_mission_history(b.missions[i]), b.reqs[i]) != ARW_OK) {
            cli_error_set(err, "%s", arw_report_errmsg(b.content));
            status = CLI_EXIT_USAGE;
        }
        for (size_t j = 0; status == CLI_EXIT_OK && j < arw_requirements_count(b.reqs[i]); j++, k++) {
            const arw_requirement *q = arw_requirements_get(b.reqs[i], j);
            if (q->id[0])
                snprintf(b.ids[k], sizeof b.ids[k], "%s", q->id);
            else
                snprintf(b.ids[k], sizeof b.ids[k], "#%zu", j + 1);
            const arw_json_alloc_row *r = &al->rows[k];
            if (strcmp(r->id, b.ids[k]) != 0 || strcmp(r->profile, b.info[i].label) != 0) {
                char q1[CLI_QUOTE_SIZE], q2[CLI_QUOTE_SIZE];
                cli_error_set(err, "%s: $.requirements[%zu]: '%s' of profile '%s' is not the inputs' "
                              "requirement '%s' of '%s'", source, k, cli_quote(q1, r->id, strlen(r->id)),
                              cli_quote(q2, r->profile, strlen(r->profile)), b.ids[k], b.info[i].label);
                status = CLI_EXIT_USAGE;
            }
        }
    }
    double k[3];
    for (int i = 0; i < 3; i++)
        k[i] = al->arw_deg_per_sqrt_h[i] * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S;
    if (status == CLI_EXIT_OK && arw_report_run(b.content, k, 0) != ARW_OK) {
        cli_error_set(err, "%s", arw_report_errmsg(b.content));
        status = CLI_EXIT_FAILURE;
    }
    for (size_t j = 0; status == CLI_EXIT_OK && j < total; j++) {
        arw_report_row row;
        arw_report_requirement(b.content, j, &row);
        const arw_requirement *q = arw_requirements_get(b.reqs[row.mission], row.requirement);
        double u = q->limit_value / q->limit_si;
        arw_json_report_row *w = &b.rows[j];
        w->profile = b.info[row.mission].label;
        w->id = b.ids[j];
        w->unit = q->limit_unit;
        w->predicted = row.predicted_si * u;
        w->exact = row.exact_si * u;
        double mx = fmax(fabs(row.predicted_si), fabs(row.exact_si));
        w->relative_difference = mx > 0 ? fabs(row.predicted_si - row.exact_si) / mx : 0.0;
        w->worst_time_h = row.worst_time_s / ARW_HOUR_S;
        for (int i = 0; i < 3; i++) {
            w->share[i] = row.share[i];
            w->worse_predicted[i] = row.worse_si[i] * u;
            w->worse_time_h[i] = row.worse_time_s[i] / ARW_HOUR_S;
            w->worse_margin_percent[i] = row.worse_margin_percent[i];
            w->worse_linear_margin_percent[i] = row.worse_linear_margin_percent[i];
        }
    }
    arw_json_report rep = {ARW_REPORT_WORSE_FACTOR, total, b.rows};
    /* the inputs as written: each profile with its attitude CSV's digest */
    arw_json_input *pw = status == CLI_EXIT_OK ? calloc(b.n ? b.n : 1, sizeof *pw) : NULL;
    arw_json_inputs inw = *in;
    if (status == CLI_EXIT_OK && !pw) {
        cli_error_set(err, "out of memory");
        status = CLI_EXIT_FAILURE;
    }
    for (size_t i = 0; status == CLI_EXIT_OK && i < b.n; i++) {
        pw[i] = in->profiles[i];
        const char *path = arw_mission_attitude_csv_path(b.missions[i]);
        pw[i].csv_path = path[0] ? path : NULL;
        pw[i].csv_sha256 = path[0] ? arw_mission_attitude_csv_sha256(b.missions[i]) : NULL;
    }
    inw.profiles = pw;
    in = &inw;
    if (status == CLI_EXIT_OK) {
        char *json = NULL;
        arw_status st = arw_json_result_render(al, in, &rep, &json);
        if (st != ARW_OK) {
            cli_error_set(err, "cannot write result.json: %s", arw_status_to_string(st));
            status = CLI_EXIT_FAILURE;
        } else {
            /* a copy the writer can free() like the others, with a final newline */
            size_t n = strlen(json);
            text[0] = malloc(n + 2);
            if (text[0]) {
                memcpy(text[0], json, n);
                text[0][n] = '\n';
                text[0][n + 1] = '\0';
            }
            arw_json_free(json);
        }
    }
    if (status == CLI_EXIT_OK) {
        const arw_requirement_set *const *rs = (const arw_requirement_set *const *)b.reqs;
        arw__report_doc doc = {al, &rep, b.content, b.n, b.info, rs, in};
        text[1] = arw__report_csv(&doc);
        text[2] = arw__report_markdown(&doc);
        text[3] = arw__report_html(&doc);
        if (!text[0] || !text[1] || !text[2] || !text[3]) {
            cli_error_set(err, "out of memory writing the report");
            status = CLI_EXIT_FAILURE;
        }
    }
    if (status == CLI_EXIT_OK)
        status = write_dir(dir, force, text, od, err);
    for (int i = 0; i < 4; i++)
        free(text[i]);
    built_free(&b);
    free(pw);
    return status;
}

cli_exit cli_report_from_files(const arw_json_allocation *al, const char *const *profiles,
                               size_t n_profiles, const unsigned char *default_mission,
                               size_t default_len, const char *requirements_path,
                               const char *cost_path, const char *dir, bool force, cli_outdir *od,
                               cli_error *err)
{
    size_t n = n_profiles ? n_profiles : 1;
    arw_json_input *p = calloc(n, sizeof *p);
    char **texts = calloc(n + 2, sizeof *texts), **dirs = calloc(n, sizeof *dirs);
    arw_json_input req = {0}, cost = {0};
    cli_exit status = (p && texts && dirs) ? CLI_EXIT_OK : CLI_EXIT_FAILURE;
    if (status != CLI_EXIT_OK)
        cli_error_set(err, "out of memory");
    if (status == CLI_EXIT_OK && n_profiles == 0) {
        texts[0] = malloc(default_len + 1);
        if (!texts[0]) {
            cli_error_set(err, "out of memory");
            status = CLI_EXIT_FAILURE;
        } else {
            memcpy(texts[0], default_mission, default_len);
            texts[0][default_len] = '\0';
            p[0] = (arw_json_input){"default mission", texts[0], default_len, NULL, NULL, NULL};
        }
    }
    for (size_t i = 0; status == CLI_EXIT_OK && i < n_profiles; i++) {
        size_t len = 0;
        texts[i] = slurp(profiles[i], ARW_PROFILE_MAX_BYTES, &len, "", err);
        if (!texts[i]) {
            status = CLI_EXIT_USAGE;
            break;
        }
        /* a relative samples_csv is resolved against the profile's directory, by absolute path */
        char *sl = strrchr(profiles[i], '/');
        char *d = sl ? strndup(profiles[i], (size_t)(sl - profiles[i]) + (sl == profiles[i])) : strdup(".");
        dirs[i] = d ? realpath(d, NULL) : NULL;
        free(d);
        p[i] = (arw_json_input){profiles[i], texts[i], len, dirs[i], NULL, NULL};
    }
    const char *paths[2] = {requirements_path, cost_path};
    arw_json_input *slots[2] = {&req, &cost};
    static const char *const opts[2] = {"--requirements: ", "--cost: "};
    for (int j = 0; status == CLI_EXIT_OK && j < 2; j++) {
        if (!paths[j])
            continue;
        size_t len = 0;
        texts[n + (size_t)j] = slurp(paths[j], ARW_PROFILE_MAX_BYTES, &len, opts[j], err);
        if (!texts[n + (size_t)j]) {
            status = CLI_EXIT_USAGE;
            break;
        }
        *slots[j] = (arw_json_input){paths[j], texts[n + (size_t)j], len, NULL, NULL, NULL};
    }
    if (status == CLI_EXIT_OK) {
        arw_json_inputs in = {n, p, requirements_path ? &req : NULL, cost_path ? &cost : NULL, 0};
        status = cli_report_write(al, &in, "result.json", dir, force, od, err);
    }
    for (size_t i = 0; texts && i < n + 2; i++)
        free(texts[i]);
    for (size_t i = 0; dirs && i < n; i++)
        free(dirs[i]);
    free(texts);
    free(dirs);
    free(p);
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
          "'arwalloc allocate --output-dir DIR' (it embeds its inputs, whose SHA-256 is checked):\n"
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
    arw_json_result *res = NULL;
    if (status == CLI_EXIT_OK) {
        text = slurp(input, MAX_BYTES, &len, "", &err);
        if (!text)
            status = CLI_EXIT_USAGE;
    }
    if (status == CLI_EXIT_OK) {
        char msg[512];
        arw_status st = arw_json_result_parse(text, len, input, &res, msg, sizeof msg);
        if (st != ARW_OK) {
            cli_error_set(&err, "%s", msg);
            status = st == ARW_ERR_NO_MEMORY ? CLI_EXIT_FAILURE : CLI_EXIT_USAGE;
        }
    }
    cli_outdir od = {0};
    if (status == CLI_EXIT_OK)
        status = cli_report_write(&res->alloc, &res->inputs, input, dir, force, &od, &err);
    cli_outdir_done(&od);
    if (status != CLI_EXIT_OK)
        fprintf(stderr, PREFIX ": %s\n", err.msg);
    arw_json_result_free(res);
    free(text);
    return status;
}
