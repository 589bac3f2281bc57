/*
 * out/json_write.h - internal: what every JSON writer of this layer adds to
 * its cJSON tree the same way.
 *
 * Numbers go in as raw text in the shortest form that reads back exactly:
 * arw__num (core/core_internal.h), the fewest of 15, 16, 17 significant
 * digits that strtod returns as the same double, with '.' whatever the
 * locale.  A per-time array goes in as one raw item, so a long grid costs
 * about its text size in memory rather than one cJSON node per number.
 *
 * JSON has no text for NaN or infinity, so each call says what its document
 * does with one (the policy argument):
 *   ARW__JSON_REFUSE  fail with ARW_ERR_NOT_FINITE and add nothing: the
 *                     number must be finite (a prediction, an allocation,
 *                     result.json);
 *   ARW__JSON_NULL    write null: the document's format has null for "no
 *                     value" (a sweep case that failed, a certificate
 *                     number the method does not give, a validation band).
 *
 * Every item is attached to parent as it is made (the cJSON_Add*ToObject
 * helpers free what they could not attach), so one cJSON_Delete of the root
 * frees everything on every path.  ARW_ERR_NO_MEMORY when out of memory.
 */
#ifndef ARW_OUT_JSON_WRITE_H
#define ARW_OUT_JSON_WRITE_H

#include <stddef.h>

#include <cjson/cJSON.h>

#include "arwalloc/common.h"

typedef enum arw__json_nonfinite {
    ARW__JSON_REFUSE, /* NaN or infinity: ARW_ERR_NOT_FINITE */
    ARW__JSON_NULL    /* NaN or infinity: null */
} arw__json_nonfinite;

/* parent[key] = v. */
arw_status arw__json_add_number(cJSON *parent, const char *key, double v,
                                arw__json_nonfinite policy);

/* parent[key] = {keys[0]: v[0], keys[1]: v[1], keys[2]: v[2]}. */
arw_status arw__json_add_triple(cJSON *parent, const char *key, const char *const keys[3],
                                const double v[3], arw__json_nonfinite policy);

/* parent[key] = [v_0, ..., v_(n-1)], one raw item, the numbers joined by
 * separator (", " or ","), where v_i is the double at (const char *)first
 * + i * stride bytes (stride sizeof(double) for a plain array; the size of
 * a row to take one member of every row).  first may be NULL when n is 0. */
arw_status arw__json_add_numbers(cJSON *parent, const char *key, const void *first,
                                 size_t stride, size_t n, const char *separator,
                                 arw__json_nonfinite policy);

/* A new object appended to array; NULL when out of memory. */
cJSON *arw__json_add_object(cJSON *array);

/* The document's text (cJSON_Print when formatted, else
 * cJSON_PrintUnformatted) into *text when st is ARW_OK; root is deleted in
 * every case.  Returns st, or ARW_ERR_NO_MEMORY when printing failed. */
arw_status arw__json_finish(cJSON *root, arw_status st, int formatted, char **text);

#endif
