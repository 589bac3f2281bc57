/*
 * out/svg_text.h - internal: a growing NUL-terminated text, for the SVG and
 * report writers.
 *
 * Start from arw__text t = {0}.  An allocation failure marks the text failed;
 * later additions are then ignored and arw__text_finish returns NULL, so a
 * writer checks once, at the end.  The finished string is malloc'd and owned
 * by the caller.
 */
#ifndef ARW_PLOT_TEXT_H
#define ARW_PLOT_TEXT_H

#include <stddef.h>

#include "core/core_internal.h"

typedef struct arw__text {
    char *s;
    size_t len, cap;
    int failed;
} arw__text;

void arw__text_add(arw__text *b, const char *t, size_t n);
void arw__text_str(arw__text *b, const char *t);
/* printf onto the text (numbers in the locale's form: the caller formats
 * them first where that matters). */
void arw__text_printf(arw__text *b, const char *fmt, ...) ARW__PRINTF(2, 3);
/* XML text or attribute value: & < > " ' escaped, control characters other
 * than tab and newline (not allowed in XML 1.0) written as '?'; NULL adds
 * nothing. */
void arw__text_xml(arw__text *b, const char *t);
/* The text (never NULL unless failed; "" when empty), or NULL after a
 * failure, which frees what there was. */
char *arw__text_finish(arw__text *b);

#endif
