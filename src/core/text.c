/*
 * core/text.c - text every layer writes: numbers that read back exactly,
 * quoted input in messages, errno text (see core_internal.h).
 */
#define _POSIX_C_SOURCE 200809L /* strerror_r (the XSI one: no _GNU_SOURCE) */

#include "core/core_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

arw__numtext arw__num(double v)
{
    arw__numtext t;
    int len = 0;
    for (int digits = 15; digits <= 17; digits++) {
        len = snprintf(t.s, sizeof t.s, "%.*g", digits, v);
        if (!isfinite(v) || strtod(t.s, NULL) == v)
            break;
    }
    for (int i = 0; i < len && i < (int)sizeof t.s; i++)
        if (t.s[i] == ',')
            t.s[i] = '.';
    return t;
}

void arw__quote(char *out, size_t out_size, const char *s, size_t len, size_t max_bytes,
                int utf8_ok)
{
    static const char hex[] = "0123456789abcdef";
    size_t n = len < max_bytes ? len : max_bytes;
    if (utf8_ok && n < len)
        while (n > 0 && ((unsigned char)s[n] & 0xC0) == 0x80) /* do not cut a character */
            n--;
    size_t k = 0;
    if (out_size < 8) {
        if (out_size > 0)
            out[0] = '\0';
        return;
    }
    for (size_t i = 0; i < n && k + 8 < out_size; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c == '\'' || c == '\\') {
            out[k++] = '\\';
            out[k++] = (char)c;
        } else if (c >= 0x20 && c < 0x7F) {
            out[k++] = (char)c;
        } else if (c >= 0x80 && utf8_ok) {
            out[k++] = (char)c;
        } else {
            out[k++] = '\\';
            out[k++] = 'x';
            out[k++] = hex[c >> 4];
            out[k++] = hex[c & 15];
        }
    }
    if (n < len && k + 4 <= out_size) {
        memcpy(out + k, "...", 3);
        k += 3;
    }
    out[k] = '\0';
}

const char *arw__errno_text(int errnum, char *buf, size_t size)
{
    if (size == 0)
        return "";
    if (strerror_r(errnum, buf, size) != 0)
        snprintf(buf, size, "error %d", errnum);
    return buf;
}

const char *arw__quote_short(char buf[ARW__QUOTE_SHORT_SIZE], const char *text, size_t len)
{
    size_t n = len < ARW__QUOTE_SHORT_MAX ? len : ARW__QUOTE_SHORT_MAX;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)text[i];
        buf[i] = (c >= 0x20 && c < 0x7f) ? (char)c : '?';
    }
    if (len > ARW__QUOTE_SHORT_MAX) {
        memcpy(buf + n, "...", 3);
        n += 3;
    }
    buf[n] = '\0';
    return buf;
}
