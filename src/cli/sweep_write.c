/*
 * cli/sweep_write.c - the outputs of 'arwalloc sweep' (cli/sweep_cli.h):
 * the results in output units, the table and the CSV, the SVG charts, and
 * the --output-dir directory.
 */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <arwalloc/arwalloc.h>
#include <arwalloc/sweep.h>

#include "cli/args.h"
#include "cli/outdir.h"
#include "cli/sweep_cli.h"
#include "out/json_out.h"
#include "out/svg.h"
#include "out/sweep_out.h"

/* The grid parameters' JSON/CSV keys, and their names in charts. */
static const char *const grid_key[G_COUNT] = {"latitude_deg", "duration_h", "heading_deg",
                                              "rotation"};
static const char *const grid_name[G_COUNT] = {"latitude", "duration", "heading", "rotation"};
static const char *const grid_label[G_COUNT] = {"latitude (deg)", "duration (h)",
                                                "heading (deg)", "rotation"};

/* ---- results, in output units ---- */

void sweep_free_results(sweep_results *r)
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

size_t sweep_base_count(const sweep_options *o)
{
    return arw_inputs_mission_count(o->in);
}

const arw_mission *sweep_base(const sweep_options *o, size_t b)
{
    return arw_inputs_mission(o->in, b);
}

const arw_requirements *sweep_base_reqs(const sweep_options *o, size_t b)
{
    return arw_inputs_requirements(o->in, b);
}

/* the profile's path, or "default mission" */
static const char *base_label(const sweep_options *o, size_t b)
{
    return arw_inputs_label(o->in, b);
}

cli_exit sweep_collect(const sweep_options *o, const arw_sweep *sw, sweep_results *r,
                       cli_error *err)
{
    memset(r, 0, sizeof *r);
    size_t n = arw_sweep_case_count(sw), total = 0, n_ids = 0;
    for (size_t b = 0; b < sweep_base_count(o); b++)
        n_ids += arw_requirements_count(sweep_base_reqs(o, b));
    for (size_t k = 0; k < n; k++) {
        arw_sweep_case c;
        arw_sweep_get_case(sw, k, &c);
        total += c.requirement_count;
    }
    r->n = n;
    r->cases = calloc(n ? n : 1, sizeof *r->cases);
    r->reqs = calloc(total ? total : 1, sizeof *r->reqs);
    r->ids = calloc(n_ids ? n_ids : 1, sizeof *r->ids);
    r->id_offset = calloc(sweep_base_count(o), sizeof *r->id_offset);
    r->errors = calloc(n ? n : 1, sizeof *r->errors);
    r->min_margin = calloc(n ? n : 1, sizeof *r->min_margin);
    r->worst_id = calloc(n ? n : 1, sizeof *r->worst_id);
    if (!r->cases || !r->reqs || !r->ids || !r->id_offset || !r->errors || !r->min_margin ||
        !r->worst_id) {
        sweep_free_results(r);
        cli_error_set(err, "out of memory");
        return CLI_EXIT_FAILURE;
    }
    size_t id = 0;
    for (size_t b = 0; b < sweep_base_count(o); b++) {
        r->id_offset[b] = id;
        const arw_requirements *rs = sweep_base_reqs(o, b);
        for (size_t j = 0; j < arw_requirements_count(rs); j++, id++) {
            const arw_requirement *q = arw_requirements_get(rs, j);
            if (q->id[0])
                snprintf(r->ids[id], sizeof r->ids[id], "%s", q->id);
            else
                snprintf(r->ids[id], sizeof r->ids[id], "#%zu", j + 1);
        }
    }
    if (o->src.n_profiles > 1)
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
        jc->profile = o->src.n_profiles > 1 ? o->src.profiles[c.base] : NULL;
        jc->has_latitude = (c.point.set & ARW_SWEEP_LATITUDE) != 0;
        jc->has_duration = (c.point.set & ARW_SWEEP_DURATION) != 0;
        jc->has_heading = (c.point.set & ARW_SWEEP_HEADING) != 0;
        jc->has_rotation = (c.point.set & ARW_SWEEP_ROTATION) != 0;
        /* the values as the user gave them */
        size_t rest = k % (n / sweep_base_count(o)), idx[G_COUNT];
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
        const arw_requirements *rs = sweep_base_reqs(o, c.base);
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

/* Case c's profile (when several are swept) and grid values: CSV fields,
 * or the table's columns. */
static void write_grid_columns(FILE *f, const arw_json_sweep_case *c, bool csv)
{
    const bool has[3] = {c->has_latitude, c->has_duration, c->has_heading};
    const double value[3] = {c->latitude_deg, c->duration_h, c->heading_deg};
    if (c->profile && csv) {
        csv_field(f, c->profile);
        fputc(',', f);
    } else if (c->profile) {
        fprintf(f, "%-24s ", c->profile);
    }
    for (int g = G_LATITUDE; g <= G_HEADING; g++)
        if (has[g])
            fprintf(f, csv ? "%.17g," : "%10.6g ", value[g]);
    if (c->has_rotation)
        fprintf(f, csv ? "%s," : "%10s ", c->rotation ? "on" : "off");
}

void sweep_write_csv(FILE *f, const sweep_results *r)
{
    for (size_t i = 0; i < r->n_parameters; i++)
        fprintf(f, "%s,", r->parameters[i]);
    fputs("status,feasible,arw_x_deg_per_sqrt_h,arw_y_deg_per_sqrt_h,arw_z_deg_per_sqrt_h,cost,"
          "min_margin_percent,worst_requirement,error\n", f);
    for (size_t k = 0; k < r->n; k++) {
        const arw_json_sweep_case *c = &r->cases[k];
        write_grid_columns(f, c, true);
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

void sweep_write_table(FILE *f, const sweep_options *o, const sweep_results *r)
{
    fprintf(f, "# arwalloc %s sweep: %s, %zu case%s\n", arw_version(),
            o->predict ? "requirements predicted with the given gyros (closed model)"
                       : "least-cost gyro ARW per case (closed model, exact post-check)",
            r->n, r->n == 1 ? "" : "s");
    for (size_t b = 0; b < sweep_base_count(o); b++) {
        const char *name = arw_mission_name(sweep_base(o, b));
        fprintf(f, "# base:      %s%s%s%s (%.10g deg, %.10g h)\n", base_label(o, b),
                name[0] ? " (" : "", name, name[0] ? ")" : "",
                arw_mission_latitude_rad(sweep_base(o, b)) / ARW_DEG_TO_RAD,
                arw_mission_duration_s(sweep_base(o, b)) / ARW_HOUR_S);
    }
    if (o->predict)
        fprintf(f, "# gyros:     x %.10g, y %.10g, z %.10g deg/sqrt(h)\n", o->arw_deg_per_sqrt_h[0],
                o->arw_deg_per_sqrt_h[1], o->arw_deg_per_sqrt_h[2]);
    fprintf(f, "# result:    %zu ok, %zu infeasible, %zu failed\n#\n", r->n_ok, r->n_infeasible,
            r->n_error);
    if (o->src.n_profiles > 1)
        fprintf(f, "%-24s ", "profile");
    static const char *const head[G_COUNT] = {"lat[deg]", "dur[h]", "hdg[deg]", "rotation"};
    for (int g = 0; g < G_COUNT; g++)
        if (o->grid[g])
            fprintf(f, "%10s ", head[g]);
    fprintf(f, "%-10s %12s %12s %12s %12s %10s  %s\n", "status", "ARW x", "ARW y", "ARW z",
            "cost", "margin[%]", "worst requirement / error");
    for (size_t k = 0; k < r->n; k++) {
        const arw_json_sweep_case *c = &r->cases[k];
        write_grid_columns(f, c, false);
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
static double plotted(const sweep_options *o, const sweep_results *r, size_t k, size_t series)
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

/* One line chart against the one numeric parameter p swept: per group (a
 * base, and a rotation state when rotation is swept) the three axes' ARW,
 * or (predict) the margin of each requirement.  CLI_EXIT_FAILURE when out of
 * memory. */
static cli_exit line_chart(const sweep_options *o, const sweep_results *r, int p,
                           size_t n_series_per_group, chart *out, size_t *n_charts)
{
    size_t n_rot = o->grid[G_ROTATION] ? o->n_grid[G_ROTATION] : 1;
    size_t n_bases = sweep_base_count(o);
    size_t nx = o->n_grid[p], m = n_series_per_group * n_bases * n_rot;
    size_t *order = malloc(nx * sizeof *order);
    double *xs = malloc(nx * sizeof *xs), *ys = malloc(m * nx * sizeof *ys);
    arw__svg_series *series = calloc(m, sizeof *series);
    char (*labels)[128] = calloc(m, sizeof *labels);
    cli_exit st = CLI_EXIT_OK;
    if (!order || !xs || !ys || !series || !labels) {
        st = CLI_EXIT_FAILURE;
        goto done;
    }
    sort_order(o->grid[p], nx, order);
    for (size_t i = 0; i < nx; i++)
        xs[i] = o->grid[p][order[i]];
    for (size_t b = 0; b < n_bases; b++)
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
                if (n_bases > 1)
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
    out->svg = arw__svg_render_plot(&plot);
    if (!out->svg)
        st = CLI_EXIT_FAILURE;
    else {
        snprintf(out->name, sizeof out->name, "%s_vs_%s.svg", o->predict ? "margin" : "arw",
                 grid_key[p]);
        *n_charts = 1;
    }
done:
    free(order);
    free(xs);
    free(ys);
    free(series);
    free(labels);
    return st;
}

/* The maps of a sweep of two numeric parameters, one base, no rotation
 * grid: allocation, the ARW of each axis (s 0 to 2), the cost (3) and which
 * requirement binds (4, its number in the base's list); predict, the
 * smallest margin. */
#define HEAT_COST 3
#define HEAT_BINDING 4

/* Map s's value at case k (NaN: no value). */
static double heat_value(const sweep_options *o, const sweep_results *r, size_t k, size_t s)
{
    if (o->predict)
        return r->min_margin[k];
    if (s < HEAT_COST)
        return plotted(o, r, k, s);
    if (s == HEAT_COST)
        return r->cases[k].error ? NAN : r->cases[k].cost;
    if (r->cases[k].error || !r->worst_id[k])
        return NAN;
    size_t id0 = r->id_offset[0];
    return (double)((size_t)(r->worst_id[k] - r->ids[id0]) / sizeof r->ids[0] + 1);
}

/* Map s's title, colour-scale label and file name. */
static void heat_text(const sweep_options *o, const sweep_results *r, size_t s, int px, int py,
                      char title[160], char zl[160], char name[64])
{
    const char *mission = base_label(o, 0);
    size_t id0 = r->id_offset[0], nreq = arw_requirements_count(sweep_base_reqs(o, 0));
    if (o->predict) {
        snprintf(title, 160, "smallest requirement margin: %s", mission);
        snprintf(zl, 160, "margin (%%)");
    } else if (s < HEAT_COST) {
        snprintf(title, 160, "required %c-gyro ARW: %s", "xyz"[s], mission);
        snprintf(zl, 160, "ARW %c (deg/sqrt(h))", "xyz"[s]);
    } else if (s == HEAT_COST) {
        snprintf(title, 160, "least cost: %s", mission);
        snprintf(zl, 160, "cost");
    } else {
        snprintf(title, 160, "the requirement with the least margin: %s", mission);
        int len = snprintf(zl, 160, "requirement:");
        for (size_t j = 0; j < nreq && len > 0 && (size_t)len < 160; j++)
            len += snprintf(zl + len, 160 - (size_t)len, "%s %zu %s", j ? "," : "", j + 1,
                            r->ids[id0 + j]);
    }
    if (o->predict)
        snprintf(name, 64, "margin_%s_%s.svg", grid_key[px], grid_key[py]);
    else if (s < HEAT_COST)
        snprintf(name, 64, "arw_%c_%s_%s.svg", "xyz"[s], grid_key[px], grid_key[py]);
    else
        snprintf(name, 64, "%s_%s_%s.svg", s == HEAT_COST ? "cost" : "binding", grid_key[px],
                 grid_key[py]);
}

/* The maps against px and py, as line_chart. */
static cli_exit heatmaps(const sweep_options *o, const sweep_results *r, int px, int py,
                         chart *charts, size_t *n_charts)
{
    size_t nx = o->n_grid[px], ny = o->n_grid[py];
    size_t *ox = malloc(nx * sizeof *ox), *oy = malloc(ny * sizeof *oy);
    double *xs = malloc(nx * sizeof *xs), *ys = malloc(ny * sizeof *ys);
    double *z = malloc(nx * ny * sizeof *z);
    cli_exit st = CLI_EXIT_OK;
    if (!ox || !oy || !xs || !ys || !z) {
        st = CLI_EXIT_FAILURE;
        goto done;
    }
    sort_order(o->grid[px], nx, ox);
    sort_order(o->grid[py], ny, oy);
    for (size_t i = 0; i < nx; i++)
        xs[i] = o->grid[px][ox[i]];
    for (size_t i = 0; i < ny; i++)
        ys[i] = o->grid[py][oy[i]];
    size_t maps = o->predict ? 1 : HEAT_BINDING + 1;
    for (size_t s = 0; s < maps; s++) {
        double lo = INFINITY, hi = 0.0;
        for (size_t iy = 0; iy < ny; iy++)
            for (size_t ix = 0; ix < nx; ix++) {
                size_t idx[G_COUNT] = {0, 0, 0, 0};
                idx[px] = ox[ix];
                idx[py] = oy[iy];
                double v = heat_value(o, r, case_index(o, 0, idx), s);
                z[iy * nx + ix] = v;
                if (v > 0.0 && isfinite(v)) {
                    lo = fmin(lo, v);
                    hi = fmax(hi, v);
                }
            }
        char title[160], zl[160];
        heat_text(o, r, s, px, py, title, zl, charts[*n_charts].name);
        /* a log colour scale when the map spans more than a factor of 10 */
        bool log_z = !o->predict && s < HEAT_BINDING && hi > 10.0 * lo;
        arw__svg_heatmap hm = {.title = title, .x_label = grid_label[px],
                               .y_label = grid_label[py], .z_label = zl, .x = xs, .nx = nx,
                               .y = ys, .ny = ny, .z = z, .log_z = log_z};
        charts[*n_charts].svg = arw__svg_render_heatmap(&hm);
        if (!charts[*n_charts].svg) {
            st = CLI_EXIT_FAILURE;
            break;
        }
        (*n_charts)++;
    }
done:
    free(ox);
    free(oy);
    free(xs);
    free(ys);
    free(z);
    return st;
}

/* The charts of this shape of sweep (docs/sweeps.md): a line chart for one
 * numeric parameter, maps for two with one base and no rotation grid, else
 * none. */
static cli_exit make_charts(const sweep_options *o, const sweep_results *r, chart *charts,
                            size_t *n_charts, cli_error *err)
{
    int g[3];
    size_t np = numeric_params(o, g);
    *n_charts = 0;
    size_t n_series_per_group = 3;
    if (o->predict) {
        /* one series per requirement: only when every base has the same count */
        n_series_per_group = arw_requirements_count(sweep_base_reqs(o, 0));
        for (size_t b = 1; b < sweep_base_count(o); b++)
            if (arw_requirements_count(sweep_base_reqs(o, b)) != n_series_per_group)
                return CLI_EXIT_OK;
    }
    size_t n_rot = o->grid[G_ROTATION] ? o->n_grid[G_ROTATION] : 1;
    size_t groups = sweep_base_count(o) * n_rot;
    cli_exit st = CLI_EXIT_OK;
    if (np == 1)
        st = line_chart(o, r, g[0], n_series_per_group, &charts[0], n_charts);
    else if (np == 2 && groups == 1)
        st = heatmaps(o, r, g[0], g[1], charts, n_charts);
    if (st != CLI_EXIT_OK)
        cli_error_set(err, "out of memory (charts)");
    return st;
}

/* ---- the output directory ---- */

/* A name that the directory may hold: sweep.csv, sweep.json, or a chart's
 * (make_charts names them). */
static bool is_sweep_file(const char *name)
{
    static const char *const maps[6] = {"margin", "arw_x", "arw_y", "arw_z", "cost", "binding"};
    char buf[64];
    if (strcmp(name, "sweep.csv") == 0 || strcmp(name, "sweep.json") == 0)
        return true;
    for (int a = G_LATITUDE; a <= G_HEADING; a++) {
        for (int m = 0; m < 2; m++) {
            snprintf(buf, sizeof buf, "%s_vs_%s.svg", m ? "margin" : "arw", grid_key[a]);
            if (strcmp(name, buf) == 0)
                return true;
        }
        for (int b = a + 1; b <= G_HEADING; b++)
            for (int s = 0; s < 6; s++) {
                snprintf(buf, sizeof buf, "%s_%s_%s.svg", maps[s], grid_key[a], grid_key[b]);
                if (strcmp(name, buf) == 0)
                    return true;
            }
    }
    return false;
}

const cli_outdir_kind sweep_dir_kind = {
    "a sweep directory", "sweep.csv, sweep.json and the sweep's SVG charts", is_sweep_file};

cli_exit sweep_write_dir(const sweep_options *o, const sweep_results *r, const char *json,
                         cli_outdir *od, cli_error *err)
{
    chart charts[MAX_CHARTS];
    size_t n_charts = 0;
    memset(charts, 0, sizeof charts);
    cli_exit st = make_charts(o, r, charts, &n_charts, err);
    if (st == CLI_EXIT_OK)
        st = cli_outdir_open(od, o->c.output_dir, o->c.force, &sweep_dir_kind, err);
    FILE *f = NULL;
    if (st == CLI_EXIT_OK)
        st = cli_outdir_file(od, "sweep.csv", &f, err);
    if (st == CLI_EXIT_OK) {
        sweep_write_csv(f, r);
        st = cli_outdir_file(od, "sweep.json", &f, err);
    }
    if (st == CLI_EXIT_OK) {
        /* with a newline, as on stdout */
        fputs(json, f);
        fputc('\n', f);
        st = cli_outdir_close_file(od, err);
    }
    for (size_t i = 0; i < n_charts && st == CLI_EXIT_OK; i++)
        st = cli_outdir_put(od, charts[i].name, charts[i].svg, err);
    if (st == CLI_EXIT_OK)
        st = cli_outdir_commit(od, err);
    if (st != CLI_EXIT_OK)
        cli_outdir_discard(od);
    for (size_t i = 0; i < n_charts; i++)
        free(charts[i].svg);
    return st;
}
