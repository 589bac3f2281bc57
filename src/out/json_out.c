/*
 * out/json_out.c - JSON text of a prediction report and of an allocation
 * (cJSON).
 *
 * Numbers go in as raw text that reads back exactly, and each per-time
 * array as one raw item (out/json_write.h); a NaN or an infinity is refused
 * (ARW_ERR_NOT_FINITE), but for the certificate numbers an allocation does
 * not have, which are null.
 *
 * Every cJSON constructor may return NULL when out of memory.  Items are
 * attached to the tree as they are created (the cJSON_Add*ToObject helpers
 * free what they could not attach), so the single cJSON_Delete(root) frees
 * everything on every path.
 */
#include "out/json_out.h"

#include <stddef.h>

#include <cjson/cJSON.h>

#include "out/json_write.h"

static const char *const body_axis_keys[3] = {"x", "y", "z"};
static const char *const navigation_axis_keys[3] = {"east", "north", "up"};
static const char *const attitude_keys[3] = {"heading", "pitch", "roll"};

void arw__json_free(char *text)
{
    cJSON_free(text);
}

static arw_status add_number(cJSON *parent, const char *key, double v)
{
    return arw__json_add_number(parent, key, v, ARW__JSON_REFUSE);
}

static arw_status add_triple(cJSON *parent, const char *key, const char *const keys[3],
                             const double v[3])
{
    return arw__json_add_triple(parent, key, keys, v, ARW__JSON_REFUSE);
}

/* parent[key] = [the double `offset` bytes into every row], as one raw item. */
static arw_status add_column(cJSON *parent, const char *key, const arw_json_prediction *pred,
                             size_t offset)
{
    const void *first = pred->row_count ? (const char *)pred->rows + offset : NULL;
    return arw__json_add_numbers(parent, key, first, sizeof *pred->rows, pred->row_count, ", ",
                                 ARW__JSON_REFUSE);
}

/* The keys before the per-time arrays. */
static arw_status build_head(cJSON *root, const arw_json_prediction *pred,
                             const char *const *axis_keys)
{
    if (!cJSON_AddStringToObject(root, "arwalloc_version", arw_version()) ||
        !cJSON_AddStringToObject(root, "model", pred->model))
        return ARW_ERR_NO_MEMORY;
    arw_status st = add_number(root, "latitude_deg", pred->latitude_deg);
    if (st == ARW_OK)
        st = add_triple(root, "arw_deg_per_sqrt_h", axis_keys, pred->arw_deg_per_sqrt_h);
    if (st == ARW_OK && pred->profile_name) {
        cJSON *profile = cJSON_AddObjectToObject(root, "profile");
        if (!profile || !cJSON_AddStringToObject(profile, "name", pred->profile_name))
            return ARW_ERR_NO_MEMORY;
        st = add_number(profile, "duration_h", pred->duration_h);
    }
    if (st != ARW_OK || pred->navigation_axes)
        return st;
    if (pred->attitude_from_profile)
        return cJSON_AddStringToObject(root, "attitude", "profile") ? ARW_OK : ARW_ERR_NO_MEMORY;
    return add_triple(root, "attitude_deg", attitude_keys, pred->attitude_deg);
}

/* object[quantity][axis] = [...] for the row member [quantity][axis] at
 * offset (share or sensitivity). */
static arw_status add_per_axis(cJSON *object, const arw_json_prediction *pred,
                               const char *const *axis_keys, size_t offset)
{
    arw_status st = ARW_OK;
    for (size_t q = 0; st == ARW_OK && q < ARW_QUANTITY_COUNT; q++) {
        cJSON *per_axis = cJSON_AddObjectToObject(object, arw_quantity_key((arw_quantity)q));
        if (!per_axis)
            return ARW_ERR_NO_MEMORY;
        for (size_t a = 0; st == ARW_OK && a < 3; a++)
            st = add_column(per_axis, axis_keys[a], pred, offset + (3 * q + a) * sizeof(double));
    }
    return st;
}

static arw_status build(cJSON *root, const arw_json_prediction *pred)
{
    const char *const *axis_keys = pred->navigation_axes ? navigation_axis_keys : body_axis_keys;
    arw_status st = build_head(root, pred, axis_keys);
    if (st == ARW_OK)
        st = add_column(root, "times_h", pred, offsetof(arw_json_row, time_h));
    if (st != ARW_OK)
        return st;
    cJSON *sigma = cJSON_AddObjectToObject(root, "sigma");
    if (!sigma)
        return ARW_ERR_NO_MEMORY;
    for (size_t q = 0; st == ARW_OK && q < ARW_QUANTITY_COUNT; q++)
        st = add_column(sigma, arw_quantity_key((arw_quantity)q), pred,
                        offsetof(arw_json_row, sigma) + q * sizeof(double));
    if (st != ARW_OK)
        return st;
    cJSON *cov = cJSON_AddObjectToObject(root, "covariance");
    if (!cov)
        return ARW_ERR_NO_MEMORY;
    st = add_column(cov, "position_en_m2", pred, offsetof(arw_json_row, position_en_m2));
    if (st == ARW_OK)
        st = add_column(cov, "velocity_en_m2ps2", pred, offsetof(arw_json_row, velocity_en_m2ps2));
    if (st != ARW_OK)
        return st;
    cJSON *share = cJSON_AddObjectToObject(root, "share");
    if (!share)
        return ARW_ERR_NO_MEMORY;
    st = add_per_axis(share, pred, axis_keys, offsetof(arw_json_row, share));
    if (st != ARW_OK)
        return st;
    cJSON *sens = cJSON_AddObjectToObject(root, "sensitivity");
    if (!sens || !cJSON_AddStringToObject(sens, "unit", "(unit of the key)^2 per (deg/sqrt(h))^2"))
        return ARW_ERR_NO_MEMORY;
    return add_per_axis(sens, pred, axis_keys, offsetof(arw_json_row, sensitivity));
}

arw_status arw__json_prediction_render(const arw_json_prediction *pred, char **text)
{
    if (text == NULL)
        return ARW_ERR_INVALID_ARGUMENT;
    *text = NULL;
    if (pred == NULL || pred->model == NULL || (pred->rows == NULL && pred->row_count > 0))
        return ARW_ERR_INVALID_ARGUMENT;
    cJSON *root = cJSON_CreateObject();
    if (root == NULL)
        return ARW_ERR_NO_MEMORY;
    return arw__json_finish(root, build(root, pred), 1, text);
}

/* ---- allocation results ---- */

static arw_status add_string(cJSON *parent, const char *key, const char *v)
{
    return cJSON_AddStringToObject(parent, key, v ? v : "") ? ARW_OK : ARW_ERR_NO_MEMORY;
}

/* o["arw_deg_per_sqrt_h"] and the same in deg/h/sqrt(Hz). */
static arw_status add_arw(cJSON *o, const double arw[3])
{
    double psd[3];
    for (int i = 0; i < 3; i++)
        psd[i] = arw[i] * ARW_DEG_PER_SQRT_H_TO_DEG_PER_H_PER_SQRT_HZ;
    arw_status st = add_triple(o, "arw_deg_per_sqrt_h", body_axis_keys, arw);
    return st == ARW_OK ? add_triple(o, "arw_deg_per_h_per_sqrt_hz", body_axis_keys, psd) : st;
}

/* o["grades"] = {"x": grade[0], "y": grade[1], "z": grade[2]}. */
static arw_status add_grades(cJSON *o, const char *const grade[3])
{
    cJSON *g = cJSON_AddObjectToObject(o, "grades");
    if (!g)
        return ARW_ERR_NO_MEMORY;
    for (int i = 0; i < 3; i++)
        if (add_string(g, body_axis_keys[i], grade[i]) != ARW_OK)
            return ARW_ERR_NO_MEMORY;
    return ARW_OK;
}

/* Catalog costs: the grade of each axis and the next-best combinations. */
static arw_status add_catalog(cJSON *root, const arw_json_allocation *al)
{
    if (add_grades(root, al->grade) != ARW_OK)
        return ARW_ERR_NO_MEMORY;
    cJSON *alts = cJSON_AddArrayToObject(root, "alternatives");
    if (!alts)
        return ARW_ERR_NO_MEMORY;
    for (size_t k = 0; k < al->alternative_count; k++) {
        cJSON *o = arw__json_add_object(alts);
        if (!o || add_grades(o, al->alternative_grade[k]) != ARW_OK)
            return ARW_ERR_NO_MEMORY;
        arw_status st = add_number(o, "cost", al->alternative_cost[k]);
        if (st != ARW_OK)
            return st;
    }
    return ARW_OK;
}

/* The stated specification and every requirement's margin at it. */
static arw_status add_specification(cJSON *root, const arw_json_allocation *al)
{
    cJSON *sp = cJSON_AddObjectToObject(root, "specification");
    if (!sp)
        return ARW_ERR_NO_MEMORY;
    arw_status st = add_number(sp, "design_margin_percent", al->design_margin_percent);
    if (st == ARW_OK)
        st = add_number(sp, "significant_digits", 2);
    if (st == ARW_OK)
        st = add_arw(sp, al->stated_arw_deg_per_sqrt_h);
    cJSON *sr = st == ARW_OK ? cJSON_AddArrayToObject(sp, "requirements") : NULL;
    if (st == ARW_OK && !sr)
        st = ARW_ERR_NO_MEMORY;
    for (size_t i = 0; st == ARW_OK && i < al->row_count; i++) {
        cJSON *o = arw__json_add_object(sr);
        if (!o)
            return ARW_ERR_NO_MEMORY;
        st = add_string(o, "profile", al->rows[i].profile);
        if (st == ARW_OK) st = add_string(o, "id", al->rows[i].id);
        if (st == ARW_OK) st = add_number(o, "predicted", al->stated_predicted[i]);
        if (st == ARW_OK) st = add_number(o, "margin_percent", al->stated_margin_percent[i]);
    }
    return st;
}

/* The certificate; the numbers a method does not give are null. */
static arw_status add_optimality(cJSON *root, const arw_json_allocation *al)
{
    cJSON *op = cJSON_AddObjectToObject(root, "optimality");
    if (!op || !cJSON_AddBoolToObject(op, "certified", al->certified ? 1 : 0) ||
        add_string(op, "guarantee", al->guarantee) != ARW_OK ||
        add_string(op, "method", al->method) != ARW_OK)
        return ARW_ERR_NO_MEMORY;
    const char *opt_keys[3] = {"kkt_residual", "duality_gap", "max_violation"};
    double opt_v[3] = {al->kkt_residual, al->duality_gap, al->max_violation};
    arw_status st = ARW_OK;
    for (int i = 0; st == ARW_OK && i < 3; i++)
        st = arw__json_add_number(op, opt_keys[i], opt_v[i], ARW__JSON_NULL);
    return st;
}

/* "requirements" (every row) and "sensitivity" (the binding rows of a
 * feasible result). */
static arw_status add_rows(cJSON *root, const arw_json_allocation *al)
{
    cJSON *reqs = cJSON_AddArrayToObject(root, "requirements");
    cJSON *sens = cJSON_AddArrayToObject(root, "sensitivity");
    if (!reqs || !sens)
        return ARW_ERR_NO_MEMORY;
    for (size_t i = 0; i < al->row_count; i++) {
        const arw_json_alloc_row *r = &al->rows[i];
        cJSON *o = arw__json_add_object(reqs);
        if (!o)
            return ARW_ERR_NO_MEMORY;
        arw_status st = add_string(o, "profile", r->profile);
        if (st == ARW_OK) st = add_string(o, "id", r->id);
        if (st == ARW_OK) st = add_string(o, "quantity", r->quantity);
        if (st == ARW_OK) st = add_string(o, "statistic", r->statistic);
        if (st == ARW_OK) st = add_number(o, "limit", r->limit);
        if (st == ARW_OK) st = add_string(o, "unit", r->unit);
        if (st == ARW_OK) st = add_number(o, "predicted", r->predicted);
        if (st == ARW_OK) st = add_number(o, "margin_percent", r->margin_percent);
        if (st == ARW_OK && !cJSON_AddBoolToObject(o, "binding", r->binding ? 1 : 0))
            st = ARW_ERR_NO_MEMORY;
        if (st == ARW_OK) st = add_number(o, "worst_time_h", r->worst_time_h);
        if (st == ARW_OK && !al->feasible) st = add_number(o, "best_achievable", r->best);
        if (st != ARW_OK)
            return st;
        if (al->feasible && r->binding) {
            cJSON *so = arw__json_add_object(sens);
            if (!so)
                return ARW_ERR_NO_MEMORY;
            st = add_string(so, "profile", r->profile);
            if (st == ARW_OK) st = add_string(so, "id", r->id);
            if (st == ARW_OK) st = add_number(so, "cost_per_percent_tighter_limit", r->cost_per_percent);
            if (st != ARW_OK)
                return st;
        }
    }
    return ARW_OK;
}

static arw_status build_allocation(cJSON *root, const arw_json_allocation *al)
{
    if (!cJSON_AddBoolToObject(root, "feasible", al->feasible ? 1 : 0) ||
        add_string(root, "model", al->model) != ARW_OK ||
        cJSON_AddStringToObject(root, "arwalloc_version", arw_version()) == NULL)
        return ARW_ERR_NO_MEMORY;
    arw_status st = add_arw(root, al->arw_deg_per_sqrt_h);
    if (st == ARW_OK)
        st = add_number(root, "cost", al->cost);
    if (st == ARW_OK && al->grade[0])
        st = add_catalog(root, al);
    if (st == ARW_OK && al->design_margin_percent >= 0.0 && al->stated_predicted &&
        al->stated_margin_percent)
        st = add_specification(root, al);
    if (st == ARW_OK)
        st = add_optimality(root, al);
    return st == ARW_OK ? add_rows(root, al) : st;
}

arw_status arw__json_allocation_render(const arw_json_allocation *al, char **text)
{
    if (text == NULL)
        return ARW_ERR_INVALID_ARGUMENT;
    *text = NULL;
    if (al == NULL || (al->rows == NULL && al->row_count > 0))
        return ARW_ERR_INVALID_ARGUMENT;
    cJSON *root = cJSON_CreateObject();
    if (root == NULL)
        return ARW_ERR_NO_MEMORY;
    return arw__json_finish(root, build_allocation(root, al), 1, text);
}
