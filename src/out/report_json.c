/*
 * out/report_json.c - result.json of a requirement report (cJSON).
 *
 * The allocation part is arw__json_allocation_render()'s text unchanged; the
 * "inputs" and "report" members are rendered here and spliced in before its
 * closing brace, so the allocate keys are byte for byte what
 * 'arwalloc allocate --format json' writes.  Numbers go in as raw text that
 * reads back exactly; a NaN or an infinity is refused (out/json_write.h).
 */
#include "out/report_json.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "arwalloc/allocate.h"
#include "arwalloc/report.h"
#include "out/json_write.h"

static const char *const axis_keys[3] = {"x", "y", "z"};

/* ---- rendering ---- */

static arw_status add_number(cJSON *o, const char *key, double v)
{
    return arw__json_add_number(o, key, v, ARW__JSON_REFUSE);
}

static arw_status add_triple(cJSON *o, const char *key, const double v[3])
{
    return arw__json_add_triple(o, key, axis_keys, v, ARW__JSON_REFUSE);
}

static arw_status add_input(cJSON *parent, const char *key, const arw_json_input *in, cJSON *array)
{
    cJSON *o = cJSON_CreateObject();
    if (!o)
        return ARW_ERR_NO_MEMORY;
    if (array)
        cJSON_AddItemToArray(array, o);
    else
        cJSON_AddItemToObject(parent, key, o);
    char hex[ARW_SHA256_HEX_SIZE];
    arw_sha256_hex(in->text, in->len, hex);
    if (!cJSON_AddStringToObject(o, "label", in->label) || !cJSON_AddStringToObject(o, "sha256", hex))
        return ARW_ERR_NO_MEMORY;
    arw_status st = add_number(o, "bytes", (double)in->len);
    if (st != ARW_OK)
        return st;
    if (array && !(in->base_dir ? cJSON_AddStringToObject(o, "base_dir", in->base_dir)
                                : cJSON_AddNullToObject(o, "base_dir")))
        return ARW_ERR_NO_MEMORY;
    if (array) {
        /* an attitude CSV is not embedded: its path and digest are recorded */
        if (in->csv_path && in->csv_sha256) {
            cJSON *csv = cJSON_AddObjectToObject(o, "attitude_csv");
            if (!csv || !cJSON_AddStringToObject(csv, "path", in->csv_path) ||
                !cJSON_AddStringToObject(csv, "sha256", in->csv_sha256))
                return ARW_ERR_NO_MEMORY;
        } else if (!cJSON_AddNullToObject(o, "attitude_csv")) {
            return ARW_ERR_NO_MEMORY;
        }
    }
    return cJSON_AddStringToObject(o, "text", in->text) ? ARW_OK : ARW_ERR_NO_MEMORY;
}

static arw_status build_extra(cJSON *root, const arw_json_inputs *in, const arw_json_report *rep)
{
    cJSON *inputs = cJSON_AddObjectToObject(root, "inputs");
    cJSON *profiles = inputs ? cJSON_AddArrayToObject(inputs, "profiles") : NULL;
    if (!profiles)
        return ARW_ERR_NO_MEMORY;
    arw_status st = ARW_OK;
    for (size_t i = 0; st == ARW_OK && i < in->profile_count; i++)
        st = add_input(NULL, NULL, &in->profiles[i], profiles);
    if (st == ARW_OK)
        st = in->requirements ? add_input(inputs, "requirements", in->requirements, NULL)
             : cJSON_AddNullToObject(inputs, "requirements") ? ARW_OK : ARW_ERR_NO_MEMORY;
    if (st == ARW_OK)
        st = in->cost ? add_input(inputs, "cost", in->cost, NULL)
             : cJSON_AddNullToObject(inputs, "cost") ? ARW_OK : ARW_ERR_NO_MEMORY;
    if (st != ARW_OK)
        return st;
    cJSON *r = cJSON_AddObjectToObject(root, "report");
    if (!r || !cJSON_AddStringToObject(r, "reference_model", "exact"))
        return ARW_ERR_NO_MEMORY;
    st = add_number(r, "worse_factor", rep->worse_factor);
    cJSON *rows = st == ARW_OK ? cJSON_AddArrayToObject(r, "requirements") : NULL;
    if (st == ARW_OK && !rows)
        st = ARW_ERR_NO_MEMORY;
    for (size_t k = 0; st == ARW_OK && k < rep->row_count; k++) {
        const arw_json_report_row *w = &rep->rows[k];
        cJSON *o = arw__json_add_object(rows);
        if (!o)
            return ARW_ERR_NO_MEMORY;
        if (!cJSON_AddStringToObject(o, "profile", w->profile) || !cJSON_AddStringToObject(o, "id", w->id) ||
            !cJSON_AddStringToObject(o, "unit", w->unit))
            return ARW_ERR_NO_MEMORY;
        st = add_number(o, "predicted", w->predicted);
        if (st == ARW_OK) st = add_number(o, "exact", w->exact);
        if (st == ARW_OK) st = add_number(o, "relative_difference", w->relative_difference);
        if (st == ARW_OK) st = add_number(o, "worst_time_h", w->worst_time_h);
        if (st == ARW_OK) st = add_triple(o, "share", w->share);
        if (st == ARW_OK) st = add_triple(o, "worse_predicted", w->worse_predicted);
        if (st == ARW_OK) st = add_triple(o, "worse_time_h", w->worse_time_h);
        if (st == ARW_OK) st = add_triple(o, "worse_margin_percent", w->worse_margin_percent);
        if (st == ARW_OK) st = add_triple(o, "worse_linear_margin_percent", w->worse_linear_margin_percent);
    }
    return st;
}

arw_status arw__json_result_render(const arw_json_allocation *al, const arw_json_inputs *in,
                                   const arw_json_report *rep, char **text)
{
    if (!text)
        return ARW_ERR_INVALID_ARGUMENT;
    *text = NULL;
    if (!al || !in || !rep || (!rep->rows && rep->row_count))
        return ARW_ERR_INVALID_ARGUMENT;
    char *head = NULL, *tail = NULL;
    arw_status st = arw__json_allocation_render(al, &head);
    if (st != ARW_OK)
        return st;
    cJSON *root = cJSON_CreateObject();
    st = arw__json_finish(root, root ? build_extra(root, in, rep) : ARW_ERR_NO_MEMORY, 1, &tail);
    if (st == ARW_OK) {
        /* head = "{\n...\n}", tail = "{\n\t\"inputs\"...}": splice them */
        char *close = strrchr(head, '}');
        size_t hn = close ? (size_t)(close - head) : 0;
        while (hn > 0 && (head[hn - 1] == '\n' || head[hn - 1] == '\r'))
            hn--;
        const char *t = tail + 1; /* after "{" */
        size_t tn = strlen(t);
        char *out = close ? cJSON_malloc(hn + 2 + tn + 1) : NULL;
        if (!out) {
            st = close ? ARW_ERR_NO_MEMORY : ARW_ERR_NUMERICAL;
        } else {
            memcpy(out, head, hn);
            out[hn] = ',';
            memcpy(out + hn + 1, t, tn + 1);
            *text = out;
        }
    }
    arw__json_free(head);
    arw__json_free(tail);
    return st;
}

/* ---- parsing ---- */

typedef struct store {
    void **p;
    size_t n, cap;
} store;

static void *keep(store *s, void *p)
{
    if (!p)
        return NULL;
    if (s->n == s->cap) {
        size_t cap = s->cap ? 2 * s->cap : 32;
        void **g = realloc(s->p, cap * sizeof *g);
        if (!g) {
            free(p);
            return NULL;
        }
        s->p = g;
        s->cap = cap;
    }
    s->p[s->n++] = p;
    return p;
}

static void store_free(store *s)
{
    if (!s)
        return;
    for (size_t i = 0; i < s->n; i++)
        free(s->p[i]);
    free(s->p);
    free(s);
}

typedef struct pctx {
    const char *label;
    char *err;
    size_t err_size;
    store *st;
    arw_status status;
} pctx;

static arw_status bad(pctx *c, const char *path, const char *fmt, ...)
{
    char msg[300];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (c->status == ARW_OK) {
        snprintf(c->err, c->err_size, "%s: %s: %s", c->label, path, msg);
        c->status = ARW_ERR_INVALID_ARGUMENT;
    }
    return c->status;
}

static arw_status oom(pctx *c)
{
    if (c->status == ARW_OK) {
        snprintf(c->err, c->err_size, "%s: out of memory", c->label);
        c->status = ARW_ERR_NO_MEMORY;
    }
    return c->status;
}

/* n zeroed elements (at least one) kept in c's store; NULL, with the
 * message, when out of memory. */
static void *kept_array(pctx *c, size_t n, size_t size)
{
    void *p = keep(c->st, calloc(n ? n : 1, size));
    if (!p)
        oom(c);
    return p;
}

/* path = "ARRAY[i]" for element o, which must be an object (else the
 * message, and 0). */
static int object_element(pctx *c, const cJSON *o, const char *array, size_t i, char path[96])
{
    snprintf(path, 96, "%s[%zu]", array, i);
    if (cJSON_IsObject(o))
        return 1;
    bad(c, path, "not an object");
    return 0;
}

static const cJSON *member(pctx *c, const cJSON *o, const char *path, const char *key,
                           int (*is)(const cJSON *), const char *type)
{
    const cJSON *m = cJSON_GetObjectItemCaseSensitive(o, key);
    if (!m) {
        bad(c, path, "missing member \"%s\" (allowed: the result.json that 'arwalloc allocate "
                     "--output-dir' writes)", key);
        return NULL;
    }
    if (!is(m)) {
        bad(c, path, "\"%s\" is not %s", key, type);
        return NULL;
    }
    return m;
}

static const char *string_of(pctx *c, const cJSON *o, const char *path, const char *key)
{
    const cJSON *m = member(c, o, path, key, cJSON_IsString, "a string");
    if (!m)
        return NULL;
    char *s = keep(c->st, malloc(strlen(m->valuestring) + 1));
    if (!s) {
        oom(c);
        return NULL;
    }
    strcpy(s, m->valuestring);
    return s;
}

static double number_of(pctx *c, const cJSON *o, const char *path, const char *key)
{
    const cJSON *m = member(c, o, path, key, cJSON_IsNumber, "a number");
    return m ? m->valuedouble : (double)NAN;
}

static int bool_of(pctx *c, const cJSON *o, const char *path, const char *key)
{
    const cJSON *m = member(c, o, path, key, cJSON_IsBool, "true or false");
    return m ? cJSON_IsTrue(m) : 0;
}

static void parse_input(pctx *c, const cJSON *o, const char *path, int profile, arw_json_input *in)
{
    if (!cJSON_IsObject(o)) {
        bad(c, path, "not an object (allowed: {\"label\", \"sha256\", \"bytes\", \"text\"})");
        return;
    }
    in->label = string_of(c, o, path, "label");
    const char *sha = string_of(c, o, path, "sha256");
    in->text = string_of(c, o, path, "text");
    if (profile) {
        const cJSON *b = cJSON_GetObjectItemCaseSensitive(o, "base_dir");
        in->base_dir = cJSON_IsString(b) ? string_of(c, o, path, "base_dir") : NULL;
        const cJSON *csv = cJSON_GetObjectItemCaseSensitive(o, "attitude_csv");
        if (csv && !cJSON_IsNull(csv)) {
            char sub[96];
            snprintf(sub, sizeof sub, "%s.attitude_csv", path);
            if (!cJSON_IsObject(csv)) {
                bad(c, sub, "not an object (allowed: null or {\"path\", \"sha256\"})");
            } else {
                in->csv_path = string_of(c, csv, sub, "path");
                in->csv_sha256 = string_of(c, csv, sub, "sha256");
            }
        }
    }
    if (c->status != ARW_OK)
        return;
    in->len = strlen(in->text);
    char hex[ARW_SHA256_HEX_SIZE];
    arw_sha256_hex(in->text, in->len, hex);
    if (strcmp(hex, sha) != 0) {
        char q[20];
        snprintf(q, sizeof q, "%.16s", sha);
        bad(c, path, "sha256 '%s%s' does not match the embedded text (sha256 %.16s...): the file "
                     "was changed after it was written", q, strlen(sha) > 16 ? "..." : "", hex);
    }
}

/* "requirements" and "sensitivity": al->rows. */
static void parse_rows(pctx *c, const cJSON *root, arw_json_allocation *al)
{
    const cJSON *reqs = member(c, root, "$", "requirements", cJSON_IsArray, "an array");
    const cJSON *sens = member(c, root, "$", "sensitivity", cJSON_IsArray, "an array");
    if (c->status != ARW_OK)
        return;
    size_t n = (size_t)cJSON_GetArraySize(reqs);
    arw_json_alloc_row *rows = kept_array(c, n, sizeof *rows);
    if (!rows)
        return;
    al->rows = rows;
    al->row_count = n;
    size_t i = 0;
    const cJSON *o;
    cJSON_ArrayForEach(o, reqs) {
        char path[96];
        if (!object_element(c, o, "$.requirements", i, path))
            return;
        arw_json_alloc_row *r = &rows[i++];
        r->profile = string_of(c, o, path, "profile");
        r->id = string_of(c, o, path, "id");
        r->quantity = string_of(c, o, path, "quantity");
        r->statistic = string_of(c, o, path, "statistic");
        r->limit = number_of(c, o, path, "limit");
        r->unit = string_of(c, o, path, "unit");
        r->predicted = number_of(c, o, path, "predicted");
        r->margin_percent = number_of(c, o, path, "margin_percent");
        r->binding = bool_of(c, o, path, "binding") != 0;
        r->worst_time_h = number_of(c, o, path, "worst_time_h");
        /* an infeasible result's; whether it belongs is the rebuild's check */
        r->best = cJSON_GetObjectItemCaseSensitive(o, "best_achievable")
                      ? number_of(c, o, path, "best_achievable") : (double)NAN;
        if (c->status != ARW_OK)
            return;
    }
    i = 0;
    cJSON_ArrayForEach(o, sens) {
        char path[96];
        if (!object_element(c, o, "$.sensitivity", i++, path))
            return;
        const char *p = string_of(c, o, path, "profile"), *id = string_of(c, o, path, "id");
        double v = number_of(c, o, path, "cost_per_percent_tighter_limit");
        if (c->status != ARW_OK)
            return;
        /* the binding row it names (whether there is one is the rebuild's check) */
        size_t k = 0;
        while (k < n && !(rows[k].binding && strcmp(rows[k].profile, p) == 0 && strcmp(rows[k].id, id) == 0))
            k++;
        if (k < n)
            rows[k].cost_per_percent = v;
    }
}

/* "specification" (a feasible result), one entry per row, in order. */
static void parse_specification(pctx *c, const cJSON *root, arw_json_allocation *al)
{
    al->design_margin_percent = -1.0;
    const cJSON *sp = cJSON_GetObjectItemCaseSensitive(root, "specification");
    if (!sp)
        return;
    if (!cJSON_IsObject(sp)) {
        bad(c, "$.specification", "not an object");
        return;
    }
    const size_t n = al->row_count;
    al->design_margin_percent = number_of(c, sp, "$.specification", "design_margin_percent");
    const cJSON *sa = member(c, sp, "$.specification", "arw_deg_per_sqrt_h", cJSON_IsObject, "an object");
    for (int ax = 0; sa && ax < 3; ax++)
        al->stated_arw_deg_per_sqrt_h[ax] = number_of(c, sa, "$.specification.arw_deg_per_sqrt_h", axis_keys[ax]);
    const cJSON *srq = member(c, sp, "$.specification", "requirements", cJSON_IsArray, "an array");
    if (c->status != ARW_OK)
        return;
    if ((size_t)cJSON_GetArraySize(srq) != n) {
        bad(c, "$.specification.requirements", "%d entries for %zu requirements",
            cJSON_GetArraySize(srq), n);
        return;
    }
    double *sp_pred = kept_array(c, n, sizeof *sp_pred);
    double *sp_margin = kept_array(c, n, sizeof *sp_margin);
    if (!sp_pred || !sp_margin)
        return;
    size_t i = 0;
    const cJSON *o;
    cJSON_ArrayForEach(o, srq) {
        char path[96];
        if (!object_element(c, o, "$.specification.requirements", i, path))
            return;
        /* entry i is row i's: whether it names it is the rebuild's check */
        string_of(c, o, path, "profile");
        string_of(c, o, path, "id");
        sp_pred[i] = number_of(c, o, path, "predicted");
        sp_margin[i] = number_of(c, o, path, "margin_percent");
        if (c->status != ARW_OK)
            return;
        i++;
    }
    al->stated_predicted = sp_pred;
    al->stated_margin_percent = sp_margin;
}

/* "grades" and "alternatives" (catalog costs). */
static void parse_grades(pctx *c, const cJSON *root, arw_json_allocation *al)
{
    const cJSON *g = cJSON_GetObjectItemCaseSensitive(root, "grades");
    if (!g)
        return;
    if (!cJSON_IsObject(g)) {
        bad(c, "$", "\"grades\" is not an object");
        return;
    }
    for (int a = 0; a < 3; a++)
        al->grade[a] = string_of(c, g, "$.grades", axis_keys[a]);
    const cJSON *alts = member(c, root, "$", "alternatives", cJSON_IsArray, "an array");
    if (c->status != ARW_OK)
        return;
    size_t na = (size_t)cJSON_GetArraySize(alts);
    if (na > ARW_ALLOC_MAX_ALTERNATIVES) {
        bad(c, "$.alternatives", "%zu alternatives (allowed: at most %d)", na,
            ARW_ALLOC_MAX_ALTERNATIVES);
        return;
    }
    const char *(*ag)[3] = kept_array(c, na, sizeof *ag);
    double *ac = kept_array(c, na, sizeof *ac);
    if (!ag || !ac)
        return;
    size_t i = 0;
    const cJSON *o;
    cJSON_ArrayForEach(o, alts) {
        char path[64];
        snprintf(path, sizeof path, "$.alternatives[%zu]", i);
        const cJSON *og = member(c, o, path, "grades", cJSON_IsObject, "an object");
        for (int a = 0; og && a < 3; a++)
            ag[i][a] = string_of(c, og, path, axis_keys[a]);
        ac[i] = number_of(c, o, path, "cost");
        if (c->status != ARW_OK)
            return;
        i++;
    }
    al->alternative_count = na;
    al->alternative_grade = ag;
    al->alternative_cost = ac;
}

static void parse_allocation(pctx *c, const cJSON *root, arw_json_allocation *al)
{
    al->feasible = bool_of(c, root, "$", "feasible") != 0;
    al->model = string_of(c, root, "$", "model");
    const cJSON *arw = member(c, root, "$", "arw_deg_per_sqrt_h", cJSON_IsObject, "an object");
    for (int i = 0; arw && i < 3; i++) {
        al->arw_deg_per_sqrt_h[i] = number_of(c, arw, "$.arw_deg_per_sqrt_h", axis_keys[i]);
        if (c->status == ARW_OK && !(al->arw_deg_per_sqrt_h[i] > 0.0))
            bad(c, "$.arw_deg_per_sqrt_h", "%s: %.10g is out of range (allowed: > 0 deg/sqrt(h))",
                axis_keys[i], al->arw_deg_per_sqrt_h[i]);
    }
    al->cost = number_of(c, root, "$", "cost");
    const cJSON *op = member(c, root, "$", "optimality", cJSON_IsObject, "an object");
    if (op) {
        al->certified = bool_of(c, op, "$.optimality", "certified") != 0;
        al->guarantee = string_of(c, op, "$.optimality", "guarantee");
        al->method = string_of(c, op, "$.optimality", "method");
        const char *opt_keys[3] = {"kkt_residual", "duality_gap", "max_violation"};
        double *opt_v[3] = {&al->kkt_residual, &al->duality_gap, &al->max_violation};
        for (int i = 0; i < 3; i++) {
            const cJSON *m = cJSON_GetObjectItemCaseSensitive(op, opt_keys[i]);
            *opt_v[i] = cJSON_IsNull(m) ? (double)NAN : number_of(c, op, "$.optimality", opt_keys[i]);
        }
        if (c->status == ARW_OK && !al->certified)
            bad(c, "$.optimality.certified", "false: an uncertified allocation is not a result");
    }
    parse_rows(c, root, al);
    if (c->status == ARW_OK)
        parse_specification(c, root, al);
    if (c->status == ARW_OK)
        parse_grades(c, root, al);
}

/* "inputs": the embedded profiles, requirements and cost. */
static void parse_inputs(pctx *c, const cJSON *root, arw_json_inputs *inputs)
{
    const cJSON *in = member(c, root, "$", "inputs", cJSON_IsObject, "an object");
    const cJSON *pr = in ? member(c, in, "$.inputs", "profiles", cJSON_IsArray, "an array") : NULL;
    if (c->status != ARW_OK)
        return;
    size_t np = (size_t)cJSON_GetArraySize(pr);
    if (np == 0) {
        bad(c, "$.inputs.profiles", "empty (allowed: one or more profiles)");
        return;
    }
    arw_json_input *profiles = kept_array(c, np, sizeof *profiles);
    if (!profiles)
        return;
    inputs->profiles = profiles;
    inputs->profile_count = np;
    inputs->from_result = 1;
    size_t i = 0;
    const cJSON *o;
    cJSON_ArrayForEach(o, pr) {
        char path[64];
        snprintf(path, sizeof path, "$.inputs.profiles[%zu]", i);
        parse_input(c, o, path, 1, &profiles[i++]);
        if (c->status != ARW_OK)
            return;
    }
    static const char *const opt_keys[2] = {"requirements", "cost"};
    for (int k = 0; k < 2; k++) {
        const cJSON *m = cJSON_GetObjectItemCaseSensitive(in, opt_keys[k]);
        char path[64];
        snprintf(path, sizeof path, "$.inputs.%s", opt_keys[k]);
        if (!m) {
            bad(c, "$.inputs", "missing member \"%s\" (allowed: an input object or null)", opt_keys[k]);
            return;
        }
        if (cJSON_IsNull(m))
            continue;
        arw_json_input *x = kept_array(c, 1, sizeof *x);
        if (!x)
            return;
        parse_input(c, m, path, 0, x);
        if (k == 0)
            inputs->requirements = x;
        else
            inputs->cost = x;
        if (c->status != ARW_OK)
            return;
    }
}

arw_status arw__json_result_parse(const char *text, size_t len, const char *label,
                                  arw_json_result **out, char *err, size_t err_size)
{
    if (!out)
        return ARW_ERR_INVALID_ARGUMENT;
    *out = NULL;
    if (!text || !label || !err || err_size == 0)
        return ARW_ERR_INVALID_ARGUMENT;
    err[0] = '\0';
    pctx c = {label, err, err_size, calloc(1, sizeof(store)), ARW_OK};
    arw_json_result *r = calloc(1, sizeof *r);
    cJSON *root = NULL;
    if (!c.st || !r) {
        free(r);
        store_free(c.st);
        snprintf(err, err_size, "%s: out of memory", label);
        return ARW_ERR_NO_MEMORY;
    }
    const char *end = NULL;
    /* len + 1: the NUL after the text, which require_null_terminated looks for */
    root = memchr(text, '\0', len) ? NULL : cJSON_ParseWithLengthOpts(text, len + 1, &end, 1);
    if (!root) {
        size_t pos = end && end >= text ? (size_t)(end - text) : 0, line = 1, col = 1;
        for (size_t i = 0; i < pos && i < len; i++) {
            if (text[i] == '\n') {
                line++;
                col = 1;
            } else {
                col++;
            }
        }
        snprintf(err, err_size, "%s:%zu:%zu: malformed JSON (allowed: the result.json that "
                                "'arwalloc allocate --output-dir' writes)", label, line, col);
        c.status = ARW_ERR_INVALID_ARGUMENT;
        goto done;
    }
    if (!cJSON_IsObject(root)) {
        bad(&c, "$", "not an object (allowed: the result.json that 'arwalloc allocate --output-dir' writes)");
        goto done;
    }
    const char *v = string_of(&c, root, "$", "arwalloc_version");
    if (v)
        snprintf(r->version, sizeof r->version, "%s", v);
    parse_allocation(&c, root, &r->alloc);
    if (c.status == ARW_OK)
        parse_inputs(&c, root, &r->inputs);
done:
    cJSON_Delete(root);
    if (c.status != ARW_OK) {
        store_free(c.st);
        free(r);
        return c.status;
    }
    r->storage_ = c.st;
    *out = r;
    return ARW_OK;
}

void arw__json_result_free(arw_json_result *r)
{
    if (!r)
        return;
    store_free(r->storage_);
    free(r);
}
