/*
 * out/report_write.c - report.html, report.md and sigma.csv (see
 * report_write.h).
 */
#include "out/report_write.h"

#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "out/svg.h"
#include "out/svg_text.h"

static const char *const axes[3] = {"x", "y", "z"};

/* ---- text (out/svg_text.h) ---- */

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void sb_fmt(arw__text *b, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n < 0) {
        b->failed = 1;
        return;
    }
    if ((size_t)n < sizeof buf) {
        arw__text_add(b, buf, (size_t)n);
        return;
    }
    char *big = malloc((size_t)n + 1);
    if (!big) {
        b->failed = 1;
        return;
    }
    va_start(ap, fmt);
    vsnprintf(big, (size_t)n + 1, fmt, ap);
    va_end(ap);
    arw__text_add(b, big, (size_t)n);
    free(big);
}

/* Markdown table cell: escape the pipe. */
/* User text (ids, labels, grade names, descriptions) as literal Markdown
 * text: HTML markup as entities, Markdown punctuation backslash-escaped,
 * control characters as spaces, so a name like "<script>" or "a|b" shows as
 * written and cannot break a table. */
static int md_alnum(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

static void sb_md(arw__text *b, const char *t)
{
    const char *s0 = t;
    for (; *t; t++) {
        unsigned char ch = (unsigned char)*t;
        /* an underscore inside a word is literal (position_cep stays so) */
        int word_ = ch == '_' && t > s0 && md_alnum(t[-1]) && md_alnum(t[1]);
        if (ch == '<')
            arw__text_str(b, "&lt;");
        else if (ch == '>')
            arw__text_str(b, "&gt;");
        else if (ch == '&')
            arw__text_str(b, "&amp;");
        else if (strchr("|\\`*_[]", ch) && ch != '\0' && !word_) {
            arw__text_str(b, "\\");
            arw__text_add(b, t, 1);
        } else if (ch < 0x20 || ch == 0x7f)
            arw__text_str(b, " ");
        else
            arw__text_add(b, t, 1);
    }
}

/* Margins in percent: three decimals, a binding limit's round-off as 0.000
 * (as the allocate table prints them). */
#define PCT (-3)

/* %.*g with a '.' whatever the locale; digits < 0: %.*f with -digits
 * decimals, values that round to 0 printed as 0. */
/* One sentence on how the answer is known to be the least cost. */
static void optimality_text(char *buf, size_t size, const arw_json_allocation *al)
{
    const char *g = al->guarantee ? al->guarantee : "";
    const char *m = al->method ? al->method : "";
    if (strcmp(g, "global") == 0)
        snprintf(buf, size, "Optimality: certified global least cost (KKT residual %.1e; the cost is "
                            "proved within %.1e of the least by the dual bound). Method: %s.",
                 al->kkt_residual, al->duality_gap, m);
    else if (strcmp(g, "local") == 0)
        snprintf(buf, size, "Optimality: certified local least cost (KKT residual %.1e); with CEP "
                            "limits the problem need not be convex. Method: %s.", al->kkt_residual, m);
    else if (strcmp(g, "exhaustive") == 0)
        snprintf(buf, size, "Optimality: exact (%s).", m);
    else
        snprintf(buf, size, "Infeasibility proved: %s.", m);
}

static const char *num(char buf[40], double v, int digits)
{
    if (!isfinite(v)) {
        snprintf(buf, 40, "nan");
        return buf;
    }
    if (digits < 0) {
        if (fabs(v) < 0.5 * pow(10.0, digits))
            v = 0.0;
        snprintf(buf, 40, "%.*f", -digits, v);
    } else {
        snprintf(buf, 40, "%.*g", digits, v);
    }
    for (char *p = buf; *p; p++)
        if (*p == ',')
            *p = '.';
    return buf;
}

/* <tag data-field=.. [data-req=..] [data-axis=..] data-value=..>shown</tag> */
static void sb_data(arw__text *b, const char *tag, const char *field, long req, int axis, double v,
                    int digits, const char *suffix)
{
    char full[40], shown[40];
    sb_fmt(b, "<%s data-field=\"%s\"", tag, field);
    if (req >= 0)
        sb_fmt(b, " data-req=\"%ld\"", req);
    if (axis >= 0)
        sb_fmt(b, " data-axis=\"%s\"", axes[axis]);
    sb_fmt(b, " data-value=\"%s\">%s%s</%s>", num(full, v, 17), num(shown, v, digits),
           suffix ? suffix : "", tag);
}

/* ---- shared pieces ---- */

/* The certificate, each value tied to its result.json field. */
static void html_optimality(arw__text *b, const arw_json_allocation *al)
{
    const char *g = al->guarantee ? al->guarantee : "";
    arw__text_str(b, "<p>");
    if (strcmp(g, "global") == 0 || strcmp(g, "local") == 0) {
        arw__text_str(b, "Optimality: certified <span data-field=\"optimality.guarantee\">");
        arw__text_xml(b, g);
        arw__text_str(b, "</span> least cost: KKT residual ");
        sb_data(b, "span", "optimality.kkt_residual", -1, -1, al->kkt_residual, 2, NULL);
        if (strcmp(g, "global") == 0) {
            arw__text_str(b, "; the cost is proved within ");
            sb_data(b, "span", "optimality.duality_gap", -1, -1, al->duality_gap, 2, NULL);
            arw__text_str(b, " of the least by the dual bound");
        } else {
            arw__text_str(b, "; with CEP limits the problem need not be convex");
        }
    } else if (strcmp(g, "exhaustive") == 0) {
        arw__text_str(b, "Optimality: <span data-field=\"optimality.guarantee\">exhaustive</span>");
    } else {
        arw__text_str(b, "Infeasibility proved (<span data-field=\"optimality.guarantee\">");
        arw__text_xml(b, g);
        arw__text_str(b, "</span>)");
    }
    arw__text_str(b, ". Method: <span data-field=\"optimality.method\">");
    arw__text_xml(b, al->method ? al->method : "");
    arw__text_str(b, "</span>.</p>\n");
}

static const arw_requirement *req_of(const arw__report_doc *d, size_t k, size_t *mission)
{
    arw_report_row row;
    if (arw_report_requirement(d->content, k, &row) != ARW_OK)
        return NULL;
    if (mission)
        *mission = row.mission;
    return arw_requirements_get(d->reqs[row.mission], row.requirement);
}

/* "at 10 h", "at 20, 72 h", "over 0 to 10 h" */
static void sb_times(arw__text *b, const arw_requirement *q)
{
    char x[40], y[40];
    if (q->window) {
        sb_fmt(b, "over %s to %s h", num(x, q->window_s[0] / ARW_HOUR_S, 10),
               num(y, q->window_s[1] / ARW_HOUR_S, 10));
        return;
    }
    arw__text_str(b, "at ");
    for (size_t i = 0; i < q->time_count && i < 12; i++)
        sb_fmt(b, "%s%s", i ? ", " : "", num(x, q->times_s[i] / ARW_HOUR_S, 10));
    if (q->time_count > 12)
        sb_fmt(b, ", ... (%zu times)", q->time_count);
    arw__text_str(b, " h");
}

static const char *const intro_spec =
    "Each gyro's angle random walk coefficient N (1 sigma: the angle error of the gyro "
    "alone grows as N sqrt(t)), as measured by the Allan-deviation method of IEEE Std 952: "
    "N is read off the Allan deviation's straight line of slope -1/2, sigma(tau) = N / "
    "sqrt(tau), at tau = 1 in the unit used. With sigma in deg/h and tau = 1 h it gives N "
    "in deg/sqrt(h); with tau = 1 s it gives N in deg/h sqrt(s) = deg/h/sqrt(Hz). So "
    "1 deg/sqrt(h) = 1 deg/h sqrt(3600 s) = 60 deg/h/sqrt(Hz).";

static const char *const intro_share =
    "Each error's variance is a sum of one part per gyro (the model is linear in K^2 on each "
    "body axis), so for a scalar quantity (east, north, heading, tilt) the shares are exact. "
    "For a horizontal quantity the share is that of the trace of the 2x2 east-north "
    "covariance: exact for DRMS squared, and the split used for CEP, which is not a sum of "
    "per-gyro parts.";

static const char *const intro_worse =
    "Each gyro in turn 10 % worse (its ARW coefficient times 1.1, the others unchanged): the "
    "margin recomputed by a new search of the required times or window, and the linear "
    "estimate value * sqrt(1 + 0.21 share) at the old worst time (exact for sigma and DRMS "
    "when the worst time does not move).";

/* ---- plots ---- */

static char *attitude_plot(const arw__report_doc *d, size_t m)
{
    size_t n = arw_report_curve_length(d->content, m);
    double *v = malloc(4 * (n ? n : 1) * sizeof *v);
    if (!v)
        return NULL;
    for (size_t k = 0; k < n; k++) {
        arw_report_point p;
        arw_report_curve_point(d->content, m, k, &p);
        v[k] = p.time_s / ARW_HOUR_S;
        /* heading as a compass reads it, 0 to 360 deg (270, not -90) */
        double hdg = fmod(p.heading_rad / ARW_DEG_TO_RAD, 360.0);
        v[n + k] = hdg < 0.0 ? hdg + 360.0 : hdg;
        v[2 * n + k] = p.pitch_rad / ARW_DEG_TO_RAD;
        v[3 * n + k] = p.roll_rad / ARW_DEG_TO_RAD;
    }
    arw__svg_series s[3] = {
        {"heading", v, v + n, n, NULL, NULL, ARW__SVG_SOLID, 0},
        {"pitch", v, v + 2 * n, n, NULL, NULL, ARW__SVG_SOLID, 1},
        {"roll", v, v + 3 * n, n, NULL, NULL, ARW__SVG_DASHED, 2},
    };
    char title[200];
    snprintf(title, sizeof title, "Attitude history: %s", d->missions[m].label);
    arw__svg_plot p = {title, "time (h)", "angle (deg; heading 0 to 360)", 700, 300, s, 3, NULL, 0, false, false};
    char *svg = arw__svg_render_plot(&p);
    free(v);
    return svg;
}

static char *requirement_plot(const arw__report_doc *d, size_t k)
{
    size_t m = 0;
    const arw_requirement *q = req_of(d, k, &m);
    const double *curve = arw_report_requirement_curve(d->content, k);
    size_t n = arw_report_curve_length(d->content, m);
    if (!q || !curve)
        return NULL;
    const arw_json_alloc_row *ar = &d->alloc->rows[k];
    const arw_json_report_row *rr = &d->rows->rows[k];
    double to_unit = q->limit_value / q->limit_si;
    size_t nt = q->window ? 2 : q->time_count;
    double *v = malloc((2 * n + 3 * nt + 2) * sizeof *v);
    if (!v)
        return NULL;
    double *x = v, *y = v + n, *tx = v + 2 * n, *ty = tx + nt, *tz = ty + nt, *w = tz + nt;
    for (size_t i = 0; i < n; i++) {
        arw_report_point p;
        arw_report_curve_point(d->content, m, i, &p);
        x[i] = p.time_s / ARW_HOUR_S;
        y[i] = curve[i] * to_unit;
    }
    for (size_t i = 0; i < nt; i++) {
        tx[i] = (q->window ? q->window_s[i] : q->times_s[i]) / ARW_HOUR_S;
        ty[i] = q->limit_value;
        tz[i] = 0.0;
    }
    w[0] = rr->worst_time_h;
    w[1] = rr->predicted;
    arw__svg_series s[3];
    size_t ns = 0;
    char label[160];
    snprintf(label, sizeof label, "%s %s", ar->quantity, ar->statistic);
    s[ns++] = (arw__svg_series){label, x, y, n, NULL, NULL, ARW__SVG_SOLID, 0};
    if (q->window)
        s[ns++] = (arw__svg_series){"required window", tx, ty, 2, tz, ty, ARW__SVG_DASHED, 2};
    else
        s[ns++] = (arw__svg_series){"required times", tx, ty, nt, NULL, NULL, ARW__SVG_POINTS, 2};
    s[ns++] = (arw__svg_series){"worst (predicted)", w, w + 1, 1, NULL, NULL, ARW__SVG_POINTS, 3};
    char limit[80], title[240], ylab[120];
    char b1[40];
    snprintf(limit, sizeof limit, "limit %s %s", num(b1, q->limit_value, 6), q->limit_unit);
    arw__svg_hline h = {q->limit_value, limit};
    snprintf(title, sizeof title, "%s / %s: %s %s", ar->profile, ar->id, ar->quantity, ar->statistic);
    snprintf(ylab, sizeof ylab, "%s (%s)", ar->statistic, q->limit_unit);
    arw__svg_plot p = {title, "time (h)", ylab, 700, 300, s, ns, &h, 1, true, false};
    char *svg = arw__svg_render_plot(&p);
    free(v);
    return svg;
}

static char *share_plot(const arw__report_doc *d)
{
    size_t n = d->rows->row_count;
    const char **cat = calloc(n ? n : 1, sizeof *cat);
    char (*names)[160] = calloc(n ? n : 1, sizeof *names);
    double *val = calloc(3 * (n ? n : 1), sizeof *val);
    char *svg = NULL;
    if (cat && names && val) {
        for (size_t k = 0; k < n; k++) {
            snprintf(names[k], sizeof names[k], "%s / %s", d->rows->rows[k].profile, d->rows->rows[k].id);
            cat[k] = names[k];
            for (int i = 0; i < 3; i++)
                val[3 * k + (size_t)i] = d->rows->rows[k].share[i];
        }
        static const char *const parts[3] = {"gyro x", "gyro y", "gyro z"};
        arw__svg_bars b = {"Each gyro's share of each error (at its worst time)", "share of the variance",
                           cat, n, parts, 3, val, true, 700};
        svg = arw__svg_render_bars(&b);
    }
    free(cat);
    free(names);
    free(val);
    return svg;
}

static bool put_svg(arw__text *b, char *svg)
{
    if (!svg) {
        b->failed = 1;
        return false;
    }
    arw__text_str(b, "<figure>");
    arw__text_str(b, svg);
    arw__text_str(b, "</figure>\n");
    free(svg);
    return true;
}

/* ---- HTML ---- */

static const char css[] =
    "body{font-family:'DejaVu Sans',Arial,sans-serif;font-size:10pt;color:#111;max-width:190mm;"
    "margin:1em auto;padding:0 1em}\n"
    "h1{font-size:16pt}h2{font-size:13pt;border-bottom:1px solid #888;margin-top:1.4em}\n"
    "table{border-collapse:collapse;margin:0.5em 0;page-break-inside:avoid;break-inside:avoid}\n"
    "th,td{border:1px solid #999;padding:2px 6px;text-align:left}td.n{text-align:right}\n"
    "th{background:#eee}figure{margin:0.5em 0;page-break-inside:avoid;break-inside:avoid}\n"
    "figure svg{max-width:100%;height:auto}\n"
    ".status{padding:4px 8px;border:2px solid #2a2;font-weight:bold}\n"
    ".status.infeasible{border-color:#c00;color:#c00}\n"
    ".bind{font-weight:bold}code{font-size:9pt;word-break:break-all}\n"
    "@page{size:A4;margin:15mm}\n"
    "@media print{body{max-width:none;margin:0;padding:0}h2{page-break-after:avoid;"
    "break-after:avoid}}\n";

char *arw__report_html(const arw__report_doc *d)
{
    arw__text b = {0};
    const arw_json_allocation *al = d->alloc;
    size_t nr = d->rows->row_count;
    arw__text_str(&b, "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n"
               "<meta charset=\"utf-8\"/>\n<title>arwalloc: gyro ARW requirement report</title>\n<style>\n");
    arw__text_str(&b, css);
    arw__text_str(&b, "</style>\n</head>\n<body>\n<h1>Gyro ARW requirement report</h1>\n");
    sb_fmt(&b, "<p class=\"status%s\" data-field=\"feasible\" data-value=\"%s\">%s</p>\n",
           al->feasible ? "" : " infeasible", al->feasible ? "true" : "false",
           al->feasible ? "Feasible: the gyros below meet every requirement."
                        : "INFEASIBLE: no allowed gyros meet every requirement. The gyros below are "
                          "the best allowed; the values are what they achieve.");
    html_optimality(&b, al);

    /* the summary a buyer signs: the stated specification and the margins
     * it keeps; the evidence follows */
    if (al->design_margin_percent >= 0.0 && al->stated_predicted) {
        arw__text_str(&b, "<h2>Summary: the gyro specification</h2>\n<p>Each gyro's ARW shall not "
                          "exceed the stated value: ");
        if (al->grade[0])
            arw__text_str(&b, "the ARW of the grade chosen, as quoted.");
        else {
            arw__text_str(&b, "the least-cost ARW less a design margin of ");
            sb_data(&b, "span", "specification.design_margin_percent", -1, -1, al->design_margin_percent, 4, NULL);
            arw__text_str(&b, " %, rounded down to 2 significant digits.");
        }
        arw__text_str(&b, "</p>\n<table>\n<tr><th>gyro</th><th>shall not exceed (deg/sqrt(h))</th>"
                          "<th>(deg/h/sqrt(Hz))</th><th>least-cost value (deg/sqrt(h))</th></tr>\n");
        for (int i = 0; i < 3; i++) {
            sb_fmt(&b, "<tr><td>%s</td>", axes[i]);
            sb_data(&b, "td", "specification.arw_deg_per_sqrt_h", -1, i, al->stated_arw_deg_per_sqrt_h[i], 6, NULL);
            sb_data(&b, "td", "specification.arw_deg_per_h_per_sqrt_hz", -1, i,
                    al->stated_arw_deg_per_sqrt_h[i] * ARW_DEG_PER_SQRT_H_TO_DEG_PER_H_PER_SQRT_HZ, 6, NULL);
            sb_data(&b, "td", "arw_deg_per_sqrt_h", -1, i, al->arw_deg_per_sqrt_h[i], 6, NULL);
            arw__text_str(&b, "</tr>\n");
        }
        arw__text_str(&b, "</table>\n<table>\n<tr><th>profile</th><th>id</th><th>limit</th><th>unit</th>"
                          "<th>at the stated ARW</th><th>margin (%)</th><th>margin at the optimum (%)</th></tr>\n");
        for (size_t k = 0; k < nr; k++) {
            arw__text_str(&b, "<tr><td>");
            arw__text_xml(&b, al->rows[k].profile);
            arw__text_str(&b, "</td><td>");
            arw__text_xml(&b, al->rows[k].id);
            arw__text_str(&b, "</td>");
            sb_data(&b, "td", "requirements.limit", (long)k, -1, al->rows[k].limit, 10, NULL);
            arw__text_str(&b, "<td>");
            arw__text_xml(&b, al->rows[k].unit);
            arw__text_str(&b, "</td>");
            sb_data(&b, "td", "specification.requirements.predicted", (long)k, -1, al->stated_predicted[k], 6, NULL);
            sb_data(&b, "td", "specification.requirements.margin_percent", (long)k, -1,
                    al->stated_margin_percent[k], PCT, NULL);
            sb_data(&b, "td", "requirements.margin_percent", (long)k, -1, al->rows[k].margin_percent, PCT, NULL);
            arw__text_str(&b, "</tr>\n");
        }
        arw__text_str(&b, "</table>\n");
    }

    /* mission summary */
    arw__text_str(&b, "<h2>1. Mission</h2>\n<table>\n<tr><th>profile</th><th>latitude (deg)</th>"
               "<th>duration (h)</th><th>description</th></tr>\n");
    for (size_t m = 0; m < d->n_missions; m++) {
        arw__text_str(&b, "<tr><td>");
        arw__text_xml(&b, d->missions[m].label);
        arw__text_str(&b, "</td>");
        sb_data(&b, "td", "inputs.profiles.latitude_deg", (long)m, -1, d->missions[m].latitude_deg, 10, NULL);
        sb_data(&b, "td", "inputs.profiles.duration_h", (long)m, -1, d->missions[m].duration_h, 10, NULL);
        arw__text_str(&b, "<td>");
        arw__text_xml(&b, d->missions[m].description);
        arw__text_str(&b, "</td></tr>\n");
    }
    arw__text_str(&b, "</table>\n");
    for (size_t m = 0; m < d->n_missions; m++)
        put_svg(&b, attitude_plot(d, m));

    /* requirements */
    arw__text_str(&b, "<h2>2. Requirements</h2>\n<table>\n<tr><th>profile</th><th>id</th><th>quantity</th>"
               "<th>statistic</th><th>limit</th><th>unit</th><th>when</th></tr>\n");
    for (size_t k = 0; k < nr; k++) {
        const arw_json_alloc_row *r = &al->rows[k];
        const arw_requirement *q = req_of(d, k, NULL);
        arw__text_str(&b, "<tr><td>");
        arw__text_xml(&b, r->profile);
        arw__text_str(&b, "</td><td>");
        arw__text_xml(&b, r->id);
        arw__text_str(&b, "</td><td>");
        arw__text_xml(&b, r->quantity);
        arw__text_str(&b, "</td><td>");
        arw__text_xml(&b, r->statistic);
        arw__text_str(&b, "</td>");
        sb_data(&b, "td", "requirements.limit", (long)k, -1, r->limit, 10, NULL);
        arw__text_str(&b, "<td>");
        arw__text_xml(&b, r->unit);
        arw__text_str(&b, "</td><td>");
        if (q)
            sb_times(&b, q);
        arw__text_str(&b, "</td></tr>\n");
    }
    arw__text_str(&b, "</table>\n");

    /* specification */
    arw__text_str(&b, "<h2>3. Gyro specification</h2>\n<p>");
    arw__text_xml(&b, intro_spec);
    arw__text_str(&b, "</p>\n<table>\n<tr><th>gyro</th><th>ARW N (deg/sqrt(h), 1 sigma)</th>"
               "<th>ARW N (deg/h/sqrt(Hz))</th>");
    if (al->grade[0])
        arw__text_str(&b, "<th>grade</th>");
    arw__text_str(&b, "</tr>\n");
    for (int i = 0; i < 3; i++) {
        sb_fmt(&b, "<tr><td>%s</td>", axes[i]);
        sb_data(&b, "td", "arw_deg_per_sqrt_h", -1, i, al->arw_deg_per_sqrt_h[i], 6, NULL);
        sb_data(&b, "td", "arw_deg_per_h_per_sqrt_hz", -1, i,
                al->arw_deg_per_sqrt_h[i] * ARW_DEG_PER_SQRT_H_TO_DEG_PER_H_PER_SQRT_HZ, 6, NULL);
        if (al->grade[0]) {
            arw__text_str(&b, "<td>");
            arw__text_xml(&b, al->grade[i]);
            arw__text_str(&b, "</td>");
        }
        arw__text_str(&b, "</tr>\n");
    }
    arw__text_str(&b, "</table>\n<p>Total cost: ");
    sb_data(&b, "span", "cost", -1, -1, al->cost, 8, NULL);
    arw__text_str(&b, al->feasible ? "</p>\n" : " (the best gyros allowed)</p>\n");

    /* compliance */
    arw__text_str(&b, "<h2>4. Requirements against the prediction</h2>\n<table>\n<tr><th>profile</th>"
               "<th>id</th><th>predicted</th><th>limit</th><th>unit</th><th>margin (%)</th>"
               "<th>binding</th><th>worst time (h)</th></tr>\n");
    for (size_t k = 0; k < nr; k++) {
        const arw_json_alloc_row *r = &al->rows[k];
        sb_fmt(&b, "<tr%s><td>", r->binding ? " class=\"bind\"" : "");
        arw__text_xml(&b, r->profile);
        arw__text_str(&b, "</td><td>");
        arw__text_xml(&b, r->id);
        arw__text_str(&b, "</td>");
        sb_data(&b, "td", "requirements.predicted", (long)k, -1, r->predicted, 6, NULL);
        sb_data(&b, "td", "requirements.limit", (long)k, -1, r->limit, 10, NULL);
        arw__text_str(&b, "<td>");
        arw__text_xml(&b, r->unit);
        arw__text_str(&b, "</td>");
        sb_data(&b, "td", "requirements.margin_percent", (long)k, -1, r->margin_percent, PCT, NULL);
        sb_fmt(&b, "<td data-field=\"requirements.binding\" data-req=\"%zu\" data-value=\"%s\">%s</td>", k,
               r->binding ? "true" : "false", r->binding ? "yes" : "no");
        sb_data(&b, "td", "requirements.worst_time_h", (long)k, -1, r->worst_time_h, 6, NULL);
        arw__text_str(&b, "</tr>\n");
    }
    arw__text_str(&b, "</table>\n<p>Binding: ");
    size_t nb = 0;
    for (size_t k = 0; k < nr; k++) {
        if (!al->rows[k].binding)
            continue;
        arw__text_str(&b, nb++ ? ", " : "");
        arw__text_xml(&b, al->rows[k].profile);
        arw__text_str(&b, " / ");
        arw__text_xml(&b, al->rows[k].id);
    }
    arw__text_str(&b, nb ? ".</p>\n" : "none.</p>\n");
    if (!al->feasible) {
        arw__text_str(&b, "<p>Best achievable with the best gyros allowed:</p>\n<table>\n<tr><th>id</th>"
                   "<th>best achievable</th><th>limit</th><th>unit</th></tr>\n");
        for (size_t k = 0; k < nr; k++) {
            arw__text_str(&b, "<tr><td>");
            arw__text_xml(&b, al->rows[k].id);
            arw__text_str(&b, "</td>");
            sb_data(&b, "td", "requirements.best_achievable", (long)k, -1, al->rows[k].best, 6, NULL);
            sb_data(&b, "td", "requirements.limit", (long)k, -1, al->rows[k].limit, 10, NULL);
            arw__text_str(&b, "<td>");
            arw__text_xml(&b, al->rows[k].unit);
            arw__text_str(&b, "</td></tr>\n");
        }
        arw__text_str(&b, "</table>\n");
    }

    /* curves */
    arw__text_str(&b, "<h2>5. Errors over the mission</h2>\n<p>Each required statistic over the mission "
               "(closed model), with its limit, the required times or window, and the worst "
               "point.</p>\n");
    for (size_t k = 0; k < nr; k++)
        put_svg(&b, requirement_plot(d, k));

    /* shares */
    arw__text_str(&b, "<h2>6. Each gyro's share</h2>\n<p>");
    arw__text_xml(&b, intro_share);
    arw__text_str(&b, "</p>\n");
    put_svg(&b, share_plot(d));
    arw__text_str(&b, "<table>\n<tr><th>profile</th><th>id</th><th>at (h)</th><th>gyro x (%)</th>"
               "<th>gyro y (%)</th><th>gyro z (%)</th></tr>\n");
    for (size_t k = 0; k < nr; k++) {
        const arw_json_report_row *w = &d->rows->rows[k];
        arw__text_str(&b, "<tr><td>");
        arw__text_xml(&b, w->profile);
        arw__text_str(&b, "</td><td>");
        arw__text_xml(&b, w->id);
        arw__text_str(&b, "</td>");
        sb_data(&b, "td", "report.requirements.worst_time_h", (long)k, -1, w->worst_time_h, 6, NULL);
        for (int i = 0; i < 3; i++) {
            char full[40], shown[40];
            sb_fmt(&b, "<td class=\"n\" data-field=\"report.requirements.share\" data-req=\"%zu\" data-axis=\"%s\" "
                       "data-value=\"%s\">%s</td>",
                   k, axes[i], num(full, w->share[i], 17), num(shown, 100.0 * w->share[i], 4));
        }
        arw__text_str(&b, "</tr>\n");
    }
    arw__text_str(&b, "</table>\n");

    /* sensitivity */
    arw__text_str(&b, "<h2>7. A gyro 10 % worse</h2>\n<p>");
    arw__text_xml(&b, intro_worse);
    arw__text_str(&b, "</p>\n<table>\n<tr><th>profile</th><th>id</th><th>margin (%)</th>"
               "<th>x worse: margin (%)</th><th>y worse: margin (%)</th><th>z worse: margin (%)</th>"
               "<th>linear estimate x / y / z (%)</th></tr>\n");
    for (size_t k = 0; k < nr; k++) {
        const arw_json_report_row *w = &d->rows->rows[k];
        arw__text_str(&b, "<tr><td>");
        arw__text_xml(&b, w->profile);
        arw__text_str(&b, "</td><td>");
        arw__text_xml(&b, w->id);
        arw__text_str(&b, "</td>");
        sb_data(&b, "td", "requirements.margin_percent", (long)k, -1, al->rows[k].margin_percent, PCT, NULL);
        for (int i = 0; i < 3; i++)
            sb_data(&b, "td", "report.requirements.worse_margin_percent", (long)k, i, w->worse_margin_percent[i], PCT, NULL);
        arw__text_str(&b, "<td>");
        for (int i = 0; i < 3; i++) {
            arw__text_str(&b, i ? " / " : "");
            sb_data(&b, "span", "report.requirements.worse_linear_margin_percent", (long)k, i,
                    w->worse_linear_margin_percent[i], PCT, NULL);
        }
        arw__text_str(&b, "</td></tr>\n");
    }
    arw__text_str(&b, "</table>\n");

    /* model */
    arw__text_str(&b, "<h2>8. Model</h2>\n<p>The allocation and the curves use the closed model (complete "
               "closed-form responses of the Ren, Du and Shao (2013) error model, exact modal "
               "frequencies, cross terms). The exact model (Van Loan matrix-exponential covariance "
               "of the same linear system) re-evaluates each requirement at its worst time:</p>\n"
               "<table>\n<tr><th>profile</th><th>id</th><th>binding</th><th>at (h)</th><th>closed</th>"
               "<th>exact</th><th>unit</th><th>relative difference</th></tr>\n");
    for (size_t k = 0; k < nr; k++) {
        const arw_json_report_row *w = &d->rows->rows[k];
        sb_fmt(&b, "<tr%s><td>", al->rows[k].binding ? " class=\"bind\"" : "");
        arw__text_xml(&b, w->profile);
        arw__text_str(&b, "</td><td>");
        arw__text_xml(&b, w->id);
        sb_fmt(&b, "</td><td>%s</td>", al->rows[k].binding ? "yes" : "no");
        sb_data(&b, "td", "report.requirements.worst_time_h", (long)k, -1, w->worst_time_h, 6, NULL);
        sb_data(&b, "td", "report.requirements.predicted", (long)k, -1, w->predicted, 12, NULL);
        sb_data(&b, "td", "report.requirements.exact", (long)k, -1, w->exact, 12, NULL);
        arw__text_str(&b, "<td>");
        arw__text_xml(&b, w->unit);
        arw__text_str(&b, "</td>");
        sb_data(&b, "td", "report.requirements.relative_difference", (long)k, -1, w->relative_difference, 3, NULL);
        arw__text_str(&b, "</tr>\n");
    }
    arw__text_str(&b, "</table>\n");

    /* traceability */
    sb_fmt(&b, "<h2>9. Traceability</h2>\n<p>arwalloc <span data-field=\"arwalloc_version\">%s"
               "</span>. SHA-256 (FIPS 180-4) of every input, as embedded in result.json:</p>\n"
               "<table>\n<tr><th>input</th><th>name</th><th>bytes</th><th>SHA-256</th></tr>\n",
           arw_version());
    const arw_json_inputs *in = d->inputs;
    for (size_t i = 0; i < in->profile_count + 2; i++) {
        const arw_json_input *x = i < in->profile_count ? &in->profiles[i]
                                  : i == in->profile_count ? in->requirements
                                                           : in->cost;
        if (!x)
            continue;
        char hex[ARW_SHA256_HEX_SIZE];
        arw_sha256_hex(x->text, x->len, hex);
        sb_fmt(&b, "<tr><td>%s</td><td>", i < in->profile_count ? "profile"
                                          : i == in->profile_count ? "requirements" : "cost");
        arw__text_xml(&b, x->label);
        sb_fmt(&b, "</td><td class=\"n\">%zu</td><td><code data-field=\"inputs.sha256\" data-req=\"%zu\">"
               "%s</code></td></tr>\n", x->len, i, hex);
        if (i < in->profile_count && x->csv_path && x->csv_sha256) {
            arw__text_str(&b, "<tr><td>attitude CSV (read, not embedded)</td><td>");
            arw__text_xml(&b, x->csv_path);
            sb_fmt(&b, "</td><td class=\"n\"></td><td><code data-field=\"inputs.attitude_csv.sha256\" "
                       "data-req=\"%zu\">%s</code></td></tr>\n", i, x->csv_sha256);
        }
    }
    arw__text_str(&b, "</table>\n");
    if (!in->requirements)
        arw__text_str(&b, "<p>Requirements: each profile's own.</p>\n");
    if (!in->cost)
        arw__text_str(&b, "<p>Cost model: the first profile's that has one.</p>\n");
    arw__text_str(&b, "</body>\n</html>\n");
    return arw__text_finish(&b);
}

/* ---- Markdown ---- */

char *arw__report_markdown(const arw__report_doc *d)
{
    arw__text b = {0};
    char v1[40], v2[40], v3[40], v4[40];
    const arw_json_allocation *al = d->alloc;
    size_t nr = d->rows->row_count;
    arw__text_str(&b, "# Gyro ARW requirement report\n\n");
    arw__text_str(&b, al->feasible ? "**Feasible**: the gyros below meet every requirement.\n\n"
                            : "**INFEASIBLE**: no allowed gyros meet every requirement. The gyros "
                              "below are the best allowed; the values are what they achieve.\n\n");
    char v_opt[400];
    optimality_text(v_opt, sizeof v_opt, al);
    arw__text_str(&b, v_opt);
    arw__text_str(&b, "\n\n");
    if (al->design_margin_percent >= 0.0 && al->stated_predicted) {
        arw__text_str(&b, "## Summary: the gyro specification\n\nEach gyro's ARW shall not exceed the "
                          "stated value: ");
        if (al->grade[0])
            arw__text_str(&b, "the ARW of the grade chosen, as quoted.\n\n");
        else
            sb_fmt(&b, "the least-cost ARW less a design margin of %s %%, rounded down to 2 significant "
                       "digits.\n\n", num(v1, al->design_margin_percent, 4));
        arw__text_str(&b, "| gyro | shall not exceed (deg/sqrt(h)) | (deg/h/sqrt(Hz)) | least-cost value "
                          "(deg/sqrt(h)) |\n|---|---|---|---|\n");
        for (int i = 0; i < 3; i++)
            sb_fmt(&b, "| %s | %s | %s | %s |\n", axes[i], num(v1, al->stated_arw_deg_per_sqrt_h[i], 6),
                   num(v2, al->stated_arw_deg_per_sqrt_h[i] * ARW_DEG_PER_SQRT_H_TO_DEG_PER_H_PER_SQRT_HZ, 6),
                   num(v3, al->arw_deg_per_sqrt_h[i], 6));
        arw__text_str(&b, "\n| profile | id | limit | unit | at the stated ARW | margin (%) | margin at the "
                          "optimum (%) |\n|---|---|---|---|---|---|---|\n");
        for (size_t k = 0; k < nr; k++) {
            arw__text_str(&b, "| ");
            sb_md(&b, al->rows[k].profile);
            arw__text_str(&b, " | ");
            sb_md(&b, al->rows[k].id);
            sb_fmt(&b, " | %s | ", num(v1, al->rows[k].limit, 10));
            sb_md(&b, al->rows[k].unit);
            sb_fmt(&b, " | %s | %s | %s |\n", num(v2, al->stated_predicted[k], 6),
                   num(v3, al->stated_margin_percent[k], PCT), num(v4, al->rows[k].margin_percent, PCT));
        }
        arw__text_str(&b, "\n");
    }
    arw__text_str(&b, "Plots: see report.html.\n\n## 1. Mission\n\n| profile | latitude (deg) | duration (h) | "
               "description |\n|---|---|---|---|\n");
    for (size_t m = 0; m < d->n_missions; m++) {
        arw__text_str(&b, "| ");
        sb_md(&b, d->missions[m].label);
        sb_fmt(&b, " | %s | %s | ", num(v1, d->missions[m].latitude_deg, 10),
               num(v2, d->missions[m].duration_h, 10));
        sb_md(&b, d->missions[m].description);
        arw__text_str(&b, " |\n");
    }
    arw__text_str(&b, "\n## 2. Requirements\n\n| profile | id | quantity | statistic | limit | unit | when |\n"
               "|---|---|---|---|---|---|---|\n");
    for (size_t k = 0; k < nr; k++) {
        const arw_json_alloc_row *r = &al->rows[k];
        const arw_requirement *q = req_of(d, k, NULL);
        arw__text_str(&b, "| ");
        sb_md(&b, r->profile);
        arw__text_str(&b, " | ");
        sb_md(&b, r->id);
        sb_fmt(&b, " | %s | ", r->quantity);
        sb_md(&b, r->statistic);
        sb_fmt(&b, " | %s | %s | ", num(v1, r->limit, 10), r->unit);
        if (q)
            sb_times(&b, q);
        arw__text_str(&b, " |\n");
    }
    sb_fmt(&b, "\n## 3. Gyro specification\n\n%s\n\n| gyro | ARW N (deg/sqrt(h), 1 sigma) | "
               "ARW N (deg/h/sqrt(Hz)) |%s\n|---|---|---|%s\n",
           intro_spec, al->grade[0] ? " grade |" : "", al->grade[0] ? "---|" : "");
    for (int i = 0; i < 3; i++) {
        sb_fmt(&b, "| %s | %s | %s |", axes[i], num(v1, al->arw_deg_per_sqrt_h[i], 6),
               num(v2, al->arw_deg_per_sqrt_h[i] * ARW_DEG_PER_SQRT_H_TO_DEG_PER_H_PER_SQRT_HZ, 6));
        if (al->grade[0]) {
            arw__text_str(&b, " ");
            sb_md(&b, al->grade[i]);
            arw__text_str(&b, " |");
        }
        arw__text_str(&b, "\n");
    }
    sb_fmt(&b, "\nTotal cost: %s%s\n\n", num(v1, al->cost, 8), al->feasible ? "" : " (the best gyros allowed)");
    arw__text_str(&b, "## 4. Requirements against the prediction\n\n| profile | id | predicted | limit | unit | "
               "margin (%) | binding | worst time (h) |\n|---|---|---|---|---|---|---|---|\n");
    for (size_t k = 0; k < nr; k++) {
        const arw_json_alloc_row *r = &al->rows[k];
        arw__text_str(&b, "| ");
        sb_md(&b, r->profile);
        arw__text_str(&b, " | ");
        sb_md(&b, r->id);
        sb_fmt(&b, " | %s | %s | %s | %s | %s | %s |\n", num(v1, r->predicted, 6), num(v2, r->limit, 10),
               r->unit, num(v3, r->margin_percent, PCT), r->binding ? "**yes**" : "no",
               num(v4, r->worst_time_h, 6));
    }
    if (!al->feasible) {
        arw__text_str(&b, "\nBest achievable with the best gyros allowed:\n\n| id | best achievable | limit | unit |\n"
                   "|---|---|---|---|\n");
        for (size_t k = 0; k < nr; k++) {
            arw__text_str(&b, "| ");
            sb_md(&b, al->rows[k].id);
            sb_fmt(&b, " | %s | %s | %s |\n", num(v1, al->rows[k].best, 6), num(v2, al->rows[k].limit, 10),
                   al->rows[k].unit);
        }
    }
    sb_fmt(&b, "\n## 5. Each gyro's share\n\n%s\n\n| profile | id | at (h) | gyro x (%%) | gyro y (%%) | "
               "gyro z (%%) |\n|---|---|---|---|---|---|\n", intro_share);
    for (size_t k = 0; k < nr; k++) {
        const arw_json_report_row *w = &d->rows->rows[k];
        arw__text_str(&b, "| ");
        sb_md(&b, w->profile);
        arw__text_str(&b, " | ");
        sb_md(&b, w->id);
        sb_fmt(&b, " | %s | %s | %s | %s |\n", num(v1, w->worst_time_h, 6), num(v2, 100 * w->share[0], 4),
               num(v3, 100 * w->share[1], 4), num(v4, 100 * w->share[2], 4));
    }
    sb_fmt(&b, "\n## 6. A gyro 10 %% worse\n\n%s\n\n| profile | id | margin (%%) | x worse (%%) | "
               "y worse (%%) | z worse (%%) | linear estimate x / y / z (%%) |\n"
               "|---|---|---|---|---|---|---|\n", intro_worse);
    for (size_t k = 0; k < nr; k++) {
        const arw_json_report_row *w = &d->rows->rows[k];
        arw__text_str(&b, "| ");
        sb_md(&b, w->profile);
        arw__text_str(&b, " | ");
        sb_md(&b, w->id);
        sb_fmt(&b, " | %s | %s | %s | %s | ", num(v1, al->rows[k].margin_percent, PCT),
               num(v2, w->worse_margin_percent[0], PCT), num(v3, w->worse_margin_percent[1], PCT),
               num(v4, w->worse_margin_percent[2], PCT));
        sb_fmt(&b, "%s / %s / %s |\n", num(v1, w->worse_linear_margin_percent[0], PCT),
               num(v2, w->worse_linear_margin_percent[1], PCT), num(v3, w->worse_linear_margin_percent[2], PCT));
    }
    arw__text_str(&b, "\n## 7. Model\n\nThe allocation and the curves use the closed model; the exact model "
               "(Van Loan) re-evaluates each requirement at its worst time.\n\n| profile | id | binding | "
               "at (h) | closed | exact | unit | relative difference |\n|---|---|---|---|---|---|---|---|\n");
    for (size_t k = 0; k < nr; k++) {
        const arw_json_report_row *w = &d->rows->rows[k];
        arw__text_str(&b, "| ");
        sb_md(&b, w->profile);
        arw__text_str(&b, " | ");
        sb_md(&b, w->id);
        sb_fmt(&b, " | %s | %s | %s | %s | %s | ", al->rows[k].binding ? "yes" : "no",
               num(v1, w->worst_time_h, 6), num(v2, w->predicted, 12), num(v3, w->exact, 12), w->unit);
        sb_fmt(&b, "%s |\n", num(v1, w->relative_difference, 3));
    }
    sb_fmt(&b, "\n## 8. Traceability\n\narwalloc %s. SHA-256 (FIPS 180-4) of every input, as embedded in "
               "result.json:\n\n| input | name | bytes | SHA-256 |\n|---|---|---|---|\n", arw_version());
    const arw_json_inputs *in = d->inputs;
    for (size_t i = 0; i < in->profile_count + 2; i++) {
        const arw_json_input *x = i < in->profile_count ? &in->profiles[i]
                                  : i == in->profile_count ? in->requirements
                                                           : in->cost;
        if (!x)
            continue;
        char hex[ARW_SHA256_HEX_SIZE];
        arw_sha256_hex(x->text, x->len, hex);
        sb_fmt(&b, "| %s | ", i < in->profile_count ? "profile" : i == in->profile_count ? "requirements" : "cost");
        sb_md(&b, x->label);
        sb_fmt(&b, " | %zu | `%s` |\n", x->len, hex);
        if (i < in->profile_count && x->csv_path && x->csv_sha256) {
            arw__text_str(&b, "| attitude CSV (read, not embedded) | ");
            sb_md(&b, x->csv_path);
            sb_fmt(&b, " | | `%s` |\n", x->csv_sha256);
        }
    }
    return arw__text_finish(&b);
}

/* ---- CSV ---- */

static void csv_field(arw__text *b, const char *t)
{
    arw__text_str(b, "\"");
    for (; *t; t++)
        arw__text_add(b, *t == '"' ? "\"\"" : t, *t == '"' ? 2 : 1);
    arw__text_str(b, "\"");
}

char *arw__report_csv(const arw__report_doc *d)
{
    static const struct {
        const char *key;
        arw_output m;
        int horizontal; /* 1 position, 2 velocity */
        double scale;
    } cols[] = {
        {"position_east_m", ARW_OUT_POSITION_EAST, 0, 1},
        {"position_north_m", ARW_OUT_POSITION_NORTH, 0, 1},
        {"position_horizontal_m", ARW_OUT_POSITION_EAST, 1, 1},
        {"velocity_east_mps", ARW_OUT_VELOCITY_EAST, 0, 1},
        {"velocity_north_mps", ARW_OUT_VELOCITY_NORTH, 0, 1},
        {"velocity_horizontal_mps", ARW_OUT_VELOCITY_EAST, 2, 1},
        {"heading_deg", ARW_OUT_HEADING, 0, 1 / ARW_DEG_TO_RAD},
        {"tilt_east_deg", ARW_OUT_TILT_EAST, 0, 1 / ARW_DEG_TO_RAD},
        {"tilt_north_deg", ARW_OUT_TILT_NORTH, 0, 1 / ARW_DEG_TO_RAD},
    };
    arw__text b = {0};
    char v[40];
    arw__text_str(&b, "profile,time_h,attitude_heading_deg,attitude_pitch_deg,attitude_roll_deg");
    for (size_t c = 0; c < sizeof cols / sizeof cols[0]; c++)
        sb_fmt(&b, ",%s", cols[c].key);
    arw__text_str(&b, "\n");
    for (size_t m = 0; m < d->n_missions; m++) {
        size_t n = arw_report_curve_length(d->content, m);
        for (size_t k = 0; k < n; k++) {
            arw_report_point p;
            arw_report_curve_point(d->content, m, k, &p);
            csv_field(&b, d->missions[m].label);
            sb_fmt(&b, ",%s", num(v, p.time_s / ARW_HOUR_S, 17));
            sb_fmt(&b, ",%s", num(v, p.heading_rad / ARW_DEG_TO_RAD, 17));
            sb_fmt(&b, ",%s", num(v, p.pitch_rad / ARW_DEG_TO_RAD, 17));
            sb_fmt(&b, ",%s", num(v, p.roll_rad / ARW_DEG_TO_RAD, 17));
            for (size_t c = 0; c < sizeof cols / sizeof cols[0]; c++) {
                double s = cols[c].horizontal == 1 ? p.errors.position_horizontal_m
                           : cols[c].horizontal == 2 ? p.errors.velocity_horizontal_mps
                                                     : arw_errors_sigma(&p.errors, cols[c].m) * cols[c].scale;
                sb_fmt(&b, ",%s", num(v, s, 17));
            }
            arw__text_str(&b, "\n");
        }
    }
    return arw__text_finish(&b);
}
