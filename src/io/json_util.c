/*
 * io/json_util.c - the JSON checks that every input of the library shares
 * (mission profiles, requirements, cost models): the strict RFC 8259 syntax
 * pass with line:column, JSON paths in messages, duplicate keys and
 * overflowing numbers, the three together (arw__j_load), unknown keys with
 * the nearest known one, typed member access.  No state outside the structs
 * passed in.
 */
#define _POSIX_C_SOURCE 200809L

#include "io/json_util.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the parse context: label, JSON path, message ---- */


/* "LABEL: PATH: message", or "LABEL: message" before any path is set. */
arw_status arw__j_fail(arw__jctx *c, arw_status st, const char *fmt, ...) ARW__PRINTF(3, 4);
arw_status arw__j_fail(arw__jctx *c, arw_status st, const char *fmt, ...)
{
    if (!c->err || c->err_size == 0)
        return st;
    int n = c->path_len > 0 ? snprintf(c->err, c->err_size, "%s: %s: ", c->label, c->path)
                            : snprintf(c->err, c->err_size, "%s: ", c->label);
    if (n >= 0 && (size_t)n < c->err_size) {
        va_list ap;
        va_start(ap, fmt);
        (void)vsnprintf(c->err + n, c->err_size - (size_t)n, fmt, ap);
        va_end(ap);
    }
    return st;
}

void arw__j_ctx_init(arw__jctx *c, const char *label, const char *dflt, char *err, size_t err_size)
{
    memset(c, 0, sizeof *c);
    c->label = label && label[0] ? label : dflt;
    c->err = err;
    c->err_size = err_size;
    if (err && err_size)
        err[0] = '\0';
}

void arw__j_path_set_root(arw__jctx *c)
{
    c->path[0] = '$';
    c->path[1] = '\0';
    c->path_len = 1;
}

static void path_append(arw__jctx *c, const char *text)
{
    /* keep what fits, marked as cut (one bounded copy: strnlen never reads
     * past the room, whatever the text) */
    size_t room = sizeof c->path - 1 - c->path_len;
    size_t n = strnlen(text, room + 1);
    int cut = n > room;
    if (cut)
        n = room;
    memcpy(c->path + c->path_len, text, n);
    c->path_len += n;
    if (cut && c->path_len >= 3)
        memcpy(c->path + c->path_len - 3, "...", 3);
    c->path[c->path_len] = '\0';
}

static int is_identifier(const char *key)
{
    if (!((key[0] >= 'a' && key[0] <= 'z') || (key[0] >= 'A' && key[0] <= 'Z') || key[0] == '_'))
        return 0;
    for (const char *p = key; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
              *p == '_'))
            return 0;
    return 1;
}

/* Appends .key (or ['key'] when key is not an identifier); returns the old
 * length for path_pop. */
size_t arw__j_path_key(arw__jctx *c, const char *key)
{
    size_t mark = c->path_len;
    if (is_identifier(key) && strlen(key) <= QUOTE_MAX) {
        path_append(c, ".");
        path_append(c, key);
    } else {
        char q[QUOTE_SIZE + 8];
        char shown[QUOTE_SIZE];
        arw__quote(shown, sizeof shown, key, strlen(key), QUOTE_MAX, 1);
        snprintf(q, sizeof q, "['%s']", shown);
        path_append(c, q);
    }
    return mark;
}

size_t arw__j_path_index(arw__jctx *c, size_t i)
{
    size_t mark = c->path_len;
    char q[32];
    snprintf(q, sizeof q, "[%zu]", i);
    path_append(c, q);
    return mark;
}

void arw__j_path_pop(arw__jctx *c, size_t mark)
{
    c->path_len = mark;
    c->path[mark] = '\0';
}

const char *arw__j_type_name(const cJSON *j)
{
    if (cJSON_IsNumber(j))
        return "a number";
    if (cJSON_IsString(j))
        return "a string";
    if (cJSON_IsArray(j))
        return "an array";
    if (cJSON_IsObject(j))
        return "an object";
    if (cJSON_IsBool(j))
        return "a boolean";
    if (cJSON_IsNull(j))
        return "null";
    return "an invalid value";
}

size_t arw__j_child_count(const cJSON *j)
{
    size_t n = 0;
    for (const cJSON *e = j ? j->child : NULL; e; e = e->next)
        n++;
    return n;
}

/* ---- pass 1: syntax ---- */


static int syntax_fail(arw__jsyntax *sx, size_t pos, const char *fmt, ...) ARW__PRINTF(3, 4);
static int syntax_fail(arw__jsyntax *sx, size_t pos, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    (void)vsnprintf(sx->msg, sizeof sx->msg, fmt, ap);
    va_end(ap);
    sx->err_pos = pos;
    return 0;
}

/* What is at pos, for "got ...". */
static const char *got_text(const arw__jsyntax *sx, size_t pos, char buf[24])
{
    if (pos >= sx->len)
        return "end of input";
    unsigned char ch = sx->s[pos];
    if (ch == '\'')
        snprintf(buf, 24, "a single quote");
    else if (ch > 0x20 && ch < 0x7F)
        snprintf(buf, 24, "'%c'", ch);
    else if (pos + 2 < sx->len && ch == 0xE2 && sx->s[pos + 1] == 0x80 &&
             (sx->s[pos + 2] == 0x9C || sx->s[pos + 2] == 0x9D))
        snprintf(buf, 24, "a curly quote");
    else
        snprintf(buf, 24, "byte 0x%02X", ch);
    return buf;
}

/* A hint for common mistakes where a value or key was expected ("" if none). */
static const char *hint_text(const arw__jsyntax *sx, size_t pos)
{
    if (pos >= sx->len)
        return "";
    unsigned char ch = sx->s[pos];
    if (ch == '/' || ch == '#')
        return " (comments are not allowed in JSON)";
    if (ch == '\'' || ch == 0xE2)
        return " (strings need straight double quotes)";
    if ((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z'))
        return " (strings need double quotes; the literals are true, false and null)";
    return "";
}

/* The same where a ',' or the end of an object or array was expected. */
static const char *hint_after_text(const arw__jsyntax *sx, size_t pos)
{
    if (pos >= sx->len)
        return "";
    unsigned char ch = sx->s[pos];
    if (ch == '/' || ch == '#')
        return " (comments are not allowed in JSON)";
    if (ch == '"' || ch == '{' || ch == '[' || ch == '-' || (ch >= '0' && ch <= '9'))
        return " (a comma missing?)";
    return "";
}

static void skip_ws(arw__jsyntax *sx)
{
    while (sx->pos < sx->len) {
        unsigned char ch = sx->s[sx->pos];
        if (ch != ' ' && ch != '\t' && ch != '\n' && ch != '\r')
            break;
        sx->pos++;
    }
}

static int hex_value(unsigned char ch)
{
    if (ch >= '0' && ch <= '9')
        return ch - '0';
    if (ch >= 'a' && ch <= 'f')
        return ch - 'a' + 10;
    if (ch >= 'A' && ch <= 'F')
        return ch - 'A' + 10;
    return -1;
}

/* Four hex digits at pos; -1 if not. */
static long hex4(const arw__jsyntax *sx, size_t pos)
{
    if (pos + 4 > sx->len)
        return -1;
    long v = 0;
    for (size_t i = 0; i < 4; i++) {
        int h = hex_value(sx->s[pos + i]);
        if (h < 0)
            return -1;
        v = v * 16 + h;
    }
    return v;
}

/* Length of the UTF-8 sequence at pos (2..4), 0 if invalid (RFC 3629). */
static size_t utf8_length(const arw__jsyntax *sx, size_t pos)
{
    const unsigned char *p = sx->s + pos;
    size_t avail = sx->len - pos;
    unsigned char c0 = p[0];
    size_t n;
    unsigned char lo = 0x80, hi = 0xBF; /* range of the second byte */
    if (c0 >= 0xC2 && c0 <= 0xDF) {
        n = 2;
    } else if (c0 >= 0xE0 && c0 <= 0xEF) {
        n = 3;
        if (c0 == 0xE0)
            lo = 0xA0;
        else if (c0 == 0xED)
            hi = 0x9F;
    } else if (c0 >= 0xF0 && c0 <= 0xF4) {
        n = 4;
        if (c0 == 0xF0)
            lo = 0x90;
        else if (c0 == 0xF4)
            hi = 0x8F;
    } else {
        return 0;
    }
    if (avail < n || p[1] < lo || p[1] > hi)
        return 0;
    for (size_t i = 2; i < n; i++)
        if ((p[i] & 0xC0) != 0x80)
            return 0;
    return n;
}

static int check_string(arw__jsyntax *sx)
{
    size_t start = sx->pos++; /* the opening quote */
    for (;;) {
        if (sx->pos >= sx->len)
            return syntax_fail(sx, start, "unterminated string (no closing '\"')");
        unsigned char ch = sx->s[sx->pos];
        if (ch == '"') {
            sx->pos++;
            return 1;
        }
        if (ch < 0x20)
            return syntax_fail(sx, sx->pos,
                               "control character 0x%02X in a string (write it as an escape, "
                               "e.g. \\n, or end the string with '\"')",
                               ch);
        if (ch == '\\') {
            size_t esc = sx->pos++;
            if (sx->pos >= sx->len)
                return syntax_fail(sx, start, "unterminated string (no closing '\"')");
            ch = sx->s[sx->pos];
            if (ch == 'u') {
                long cp = hex4(sx, sx->pos + 1);
                if (cp < 0)
                    return syntax_fail(sx, esc, "invalid \\u escape (expected 4 hex digits)");
                if (cp == 0)
                    return syntax_fail(sx, esc, "\\u0000 is not allowed in strings");
                if (cp >= 0xDC00 && cp <= 0xDFFF)
                    return syntax_fail(sx, esc, "unpaired surrogate \\u%04lX in a string", cp);
                sx->pos += 5;
                if (cp >= 0xD800 && cp <= 0xDBFF) {
                    long lo = (sx->pos + 1 < sx->len && sx->s[sx->pos] == '\\' &&
                               sx->s[sx->pos + 1] == 'u')
                                  ? hex4(sx, sx->pos + 2)
                                  : -1;
                    if (!(lo >= 0xDC00 && lo <= 0xDFFF))
                        return syntax_fail(sx, esc,
                                           "unpaired surrogate \\u%04lX in a string (expected "
                                           "a \\uDC00 to \\uDFFF escape after it)",
                                           cp);
                    sx->pos += 6;
                }
                continue;
            }
            if (ch == '\0' || strchr("\"\\/bfnrt", ch) == NULL) {
                char buf[24];
                if (ch > 0x20 && ch < 0x7F)
                    snprintf(buf, sizeof buf, "\\%c", ch);
                else
                    snprintf(buf, sizeof buf, "\\ and byte 0x%02X", ch);
                return syntax_fail(sx, esc,
                                   "invalid escape %s in a string (allowed: \\\" \\\\ \\/ \\b \\f "
                                   "\\n \\r \\t \\uXXXX)",
                                   buf);
            }
            sx->pos++;
            continue;
        }
        if (ch >= 0x80) {
            size_t n = utf8_length(sx, sx->pos);
            if (n == 0)
                return syntax_fail(sx, sx->pos, "invalid UTF-8 (byte 0x%02X) in a string", ch);
            sx->pos += n;
            continue;
        }
        sx->pos++;
    }
}

static int is_digit_byte(unsigned char ch)
{
    return ch >= '0' && ch <= '9';
}

static int check_number(arw__jsyntax *sx)
{
    size_t start = sx->pos;
    const unsigned char *s = sx->s;
    char buf[24];
    if (s[sx->pos] == '-')
        sx->pos++;
    if (sx->pos < sx->len && s[sx->pos] == '0') {
        sx->pos++;
        if (sx->pos < sx->len && is_digit_byte(s[sx->pos]))
            return syntax_fail(sx, start, "invalid number (no leading zeros)");
    } else if (sx->pos < sx->len && is_digit_byte(s[sx->pos])) {
        while (sx->pos < sx->len && is_digit_byte(s[sx->pos]))
            sx->pos++;
    } else {
        return syntax_fail(sx, sx->pos, "invalid number (expected a digit after '-', got %s)",
                           got_text(sx, sx->pos, buf));
    }
    if (sx->pos < sx->len && s[sx->pos] == '.') {
        sx->pos++;
        if (!(sx->pos < sx->len && is_digit_byte(s[sx->pos])))
            return syntax_fail(sx, sx->pos, "invalid number (expected a digit after '.', got %s)",
                               got_text(sx, sx->pos, buf));
        while (sx->pos < sx->len && is_digit_byte(s[sx->pos]))
            sx->pos++;
    }
    if (sx->pos < sx->len && (s[sx->pos] == 'e' || s[sx->pos] == 'E')) {
        sx->pos++;
        if (sx->pos < sx->len && (s[sx->pos] == '+' || s[sx->pos] == '-'))
            sx->pos++;
        if (!(sx->pos < sx->len && is_digit_byte(s[sx->pos])))
            return syntax_fail(sx, sx->pos,
                               "invalid number (expected a digit in the exponent, got %s)",
                               got_text(sx, sx->pos, buf));
        while (sx->pos < sx->len && is_digit_byte(s[sx->pos]))
            sx->pos++;
    }
    if (sx->pos - start > ARW__MAX_NUMBER_CHARS)
        return syntax_fail(sx, start, "number longer than %d characters",
                           ARW__MAX_NUMBER_CHARS);
    return 1;
}

static int check_value(arw__jsyntax *sx);

static int enter(arw__jsyntax *sx)
{
    if (++sx->depth > ARW__MAX_DEPTH)
        return syntax_fail(sx, sx->pos, "nested deeper than %d levels", ARW__MAX_DEPTH);
    sx->pos++; /* '{' or '[' */
    return 1;
}

/* At close (a container's end): consumes it and leaves the level. */
static int leave(arw__jsyntax *sx, char close)
{
    if (sx->pos < sx->len && sx->s[sx->pos] == close) {
        sx->pos++;
        sx->depth--;
        return 1;
    }
    return 0;
}

/* After an object member or an array element (what): 1 at ',' (consumed:
 * another follows), 2 at close (consumed: the container ends), 0 with the
 * message otherwise. */
static int after_item(arw__jsyntax *sx, char close, const char *what)
{
    char buf[24];
    skip_ws(sx);
    if (sx->pos < sx->len && sx->s[sx->pos] == ',') {
        sx->pos++;
        return 1;
    }
    if (leave(sx, close))
        return 2;
    return syntax_fail(sx, sx->pos, "expected ',' or '%c' after %s, got %s%s", close, what,
                       got_text(sx, sx->pos, buf), hint_after_text(sx, sx->pos));
}

static int check_object(arw__jsyntax *sx)
{
    char buf[24];
    if (!enter(sx))
        return 0;
    skip_ws(sx);
    if (leave(sx, '}'))
        return 1;
    for (int after_comma = 0;; after_comma = 1) {
        skip_ws(sx);
        if (sx->pos >= sx->len || sx->s[sx->pos] != '"') {
            if (after_comma && sx->pos < sx->len && sx->s[sx->pos] == '}')
                return syntax_fail(sx, sx->pos,
                                   "expected a key after ',', got '}' (no trailing commas)");
            return syntax_fail(sx, sx->pos, "expected a key in double quotes, got %s%s",
                               got_text(sx, sx->pos, buf), hint_text(sx, sx->pos));
        }
        if (!check_string(sx))
            return 0;
        skip_ws(sx);
        if (sx->pos >= sx->len || sx->s[sx->pos] != ':')
            return syntax_fail(sx, sx->pos, "expected ':' after the key, got %s",
                               got_text(sx, sx->pos, buf));
        sx->pos++;
        if (!check_value(sx))
            return 0;
        int next = after_item(sx, '}', "an object member");
        if (next != 1)
            return next == 2;
    }
}

static int check_array(arw__jsyntax *sx)
{
    if (!enter(sx))
        return 0;
    skip_ws(sx);
    if (leave(sx, ']'))
        return 1;
    for (;;) {
        skip_ws(sx); /* after '[' (not ']': handled above) or after ',' */
        if (sx->pos < sx->len && sx->s[sx->pos] == ']')
            return syntax_fail(sx, sx->pos,
                               "expected a value after ',', got ']' (no trailing commas)");
        if (!check_value(sx))
            return 0;
        int next = after_item(sx, ']', "an array element");
        if (next != 1)
            return next == 2;
    }
}

static int check_literal(arw__jsyntax *sx, const char *word)
{
    size_t n = strlen(word);
    if (sx->len - sx->pos < n || memcmp(sx->s + sx->pos, word, n) != 0)
        return syntax_fail(sx, sx->pos, "invalid literal (expected %s)", word);
    sx->pos += n;
    return 1;
}

static int check_value(arw__jsyntax *sx)
{
    char buf[24];
    skip_ws(sx);
    if (sx->pos >= sx->len)
        return syntax_fail(sx, sx->pos, "expected a value, got end of input");
    unsigned char ch = sx->s[sx->pos];
    switch (ch) {
    case '{':
        return check_object(sx);
    case '[':
        return check_array(sx);
    case '"':
        return check_string(sx);
    case 't':
        return check_literal(sx, "true");
    case 'f':
        return check_literal(sx, "false");
    case 'n':
        return check_literal(sx, "null");
    default:
        if (ch == '-' || is_digit_byte(ch))
            return check_number(sx);
        return syntax_fail(sx, sx->pos, "expected a value, got %s%s", got_text(sx, sx->pos, buf),
                           hint_text(sx, sx->pos));
    }
}

/* 1 if s[0, len) is one JSON value (after an optional UTF-8 BOM, which
 * cJSON skips too), else 0 with sx->msg and sx->err_pos. */
int arw__j_check_syntax(arw__jsyntax *sx, const char *s, size_t len)
{
    char buf[24];
    memset(sx, 0, sizeof *sx);
    sx->s = (const unsigned char *)s;
    sx->len = len;
    if (len >= 3 && memcmp(s, "\xEF\xBB\xBF", 3) == 0)
        sx->pos = 3;
    if (!check_value(sx))
        return 0;
    skip_ws(sx);
    if (sx->pos < sx->len)
        return syntax_fail(sx, sx->pos, "unexpected %s after the end of the JSON value%s",
                           got_text(sx, sx->pos, buf),
                           sx->s[sx->pos] == '/' || sx->s[sx->pos] == '#'
                               ? " (comments are not allowed in JSON)"
                               : "");
    return 1;
}

/* 1-based line and column (in characters, a BOM not counted) of pos. */
void arw__j_line_col(const char *s, size_t pos, size_t *line, size_t *col)
{
    size_t l = 1, start = 0;
    for (size_t i = 0; i < pos; i++)
        if (s[i] == '\n') {
            l++;
            start = i + 1;
        }
    size_t c = 1;
    for (size_t i = start; i < pos; i++)
        if (((unsigned char)s[i] & 0xC0) != 0x80)
            c++;
    if (start == 0 && pos >= 3 && memcmp(s, "\xEF\xBB\xBF", 3) == 0)
        c--;
    *line = l;
    *col = c;
}

/* ---- pass 3: duplicate keys and non-finite numbers anywhere ---- */

typedef struct keyed {
    const char *key;
    size_t index;
} keyed;

static int keyed_cmp(const void *a, const void *b)
{
    const keyed *x = a, *y = b;
    int d = strcmp(x->key, y->key);
    if (d != 0)
        return d;
    return x->index < y->index ? -1 : x->index > y->index;
}

static arw_status check_duplicates(arw__jctx *c, const cJSON *obj)
{
    size_t n = arw__j_child_count(obj);
    size_t dup = SIZE_MAX; /* index of the earliest member whose key came before */
    if (n < 2)
        return ARW_OK;
    if (n <= 16) {
        size_t j = 0;
        for (const cJSON *b = obj->child; b && dup == SIZE_MAX; b = b->next, j++)
            for (const cJSON *a = obj->child; a != b; a = a->next)
                if (strcmp(a->string, b->string) == 0) {
                    dup = j;
                    break;
                }
    } else {
        keyed *k = malloc(n * sizeof *k);
        if (!k)
            return arw__j_fail(c, ARW_ERR_NO_MEMORY, "out of memory (checking %zu keys)", n);
        size_t i = 0;
        for (const cJSON *e = obj->child; e; e = e->next, i++) {
            k[i].key = e->string;
            k[i].index = i;
        }
        qsort(k, n, sizeof *k, keyed_cmp);
        for (i = 1; i < n; i++)
            if (strcmp(k[i - 1].key, k[i].key) == 0 && k[i].index < dup)
                dup = k[i].index;
        free(k);
    }
    if (dup == SIZE_MAX)
        return ARW_OK;
    const cJSON *e = obj->child;
    for (size_t i = 0; i < dup; i++)
        e = e->next;
    arw__j_path_key(c, e->string);
    return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "duplicate key (a key may appear once per object)");
}

arw_status arw__j_walk(arw__jctx *c, const cJSON *item)
{
    if (cJSON_IsNumber(item) && !isfinite(item->valuedouble))
        return arw__j_fail(c, ARW_ERR_NOT_FINITE,
                    "not a finite number (it overflows a double; allowed: finite numbers)");
    if (cJSON_IsObject(item)) {
        arw_status st = check_duplicates(c, item);
        if (st != ARW_OK)
            return st;
        for (const cJSON *e = item->child; e; e = e->next) {
            size_t mark = arw__j_path_key(c, e->string);
            st = arw__j_walk(c, e);
            if (st != ARW_OK)
                return st;
            arw__j_path_pop(c, mark);
        }
    } else if (cJSON_IsArray(item)) {
        size_t i = 0;
        for (const cJSON *e = item->child; e; e = e->next, i++) {
            size_t mark = arw__j_path_index(c, i);
            arw_status st = arw__j_walk(c, e);
            if (st != ARW_OK)
                return st;
            arw__j_path_pop(c, mark);
        }
    }
    return ARW_OK;
}

/* ---- passes 1 to 3 together ---- */

arw_status arw__j_load(arw__jctx *c, const char *json, size_t len, int terminated,
                       size_t max_bytes, const char *limit_name, const char *member, cJSON **root)
{
    arw__jsyntax sx;
    *root = NULL;
    if (len > max_bytes)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "larger than %zu MiB (%s)",
                           max_bytes / (1024u * 1024u), limit_name);
    if (!arw__j_check_syntax(&sx, json, len)) {
        size_t line, col;
        arw__j_line_col(json, sx.err_pos, &line, &col);
        arw__set_err(c->err, c->err_size, "%s:%zu:%zu: malformed JSON: %s", c->label, line, col,
                     sx.msg);
        return ARW_ERR_INVALID_ARGUMENT;
    }
    /* cJSON needs the NUL inside the length with require_null_terminated */
    char *copy = NULL;
    if (!terminated) {
        copy = malloc(len + 1);
        if (!copy)
            return arw__j_fail(c, ARW_ERR_NO_MEMORY, "out of memory (copying %zu bytes)", len);
        memcpy(copy, json, len);
        copy[len] = '\0';
    }
    const char *text = copy ? copy : json;
    const char *end = NULL;
    cJSON *r = cJSON_ParseWithLengthOpts(text, len + 1, &end, 1);
    if (!r) {
        size_t line = 1, col = 1;
        if (end && end >= text && end <= text + len)
            arw__j_line_col(text, (size_t)(end - text), &line, &col);
        free(copy);
        arw__set_err(c->err, c->err_size, "%s:%zu:%zu: out of memory while parsing the JSON",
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

/* ---- pass 4 helpers: keys, members, numbers ---- */

/* Levenshtein distance, or a large number when either string is long. */
size_t arw__j_edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 64 || lb > 64)
        return SIZE_MAX;
    size_t row[65];
    for (size_t j = 0; j <= lb; j++)
        row[j] = j;
    for (size_t i = 1; i <= la; i++) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= lb; j++) {
            size_t up = row[j];
            size_t best = diag + (a[i - 1] != b[j - 1]);
            if (up + 1 < best)
                best = up + 1;
            if (row[j - 1] + 1 < best)
                best = row[j - 1] + 1;
            row[j] = best;
            diag = up;
        }
    }
    return row[lb];
}

/* Every key of obj is one of allowed[0, n); else an "unknown key" message
 * naming the nearest allowed key when it is close, else all of them. */
arw_status arw__j_check_keys(arw__jctx *c, const cJSON *obj, const char *const *allowed, size_t n)
{
    for (const cJSON *e = obj->child; e; e = e->next) {
        size_t best = SIZE_MAX, best_i = 0;
        for (size_t i = 0; i < n; i++) {
            if (strcmp(e->string, allowed[i]) == 0) {
                best = 0;
                break;
            }
            size_t d = arw__j_edit_distance(e->string, allowed[i]);
            if (d < best) {
                best = d;
                best_i = i;
            }
        }
        if (best == 0)
            continue;
        char shown[QUOTE_SIZE];
        arw__quote(shown, sizeof shown, e->string, strlen(e->string), QUOTE_MAX, 1);
        size_t near = strlen(allowed[best_i]) / 3;
        if (best <= (near > 2 ? near : 2))
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "unknown key '%s' (did you mean '%s'?)",
                        shown, allowed[best_i]);
        char list[512];
        size_t len = 0;
        list[0] = '\0';
        for (size_t i = 0; i < n && len < sizeof list; i++) {
            int w = snprintf(list + len, sizeof list - len, "%s%s", i ? ", " : "", allowed[i]);
            if (w < 0)
                break;
            len += (size_t)w;
        }
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "unknown key '%s' (allowed: %s)", shown, list);
    }
    return ARW_OK;
}

arw_status arw__j_object_keys(arw__jctx *c, const cJSON *item, const char *what,
                              const char *const *allowed, size_t n)
{
    arw_status st = arw__j_expect_type(c, item, cJSON_IsObject(item), what);
    return st == ARW_OK ? arw__j_check_keys(c, item, allowed, n) : st;
}

arw_status arw__j_optional_object(arw__jctx *c, const cJSON *obj, const char *key,
                                  const char *const *allowed, size_t n, const cJSON **item,
                                  size_t *mark)
{
    *item = arw__j_member(obj, key);
    *mark = c->path_len;
    if (!*item)
        return ARW_OK;
    *mark = arw__j_path_key(c, key);
    return arw__j_object_keys(c, *item, "an object", allowed, n);
}

const cJSON *arw__j_member(const cJSON *obj, const char *key)
{
    return cJSON_GetObjectItemCaseSensitive(obj, key);
}

arw_status arw__j_expect_type(arw__jctx *c, const cJSON *item, int ok, const char *what)
{
    if (!ok)
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "expected %s, got %s", what, arw__j_type_name(item));
    return ARW_OK;
}

/* obj[key] as a number.  Pushes key on the path and leaves it there (the
 * caller pops to *mark after its own checks).  Absent: *present = 0 (path
 * popped) when optional (required == NULL), else "missing (required: ...)". */
arw_status arw__j_number_member(arw__jctx *c, const cJSON *obj, const char *key, const char *required,
                                double *v, int *present, size_t *mark)
{
    *mark = arw__j_path_key(c, key);
    *present = 0;
    const cJSON *item = arw__j_member(obj, key);
    if (!item) {
        if (required)
            return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "missing (required: %s)", required);
        arw__j_path_pop(c, *mark);
        return ARW_OK;
    }
    if (!cJSON_IsNumber(item))
        return arw__j_fail(c, ARW_ERR_INVALID_ARGUMENT, "expected a number, got %s", arw__j_type_name(item));
    *v = item->valuedouble;
    *present = 1;
    return ARW_OK;
}


arw_status arw__j_name_lookup(arw__jctx *c, const char *s, const char *const *names, size_t n,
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

arw_status arw__j_name_member(arw__jctx *c, const cJSON *obj, const char *key, const char *required,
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
