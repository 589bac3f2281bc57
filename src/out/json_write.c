/*
 * out/json_write.c - numbers and documents of the JSON writers (see
 * json_write.h).
 */
#include "out/json_write.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/core_internal.h"

/* Longest finite arw__num text: "-1.2345678901234567e-308". */
#define NUMBER_MAX_LEN 24

arw_status arw__json_add_number(cJSON *parent, const char *key, double v,
                                arw__json_nonfinite policy)
{
    if (!isfinite(v)) {
        if (policy == ARW__JSON_REFUSE)
            return ARW_ERR_NOT_FINITE;
        return cJSON_AddNullToObject(parent, key) ? ARW_OK : ARW_ERR_NO_MEMORY;
    }
    return cJSON_AddRawToObject(parent, key, arw__num(v).s) ? ARW_OK : ARW_ERR_NO_MEMORY;
}

arw_status arw__json_add_triple(cJSON *parent, const char *key, const char *const keys[3],
                                const double v[3], arw__json_nonfinite policy)
{
    cJSON *object = cJSON_AddObjectToObject(parent, key);
    if (!object)
        return ARW_ERR_NO_MEMORY;
    arw_status st = ARW_OK;
    for (int i = 0; st == ARW_OK && i < 3; i++)
        st = arw__json_add_number(object, keys[i], v[i], policy);
    return st;
}

arw_status arw__json_add_numbers(cJSON *parent, const char *key, const void *first,
                                 size_t stride, size_t n, const char *separator,
                                 arw__json_nonfinite policy)
{
    const size_t sep_len = strlen(separator);
    const size_t per_number = NUMBER_MAX_LEN + sep_len; /* "null" is shorter */
    if (n > (SIZE_MAX - 3) / per_number)
        return ARW_ERR_NO_MEMORY;
    char *text = malloc(n * per_number + 3); /* "[", "]", NUL */
    if (!text)
        return ARW_ERR_NO_MEMORY;
    arw_status st = ARW_OK;
    size_t len = 0;
    text[len++] = '[';
    for (size_t i = 0; i < n; i++) {
        double v;
        memcpy(&v, (const char *)first + i * stride, sizeof v);
        if (!isfinite(v) && policy == ARW__JSON_REFUSE) {
            st = ARW_ERR_NOT_FINITE;
            break;
        }
        if (i > 0) {
            memcpy(text + len, separator, sep_len);
            len += sep_len;
        }
        if (isfinite(v)) {
            arw__numtext t = arw__num(v);
            size_t m = strlen(t.s);
            memcpy(text + len, t.s, m);
            len += m;
        } else {
            memcpy(text + len, "null", 4);
            len += 4;
        }
    }
    text[len++] = ']';
    text[len] = '\0';
    if (st == ARW_OK && !cJSON_AddRawToObject(parent, key, text))
        st = ARW_ERR_NO_MEMORY;
    free(text);
    return st;
}

cJSON *arw__json_add_object(cJSON *array)
{
    cJSON *o = cJSON_CreateObject();
    if (o && !cJSON_AddItemToArray(array, o)) {
        cJSON_Delete(o);
        return NULL;
    }
    return o;
}

arw_status arw__json_finish(cJSON *root, arw_status st, int formatted, char **text)
{
    if (st == ARW_OK) {
        *text = formatted ? cJSON_Print(root) : cJSON_PrintUnformatted(root);
        if (!*text)
            st = ARW_ERR_NO_MEMORY;
    }
    cJSON_Delete(root);
    return st;
}
