/*
 * core/core_internal.h - private helpers every layer shares (not installed).
 */
#ifndef ARW_CORE_INTERNAL_H
#define ARW_CORE_INTERNAL_H

#include <stddef.h>

#if defined(__GNUC__)
#define ARW__PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define ARW__PRINTF(f, a)
#endif

/* Writes a formatted one-line message into err (NULL or size 0: nothing). */
void arw__set_err(char *err, size_t err_size, const char *fmt, ...) ARW__PRINTF(3, 4);

#endif
