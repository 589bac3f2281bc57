/*
 * out/json_out.c - JSON text of a prediction report (cJSON).
 *
 * cJSON builds the document; numbers go in as raw text formatted here, so
 * that they read back exactly (see format_number), and each per-time array
 * goes in as one raw item, so a long grid costs about its text size in
 * memory rather than one cJSON node per number.
 *
 * Every cJSON constructor may return NULL when out of memory.  Items are
 * attached to the tree as they are created (the cJSON_Add*ToObject helpers
 * free what they could not attach), so the single cJSON_Delete(root) frees
 * everything on every path.
 */
#include "out/json_out.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

static const char *const quantity_keys[ARW_JSON_QUANTITY_COUNT] = {
    "position_east_m",   "position_north_m",   "position_horizontal_m",
    "velocity_east_mps", "velocity_north_mps", "velocity_horizontal_mps",
    "heading_deg",       "tilt_east_deg",      "tilt_north_deg",
};

static const char *const body_axis_keys[3] = {"x", "y", "z"};
static const char *const navigation_axis_keys[3] = {"east", "north", "up"};
static const char *const attitude_keys[3] = {"heading", "pitch", "roll"};

const char *arw_json_quantity_key(arw_json_quantity q)
{
    return ((unsigned)q < ARW_JSON_QUANTITY_COUNT) ? quantity_keys[q] : "";
}

void arw_json_free(char *text)
{
    cJSON_free(text);
}

/* Longest output of format_number: "-1.2345678901234567e-308". */
#define NUMBER_MAX_LEN 24

/* Writes finite v into buf with the fewest of 15, 16, 17 significant digits
 * that strtod reads back as v (17 always do), then turns the locale's decimal
 * comma, if any, into the '.' JSON requires.  Returns the length. */
static size_t format_number(char buf[NUMBER_MAX_LEN + 8], double v)
{
    int len = 0;
    for (int digits = 15; digits <= 17; digits++) {
        len = snprintf(buf, NUMBER_MAX_LEN + 8, "%.*g", digits, v);
        if (strtod(buf, NULL) == v) {
            break;
        }
    }
    for (int i = 0; i < len; i++) {
        if (buf[i] == ',') {
            buf[i] = '.';
        }
    }
    return (size_t)len;
}

static arw_status add_number(cJSON *parent, const char *key, double v)
{
    char buf[NUMBER_MAX_LEN + 8];
    if (!isfinite(v)) {
        return ARW_ERR_NOT_FINITE;
    }
    (void)format_number(buf, v);
    return cJSON_AddRawToObject(parent, key, buf) != NULL ? ARW_OK : ARW_ERR_NO_MEMORY;
}

/* Which per-row number a column holds. */
typedef enum column_kind {
    COLUMN_TIME,
    COLUMN_SIGMA,
    COLUMN_POSITION_EN,
    COLUMN_VELOCITY_EN,
    COLUMN_SHARE,
    COLUMN_SENSITIVITY
} column_kind;

typedef struct column {
    column_kind kind;
    size_t q;    /* quantity, for SIGMA and SHARE */
    size_t axis; /* gyro axis, for SHARE */
} column;

static double column_value(const arw_json_row *row, column c)
{
    switch (c.kind) {
    case COLUMN_TIME:
        return row->time_h;
    case COLUMN_SIGMA:
        return row->sigma[c.q];
    case COLUMN_POSITION_EN:
        return row->position_en_m2;
    case COLUMN_VELOCITY_EN:
        return row->velocity_en_m2ps2;
    case COLUMN_SHARE:
        return row->share[c.q][c.axis];
    case COLUMN_SENSITIVITY:
        return row->sensitivity[c.q][c.axis];
    }
    return (double)NAN;
}

/* parent[key] = [column c of every row], as one raw item. */
static arw_status add_column(cJSON *parent, const char *key, const arw_json_prediction *pred,
                             column c)
{
    const size_t per_number = NUMBER_MAX_LEN + 2; /* the number and ", " */
    size_t n = pred->row_count;
    if (n > (SIZE_MAX - 3) / per_number) {
        return ARW_ERR_NO_MEMORY;
    }
    char *text = malloc(n * per_number + 3); /* "[", "]", NUL */
    if (text == NULL) {
        return ARW_ERR_NO_MEMORY;
    }
    arw_status st = ARW_OK;
    size_t len = 0;
    text[len++] = '[';
    for (size_t k = 0; k < n; k++) {
        double v = column_value(&pred->rows[k], c);
        if (!isfinite(v)) {
            st = ARW_ERR_NOT_FINITE;
            goto cleanup;
        }
        if (k > 0) {
            text[len++] = ',';
            text[len++] = ' ';
        }
        char buf[NUMBER_MAX_LEN + 8];
        size_t m = format_number(buf, v);
        memcpy(text + len, buf, m);
        len += m;
    }
    text[len++] = ']';
    text[len] = '\0';
    if (cJSON_AddRawToObject(parent, key, text) == NULL) {
        st = ARW_ERR_NO_MEMORY;
    }
cleanup:
    free(text);
    return st;
}

/* parent[name] = {keys[i]: values[i]} for i < 3. */
static arw_status add_triple(cJSON *parent, const char *name, const char *const keys[3],
                             const double values[3])
{
    cJSON *object = cJSON_AddObjectToObject(parent, name);
    if (object == NULL) {
        return ARW_ERR_NO_MEMORY;
    }
    for (size_t i = 0; i < 3; i++) {
        arw_status st = add_number(object, keys[i], values[i]);
        if (st != ARW_OK) {
            return st;
        }
    }
    return ARW_OK;
}

static arw_status build(cJSON *root, const arw_json_prediction *pred)
{
    const char *const *axis_keys = pred->navigation_axes ? navigation_axis_keys : body_axis_keys;
    arw_status st = ARW_OK;

    if (cJSON_AddStringToObject(root, "arwalloc_version", arw_version()) == NULL ||
        cJSON_AddStringToObject(root, "model", pred->model) == NULL) {
        return ARW_ERR_NO_MEMORY;
    }
    st = add_number(root, "latitude_deg", pred->latitude_deg);
    if (st != ARW_OK) {
        return st;
    }
    st = add_triple(root, "arw_deg_per_sqrt_h", axis_keys, pred->arw_deg_per_sqrt_h);
    if (st != ARW_OK) {
        return st;
    }
    if (pred->profile_name != NULL) {
        cJSON *profile = cJSON_AddObjectToObject(root, "profile");
        if (profile == NULL || cJSON_AddStringToObject(profile, "name", pred->profile_name) == NULL) {
            return ARW_ERR_NO_MEMORY;
        }
        st = add_number(profile, "duration_h", pred->duration_h);
        if (st != ARW_OK) {
            return st;
        }
    }
    if (pred->attitude_from_profile && !pred->navigation_axes) {
        if (cJSON_AddStringToObject(root, "attitude", "profile") == NULL) {
            return ARW_ERR_NO_MEMORY;
        }
    } else if (!pred->navigation_axes) {
        st = add_triple(root, "attitude_deg", attitude_keys, pred->attitude_deg);
        if (st != ARW_OK) {
            return st;
        }
    }
    st = add_column(root, "times_h", pred, (column){COLUMN_TIME, 0, 0});
    if (st != ARW_OK) {
        return st;
    }

    cJSON *sigma = cJSON_AddObjectToObject(root, "sigma");
    if (sigma == NULL) {
        return ARW_ERR_NO_MEMORY;
    }
    for (size_t q = 0; q < ARW_JSON_QUANTITY_COUNT; q++) {
        st = add_column(sigma, quantity_keys[q], pred, (column){COLUMN_SIGMA, q, 0});
        if (st != ARW_OK) {
            return st;
        }
    }

    cJSON *cov = cJSON_AddObjectToObject(root, "covariance");
    if (cov == NULL) {
        return ARW_ERR_NO_MEMORY;
    }
    st = add_column(cov, "position_en_m2", pred, (column){COLUMN_POSITION_EN, 0, 0});
    if (st != ARW_OK) {
        return st;
    }
    st = add_column(cov, "velocity_en_m2ps2", pred, (column){COLUMN_VELOCITY_EN, 0, 0});
    if (st != ARW_OK) {
        return st;
    }

    cJSON *share = cJSON_AddObjectToObject(root, "share");
    if (share == NULL) {
        return ARW_ERR_NO_MEMORY;
    }
    for (size_t q = 0; q < ARW_JSON_QUANTITY_COUNT; q++) {
        cJSON *per_axis = cJSON_AddObjectToObject(share, quantity_keys[q]);
        if (per_axis == NULL) {
            return ARW_ERR_NO_MEMORY;
        }
        for (size_t a = 0; a < 3; a++) {
            st = add_column(per_axis, axis_keys[a], pred, (column){COLUMN_SHARE, q, a});
            if (st != ARW_OK) {
                return st;
            }
        }
    }

    cJSON *sens = cJSON_AddObjectToObject(root, "sensitivity");
    if (sens == NULL ||
        cJSON_AddStringToObject(sens, "unit", "(unit of the key)^2 per (deg/sqrt(h))^2") == NULL) {
        return ARW_ERR_NO_MEMORY;
    }
    for (size_t q = 0; q < ARW_JSON_QUANTITY_COUNT; q++) {
        cJSON *per_axis = cJSON_AddObjectToObject(sens, quantity_keys[q]);
        if (per_axis == NULL) {
            return ARW_ERR_NO_MEMORY;
        }
        for (size_t a = 0; a < 3; a++) {
            st = add_column(per_axis, axis_keys[a], pred, (column){COLUMN_SENSITIVITY, q, a});
            if (st != ARW_OK) {
                return st;
            }
        }
    }
    return ARW_OK;
}

arw_status arw_json_prediction_render(const arw_json_prediction *pred, char **text)
{
    if (text == NULL) {
        return ARW_ERR_INVALID_ARGUMENT;
    }
    *text = NULL;
    if (pred == NULL || pred->model == NULL || (pred->rows == NULL && pred->row_count > 0)) {
        return ARW_ERR_INVALID_ARGUMENT;
    }
    cJSON *root = cJSON_CreateObject();
    if (root == NULL) {
        return ARW_ERR_NO_MEMORY;
    }
    arw_status st = build(root, pred);
    if (st == ARW_OK) {
        *text = cJSON_Print(root);
        if (*text == NULL) {
            st = ARW_ERR_NO_MEMORY;
        }
    }
    cJSON_Delete(root);
    return st;
}

/* ---- allocation results ---- */

static arw_status add_string(cJSON *parent, const char *key, const char *v)
{
    return cJSON_AddStringToObject(parent, key, v ? v : "") ? ARW_OK : ARW_ERR_NO_MEMORY;
}

static arw_status build_allocation(cJSON *root, const arw_json_allocation *al)
{
    arw_status st = ARW_OK;
    if (!cJSON_AddBoolToObject(root, "feasible", al->feasible ? 1 : 0) ||
        add_string(root, "model", al->model) != ARW_OK ||
        cJSON_AddStringToObject(root, "arwalloc_version", arw_version()) == NULL)
        return ARW_ERR_NO_MEMORY;
    st = add_triple(root, "arw_deg_per_sqrt_h", body_axis_keys, al->arw_deg_per_sqrt_h);
    if (st == ARW_OK) {
        double psd[3];
        for (int i = 0; i < 3; i++)
            psd[i] = al->arw_deg_per_sqrt_h[i] * ARW_DEG_PER_SQRT_H_TO_DEG_PER_H_PER_SQRT_HZ;
        st = add_triple(root, "arw_deg_per_h_per_sqrt_hz", body_axis_keys, psd);
    }
    if (st == ARW_OK)
        st = add_number(root, "cost", al->cost);
    if (st != ARW_OK)
        return st;
    if (al->grade[0]) {
        cJSON *g = cJSON_AddObjectToObject(root, "grades");
        cJSON *alts = cJSON_AddArrayToObject(root, "alternatives");
        if (!g || !alts)
            return ARW_ERR_NO_MEMORY;
        for (int i = 0; i < 3; i++)
            if (add_string(g, body_axis_keys[i], al->grade[i]) != ARW_OK)
                return ARW_ERR_NO_MEMORY;
        for (size_t k = 0; k < al->alternative_count; k++) {
            cJSON *o = cJSON_CreateObject();
            if (!o)
                return ARW_ERR_NO_MEMORY;
            cJSON_AddItemToArray(alts, o);
            cJSON *og = cJSON_AddObjectToObject(o, "grades");
            if (!og)
                return ARW_ERR_NO_MEMORY;
            for (int i = 0; i < 3; i++)
                if (add_string(og, body_axis_keys[i], al->alternative_grade[k][i]) != ARW_OK)
                    return ARW_ERR_NO_MEMORY;
            st = add_number(o, "cost", al->alternative_cost[k]);
            if (st != ARW_OK)
                return st;
        }
    }
    if (al->design_margin_percent >= 0.0 && al->stated_predicted && al->stated_margin_percent) {
        cJSON *sp = cJSON_AddObjectToObject(root, "specification");
        if (!sp)
            return ARW_ERR_NO_MEMORY;
        st = add_number(sp, "design_margin_percent", al->design_margin_percent);
        if (st == ARW_OK)
            st = add_number(sp, "significant_digits", 2);
        if (st == ARW_OK)
            st = add_triple(sp, "arw_deg_per_sqrt_h", body_axis_keys, al->stated_arw_deg_per_sqrt_h);
        if (st == ARW_OK) {
            double psd[3];
            for (int i = 0; i < 3; i++)
                psd[i] = al->stated_arw_deg_per_sqrt_h[i] * ARW_DEG_PER_SQRT_H_TO_DEG_PER_H_PER_SQRT_HZ;
            st = add_triple(sp, "arw_deg_per_h_per_sqrt_hz", body_axis_keys, psd);
        }
        cJSON *sr = st == ARW_OK ? cJSON_AddArrayToObject(sp, "requirements") : NULL;
        if (st == ARW_OK && !sr)
            st = ARW_ERR_NO_MEMORY;
        for (size_t i = 0; st == ARW_OK && i < al->row_count; i++) {
            cJSON *o = cJSON_CreateObject();
            if (!o)
                return ARW_ERR_NO_MEMORY;
            cJSON_AddItemToArray(sr, o);
            st = add_string(o, "profile", al->rows[i].profile);
            if (st == ARW_OK) st = add_string(o, "id", al->rows[i].id);
            if (st == ARW_OK) st = add_number(o, "predicted", al->stated_predicted[i]);
            if (st == ARW_OK) st = add_number(o, "margin_percent", al->stated_margin_percent[i]);
        }
        if (st != ARW_OK)
            return st;
    }
    cJSON *op = cJSON_AddObjectToObject(root, "optimality");
    if (!op || !cJSON_AddBoolToObject(op, "certified", al->certified ? 1 : 0) ||
        add_string(op, "guarantee", al->guarantee) != ARW_OK ||
        add_string(op, "method", al->method) != ARW_OK)
        return ARW_ERR_NO_MEMORY;
    const char *opt_keys[3] = {"kkt_residual", "duality_gap", "max_violation"};
    double opt_v[3] = {al->kkt_residual, al->duality_gap, al->max_violation};
    for (int i = 0; i < 3; i++) {
        st = isfinite(opt_v[i]) ? add_number(op, opt_keys[i], opt_v[i])
             : cJSON_AddNullToObject(op, opt_keys[i]) ? ARW_OK : ARW_ERR_NO_MEMORY;
        if (st != ARW_OK)
            return st;
    }
    cJSON *reqs = cJSON_AddArrayToObject(root, "requirements");
    cJSON *sens = cJSON_AddArrayToObject(root, "sensitivity");
    if (!reqs || !sens)
        return ARW_ERR_NO_MEMORY;
    for (size_t i = 0; i < al->row_count; i++) {
        const arw_json_alloc_row *r = &al->rows[i];
        cJSON *o = cJSON_CreateObject();
        if (!o)
            return ARW_ERR_NO_MEMORY;
        cJSON_AddItemToArray(reqs, o);
        st = add_string(o, "profile", r->profile);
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
            cJSON *so = cJSON_CreateObject();
            if (!so)
                return ARW_ERR_NO_MEMORY;
            cJSON_AddItemToArray(sens, so);
            st = add_string(so, "profile", r->profile);
            if (st == ARW_OK) st = add_string(so, "id", r->id);
            if (st == ARW_OK) st = add_number(so, "cost_per_percent_tighter_limit", r->cost_per_percent);
            if (st != ARW_OK)
                return st;
        }
    }
    return ARW_OK;
}

arw_status arw_json_allocation_render(const arw_json_allocation *al, char **text)
{
    if (text == NULL)
        return ARW_ERR_INVALID_ARGUMENT;
    *text = NULL;
    if (al == NULL || (al->rows == NULL && al->row_count > 0))
        return ARW_ERR_INVALID_ARGUMENT;
    cJSON *root = cJSON_CreateObject();
    if (root == NULL)
        return ARW_ERR_NO_MEMORY;
    arw_status st = build_allocation(root, al);
    if (st == ARW_OK) {
        *text = cJSON_Print(root);
        if (*text == NULL)
            st = ARW_ERR_NO_MEMORY;
    }
    cJSON_Delete(root);
    return st;
}
