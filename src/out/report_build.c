/*
 * out/report_build.c - a report made from its inputs as given
 * (report_build.h).
 */
#include "out/report_build.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "arwalloc/io.h"
#include "arwalloc/report.h"
#include "core/core_internal.h"

const char *const arw__report_file_names[ARW__REPORT_FILES] = {"result.json", "sigma.csv",
                                                                "report.md", "report.html"};

/* A reader's status: out of memory, or a bad input. */
static arw_status input_status(arw_status st)
{
    return st == ARW_ERR_NO_MEMORY ? st : ARW_ERR_INVALID_ARGUMENT;
}

#define QUOTE_MAX ARW__QUOTE_SHORT_MAX
#define quote arw__quote_short

void arw__report_build_free(arw__report_build *b)
{
    if (!b)
        return;
    for (size_t i = 0; i < b->n; i++) {
        if (b->reqs && b->reqs[i] != b->shared)
            arw_requirements_destroy(b->reqs[i]);
        if (b->missions)
            arw_mission_destroy(b->missions[i]);
    }
    arw_requirements_destroy(b->shared);
    arw_cost_destroy(b->cost);
    free(b->missions);
    free(b->reqs);
    free(b->info);
    free(b->labels);
    free(b->written);
    memset(b, 0, sizeof *b);
}

size_t arw__report_build_total(const arw__report_build *b)
{
    size_t total = 0;
    for (size_t i = 0; i < b->n; i++)
        total += arw_requirements_count(b->reqs[i]);
    return total;
}

/* An attitude CSV recorded by digest must be the same bytes now. */
static arw_status check_csv(const arw_json_input *p, size_t i, const arw_mission *m, char *err,
                            size_t err_size)
{
    const char *now = arw_mission_attitude_csv_sha256(m);
    const char *was = p->csv_sha256 ? p->csv_sha256 : "";
    if (strcmp(was, now) == 0)
        return ARW_OK;
    char q1[QUOTE_MAX + 4], q2[QUOTE_MAX + 4];
    const char *path = arw_mission_attitude_csv_path(m);
    if (!now[0] || !was[0])
        arw__set_err(err, err_size, "%s: $.inputs.profiles[%zu].attitude_csv: %s (allowed: the "
                     "record that 'arwalloc allocate --output-dir' writes)",
                     p->label, i, now[0] ? "missing, but the profile reads an attitude CSV"
                                         : "given, but the profile reads no attitude CSV");
    else
        arw__set_err(err, err_size, "%s: attitude CSV '%s': sha256 %.16s... is not the recorded "
                     "%s...: the file changed after the report was made",
                     p->label, quote(q1, path, strlen(path)), now,
                     quote(q2, was, strlen(was) < 16 ? strlen(was) : 16));
    return ARW_ERR_INVALID_ARGUMENT;
}

/* The cost model: the cost input's, or the first profile's. */
static arw_status load_cost(arw__report_build *b, const arw_json_inputs *in, char *err,
                            size_t err_size)
{
    arw_status st;
    if (in->cost) {
        st = arw_cost_parse(in->cost->text, in->cost->len, in->cost->label, &b->cost, err, err_size);
    } else {
        size_t i = 0;
        while (i < b->n && !arw_mission_cost_json(b->missions[i]))
            i++;
        if (i == b->n) {
            arw__set_err(err, err_size, "no cost model: no cost input, and no profile has a "
                         "\"cost\" (allowed: the cost model of the allocation)");
            return ARW_ERR_INVALID_ARGUMENT;
        }
        const char *cj = arw_mission_cost_json(b->missions[i]);
        st = arw_cost_parse(cj, strlen(cj), in->profiles[i].label, &b->cost, err, err_size);
    }
    return st == ARW_OK ? st : input_status(st);
}

arw_status arw__report_build_load(arw__report_build *b, const arw_json_inputs *in, int need_cost,
                                  char *err, size_t err_size)
{
    memset(b, 0, sizeof *b);
    size_t n = in->profile_count;
    if (n == 0 || !in->profiles) {
        arw__set_err(err, err_size, "no profile (allowed: one or more)");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    b->missions = calloc(n, sizeof *b->missions);
    b->reqs = calloc(n, sizeof *b->reqs);
    b->info = calloc(n, sizeof *b->info);
    b->labels = calloc(n, sizeof *b->labels);
    b->written = calloc(n, sizeof *b->written);
    if (!b->missions || !b->reqs || !b->info || !b->labels || !b->written) {
        arw__set_err(err, err_size, "out of memory");
        return ARW_ERR_NO_MEMORY;
    }
    arw_status st;
    if (in->requirements) {
        st = arw_requirements_parse(in->requirements->text, in->requirements->len,
                                    in->requirements->label, 0.0, &b->shared, err, err_size);
        if (st != ARW_OK)
            return input_status(st);
    }
    for (size_t i = 0; i < n; i++) {
        const arw_json_input *p = &in->profiles[i];
        st = arw_mission_parse(p->text, p->len, p->label, p->base_dir, &b->missions[i], err,
                               err_size);
        if (st != ARW_OK)
            return input_status(st);
        b->n = i + 1;
        const arw_mission *m = b->missions[i];
        if (in->from_result && (st = check_csv(p, i, m, err, err_size)) != ARW_OK)
            return st;
        double dur = arw_mission_duration_s(m);
        if (b->shared) {
            st = arw_requirements_check_duration(b->shared, dur, in->requirements->label, err,
                                                 err_size);
            b->reqs[i] = b->shared;
        } else {
            if (!arw_mission_requirements_json(m)) {
                arw__set_err(err, err_size, "%s: no requirements", p->label);
                return ARW_ERR_INVALID_ARGUMENT;
            }
            st = arw_requirements_parse_mission(m, p->label, &b->reqs[i], err, err_size);
        }
        if (st != ARW_OK)
            return input_status(st);
        const char *name = arw_mission_name(m);
        b->info[i] = (arw__report_mission){name[0] ? name : p->label, arw_mission_description(m),
                                           arw_mission_latitude_rad(m) / ARW_DEG_TO_RAD,
                                           dur / ARW_HOUR_S};
        b->labels[i] = b->info[i].label;
        /* the profile as written: with its attitude CSV's record */
        b->written[i] = *p;
        const char *path = arw_mission_attitude_csv_path(m);
        b->written[i].csv_path = path[0] ? path : NULL;
        b->written[i].csv_sha256 = path[0] ? arw_mission_attitude_csv_sha256(m) : NULL;
    }
    b->inputs = *in;
    b->inputs.profiles = b->written;
    if (need_cost)
        return load_cost(b, in, err, err_size);
    return ARW_OK;
}

/* The id of requirement j of mission i as the rows name it. */
static void row_id(const arw__report_build *b, size_t i, size_t j, char id[72])
{
    const arw_requirement *q = arw_requirements_get(b->reqs[i], j);
    if (q->id[0])
        snprintf(id, 72, "%s", q->id);
    else
        snprintf(id, 72, "#%zu", j + 1);
}

arw_status arw__report_build_check_rows(const arw__report_build *b, const arw_json_allocation *al,
                                        const char *source, char *err, size_t err_size)
{
    size_t total = arw__report_build_total(b);
    if (total != al->row_count) {
        arw__set_err(err, err_size, "%s: $.requirements: %zu rows, but the embedded inputs hold "
                     "%zu requirements", source, al->row_count, total);
        return ARW_ERR_INVALID_ARGUMENT;
    }
    for (size_t i = 0, k = 0; i < b->n; i++) {
        for (size_t j = 0; j < arw_requirements_count(b->reqs[i]); j++, k++) {
            char id[72];
            row_id(b, i, j, id);
            const arw_json_alloc_row *r = &al->rows[k];
            if (strcmp(r->id, id) != 0 || strcmp(r->profile, b->info[i].label) != 0) {
                char q1[QUOTE_MAX + 4], q2[QUOTE_MAX + 4];
                arw__set_err(err, err_size, "%s: $.requirements[%zu].%s: '%s' of profile '%s' is "
                             "not the inputs' requirement '%s' of '%s'", source, k,
                             strcmp(r->id, id) != 0 ? "id" : "profile",
                             quote(q1, r->id, strlen(r->id)), quote(q2, r->profile, strlen(r->profile)),
                             id, b->info[i].label);
                return ARW_ERR_INVALID_ARGUMENT;
            }
        }
    }
    return ARW_OK;
}

/* The report's numbers of every row, in the unit of its limit. */
static void report_rows(const arw__report_build *b, const arw_report *content, size_t total,
                        char (*ids)[72], arw_json_report_row *rows)
{
    for (size_t j = 0; j < total; j++) {
        arw_report_row row;
        arw_report_requirement(content, j, &row);
        const arw_requirement *q = arw_requirements_get(b->reqs[row.mission], row.requirement);
        double u = q->limit_value / q->limit_si;
        row_id(b, row.mission, row.requirement, ids[j]);
        arw_json_report_row *w = &rows[j];
        w->profile = b->info[row.mission].label;
        w->id = ids[j];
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
}

/* result.json's text, with a final newline. */
static arw_status result_text(const arw_json_allocation *al, const arw_json_inputs *in,
                              const arw_json_report *rep, char **text, char *err, size_t err_size)
{
    char *json = NULL;
    arw_status st = arw__json_result_render(al, in, rep, &json);
    if (st != ARW_OK) {
        arw__set_err(err, err_size, "cannot write result.json: %s", arw_status_to_string(st));
        return st == ARW_ERR_NO_MEMORY ? st : ARW_ERR_NUMERICAL;
    }
    size_t n = strlen(json);
    *text = malloc(n + 2);
    if (*text) {
        memcpy(*text, json, n);
        (*text)[n] = '\n';
        (*text)[n + 1] = '\0';
    }
    arw__json_free(json);
    if (!*text) {
        arw__set_err(err, err_size, "out of memory writing the report");
        return ARW_ERR_NO_MEMORY;
    }
    return ARW_OK;
}

arw_status arw__report_build_texts(const arw__report_build *b, const arw_json_allocation *al,
                                   const char *source, char *text[ARW__REPORT_FILES],
                                   size_t len[ARW__REPORT_FILES], char *err, size_t err_size)
{
    for (int i = 0; i < ARW__REPORT_FILES; i++) {
        text[i] = NULL;
        len[i] = 0;
    }
    arw_status st = arw__report_build_check_rows(b, al, source, err, err_size);
    if (st != ARW_OK)
        return st;
    size_t total = al->row_count;
    arw_report *content = arw_report_create();
    arw_json_report_row *rows = calloc(total ? total : 1, sizeof *rows);
    char(*ids)[72] = calloc(total ? total : 1, sizeof *ids);
    if (!content || !rows || !ids) {
        arw__set_err(err, err_size, "out of memory");
        st = ARW_ERR_NO_MEMORY;
    }
    for (size_t i = 0; st == ARW_OK && i < b->n; i++) {
        arw_earth e = arw_mission_earth(b->missions[i]);
        st = arw_report_add_mission(content, &e, arw_mission_latitude_rad(b->missions[i]),
                                    arw_mission_history(b->missions[i]), b->reqs[i]);
        if (st != ARW_OK) {
            arw__set_err(err, err_size, "%s", arw_report_errmsg(content));
            st = input_status(st);
        }
    }
    double k[3];
    for (int i = 0; i < 3; i++)
        k[i] = al->arw_deg_per_sqrt_h[i] * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S;
    if (st == ARW_OK && (st = arw_report_run(content, k, 0)) != ARW_OK) {
        arw__set_err(err, err_size, "%s", arw_report_errmsg(content));
        st = st == ARW_ERR_NO_MEMORY ? st : ARW_ERR_NUMERICAL;
    }
    if (st == ARW_OK)
        report_rows(b, content, total, ids, rows);
    arw_json_report rep = {ARW_REPORT_WORSE_FACTOR, total, rows};
    if (st == ARW_OK)
        st = result_text(al, &b->inputs, &rep, &text[0], err, err_size);
    if (st == ARW_OK) {
        arw__report_doc doc = {al, &rep, content, b->n, b->info,
                               (const arw_requirements *const *)b->reqs, &b->inputs};
        text[1] = arw__report_csv(&doc);
        text[2] = arw__report_markdown(&doc);
        text[3] = arw__report_html(&doc);
        if (!text[1] || !text[2] || !text[3]) {
            arw__set_err(err, err_size, "out of memory writing the report");
            st = ARW_ERR_NO_MEMORY;
        }
    }
    for (int i = 0; i < ARW__REPORT_FILES; i++) {
        if (st != ARW_OK) {
            free(text[i]);
            text[i] = NULL;
        } else {
            len[i] = strlen(text[i]);
        }
    }
    free(rows);
    free(ids);
    arw_report_destroy(content);
    return st;
}
