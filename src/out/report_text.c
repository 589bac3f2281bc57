/*
 * out/report_text.c - numbers, escapes, data elements and tables of
 * report.html and report.md (see report_text.h).
 */
#include "out/report_text.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *const axes[3] = {"x", "y", "z"};

const char *arw__report_num(char buf[40], double v, int digits)
{
    if (!isfinite(v)) {
        snprintf(buf, 40, "nan");
        return buf;
    }
    if (digits < 0) {
        if (fabs(v) < 0.5 * pow(10.0, digits))
            v = 0.0;
        snprintf(buf, 40, "%.*f", -digits, v);
    } else {
        snprintf(buf, 40, "%.*g", digits, v);
    }
    for (char *p = buf; *p; p++)
        if (*p == ',')
            *p = '.';
    return buf;
}

static int md_alnum(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

void arw__report_md(arw__text *b, const char *t)
{
    const char *s0 = t;
    for (; *t; t++) {
        unsigned char ch = (unsigned char)*t;
        /* an underscore inside a word is literal (position_cep stays so) */
        int word_ = ch == '_' && t > s0 && md_alnum(t[-1]) && md_alnum(t[1]);
        if (ch == '<')
            arw__text_str(b, "&lt;");
        else if (ch == '>')
            arw__text_str(b, "&gt;");
        else if (ch == '&')
            arw__text_str(b, "&amp;");
        else if (strchr("|\\`*_[]", ch) && ch != '\0' && !word_) {
            arw__text_str(b, "\\");
            arw__text_add(b, t, 1);
        } else if (ch < 0x20 || ch == 0x7f)
            arw__text_str(b, " ");
        else
            arw__text_add(b, t, 1);
    }
}

/* <tag[ class="cls"] data-field=.. [data-req=..] [data-axis=..] data-value=v>shown</tag> */
static void data_element(arw__text *b, const char *tag, const char *cls, const char *field,
                         long req, int axis, double v, double shown, int digits)
{
    char full[40], text[40];
    arw__text_printf(b, "<%s", tag);
    if (cls)
        arw__text_printf(b, " class=\"%s\"", cls);
    arw__text_printf(b, " data-field=\"%s\"", field);
    if (req >= 0)
        arw__text_printf(b, " data-req=\"%ld\"", req);
    if (axis >= 0)
        arw__text_printf(b, " data-axis=\"%s\"", axes[axis]);
    arw__text_printf(b, " data-value=\"%s\">%s</%s>", arw__report_num(full, v, 17),
                     arw__report_num(text, shown, digits), tag);
}

void arw__report_data(arw__text *b, const char *tag, const char *field, long req, int axis,
                      double v, int digits)
{
    data_element(b, tag, NULL, field, req, axis, v, v, digits);
}

/* ---- tables ---- */

void arw__rtab_head(const arw__rtab *t, const char *const *titles, size_t n)
{
    if (t->markdown) {
        arw__text_str(t->b, "|");
        for (size_t i = 0; i < n; i++)
            arw__text_printf(t->b, " %s |", titles[i]);
        arw__text_str(t->b, "\n|");
        for (size_t i = 0; i < n; i++)
            arw__text_str(t->b, "---|");
        arw__text_str(t->b, "\n");
        return;
    }
    arw__text_str(t->b, "<table>\n<tr>");
    for (size_t i = 0; i < n; i++)
        arw__text_printf(t->b, "<th>%s</th>", titles[i]);
    arw__text_str(t->b, "</tr>\n");
}

void arw__rtab_row(const arw__rtab *t, bool bind)
{
    arw__text_str(t->b, t->markdown ? "|" : bind ? "<tr class=\"bind\">" : "<tr>");
}

void arw__rtab_row_end(const arw__rtab *t)
{
    arw__text_str(t->b, t->markdown ? "\n" : "</tr>\n");
}

void arw__rtab_end(const arw__rtab *t)
{
    if (!t->markdown)
        arw__text_str(t->b, "</table>\n");
}

void arw__rtab_open(const arw__rtab *t)
{
    arw__text_str(t->b, t->markdown ? " " : "<td>");
}

void arw__rtab_close(const arw__rtab *t)
{
    arw__text_str(t->b, t->markdown ? " |" : "</td>");
}

/* A text cell: escaped in HTML, and in Markdown when md_escape. */
static void text_cell(const arw__rtab *t, const char *s, bool md_escape)
{
    arw__rtab_open(t);
    if (!t->markdown)
        arw__text_xml(t->b, s);
    else if (md_escape)
        arw__report_md(t->b, s);
    else
        arw__text_str(t->b, s);
    arw__rtab_close(t);
}

void arw__rtab_text(const arw__rtab *t, const char *s)
{
    text_cell(t, s, true);
}

void arw__rtab_plain(const arw__rtab *t, const char *s)
{
    text_cell(t, s, false);
}

void arw__rtab_inline_num(const arw__rtab *t, const char *field, long req, int axis, double v,
                          int digits)
{
    char buf[40];
    if (t->markdown)
        arw__text_str(t->b, arw__report_num(buf, v, digits));
    else
        arw__report_data(t->b, "span", field, req, axis, v, digits);
}

void arw__rtab_num(const arw__rtab *t, const char *field, long req, int axis, double v,
                   int digits)
{
    char buf[40];
    if (t->markdown)
        arw__text_printf(t->b, " %s |", arw__report_num(buf, v, digits));
    else
        arw__report_data(t->b, "td", field, req, axis, v, digits);
}

void arw__rtab_percent(const arw__rtab *t, const char *field, long req, int axis,
                       double fraction, int digits)
{
    char buf[40];
    if (t->markdown)
        arw__text_printf(t->b, " %s |", arw__report_num(buf, 100.0 * fraction, digits));
    else
        data_element(t->b, "td", "n", field, req, axis, fraction, 100.0 * fraction, digits);
}

void arw__rtab_right(const arw__rtab *t, const char *s)
{
    if (t->markdown)
        arw__text_printf(t->b, s[0] ? " %s |" : "%s |", s);
    else
        arw__text_printf(t->b, "<td class=\"n\">%s</td>", s);
}

void arw__rtab_code(const arw__rtab *t, const char *field, long req, const char *s)
{
    if (t->markdown)
        arw__text_printf(t->b, " `%s` |", s);
    else
        arw__text_printf(t->b, "<td><code data-field=\"%s\" data-req=\"%ld\">%s</code></td>", field,
                         req, s);
}
