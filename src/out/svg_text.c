/*
 * out/svg_text.c - a growing text (see svg_text.h).
 */
#include "out/svg_text.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void arw__text_add(arw__text *b, const char *t, size_t n)
{
    if (b->failed)
        return;
    if (b->len + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->len + n + 1)
            cap *= 2;
        char *s = realloc(b->s, cap);
        if (!s) {
            b->failed = 1;
            return;
        }
        b->s = s;
        b->cap = cap;
    }
    memcpy(b->s + b->len, t, n);
    b->len += n;
    b->s[b->len] = '\0';
}

void arw__text_str(arw__text *b, const char *t)
{
    arw__text_add(b, t, strlen(t));
}

void arw__text_printf(arw__text *b, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n < 0) {
        b->failed = 1;
        return;
    }
    if ((size_t)n < sizeof buf) {
        arw__text_add(b, buf, (size_t)n);
        return;
    }
    char *big = malloc((size_t)n + 1);
    if (!big) {
        b->failed = 1;
        return;
    }
    va_start(ap, fmt);
    vsnprintf(big, (size_t)n + 1, fmt, ap);
    va_end(ap);
    arw__text_add(b, big, (size_t)n);
    free(big);
}

void arw__text_xml(arw__text *b, const char *t)
{
    if (!t)
        return;
    for (; *t; t++) {
        switch (*t) {
        case '&': arw__text_str(b, "&amp;"); break;
        case '<': arw__text_str(b, "&lt;"); break;
        case '>': arw__text_str(b, "&gt;"); break;
        case '"': arw__text_str(b, "&quot;"); break;
        case '\'': arw__text_str(b, "&#39;"); break;
        default:
            if ((unsigned char)*t < 0x20 && *t != '\t' && *t != '\n')
                arw__text_str(b, "?");
            else
                arw__text_add(b, t, 1);
        }
    }
}

char *arw__text_finish(arw__text *b)
{
    if (b->failed) {
        free(b->s);
        b->s = NULL;
        return NULL;
    }
    if (!b->s)
        arw__text_add(b, "", 0);
    return b->failed ? NULL : b->s;
}
