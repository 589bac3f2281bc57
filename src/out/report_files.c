/*
 * out/report_files.c - a requirement report as files, and result.json read
 * back (arwalloc/report_files.h).
 *
 * The inputs as given are parsed again (report_build.h); the allocation is
 * the caller's allocator seen in output units (alloc_view.h), or for a
 * result.json one run again from its embedded inputs, whose result.json is
 * then compared with the file (result_check.h).
 */
#include "arwalloc/report_files.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/core_internal.h"
#include "out/alloc_view.h"
#include "out/report_build.h"
#include "out/report_json.h"
#include "out/result_check.h"

struct arw_report_files {
    char *text[ARW__REPORT_FILES];
    size_t len[ARW__REPORT_FILES];
};

struct arw_result {
    arw_json_result *r;
    char *text; /* the file, NUL-terminated */
    size_t len;
    char *label;
    arw_report_input *profiles; /* the embedded inputs, as arw_result_inputs gives them */
    arw_report_input requirements, cost;
};

const char *arw_report_file_name(size_t i)
{
    return i < ARW__REPORT_FILES ? arw__report_file_names[i] : NULL;
}

void arw_report_files_destroy(arw_report_files *f)
{
    if (!f)
        return;
    for (int i = 0; i < ARW__REPORT_FILES; i++)
        free(f->text[i]);
    free(f);
}

const char *arw_report_files_text(const arw_report_files *f, const char *name, size_t *len_bytes)
{
    for (int i = 0; f && name && i < ARW__REPORT_FILES; i++)
        if (strcmp(name, arw__report_file_names[i]) == 0) {
            if (len_bytes)
                *len_bytes = f->len[i];
            return f->text[i];
        }
    return NULL;
}

/* *out made of the texts (taken over; freed on failure). */
static arw_status files_new(char *text[ARW__REPORT_FILES], const size_t len[ARW__REPORT_FILES],
                            arw_report_files **out, char *err, size_t err_size)
{
    arw_report_files *f = calloc(1, sizeof *f);
    for (int i = 0; i < ARW__REPORT_FILES; i++) {
        if (f) {
            f->text[i] = text[i];
            f->len[i] = len[i];
        } else {
            free(text[i]);
        }
    }
    if (!f) {
        arw__set_err(err, err_size, "out of memory");
        return ARW_ERR_NO_MEMORY;
    }
    *out = f;
    return ARW_OK;
}

/* ---- the inputs as given ---- */

/* The caller's inputs with NUL-terminated copies of their texts. */
typedef struct given {
    arw_json_input *profiles;
    arw_json_input requirements, cost;
    char **texts; /* profile_count + 2 */
    arw_json_inputs in;
} given;

static void given_free(given *g)
{
    for (size_t i = 0; g->texts && i < g->in.profile_count + 2; i++)
        free(g->texts[i]);
    free(g->texts);
    free(g->profiles);
}

static arw_status copy_input(const arw_report_input *x, const char *what, size_t i, int profile,
                             arw_json_input *to, char **text, char *err, size_t err_size)
{
    char name[48];
    if (profile)
        snprintf(name, sizeof name, "%s[%zu]", what, i);
    else
        snprintf(name, sizeof name, "%s", what);
    if (!x->label || (!x->text && x->len_bytes)) {
        arw__set_err(err, err_size, "%s: no %s (NULL)", name, x->label ? "text" : "label");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    const char *nul = x->len_bytes ? memchr(x->text, '\0', x->len_bytes) : NULL;
    if (nul) {
        arw__set_err(err, err_size, "%s (%s): a NUL byte at offset %zu (allowed: JSON text)", name,
                     x->label, (size_t)(nul - x->text));
        return ARW_ERR_INVALID_ARGUMENT;
    }
    *text = malloc(x->len_bytes + 1);
    if (!*text) {
        arw__set_err(err, err_size, "out of memory");
        return ARW_ERR_NO_MEMORY;
    }
    if (x->len_bytes)
        memcpy(*text, x->text, x->len_bytes);
    (*text)[x->len_bytes] = '\0';
    *to = (arw_json_input){x->label, *text, x->len_bytes, profile ? x->base_dir : NULL, NULL, NULL};
    return ARW_OK;
}

static arw_status given_copy(const arw_report_inputs *in, given *g, char *err, size_t err_size)
{
    memset(g, 0, sizeof *g);
    if (!in->profiles || in->profile_count == 0) {
        arw__set_err(err, err_size, "profiles: none (allowed: one or more)");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    size_t n = in->profile_count;
    g->profiles = calloc(n, sizeof *g->profiles);
    g->texts = calloc(n + 2, sizeof *g->texts);
    if (!g->profiles || !g->texts) {
        free(g->profiles);
        free(g->texts);
        g->profiles = NULL;
        g->texts = NULL;
        arw__set_err(err, err_size, "out of memory");
        return ARW_ERR_NO_MEMORY;
    }
    g->in.profile_count = n;
    g->in.profiles = g->profiles;
    arw_status st = ARW_OK;
    for (size_t i = 0; st == ARW_OK && i < n; i++)
        st = copy_input(&in->profiles[i], "profiles", i, 1, &g->profiles[i], &g->texts[i], err,
                        err_size);
    if (st == ARW_OK && in->requirements) {
        st = copy_input(in->requirements, "requirements", 0, 0, &g->requirements, &g->texts[n], err,
                        err_size);
        g->in.requirements = &g->requirements;
    }
    if (st == ARW_OK && in->cost) {
        st = copy_input(in->cost, "cost", 0, 0, &g->cost, &g->texts[n + 1], err, err_size);
        g->in.cost = &g->cost;
    }
    return st;
}

/* ---- from an allocator ---- */

/* a's requirements must be those of b's missions, in order. */
static arw_status check_allocator(const arw_allocator *a, const arw__report_build *b, char *err,
                                  size_t err_size)
{
    arw_alloc_optimality opt;
    if (arw_allocator_optimality(a, &opt) != ARW_OK) {
        arw__set_err(err, err_size, "the allocator has not run (allowed: one after "
                     "arw_allocator_run)");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    size_t total = arw__report_build_total(b), na = arw_allocator_requirement_count(a);
    if (na != total) {
        arw__set_err(err, err_size, "the allocator has %zu requirements, but the inputs hold %zu",
                     na, total);
        return ARW_ERR_INVALID_ARGUMENT;
    }
    for (size_t i = 0, k = 0; i < b->n; i++)
        for (size_t j = 0; j < arw_requirements_count(b->reqs[i]); j++, k++) {
            arw_alloc_requirement r;
            const arw_requirement *q = arw_requirements_get(b->reqs[i], j);
            if (arw_allocator_requirement(a, k, &r) != ARW_OK || r.mission != i ||
                r.requirement != j || r.limit_si != q->limit_si) {
                arw__set_err(err, err_size, "requirement %zu of the allocator is not requirement "
                             "%zu of mission %zu of the inputs (allowed: the allocator of these "
                             "inputs, missions in order)", k, j, i);
                return ARW_ERR_INVALID_ARGUMENT;
            }
        }
    return ARW_OK;
}

static arw_status margin_ok(double m, const char *name, char *err, size_t err_size)
{
    if (m >= 0.0 && m < 100.0)
        return ARW_OK;
    arw__set_err(err, err_size, "%s: %s is out of range (allowed: 0 <= m < 100 %%)", name,
                 arw__num(m).s);
    return ARW_ERR_INVALID_ARGUMENT;
}

arw_status arw_report_files_create(const arw_allocator *a, const arw_report_inputs *in,
                                   double design_margin_percent, arw_report_files **out,
                                   char *err, size_t err_size)
{
    if (!out) {
        arw__set_err(err, err_size, "out: NULL (allowed: where to put the report files)");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    *out = NULL;
    if (!a || !in) {
        arw__set_err(err, err_size, "%s: NULL (allowed: %s)", a ? "in" : "a",
                     a ? "the inputs of the allocation" : "a run allocator");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    arw_status st = margin_ok(design_margin_percent, "design_margin_percent", err, err_size);
    if (st != ARW_OK)
        return st;
    given g;
    arw__report_build b;
    memset(&b, 0, sizeof b);
    st = given_copy(in, &g, err, err_size);
    if (st == ARW_OK)
        st = arw__report_build_load(&b, &g.in, 1, err, err_size);
    if (st == ARW_OK)
        st = check_allocator(a, &b, err, err_size);
    arw__alloc_view v;
    memset(&v, 0, sizeof v);
    if (st == ARW_OK)
        st = arw__alloc_view_make(a, b.labels, (const arw_requirements *const *)b.reqs, b.cost,
                                  design_margin_percent, &v, err, err_size);
    char *text[ARW__REPORT_FILES];
    size_t len[ARW__REPORT_FILES];
    if (st == ARW_OK)
        st = arw__report_build_texts(&b, &v.al, "the allocation", text, len, err, err_size);
    if (st == ARW_OK)
        st = files_new(text, len, out, err, err_size);
    arw__alloc_view_free(&v);
    arw__report_build_free(&b);
    given_free(&g);
    return st;
}

/* ---- result.json ---- */

void arw_result_destroy(arw_result *r)
{
    if (!r)
        return;
    arw__json_result_free(r->r);
    free(r->text);
    free(r->label);
    free(r->profiles);
    free(r);
}

static arw_report_input public_input(const arw_json_input *x)
{
    return (arw_report_input){x->label, x->text, x->len, x->base_dir};
}

arw_status arw_result_parse(const char *text, size_t len_bytes, const char *label,
                            arw_result **out, char *err, size_t err_size)
{
    if (!out) {
        arw__set_err(err, err_size, "out: NULL (allowed: where to put the result)");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    *out = NULL;
    if (!label)
        label = "result.json";
    if (!text && len_bytes) {
        arw__set_err(err, err_size, "%s: no text (NULL)", label);
        return ARW_ERR_INVALID_ARGUMENT;
    }
    if (!err || err_size == 0) { /* the reader writes its message */
        char buf[512];
        return arw_result_parse(text, len_bytes, label, out, buf, sizeof buf);
    }
    arw_result *r = calloc(1, sizeof *r);
    if (r) {
        r->text = malloc(len_bytes + 1);
        r->label = malloc(strlen(label) + 1);
    }
    if (!r || !r->text || !r->label) {
        arw_result_destroy(r);
        arw__set_err(err, err_size, "%s: out of memory", label);
        return ARW_ERR_NO_MEMORY;
    }
    if (len_bytes)
        memcpy(r->text, text, len_bytes);
    r->text[len_bytes] = '\0';
    r->len = len_bytes;
    strcpy(r->label, label);
    arw_status st = arw__json_result_parse(r->text, len_bytes, r->label, &r->r, err, err_size);
    if (st == ARW_OK) {
        const arw_json_inputs *in = &r->r->inputs;
        r->profiles = calloc(in->profile_count, sizeof *r->profiles);
        if (!r->profiles) {
            arw__set_err(err, err_size, "%s: out of memory", label);
            st = ARW_ERR_NO_MEMORY;
        }
        for (size_t i = 0; st == ARW_OK && i < in->profile_count; i++)
            r->profiles[i] = public_input(&in->profiles[i]);
        if (in->requirements)
            r->requirements = public_input(in->requirements);
        if (in->cost)
            r->cost = public_input(in->cost);
    }
    if (st != ARW_OK) {
        arw_result_destroy(r);
        return st;
    }
    *out = r;
    return ARW_OK;
}

const char *arw_result_label(const arw_result *r)
{
    return r ? r->label : NULL;
}

const char *arw_result_version(const arw_result *r)
{
    return r ? r->r->version : NULL;
}

void arw_result_inputs(const arw_result *r, arw_report_inputs *out)
{
    if (!out)
        return;
    memset(out, 0, sizeof *out);
    if (!r)
        return;
    out->profile_count = r->r->inputs.profile_count;
    out->profiles = r->profiles;
    out->requirements = r->r->inputs.requirements ? &r->requirements : NULL;
    out->cost = r->r->inputs.cost ? &r->cost : NULL;
}

int arw_result_feasible(const arw_result *r)
{
    return r && r->r->alloc.feasible;
}

const char *arw_result_model(const arw_result *r)
{
    return r ? r->r->alloc.model : NULL;
}

void arw_result_arw_deg_per_sqrt_h(const arw_result *r, double arw_deg_per_sqrt_h[3])
{
    for (int i = 0; arw_deg_per_sqrt_h && i < 3; i++)
        arw_deg_per_sqrt_h[i] = r ? r->r->alloc.arw_deg_per_sqrt_h[i] : (double)NAN;
}

double arw_result_cost(const arw_result *r)
{
    return r ? r->r->alloc.cost : (double)NAN;
}

arw_status arw_result_specification(const arw_result *r, double *design_margin_percent,
                                    double stated_arw_deg_per_sqrt_h[3])
{
    if (!r)
        return ARW_ERR_INVALID_ARGUMENT;
    const arw_json_allocation *al = &r->r->alloc;
    if (!al->stated_predicted)
        return ARW_ERR_STATE;
    if (design_margin_percent)
        *design_margin_percent = al->design_margin_percent;
    for (int i = 0; stated_arw_deg_per_sqrt_h && i < 3; i++)
        stated_arw_deg_per_sqrt_h[i] = al->stated_arw_deg_per_sqrt_h[i];
    return ARW_OK;
}

size_t arw_result_requirement_count(const arw_result *r)
{
    return r ? r->r->alloc.row_count : 0;
}

arw_status arw_result_requirement(const arw_result *r, size_t k, arw_result_row *out)
{
    if (!r || !out)
        return ARW_ERR_INVALID_ARGUMENT;
    const arw_json_allocation *al = &r->r->alloc;
    if (k >= al->row_count)
        return ARW_ERR_OUT_OF_RANGE;
    const arw_json_alloc_row *w = &al->rows[k];
    *out = (arw_result_row){
        .profile = w->profile, .id = w->id, .quantity = w->quantity, .statistic = w->statistic,
        .limit_unit = w->unit, .limit_value = w->limit, .predicted_value = w->predicted,
        .margin_percent = w->margin_percent, .worst_time_h = w->worst_time_h,
        .binding = w->binding ? 1 : 0, .best_value = w->best,
        .cost_per_percent = w->cost_per_percent,
        .stated_value = al->stated_predicted ? al->stated_predicted[k] : (double)NAN,
        .stated_margin_percent = al->stated_margin_percent ? al->stated_margin_percent[k]
                                                           : (double)NAN};
    return ARW_OK;
}

/* ---- the report again from a result.json ---- */

/* The allocation of b's missions, requirements and cost, run as
 * 'arwalloc allocate' runs it, into *a. */
static arw_status allocate_again(const arw__report_build *b, arw_allocator **a, char *err,
                                 size_t err_size)
{
    *a = arw_allocator_create();
    if (!*a) {
        arw__set_err(err, err_size, "out of memory");
        return ARW_ERR_NO_MEMORY;
    }
    arw_status st = ARW_OK;
    for (size_t i = 0; st == ARW_OK && i < b->n; i++) {
        const arw_mission *m = b->missions[i];
        arw_earth e = arw_mission_earth(m);
        st = arw_allocator_add_mission(*a, &e, arw_mission_latitude_rad(m), arw_mission_history(m),
                                       b->reqs[i]);
    }
    if (st == ARW_OK)
        st = arw_allocator_set_cost(*a, b->cost);
    if (st != ARW_OK) {
        arw__set_err(err, err_size, "%s", arw_allocator_errmsg(*a));
        return st == ARW_ERR_NO_MEMORY ? st : ARW_ERR_INVALID_ARGUMENT;
    }
    st = arw_allocator_run(*a);
    if (st != ARW_OK) {
        arw__set_err(err, err_size, "%s", arw_allocator_errmsg(*a));
        return st == ARW_ERR_NO_MEMORY ? st : ARW_ERR_NUMERICAL;
    }
    return ARW_OK;
}

arw_status arw_report_files_from_result(const arw_result *r, arw_report_files **out, char *err,
                                        size_t err_size)
{
    if (!out) {
        arw__set_err(err, err_size, "out: NULL (allowed: where to put the report files)");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    *out = NULL;
    if (!r) {
        arw__set_err(err, err_size, "r: NULL (allowed: a parsed result.json)");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    const arw_json_allocation *was = &r->r->alloc;
    arw__report_build b;
    arw_status st = arw__report_build_load(&b, &r->r->inputs, 1, err, err_size);
    if (st == ARW_OK)
        st = arw__report_build_check_rows(&b, was, r->label, err, err_size);
    /* the design margin: the one input recorded outside "inputs" */
    double margin = 0.0;
    char where[160];
    if (st == ARW_OK && was->stated_predicted) {
        margin = was->design_margin_percent;
        snprintf(where, sizeof where, "%s: $.specification.design_margin_percent", r->label);
        st = margin_ok(margin, where, err, err_size);
    }
    arw_allocator *a = NULL;
    if (st == ARW_OK)
        st = allocate_again(&b, &a, err, err_size);
    arw__alloc_view v;
    memset(&v, 0, sizeof v);
    if (st == ARW_OK)
        st = arw__alloc_view_make(a, b.labels, (const arw_requirements *const *)b.reqs, b.cost,
                                  margin, &v, err, err_size);
    char *text[ARW__REPORT_FILES] = {NULL, NULL, NULL, NULL};
    size_t len[ARW__REPORT_FILES];
    if (st == ARW_OK)
        st = arw__report_build_texts(&b, &v.al, r->label, text, len, err, err_size);
    if (st == ARW_OK) {
        char note[64] = "";
        if (was->stated_predicted && !v.grade[0])
            snprintf(note, sizeof note, "at design_margin_percent %s", arw__num(margin).s);
        st = arw__result_compare(r->text, r->len, text[0], r->label, note[0] ? note : NULL, err,
                                 err_size);
        if (st != ARW_OK)
            for (int i = 0; i < ARW__REPORT_FILES; i++)
                free(text[i]);
    }
    if (st == ARW_OK)
        st = files_new(text, len, out, err, err_size);
    arw__alloc_view_free(&v);
    arw_allocator_destroy(a);
    arw__report_build_free(&b);
    return st;
}
