/*
 * io/json_util.h - private JSON helpers shared by the library's readers
 * (profile.c, requirements.c).  Messages: "LABEL: $.path: message", one line.
 */
#ifndef ARW_JSON_UTIL_H
#define ARW_JSON_UTIL_H

#include <stddef.h>

#include <cjson/cJSON.h>

#include "arwalloc/common.h"
#include "io/io_internal.h"

/* Deepest nesting of objects and arrays accepted (cJSON allows 1000). */
#define ARW__MAX_DEPTH 64
/* Longest key or value quoted in a message, bytes. */
#define QUOTE_MAX 48
#define QUOTE_SIZE (4 * QUOTE_MAX + 4)
/* Longest JSON path kept for messages. */
#define PATH_SIZE 320

typedef struct arw__jctx {
    const char *label;
    const char *base_dir; /* NULL: the current directory */
    size_t base_len;
    char *err;
    size_t err_size;
    char path[PATH_SIZE];
    size_t path_len;
} arw__jctx;

typedef struct arw__jsyntax {
    const unsigned char *s;
    size_t len, pos;
    int depth;
    size_t err_pos;
    char msg[160];
} arw__jsyntax;

arw_status arw__j_fail(arw__jctx *c, arw_status st, const char *fmt, ...) ARW__PRINTF(3, 4);
void arw__j_path_set_root(arw__jctx *c);
size_t arw__j_path_key(arw__jctx *c, const char *key);
size_t arw__j_path_index(arw__jctx *c, size_t i);
void arw__j_path_pop(arw__jctx *c, size_t mark);
const char *arw__j_type_name(const cJSON *j);
size_t arw__j_child_count(const cJSON *j);
int arw__j_check_syntax(arw__jsyntax *sx, const char *s, size_t len);
void arw__j_line_col(const char *s, size_t pos, size_t *line, size_t *col);
arw_status arw__j_walk(arw__jctx *c, const cJSON *item);
size_t arw__j_edit_distance(const char *a, const char *b);
arw_status arw__j_check_keys(arw__jctx *c, const cJSON *obj, const char *const *allowed, size_t n);
const cJSON *arw__j_member(const cJSON *obj, const char *key);
arw_status arw__j_expect_type(arw__jctx *c, const cJSON *item, int ok, const char *what);
arw_status arw__j_number_member(arw__jctx *c, const cJSON *obj, const char *key, const char *required,
                                double *v, int *present, size_t *mark);

#endif
