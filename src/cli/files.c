/*
 * cli/files.c - a whole input file read into memory (see files.h).
 */
#include "cli/files.h"
#include "core/core_internal.h"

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
    char *buf = NULL;
    size_t n = 0;
    int read_errno;
    arw__read_result r = arw__read_all(f, buffer_max, &buf, &n, &read_errno);
    fclose(f);
    if (r == ARW__READ_TOO_LARGE) {
        if (option_first) {
            cli_error_set(err, "%s: '%s' is larger than %zu MiB", name, shown, stated_mib);
        } else {
            cli_error_set(err, "%s'%s': larger than %zu MiB", name, shown, stated_mib);
        }
    } else if (r == ARW__READ_NO_MEMORY) {
        cli_error_set(err, "out of memory reading '%s'", shown);
    } else if (r == ARW__READ_ERROR) {
        if (option_first) {
            cli_error_set(err, "%s: cannot read '%s'", name, shown);
        } else {
            cli_error_set(err, "%s'%s': cannot read: %s", name, shown, strerror(read_errno));
        }
    } else if (!option_first && memchr(buf, '\0', n)) {
        cli_error_set(err, "%s'%s': holds a NUL byte (allowed: JSON text)", name, shown);
        free(buf);
        buf = NULL;
    }
    if (buf)
        *len = n;
    return buf;
}
