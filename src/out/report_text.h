/*
 * out/report_text.h - internal: the text pieces of report.html and
 * report.md: numbers, Markdown-literal text, the data elements of
 * report.html (report_write.h), and the tables, written once for both.
 *
 * A table is a head (the column titles), rows of cells, and an end; each
 * call writes its part as HTML or as Markdown:
 *
 *   head    <table>\n<tr><th>A</th><th>B</th></tr>\n   | A | B |\n|---|---|\n
 *   row     <tr> or <tr class="bind">                  |
 *   cell    <td ...>TEXT</td>                          " TEXT |"
 *   row end </tr>\n                                    \n
 *   end     </table>\n                                 (nothing)
 *
 * Text cells are escaped for the format (arw__text_xml in HTML,
 * arw__report_md in Markdown) unless said otherwise; number cells carry
 * data-field, data-req, data-axis and data-value in HTML.
 */
#ifndef ARW_OUT_REPORT_TEXT_H
#define ARW_OUT_REPORT_TEXT_H

#include <stdbool.h>
#include <stddef.h>

#include "out/svg_text.h"

/* A number for a report: %.*g with digits significant digits, or for
 * digits < 0 %.*f with -digits decimals and values that round to 0 written
 * as 0; '.' whatever the locale, "nan" for NaN or infinity.  Returns buf. */
const char *arw__report_num(char buf[40], double v, int digits);

/* Margins in percent: three decimals, a binding limit's round-off as 0.000
 * (as the allocate table prints them). */
#define ARW__PCT (-3)

/* User text (ids, labels, grade names, descriptions) as literal Markdown
 * text: HTML markup as entities, Markdown punctuation backslash-escaped,
 * control characters as spaces, so a name like "<script>" or "a|b" shows as
 * written and cannot break a table. */
void arw__report_md(arw__text *b, const char *t);

/* <tag data-field=.. [data-req=..] [data-axis=..] data-value=..>shown</tag>:
 * data-value v with 17 significant digits, shown v with digits (req < 0,
 * axis < 0: no such attribute; axis 0, 1, 2 is x, y, z). */
void arw__report_data(arw__text *b, const char *tag, const char *field, long req, int axis,
                      double v, int digits);

/* The table writer: where to write, and which format. */
typedef struct arw__rtab {
    arw__text *b;
    bool markdown;
} arw__rtab;

void arw__rtab_head(const arw__rtab *t, const char *const *titles, size_t n);
/* bind: a binding requirement's row (bold in HTML; Markdown rows are plain). */
void arw__rtab_row(const arw__rtab *t, bool bind);
void arw__rtab_row_end(const arw__rtab *t);
void arw__rtab_end(const arw__rtab *t);

/* A cell of user text. */
void arw__rtab_text(const arw__rtab *t, const char *s);
/* A cell of text written as it is in Markdown (escaped in HTML): the
 * program's own words, quantity and unit names. */
void arw__rtab_plain(const arw__rtab *t, const char *s);
/* A number cell (arw__report_data in HTML). */
void arw__rtab_num(const arw__rtab *t, const char *field, long req, int axis, double v,
                   int digits);
/* A fraction shown in percent with digits significant digits, right
 * aligned; data-value is the fraction. */
void arw__rtab_percent(const arw__rtab *t, const char *field, long req, int axis,
                       double fraction, int digits);
/* A right-aligned cell of text written as it is ("" for an empty cell). */
void arw__rtab_right(const arw__rtab *t, const char *s);
/* A cell of code (a digest): <code data-field=.. data-req=..>s</code> in
 * HTML, `s` in Markdown; s is written as it is. */
void arw__rtab_code(const arw__rtab *t, const char *field, long req, const char *s);

/* A cell of several pieces: open, then numbers (arw__rtab_inline_num, a
 * span in HTML) and text (arw__text_str on t->b, the same in both
 * formats), then close. */
void arw__rtab_open(const arw__rtab *t);
void arw__rtab_inline_num(const arw__rtab *t, const char *field, long req, int axis, double v,
                          int digits);
void arw__rtab_close(const arw__rtab *t);

#endif
