/*
 * io/requirements_json.c - accuracy requirements: JSON text -> a validated,
 * immutable arw_requirements (the gyro cost models are read in
 * io/cost_json.c, the same way).
 *
 * The format is documented for users in docs/requirements.md.  The passes
 * and conventions are those of io/profile.c, through the helpers they
 * share (io/json_util.h):
 *   1. arw__j_check_syntax: the strict RFC 8259 check, FILE:LINE:COLUMN on error;
 *   2. cJSON_ParseWithLengthOpts (a NULL after pass 1 means out of memory);
 *   3. arw__j_walk: duplicate keys and numbers that overflowed to infinity;
 *   4. the format, with a JSON path in every message.
 * Only case-sensitive cJSON lookups; cJSON_IsNumber before valuedouble; no
 * global state is written; every allocation failure returns
 * ARW_ERR_NO_MEMORY with nothing leaked.
 *
 * The objects are made by the builders of reqs/reqs_internal.h, which the
 * code-facing builders (arw_requirements_add, arw_cost_create) use too: each
 * value is checked where it is read, with the builders' own predicates (so
 * that a message gives its JSON path and the value as written), and the
 * builders check everything again before they store it.
 */
#include "arwalloc/requirements.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "reqs/reqs_internal.h"
#include "arwalloc/statistics.h"
#include "io/json_util.h"

/* ---- requirements ---- */

#define QUANTITY_LIST                                                                      \
    "position_east, position_north, position_horizontal, velocity_east, velocity_north, " \
    "velocity_horizontal, heading, tilt_east, tilt_north"

static const char *const kind_limits[3] = {"limit_m, limit_km or limit_nmi", "limit_mps",
                                           "limit_deg, limit_arcmin, limit_arcsec or limit_mrad"};
static const char *const kind_plural[3] = {"positions", "velocities",
                                           "angles (heading and tilts)"};
static const char *const kind_si[3] = {"m", "m/s", "rad"};

static arw_status read_quantity(arw__jctx *c, const cJSON *obj, arw_quantity *q)
{
    const cJSON *item = arw__j_member(obj, "quantity");
    size_t mark = arw__j_path_key(c, "quantity");
    if (!item)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "missing (required: one of " QUANTITY_LIST ")");
    arw_status st = arw__j_expect_type(c, item, cJSON_IsString(item) && item->valuestring,
                                "a string (a quantity name)");
    if (st != ARW_OK)
        return st;
    size_t i = 0;
    st = arw__j_name_lookup(c, item->valuestring, arw__quantity_names, ARW_QUANTITY_COUNT, "a quantity",
                     QUANTITY_LIST, &i);
    if (st != ARW_OK)
        return st;
    *q = (arw_quantity)i;
    arw__j_path_pop(c, mark);
    return ARW_OK;
}

#define SCALAR_STATS "\"1sigma\", \"2sigma\", \"3sigma\" or {\"probability\": p}"
#define HORIZONTAL_STATS "\"drms\", \"2drms\", \"cep\" or \"cep95\""

static arw_status read_statistic(arw__jctx *c, const cJSON *obj, arw_quantity q, arw_statistic *s)
{
    static const char *const scalar[3] = {"1sigma", "2sigma", "3sigma"};
    static const char *const horiz[4] = {"drms", "2drms", "cep", "cep95"};
    static const char *const all[7] = {"1sigma", "2sigma", "3sigma", "drms",
                                       "2drms",  "cep",    "cep95"};
    static const char *const prob_keys[1] = {"probability"};
    int h = arw_quantity_is_horizontal(q);
    const char *qn = arw__quantity_names[q];
    const cJSON *item = arw__j_member(obj, "statistic");
    if (!item) {
        if (h)
            arw__statistic_set(s, ARW_STATISTIC_DRMS, 1.0);
        else
            arw__statistic_set(s, ARW_STATISTIC_K_SIGMA, 1.0);
        return ARW_OK;
    }
    size_t mark = arw__j_path_key(c, "statistic");
    if (cJSON_IsObject(item)) {
        arw_status st = arw__j_check_keys(c, item, prob_keys, 1);
        if (st != ARW_OK)
            return st;
        if (h)
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                        "{\"probability\": p} is for scalar quantities; %s takes " HORIZONTAL_STATS,
                        qn);
        double p = 0.0;
        int present;
        size_t m2;
        st = arw__j_number_member(c, item, "probability", "the probability p, 0 < p < 1", &p, &present,
                           &m2);
        if (st != ARW_OK)
            return st;
        if (!arw__rq_probability_ok(p))
            return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE, "%s is out of range (allowed: 0 < p < 1)",
                        arw__num(p).s);
        arw__statistic_set(s, ARW_STATISTIC_PROBABILITY, p);
        arw__j_path_pop(c, mark);
        return ARW_OK;
    }
    if (!cJSON_IsString(item) || !item->valuestring)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                    "expected a statistic name (a string) or {\"probability\": p}, got %s",
                    arw__j_type_name(item));
    const char *v = item->valuestring;
    for (size_t i = 0; i < 7; i++)
        if (strcmp(v, all[i]) == 0 && (i >= 3) != h)
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "\"%s\" is for %s quantities; %s takes %s",
                        v, h ? "scalar" : "horizontal", qn, h ? HORIZONTAL_STATS : SCALAR_STATS);
    size_t i = 0;
    char what[64];
    (void)snprintf(what, sizeof what, "a statistic for %s", qn);
    arw_status st = h ? arw__j_name_lookup(c, v, horiz, 4, what, HORIZONTAL_STATS, &i)
                      : arw__j_name_lookup(c, v, scalar, 3, what, SCALAR_STATS, &i);
    if (st != ARW_OK)
        return st;
    if (h)
        arw__statistic_set(s, i < 2 ? ARW_STATISTIC_DRMS : ARW_STATISTIC_CIRCLE,
                           i == 0 ? 1.0 : i == 1 ? 2.0 : i == 2 ? ARW_STAT_P_CEP : ARW_STAT_P_CEP95);
    else
        arw__statistic_set(s, ARW_STATISTIC_K_SIGMA, (double)(i + 1));
    arw__j_path_pop(c, mark);
    return ARW_OK;
}

static arw_status read_limit(arw__jctx *c, const cJSON *obj, arw_requirement *r)
{
    int kind = arw__quantity_kind(r->quantity);
    const char *qn = arw__quantity_names[r->quantity];
    size_t found[ARW__LIMIT_UNIT_COUNT], nfound = 0;
    for (size_t i = 0; i < ARW__LIMIT_UNIT_COUNT; i++)
        if (arw__j_member(obj, arw__limit_units[i].key))
            found[nfound++] = i;
    if (nfound == 0)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "missing a limit (required: %s for %s)",
                    kind_limits[kind], qn);
    if (nfound == 2)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "two limits, %s and %s (give exactly one)",
                    arw__limit_units[found[0]].key, arw__limit_units[found[1]].key);
    if (nfound > 2)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "%zu limits, %s, %s, ... (give exactly one)",
                    nfound, arw__limit_units[found[0]].key, arw__limit_units[found[1]].key);
    const arw__limit_unit *u = &arw__limit_units[found[0]];
    double v = 0.0;
    int present;
    size_t mark;
    arw_status st = arw__j_number_member(c, obj, u->key, NULL, &v, &present, &mark);
    if (st != ARW_OK)
        return st;
    if (u->kind != kind)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "%s is for %s; %s takes %s", u->key,
                    kind_plural[u->kind], qn, kind_limits[kind]);
    double si = v * u->to_si;
    switch (arw__rq_check_limit(v, si)) {
    case ARW__RQ_OK:
        break;
    case ARW__RQ_LIMIT_VALUE:
        return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE, "%s is out of range (allowed: > 0 %s)", arw__num(v).s,
                    u->unit);
    case ARW__RQ_LIMIT_SMALL:
        return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE, "%s is out of range (too small: 0 %s as a double)",
                    arw__num(v).s, kind_si[kind]);
    default:
        return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE,
                    "%s is out of range (too large: it overflows a double in %s)", arw__num(v).s,
                    kind_si[kind]);
    }
    r->limit_si = si;
    r->limit_value = v;
    (void)snprintf(r->limit_unit, sizeof r->limit_unit, "%s", u->unit);
    arw__j_path_pop(c, mark);
    return ARW_OK;
}

/* One time in h (the current path is at it) -> s. */
static arw_status time_value(arw__jctx *c, const cJSON *e, double duration_s, double *t_h, double *t_s)
{
    arw_status st = arw__j_expect_type(c, e, cJSON_IsNumber(e), "a number (h)");
    if (st != ARW_OK)
        return st;
    double v = e->valuedouble;
    double s = v * ARW_HOUR_S; /* (v >= 0 exactly when s >= 0) */
    switch (arw__rq_check_time(s, duration_s)) {
    case ARW__RQ_OK:
        break;
    case ARW__RQ_TIME_NEGATIVE:
        return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE, "%s is out of range (allowed: >= 0 h)", arw__num(v).s);
    case ARW__RQ_TIME_LARGE:
        return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE,
                    "%s is out of range (too large: it overflows a double in s)", arw__num(v).s);
    default:
        return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE,
                    "%s is beyond the mission's %s h (allowed: 0 to %s h)", arw__num(v).s,
                    arw__num(duration_s / ARW_HOUR_S).s, arw__num(duration_s / ARW_HOUR_S).s);
    }
    *t_h = v;
    *t_s = s;
    return ARW_OK;
}

static arw_status read_when(arw__jctx *c, const cJSON *obj, double duration_s, arw_requirement *r,
                            double *pool_s, double *pool_h)
{
    const cJSON *at = arw__j_member(obj, "at_h"), *win = arw__j_member(obj, "window_h");
    if (!at && !win)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                    "missing a time (required: at_h [t, ...] or window_h [t0, t1], in h)");
    if (at && win)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                    "give exactly one of at_h, window_h (found at_h and window_h)");
    size_t mark = arw__j_path_key(c, at ? "at_h" : "window_h");
    const cJSON *arr = at ? at : win;
    arw_status st = arw__j_expect_type(c, arr, cJSON_IsArray(arr),
                                at ? "an array of times in h" : "an array [t0, t1] of times in h");
    if (st != ARW_OK)
        return st;
    size_t n = arw__j_child_count(arr);
    if (at && n == 0)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "empty (give at least one time in h)");
    if (!at && n != 2)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "expected 2 times [t0, t1] in h, got %zu", n);
    double wh[2] = {0.0, 0.0}, ws[2] = {0.0, 0.0};
    size_t k = 0;
    for (const cJSON *e = arr->child; e; e = e->next, k++) {
        size_t m2 = arw__j_path_index(c, k);
        double th = 0.0, ts = 0.0;
        st = time_value(c, e, duration_s, &th, &ts);
        if (st != ARW_OK)
            return st;
        if (at) {
            pool_h[k] = th;
            pool_s[k] = ts;
        } else {
            if (k == 1 && !arw__rq_window_ok(ws[0], ts))
                return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE,
                            "%s is not after the window's start %s h (allowed: 0 <= t0 < t1)",
                            arw__num(th).s, arw__num(wh[0]).s);
            wh[k] = th;
            ws[k] = ts;
        }
        arw__j_path_pop(c, m2);
    }
    if (at) {
        r->window = 0;
        r->time_count = n;
        r->times_s = pool_s;
    } else {
        r->window = 1;
        r->time_count = 0;
        r->times_s = NULL;
        r->window_s[0] = ws[0];
        r->window_s[1] = ws[1];
        pool_h[0] = wh[0]; /* kept for arw_requirements_check_duration */
        pool_h[1] = wh[1];
        pool_s[0] = ws[0];
        pool_s[1] = ws[1];
    }
    arw__j_path_pop(c, mark);
    return ARW_OK;
}

/* Slots one requirement takes in the time pools (before validation). */
static size_t time_slots(const cJSON *e)
{
    const cJSON *at = cJSON_IsObject(e) ? arw__j_member(e, "at_h") : NULL;
    size_t n = cJSON_IsArray(at) ? arw__j_child_count(at) : 0;
    return n > 2 ? n : 2;
}

static arw_status read_requirement(arw__jctx *c, const cJSON *e, double duration_s,
                                   arw_requirement *r, double *pool_s, double *pool_h)
{
    static const char *const keys[] = {"id",        "quantity",     "statistic",    "limit_m",
                                       "limit_km",  "limit_nmi",    "limit_mps",    "limit_deg",
                                       "limit_arcmin", "limit_arcsec", "limit_mrad", "at_h",
                                       "window_h"};
    arw_status st = arw__j_object_keys(c, e, "an object {\"quantity\": ...}",
                                       keys, sizeof keys / sizeof keys[0]);
    if (st == ARW_OK)
        st = arw__j_name_member(c, e, "id", NULL, r->id, sizeof r->id);
    if (st == ARW_OK)
        st = read_quantity(c, e, &r->quantity);
    if (st == ARW_OK)
        st = read_statistic(c, e, r->quantity, &r->statistic);
    if (st == ARW_OK)
        st = read_limit(c, e, r);
    if (st == ARW_OK)
        st = read_when(c, e, duration_s, r, pool_s, pool_h);
    return st;
}

/* The builder refused a requirement the reader accepted: only an id that
 * an earlier requirement has (the last check), or no memory. */
static arw_status add_failed(arw__jctx *c, const arw__rq_fail *f, const arw_requirement *r,
                             const arw_requirements *set, int object_form)
{
    if (f->code == ARW__RQ_NO_MEMORY)
        return arw__j_fail(c, ARW_ERR_NO_MEMORY, "out of memory (%zu requirements)",
                           arw_requirements_count(set) + 1);
    if (f->code == ARW__RQ_ID_DUPLICATE) {
        char shown[QUOTE_SIZE];
        arw__quote(shown, sizeof shown, r->id, strlen(r->id), QUOTE_MAX, 1);
        arw__j_path_key(c, "id");
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                           "'%s' is also the id of %s[%zu] (ids must be unique)", shown,
                           object_form ? "$.requirements" : "$", f->index);
    }
    char msg[256];
    arw_status st = arw__rq_fail_text(f, r, set, msg, sizeof msg);
    return arw__j_fail(c, st, "refused by the requirement builder (%s); the reader should have "
                       "said why: please report this", msg);
}

/* member_form: root is the text of a profile's "requirements" member. */
static arw_status build_requirements(arw__jctx *c, const cJSON *root, double duration_s,
                                     int member_form, arw_requirements **out)
{
    static const char *const top_keys[1] = {"requirements"};
    const cJSON *arr = root;
    int object_form = member_form;
    if (member_form) { /* the path is at $.requirements */
        if (!cJSON_IsArray(root))
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "expected an array of requirements, got %s",
                        arw__j_type_name(root));
    } else if (cJSON_IsObject(root)) {
        arw_status st = arw__j_check_keys(c, root, top_keys, 1);
        if (st != ARW_OK)
            return st;
        object_form = 1;
        arw__j_path_key(c, "requirements");
        arr = arw__j_member(root, "requirements");
        if (!arr)
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "missing (required: the array of requirements)");
        if (!cJSON_IsArray(arr))
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "expected an array of requirements, got %s",
                        arw__j_type_name(arr));
    } else if (!cJSON_IsArray(root)) {
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                    "expected an array of requirements (or an object {\"requirements\": [...]}), "
                    "got %s",
                    arw__j_type_name(root));
    }
    size_t n = arw__j_child_count(arr);
    if (n == 0)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "empty (give at least one requirement)");
    size_t slots = 2; /* the times of the longest requirement, in s and as written */
    for (const cJSON *e = arr->child; e; e = e->next) {
        size_t m = time_slots(e);
        slots = m > slots ? m : slots;
    }
    arw_requirements *set =
        arw__requirements_new(duration_s, object_form ? ARW__RQ_FORM_OBJECT : ARW__RQ_FORM_ARRAY);
    double *pool = slots <= SIZE_MAX / (2 * sizeof *pool) ? malloc(2 * slots * sizeof *pool) : NULL;
    if (!set || !pool) {
        arw_requirements_destroy(set);
        free(pool);
        return arw__j_fail(c, ARW_ERR_NO_MEMORY, "out of memory (%zu requirements)", n);
    }
    arw_status st = ARW_OK;
    size_t k = 0;
    for (const cJSON *e = arr->child; e && st == ARW_OK; e = e->next, k++) {
        size_t mark = arw__j_path_index(c, k);
        arw_requirement r;
        memset(&r, 0, sizeof r);
        st = read_requirement(c, e, duration_s, &r, pool, pool + slots);
        if (st == ARW_OK) {
            arw__rq_fail f;
            if (arw__requirements_add(set, &r, pool + slots, &f) != ARW_OK)
                st = add_failed(c, &f, &r, set, object_form);
        }
        if (st == ARW_OK)
            arw__j_path_pop(c, mark);
    }
    free(pool);
    if (st != ARW_OK) {
        arw_requirements_destroy(set);
        return st;
    }
    *out = set;
    return ARW_OK;
}

static arw_status parse_requirements(arw__jctx *c, const char *json, size_t len, double duration_s,
                                     int member_form, arw_requirements **out)
{
    cJSON *root = NULL;
    arw_status st = arw__j_load(c, json ? json : "", len, 0, ARW__RQ_MAX_BYTES, "the size limit",
                                member_form ? "requirements" : NULL, &root);
    if (st != ARW_OK)
        return st;
    st = build_requirements(c, root, duration_s, member_form, out);
    cJSON_Delete(root);
    if (st == ARW_OK && c->err && c->err_size)
        c->err[0] = '\0';
    return st;
}

arw_status arw_requirements_parse(const char *json, size_t len, const char *label,
                                  double duration_s, arw_requirements **out, char *err,
                                  size_t err_size)
{
    arw__jctx c;
    arw__j_ctx_init(&c, label, "requirements", err, err_size);
    if (!out)
        return arw__j_fail(&c, ARW_ERR_INVALID_ARGUMENT, "no place for the requirements (out is NULL)");
    *out = NULL;
    if (!json && len > 0)
        return arw__j_fail(&c, ARW_ERR_INVALID_ARGUMENT, "no JSON text (json is NULL)");
    if (!arw__rq_duration_ok(duration_s))
        return arw__j_fail(&c, ARW_ERR_OUT_OF_RANGE,
                    "mission duration %s s is out of range (allowed: finite and >= 0; 0 to skip "
                    "the check)",
                    arw__num(duration_s).s);
    return parse_requirements(&c, json, len, duration_s, 0, out);
}

arw_status arw_requirements_parse_mission(const arw_mission *m, const char *label,
                                          arw_requirements **out, char *err, size_t err_size)
{
    arw__jctx c;
    arw__j_ctx_init(&c, label, "mission", err, err_size);
    if (!out)
        return arw__j_fail(&c, ARW_ERR_INVALID_ARGUMENT, "no place for the requirements (out is NULL)");
    *out = NULL;
    if (!m)
        return arw__j_fail(&c, ARW_ERR_INVALID_ARGUMENT, "no mission (m is NULL)");
    const char *json = arw_mission_requirements_json(m);
    if (!json) {
        arw__j_path_set_root(&c);
        arw__j_path_key(&c, "requirements");
        return arw__j_fail(&c, ARW_ERR_INVALID_ARGUMENT,
                           "missing (the profile gives no requirements)");
    }
    return parse_requirements(&c, json, strlen(json), arw_mission_duration_s(m), 1, out);
}

