/*
 * cli/files.h - a whole input file read into memory, with one-line messages.
 *
 * Nothing here prints: failures are described in a cli_error.  The text
 * returned is malloc'd; the caller frees it.
 */
#ifndef ARW_CLI_FILES_H
#define ARW_CLI_FILES_H

#include <stddef.h>

#include "cli/args.h"

/* How the messages about a file name it (name is an option, or a prefix). */
typedef enum cli_file_style {
    /* "NAME: cannot open 'PATH': REASON", "NAME: 'PATH' is larger than N MiB",
     * "NAME: cannot read 'PATH'"; a NUL byte in the text is let through */
    CLI_FILE_OPTION_FIRST,
    /* "NAME'PATH': cannot open: REASON", "NAME'PATH': larger than N MiB",
     * "NAME'PATH': cannot read: REASON",
     * "NAME'PATH': holds a NUL byte (allowed: JSON text)" (name "" or "--cost: ") */
    CLI_FILE_PATH_FIRST
} cli_file_style;

/* The whole file at path, NUL-terminated, its length in *len; NULL with *err
 * set on error ("out of memory reading 'PATH'" when out of memory).  The
 * buffer doubles from 4 KiB up to buffer_max bytes (a power of two) and
 * holds the text and its NUL: a file of buffer_max - 1 bytes or more is
 * refused, as larger than stated_mib MiB. */
char *cli_read_file(const char *path, cli_file_style style, const char *name, size_t buffer_max,
                    size_t stated_mib, size_t *len, cli_error *err);

#endif
