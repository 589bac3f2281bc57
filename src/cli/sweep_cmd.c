/*
 * cli/sweep_cmd.c - 'arwalloc sweep': what-if studies over profiles and a
 * grid of latitude, duration, heading and rotation (arwalloc/sweep.h), each
 * case allocated (least-cost ARW) or predicted (--arw), in parallel.
 *
 * parse options -> load profiles, requirements, cost (alloc_inputs) ->
 * arw_sweep -> table, CSV or JSON on stdout (or -o), and with --out DIR the
 * files sweep.csv, sweep.json and SVG charts.  Exit 0 when every case is
 * ok, 3 when some are infeasible and none failed, 1 when a case failed.
 */
#define _XOPEN_SOURCE 700 /* mkdtemp, fsync */

#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <arwalloc/arwalloc.h>
#include <arwalloc/sweep.h>

#include "cli/alloc_inputs.h"
#include "cli/args.h"
#include "cli/cli.h"
#include "out/json_out.h"
#include "out/sweep_out.h"
#include "out/svg.h"

#define PREFIX CLI_PROGRAM " sweep"
#define MAX_PROFILES ALLOC_MAX_PROFILES
#define MAX_TIME_H 1e5
#define MAX_THREADS 64
/* The allowed texts below state these limits. */
_Static_assert((int)ARW_MAX_LATITUDE_DEG == 89, "update the --latitude-deg text");
_Static_assert((int)ARW_ROTATION_MAX_RATE_DEG_PER_S == 1000, "update the rate text");

enum {
    OPT_LATITUDE, OPT_DURATION, OPT_HEADING, OPT_ROTATION, OPT_RATE, OPT_REQUIREMENTS,
    OPT_COST, OPT_ARW, OPT_THREADS, OPT_FORMAT, OPT_OUTPUT, OPT_OUT_DIR, OPT_FORCE, OPT_HELP,
    OPT_COUNT
};

static const cli_option_spec specs[OPT_COUNT] = {
    [OPT_LATITUDE] = {"--latitude-deg", NULL, true, "distinct latitudes, -89 to 89 deg"},
    [OPT_DURATION] = {"--duration-h", NULL, true, "distinct durations, 0 < duration <= 100000 h"},
    [OPT_HEADING] = {"--heading-deg", NULL, true, "distinct finite headings in deg"},
    [OPT_ROTATION] = {"--rotation", NULL, true, "on, off or on,off"},
    [OPT_RATE] = {"--rotation-rate-deg-per-s", NULL, true, "nonzero, -1000 to 1000 deg/s"},
    [OPT_REQUIREMENTS] = {"--requirements", NULL, true, "a requirements JSON file"},
    [OPT_COST] = {"--cost", NULL, true, "a cost model JSON file"},
    [OPT_ARW] = {"--arw", NULL, true, "ARW >= 0 deg/sqrt(h)"},
    [OPT_THREADS] = {"--threads", NULL, true, "1 to 64"},
    [OPT_FORMAT] = {"--format", NULL, true, "table, csv, json"},
    [OPT_OUTPUT] = {"-o", "--output", true, "a file name"},
    [OPT_OUT_DIR] = {"--out", NULL, true, "a directory name"},
    [OPT_FORCE] = {"--force", NULL, false, NULL},
    [OPT_HELP] = {"--help", "-h", false, NULL},
};

/* The grid parameters in case order, with their JSON/CSV keys. */
enum { G_LATITUDE, G_DURATION, G_HEADING, G_ROTATION, G_COUNT };
static const int grid_opt[G_COUNT] = {OPT_LATITUDE, OPT_DURATION, OPT_HEADING, OPT_ROTATION};
static const unsigned grid_bit[G_COUNT] = {ARW_SWEEP_LATITUDE, ARW_SWEEP_DURATION,
                                           ARW_SWEEP_HEADING, ARW_SWEEP_ROTATION};
static const char *const grid_key[G_COUNT] = {"latitude_deg", "duration_h", "heading_deg",
                                              "rotation"};
static const char *const grid_name[G_COUNT] = {"latitude", "duration", "heading", "rotation"};
static const char *const grid_label[G_COUNT] = {"latitude (deg)", "duration (h)",
                                                "heading (deg)", "rotation"};

typedef struct sweep_options {
    bool help, force, given[OPT_COUNT], predict;
    cli_format format;
    const char *profiles[MAX_PROFILES];
    size_t n_profiles;
    const char *requirements_path, *cost_path, *output_path, *out_dir;
    double *grid[G_COUNT]; /* user units: deg, h, deg, 0/1 */
    size_t n_grid[G_COUNT];
    double rotation_rate_deg_per_s;
    double arw_deg_per_sqrt_h[3];
    int threads;
    /* loaded */
    arw_mission *missions[MAX_PROFILES];
    arw_requirement_set *reqs[MAX_PROFILES];
    arw_requirement_set *shared_reqs;
    arw_cost_model *cost;
    size_t n_missions;
} sweep_options;

static void print_usage(FILE *f)
{
    fputs("Usage: arwalloc sweep [PROFILE.json ...] [grid options] [options]\n"
          "\n"
          "What-if studies: every profile (none: the built-in default mission) is a base\n"
          "mission; the grid options vary it, and every combination is a case.  Each case\n"
          "is allocated (least-cost ARW, as 'arwalloc allocate') or, with --arw, predicted\n"
          "with the given gyros.  Cases run in parallel; the output does not depend on\n"
          "the number of threads.\n"
          "\n"
          "Grid (comma-separated, distinct values, or ranges START:STEP:END such as\n"
          "0:10:80, mixed with values as in 0,5:5:20; each replaces the base's value):\n"
          "  --latitude-deg L1,L2,...     latitudes, -89 to 89 deg\n"
          "  --duration-h D1,D2,...       durations, h.  A held attitude is cut at the new\n"
          "                               end, or its last attitude holds on.  Requirement\n"
          "                               times equal to the base duration move to the new\n"
          "                               end; other times stay; windows are cut at the new\n"
          "                               end; an at_h time beyond it, or a window starting\n"
          "                               at or after it, makes that case an error\n"
          "  --heading-deg H1,H2,...      the vehicle's heading at time 0, deg (the history\n"
          "                               turns with it; a rotation's base heading)\n"
          "  --rotation on,off            on: the base's rotation, or continuous rotation\n"
          "                               about body z from a constant base attitude; off:\n"
          "                               a rotating base stays at its base attitude\n"
          "  --rotation-rate-deg-per-s R  the rate of that default rotation (default 6)\n"
          "\n"
          "Options (each also as --option=value):\n"
          "  --requirements FILE   requirements for every profile (instead of theirs)\n"
          "  --cost FILE           the cost model (instead of the first profile's)\n"
          "  --arw KX,KY,KZ        predict with these gyros (deg/sqrt(h)) instead of\n"
          "                        allocating: each requirement's value and margin\n"
          "  --threads N           threads, 1 to 64 (default: OMP_NUM_THREADS or the cores)\n"
          "  --format F            table (default), csv or json, on stdout or -o\n"
          "  -o, --output FILE     write that to FILE (atomically) instead of stdout\n"
          "  --out DIR             also write DIR/sweep.csv, DIR/sweep.json and SVG charts\n"
          "                        (a new DIR appears complete or not at all)\n"
          "  --force               allow -o to replace FILE, --out to replace these files\n"
          "  -h, --help            show this help\n"
          "\n"
          "JSON: {\"cases\": [{\"latitude_deg\", \"duration_h\", \"heading_deg\", \"rotation\",\n"
          "\"profile\" (the swept ones), \"status\", \"feasible\", \"error\",\n"
          "\"arw_deg_per_sqrt_h\": {\"x\", \"y\", \"z\"}, \"cost\", \"requirements\": [...]}]}.\n"
          "\n"
          "Exit status: 0 every case ok, 1 a case failed (its row says why) or a runtime\n"
          "failure, 2 bad command line or input (nothing written), 3 some case infeasible\n"
          "(or, with --arw, missing a limit) and none failed.\n",
          f);
}

static cli_exit check_distinct(const cli_option_spec *spec, const double *v, size_t n,
                               cli_error *err)
{
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < i; j++)
            if (v[i] == v[j]) {
                cli_error_set(err, "%s: %.10g is given twice (allowed: %s)", spec->name, v[i],
                              spec->allowed);
                return CLI_EXIT_USAGE;
            }
    return CLI_EXIT_OK;
}

static cli_exit parse_rotation(sweep_options *o, const char *value, cli_error *err)
{
    const cli_option_spec *spec = &specs[OPT_ROTATION];
    char q[CLI_QUOTE_SIZE];
    size_t n = 1;
    for (const char *p = value; *p; p++)
        n += *p == ',';
    o->grid[G_ROTATION] = malloc(n * sizeof(double));
    if (!o->grid[G_ROTATION]) {
        cli_error_set(err, "out of memory");
        return CLI_EXIT_FAILURE;
    }
    const char *item = value;
    for (size_t k = 0; k < n; k++) {
        size_t len = strcspn(item, ",");
        double v;
        if (len == 2 && strncmp(item, "on", 2) == 0)
            v = 1.0;
        else if (len == 3 && strncmp(item, "off", 3) == 0)
            v = 0.0;
        else {
            if (len == 0)
                cli_error_set(err, "%s: empty value in '%s' (allowed: %s)", spec->name,
                              cli_quote(q, value, strlen(value)), spec->allowed);
            else
                cli_error_set(err, "%s: '%s' is not on or off (allowed: %s)", spec->name,
                              cli_quote(q, item, len), spec->allowed);
            return CLI_EXIT_USAGE;
        }
        for (size_t j = 0; j < k; j++)
            if (o->grid[G_ROTATION][j] == v) {
                cli_error_set(err, "%s: %s is given twice (allowed: %s)", spec->name,
                              v != 0.0 ? "on" : "off", spec->allowed);
                return CLI_EXIT_USAGE;
            }
        o->grid[G_ROTATION][k] = v;
        item += len + 1;
    }
    o->n_grid[G_ROTATION] = n;
    return CLI_EXIT_OK;
}

static cli_exit take_option(void *ctx, int opt, const char *value, cli_error *err)
{
    sweep_options *o = ctx;
    cli_exit once = cli_set_once(o->given, specs, opt, err);
    if (once != CLI_EXIT_OK)
        return once;
    char q[CLI_QUOTE_SIZE];
    const cli_option_spec *spec = &specs[opt];
    static const cli_range rate = {-ARW_ROTATION_MAX_RATE_DEG_PER_S,
                                   ARW_ROTATION_MAX_RATE_DEG_PER_S, false};
    static const cli_range arw = {0.0, HUGE_VAL, false};
    static const cli_range threads = {1.0, MAX_THREADS, false};
    cli_exit st = CLI_EXIT_OK;
    size_t n = 0;
    double x = 0.0;
    switch (opt) {
    case OPT_LATITUDE:
    case OPT_DURATION:
    case OPT_HEADING: {
        static const cli_range ranges[3] = {
            {-ARW_MAX_LATITUDE_DEG, ARW_MAX_LATITUDE_DEG, false}, {0.0, MAX_TIME_H, true},
            {-HUGE_VAL, HUGE_VAL, false}};
        static const char *const what[3] = {"L1,L2,... in deg", "D1,D2,... in h",
                                            "H1,H2,... in deg"};
        int g = opt == OPT_LATITUDE ? G_LATITUDE : opt == OPT_DURATION ? G_DURATION : G_HEADING;
        st = cli_parse_grid_list(spec, value, ranges[g], what[g], &o->grid[g], &o->n_grid[g], err);
        if (st == CLI_EXIT_OK)
            st = check_distinct(spec, o->grid[g], o->n_grid[g], err);
        return st;
    }
    case OPT_ROTATION:
        return parse_rotation(o, value, err);
    case OPT_RATE:
        st = cli_parse_number(spec, value, rate, &o->rotation_rate_deg_per_s, err);
        if (st == CLI_EXIT_OK && o->rotation_rate_deg_per_s == 0.0) {
            cli_error_set(err, "%s: 0 is out of range (allowed: %s)", spec->name, spec->allowed);
            st = CLI_EXIT_USAGE;
        }
        return st;
    case OPT_REQUIREMENTS: o->requirements_path = value; return CLI_EXIT_OK;
    case OPT_COST: o->cost_path = value; return CLI_EXIT_OK;
    case OPT_ARW:
        o->predict = true;
        return cli_parse_number_list(spec, value, arw, 3, "KX,KY,KZ in deg/sqrt(h)",
                                     o->arw_deg_per_sqrt_h, NULL, &n, err);
    case OPT_THREADS:
        st = cli_parse_number(spec, value, threads, &x, err);
        if (st == CLI_EXIT_OK && x != floor(x)) {
            cli_error_set(err, "%s: %s is not a whole number (allowed: %s)", spec->name,
                          cli_quote(q, value, strlen(value)), spec->allowed);
            st = CLI_EXIT_USAGE;
        }
        o->threads = (int)x;
        return st;
    case OPT_FORMAT:
        return cli_parse_format(spec, value, true, &o->format, err);
    case OPT_OUTPUT: o->output_path = value; return CLI_EXIT_OK;
    case OPT_OUT_DIR: o->out_dir = value; return CLI_EXIT_OK;
    case OPT_FORCE: o->force = true; return CLI_EXIT_OK;
    default: return CLI_EXIT_OK;
    }
}

static cli_exit take_profile(void *ctx, const char *value, cli_error *err)
{
    sweep_options *o = ctx;
    return alloc_inputs_add_profile(o->profiles, &o->n_profiles, value, err);
}

static const cli_parser parser = {specs, OPT_COUNT, OPT_HELP, PREFIX " --help", take_option,
                                  take_profile};

static cli_exit parse_options(int argc, char **argv, sweep_options *o, cli_error *err)
{
    memset(o, 0, sizeof *o);
    o->rotation_rate_deg_per_s = ARW_SWEEP_DEFAULT_ROTATION_RATE_DEG_PER_S;
    cli_exit st = cli_args_parse(&parser, argc, argv, o, &o->help, err);
    if (st != CLI_EXIT_OK || o->help)
        return st;
    if (o->given[OPT_ARW] && o->given[OPT_COST]) {
        cli_error_set(err, "--arw conflicts with --cost (--arw predicts with the given gyros, "
                      "--cost allocates)");
        return CLI_EXIT_USAGE;
    }
    if (o->given[OPT_RATE] && !o->given[OPT_ROTATION]) {
        cli_error_set(err, "--rotation-rate-deg-per-s needs --rotation (it sets the rotation "
                      "that 'on' gives a base with a constant attitude)");
        return CLI_EXIT_USAGE;
    }
    size_t n = o->n_profiles ? o->n_profiles : 1;
    for (int g = 0; g < G_COUNT; g++) {
        size_t k = o->grid[g] ? o->n_grid[g] : 1;
        if (k > ARW_SWEEP_MAX_CASES / n) {
            cli_error_set(err, "%s: the sweep would have more than %u cases (allowed: at most %u)",
                          specs[grid_opt[g]].name, ARW_SWEEP_MAX_CASES, ARW_SWEEP_MAX_CASES);
            return CLI_EXIT_USAGE;
        }
        n *= k;
    }
    return CLI_EXIT_OK;
}

/* ---- the output directory ---- */

/* --out DIR: refused when it exists without --force, or is not a directory. */
static cli_exit check_out_dir(const sweep_options *o, cli_error *err)
{
    char q[CLI_QUOTE_SIZE];
    struct stat st;
    const char *d = o->out_dir;
    if (!d)
        return CLI_EXIT_OK;
    if (d[0] == '\0') {
        cli_error_set(err, "--out: '' is not a directory name (allowed: %s)", specs[OPT_OUT_DIR].allowed);
        return CLI_EXIT_USAGE;
    }
    if (stat(d, &st) == 0) {
        if (!S_ISDIR(st.st_mode)) {
            cli_error_set(err, "--out: '%s' exists and is not a directory (allowed: %s)",
                          cli_quote(q, d, strlen(d)), specs[OPT_OUT_DIR].allowed);
            return CLI_EXIT_USAGE;
        }
        if (!o->force) {
            cli_error_set(err, "--out: '%s' already exists (use --force to replace the sweep "
                          "files in it)", cli_quote(q, d, strlen(d)));
            return CLI_EXIT_USAGE;
        }
    } else if (lstat(d, &st) == 0) {
        cli_error_set(err, "--out: '%s' is a dangling link (allowed: %s)", cli_quote(q, d, strlen(d)),
                      specs[OPT_OUT_DIR].allowed);
        return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}

/* ---- results, in output units ---- */

typedef struct results {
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
} results;

static void free_results(results *r)
{
    free(r->cases);
    free(r->reqs);
    free(r->ids);
    free(r->id_offset);
    free(r->errors);
    free(r->min_margin);
    free(r->worst_id);
    memset(r, 0, sizeof *r);
}

static const arw_requirement_set *base_reqs(const sweep_options *o, size_t b)
{
    return o->shared_reqs ? o->shared_reqs : o->reqs[b];
}

static const char *base_label(const sweep_options *o, size_t b)
{
    return o->n_profiles ? o->profiles[b] : "default mission";
}

static cli_exit collect(const sweep_options *o, const arw_sweep *sw, results *r, cli_error *err)
{
    memset(r, 0, sizeof *r);
    size_t n = arw_sweep_case_count(sw), total = 0, n_ids = 0;
    for (size_t b = 0; b < o->n_missions; b++)
        n_ids += arw_requirements_count(base_reqs(o, b));
    for (size_t k = 0; k < n; k++) {
        arw_sweep_case c;
        arw_sweep_get_case(sw, k, &c);
        total += c.requirement_count;
    }
    r->n = n;
    r->cases = calloc(n ? n : 1, sizeof *r->cases);
    r->reqs = calloc(total ? total : 1, sizeof *r->reqs);
    r->ids = calloc(n_ids ? n_ids : 1, sizeof *r->ids);
    r->id_offset = calloc(o->n_missions, sizeof *r->id_offset);
    r->errors = calloc(n ? n : 1, sizeof *r->errors);
    r->min_margin = calloc(n ? n : 1, sizeof *r->min_margin);
    r->worst_id = calloc(n ? n : 1, sizeof *r->worst_id);
    if (!r->cases || !r->reqs || !r->ids || !r->id_offset || !r->errors || !r->min_margin ||
        !r->worst_id) {
        free_results(r);
        cli_error_set(err, "out of memory");
        return CLI_EXIT_FAILURE;
    }
    size_t id = 0;
    for (size_t b = 0; b < o->n_missions; b++) {
        r->id_offset[b] = id;
        const arw_requirement_set *rs = base_reqs(o, b);
        for (size_t j = 0; j < arw_requirements_count(rs); j++, id++) {
            const arw_requirement *q = arw_requirements_get(rs, j);
            if (q->id[0])
                snprintf(r->ids[id], sizeof r->ids[id], "%s", q->id);
            else
                snprintf(r->ids[id], sizeof r->ids[id], "#%zu", j + 1);
        }
    }
    if (o->n_profiles > 1)
        r->parameters[r->n_parameters++] = "profile";
    for (int g = 0; g < G_COUNT; g++)
        if (o->grid[g])
            r->parameters[r->n_parameters++] = grid_key[g];
    size_t used = 0;
    r->first_error = n;
    for (size_t k = 0; k < n; k++) {
        arw_sweep_case c;
        arw_sweep_get_case(sw, k, &c);
        arw_json_sweep_case *jc = &r->cases[k];
        jc->profile = o->n_profiles > 1 ? o->profiles[c.base] : NULL;
        jc->has_latitude = (c.point.set & ARW_SWEEP_LATITUDE) != 0;
        jc->has_duration = (c.point.set & ARW_SWEEP_DURATION) != 0;
        jc->has_heading = (c.point.set & ARW_SWEEP_HEADING) != 0;
        jc->has_rotation = (c.point.set & ARW_SWEEP_ROTATION) != 0;
        /* the values as the user gave them */
        size_t rest = k % (n / o->n_missions), idx[G_COUNT];
        for (int g = G_COUNT - 1; g >= 0; g--) {
            size_t m = o->grid[g] ? o->n_grid[g] : 1;
            idx[g] = rest % m;
            rest /= m;
        }
        if (jc->has_latitude)
            jc->latitude_deg = o->grid[G_LATITUDE][idx[G_LATITUDE]];
        if (jc->has_duration)
            jc->duration_h = o->grid[G_DURATION][idx[G_DURATION]];
        if (jc->has_heading)
            jc->heading_deg = o->grid[G_HEADING][idx[G_HEADING]];
        if (jc->has_rotation)
            jc->rotation = o->grid[G_ROTATION][idx[G_ROTATION]] != 0.0;
        jc->status = arw_sweep_outcome_name(c.outcome);
        jc->feasible = c.outcome == ARW_SWEEP_OK;
        r->min_margin[k] = NAN;
        if (c.outcome == ARW_SWEEP_ERROR) {
            snprintf(r->errors[k], sizeof r->errors[k], "%s", c.message);
            jc->error = r->errors[k];
            for (int i = 0; i < 3; i++)
                jc->arw_deg_per_sqrt_h[i] = NAN;
            jc->cost = NAN;
            r->n_error++;
            if (r->first_error == n)
                r->first_error = k;
            continue;
        }
        if (c.outcome == ARW_SWEEP_OK)
            r->n_ok++;
        else
            r->n_infeasible++;
        for (int i = 0; i < 3; i++)
            jc->arw_deg_per_sqrt_h[i] = c.arw_rad_per_sqrt_s[i] / ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S;
        jc->cost = c.cost;
        jc->requirement_count = c.requirement_count;
        jc->requirements = r->reqs + used;
        const arw_requirement_set *rs = base_reqs(o, c.base);
        bool feasible_alloc = !o->predict && c.outcome == ARW_SWEEP_OK;
        for (size_t j = 0; j < c.requirement_count; j++) {
            arw_alloc_requirement a;
            arw_sweep_case_requirement(sw, k, j, &a);
            const arw_requirement *q = arw_requirements_get(rs, j);
            double to_unit = q->limit_value / q->limit_si;
            /* an infeasible allocation reports the best achievable values */
            double v = (!o->predict && !feasible_alloc) ? a.best_si : a.predicted_si;
            arw_json_sweep_req *jr = &r->reqs[used++];
            *jr = (arw_json_sweep_req){
                .id = r->ids[r->id_offset[c.base] + j], .quantity = arw_quantity_name(q->quantity),
                .statistic = q->statistic.name, .unit = q->limit_unit, .limit = q->limit_value,
                .predicted = v * to_unit, .margin_percent = 100.0 * (q->limit_si - v) / q->limit_si,
                .worst_time_h = a.worst_time_s / ARW_HOUR_S, .binding = a.binding != 0};
            if (!(jr->margin_percent >= r->min_margin[k])) {
                r->min_margin[k] = jr->margin_percent;
                r->worst_id[k] = jr->id;
            }
        }
    }
    return CLI_EXIT_OK;
}

/* ---- table and CSV ---- */

static void csv_field(FILE *f, const char *s)
{
    if (strpbrk(s, ",\"\n\r") == NULL) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static void csv_number(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
}

static void write_csv(FILE *f, const results *r)
{
    for (size_t i = 0; i < r->n_parameters; i++)
        fprintf(f, "%s,", r->parameters[i]);
    fputs("status,feasible,arw_x_deg_per_sqrt_h,arw_y_deg_per_sqrt_h,arw_z_deg_per_sqrt_h,cost,"
          "min_margin_percent,worst_requirement,error\n", f);
    for (size_t k = 0; k < r->n; k++) {
        const arw_json_sweep_case *c = &r->cases[k];
        if (c->profile) {
            csv_field(f, c->profile);
            fputc(',', f);
        }
        if (c->has_latitude)
            fprintf(f, "%.17g,", c->latitude_deg);
        if (c->has_duration)
            fprintf(f, "%.17g,", c->duration_h);
        if (c->has_heading)
            fprintf(f, "%.17g,", c->heading_deg);
        if (c->has_rotation)
            fprintf(f, "%s,", c->rotation ? "on" : "off");
        fprintf(f, "%s,%s,", c->status, c->feasible ? "true" : "false");
        for (int i = 0; i < 3; i++) {
            csv_number(f, c->arw_deg_per_sqrt_h[i]);
            fputc(',', f);
        }
        csv_number(f, c->cost);
        fputc(',', f);
        csv_number(f, r->min_margin[k]);
        fputc(',', f);
        csv_field(f, r->worst_id[k] ? r->worst_id[k] : "");
        fputc(',', f);
        csv_field(f, c->error ? c->error : "");
        fputc('\n', f);
    }
}

static void write_table(FILE *f, const sweep_options *o, const results *r)
{
    fprintf(f, "# arwalloc %s sweep: %s, %zu case%s\n", arw_version(),
            o->predict ? "requirements predicted with the given gyros (closed model)"
                       : "least-cost gyro ARW per case (closed model, exact post-check)",
            r->n, r->n == 1 ? "" : "s");
    for (size_t b = 0; b < o->n_missions; b++) {
        const char *name = arw_mission_name(o->missions[b]);
        fprintf(f, "# base:      %s%s%s%s (%.10g deg, %.10g h)\n", base_label(o, b),
                name[0] ? " (" : "", name, name[0] ? ")" : "",
                arw_mission_latitude_rad(o->missions[b]) / ARW_DEG_TO_RAD,
                arw_mission_duration_s(o->missions[b]) / ARW_HOUR_S);
    }
    if (o->predict)
        fprintf(f, "# gyros:     x %.10g, y %.10g, z %.10g deg/sqrt(h)\n", o->arw_deg_per_sqrt_h[0],
                o->arw_deg_per_sqrt_h[1], o->arw_deg_per_sqrt_h[2]);
    fprintf(f, "# result:    %zu ok, %zu infeasible, %zu failed\n#\n", r->n_ok, r->n_infeasible,
            r->n_error);
    if (o->n_profiles > 1)
        fprintf(f, "%-24s ", "profile");
    static const char *const head[G_COUNT] = {"lat[deg]", "dur[h]", "hdg[deg]", "rotation"};
    for (int g = 0; g < G_COUNT; g++)
        if (o->grid[g])
            fprintf(f, "%10s ", head[g]);
    fprintf(f, "%-10s %12s %12s %12s %12s %10s  %s\n", "status", "ARW x", "ARW y", "ARW z",
            "cost", "margin[%]", "worst requirement / error");
    for (size_t k = 0; k < r->n; k++) {
        const arw_json_sweep_case *c = &r->cases[k];
        if (c->profile)
            fprintf(f, "%-24s ", c->profile);
        if (c->has_latitude)
            fprintf(f, "%10.6g ", c->latitude_deg);
        if (c->has_duration)
            fprintf(f, "%10.6g ", c->duration_h);
        if (c->has_heading)
            fprintf(f, "%10.6g ", c->heading_deg);
        if (c->has_rotation)
            fprintf(f, "%10s ", c->rotation ? "on" : "off");
        fprintf(f, "%-10s", c->status);
        if (c->error) {
            fprintf(f, " %12s %12s %12s %12s %10s  %s\n", "-", "-", "-", "-", "-", c->error);
            continue;
        }
        for (int i = 0; i < 3; i++)
            fprintf(f, " %12.6g", c->arw_deg_per_sqrt_h[i]);
        if (isfinite(c->cost))
            fprintf(f, " %12.6g", c->cost);
        else
            fprintf(f, " %12s", "-");
        /* three decimals of a percent, as allocate prints them: a binding
         * limit's round-off (1e-14 %) prints as 0.000, not as -0.000 */
        double margin = fabs(r->min_margin[k]) < 5e-4 ? 0.0 : r->min_margin[k];
        fprintf(f, " %10.3f  %s\n", margin, r->worst_id[k] ? r->worst_id[k] : "");
    }
    fputs("# ARW in deg/sqrt(h); margin: the smallest of 100 (limit - value) / limit\n", f);
}

/* ---- charts ---- */

typedef struct chart {
    char name[64];
    char *svg;
} chart;

#define MAX_CHARTS 8

/* The numeric grid parameters swept (latitude, duration, heading). */
static size_t numeric_params(const sweep_options *o, int g[3])
{
    size_t n = 0;
    for (int i = G_LATITUDE; i <= G_HEADING; i++)
        if (o->grid[i])
            g[n++] = i;
    return n;
}

/* The value plotted for case k: an axis's ARW, or (predict) the margin of
 * requirement j. */
static double plotted(const sweep_options *o, const results *r, size_t k, size_t series)
{
    const arw_json_sweep_case *c = &r->cases[k];
    if (c->error)
        return NAN;
    if (o->predict)
        return series < c->requirement_count ? c->requirements[series].margin_percent : NAN;
    return c->arw_deg_per_sqrt_h[series];
}

static int cmp_index_by_value(const double *v, size_t a, size_t b)
{
    return v[a] < v[b] ? -1 : v[a] > v[b];
}

/* order[i]: the index of the i-th smallest of v[0..n) (n is small). */
static void sort_order(const double *v, size_t n, size_t *order)
{
    for (size_t i = 0; i < n; i++)
        order[i] = i;
    for (size_t i = 1; i < n; i++)
        for (size_t j = i; j > 0 && cmp_index_by_value(v, order[j - 1], order[j]) > 0; j--) {
            size_t t = order[j];
            order[j] = order[j - 1];
            order[j - 1] = t;
        }
}

/* Case index of (base, grid indices). */
static size_t case_index(const sweep_options *o, size_t base, const size_t idx[G_COUNT])
{
    size_t k = base;
    for (int g = 0; g < G_COUNT; g++)
        k = k * (o->grid[g] ? o->n_grid[g] : 1) + idx[g];
    return k;
}

static cli_exit make_charts(const sweep_options *o, const results *r, chart *charts,
                            size_t *n_charts, cli_error *err)
{
    int g[3];
    size_t np = numeric_params(o, g);
    *n_charts = 0;
    size_t n_series_per_group = 3;
    if (o->predict) {
        /* one series per requirement: only when every base has the same count */
        n_series_per_group = arw_requirements_count(base_reqs(o, 0));
        for (size_t b = 1; b < o->n_missions; b++)
            if (arw_requirements_count(base_reqs(o, b)) != n_series_per_group)
                return CLI_EXIT_OK;
    }
    size_t n_rot = o->grid[G_ROTATION] ? o->n_grid[G_ROTATION] : 1;
    size_t groups = o->n_missions * n_rot;
    if (np == 1) {
        int p = g[0];
        size_t nx = o->n_grid[p], m = n_series_per_group * groups;
        size_t *order = malloc(nx * sizeof *order);
        double *xs = malloc(nx * sizeof *xs), *ys = malloc(m * nx * sizeof *ys);
        arw__svg_series *series = calloc(m, sizeof *series);
        char (*labels)[128] = calloc(m, sizeof *labels);
        cli_exit st = CLI_EXIT_OK;
        if (!order || !xs || !ys || !series || !labels) {
            st = CLI_EXIT_FAILURE;
            goto line_done;
        }
        sort_order(o->grid[p], nx, order);
        for (size_t i = 0; i < nx; i++)
            xs[i] = o->grid[p][order[i]];
        for (size_t b = 0; b < o->n_missions; b++)
            for (size_t ir = 0; ir < n_rot; ir++)
                for (size_t s = 0; s < n_series_per_group; s++) {
                    size_t grp = b * n_rot + ir, si = grp * n_series_per_group + s;
                    for (size_t i = 0; i < nx; i++) {
                        size_t idx[G_COUNT] = {0, 0, 0, ir};
                        idx[p] = order[i];
                        ys[si * nx + i] = plotted(o, r, case_index(o, b, idx), s);
                    }
                    const char *what = o->predict ? r->ids[r->id_offset[b] + s]
                                                  : (const char *[]){"x", "y", "z"}[s];
                    int len = snprintf(labels[si], sizeof labels[si], "%s", what);
                    if (o->n_missions > 1)
                        len += snprintf(labels[si] + len, sizeof labels[si] - (size_t)len, ", %s",
                                        base_label(o, b));
                    if (o->grid[G_ROTATION])
                        snprintf(labels[si] + len, sizeof labels[si] - (size_t)len, ", rotation %s",
                                 o->grid[G_ROTATION][ir] != 0.0 ? "on" : "off");
                    series[si] = (arw__svg_series){.label = labels[si], .x = xs,
                                                   .y = ys + si * nx, .n = nx,
                                                   .style = (arw__svg_style)(grp % 2),
                                                   .color = (int)si};
                }
        char title[128];
        snprintf(title, sizeof title, "%s against %s",
                 o->predict ? "requirement margin" : "required gyro ARW", grid_name[p]);
        arw__svg_hline zero = {0.0, "limit"};
        arw__svg_plot plot = {.title = title, .x_label = grid_label[p],
                              .y_label = o->predict ? "margin (%)" : "ARW (deg/sqrt(h))",
                              .series = series, .n_series = m,
                              .hlines = o->predict ? &zero : NULL, .n_hlines = o->predict ? 1 : 0,
                              .y_from_zero = true};
        charts[0].svg = arw__svg_render_plot(&plot);
        if (!charts[0].svg)
            st = CLI_EXIT_FAILURE;
        else {
            snprintf(charts[0].name, sizeof charts[0].name, "%s_vs_%s.svg",
                     o->predict ? "margin" : "arw", grid_key[p]);
            *n_charts = 1;
        }
    line_done:
        free(order);
        free(xs);
        free(ys);
        free(series);
        free(labels);
        if (st != CLI_EXIT_OK)
            cli_error_set(err, "out of memory (charts)");
        return st;
    }
    if (np == 2 && groups == 1) {
        int px = g[0], py = g[1];
        size_t nx = o->n_grid[px], ny = o->n_grid[py];
        size_t *ox = malloc(nx * sizeof *ox), *oy = malloc(ny * sizeof *oy);
        double *xs = malloc(nx * sizeof *xs), *ys = malloc(ny * sizeof *ys);
        double *z = malloc(nx * ny * sizeof *z);
        cli_exit st = CLI_EXIT_OK;
        if (!ox || !oy || !xs || !ys || !z) {
            st = CLI_EXIT_FAILURE;
            goto heat_done;
        }
        sort_order(o->grid[px], nx, ox);
        sort_order(o->grid[py], ny, oy);
        for (size_t i = 0; i < nx; i++)
            xs[i] = o->grid[px][ox[i]];
        for (size_t i = 0; i < ny; i++)
            ys[i] = o->grid[py][oy[i]];
        /* allocation: the ARW of each axis, the cost, and which requirement
         * binds (its number in the base's list); predict: the margin */
        size_t maps = o->predict ? 1 : 5;
        const char *mission = base_label(o, 0);
        size_t id0 = r->id_offset[0], nreq = arw_requirements_count(base_reqs(o, 0));
        for (size_t s = 0; s < maps && st == CLI_EXIT_OK; s++) {
            double lo = INFINITY, hi = 0.0;
            for (size_t iy = 0; iy < ny; iy++)
                for (size_t ix = 0; ix < nx; ix++) {
                    size_t idx[G_COUNT] = {0, 0, 0, 0};
                    idx[px] = ox[ix];
                    idx[py] = oy[iy];
                    size_t k = case_index(o, 0, idx);
                    double v;
                    if (o->predict)
                        v = r->min_margin[k];
                    else if (s < 3)
                        v = plotted(o, r, k, s);
                    else if (s == 3)
                        v = r->cases[k].error ? NAN : r->cases[k].cost;
                    else
                        v = r->cases[k].error || !r->worst_id[k]
                                ? NAN
                                : (double)((size_t)(r->worst_id[k] - r->ids[id0]) / sizeof r->ids[0] + 1);
                    z[iy * nx + ix] = v;
                    if (v > 0.0 && isfinite(v)) {
                        lo = fmin(lo, v);
                        hi = fmax(hi, v);
                    }
                }
            char title[160], zl[160];
            if (o->predict) {
                snprintf(title, sizeof title, "smallest requirement margin: %s", mission);
                snprintf(zl, sizeof zl, "margin (%%)");
            } else if (s < 3) {
                snprintf(title, sizeof title, "required %c-gyro ARW: %s", "xyz"[s], mission);
                snprintf(zl, sizeof zl, "ARW %c (deg/sqrt(h))", "xyz"[s]);
            } else if (s == 3) {
                snprintf(title, sizeof title, "least cost: %s", mission);
                snprintf(zl, sizeof zl, "cost");
            } else {
                snprintf(title, sizeof title, "the requirement with the least margin: %s", mission);
                int len = snprintf(zl, sizeof zl, "requirement:");
                for (size_t j = 0; j < nreq && len > 0 && (size_t)len < sizeof zl; j++)
                    len += snprintf(zl + len, sizeof zl - (size_t)len, "%s %zu %s", j ? "," : "",
                                    j + 1, r->ids[id0 + j]);
            }
            /* a log colour scale when the map spans more than a factor of 10 */
            bool log_z = !o->predict && s < 4 && hi > 10.0 * lo;
            arw__svg_heatmap hm = {.title = title, .x_label = grid_label[px],
                                   .y_label = grid_label[py], .z_label = zl, .x = xs, .nx = nx,
                                   .y = ys, .ny = ny, .z = z, .log_z = log_z};
            charts[*n_charts].svg = arw__svg_render_heatmap(&hm);
            if (!charts[*n_charts].svg) {
                st = CLI_EXIT_FAILURE;
                break;
            }
            if (o->predict)
                snprintf(charts[*n_charts].name, sizeof charts[0].name, "margin_%s_%s.svg",
                         grid_key[px], grid_key[py]);
            else if (s < 3)
                snprintf(charts[*n_charts].name, sizeof charts[0].name, "arw_%c_%s_%s.svg",
                         "xyz"[s], grid_key[px], grid_key[py]);
            else
                snprintf(charts[*n_charts].name, sizeof charts[0].name, "%s_%s_%s.svg",
                         s == 3 ? "cost" : "binding", grid_key[px], grid_key[py]);
            (*n_charts)++;
        }
    heat_done:
        free(ox);
        free(oy);
        free(xs);
        free(ys);
        free(z);
        if (st != CLI_EXIT_OK)
            cli_error_set(err, "out of memory (charts)");
        return st;
    }
    return CLI_EXIT_OK; /* no chart for this shape of sweep (docs/sweeps.md) */
}

/* ---- writing ---- */

/* DIR/name, malloc'd. */
static char *join(const char *dir, const char *name)
{
    size_t a = strlen(dir), b = strlen(name);
    char *p = malloc(a + b + 2);
    if (p) {
        memcpy(p, dir, a);
        p[a] = '/';
        memcpy(p + a + 1, name, b + 1);
    }
    return p;
}

/* Writes every file into dir (temporary files, renamed at the end). */
static cli_exit write_files(const char *dir, bool force, const char *const *names,
                            const char *const *texts, const results *r, size_t n, cli_error *err)
{
    cli_output outs[2 + MAX_CHARTS];
    cli_exit st = CLI_EXIT_OK;
    size_t opened = 0;
    memset(outs, 0, sizeof outs);
    for (size_t i = 0; i < n && st == CLI_EXIT_OK; i++) {
        char *path = join(dir, names[i]);
        if (!path) {
            cli_error_set(err, "out of memory");
            st = CLI_EXIT_FAILURE;
            break;
        }
        st = cli_output_open(&outs[i], path, force, err);
        free(path);
        if (st != CLI_EXIT_OK)
            break;
        opened = i + 1;
        if (texts[i])
            fputs(texts[i], outs[i].stream);
        else
            write_csv(outs[i].stream, r);
    }
    for (size_t i = 0; i < opened && st == CLI_EXIT_OK; i++)
        st = cli_output_commit(&outs[i], err);
    for (size_t i = 0; i < opened; i++)
        cli_output_discard(&outs[i]);
    if (st != CLI_EXIT_OK && strncmp(err->msg, "-o: ", 4) == 0) { /* name the option */
        char msg[sizeof err->msg];
        snprintf(msg, sizeof msg, "--out: %s", err->msg + 4);
        cli_error_set(err, "%s", msg);
    }
    return st;
}

static void remove_tree(const char *dir, const char *const *names, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        char *p = join(dir, names[i]);
        if (p)
            (void)unlink(p);
        free(p);
    }
    (void)rmdir(dir);
}

/* --out DIR: a new directory appears whole (a temporary directory beside it,
 * renamed); an existing one (--force) gets each file replaced. */
static cli_exit write_out_dir(const sweep_options *o, const results *r, const char *json,
                              const chart *charts, size_t n_charts, cli_error *err)
{
    char q[CLI_QUOTE_SIZE];
    const char *names[2 + MAX_CHARTS] = {"sweep.csv", "sweep.json"};
    const char *texts[2 + MAX_CHARTS] = {NULL, json};
    size_t n = 2;
    for (size_t i = 0; i < n_charts; i++, n++) {
        names[n] = charts[i].name;
        texts[n] = charts[i].svg;
    }
    struct stat st;
    if (stat(o->out_dir, &st) == 0)
        return write_files(o->out_dir, true, names, texts, r, n, err);
    /* "<parent>/.<base>.XXXXXX" */
    const char *d = o->out_dir;
    size_t len = strlen(d);
    while (len > 1 && d[len - 1] == '/')
        len--;
    size_t base = len;
    while (base > 0 && d[base - 1] != '/')
        base--;
    char *tmp = malloc(len + 16), *target = malloc(len + 1);
    if (!tmp || !target) {
        free(tmp);
        free(target);
        cli_error_set(err, "out of memory");
        return CLI_EXIT_FAILURE;
    }
    memcpy(target, d, len);
    target[len] = '\0';
    memcpy(tmp, d, base);
    tmp[base] = '.';
    memcpy(tmp + base + 1, d + base, len - base);
    memcpy(tmp + len + 1, ".XXXXXX", 8);
    cli_exit status = CLI_EXIT_OK;
    if (!mkdtemp(tmp)) {
        cli_error_set(err, "--out: cannot create '%s': %s", cli_quote(q, d, strlen(d)),
                      strerror(errno));
        status = CLI_EXIT_FAILURE;
    } else {
        status = write_files(tmp, false, names, texts, r, n, err);
        if (status == CLI_EXIT_OK && lstat(target, &st) == 0) {
            cli_error_set(err, "--out: '%s' already exists (use --force to replace the sweep "
                          "files in it)", cli_quote(q, d, strlen(d)));
            status = CLI_EXIT_USAGE;
        }
        if (status == CLI_EXIT_OK && rename(tmp, target) != 0) {
            cli_error_set(err, "--out: cannot create '%s': %s", cli_quote(q, d, strlen(d)),
                          strerror(errno));
            status = CLI_EXIT_FAILURE;
        }
        if (status != CLI_EXIT_OK)
            remove_tree(tmp, names, n);
    }
    free(tmp);
    free(target);
    return status;
}

/* ---- the command ---- */

static cli_exit run_sweep(sweep_options *o, arw_sweep **out, cli_error *err)
{
    arw_sweep *sw = arw_sweep_create();
    *out = sw;
    if (!sw) {
        cli_error_set(err, "out of memory");
        return CLI_EXIT_FAILURE;
    }
    arw_status st = ARW_OK;
    for (size_t b = 0; st == ARW_OK && b < o->n_missions; b++) {
        arw_earth e = arw_mission_earth(o->missions[b]);
        st = arw_sweep_add_base(sw, &e, arw_mission_latitude_rad(o->missions[b]),
                                arw_mission_history(o->missions[b]), base_reqs(o, b));
    }
    static const double to_si[G_COUNT] = {ARW_DEG_TO_RAD, ARW_HOUR_S, ARW_DEG_TO_RAD, 1.0};
    for (int g = 0; st == ARW_OK && g < G_COUNT; g++) {
        if (!o->grid[g])
            continue;
        double *v = malloc(o->n_grid[g] * sizeof *v);
        if (!v) {
            st = ARW_ERR_NO_MEMORY;
            break;
        }
        for (size_t i = 0; i < o->n_grid[g]; i++)
            v[i] = o->grid[g][i] * to_si[g];
        st = arw_sweep_set_values(sw, grid_bit[g], v, o->n_grid[g]);
        free(v);
    }
    if (st == ARW_OK)
        st = arw_sweep_set_rotation_rate(sw, o->rotation_rate_deg_per_s * ARW_DEG_TO_RAD);
    if (st == ARW_OK && o->predict) {
        double k[3];
        for (int i = 0; i < 3; i++)
            k[i] = o->arw_deg_per_sqrt_h[i] * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S;
        st = arw_sweep_set_gyros(sw, k);
    } else if (st == ARW_OK) {
        st = arw_sweep_set_cost(sw, o->cost);
    }
    if (st == ARW_OK)
        st = arw_sweep_set_threads(sw, o->threads);
    if (st == ARW_OK)
        st = arw_sweep_run(sw);
    if (st != ARW_OK) {
        cli_error_set(err, "the sweep failed: %s", arw_status_to_string(st));
        return CLI_EXIT_FAILURE;
    }
    return CLI_EXIT_OK;
}

cli_exit cli_sweep(int argc, char **argv)
{
    sweep_options opt;
    cli_error err = {{0}};
    cli_output out = {0};
    arw_sweep *sw = NULL;
    results res;
    memset(&res, 0, sizeof res);
    chart charts[MAX_CHARTS];
    size_t n_charts = 0;
    char *json = NULL;
    memset(charts, 0, sizeof charts);
    cli_exit status = parse_options(argc, argv, &opt, &err);
    if (status == CLI_EXIT_OK && opt.help) {
        print_usage(stdout);
        goto cleanup;
    }
    if (status == CLI_EXIT_OK)
        status = check_out_dir(&opt, &err);
    if (status == CLI_EXIT_OK)
        status = alloc_inputs_load(opt.profiles, opt.n_profiles, opt.requirements_path,
                                   opt.cost_path, opt.missions, &opt.n_missions, opt.reqs,
                                   &opt.shared_reqs, opt.predict ? NULL : &opt.cost, &err);
    if (status == CLI_EXIT_OK)
        status = cli_output_open(&out, opt.output_path, opt.force, &err);
    if (status == CLI_EXIT_OK)
        status = run_sweep(&opt, &sw, &err);
    if (status == CLI_EXIT_OK)
        status = collect(&opt, sw, &res, &err);
    arw_json_sweep_base bases[MAX_PROFILES];
    for (size_t b = 0; b < opt.n_missions; b++)
        bases[b] = (arw_json_sweep_base){
            .profile = opt.n_profiles ? opt.profiles[b] : NULL,
            .name = arw_mission_name(opt.missions[b]),
            .latitude_deg = arw_mission_latitude_rad(opt.missions[b]) / ARW_DEG_TO_RAD,
            .duration_h = arw_mission_duration_s(opt.missions[b]) / ARW_HOUR_S};
    arw_json_sweep js = {opt.predict ? "predict" : "allocate", opt.n_missions, bases,
                         res.n_parameters, res.parameters, res.n, res.cases};
    if (status == CLI_EXIT_OK && (opt.format == CLI_FORMAT_JSON || opt.out_dir)) {
        arw_status st = arw_json_sweep_render(&js, &json);
        if (st != ARW_OK) {
            cli_error_set(&err, "cannot write JSON: %s", arw_status_to_string(st));
            status = CLI_EXIT_FAILURE;
        }
    }
    if (status == CLI_EXIT_OK && opt.out_dir)
        status = make_charts(&opt, &res, charts, &n_charts, &err);
    if (status == CLI_EXIT_OK && opt.out_dir) {
        /* joined with a newline, as on stdout */
        size_t len = strlen(json);
        char *j2 = malloc(len + 2);
        if (!j2) {
            cli_error_set(&err, "out of memory");
            status = CLI_EXIT_FAILURE;
        } else {
            memcpy(j2, json, len);
            memcpy(j2 + len, "\n", 2);
            status = write_out_dir(&opt, &res, j2, charts, n_charts, &err);
            free(j2);
        }
    }
    if (status == CLI_EXIT_OK) {
        if (opt.format == CLI_FORMAT_JSON) {
            fputs(json, out.stream);
            fputc('\n', out.stream);
        } else if (opt.format == CLI_FORMAT_CSV) {
            write_csv(out.stream, &res);
        } else {
            write_table(out.stream, &opt, &res);
        }
        status = cli_output_commit(&out, &err);
    }
    if (status == CLI_EXIT_OK && res.n_error > 0) {
        arw_sweep_case c;
        arw_sweep_get_case(sw, res.first_error, &c);
        cli_error_set(&err, "%zu of %zu cases failed (the first, case %zu: %s)", res.n_error,
                      res.n, res.first_error + 1, c.message);
        status = CLI_EXIT_FAILURE;
    } else if (status == CLI_EXIT_OK && res.n_infeasible > 0) {
        cli_error_set(&err, "%zu of %zu cases infeasible (%s)", res.n_infeasible, res.n,
                      opt.predict ? "the given gyros miss a limit"
                                  : "no allowed gyros meet every requirement");
        status = CLI_EXIT_INFEASIBLE;
    }
    if (status != CLI_EXIT_OK)
        fprintf(stderr, PREFIX ": %s\n", err.msg);
cleanup:
    cli_output_discard(&out);
    arw_json_free(json);
    for (size_t i = 0; i < n_charts; i++)
        free(charts[i].svg);
    free_results(&res);
    arw_sweep_destroy(sw);
    for (int g = 0; g < G_COUNT; g++)
        free(opt.grid[g]);
    for (size_t i = 0; i < opt.n_missions; i++) {
        arw_requirements_destroy(opt.reqs[i]);
        arw_mission_destroy(opt.missions[i]);
    }
    arw_requirements_destroy(opt.shared_reqs);
    arw_cost_destroy(opt.cost);
    return status;
}
