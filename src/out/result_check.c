/*
 * out/result_check.c - a result.json against the one its embedded inputs
 * give (result_check.h).
 */
#include "out/result_check.h"

#include <stdio.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "core/core_internal.h"

#define PATH_MAX_BYTES 256
#define SPEC "$.specification"

typedef struct cctx {
    const char *label, *spec_note;
    char *err;
    size_t err_size;
} cctx;

/* A value for a message: a number that reads back, a string quoted (at
 * most 40 bytes), true, false, null, "an object", "an array of N". */
static const char *value_text(char buf[200], const cJSON *v)
{
    if (!v)
        snprintf(buf, 200, "nothing");
    else if (cJSON_IsNumber(v))
        snprintf(buf, 200, "%s", arw__num(v->valuedouble).s);
    else if (cJSON_IsString(v)) {
        char q[4 * 40 + 4];
        arw__quote(q, sizeof q, v->valuestring, strlen(v->valuestring), 40, 1);
        snprintf(buf, 200, "'%s'", q);
    } else if (cJSON_IsTrue(v))
        snprintf(buf, 200, "true");
    else if (cJSON_IsFalse(v))
        snprintf(buf, 200, "false");
    else if (cJSON_IsNull(v))
        snprintf(buf, 200, "null");
    else if (cJSON_IsObject(v))
        snprintf(buf, 200, "an object");
    else
        snprintf(buf, 200, "an array of %d", cJSON_GetArraySize(v));
    return buf;
}

/* path under the specification, other than its design margin: the note */
static const char *note_for(const cctx *c, const char *path)
{
    if (!c->spec_note || strncmp(path, SPEC, strlen(SPEC)) != 0 ||
        strcmp(path, SPEC ".design_margin_percent") == 0)
        return "";
    return c->spec_note;
}

static arw_status differ(const cctx *c, const char *path, const cJSON *given, const cJSON *made)
{
    char g[200], m[200];
    const char *note = note_for(c, path);
    if (!given)
        arw__set_err(c->err, c->err_size, "%s: %s: missing, but the embedded inputs give%s%s %s: "
                     "the file was changed after it was written", c->label, path,
                     note[0] ? " " : "", note, value_text(m, made));
    else if (!made)
        arw__set_err(c->err, c->err_size, "%s: %s: %s is not in what the embedded inputs give: "
                     "the file was changed after it was written", c->label, path,
                     value_text(g, given));
    else
        arw__set_err(c->err, c->err_size, "%s: %s: %s is not what the embedded inputs give%s%s "
                     "(%s): the file was changed after it was written", c->label, path,
                     value_text(g, given), note[0] ? " " : "", note, value_text(m, made));
    return ARW_ERR_INVALID_ARGUMENT;
}

static int same_kind(const cJSON *a, const cJSON *b)
{
    return (a->type & 0xFF) == (b->type & 0xFF);
}

/* path.key or path[index] into out (cut, with "...", if too long). */
static void cut(char out[PATH_MAX_BYTES], int n)
{
    if (n >= PATH_MAX_BYTES)
        memcpy(out + PATH_MAX_BYTES - 4, "...", 4);
}

static void join_key(char out[PATH_MAX_BYTES], const char *path, const char *key)
{
    cut(out, snprintf(out, PATH_MAX_BYTES, "%s.%s", path, key));
}

static void join_index(char out[PATH_MAX_BYTES], const char *path, int index)
{
    cut(out, snprintf(out, PATH_MAX_BYTES, "%s[%d]", path, index));
}

static arw_status compare(const cctx *c, const char *path, const cJSON *given, const cJSON *made,
                          int top)
{
    if (!same_kind(given, made))
        return differ(c, path, given, made);
    char sub[PATH_MAX_BYTES];
    if (cJSON_IsObject(made)) {
        const cJSON *m;
        cJSON_ArrayForEach(m, made) {
            if (top && strcmp(m->string, "arwalloc_version") == 0)
                continue;
            join_key(sub, path, m->string);
            const cJSON *g = cJSON_GetObjectItemCaseSensitive(given, m->string);
            arw_status st = g ? compare(c, sub, g, m, 0) : differ(c, sub, NULL, m);
            if (st != ARW_OK)
                return st;
        }
        const cJSON *g;
        cJSON_ArrayForEach(g, given) {
            join_key(sub, path, g->string);
            if (!cJSON_GetObjectItemCaseSensitive(made, g->string))
                return differ(c, sub, g, NULL);
            for (const cJSON *e = given->child; e != g; e = e->next)
                if (strcmp(e->string, g->string) == 0) {
                    arw__set_err(c->err, c->err_size, "%s: %s: given twice: the file was changed "
                                 "after it was written", c->label, sub);
                    return ARW_ERR_INVALID_ARGUMENT;
                }
        }
        return ARW_OK;
    }
    if (cJSON_IsArray(made)) {
        if (cJSON_GetArraySize(given) != cJSON_GetArraySize(made))
            return differ(c, path, given, made);
        const cJSON *g = given->child, *m = made->child;
        for (int i = 0; m && g; i++, m = m->next, g = g->next) {
            join_index(sub, path, i);
            arw_status st = compare(c, sub, g, m, 0);
            if (st != ARW_OK)
                return st;
        }
        return ARW_OK;
    }
    if (cJSON_IsNumber(made))
        return given->valuedouble == made->valuedouble ? ARW_OK : differ(c, path, given, made);
    if (cJSON_IsString(made))
        return strcmp(given->valuestring, made->valuestring) == 0 ? ARW_OK
                                                                  : differ(c, path, given, made);
    return ARW_OK; /* true, false, null: the kind is the value */
}

arw_status arw__result_compare(const char *given, size_t given_len, const char *made,
                               const char *label, const char *spec_note, char *err,
                               size_t err_size)
{
    cJSON *g = cJSON_ParseWithLength(given, given_len);
    cJSON *m = g ? cJSON_Parse(made) : NULL;
    arw_status st;
    if (!g || !m) {
        /* both parsed before (the given one by the reader): only memory fails here */
        arw__set_err(err, err_size, "%s: out of memory", label);
        st = ARW_ERR_NO_MEMORY;
    } else {
        cctx c = {label, spec_note, err, err_size};
        st = compare(&c, "$", g, m, 1);
    }
    cJSON_Delete(g);
    cJSON_Delete(m);
    return st;
}
