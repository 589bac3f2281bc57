/*
 * cli/allocate_cmd.c - 'arwalloc allocate': the least-cost per-axis gyro ARW
 * that meets every requirement of one or more mission profiles.
 *
 * parse options -> load profiles, requirements, cost -> arw_allocator ->
 * table or JSON.  Exit 3 when no allowed gyros meet the requirements.
 */
#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <arwalloc/allocate.h>
#include <arwalloc/arwalloc.h>

#include "cli/alloc_inputs.h"
#include "cli/args.h"
#include "cli/cli.h"
#include "cli/outdir.h"
#include "cli/report_out.h"
#include "default_mission.h"
#include "out/json_out.h"

#define PREFIX CLI_PROGRAM " allocate"
#define MAX_PROFILES ALLOC_MAX_PROFILES

/* --report: the old spelling of --output-dir */
enum { OPT_REQUIREMENTS, OPT_COST, OPT_FORMAT, OPT_OUTPUT, OPT_FORCE, OPT_HELP, OPT_OUTPUT_DIR,
       OPT_MARGIN, OPT_OLD_REPORT, OPT_COUNT };

/* the design margin of the stated specification, percent of the ARW */
#define DEFAULT_MARGIN_PERCENT 10.0
#define MAX_MARGIN_PERCENT 90.0

static const cli_option_spec specs[OPT_COUNT] = {
    [OPT_REQUIREMENTS] = {"--requirements", NULL, true, "a requirements JSON file"},
    [OPT_COST] = {"--cost", NULL, true, "a cost model JSON file"},
    [OPT_FORMAT] = {"--format", NULL, true, "table, json"},
    [OPT_OUTPUT] = {"-o", "--output", true, "a file name"},
    [OPT_FORCE] = {"--force", NULL, false, NULL},
    [OPT_HELP] = {"--help", "-h", false, NULL},
    [OPT_OUTPUT_DIR] = {CLI_OUTDIR_OPTION, NULL, true, CLI_OUTDIR_ALLOWED},
    [OPT_MARGIN] = {"--margin-percent", NULL, true, "0 to 90 % of the ARW"},
    [OPT_OLD_REPORT] = {"--report", NULL, true, CLI_OUTDIR_ALLOWED},
};

typedef struct {
    bool help, json, force, given[OPT_COUNT];
    const char *profiles[MAX_PROFILES];
    size_t n_profiles;
    const char *requirements_path, *cost_path, *output_path;
    const char *output_dir; /* --output-dir DIR: the report */
    const char *old;        /* the old spelling used for it, or NULL */
    double margin_percent;  /* --margin-percent P */
    arw_inputs *in; /* loaded: the missions, their requirements, the cost model */
    cli_outdir od; /* the report being written */
} alloc_options;

static void print_usage(FILE *f)
{
    fputs("Usage: arwalloc allocate [PROFILE.json ...] [options]\n"
          "\n"
          "Choose the ARW of the x, y and z gyros that meets every requirement of every\n"
          "profile at the least cost (power-law or catalog cost models).  With no profile: the\n"
          "built-in default mission (the paper's case, 10 h) with its requirements\n"
          "(CEP <= 0.5 nmi and velocity DRMS <= 1 m/s over the 10 h, heading <= 0.01 deg\n"
          "at 10 h) and cost (0.01 deg/sqrt(h) costs 1, cost ~ 1/ARW).\n"
          "\n"
          "Options (each also as --option=value):\n"
          "  --requirements FILE   requirements for every profile (instead of theirs)\n"
          "  --cost FILE           the cost model (instead of the first profile's)\n"
          "  --format F            table (default) or json\n"
          "  -o, --output FILE     write to FILE (atomically) instead of stdout\n"
          "  --output-dir DIR      also write a requirement report into DIR (new, in an\n"
          "                        existing directory; it appears whole or not at all):\n"
          "                        report.html, report.md, result.json (rebuild with\n"
          "                        'arwalloc report'), sigma.csv\n"
          "  --force               allow replacing an existing FILE, or an existing DIR\n"
          "                        that holds only a report\n"
          "  --margin-percent P    the design margin of the stated specification: each\n"
          "                        ARW times (1 - P/100), rounded down to 2 significant\n"
          "                        digits, is the 'shall not exceed' value (default 10)\n"
          "  -h, --help            show this help\n"
          "\n"
          "Exit status: 0 success, 1 runtime failure, 2 bad command line or input,\n"
          "3 infeasible (no allowed gyros meet the requirements).\n",
          f);
}

static cli_exit take_option(void *ctx, int opt, const char *value, cli_error *err)
{
    alloc_options *o = ctx;
    if (opt == OPT_OLD_REPORT) {
        if (!o->old)
            o->old = specs[opt].name;
        opt = OPT_OUTPUT_DIR;
    }
    cli_exit once = cli_set_once(o->given, specs, opt, err);
    if (once != CLI_EXIT_OK)
        return once;
    switch (opt) {
    case OPT_REQUIREMENTS: o->requirements_path = value; break;
    case OPT_COST: o->cost_path = value; break;
    case OPT_OUTPUT: o->output_path = value; break;
    case OPT_OUTPUT_DIR: o->output_dir = value; break;
    case OPT_FORCE: o->force = true; break;
    case OPT_MARGIN: {
        static const cli_range margin = {0.0, MAX_MARGIN_PERCENT, false};
        return cli_parse_number(&specs[opt], value, margin, &o->margin_percent, err);
    }
    case OPT_FORMAT: {
        cli_format f;
        cli_exit st = cli_parse_format(&specs[opt], value, false, &f, err);
        if (st != CLI_EXIT_OK)
            return st;
        o->json = f == CLI_FORMAT_JSON;
        break;
    }
    default: break;
    }
    return CLI_EXIT_OK;
}

static cli_exit take_profile(void *ctx, const char *value, cli_error *err)
{
    alloc_options *o = ctx;
    return alloc_inputs_add_profile(o->profiles, &o->n_profiles, value, err);
}

static const cli_parser parser = {specs, OPT_COUNT, OPT_HELP, PREFIX " --help", take_option,
                                  take_profile};

static cli_exit parse_options(int argc, char **argv, alloc_options *o, cli_error *err)
{
    memset(o, 0, sizeof *o);
    o->margin_percent = DEFAULT_MARGIN_PERCENT;
    cli_exit st = cli_args_parse(&parser, argc, argv, o, &o->help, err);
    if (o->old)
        cli_outdir_note_old(PREFIX, o->old);
    return st;
}

static cli_exit load_inputs(alloc_options *o, cli_error *err)
{
    return alloc_inputs_load(o->profiles, o->n_profiles, o->requirements_path, o->cost_path, true,
                             &o->in, err);
}

static const char *mission_label(const alloc_options *o, size_t i)
{
    const char *n = arw_mission_name(arw_inputs_mission(o->in, i));
    return n[0] ? n : (o->n_profiles ? o->profiles[i] : "default");
}

/* What the outputs of an allocation show, in output units.  al points into
 * the struct: it is never copied. */
typedef struct alloc_view {
    size_t n;                 /* requirement rows */
    arw_json_alloc_row *rows;
    char (*ids)[72];          /* each row's id, "#N" when it has none */
    double *stated_pred;      /* per row: the value and margin at the stated ARW */
    double *stated_margin;
    double k[3];              /* the ARW, rad/sqrt(s) */
    const char *grade[3];     /* catalog costs: each axis's grade; NULL for power laws */
    const char *alt_grade[ARW_ALLOC_MAX_ALTERNATIVES][3];
    double alt_cost[ARW_ALLOC_MAX_ALTERNATIVES];
    size_t n_alt;
    arw_alloc_optimality opt;
    arw_json_allocation al;
} alloc_view;

static void view_free(alloc_view *v)
{
    free(v->rows);
    free(v->ids);
    free(v->stated_pred);
    free(v->stated_margin);
}

/* The rows: each requirement in its own unit. */
static cli_exit view_rows(const alloc_options *o, const arw_allocator *a, alloc_view *v,
                          cli_error *err)
{
    size_t n = v->n = arw_allocator_requirement_count(a);
    v->rows = calloc(n ? n : 1, sizeof *v->rows);
    v->ids = calloc(n ? n : 1, sizeof *v->ids);
    v->stated_pred = calloc(n ? n : 1, sizeof *v->stated_pred);
    v->stated_margin = calloc(n ? n : 1, sizeof *v->stated_margin);
    if (!v->rows || !v->ids || !v->stated_pred || !v->stated_margin) {
        cli_error_set(err, "out of memory");
        return CLI_EXIT_FAILURE;
    }
    for (size_t i = 0; i < n; i++) {
        arw_alloc_requirement r;
        arw_allocator_requirement(a, i, &r);
        const arw_requirement_set *rs = arw_inputs_requirements(o->in, r.mission);
        const arw_requirement *q = arw_requirements_get(rs, r.requirement);
        double to_unit = q->limit_value / q->limit_si;
        if (q->id[0])
            snprintf(v->ids[i], sizeof v->ids[i], "%s", q->id);
        else
            snprintf(v->ids[i], sizeof v->ids[i], "#%zu", r.requirement + 1);
        v->rows[i] = (arw_json_alloc_row){
            .profile = mission_label(o, r.mission), .id = v->ids[i],
            .quantity = arw_quantity_name(q->quantity), .statistic = q->statistic.name,
            .limit = q->limit_value, .predicted = r.predicted_si * to_unit, .best = r.best_si * to_unit,
            .unit = q->limit_unit, .margin_percent = r.margin_percent, .binding = r.binding != 0,
            .worst_time_h = r.worst_time_s / ARW_HOUR_S, .cost_per_percent = r.cost_per_percent};
    }
    return CLI_EXIT_OK;
}

/* Catalog costs: the grade names of the answer and of the next-best
 * combinations. */
static void view_grades(const alloc_options *o, const arw_allocator *a, alloc_view *v)
{
    const arw_cost_model *cost = arw_inputs_cost(o->in);
    size_t gi[3];
    v->n_alt = arw_allocator_alternative_count(a);
    if (arw_allocator_grades(a, gi) == ARW_OK)
        for (int i = 0; i < 3; i++)
            v->grade[i] = arw_cost_axis(cost, i)->grades[gi[i]].name;
    for (size_t q = 0; q < v->n_alt; q++) {
        arw_allocator_alternative(a, q, gi, &v->alt_cost[q]);
        for (int i = 0; i < 3; i++)
            v->alt_grade[q][i] = arw_cost_axis(cost, i)->grades[gi[i]].name;
    }
}

/* The stated specification: a feasible power-law answer with the design
 * margin, each ARW rounded down to 2 significant digits (a catalog's grades
 * are what suppliers quote: stated as they are), and every requirement's
 * value at it. */
static cli_exit view_stated(const alloc_options *o, const arw_allocator *a, alloc_view *v,
                            cli_error *err)
{
    arw_json_allocation *al = &v->al;
    al->design_margin_percent = -1.0;
    if (!al->feasible)
        return CLI_EXIT_OK;
    double ks[3];
    for (int i = 0; i < 3; i++) {
        double kd = v->k[i] / ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S;
        double s = v->grade[0] ? kd : kd * (1.0 - o->margin_percent / 100.0);
        if (!v->grade[0] && s > 0.0) {
            double unit = pow(10.0, floor(log10(s)) - 1.0); /* 2 significant digits */
            double d = floor(s / unit);
            s = d * unit;
            if (s > kd * (1.0 - o->margin_percent / 100.0)) /* round-off in the division */
                s = (d - 1.0) * unit;
        }
        al->stated_arw_deg_per_sqrt_h[i] = s;
        ks[i] = s * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S;
    }
    arw_status se = ARW_OK;
    for (size_t i = 0; se == ARW_OK && i < v->n; i++) {
        double val, t;
        se = arw_allocator_evaluate(a, ks, i, &val, &t);
        arw_alloc_requirement r;
        arw_allocator_requirement(a, i, &r);
        if (se == ARW_OK) {
            v->stated_pred[i] = v->rows[i].limit * val / r.limit_si;
            v->stated_margin[i] = 100.0 * (r.limit_si - val) / r.limit_si;
        }
    }
    if (se != ARW_OK) {
        cli_error_set(err, "evaluating the stated specification: %s", arw_status_to_string(se));
        return CLI_EXIT_FAILURE;
    }
    al->design_margin_percent = v->grade[0] ? 0.0 : o->margin_percent;
    al->stated_predicted = v->stated_pred;
    al->stated_margin_percent = v->stated_margin;
    return CLI_EXIT_OK;
}

/* Everything the outputs show, into *v (view_free releases it, also on
 * failure). */
static cli_exit make_view(const alloc_options *o, const arw_allocator *a, alloc_view *v,
                          cli_error *err)
{
    memset(v, 0, sizeof *v);
    cli_exit st = view_rows(o, a, v, err);
    if (st != CLI_EXIT_OK)
        return st;
    arw_allocator_arw(a, v->k);
    view_grades(o, a, v);
    v->al = (arw_json_allocation){
        .feasible = arw_allocator_feasible(a) != 0, .model = "closed",
        .arw_deg_per_sqrt_h = {v->k[0] / ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S,
                               v->k[1] / ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S,
                               v->k[2] / ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S},
        .cost = arw_allocator_cost(a), .row_count = v->n, .rows = v->rows,
        .grade = {v->grade[0], v->grade[1], v->grade[2]}, .alternative_count = v->n_alt,
        .alternative_grade = v->alt_grade, .alternative_cost = v->alt_cost,
        .design_margin_percent = -1.0, .certified = false,
        .kkt_residual = NAN, .duality_gap = NAN, .max_violation = NAN};
    st = view_stated(o, a, v, err);
    if (st != CLI_EXIT_OK)
        return st;
    if (arw_allocator_optimality(a, &v->opt) == ARW_OK) {
        v->al.certified = v->opt.certified != 0;
        v->al.guarantee = arw_alloc_guarantee_name(v->opt.guarantee);
        v->al.method = v->opt.method;
        v->al.kkt_residual = v->opt.kkt_residual;
        v->al.duality_gap = v->opt.duality_gap;
        v->al.max_violation = v->opt.max_violation;
    }
    return CLI_EXIT_OK;
}

static cli_exit write_json(FILE *f, const arw_json_allocation *al, cli_error *err)
{
    char *text = NULL;
    arw_status st = arw_json_allocation_render(al, &text);
    cli_exit status = CLI_EXIT_OK;
    if (st != ARW_OK) {
        cli_error_set(err, "cannot write JSON: %s", arw_status_to_string(st));
        status = CLI_EXIT_FAILURE;
    } else {
        fputs(text, f);
        fputc('\n', f);
    }
    arw_json_free(text);
    return status;
}

/* The table's head: the missions, the result and its certificate, the
 * gyros, the cost and the stated specification. */
static void write_table_head(FILE *f, const alloc_options *o, const arw_allocator *a,
                             const alloc_view *v)
{
    const arw_json_allocation *al = &v->al;
    const arw_alloc_optimality *opt = &v->opt;
    bool feasible = al->feasible;
    fprintf(f, "# arwalloc %s allocate: least-cost gyro ARW (closed model, exact post-check)\n",
            arw_version());
    char t1[80], t2[80], t3[80];
    for (size_t i = 0; i < arw_inputs_mission_count(o->in); i++) {
        const arw_mission *m = arw_inputs_mission(o->in, i);
        fprintf(f, "# mission:   %s (%.10g deg, %.10g h)\n", cli_text(t1, sizeof t1, mission_label(o, i)),
                arw_mission_latitude_rad(m) / ARW_DEG_TO_RAD, arw_mission_duration_s(m) / ARW_HOUR_S);
    }
    fprintf(f, "# result:    %s\n", feasible ? "feasible" : "INFEASIBLE: no allowed gyros meet every requirement");
    if (feasible && opt->guarantee == ARW_ALLOC_GLOBAL)
        fprintf(f, "# optimum:   global, certified: KKT residual %.1e, cost within %.1e of the least (%s)\n#\n",
                opt->kkt_residual, opt->duality_gap, opt->method);
    else if (feasible && opt->guarantee == ARW_ALLOC_LOCAL)
        fprintf(f, "# optimum:   local (CEP limits), certified: KKT residual %.1e (%s)\n#\n",
                opt->kkt_residual, opt->method);
    else if (feasible)
        fprintf(f, "# optimum:   exact (%s)\n#\n", opt->method);
    else
        fprintf(f, "# proof:     %s\n#\n", opt->method);
    fprintf(f, "%-6s %16s %20s  %s\n", "gyro", "ARW [deg/sqrt(h)]", "[deg/h/sqrt(Hz)]",
            v->grade[0] ? "grade" : "");
    for (int i = 0; i < 3; i++) {
        double kd = v->k[i] / ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S;
        fprintf(f, "%-6c %16.6g %20.6g  %s\n", "xyz"[i], kd,
                kd * ARW_DEG_PER_SQRT_H_TO_DEG_PER_H_PER_SQRT_HZ,
                cli_text(t1, sizeof t1, v->grade[i] ? v->grade[i] : ""));
    }
    for (size_t q = 0; q < v->n_alt; q++)
        fprintf(f, "alternative %zu: %s, %s, %s at cost %.8g\n", q + 1,
                cli_text(t1, sizeof t1, v->alt_grade[q][0]), cli_text(t2, sizeof t2, v->alt_grade[q][1]),
                cli_text(t3, sizeof t3, v->alt_grade[q][2]), v->alt_cost[q]);
    fprintf(f, "total cost: %.8g%s\n", arw_allocator_cost(a), feasible ? "" : " (the best gyros allowed)");
    if (al->design_margin_percent >= 0.0 && v->grade[0])
        fprintf(f, "stated (shall not exceed; the grades as quoted): x %.6g, y %.6g, z %.6g deg/sqrt(h)\n",
                al->stated_arw_deg_per_sqrt_h[0], al->stated_arw_deg_per_sqrt_h[1],
                al->stated_arw_deg_per_sqrt_h[2]);
    else if (al->design_margin_percent >= 0.0)
        fprintf(f, "stated (shall not exceed; %.4g %% design margin, rounded down to 2 significant "
                   "digits): x %#.2g, y %#.2g, z %#.2g deg/sqrt(h)\n",
                al->design_margin_percent, al->stated_arw_deg_per_sqrt_h[0],
                al->stated_arw_deg_per_sqrt_h[1], al->stated_arw_deg_per_sqrt_h[2]);
}

/* The table's rows: every requirement, then its value at the stated ARW. */
static void write_table_rows(FILE *f, const alloc_view *v)
{
    bool feasible = v->al.feasible;
    char t1[80], t2[80], t3[80], t4[80], t5[80];
    fputc('\n', f);
    fprintf(f, "%-20s %-16s %-20s %-10s %12s %-7s %12s %10s %8s %10s %14s\n", "profile", "id",
            "quantity", "statistic", "limit", "unit", feasible ? "predicted" : "best", "margin[%]",
            "binding", "worst[h]", "cost/1%tighter");
    for (size_t i = 0; i < v->n; i++) {
        const arw_json_alloc_row *r = &v->rows[i];
        /* three decimals of a percent: a binding limit's round-off
         * (1e-14 %) prints as 0.000, not as -0.000 */
        double margin = feasible ? r->margin_percent : 100.0 * (r->limit - r->best) / r->limit;
        if (fabs(margin) < 5e-4)
            margin = 0.0;
        fprintf(f, "%-20s %-16s %-20s %-10s %12.6g %-7s %12.6g %10.3f %8s %10.4g %14.6g\n",
                cli_text(t1, sizeof t1, r->profile), cli_text(t2, sizeof t2, r->id),
                cli_text(t3, sizeof t3, r->quantity), cli_text(t4, sizeof t4, r->statistic),
                r->limit, cli_text(t5, sizeof t5, r->unit), feasible ? r->predicted : r->best,
                margin, r->binding ? "yes" : "no", r->worst_time_h, r->cost_per_percent);
    }
    if (v->al.design_margin_percent >= 0.0) {
        fprintf(f, "\nat the stated ARW:\n%-20s %-16s %12s %10s\n", "profile", "id", "predicted",
                "margin[%]");
        for (size_t i = 0; i < v->n; i++) {
            double m = fabs(v->stated_margin[i]) < 5e-4 ? 0.0 : v->stated_margin[i];
            fprintf(f, "%-20s %-16s %12.6g %10.3f\n", cli_text(t1, sizeof t1, v->rows[i].profile),
                    cli_text(t2, sizeof t2, v->rows[i].id), v->stated_pred[i], m);
        }
    }
}

/* An infeasible answer: the message naming the requirements that even the
 * best gyros allowed miss. */
static cli_exit infeasible(const alloc_options *o, const alloc_view *v, cli_error *err)
{
    size_t bad = 0;
    bool several = arw_inputs_mission_count(o->in) > 1;
    char list[400] = "";
    for (size_t i = 0; i < v->n; i++) {
        const arw_json_alloc_row *r = &v->rows[i];
        if (!(r->best > r->limit))
            continue;
        bad++;
        size_t len = strlen(list);
        if (len + 80 < sizeof list)
            snprintf(list + len, sizeof list - len, "%s%s%s%s (best %.6g, limit %.6g %s)",
                     len ? "; " : "", several ? r->profile : "", several ? " " : "", r->id,
                     r->best, r->limit, r->unit);
        else if (len + 6 < sizeof list && !strstr(list, "; ..."))
            snprintf(list + len, sizeof list - len, "; ...");
    }
    cli_error_set(err, "infeasible: %zu requirement%s cannot be met even with the best gyros allowed: %s",
                  bad, bad == 1 ? "" : "s", list);
    return CLI_EXIT_INFEASIBLE;
}

static cli_exit write_result(FILE *f, alloc_options *o, const arw_allocator *a, cli_error *err)
{
    alloc_view v;
    cli_exit status = make_view(o, a, &v, err);
    /* the report first: if it fails, nothing is written */
    if (status == CLI_EXIT_OK && o->output_dir)
        status = cli_report_from_files(&v.al, o->profiles, o->n_profiles, arw_default_mission,
                                       sizeof arw_default_mission, o->requirements_path,
                                       o->cost_path, o->output_dir, o->force, &o->od, err);
    if (status == CLI_EXIT_OK && o->json) {
        status = write_json(f, &v.al, err);
    } else if (status == CLI_EXIT_OK) {
        write_table_head(f, o, a, &v);
        write_table_rows(f, &v);
    }
    if (status == CLI_EXIT_OK && !v.al.feasible)
        status = infeasible(o, &v, err);
    view_free(&v);
    return status;
}

cli_exit cli_allocate(int argc, char **argv)
{
    alloc_options opt;
    cli_error err = {{0}};
    cli_output out = {0};
    arw_allocator *a = NULL;
    cli_exit status = parse_options(argc, argv, &opt, &err);
    if (status == CLI_EXIT_OK && opt.help) {
        print_usage(stdout);
        goto cleanup;
    }
    if (status == CLI_EXIT_OK)
        status = load_inputs(&opt, &err);
    if (status == CLI_EXIT_OK && opt.output_dir)
        status = cli_outdir_check(opt.output_dir, opt.force, &cli_report_dir_kind, &err);
    if (status == CLI_EXIT_OK)
        status = cli_output_open(&out, opt.output_path, opt.force, &err);
    if (status == CLI_EXIT_OK) {
        a = arw_allocator_create();
        if (!a) {
            cli_error_set(&err, "out of memory");
            status = CLI_EXIT_FAILURE;
        }
    }
    for (size_t i = 0; status == CLI_EXIT_OK && i < arw_inputs_mission_count(opt.in); i++) {
        const arw_mission *m = arw_inputs_mission(opt.in, i);
        arw_earth e = arw_mission_earth(m);
        arw_status st = arw_allocator_add_mission(a, &e, arw_mission_latitude_rad(m),
                                                  arw_mission_history(m),
                                                  arw_inputs_requirements(opt.in, i));
        if (st != ARW_OK) {
            cli_error_set(&err, "%s", arw_allocator_errmsg(a));
            status = CLI_EXIT_USAGE;
        }
    }
    if (status == CLI_EXIT_OK && arw_allocator_set_cost(a, arw_inputs_cost(opt.in)) != ARW_OK) {
        cli_error_set(&err, "%s", arw_allocator_errmsg(a));
        status = CLI_EXIT_USAGE;
    }
    if (status == CLI_EXIT_OK && arw_allocator_run(a) != ARW_OK) {
        cli_error_set(&err, "%s", arw_allocator_errmsg(a));
        status = CLI_EXIT_FAILURE;
    }
    if (status == CLI_EXIT_OK) {
        status = write_result(out.stream, &opt, a, &err);
        if (status == CLI_EXIT_OK || status == CLI_EXIT_INFEASIBLE) {
            cli_error saved = err;
            cli_exit s2 = cli_output_commit(&out, &err);
            if (s2 != CLI_EXIT_OK)
                status = s2;
            else
                err = saved;
        }
    }
    /* the report stays with the output it goes with; on failure it is undone */
    if (status == CLI_EXIT_OK || status == CLI_EXIT_INFEASIBLE)
        cli_outdir_done(&opt.od);
    if (status != CLI_EXIT_OK)
        fprintf(stderr, PREFIX ": %s\n", err.msg);
cleanup:
    cli_outdir_discard(&opt.od);
    cli_output_discard(&out);
    arw_allocator_destroy(a);
    arw_inputs_destroy(opt.in);
    return status;
}
