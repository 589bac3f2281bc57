/*
 * reqs/requirements.c - requirement sets: their storage, the builders of
 * arwalloc/requirements.h, and the one validation that every set passes,
 * built in code or read from JSON (reqs_internal.h; the reader is
 * io/requirements_json.c).  Cost models are in reqs/cost.c.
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

struct arw_requirements {
    double duration_s; /* 0: no check at add */
    int form;          /* ARW__RQ_FORM_*, for the parsed requirements */
    size_t count, cap;
    rq_node **node;
};

arw_requirements *arw__requirements_new(double duration_s, int form)
{
    if (!arw__rq_duration_ok(duration_s))
        return NULL;
    arw_requirements *set = calloc(1, sizeof *set);
    if (set) {
        set->duration_s = duration_s;
        set->form = form;
    }
    return set;
}

void arw_requirements_destroy(arw_requirements *set)
{
    if (!set)
        return;
    for (size_t i = 0; i < set->count; i++)
        free(set->node[i]);
    free(set->node);
    free(set);
}

arw_requirements *arw_requirements_copy(const arw_requirements *set)
{
    if (!set)
        return NULL;
    arw_requirements *c = arw__requirements_new(set->duration_s, set->form);
    for (size_t i = 0; c && i < set->count; i++) {
        arw__rq_fail fail;
        if (arw__requirements_add(c, &set->node[i]->r, set->node[i]->written_h, &fail) != ARW_OK) {
            arw_requirements_destroy(c);
            c = NULL;
        }
    }
    return c;
}

size_t arw_requirements_count(const arw_requirements *set)
{
    return set ? set->count : 0;
}

const arw_requirement *arw_requirements_get(const arw_requirements *set, size_t i)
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

static arw__rq_code check_times(const arw_requirements *set, const arw_requirement *r,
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
static arw__rq_code check_requirement(const arw_requirements *set, const arw_requirement *r,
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

arw_status arw__requirements_add(arw_requirements *set, const arw_requirement *r,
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
void arw__rq_show(char out[ARW__SHOW_SIZE], const char *s, size_t size)
{
    const char *nul = memchr(s, '\0', size);
    arw__quote(out, ARW__SHOW_SIZE, s, nul ? (size_t)(nul - s) : size, ARW__SHOW_MAX, 0);
}

arw_status arw__rq_fail_text(const arw__rq_fail *fail, const arw_requirement *r,
                             const arw_requirements *set, char *err, size_t err_size)
{
    char q[ARW__SHOW_SIZE];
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
        arw__rq_show(q, r->id, sizeof r->id);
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
        arw__rq_show(q, s->name, sizeof s->name);
        arw__set_err(err, err_size, "statistic.name: '%s' is not the name of %s %s (allowed: "
                     "'%s', or \"\" for it)", q, stat_kind_name(s->kind), arw__num(s->value).s,
                     canon.name);
        return ARW_ERR_INVALID_ARGUMENT;
    }
    case ARW__RQ_UNIT:
        arw__rq_show(q, r->limit_unit, sizeof r->limit_unit);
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

arw_status arw_requirements_create(double duration_s, arw_requirements **out, char *err,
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

arw_status arw_requirements_add(arw_requirements *set, const arw_requirement *r, char *err,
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

arw_status arw_requirements_check_duration(const arw_requirements *set, double duration_s,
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
