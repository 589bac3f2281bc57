/*
 * core/read.c - a whole stream read into memory (core_internal.h).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/core_internal.h"

arw__read_result arw__read_all(FILE *f, size_t buffer_max, char **out, size_t *len,
                               int *read_errno)
{
    *out = NULL;
    *len = 0;
    *read_errno = 0;
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    if (!buf)
        return ARW__READ_NO_MEMORY;
    for (;;) {
        if (n + 1 >= cap) {
            if (cap >= buffer_max) {
                free(buf);
                return ARW__READ_TOO_LARGE;
            }
            char *g = realloc(buf, cap * 2);
            if (!g) {
                free(buf);
                return ARW__READ_NO_MEMORY;
            }
            buf = g;
            cap *= 2;
        }
        errno = 0;
        size_t got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
        if (got == 0)
            break;
    }
    if (ferror(f)) {
        *read_errno = errno;
        free(buf);
        return ARW__READ_ERROR;
    }
    buf[n] = '\0';
    *out = buf;
    *len = n;
    return ARW__READ_OK;
}
