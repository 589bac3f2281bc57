/*
 * out/sweep_out.c - JSON text of a sweep (cJSON); see sweep_out.h.
 *
 * Numbers go in as raw text that reads back exactly, a NaN or an infinity
 * (a case without a value) as null (out/json_write.h); items are attached
 * as they are made, so one cJSON_Delete frees every path.
 */
#include "out/sweep_out.h"

#include <math.h>

#include <cjson/cJSON.h>

#include "arwalloc/sweep.h"
#include "out/json_write.h"

/* A number, or null for NaN/inf. */
static arw_status add_number(cJSON *parent, const char *key, double v)
{
    return arw__json_add_number(parent, key, v, ARW__JSON_NULL);
}

static arw_status add_string(cJSON *parent, const char *key, const char *v)
{
    cJSON *item = v ? cJSON_AddStringToObject(parent, key, v) : cJSON_AddNullToObject(parent, key);
    return item ? ARW_OK : ARW_ERR_NO_MEMORY;
}

static arw_status add_bool(cJSON *parent, const char *key, bool v)
{
    return cJSON_AddBoolToObject(parent, key, v) ? ARW_OK : ARW_ERR_NO_MEMORY;
}

static arw_status add_case(cJSON *arr, const arw_json_sweep_case *c)
{
    cJSON *o = arw__json_add_object(arr);
    if (!o)
        return ARW_ERR_NO_MEMORY;
    arw_status st = ARW_OK;
    if (c->profile)
        st = add_string(o, "profile", c->profile);
    if (st == ARW_OK && c->has_latitude)
        st = add_number(o, "latitude_deg", c->latitude_deg);
    if (st == ARW_OK && c->has_duration)
        st = add_number(o, "duration_h", c->duration_h);
    if (st == ARW_OK && c->has_heading)
        st = add_number(o, "heading_deg", c->heading_deg);
    if (st == ARW_OK && c->has_rotation)
        st = add_bool(o, "rotation", c->rotation);
    if (st == ARW_OK)
        st = add_string(o, "status", c->status);
    if (st == ARW_OK)
        st = add_bool(o, "feasible", c->feasible);
    if (st == ARW_OK)
        st = add_string(o, "error", c->error);
    if (st != ARW_OK)
        return st;
    const double *k = c->arw_deg_per_sqrt_h;
    if (!isfinite(k[0]) || !isfinite(k[1]) || !isfinite(k[2])) {
        st = cJSON_AddNullToObject(o, "arw_deg_per_sqrt_h") ? ARW_OK : ARW_ERR_NO_MEMORY;
    } else {
        static const char *const axes[3] = {"x", "y", "z"};
        st = arw__json_add_triple(o, "arw_deg_per_sqrt_h", axes, k, ARW__JSON_NULL);
    }
    if (st == ARW_OK)
        st = add_number(o, "cost", c->cost);
    if (st != ARW_OK)
        return st;
    cJSON *reqs = cJSON_AddArrayToObject(o, "requirements");
    if (!reqs)
        return ARW_ERR_NO_MEMORY;
    for (size_t j = 0; j < c->requirement_count; j++) {
        const arw_json_sweep_req *r = &c->requirements[j];
        cJSON *q = arw__json_add_object(reqs);
        if (!q)
            return ARW_ERR_NO_MEMORY;
        st = add_string(q, "id", r->id);
        if (st == ARW_OK)
            st = add_string(q, "quantity", r->quantity);
        if (st == ARW_OK)
            st = add_string(q, "statistic", r->statistic);
        if (st == ARW_OK)
            st = add_string(q, "unit", r->unit);
        if (st == ARW_OK)
            st = add_number(q, "limit", r->limit);
        if (st == ARW_OK)
            st = add_number(q, "predicted", r->predicted);
        if (st == ARW_OK)
            st = add_number(q, "margin_percent", r->margin_percent);
        if (st == ARW_OK)
            st = add_bool(q, "binding", r->binding);
        if (st == ARW_OK)
            st = add_number(q, "worst_time_h", r->worst_time_h);
        if (st != ARW_OK)
            return st;
    }
    return ARW_OK;
}

arw_status arw__json_sweep_render(const arw_json_sweep *s, char **text)
{
    if (!text)
        return ARW_ERR_INVALID_ARGUMENT;
    *text = NULL;
    if (!s || !s->mode || (s->case_count && !s->cases) || (s->parameter_count && !s->parameters) ||
        (s->base_count && !s->bases))
        return ARW_ERR_INVALID_ARGUMENT;
    cJSON *root = cJSON_CreateObject();
    if (!root)
        return ARW_ERR_NO_MEMORY;
    arw_status st = add_string(root, "arwalloc_version", arw_version());
    if (st == ARW_OK)
        st = add_string(root, "mode", s->mode);
    cJSON *bases = st == ARW_OK ? cJSON_AddArrayToObject(root, "bases") : NULL;
    if (st == ARW_OK && !bases)
        st = ARW_ERR_NO_MEMORY;
    for (size_t i = 0; st == ARW_OK && i < s->base_count; i++) {
        const arw_json_sweep_base *b = &s->bases[i];
        cJSON *o = arw__json_add_object(bases);
        if (!o) {
            st = ARW_ERR_NO_MEMORY;
            break;
        }
        st = add_string(o, "profile", b->profile);
        if (st == ARW_OK)
            st = add_string(o, "name", b->name ? b->name : "");
        if (st == ARW_OK)
            st = add_number(o, "latitude_deg", b->latitude_deg);
        if (st == ARW_OK)
            st = add_number(o, "duration_h", b->duration_h);
    }
    cJSON *params = st == ARW_OK ? cJSON_AddArrayToObject(root, "parameters") : NULL;
    if (st == ARW_OK && !params)
        st = ARW_ERR_NO_MEMORY;
    for (size_t i = 0; st == ARW_OK && i < s->parameter_count; i++) {
        cJSON *p = cJSON_CreateString(s->parameters[i]);
        if (!p || !cJSON_AddItemToArray(params, p)) {
            cJSON_Delete(p);
            st = ARW_ERR_NO_MEMORY;
        }
    }
    cJSON *cases = st == ARW_OK ? cJSON_AddArrayToObject(root, "cases") : NULL;
    if (st == ARW_OK && !cases)
        st = ARW_ERR_NO_MEMORY;
    for (size_t k = 0; st == ARW_OK && k < s->case_count; k++)
        st = add_case(cases, &s->cases[k]);
    return arw__json_finish(root, st, 1, text);
}
