/*
 * io/requirements_json.c - accuracy requirements and gyro cost models: JSON
 * text -> validated, immutable arw_requirement_set / arw_cost_model.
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

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "reqs/reqs_internal.h"
#include "arwalloc/statistics.h"
#include "io/json_util.h"

/* Largest input, bytes (as ARW_PROFILE_MAX_BYTES). */
#define RQ_MAX_BYTES (16u * 1024u * 1024u)

/* ---- shared entry: syntax, tree, walk ---- */

static void ctx_init(arw__jctx *c, const char *label, const char *dflt, char *err, size_t err_size)
{
    memset(c, 0, sizeof *c);
    c->label = label && label[0] ? label : dflt;
    c->err = err;
    c->err_size = err_size;
    if (err && err_size)
        err[0] = '\0';
}

/* Passes 1 to 3: *root is the checked tree (path at "$", or at "$.member"
 * for the text of a member of a larger document). */
static arw_status load_tree(arw__jctx *c, const char *json, size_t len, const char *member,
                            cJSON **root)
{
    arw__jsyntax sx;
    *root = NULL;
    if (len > RQ_MAX_BYTES)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "larger than %u MiB (the size limit)",
                    RQ_MAX_BYTES / (1024u * 1024u));
    if (!arw__j_check_syntax(&sx, json, len)) {
        size_t line, col;
        arw__j_line_col(json, sx.err_pos, &line, &col);
        if (c->err && c->err_size)
            (void)snprintf(c->err, c->err_size, "%s:%zu:%zu: malformed JSON: %s", c->label, line,
                           col, sx.msg);
        return ARW_ERR_INVALID_ARGUMENT;
    }
    char *copy = malloc(len + 1); /* cJSON needs the NUL inside the length */
    if (!copy)
        return arw__j_fail(c, ARW_ERR_NO_MEMORY, "out of memory (copying %zu bytes)", len);
    memcpy(copy, json, len);
    copy[len] = '\0';
    const char *end = NULL;
    cJSON *r = cJSON_ParseWithLengthOpts(copy, len + 1, &end, 1);
    if (!r) {
        size_t line = 1, col = 1;
        if (end && end >= copy && end <= copy + len)
            arw__j_line_col(copy, (size_t)(end - copy), &line, &col);
        free(copy);
        if (c->err && c->err_size)
            (void)snprintf(c->err, c->err_size, "%s:%zu:%zu: out of memory while parsing the JSON",
                           c->label, line, col);
        return ARW_ERR_NO_MEMORY;
    }
    free(copy);
    arw__j_path_set_root(c);
    if (member)
        arw__j_path_key(c, member);
    arw_status st = arw__j_walk(c, r);
    if (st != ARW_OK) {
        cJSON_Delete(r);
        return st;
    }
    *root = r;
    return ARW_OK;
}

/* A name against a list: its index, or a message "'s' is not WHAT (did you
 * mean 'x'?)" / "(allowed: LIST)" with allowed_text as the list. */
static arw_status name_lookup(arw__jctx *c, const char *s, const char *const *names, size_t n,
                              const char *what, const char *allowed_text, size_t *index)
{
    size_t best = SIZE_MAX, best_i = 0;
    for (size_t i = 0; i < n; i++) {
        if (strcmp(s, names[i]) == 0) {
            *index = i;
            return ARW_OK;
        }
        size_t d = arw__j_edit_distance(s, names[i]);
        if (d < best) {
            best = d;
            best_i = i;
        }
    }
    char shown[QUOTE_SIZE];
    arw__quote(shown, sizeof shown, s, strlen(s), QUOTE_MAX, 1);
    size_t near = strlen(names[best_i]) / 3;
    if (best <= (near > 2 ? near : 2))
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "'%s' is not %s (did you mean '%s'?)", shown,
                    what, names[best_i]);
    return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "'%s' is not %s (allowed: %s)", shown, what,
                allowed_text);
}

/* A string member copied into out[size]: non-empty, at most size - 1 bytes.
 * Absent: out = "" (path popped). */
static arw_status name_member(arw__jctx *c, const cJSON *obj, const char *key, const char *required,
                              char *out, size_t size)
{
    out[0] = '\0';
    const cJSON *item = arw__j_member(obj, key);
    size_t mark = arw__j_path_key(c, key);
    if (!item) {
        if (required)
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "missing (required: %s)", required);
        arw__j_path_pop(c, mark);
        return ARW_OK;
    }
    arw_status st = arw__j_expect_type(c, item, cJSON_IsString(item) && item->valuestring, "a string");
    if (st != ARW_OK)
        return st;
    size_t n = strlen(item->valuestring);
    if (n == 0)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "empty (allowed: 1 to %zu bytes)", size - 1);
    if (n >= size) {
        char shown[QUOTE_SIZE];
        arw__quote(shown, sizeof shown, item->valuestring, n, QUOTE_MAX, 1);
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "'%s' is %zu bytes long (allowed: 1 to %zu bytes)",
                    shown, n, size - 1);
    }
    memcpy(out, item->valuestring, n + 1);
    arw__j_path_pop(c, mark);
    return ARW_OK;
}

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
    st = name_lookup(c, item->valuestring, arw__quantity_names, ARW_QUANTITY_COUNT, "a quantity",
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
    arw_status st = h ? name_lookup(c, v, horiz, 4, what, HORIZONTAL_STATS, &i)
                      : name_lookup(c, v, scalar, 3, what, SCALAR_STATS, &i);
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
    arw_status st = arw__j_expect_type(c, e, cJSON_IsObject(e), "an object {\"quantity\": ...}");
    if (st == ARW_OK)
        st = arw__j_check_keys(c, e, keys, sizeof keys / sizeof keys[0]);
    if (st == ARW_OK)
        st = name_member(c, e, "id", NULL, r->id, sizeof r->id);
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
                             const arw_requirement_set *set, int object_form)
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
                                     int member_form, arw_requirement_set **out)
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
    arw_requirement_set *set =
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
                                     int member_form, arw_requirement_set **out)
{
    cJSON *root = NULL;
    arw_status st = load_tree(c, json ? json : "", len, member_form ? "requirements" : NULL, &root);
    if (st != ARW_OK)
        return st;
    st = build_requirements(c, root, duration_s, member_form, out);
    cJSON_Delete(root);
    if (st == ARW_OK && c->err && c->err_size)
        c->err[0] = '\0';
    return st;
}

arw_status arw_requirements_parse(const char *json, size_t len, const char *label,
                                  double duration_s, arw_requirement_set **out, char *err,
                                  size_t err_size)
{
    arw__jctx c;
    ctx_init(&c, label, "requirements", err, err_size);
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
                                          arw_requirement_set **out, char *err, size_t err_size)
{
    arw__jctx c;
    ctx_init(&c, label, "mission", err, err_size);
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

/* ---- cost ---- */

static const char *const power_keys[3] = {"reference_arw_deg_per_sqrt_h", "reference_cost",
                                          "exponent"};
static const char *const axis_names[3] = {"x", "y", "z"};
#define BOUNDS_KEY "arw_bounds_deg_per_sqrt_h"

/* The documented ranges (requirements.h), as messages write them. */
#define COST_RANGE "0 to 1e15"
#define EXPONENT_RANGE "0.01 to 10"
#define ARW_RANGE "1e-9 to 1000 deg/sqrt(h)"

/* An ARW as written (deg/sqrt(h)) -> rad/sqrt(s), in which the builder's
 * checks are made.  *ok 0 for a value nonzero as written but 0 after the
 * conversion (far below the range: the checks would take it for "no lower
 * bound"). */
static double to_rad(double v_deg_per_sqrt_h, int *ok)
{
    double r = v_deg_per_sqrt_h * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S;
    *ok = !(r == 0.0 && v_deg_per_sqrt_h != 0.0);
    return r;
}

/* "arw_bounds_deg_per_sqrt_h": [min, max] -> rad/sqrt(s); absent: *present 0. */
static arw_status read_bounds(arw__jctx *c, const cJSON *obj, double b[2], int *present)
{
    *present = 0;
    const cJSON *arr = arw__j_member(obj, BOUNDS_KEY);
    if (!arr)
        return ARW_OK;
    size_t mark = arw__j_path_key(c, BOUNDS_KEY);
    arw_status st = arw__j_expect_type(c, arr, cJSON_IsArray(arr),
                                "an array [min, max] of ARW in deg/sqrt(h)");
    if (st != ARW_OK)
        return st;
    size_t n = arw__j_child_count(arr);
    if (n != 2)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                    "expected 2 numbers [min, max] in deg/sqrt(h), got %zu", n);
    double v[2] = {0.0, 0.0}, r[2] = {0.0, 0.0};
    size_t k = 0;
    for (const cJSON *e = arr->child; e; e = e->next, k++) {
        size_t m2 = arw__j_path_index(c, k);
        st = arw__j_expect_type(c, e, cJSON_IsNumber(e), "a number (deg/sqrt(h))");
        if (st != ARW_OK)
            return st;
        v[k] = e->valuedouble;
        int ok;
        r[k] = to_rad(v[k], &ok);
        if (k == 0 && !(ok && arw__cost_min_ok(r[k])))
            return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE,
                        "%s is out of range (allowed: 0 for no lower bound, or " ARW_RANGE ")",
                        arw__num(v[k]).s);
        if (k == 1 && !arw__cost_max_ok(r[k]))
            return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE, "%s is out of range (allowed: " ARW_RANGE ")",
                        arw__num(v[k]).s);
        arw__j_path_pop(c, m2);
    }
    if (r[0] > r[1])
        return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE,
                    "the minimum %s is above the maximum %s deg/sqrt(h) (allowed: 0 <= min <= max)",
                    arw__num(v[0]).s, arw__num(v[1]).s);
    b[0] = r[0];
    b[1] = r[1];
    *present = 1;
    arw__j_path_pop(c, mark);
    return ARW_OK;
}

/* An ARW in deg/sqrt(h) at the current path, in ARW_RANGE -> rad/sqrt(s). */
static arw_status arw_value(arw__jctx *c, double v, double *out)
{
    int ok;
    double r = to_rad(v, &ok);
    if (!arw__cost_arw_ok(r))
        return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE, "%s is out of range (allowed: " ARW_RANGE ")",
                    arw__num(v).s);
    *out = r;
    return ARW_OK;
}

/* A cost at the current path, in COST_RANGE. */
static arw_status cost_value(arw__jctx *c, double v)
{
    if (!arw__cost_value_ok(v))
        return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE, "%s is out of range (allowed: " COST_RANGE ")",
                    arw__num(v).s);
    return ARW_OK;
}

static arw_status read_power(arw__jctx *c, const cJSON *obj, arw_axis_cost *a)
{
    double v = 0.0;
    int present;
    size_t mark;
    arw_status st = arw__j_number_member(c, obj, power_keys[0],
                                         "the reference ARW, " ARW_RANGE, &v, &present, &mark);
    if (st == ARW_OK)
        st = arw_value(c, v, &a->reference_arw_rad_per_sqrt_s);
    if (st != ARW_OK)
        return st;
    arw__j_path_pop(c, mark);
    st = arw__j_number_member(c, obj, power_keys[1], "the cost at the reference ARW, " COST_RANGE,
                              &v, &present, &mark);
    if (st == ARW_OK)
        st = cost_value(c, v);
    if (st != ARW_OK)
        return st;
    a->reference_cost = v;
    arw__j_path_pop(c, mark);
    st = arw__j_number_member(c, obj, power_keys[2],
                              "the exponent p of cost = c_ref (K_ref / K)^p, " EXPONENT_RANGE, &v,
                              &present, &mark);
    if (st != ARW_OK)
        return st;
    if (!arw__cost_exponent_ok(v))
        return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE, "%s is out of range (allowed: " EXPONENT_RANGE ")",
                    arw__num(v).s);
    a->exponent = v;
    arw__j_path_pop(c, mark);
    a->kind = ARW_COST_POWER;
    return ARW_OK;
}

static arw_status read_catalog(arw__jctx *c, const cJSON *obj, arw_axis_cost *a, arw_grade **owned)
{
    static const char *const keys[3] = {"name", "arw_deg_per_sqrt_h", "cost"};
    const cJSON *arr = arw__j_member(obj, "grades");
    size_t mark = arw__j_path_key(c, "grades");
    if (!arr)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                    "missing (required: the grades, [{\"name\", \"arw_deg_per_sqrt_h\", "
                    "\"cost\"}, ...])");
    arw_status st = arw__j_expect_type(c, arr, cJSON_IsArray(arr), "an array of grades");
    if (st != ARW_OK)
        return st;
    size_t n = arw__j_child_count(arr);
    if (n == 0)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "empty (give at least one grade)");
    arw_grade *g = calloc(n, sizeof *g);
    if (!g)
        return arw__j_fail(c, ARW_ERR_NO_MEMORY, "out of memory (%zu grades)", n);
    *owned = g; /* the reader's copy, freed once the model is built */
    size_t k = 0;
    for (const cJSON *e = arr->child; e; e = e->next, k++) {
        size_t m2 = arw__j_path_index(c, k);
        st = arw__j_expect_type(c, e, cJSON_IsObject(e), "an object {\"name\": ...}");
        if (st == ARW_OK)
            st = arw__j_check_keys(c, e, keys, 3);
        if (st == ARW_OK)
            st = name_member(c, e, "name", "the grade's name, a string of 1 to 63 bytes",
                             g[k].name, sizeof g[k].name);
        if (st != ARW_OK)
            return st;
        size_t j = arw__cost_grade_duplicate(g, k);
        if (j != k) {
            char shown[QUOTE_SIZE];
            arw__quote(shown, sizeof shown, g[k].name, strlen(g[k].name), QUOTE_MAX, 1);
            arw__j_path_key(c, "name");
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                        "'%s' is also the name of grade [%zu] (grade names must be unique)",
                        shown, j);
        }
        double v = 0.0;
        int present;
        size_t m3;
        st = arw__j_number_member(c, e, "arw_deg_per_sqrt_h", "the grade's ARW, " ARW_RANGE, &v,
                                  &present, &m3);
        if (st == ARW_OK)
            st = arw_value(c, v, &g[k].arw_rad_per_sqrt_s);
        if (st != ARW_OK)
            return st;
        arw__j_path_pop(c, m3);
        st = arw__j_number_member(c, e, "cost", "the grade's cost, " COST_RANGE, &v, &present, &m3);
        if (st == ARW_OK)
            st = cost_value(c, v);
        if (st != ARW_OK)
            return st;
        g[k].cost = v;
        arw__j_path_pop(c, m3);
        arw__j_path_pop(c, m2);
    }
    a->kind = ARW_COST_CATALOG;
    a->grade_count = n;
    a->grades = g;
    arw__j_path_pop(c, mark);
    return ARW_OK;
}

/* The model keys of obj ("model" and its members), bounds not included. */
static arw_status read_model(arw__jctx *c, const cJSON *obj, arw_axis_cost *a, arw_grade **owned)
{
    static const char *const models[2] = {"power", "catalog"};
    const cJSON *m = arw__j_member(obj, "model");
    size_t mark = arw__j_path_key(c, "model");
    if (!m)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "missing (required: \"power\" or \"catalog\")");
    arw_status st = arw__j_expect_type(c, m, cJSON_IsString(m) && m->valuestring,
                                "a string (\"power\" or \"catalog\")");
    if (st != ARW_OK)
        return st;
    size_t which = 0;
    st = name_lookup(c, m->valuestring, models, 2, "a cost model", "\"power\", \"catalog\"",
                     &which);
    if (st != ARW_OK)
        return st;
    arw__j_path_pop(c, mark);
    if (which == 0) {
        if (arw__j_member(obj, "grades")) {
            arw__j_path_key(c, "grades");
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                        "goes with model \"catalog\" (model \"power\" takes "
                        "reference_arw_deg_per_sqrt_h, reference_cost and exponent)");
        }
        return read_power(c, obj, a);
    }
    for (int i = 0; i < 3; i++)
        if (arw__j_member(obj, power_keys[i])) {
            arw__j_path_key(c, power_keys[i]);
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                        "goes with model \"power\" (model \"catalog\" takes grades)");
        }
    return read_catalog(c, obj, a, owned);
}

static int has_model_keys(const cJSON *obj)
{
    if (arw__j_member(obj, "model") || arw__j_member(obj, "grades"))
        return 1;
    for (int i = 0; i < 3; i++)
        if (arw__j_member(obj, power_keys[i]))
            return 1;
    return 0;
}

/* "x" -> 0 ... ; -1 otherwise. */
static int axis_index(const char *s)
{
    return s[0] >= 'x' && s[0] <= 'z' && s[1] == '\0' ? s[0] - 'x' : -1;
}

static arw_status read_same_for(arw__jctx *c, const cJSON *obj, int group[3])
{
    for (int i = 0; i < 3; i++)
        group[i] = i;
    const cJSON *arr = arw__j_member(obj, "same_for");
    if (!arr)
        return ARW_OK;
    size_t mark = arw__j_path_key(c, "same_for");
    arw_status st = arw__j_expect_type(c, arr, cJSON_IsArray(arr), "an array of 2 or 3 axis names");
    if (st != ARW_OK)
        return st;
    size_t n = arw__j_child_count(arr);
    if (n < 2 || n > 3)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                    "%zu ax%s (allowed: 2 or 3 of \"x\", \"y\", \"z\")", n, n == 1 ? "is" : "es");
    int axes[3] = {0, 0, 0}, seen[3] = {0, 0, 0};
    size_t k = 0;
    for (const cJSON *e = arr->child; e; e = e->next, k++) {
        size_t m2 = arw__j_path_index(c, k);
        st = arw__j_expect_type(c, e, cJSON_IsString(e) && e->valuestring,
                         "an axis name (\"x\", \"y\" or \"z\")");
        if (st != ARW_OK)
            return st;
        int a = axis_index(e->valuestring);
        if (a < 0) {
            char shown[QUOTE_SIZE];
            arw__quote(shown, sizeof shown, e->valuestring, strlen(e->valuestring), QUOTE_MAX, 1);
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                        "'%s' is not an axis (allowed: \"x\", \"y\", \"z\")", shown);
        }
        if (seen[a])
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "\"%c\" twice (the axes must differ)",
                        'x' + a);
        seen[a] = 1;
        axes[k] = a;
        arw__j_path_pop(c, m2);
    }
    int g = 3;
    for (size_t i = 0; i < n; i++)
        g = axes[i] < g ? axes[i] : g;
    for (size_t i = 0; i < n; i++)
        group[axes[i]] = g;
    arw__j_path_pop(c, mark);
    return ARW_OK;
}

/* ---- consistency of the whole cost object ----
 *
 * The builder decides (arw__cost_new, on the converted values, as the
 * allocator compares them); the messages show the values as written, read
 * back from the tree. */

/* The object axis i's bounds come from: its own, else the shared ones; NULL
 * when neither gives bounds ([0, +inf]). */
static const cJSON *bounds_owner(const cJSON *root, const cJSON *axis_obj)
{
    if (axis_obj && arw__j_member(axis_obj, BOUNDS_KEY))
        return axis_obj;
    return arw__j_member(root, BOUNDS_KEY) ? root : NULL;
}

/* "$.KEY" (owner is root) or "$.x.KEY" as text, and the context's path set
 * to it when c is not NULL. */
static void owner_path(arw__jctx *c, char *out, size_t size, const cJSON *root,
                       const cJSON *owner, int axis, const char *key)
{
    int own = owner != root;
    (void)snprintf(out, size, "$.%s%s%s", own ? axis_names[axis] : "", own ? "." : "", key);
    if (c) {
        arw__j_path_set_root(c);
        if (own)
            arw__j_path_key(c, axis_names[axis]);
        arw__j_path_key(c, key);
    }
}

/* The bounds [min, max] of owner as written, deg/sqrt(h). */
static void written_bounds(const cJSON *owner, double out[2])
{
    const cJSON *arr = owner ? arw__j_member(owner, BOUNDS_KEY) : NULL;
    out[0] = 0.0;
    out[1] = INFINITY;
    if (arr && arr->child && arr->child->next) {
        out[0] = arr->child->valuedouble;
        out[1] = arr->child->next->valuedouble;
    }
}

/* A catalog axis with no grade within its bounds (f->lo, f->hi: its grades
 * of least and largest ARW). */
static arw_status grades_out_of_bounds(arw__jctx *c, const cJSON *root, const cJSON *const ax[3],
                                       const arw__cost_fail *f)
{
    int i = f->axis;
    const cJSON *gowner = ax[i] ? ax[i] : root;
    const cJSON *garr = arw__j_member(gowner, "grades");
    double glo = 0.0, ghi = 0.0, b[2];
    size_t k = 0;
    for (const cJSON *e = garr->child; e; e = e->next, k++) {
        double v = arw__j_member(e, "arw_deg_per_sqrt_h")->valuedouble;
        if (k == f->lo)
            glo = v;
        if (k == f->hi)
            ghi = v;
    }
    char gpath[32], bpath[64], range[72];
    owner_path(NULL, gpath, sizeof gpath, root, gowner, i, "grades");
    const cJSON *bowner = bounds_owner(root, ax[i]);
    written_bounds(bowner, b);
    owner_path(c, bpath, sizeof bpath, root, bowner, i, BOUNDS_KEY);
    if (f->lo == f->hi || glo == ghi)
        (void)snprintf(range, sizeof range, "%s", arw__num(glo).s);
    else
        (void)snprintf(range, sizeof range, "%s to %s", arw__num(glo).s, arw__num(ghi).s);
    return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE,
                       "the bounds [%s, %s] deg/sqrt(h) exclude every grade of %s, whose ARW "
                       "is %s deg/sqrt(h) (widen the bounds to include at least one grade)",
                       arw__num(b[0]).s, arw__num(b[1]).s, gpath, range);
}

/* Tied axes f->axis, f->axis2 whose bounds do not overlap. */
static arw_status tied_bounds_apart(arw__jctx *c, const cJSON *root, const cJSON *const ax[3],
                                    const arw__cost_fail *f)
{
    int i = f->axis, j = f->axis2;
    double wi[2], wj[2];
    written_bounds(bounds_owner(root, ax[i]), wi);
    written_bounds(bounds_owner(root, ax[j]), wj);
    arw__j_path_set_root(c);
    arw__j_path_key(c, "same_for");
    return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE,
                       "the bounds of %s [%s, %s] and %s [%s, %s] deg/sqrt(h) do not "
                       "overlap (tied axes need a common ARW)",
                       axis_names[i], arw__num(wi[0]).s, arw__num(wi[1]).s, axis_names[j],
                       arw__num(wj[0]).s, arw__num(wj[1]).s);
}

/* Tied catalog axes f->axes[0 .. n-1] with no grade ARW in common. */
static arw_status tied_grades_apart(arw__jctx *c, const cJSON *root, const cJSON *const ax[3],
                                    const arw__cost_fail *f)
{
    char list[160], gpath[32];
    size_t len = 0;
    int n = f->n;
    for (int q = 0; q < n; q++) {
        int a = f->axes[q];
        owner_path(NULL, gpath, sizeof gpath, root, ax[a] ? ax[a] : root, a, "grades");
        int w = snprintf(list + len, sizeof list - len, "%s%s (%s)",
                         q == 0 ? "" : q == n - 1 ? " and " : ", ", axis_names[a], gpath);
        if (w > 0 && (size_t)w < sizeof list - len)
            len += (size_t)w;
    }
    arw__j_path_set_root(c);
    arw__j_path_key(c, "same_for");
    return arw__j_fail(c, ARW_ERR_OUT_OF_RANGE,
                       "the tied axes %s have no grade of the same ARW within their bounds "
                       "(tied axes need a common ARW: give %s a grade of equal "
                       "arw_deg_per_sqrt_h within the bounds)",
                       list, n == 2 ? "both" : "each");
}

/* The builder refused the model the reader read: the checks of the whole
 * object (they come last), or no memory. */
static arw_status cost_new_failed(arw__jctx *c, const cJSON *root, const cJSON *const ax[3],
                                  const arw__cost_fail *f, const arw_axis_cost axis[3],
                                  const int group[3])
{
    switch (f->code) {
    case ARW__COST_GRADES_OUT: return grades_out_of_bounds(c, root, ax, f);
    case ARW__COST_TIED_BOUNDS: return tied_bounds_apart(c, root, ax, f);
    case ARW__COST_TIED_GRADES: return tied_grades_apart(c, root, ax, f);
    case ARW__COST_NO_MEMORY:
        arw__j_path_set_root(c);
        return arw__j_fail(c, ARW_ERR_NO_MEMORY, "out of memory (building the cost model)");
    default: {
        char msg[320];
        arw_status st = arw__cost_fail_text(f, axis, group, msg, sizeof msg);
        arw__j_path_set_root(c);
        return arw__j_fail(c, st, "refused by the cost model builder (%s); the reader should "
                           "have said why: please report this", msg);
    }
    }
}

/* The reader's grade arrays: the shared one, then x, y, z. */
typedef struct cost_read {
    arw_grade *owned[4];
} cost_read;

static arw_status build_cost(arw__jctx *c, const cJSON *root, cost_read *rd, arw_cost_model **out)
{
    static const char *const keys[] = {"model",  "reference_arw_deg_per_sqrt_h", "reference_cost",
                                       "exponent", "grades", BOUNDS_KEY, "x", "y", "z",
                                       "same_for"};
    static const char *const axis_keys[] = {"model",  "reference_arw_deg_per_sqrt_h",
                                            "reference_cost", "exponent", "grades", BOUNDS_KEY};
    arw_status st = arw__j_expect_type(c, root, cJSON_IsObject(root), "an object (the cost model)");
    if (st == ARW_OK)
        st = arw__j_check_keys(c, root, keys, sizeof keys / sizeof keys[0]);
    if (st != ARW_OK)
        return st;
    const cJSON *ax[3];
    int overridden = 0;
    for (int i = 0; i < 3; i++) {
        ax[i] = arw__j_member(root, axis_names[i]);
        overridden += ax[i] != NULL;
    }
    arw_axis_cost shared;
    memset(&shared, 0, sizeof shared);
    int has_shared = has_model_keys(root) || overridden < 3;
    if (has_shared) {
        if (!arw__j_member(root, "model") && overridden == 3) {
            arw__j_path_key(c, "model");
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                        "missing (required with the shared model's keys: \"power\" or "
                        "\"catalog\"; or remove those keys: x, y and z all have their own model)");
        }
        if (!arw__j_member(root, "model") && overridden > 0) {
            arw__j_path_key(c, "model");
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                        "missing (required: \"power\" or \"catalog\" for the axes without their "
                        "own model, or give all of x, y, z)");
        }
        st = read_model(c, root, &shared, &rd->owned[0]);
        if (st != ARW_OK)
            return st;
    }
    double shared_bounds[2] = {0.0, INFINITY};
    int present, group[3];
    st = read_bounds(c, root, shared_bounds, &present);
    if (st == ARW_OK)
        st = read_same_for(c, root, group);
    if (st != ARW_OK)
        return st;
    arw_axis_cost axis[3];
    memset(axis, 0, sizeof axis);
    for (int i = 0; i < 3; i++) {
        arw_axis_cost *a = &axis[i];
        if (!ax[i]) {
            *a = shared;
            a->bounds_rad_per_sqrt_s[0] = shared_bounds[0];
            a->bounds_rad_per_sqrt_s[1] = shared_bounds[1];
            continue;
        }
        size_t mark = arw__j_path_key(c, axis_names[i]);
        st = arw__j_expect_type(c, ax[i], cJSON_IsObject(ax[i]),
                         "an object (a complete power or catalog cost for this axis)");
        if (st != ARW_OK)
            return st;
        for (const cJSON *e = ax[i]->child; e; e = e->next)
            if (strcmp(e->string, "same_for") == 0 || axis_index(e->string) >= 0) {
                arw__j_path_key(c, e->string);
                return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT,
                            "not allowed inside an axis (%s goes at the top of the cost object)",
                            e->string);
            }
        st = arw__j_check_keys(c, ax[i], axis_keys, sizeof axis_keys / sizeof axis_keys[0]);
        if (st == ARW_OK)
            st = read_model(c, ax[i], a, &rd->owned[1 + i]);
        if (st != ARW_OK)
            return st;
        a->bounds_rad_per_sqrt_s[0] = shared_bounds[0];
        a->bounds_rad_per_sqrt_s[1] = shared_bounds[1];
        st = read_bounds(c, ax[i], a->bounds_rad_per_sqrt_s, &present);
        if (st != ARW_OK)
            return st;
        arw__j_path_pop(c, mark);
    }
    arw__cost_fail f;
    if (arw__cost_new(axis, group, out, &f) != ARW_OK)
        return cost_new_failed(c, root, ax, &f, axis, group);
    return ARW_OK;
}

arw_status arw_cost_parse(const char *json, size_t len, const char *label, arw_cost_model **out,
                          char *err, size_t err_size)
{
    arw__jctx c;
    ctx_init(&c, label, "cost", err, err_size);
    if (!out)
        return arw__j_fail(&c, ARW_ERR_INVALID_ARGUMENT, "no place for the cost model (out is NULL)");
    *out = NULL;
    if (!json && len > 0)
        return arw__j_fail(&c, ARW_ERR_INVALID_ARGUMENT, "no JSON text (json is NULL)");
    cJSON *root = NULL;
    arw_status st = load_tree(&c, json ? json : "", len, NULL, &root);
    if (st != ARW_OK)
        return st;
    cost_read rd;
    memset(&rd, 0, sizeof rd);
    st = build_cost(&c, root, &rd, out);
    cJSON_Delete(root);
    for (int i = 0; i < 4; i++)
        free(rd.owned[i]);
    if (st != ARW_OK) {
        arw_cost_destroy(*out);
        *out = NULL;
        return st;
    }
    if (err && err_size)
        err[0] = '\0';
    return ARW_OK;
}
