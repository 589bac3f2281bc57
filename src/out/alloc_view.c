/*
 * out/alloc_view.c - the outputs' view of a run allocator (alloc_view.h).
 */
#include "out/alloc_view.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/core_internal.h"

void arw__alloc_view_free(arw__alloc_view *v)
{
    if (!v)
        return;
    free(v->rows);
    free(v->ids);
    free(v->stated_pred);
    free(v->stated_margin);
    memset(v, 0, sizeof *v);
}

/* The rows: each requirement in its own unit. */
static arw_status view_rows(const arw_allocator *a, const char *const *labels,
                            const arw_requirements *const *reqs, arw__alloc_view *v, char *err,
                            size_t err_size)
{
    size_t n = v->n = arw_allocator_requirement_count(a);
    v->rows = calloc(n ? n : 1, sizeof *v->rows);
    v->ids = calloc(n ? n : 1, sizeof *v->ids);
    v->stated_pred = calloc(n ? n : 1, sizeof *v->stated_pred);
    v->stated_margin = calloc(n ? n : 1, sizeof *v->stated_margin);
    if (!v->rows || !v->ids || !v->stated_pred || !v->stated_margin) {
        arw__set_err(err, err_size, "out of memory");
        return ARW_ERR_NO_MEMORY;
    }
    for (size_t i = 0; i < n; i++) {
        arw_alloc_requirement r;
        arw_allocator_requirement(a, i, &r);
        const arw_requirement *q = arw_requirements_get(reqs[r.mission], r.requirement);
        double to_unit = q->limit_value / q->limit_si;
        if (q->id[0])
            snprintf(v->ids[i], sizeof v->ids[i], "%s", q->id);
        else
            snprintf(v->ids[i], sizeof v->ids[i], "#%zu", r.requirement + 1);
        v->rows[i] = (arw_json_alloc_row){
            .profile = labels[r.mission], .id = v->ids[i],
            .quantity = arw_quantity_name(q->quantity), .statistic = q->statistic.name,
            .limit = q->limit_value, .predicted = r.predicted_si * to_unit, .best = r.best_si * to_unit,
            .unit = q->limit_unit, .margin_percent = r.margin_percent, .binding = r.binding != 0,
            .worst_time_h = r.worst_time_s / ARW_HOUR_S, .cost_per_percent = r.cost_per_percent};
    }
    return ARW_OK;
}

/* Catalog costs: the grade names of the answer and of the next-best
 * combinations. */
static arw_status view_grades(const arw_allocator *a, const arw_cost_model *cost,
                              arw__alloc_view *v, char *err, size_t err_size)
{
    size_t gi[3];
    v->n_alt = arw_allocator_alternative_count(a);
    if (v->n_alt > ARW_ALLOC_MAX_ALTERNATIVES)
        v->n_alt = ARW_ALLOC_MAX_ALTERNATIVES;
    for (size_t q = 0; q <= v->n_alt; q++) {
        double c = 0.0;
        if (q == 0 ? arw_allocator_grades(a, gi) != ARW_OK
                   : arw_allocator_alternative(a, q - 1, gi, &c) != ARW_OK)
            continue;
        for (int i = 0; i < 3; i++) {
            const arw_axis_cost *ax = arw_cost_axis(cost, i);
            if (!ax || ax->kind != ARW_COST_CATALOG || gi[i] >= ax->grade_count) {
                arw__set_err(err, err_size, "the allocator's grades are not those of the cost "
                             "model (allowed: the allocator of these inputs)");
                return ARW_ERR_INVALID_ARGUMENT;
            }
            if (q == 0)
                v->grade[i] = ax->grades[gi[i]].name;
            else
                v->alt_grade[q - 1][i] = ax->grades[gi[i]].name;
        }
        if (q > 0)
            v->alt_cost[q - 1] = c;
    }
    return ARW_OK;
}

/* The stated specification: a feasible power-law answer with the design
 * margin, each ARW rounded down to 2 significant digits (a catalog's grades
 * are what suppliers quote: stated as they are), and every requirement's
 * value at it. */
static arw_status view_stated(const arw_allocator *a, double margin_percent, arw__alloc_view *v,
                              char *err, size_t err_size)
{
    arw_json_allocation *al = &v->al;
    al->design_margin_percent = -1.0;
    if (!al->feasible)
        return ARW_OK;
    double ks[3];
    for (int i = 0; i < 3; i++) {
        double kd = v->k[i] / ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S;
        double s = v->grade[0] ? kd : kd * (1.0 - margin_percent / 100.0);
        if (!v->grade[0] && s > 0.0) {
            double unit = pow(10.0, floor(log10(s)) - 1.0); /* 2 significant digits */
            double d = floor(s / unit);
            s = d * unit;
            if (s > kd * (1.0 - margin_percent / 100.0)) /* round-off in the division */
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
        arw__set_err(err, err_size, "evaluating the stated specification: %s",
                     arw_status_to_string(se));
        return se == ARW_ERR_NO_MEMORY ? se : ARW_ERR_NUMERICAL;
    }
    al->design_margin_percent = v->grade[0] ? 0.0 : margin_percent;
    al->stated_predicted = v->stated_pred;
    al->stated_margin_percent = v->stated_margin;
    return ARW_OK;
}

arw_status arw__alloc_view_make(const arw_allocator *a, const char *const *labels,
                                const arw_requirements *const *reqs,
                                const arw_cost_model *cost, double margin_percent,
                                arw__alloc_view *v, char *err, size_t err_size)
{
    memset(v, 0, sizeof *v);
    arw_status st = view_rows(a, labels, reqs, v, err, err_size);
    if (st != ARW_OK)
        return st;
    arw_allocator_arw(a, v->k);
    st = view_grades(a, cost, v, err, err_size);
    if (st != ARW_OK)
        return st;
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
    st = view_stated(a, margin_percent, v, err, err_size);
    if (st != ARW_OK)
        return st;
    if (arw_allocator_optimality(a, &v->opt) == ARW_OK) {
        v->al.certified = v->opt.certified != 0;
        v->al.guarantee = arw_alloc_guarantee_name(v->opt.guarantee);
        v->al.method = v->opt.method;
        v->al.kkt_residual = v->opt.kkt_residual;
        v->al.duality_gap = v->opt.duality_gap;
        v->al.max_violation = v->opt.max_violation;
    }
    return ARW_OK;
}
