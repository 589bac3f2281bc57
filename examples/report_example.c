/*
 * report_example.c - embed arwalloc: allocate the gyros of a mission
 * profile and write the requirement report the CLI writes (report.html,
 * report.md, sigma.csv, result.json) into the current directory, then read
 * result.json back and rebuild the report from it.
 * Uses only the public API (<arwalloc/arwalloc.h>).
 *
 *   report_example PROFILE.json
 */
#define _XOPEN_SOURCE 700 /* realpath */

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <arwalloc/arwalloc.h>

/* The whole file, NUL-terminated (NULL on failure). */
static char *read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    size_t got;
    while (buf && (got = fread(buf + n, 1, cap - n - 1, f)) > 0) {
        n += got;
        if (n + 1 == cap) {
            char *g = realloc(buf, 2 * cap);
            if (!g) {
                free(buf);
                buf = NULL;
            }
            buf = g;
            cap *= 2;
        }
    }
    fclose(f);
    if (buf) {
        buf[n] = '\0';
        *len = n;
    }
    return buf;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: report_example PROFILE.json\n");
        return 2;
    }
    int rc = 1;
    char err[512];
    size_t len = 0;
    char *text = read_file(argv[1], &len);
    arw_mission *m = NULL;
    arw_requirements *reqs = NULL;
    arw_cost_model *cost = NULL;
    arw_allocator *a = arw_allocator_create();
    arw_report_files *files = NULL, *again = NULL;
    arw_result *result = NULL;
    if (!text || !a) {
        fprintf(stderr, "report_example: cannot read %s\n", argv[1]);
        goto cleanup;
    }
    if (arw_mission_parse(text, len, argv[1], NULL, &m, err, sizeof err) != ARW_OK ||
        arw_requirements_parse_mission(m, argv[1], &reqs, err, sizeof err) != ARW_OK) {
        fprintf(stderr, "report_example: %s\n", err);
        goto cleanup;
    }
    const char *cost_json = arw_mission_cost_json(m);
    if (!cost_json ||
        arw_cost_parse(cost_json, strlen(cost_json), argv[1], &cost, err, sizeof err) != ARW_OK) {
        fprintf(stderr, "report_example: %s\n", cost_json ? err : "the profile has no cost");
        goto cleanup;
    }
    arw_earth earth = arw_mission_earth(m);
    if (arw_allocator_add_mission(a, &earth, arw_mission_latitude_rad(m), arw_mission_history(m),
                                  reqs) != ARW_OK ||
        arw_allocator_set_cost(a, cost) != ARW_OK || arw_allocator_run(a) != ARW_OK) {
        fprintf(stderr, "report_example: %s\n", arw_allocator_errmsg(a));
        goto cleanup;
    }
    /* as the CLI records it: the profile's directory, absolute (it resolves a
     * relative "samples_csv" when the report is rebuilt) */
    char dir[PATH_MAX];
    if (!realpath(argv[1], dir)) {
        fprintf(stderr, "report_example: cannot resolve %s\n", argv[1]);
        goto cleanup;
    }
    *strrchr(dir, '/') = '\0';
    arw_report_input profile = {argv[1], text, len, dir[0] ? dir : "/"};
    arw_report_inputs in = {1, &profile, NULL, NULL};
    if (arw_report_files_create(a, &in, 10.0, &files, err, sizeof err) != ARW_OK) {
        fprintf(stderr, "report_example: %s\n", err);
        goto cleanup;
    }
    for (size_t i = 0; i < ARW_REPORT_FILE_COUNT; i++) {
        const char *name = arw_report_file_name(i);
        size_t n = 0;
        const char *t = arw_report_files_text(files, name, &n);
        FILE *f = fopen(name, "wb");
        if (!t || !f || fwrite(t, 1, n, f) != n || fclose(f) != 0) {
            fprintf(stderr, "report_example: cannot write %s\n", name);
            goto cleanup;
        }
        printf("%s: %zu bytes\n", name, n);
    }
    /* result.json read back: the same report again */
    size_t rn = 0;
    const char *rj = arw_report_files_text(files, "result.json", &rn);
    if (arw_result_parse(rj, rn, "result.json", &result, err, sizeof err) != ARW_OK ||
        arw_report_files_from_result(result, &again, err, sizeof err) != ARW_OK) {
        fprintf(stderr, "report_example: %s\n", err);
        goto cleanup;
    }
    for (size_t i = 0; i < ARW_REPORT_FILE_COUNT; i++) {
        size_t n1 = 0, n2 = 0;
        const char *t1 = arw_report_files_text(files, arw_report_file_name(i), &n1);
        const char *t2 = arw_report_files_text(again, arw_report_file_name(i), &n2);
        if (n1 != n2 || memcmp(t1, t2, n1) != 0) {
            fprintf(stderr, "report_example: %s differs when rebuilt\n", arw_report_file_name(i));
            goto cleanup;
        }
    }
    printf("rebuilt from result.json: the same %d files; cost %.6g\n", ARW_REPORT_FILE_COUNT,
           arw_result_cost(result));
    rc = 0;
cleanup:
    arw_report_files_destroy(again);
    arw_report_files_destroy(files);
    arw_result_destroy(result);
    arw_allocator_destroy(a);
    arw_cost_destroy(cost);
    arw_requirements_destroy(reqs);
    arw_mission_destroy(m);
    free(text);
    return rc;
}
