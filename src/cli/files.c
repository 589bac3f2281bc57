/*
 * cli/files.c - a whole input file read into memory (see files.h).
 */
#include "cli/files.h"

#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

char *cli_read_file(const char *path, cli_file_style style, const char *name, size_t buffer_max,
                    size_t stated_mib, size_t *len, cli_error *err)
{
    char q[CLI_QUOTE_SIZE];
    const char *shown = cli_quote(q, path, strlen(path));
    bool option_first = style == CLI_FILE_OPTION_FIRST;
    FILE *f = fopen(path, "rb");
    if (!f) {
        if (option_first) {
            cli_error_set(err, "%s: cannot open '%s': %s", name, shown, strerror(errno));
        } else {
            cli_error_set(err, "%s'%s': cannot open: %s", name, shown, strerror(errno));
        }
        return NULL;
    }
    bool too_large = false;
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        if (n + 1 >= cap) {
            if (cap >= buffer_max) {
                too_large = true;
                free(buf);
                buf = NULL;
                break;
            }
            char *g = realloc(buf, cap * 2);
            if (!g) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = g;
            cap *= 2;
        }
        size_t got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
        if (got == 0) {
            break;
        }
    }
    if (too_large) {
        if (option_first) {
            cli_error_set(err, "%s: '%s' is larger than %zu MiB", name, shown, stated_mib);
        } else {
            cli_error_set(err, "%s'%s': larger than %zu MiB", name, shown, stated_mib);
        }
    } else if (!buf) {
        cli_error_set(err, "out of memory reading '%s'", shown);
    } else if (ferror(f)) {
        if (option_first) {
            cli_error_set(err, "%s: cannot read '%s'", name, shown);
        } else {
            cli_error_set(err, "%s'%s': cannot read: %s", name, shown, strerror(errno));
        }
        free(buf);
        buf = NULL;
    } else if (!option_first && memchr(buf, '\0', n)) {
        cli_error_set(err, "%s'%s': holds a NUL byte (allowed: JSON text)", name, shown);
        free(buf);
        buf = NULL;
    }
    fclose(f);
    if (buf) {
        buf[n] = '\0';
        *len = n;
    }
    return buf;
}
