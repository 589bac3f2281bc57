/*
 * out/result_check.h - internal: a result.json against the one its
 * embedded inputs give.
 *
 * Both texts are parsed and walked in the order of the one made from the
 * inputs (the writer's order); the first value that differs is named by its
 * JSON path ("$.requirements[2].limit") with both values.  Numbers are
 * compared exactly: the writer prints each in the shortest form that reads
 * back as the same double, and the computation is deterministic, so an
 * untouched file gives the same doubles.  Strings, booleans and null as
 * they are; a member missing or one too many, and arrays of other lengths,
 * are differences too.  The top-level "arwalloc_version" (the writer's) is
 * not compared.
 */
#ifndef ARW_OUT_RESULT_CHECK_H
#define ARW_OUT_RESULT_CHECK_H

#include <stddef.h>

#include "arwalloc/common.h"

/* given[0..given_len) (label names it) against made (NUL-terminated).
 * spec_note, when not NULL, is added to a difference under
 * "$.specification" other than its design_margin_percent ("at
 * design_margin_percent 10"): the one input that member is made from
 * besides the embedded ones.  ARW_OK when they agree; else
 * ARW_ERR_INVALID_ARGUMENT and one line
 *   "LABEL: $.PATH: VALUE is not what the embedded inputs give [NOTE]
 *    (VALUE2): the file was changed after it was written";
 * ARW_ERR_NO_MEMORY. */
arw_status arw__result_compare(const char *given, size_t given_len, const char *made,
                               const char *label, const char *spec_note, char *err,
                               size_t err_size);

#endif
