/*
 * reqs/requirements.c - requirement sets and cost models: their storage, the
 * builders of arwalloc/requirements.h, and the one validation that every
 * set and model passes, built in code or read from JSON (build_internal.h;
 * the reader is io/requirements_json.c).
 *
 * Builder messages name the argument or member and show the value as
 * given, in its own unit: "limit_value: -1 is out of range (allowed: > 0
 * m)".  The reader words the same checks with a JSON path and the value as
 * written.
 */
#include "reqs/reqs_internal.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "arwalloc/statistics.h"
#include "core/core_internal.h"

/* Longest name quoted in a message, bytes, and the buffer it needs. */
#define SHOW_MAX 48
#define SHOW_SIZE (4 * SHOW_MAX + 4)

/* ---- tables ---- */

const arw__limit_unit arw__limit_units[ARW__LIMIT_UNIT_COUNT] = {
    {"limit_m", "m", 0, 1.0},
    {"limit_km", "km", 0, 1000.0},
    {"limit_nmi", "nmi", 0, ARW_NMI_M},
    {"limit_mps", "mps", 1, 1.0},
    {"limit_deg", "deg", 2, ARW_PI / 180.0},
    {"limit_arcmin", "arcmin", 2, ARW_PI / 10800.0},
    {"limit_arcsec", "arcsec", 2, ARW_PI / 648000.0},
    {"limit_mrad", "mrad", 2, 1e-3}};

static const char *const kind_units[3] = {"m, km or nmi", "mps",
                                          "deg, arcmin, arcsec or mrad"};
static const char *const kind_plural[3] = {"positions", "velocities",
                                           "angles (heading and tilts)"};
static const char *const kind_si[3] = {"m", "m/s", "rad"};

int arw__quantity_kind(arw_quantity q)
{
    if (q <= ARW_Q_POSITION_HORIZONTAL)
        return 0;
    if (q <= ARW_Q_VELOCITY_HORIZONTAL)
        return 1;
    return 2;
}

void arw__statistic_set(arw_statistic *s, arw_statistic_kind kind, double value)
{
    s->kind = kind;
    s->value = value;
    switch (kind) {
    case ARW_STATISTIC_K_SIGMA:
        (void)snprintf(s->name, sizeof s->name, "%dsigma", (int)value);
        break;
    case ARW_STATISTIC_PROBABILITY:
        (void)snprintf(s->name, sizeof s->name, "p=%.15g", value);
        break;
    case ARW_STATISTIC_DRMS:
        (void)snprintf(s->name, sizeof s->name, "%s", value == 1.0 ? "drms" : "2drms");
        break;
    case ARW_STATISTIC_CIRCLE:
        (void)snprintf(s->name, sizeof s->name, "%s", value == ARW_STAT_P_CEP ? "cep" : "cep95");
        break;
    }
}

static const char *stat_kind_name(arw_statistic_kind k)
{
    switch (k) {
    case ARW_STATISTIC_K_SIGMA: return "ARW_STATISTIC_K_SIGMA";
    case ARW_STATISTIC_PROBABILITY: return "ARW_STATISTIC_PROBABILITY";
    case ARW_STATISTIC_DRMS: return "ARW_STATISTIC_DRMS";
    case ARW_STATISTIC_CIRCLE: return "ARW_STATISTIC_CIRCLE";
    }
    return "?";
}

/* A value the kind allows (the probability range apart). */
static int stat_value_ok(arw_statistic_kind k, double v)
{
    switch (k) {
    case ARW_STATISTIC_K_SIGMA: return v == 1.0 || v == 2.0 || v == 3.0;
    case ARW_STATISTIC_PROBABILITY: return arw__rq_probability_ok(v);
    case ARW_STATISTIC_DRMS: return v == 1.0 || v == 2.0;
    case ARW_STATISTIC_CIRCLE: return v == ARW_STAT_P_CEP || v == ARW_STAT_P_CEP95;
    }
    return 0;
}

/* ---- requirement checks ---- */

int arw__rq_duration_ok(double duration_s)
{
    return isfinite(duration_s) && duration_s >= 0.0;
}

arw__rq_code arw__rq_check_limit(double value, double si)
{
    if (!(value > 0.0))
        return ARW__RQ_LIMIT_VALUE;
    if (!(si > 0.0))
        return ARW__RQ_LIMIT_SMALL;
    if (!isfinite(si))
        return ARW__RQ_LIMIT_LARGE;
    return ARW__RQ_OK;
}

int arw__rq_probability_ok(double p)
{
    return p > 0.0 && p < 1.0;
}

arw__rq_code arw__rq_check_time(double t_s, double duration_s)
{
    if (!(t_s >= 0.0))
        return ARW__RQ_TIME_NEGATIVE;
    if (!isfinite(t_s))
        return ARW__RQ_TIME_LARGE;
    if (duration_s > 0.0 && t_s > duration_s)
        return ARW__RQ_TIME_BEYOND;
    return ARW__RQ_OK;
}

int arw__rq_window_ok(double t0_s, double t1_s)
{
    return t1_s > t0_s;
}

/* ---- requirement sets ---- */

/* One requirement and its times: data holds the times in s (listed times),
 * then the times as written in h (when parsed). */
typedef struct rq_node {
    arw_requirement r;
    const double *written_h; /* NULL: built in code */
    double data[];
} rq_node;

struct arw_requirement_set {
    double duration_s; /* 0: no check at add */
    int form;          /* ARW__RQ_FORM_*, for the parsed requirements */
    size_t count, cap;
    rq_node **node;
};

arw_requirement_set *arw__requirements_new(double duration_s, int form)
{
    if (!arw__rq_duration_ok(duration_s))
        return NULL;
    arw_requirement_set *set = calloc(1, sizeof *set);
    if (set) {
        set->duration_s = duration_s;
        set->form = form;
    }
    return set;
}

void arw_requirements_destroy(arw_requirement_set *set)
{
    if (!set)
        return;
    for (size_t i = 0; i < set->count; i++)
        free(set->node[i]);
    free(set->node);
    free(set);
}

arw_requirement_set *arw_requirements_copy(const arw_requirement_set *set)
{
    if (!set)
        return NULL;
    arw_requirement_set *c = arw__requirements_new(set->duration_s, set->form);
    for (size_t i = 0; c && i < set->count; i++) {
        arw__rq_fail fail;
        if (arw__requirements_add(c, &set->node[i]->r, set->node[i]->written_h, &fail) != ARW_OK) {
            arw_requirements_destroy(c);
            c = NULL;
        }
    }
    return c;
}

size_t arw_requirements_count(const arw_requirement_set *set)
{
    return set ? set->count : 0;
}

const arw_requirement *arw_requirements_get(const arw_requirement_set *set, size_t i)
{
    return set && i < set->count ? &set->node[i]->r : NULL;
}

static arw__rq_code check_statistic(const arw_requirement *r)
{
    const arw_statistic *s = &r->statistic;
    if ((unsigned)s->kind > (unsigned)ARW_STATISTIC_CIRCLE)
        return ARW__RQ_STAT_KIND;
    int scalar_kind = s->kind == ARW_STATISTIC_K_SIGMA || s->kind == ARW_STATISTIC_PROBABILITY;
    if (scalar_kind == arw_quantity_is_horizontal(r->quantity))
        return ARW__RQ_STAT_FAMILY;
    if (!stat_value_ok(s->kind, s->value))
        return s->kind == ARW_STATISTIC_PROBABILITY ? ARW__RQ_PROBABILITY : ARW__RQ_STAT_VALUE;
    arw_statistic canon;
    arw__statistic_set(&canon, s->kind, s->value);
    if (s->name[0] && strncmp(s->name, canon.name, sizeof s->name) != 0)
        return ARW__RQ_STAT_NAME;
    return ARW__RQ_OK;
}

/* The unit of r->limit_unit, or NULL. */
static const arw__limit_unit *unit_of(const char *name, size_t size)
{
    if (memchr(name, '\0', size) == NULL)
        return NULL;
    for (size_t i = 0; i < ARW__LIMIT_UNIT_COUNT; i++)
        if (strcmp(name, arw__limit_units[i].unit) == 0)
            return &arw__limit_units[i];
    return NULL;
}

#define LIMIT_REL_TOL 1e-12

static arw__rq_code check_limit(const arw_requirement *r)
{
    const arw__limit_unit *u = unit_of(r->limit_unit, sizeof r->limit_unit);
    if (!u)
        return ARW__RQ_UNIT;
    if (u->kind != arw__quantity_kind(r->quantity))
        return ARW__RQ_UNIT_KIND;
    if (!isfinite(r->limit_value) || !isfinite(r->limit_si))
        return ARW__RQ_LIMIT_NOT_FINITE;
    arw__rq_code c = arw__rq_check_limit(r->limit_value, r->limit_si);
    if (c != ARW__RQ_OK)
        return c;
    double want = r->limit_value * u->to_si;
    if (!(fabs(r->limit_si - want) <= LIMIT_REL_TOL * want))
        return ARW__RQ_LIMIT_MISMATCH;
    return ARW__RQ_OK;
}

static arw__rq_code check_times(const arw_requirement_set *set, const arw_requirement *r,
                                size_t *index)
{
    *index = 0;
    if (r->window != 0 && r->window != 1)
        return ARW__RQ_WINDOW_FLAG;
    if (!r->window) {
        if (r->time_count == 0)
            return ARW__RQ_NO_TIMES;
        if (!r->times_s)
            return ARW__RQ_TIMES_NULL;
        for (size_t k = 0; k < r->time_count; k++) {
            arw__rq_code c = arw__rq_check_time(r->times_s[k], set->duration_s);
            if (c != ARW__RQ_OK) {
                *index = k;
                return c;
            }
        }
        return ARW__RQ_OK;
    }
    if (r->time_count != 0)
        return ARW__RQ_WINDOW_COUNT;
    for (size_t k = 0; k < 2; k++) {
        arw__rq_code c = arw__rq_check_time(r->window_s[k], set->duration_s);
        if (c != ARW__RQ_OK) {
            *index = k;
            return c;
        }
    }
    if (!arw__rq_window_ok(r->window_s[0], r->window_s[1])) {
        *index = 1;
        return ARW__RQ_WINDOW_ORDER;
    }
    return ARW__RQ_OK;
}

/* Every check, in the reader's order: id, quantity, statistic, limit,
 * times, then the id against the others. */
static arw__rq_code check_requirement(const arw_requirement_set *set, const arw_requirement *r,
                                      size_t *index)
{
    *index = 0;
    if (memchr(r->id, '\0', sizeof r->id) == NULL)
        return ARW__RQ_ID_UNTERMINATED;
    if ((unsigned)r->quantity >= ARW_QUANTITY_COUNT)
        return ARW__RQ_QUANTITY;
    arw__rq_code c = check_statistic(r);
    if (c == ARW__RQ_OK)
        c = check_limit(r);
    if (c == ARW__RQ_OK)
        c = check_times(set, r, index);
    if (c != ARW__RQ_OK)
        return c;
    if (r->id[0])
        for (size_t j = 0; j < set->count; j++)
            if (strcmp(set->node[j]->r.id, r->id) == 0) {
                *index = j;
                return ARW__RQ_ID_DUPLICATE;
            }
    return ARW__RQ_OK;
}

arw_status arw__requirements_add(arw_requirement_set *set, const arw_requirement *r,
                                 const double *written_h, arw__rq_fail *fail)
{
    fail->index = 0;
    fail->code = check_requirement(set, r, &fail->index);
    if (fail->code != ARW__RQ_OK)
        return ARW_ERR_INVALID_ARGUMENT; /* the caller words it */
    size_t n_s = r->window ? 0 : r->time_count;
    size_t n_h = written_h ? (r->window ? 2 : r->time_count) : 0;
    if (n_s + n_h < n_s || n_s + n_h > (SIZE_MAX - sizeof(rq_node)) / sizeof(double)) {
        fail->code = ARW__RQ_NO_MEMORY;
        return ARW_ERR_NO_MEMORY;
    }
    if (set->count == set->cap) {
        size_t cap = set->cap ? 2 * set->cap : 8;
        rq_node **g = cap <= SIZE_MAX / sizeof *g ? realloc(set->node, cap * sizeof *g) : NULL;
        if (!g) {
            fail->code = ARW__RQ_NO_MEMORY;
            return ARW_ERR_NO_MEMORY;
        }
        set->node = g;
        set->cap = cap;
    }
    rq_node *nd = malloc(sizeof *nd + (n_s + n_h) * sizeof(double));
    if (!nd) {
        fail->code = ARW__RQ_NO_MEMORY;
        return ARW_ERR_NO_MEMORY;
    }
    nd->r = *r;
    if (!nd->r.statistic.name[0])
        arw__statistic_set(&nd->r.statistic, r->statistic.kind, r->statistic.value);
    if (r->window) {
        nd->r.time_count = 0;
        nd->r.times_s = NULL;
    } else {
        memcpy(nd->data, r->times_s, n_s * sizeof(double));
        nd->r.times_s = nd->data;
        nd->r.window_s[0] = nd->r.window_s[1] = 0.0;
    }
    if (written_h) {
        memcpy(nd->data + n_s, written_h, n_h * sizeof(double));
        nd->written_h = nd->data + n_s;
    } else {
        nd->written_h = NULL;
    }
    set->node[set->count++] = nd;
    return ARW_OK;
}

/* 'text' of at most size bytes for a message. */
static void show(char out[SHOW_SIZE], const char *s, size_t size)
{
    const char *nul = memchr(s, '\0', size);
    arw__quote(out, SHOW_SIZE, s, nul ? (size_t)(nul - s) : size, SHOW_MAX, 0);
}

arw_status arw__rq_fail_text(const arw__rq_fail *fail, const arw_requirement *r,
                             const arw_requirement_set *set, char *err, size_t err_size)
{
    char q[SHOW_SIZE];
    size_t k = fail->index;
    int qkind = (unsigned)r->quantity < ARW_QUANTITY_COUNT ? arw__quantity_kind(r->quantity) : 0;
    const char *qn = arw_quantity_name(r->quantity);
    const char *times = r->window ? "window_s" : "times_s";
    const arw_statistic *s = &r->statistic;
    switch (fail->code) {
    case ARW__RQ_OK:
        return ARW_OK;
    case ARW__RQ_NO_MEMORY:
        arw__set_err(err, err_size, "out of memory (adding a requirement of %zu times)",
                     r->window ? (size_t)2 : r->time_count);
        return ARW_ERR_NO_MEMORY;
    case ARW__RQ_ID_UNTERMINATED:
        arw__set_err(err, err_size, "id: no NUL within its %zu bytes (allowed: \"\" for none, or "
                     "1 to %zu bytes)", sizeof r->id, sizeof r->id - 1);
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__RQ_ID_DUPLICATE:
        show(q, r->id, sizeof r->id);
        arw__set_err(err, err_size, "id: '%s' is also the id of requirements[%zu] (ids must be "
                     "unique)", q, k);
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__RQ_QUANTITY:
        arw__set_err(err, err_size, "quantity: %d is not an arw_quantity (allowed: 0 to %d, "
                     "ARW_Q_POSITION_EAST to ARW_Q_TILT_NORTH)", (int)r->quantity,
                     (int)ARW_QUANTITY_COUNT - 1);
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__RQ_STAT_KIND:
        arw__set_err(err, err_size, "statistic.kind: %d is not an arw_statistic_kind (allowed: "
                     "ARW_STATISTIC_K_SIGMA, ARW_STATISTIC_PROBABILITY, ARW_STATISTIC_DRMS or "
                     "ARW_STATISTIC_CIRCLE)", (int)s->kind);
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__RQ_STAT_FAMILY:
        arw__set_err(err, err_size, "statistic.kind: %s is for %s quantities; %s takes %s",
                     stat_kind_name(s->kind), arw_quantity_is_horizontal(r->quantity) ? "scalar"
                                                                                    : "horizontal",
                     qn, arw_quantity_is_horizontal(r->quantity)
                             ? "ARW_STATISTIC_DRMS or ARW_STATISTIC_CIRCLE"
                             : "ARW_STATISTIC_K_SIGMA or ARW_STATISTIC_PROBABILITY");
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__RQ_STAT_VALUE:
        arw__set_err(err, err_size, "statistic.value: %s is not a value of %s (allowed: %s)",
                     arw__num(s->value).s, stat_kind_name(s->kind),
                     s->kind == ARW_STATISTIC_K_SIGMA ? "1, 2 or 3"
                     : s->kind == ARW_STATISTIC_DRMS  ? "1 or 2"
                                                      : "0.5 (cep) or 0.95 (cep95)");
        return isfinite(s->value) ? ARW_ERR_OUT_OF_RANGE : ARW_ERR_NOT_FINITE;
    case ARW__RQ_PROBABILITY:
        arw__set_err(err, err_size, "statistic.value: %s is %s (allowed: 0 < p < 1)",
                     arw__num(s->value).s, isfinite(s->value) ? "out of range" : "not finite");
        return isfinite(s->value) ? ARW_ERR_OUT_OF_RANGE : ARW_ERR_NOT_FINITE;
    case ARW__RQ_STAT_NAME: {
        arw_statistic canon;
        arw__statistic_set(&canon, s->kind, s->value);
        show(q, s->name, sizeof s->name);
        arw__set_err(err, err_size, "statistic.name: '%s' is not the name of %s %s (allowed: "
                     "'%s', or \"\" for it)", q, stat_kind_name(s->kind), arw__num(s->value).s,
                     canon.name);
        return ARW_ERR_INVALID_ARGUMENT;
    }
    case ARW__RQ_UNIT:
        show(q, r->limit_unit, sizeof r->limit_unit);
        arw__set_err(err, err_size, "limit_unit: '%s' is not a limit unit (allowed: m, km, nmi, "
                     "mps, deg, arcmin, arcsec, mrad)", q);
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__RQ_UNIT_KIND: {
        const arw__limit_unit *u = unit_of(r->limit_unit, sizeof r->limit_unit);
        arw__set_err(err, err_size, "limit_unit: '%s' is for %s; %s takes %s", u->unit,
                     kind_plural[u->kind], qn, kind_units[qkind]);
        return ARW_ERR_INVALID_ARGUMENT;
    }
    case ARW__RQ_LIMIT_NOT_FINITE:
        if (!isfinite(r->limit_value))
            arw__set_err(err, err_size, "limit_value: %s is not finite (allowed: > 0 %s)",
                         arw__num(r->limit_value).s, r->limit_unit);
        else
            arw__set_err(err, err_size, "limit_si: %s is not finite (allowed: > 0 %s)",
                         arw__num(r->limit_si).s, kind_si[qkind]);
        return ARW_ERR_NOT_FINITE;
    case ARW__RQ_LIMIT_VALUE:
        arw__set_err(err, err_size, "limit_value: %s is out of range (allowed: > 0 %s)",
                     arw__num(r->limit_value).s, r->limit_unit);
        return ARW_ERR_OUT_OF_RANGE;
    case ARW__RQ_LIMIT_SMALL:
    case ARW__RQ_LIMIT_LARGE:
        arw__set_err(err, err_size, "limit_si: %s is out of range (allowed: > 0 %s, finite)",
                     arw__num(r->limit_si).s, kind_si[qkind]);
        return ARW_ERR_OUT_OF_RANGE;
    case ARW__RQ_LIMIT_MISMATCH: {
        const arw__limit_unit *u = unit_of(r->limit_unit, sizeof r->limit_unit);
        arw__set_err(err, err_size, "limit_si: %s %s is not limit_value %s %s, %s %s (allowed: "
                     "within a relative %g of it)", arw__num(r->limit_si).s, kind_si[qkind],
                     arw__num(r->limit_value).s, u->unit, arw__num(r->limit_value * u->to_si).s,
                     kind_si[qkind], LIMIT_REL_TOL);
        return ARW_ERR_OUT_OF_RANGE;
    }
    case ARW__RQ_WINDOW_FLAG:
        arw__set_err(err, err_size, "window: %d (allowed: 0 for the times in times_s, 1 for the "
                     "window in window_s)", r->window);
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__RQ_NO_TIMES:
        arw__set_err(err, err_size, "time_count: 0 (give at least one time in times_s, or a "
                     "window)");
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__RQ_TIMES_NULL:
        arw__set_err(err, err_size, "times_s: NULL with time_count %zu (give the times)",
                     r->time_count);
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__RQ_WINDOW_COUNT:
        arw__set_err(err, err_size, "time_count: %zu with a window (allowed: 0: a window lists "
                     "no times)", r->time_count);
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__RQ_TIME_NEGATIVE:
    case ARW__RQ_TIME_LARGE:
    case ARW__RQ_TIME_BEYOND:
    case ARW__RQ_WINDOW_ORDER: {
        double t = r->window ? r->window_s[k] : r->times_s[k];
        if (fail->code == ARW__RQ_WINDOW_ORDER) {
            arw__set_err(err, err_size, "window_s[1]: %s is not after the window's start %s s "
                         "(allowed: 0 <= t0 < t1)", arw__num(t).s, arw__num(r->window_s[0]).s);
            return ARW_ERR_OUT_OF_RANGE;
        }
        if (fail->code == ARW__RQ_TIME_BEYOND) {
            arw__numtext d = arw__num(set->duration_s);
            arw__set_err(err, err_size, "%s[%zu]: %s is beyond the mission's %s s (allowed: 0 to "
                         "%s s)", times, k, arw__num(t).s, d.s, d.s);
            return ARW_ERR_OUT_OF_RANGE;
        }
        if (!isfinite(t)) {
            arw__set_err(err, err_size, "%s[%zu]: %s is not finite (allowed: finite, >= 0 s)",
                         times, k, arw__num(t).s);
            return ARW_ERR_NOT_FINITE;
        }
        arw__set_err(err, err_size, "%s[%zu]: %s is out of range (allowed: >= 0 s)", times, k,
                     arw__num(t).s);
        return ARW_ERR_OUT_OF_RANGE;
    }
    }
    arw__set_err(err, err_size, "requirement refused (check %d)", (int)fail->code);
    return ARW_ERR_INVALID_ARGUMENT;
}

arw_status arw_requirements_create(double duration_s, arw_requirement_set **out, char *err,
                                   size_t err_size)
{
    arw__set_err(err, err_size, "%s", "");
    if (!out) {
        arw__set_err(err, err_size, "out: NULL (no place for the requirements)");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    *out = NULL;
    if (!arw__rq_duration_ok(duration_s)) {
        arw__set_err(err, err_size, "duration_s: %s is %s (allowed: finite and >= 0; 0 to skip "
                     "the check)", arw__num(duration_s).s,
                     isfinite(duration_s) ? "out of range" : "not finite");
        return isfinite(duration_s) ? ARW_ERR_OUT_OF_RANGE : ARW_ERR_NOT_FINITE;
    }
    *out = arw__requirements_new(duration_s, ARW__RQ_FORM_ARRAY);
    if (!*out) {
        arw__set_err(err, err_size, "out of memory (creating a requirement set)");
        return ARW_ERR_NO_MEMORY;
    }
    return ARW_OK;
}

arw_status arw_requirements_add(arw_requirement_set *set, const arw_requirement *r, char *err,
                                size_t err_size)
{
    arw__set_err(err, err_size, "%s", "");
    if (!set || !r) {
        arw__set_err(err, err_size, "%s: NULL (%s)", set ? "r" : "set",
                     set ? "no requirement to add" : "create one with arw_requirements_create");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    arw__rq_fail fail;
    arw_status st = arw__requirements_add(set, r, NULL, &fail);
    if (st != ARW_OK)
        return arw__rq_fail_text(&fail, r, set, err, err_size);
    return ARW_OK;
}

arw_status arw_requirements_check_duration(const arw_requirement_set *set, double duration_s,
                                           const char *label, char *err, size_t err_size)
{
    if (!label || !label[0])
        label = "requirements";
    arw__set_err(err, err_size, "%s", "");
    if (!set) {
        arw__set_err(err, err_size, "%s: no requirements (set is NULL)", label);
        return ARW_ERR_INVALID_ARGUMENT;
    }
    if (!(duration_s > 0.0) || isinf(duration_s)) {
        arw__set_err(err, err_size, "%s: mission duration %s s is out of range (allowed: finite "
                     "and > 0)", label, arw__num(duration_s).s);
        return ARW_ERR_OUT_OF_RANGE;
    }
    if (set->count == 0) {
        arw__set_err(err, err_size, "%s: no requirements (the set is empty: add at least one with "
                     "arw_requirements_add)", label);
        return ARW_ERR_INVALID_ARGUMENT;
    }
    arw__numtext dh = arw__num(duration_s / ARW_HOUR_S), ds = arw__num(duration_s);
    for (size_t i = 0; i < set->count; i++) {
        const rq_node *nd = set->node[i];
        const arw_requirement *r = &nd->r;
        size_t n = r->window ? 2 : r->time_count;
        const double *ts = r->window ? r->window_s : r->times_s;
        for (size_t j = 0; j < n; j++) {
            if (!(ts[j] > duration_s))
                continue;
            if (nd->written_h) /* the JSON path and the time as written */
                arw__set_err(err, err_size, "%s: %s[%zu].%s[%zu]: %s is beyond the mission's %s h "
                             "(allowed: 0 to %s h)", label,
                             set->form == ARW__RQ_FORM_OBJECT ? "$.requirements" : "$", i,
                             r->window ? "window_h" : "at_h", j, arw__num(nd->written_h[j]).s,
                             dh.s, dh.s);
            else
                arw__set_err(err, err_size, "%s: requirements[%zu].%s[%zu]: %s is beyond the "
                             "mission's %s s (allowed: 0 to %s s)", label, i,
                             r->window ? "window_s" : "times_s", j, arw__num(ts[j]).s, ds.s, ds.s);
            return ARW_ERR_OUT_OF_RANGE;
        }
    }
    return ARW_OK;
}

/* ---- cost checks ---- */

#define ARW_MIN_RAD (ARW_COST_ARW_MIN_DEG_PER_SQRT_H * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S)
#define ARW_MAX_RAD (ARW_COST_ARW_MAX_DEG_PER_SQRT_H * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S)

int arw__cost_arw_ok(double v)
{
    return v >= ARW_MIN_RAD && v <= ARW_MAX_RAD;
}

int arw__cost_value_ok(double v)
{
    return v >= 0.0 && v <= ARW_COST_MAX;
}

int arw__cost_exponent_ok(double p)
{
    return p >= ARW_COST_EXPONENT_MIN && p <= ARW_COST_EXPONENT_MAX;
}

int arw__cost_min_ok(double v)
{
    return v == 0.0 || arw__cost_arw_ok(v);
}

int arw__cost_max_ok(double v)
{
    return arw__cost_arw_ok(v);
}

size_t arw__cost_grade_duplicate(const arw_grade *g, size_t k)
{
    for (size_t j = 0; j < k; j++)
        if (strncmp(g[j].name, g[k].name, sizeof g[k].name) == 0)
            return j;
    return k;
}

struct arw_cost_model {
    arw_axis_cost axis[3];
    int group[3];
    arw_grade *owned[3]; /* the grades of each catalog axis */
};

void arw_cost_destroy(arw_cost_model *c)
{
    if (!c)
        return;
    for (int i = 0; i < 3; i++)
        free(c->owned[i]);
    free(c);
}

arw_cost_model *arw_cost_copy(const arw_cost_model *c)
{
    arw_cost_model *out = NULL;
    arw__cost_fail fail;
    if (c && arw__cost_new(c->axis, c->group, &out, &fail) != ARW_OK)
        out = NULL;
    return out;
}

const arw_axis_cost *arw_cost_axis(const arw_cost_model *c, int axis)
{
    return c && axis >= 0 && axis < 3 ? &c->axis[axis] : NULL;
}

void arw_cost_same_for(const arw_cost_model *c, int group[3])
{
    if (!group)
        return;
    for (int i = 0; i < 3; i++)
        group[i] = c ? c->group[i] : i;
}

static arw__cost_code check_axis(const arw_axis_cost *a, size_t *index, size_t *other)
{
    *index = *other = 0;
    if (a->kind == ARW_COST_POWER) {
        if (!arw__cost_arw_ok(a->reference_arw_rad_per_sqrt_s))
            return ARW__COST_REF_ARW;
        if (!arw__cost_value_ok(a->reference_cost))
            return ARW__COST_REF_COST;
        if (!arw__cost_exponent_ok(a->exponent))
            return ARW__COST_EXPONENT;
    } else if (a->kind == ARW_COST_CATALOG) {
        if (a->grade_count == 0)
            return ARW__COST_NO_GRADES;
        if (!a->grades)
            return ARW__COST_GRADES_NULL;
        for (size_t k = 0; k < a->grade_count; k++) {
            const arw_grade *g = &a->grades[k];
            *index = k;
            if (!g->name[0] || memchr(g->name, '\0', sizeof g->name) == NULL)
                return ARW__COST_GRADE_NAME;
            *other = arw__cost_grade_duplicate(a->grades, k);
            if (*other != k)
                return ARW__COST_GRADE_DUPLICATE;
            if (!arw__cost_arw_ok(g->arw_rad_per_sqrt_s))
                return ARW__COST_GRADE_ARW;
            if (!arw__cost_value_ok(g->cost))
                return ARW__COST_GRADE_COST;
        }
        *index = 0;
    } else {
        return ARW__COST_KIND;
    }
    const double *b = a->bounds_rad_per_sqrt_s;
    if (b[0] == 0.0 && b[1] == INFINITY)
        return ARW__COST_OK; /* no bounds */
    if (!arw__cost_min_ok(b[0]))
        return ARW__COST_BOUND_MIN;
    if (!arw__cost_max_ok(b[1]))
        return ARW__COST_BOUND_MAX;
    if (b[0] > b[1])
        return ARW__COST_BOUND_ORDER;
    return ARW__COST_OK;
}

/* Grade k of an axis within that axis's bounds. */
static int grade_allowed(const arw_axis_cost *a, size_t k)
{
    double v = a->grades[k].arw_rad_per_sqrt_s;
    return v >= a->bounds_rad_per_sqrt_s[0] && v <= a->bounds_rad_per_sqrt_s[1];
}

/* A catalog axis needs a grade within its bounds; tied axes need bounds that
 * overlap; tied catalog axes need a grade ARW they all offer within their
 * bounds (exactly equal, as the allocator requires).  ARW are compared in
 * rad/sqrt(s), as the allocator compares them. */
static arw__cost_code check_whole(const arw_axis_cost ax[3], const int group[3], arw__cost_fail *f)
{
    for (int i = 0; i < 3; i++) {
        const arw_axis_cost *a = &ax[i];
        if (a->kind != ARW_COST_CATALOG)
            continue;
        int any = 0;
        size_t lo = 0, hi = 0; /* the grades of least and largest ARW */
        for (size_t k = 0; k < a->grade_count; k++) {
            any |= grade_allowed(a, k);
            if (a->grades[k].arw_rad_per_sqrt_s < a->grades[lo].arw_rad_per_sqrt_s)
                lo = k;
            if (a->grades[k].arw_rad_per_sqrt_s > a->grades[hi].arw_rad_per_sqrt_s)
                hi = k;
        }
        if (!any) {
            f->axis = i;
            f->lo = lo;
            f->hi = hi;
            return ARW__COST_GRADES_OUT;
        }
    }
    for (int i = 0; i < 3; i++)
        for (int j = i + 1; j < 3; j++) {
            if (group[i] != group[j])
                continue;
            const double *bi = ax[i].bounds_rad_per_sqrt_s, *bj = ax[j].bounds_rad_per_sqrt_s;
            if (fmax(bi[0], bj[0]) <= fmin(bi[1], bj[1]))
                continue;
            f->axis = i;
            f->axis2 = j;
            return ARW__COST_TIED_BOUNDS;
        }
    for (int g = 0; g < 3; g++) {
        int axes[3], n = 0;
        for (int i = 0; i < 3; i++)
            if (group[i] == g && ax[i].kind == ARW_COST_CATALOG)
                axes[n++] = i;
        if (n < 2)
            continue;
        const arw_axis_cost *first = &ax[axes[0]];
        int common = 0;
        for (size_t k = 0; k < first->grade_count && !common; k++) {
            if (!grade_allowed(first, k))
                continue;
            double v = first->grades[k].arw_rad_per_sqrt_s;
            common = 1;
            for (int q = 1; q < n && common; q++) {
                const arw_axis_cost *a = &ax[axes[q]];
                int found = 0;
                for (size_t l = 0; l < a->grade_count && !found; l++)
                    found = a->grades[l].arw_rad_per_sqrt_s == v && grade_allowed(a, l);
                common = found;
            }
        }
        if (!common) {
            f->n = n;
            memcpy(f->axes, axes, sizeof axes);
            return ARW__COST_TIED_GRADES;
        }
    }
    return ARW__COST_OK;
}

arw_status arw__cost_new(const arw_axis_cost axis[3], const int same_for[3], arw_cost_model **out,
                         arw__cost_fail *f)
{
    memset(f, 0, sizeof *f);
    *out = NULL;
    arw_axis_cost ax[3];
    for (int i = 0; i < 3; i++) {
        f->axis = i;
        f->code = check_axis(&axis[i], &f->index, &f->lo);
        if (f->code != ARW__COST_OK)
            return ARW_ERR_INVALID_ARGUMENT; /* the caller words it */
        ax[i] = axis[i];
        if (ax[i].kind == ARW_COST_POWER) {
            ax[i].grade_count = 0;
            ax[i].grades = NULL;
        } else {
            ax[i].reference_arw_rad_per_sqrt_s = ax[i].reference_cost = ax[i].exponent = 0.0;
        }
    }
    f->axis = 0;
    int group[3];
    for (int i = 0; i < 3; i++) {
        int v = same_for ? same_for[i] : i;
        if (v < 0 || v > 2) {
            f->code = ARW__COST_SAME_FOR;
            f->index = (size_t)i;
            return ARW_ERR_INVALID_ARGUMENT;
        }
        group[i] = i; /* the smallest axis index of its tie */
        for (int j = 0; j < i; j++)
            if ((same_for ? same_for[j] : j) == v) {
                group[i] = group[j];
                break;
            }
    }
    f->code = check_whole(ax, group, f);
    if (f->code != ARW__COST_OK)
        return ARW_ERR_INVALID_ARGUMENT;
    arw_cost_model *m = calloc(1, sizeof *m);
    if (!m) {
        f->code = ARW__COST_NO_MEMORY;
        return ARW_ERR_NO_MEMORY;
    }
    for (int i = 0; i < 3; i++) {
        m->axis[i] = ax[i];
        m->group[i] = group[i];
        if (ax[i].kind != ARW_COST_CATALOG)
            continue;
        m->owned[i] = ax[i].grade_count <= SIZE_MAX / sizeof(arw_grade)
                          ? malloc(ax[i].grade_count * sizeof(arw_grade))
                          : NULL;
        if (!m->owned[i]) {
            arw_cost_destroy(m);
            f->code = ARW__COST_NO_MEMORY;
            f->axis = i;
            return ARW_ERR_NO_MEMORY;
        }
        memcpy(m->owned[i], ax[i].grades, ax[i].grade_count * sizeof(arw_grade));
        m->axis[i].grades = m->owned[i];
    }
    *out = m;
    return ARW_OK;
}

/* The ARW range in rad/sqrt(s) and as ARW_COST_ARW_MIN/MAX_DEG_PER_SQRT_H. */
static void arw_range_text(char *out, size_t size)
{
    (void)snprintf(out, size, "%s to %s rad/sqrt(s), that is 1e-9 to 1000 deg/sqrt(h)",
                   arw__num(ARW_MIN_RAD).s, arw__num(ARW_MAX_RAD).s);
}

/* A value out of its range: NOT_FINITE for NaN and infinities. */
static arw_status range_fail(char *err, size_t err_size, const char *member, double v,
                             const char *allowed)
{
    arw__set_err(err, err_size, "%s: %s is %s (allowed: %s)", member, arw__num(v).s,
                 isfinite(v) ? "out of range" : "not finite", allowed);
    return isfinite(v) ? ARW_ERR_OUT_OF_RANGE : ARW_ERR_NOT_FINITE;
}

arw_status arw__cost_fail_text(const arw__cost_fail *f, const arw_axis_cost axis[3],
                               const int same_for[3], char *err, size_t err_size)
{
    char member[96], range[160], q[SHOW_SIZE];
    const arw_axis_cost *a = &axis[f->axis];
    arw_range_text(range, sizeof range);
    switch (f->code) {
    case ARW__COST_OK:
        return ARW_OK;
    case ARW__COST_NO_MEMORY:
        arw__set_err(err, err_size, "out of memory (copying the cost model)");
        return ARW_ERR_NO_MEMORY;
    case ARW__COST_KIND:
        arw__set_err(err, err_size, "axis[%d].kind: %d is not an arw_cost_kind (allowed: "
                     "ARW_COST_POWER or ARW_COST_CATALOG)", f->axis, (int)a->kind);
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__COST_REF_ARW:
        (void)snprintf(member, sizeof member, "axis[%d].reference_arw_rad_per_sqrt_s", f->axis);
        return range_fail(err, err_size, member, a->reference_arw_rad_per_sqrt_s, range);
    case ARW__COST_REF_COST:
        (void)snprintf(member, sizeof member, "axis[%d].reference_cost", f->axis);
        return range_fail(err, err_size, member, a->reference_cost, "0 to 1e15");
    case ARW__COST_EXPONENT:
        (void)snprintf(member, sizeof member, "axis[%d].exponent", f->axis);
        return range_fail(err, err_size, member, a->exponent, "0.01 to 10");
    case ARW__COST_NO_GRADES:
        arw__set_err(err, err_size, "axis[%d].grade_count: 0 (give at least one grade)", f->axis);
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__COST_GRADES_NULL:
        arw__set_err(err, err_size, "axis[%d].grades: NULL with grade_count %zu (give the "
                     "grades)", f->axis, a->grade_count);
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__COST_GRADE_NAME:
        if (!a->grades[f->index].name[0])
            arw__set_err(err, err_size, "axis[%d].grades[%zu].name: empty (allowed: 1 to %zu "
                         "bytes)", f->axis, f->index, sizeof a->grades[0].name - 1);
        else
            arw__set_err(err, err_size, "axis[%d].grades[%zu].name: no NUL within its %zu bytes "
                         "(allowed: 1 to %zu bytes)", f->axis, f->index,
                         sizeof a->grades[0].name, sizeof a->grades[0].name - 1);
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__COST_GRADE_DUPLICATE:
        show(q, a->grades[f->index].name, sizeof a->grades[0].name);
        arw__set_err(err, err_size, "axis[%d].grades[%zu].name: '%s' is also the name of "
                     "axis[%d].grades[%zu] (grade names must be unique)", f->axis, f->index, q,
                     f->axis, f->lo);
        return ARW_ERR_INVALID_ARGUMENT;
    case ARW__COST_GRADE_ARW:
        (void)snprintf(member, sizeof member, "axis[%d].grades[%zu].arw_rad_per_sqrt_s", f->axis,
                       f->index);
        return range_fail(err, err_size, member, a->grades[f->index].arw_rad_per_sqrt_s, range);
    case ARW__COST_GRADE_COST:
        (void)snprintf(member, sizeof member, "axis[%d].grades[%zu].cost", f->axis, f->index);
        return range_fail(err, err_size, member, a->grades[f->index].cost, "0 to 1e15");
    case ARW__COST_BOUND_MIN: {
        char allowed[224];
        (void)snprintf(allowed, sizeof allowed, "0 for no lower bound, or %s", range);
        (void)snprintf(member, sizeof member, "axis[%d].bounds_rad_per_sqrt_s[0]", f->axis);
        return range_fail(err, err_size, member, a->bounds_rad_per_sqrt_s[0], allowed);
    }
    case ARW__COST_BOUND_MAX: {
        char allowed[224];
        (void)snprintf(allowed, sizeof allowed, "%s; or INFINITY with a minimum of 0, for no "
                       "bounds", range);
        (void)snprintf(member, sizeof member, "axis[%d].bounds_rad_per_sqrt_s[1]", f->axis);
        return range_fail(err, err_size, member, a->bounds_rad_per_sqrt_s[1], allowed);
    }
    case ARW__COST_BOUND_ORDER:
        arw__set_err(err, err_size, "axis[%d].bounds_rad_per_sqrt_s: the minimum %s is above the "
                     "maximum %s rad/sqrt(s) (allowed: 0 <= min <= max)", f->axis,
                     arw__num(a->bounds_rad_per_sqrt_s[0]).s,
                     arw__num(a->bounds_rad_per_sqrt_s[1]).s);
        return ARW_ERR_OUT_OF_RANGE;
    case ARW__COST_SAME_FOR:
        arw__set_err(err, err_size, "same_for[%zu]: %d is out of range (allowed: 0 to 2; axes "
                     "with equal numbers are tied)", f->index, same_for[f->index]);
        return ARW_ERR_OUT_OF_RANGE;
    case ARW__COST_GRADES_OUT: {
        double glo = a->grades[f->lo].arw_rad_per_sqrt_s, ghi = a->grades[f->hi].arw_rad_per_sqrt_s;
        char span[80];
        if (glo == ghi)
            (void)snprintf(span, sizeof span, "%s", arw__num(glo).s);
        else
            (void)snprintf(span, sizeof span, "%s to %s", arw__num(glo).s, arw__num(ghi).s);
        arw__set_err(err, err_size, "axis[%d].bounds_rad_per_sqrt_s: the bounds [%s, %s] "
                     "rad/sqrt(s) exclude every grade of axis[%d].grades, whose ARW is %s "
                     "rad/sqrt(s) (widen the bounds to include at least one grade)", f->axis,
                     arw__num(a->bounds_rad_per_sqrt_s[0]).s,
                     arw__num(a->bounds_rad_per_sqrt_s[1]).s, f->axis, span);
        return ARW_ERR_OUT_OF_RANGE;
    }
    case ARW__COST_TIED_BOUNDS: {
        const double *bi = axis[f->axis].bounds_rad_per_sqrt_s;
        const double *bj = axis[f->axis2].bounds_rad_per_sqrt_s;
        arw__set_err(err, err_size, "same_for: the bounds of axis[%d] [%s, %s] and axis[%d] [%s, "
                     "%s] rad/sqrt(s) do not overlap (tied axes need a common ARW)", f->axis,
                     arw__num(bi[0]).s, arw__num(bi[1]).s, f->axis2, arw__num(bj[0]).s,
                     arw__num(bj[1]).s);
        return ARW_ERR_OUT_OF_RANGE;
    }
    case ARW__COST_TIED_GRADES: {
        char list[64];
        size_t len = 0;
        for (int k = 0; k < f->n; k++) {
            int w = snprintf(list + len, sizeof list - len, "%saxis[%d]",
                             k == 0 ? "" : k == f->n - 1 ? " and " : ", ", f->axes[k]);
            if (w > 0 && (size_t)w < sizeof list - len)
                len += (size_t)w;
        }
        arw__set_err(err, err_size, "same_for: the tied axes %s have no grade of the same ARW "
                     "within their bounds (tied axes need a common ARW: give %s a grade of equal "
                     "arw_rad_per_sqrt_s within the bounds)", list, f->n == 2 ? "both" : "each");
        return ARW_ERR_OUT_OF_RANGE;
    }
    }
    arw__set_err(err, err_size, "cost model refused (check %d)", (int)f->code);
    return ARW_ERR_INVALID_ARGUMENT;
}

arw_status arw_cost_create(const arw_axis_cost axis[3], const int same_for[3], arw_cost_model **out,
                           char *err, size_t err_size)
{
    arw__set_err(err, err_size, "%s", "");
    if (!out) {
        arw__set_err(err, err_size, "out: NULL (no place for the cost model)");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    *out = NULL;
    if (!axis) {
        arw__set_err(err, err_size, "axis: NULL (give the cost of each of the 3 axes)");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    arw__cost_fail f;
    arw_status st = arw__cost_new(axis, same_for, out, &f);
    if (st != ARW_OK)
        return arw__cost_fail_text(&f, axis, same_for, err, err_size);
    return ARW_OK;
}
