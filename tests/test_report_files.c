/* test_report_files.c - the report files through the public API
 * (arwalloc/report_files.h), linked against the shared library.
 *
 * Usage: test_report_files ARWALLOC SOURCE_DIR
 *
 * For three allocations (a bundled profile; two profiles with a
 * requirements file, a power-law cost file and another design margin; a
 * catalog cost file), the CLI writes a report ('arwalloc allocate ...
 * --output-dir D', run here) and the library makes one from its own
 * allocator and the same inputs: the four texts must be D's files byte for
 * byte.  The result.json read back (arw_result_parse) gives the same four
 * texts again (arw_report_files_from_result) and its accessors the
 * allocator's values.  Bad inputs get one-line messages naming the field. */
#define _XOPEN_SOURCE 700 /* mkdtemp, realpath */
#include <limits.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include <arwalloc/arwalloc.h>
#include <arwalloc/report_files.h>

static const char *cli, *src;
static char scratch[64];

/* The whole file (NUL-terminated), or NULL. */
static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 1 << 16, n = 0;
    char *b = malloc(cap + 1);
    for (size_t got; b && (got = fread(b + n, 1, cap - n, f)) > 0;) {
        n += got;
        if (n == cap) {
            char *g = realloc(b, 2 * cap + 1);
            if (!g)
                free(b);
            b = g;
            cap *= 2;
        }
    }
    fclose(f);
    if (b) {
        b[n] = '\0';
        *len = n;
    }
    return b;
}

static void spit(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fputs(text, f) >= 0, 1);
    assert_int_equal(fclose(f), 0);
}

/* "SCRATCH/name" */
static const char *in_scratch(char buf[PATH_MAX], const char *name)
{
    if (snprintf(buf, PATH_MAX, "%s/%s", scratch, name) >= PATH_MAX)
        fail_msg("path too long: %s/%s", scratch, name);
    return buf;
}

/* ---- one allocation, by the CLI and by the library ---- */

typedef struct allocation {
    const char *dir;                 /* the CLI's report, in scratch */
    const char *profiles[2];         /* paths as given */
    size_t n;
    const char *requirements, *cost; /* files in scratch, or NULL */
    double margin_percent;
} allocation;

/* The inputs as given, read as the CLI reads them: each profile's text and
 * absolute directory. */
typedef struct inputs {
    arw_report_input p[2], req, cost;
    char *text[4];
    char *dir[2];
    arw_report_inputs in;
} inputs;

static void inputs_read(const allocation *c, inputs *g)
{
    memset(g, 0, sizeof *g);
    for (size_t i = 0; i < c->n; i++) {
        size_t len = 0;
        g->text[i] = slurp(c->profiles[i], &len);
        assert_non_null(g->text[i]);
        char d[PATH_MAX];
        snprintf(d, sizeof d, "%s", c->profiles[i]);
        *strrchr(d, '/') = '\0';
        g->dir[i] = realpath(d, NULL);
        assert_non_null(g->dir[i]);
        g->p[i] = (arw_report_input){c->profiles[i], g->text[i], len, g->dir[i]};
    }
    const char *files[2] = {c->requirements, c->cost};
    arw_report_input *slot[2] = {&g->req, &g->cost};
    for (int j = 0; j < 2; j++) {
        if (!files[j])
            continue;
        size_t len = 0;
        g->text[2 + j] = slurp(files[j], &len);
        assert_non_null(g->text[2 + j]);
        *slot[j] = (arw_report_input){files[j], g->text[2 + j], len, NULL};
    }
    g->in = (arw_report_inputs){c->n, g->p, c->requirements ? &g->req : NULL,
                                c->cost ? &g->cost : NULL};
}

static void inputs_free(inputs *g)
{
    for (int i = 0; i < 4; i++)
        free(g->text[i]);
    for (int i = 0; i < 2; i++)
        free(g->dir[i]);
}

/* The allocator of c's inputs, through the public readers, run. */
static arw_allocator *allocate(const allocation *c, const inputs *g)
{
    char err[512];
    arw_allocator *a = arw_allocator_create();
    assert_non_null(a);
    arw_requirements *shared = NULL;
    if (c->requirements)
        assert_int_equal(arw_requirements_parse(g->req.text, g->req.len_bytes, g->req.label, 0.0,
                                                &shared, err, sizeof err),
                         ARW_OK);
    arw_mission *m[2] = {NULL, NULL};
    for (size_t i = 0; i < c->n; i++) {
        assert_int_equal(arw_mission_load(c->profiles[i], &m[i], err, sizeof err), ARW_OK);
        arw_requirements *own = NULL;
        if (!shared)
            assert_int_equal(arw_requirements_parse_mission(m[i], c->profiles[i], &own, err,
                                                            sizeof err),
                             ARW_OK);
        arw_earth e = arw_mission_earth(m[i]);
        assert_int_equal(arw_allocator_add_mission(a, &e, arw_mission_latitude_rad(m[i]),
                                                   arw_mission_history(m[i]), shared ? shared : own),
                         ARW_OK);
        arw_requirements_destroy(own);
    }
    arw_cost_model *cost = NULL;
    if (c->cost) {
        assert_int_equal(arw_cost_parse(g->cost.text, g->cost.len_bytes, g->cost.label, &cost, err,
                                        sizeof err),
                         ARW_OK);
    } else {
        const char *cj = arw_mission_cost_json(m[0]);
        assert_non_null(cj);
        assert_int_equal(arw_cost_parse(cj, strlen(cj), c->profiles[0], &cost, err, sizeof err),
                         ARW_OK);
    }
    assert_int_equal(arw_allocator_set_cost(a, cost), ARW_OK);
    assert_int_equal(arw_allocator_run(a), ARW_OK);
    arw_cost_destroy(cost);
    arw_requirements_destroy(shared);
    for (size_t i = 0; i < c->n; i++)
        arw_mission_destroy(m[i]);
    return a;
}

/* 'arwalloc allocate ... --output-dir DIR' in scratch. */
static void run_cli(const allocation *c)
{
    char cmd[4 * PATH_MAX], margin[32];
    snprintf(margin, sizeof margin, "%.17g", c->margin_percent);
    int n = snprintf(cmd, sizeof cmd, "cd '%s' && '%s' allocate", scratch, cli);
    for (size_t i = 0; i < c->n; i++)
        n += snprintf(cmd + n, sizeof cmd - (size_t)n, " '%s'", c->profiles[i]);
    if (c->requirements)
        n += snprintf(cmd + n, sizeof cmd - (size_t)n, " --requirements '%s'", c->requirements);
    if (c->cost)
        n += snprintf(cmd + n, sizeof cmd - (size_t)n, " --cost '%s'", c->cost);
    snprintf(cmd + n, sizeof cmd - (size_t)n, " --margin-percent %s --output-dir '%s' >/dev/null",
             margin, c->dir);
    assert_int_equal(system(cmd), 0);
}

/* f's four texts are the files of the CLI's report. */
static void same_as_cli(const arw_report_files *f, const allocation *c, const char *what)
{
    for (size_t i = 0; i < ARW_REPORT_FILE_COUNT; i++) {
        const char *name = arw_report_file_name(i);
        char path[PATH_MAX], sub[PATH_MAX];
        snprintf(sub, sizeof sub, "%s/%s", c->dir, name);
        size_t want_len = 0, len = 0;
        char *want = slurp(in_scratch(path, sub), &want_len);
        assert_non_null(want);
        const char *text = arw_report_files_text(f, name, &len);
        assert_non_null(text);
        if (len != want_len || memcmp(text, want, len) != 0 || text[len] != '\0') {
            size_t k = 0;
            while (k < len && k < want_len && text[k] == want[k])
                k++;
            fail_msg("%s: %s of %s differs from the CLI's at byte %zu (%zu and %zu bytes)", what,
                     name, c->dir, k, len, want_len);
        }
        free(want);
    }
}

static void same_texts(const arw_report_files *a, const arw_report_files *b, const char *what)
{
    for (size_t i = 0; i < ARW_REPORT_FILE_COUNT; i++) {
        const char *name = arw_report_file_name(i);
        size_t la = 0, lb = 0;
        const char *ta = arw_report_files_text(a, name, &la), *tb = arw_report_files_text(b, name, &lb);
        assert_non_null(ta);
        assert_non_null(tb);
        if (la != lb || memcmp(ta, tb, la) != 0)
            fail_msg("%s: %s differs", what, name);
    }
}

/* The accessors of r against allocator a. */
static void accessors(const arw_result *r, const arw_allocator *a, const allocation *c)
{
    assert_string_equal(arw_result_label(r), "result.json");
    assert_string_equal(arw_result_version(r), arw_version());
    assert_string_equal(arw_result_model(r), "closed");
    assert_int_equal(arw_result_feasible(r), arw_allocator_feasible(a));
    assert_true(arw_result_cost(r) == arw_allocator_cost(a));
    double k[3], deg[3];
    arw_allocator_arw(a, k);
    arw_result_arw_deg_per_sqrt_h(r, deg);
    for (int i = 0; i < 3; i++)
        assert_true(deg[i] == k[i] / ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S);
    double margin = -1.0, stated[3];
    assert_int_equal(arw_result_specification(r, &margin, stated), ARW_OK);
    for (int i = 0; i < 3; i++)
        assert_true(stated[i] > 0.0 && stated[i] <= deg[i]);
    size_t n = arw_result_requirement_count(r);
    assert_int_equal(n, arw_allocator_requirement_count(a));
    for (size_t j = 0; j < n; j++) {
        arw_result_row w;
        arw_alloc_requirement q;
        assert_int_equal(arw_result_requirement(r, j, &w), ARW_OK);
        assert_int_equal(arw_allocator_requirement(a, j, &q), ARW_OK);
        assert_true(w.margin_percent == q.margin_percent);
        assert_true(w.worst_time_h == q.worst_time_s / ARW_HOUR_S);
        assert_int_equal(w.binding, q.binding != 0);
        assert_true(fabs(w.predicted_value / w.limit_value - q.predicted_si / q.limit_si) <= 1e-15);
        assert_true(!isnan(w.stated_value) && !isnan(w.stated_margin_percent));
        assert_true(isnan(w.best_value));
        assert_true(w.id[0] && w.profile[0] && w.quantity[0] && w.statistic[0] && w.limit_unit[0]);
    }
    arw_result_row w;
    assert_int_equal(arw_result_requirement(r, n, &w), ARW_ERR_OUT_OF_RANGE);
    arw_report_inputs in;
    arw_result_inputs(r, &in);
    assert_int_equal(in.profile_count, c->n);
    assert_true((in.requirements != NULL) == (c->requirements != NULL));
    assert_true((in.cost != NULL) == (c->cost != NULL));
    for (size_t i = 0; i < c->n; i++)
        assert_string_equal(in.profiles[i].label, c->profiles[i]);
}

/* The CLI's report and the library's, then the result.json read back. */
static void check_allocation(const allocation *c)
{
    char err[512];
    run_cli(c);
    inputs g;
    inputs_read(c, &g);
    arw_allocator *a = allocate(c, &g);
    arw_report_files *f = NULL;
    arw_status st = arw_report_files_create(a, &g.in, c->margin_percent, &f, err, sizeof err);
    if (st != ARW_OK)
        fail_msg("arw_report_files_create: %s", err);
    same_as_cli(f, c, "arw_report_files_create");

    size_t len = 0;
    const char *json = arw_report_files_text(f, "result.json", &len);
    arw_result *r = NULL;
    st = arw_result_parse(json, len, "result.json", &r, err, sizeof err);
    if (st != ARW_OK)
        fail_msg("arw_result_parse: %s", err);
    accessors(r, a, c);
    arw_report_files *again = NULL;
    st = arw_report_files_from_result(r, &again, err, sizeof err);
    if (st != ARW_OK)
        fail_msg("arw_report_files_from_result: %s", err);
    same_texts(f, again, "parse and rebuild");
    /* the embedded inputs as the accessor gives them make the same report */
    arw_report_inputs in;
    arw_result_inputs(r, &in);
    arw_report_files *third = NULL;
    assert_int_equal(arw_report_files_create(a, &in, c->margin_percent, &third, err, sizeof err),
                     ARW_OK);
    same_texts(f, third, "from the embedded inputs");
    arw_report_files_destroy(third);
    arw_report_files_destroy(again);
    arw_result_destroy(r);
    arw_report_files_destroy(f);
    arw_allocator_destroy(a);
    inputs_free(&g);
}

static char default_profile[PATH_MAX], equator_profile[PATH_MAX];

static void test_bundled_profile(void **state)
{
    (void)state;
    allocation c = {"rep_default", {default_profile}, 1, NULL, NULL, 10.0};
    check_allocation(&c);
}

static void test_two_profiles_files_margin(void **state)
{
    (void)state;
    char reqs[PATH_MAX], cost[PATH_MAX];
    spit(in_scratch(reqs, "reqs.json"),
         "{\"requirements\": [\n"
         "  {\"id\": \"cep\", \"quantity\": \"position_horizontal\", \"statistic\": \"cep\", "
         "\"limit_nmi\": 1, \"window_h\": [0, 8]},\n"
         "  {\"quantity\": \"heading\", \"limit_arcmin\": 1.2, \"at_h\": [4, 8]}]}\n");
    spit(in_scratch(cost, "cost.json"),
         "{\"model\": \"power\", \"reference_arw_deg_per_sqrt_h\": 0.01, \"reference_cost\": 1, "
         "\"exponent\": 1}\n");
    allocation c = {"rep_two", {default_profile, equator_profile}, 2, reqs, cost, 25.0};
    check_allocation(&c);
}

static void test_catalog_cost(void **state)
{
    (void)state;
    char cost[PATH_MAX];
    spit(in_scratch(cost, "catalog.json"),
         "{\"model\": \"catalog\", \"grades\": [\n"
         "  {\"name\": \"A\", \"arw_deg_per_sqrt_h\": 0.001, \"cost\": 100},\n"
         "  {\"name\": \"B\", \"arw_deg_per_sqrt_h\": 0.003, \"cost\": 40},\n"
         "  {\"name\": \"C\", \"arw_deg_per_sqrt_h\": 0.01, \"cost\": 10}]}\n");
    allocation c = {"rep_catalog", {default_profile}, 1, NULL, cost, 10.0};
    check_allocation(&c);
}

/* ---- one-line errors ---- */

/* err is one line that holds each of the pieces. */
static void one_line(const char *err, const char *piece1, const char *piece2)
{
    if (strchr(err, '\n') || !err[0] || !strstr(err, piece1) || (piece2 && !strstr(err, piece2)))
        fail_msg("message '%s' is not one line with '%s'%s%s", err, piece1, piece2 ? " and " : "",
                 piece2 ? piece2 : "");
}

/* result.json of the default mission (the CLI's, from test_bundled_profile
 * or written now). */
static char *default_result(size_t *len)
{
    char path[PATH_MAX];
    char *t = slurp(in_scratch(path, "rep_default/result.json"), len);
    if (!t) {
        allocation c = {"rep_default", {default_profile}, 1, NULL, NULL, 10.0};
        run_cli(&c);
        t = slurp(path, len);
    }
    assert_non_null(t);
    return t;
}

/* text with the first from replaced by to (a new string). */
static char *replaced(const char *text, const char *from, const char *to)
{
    const char *at = strstr(text, from);
    assert_non_null(at);
    size_t n = strlen(text) - strlen(from) + strlen(to);
    char *s = malloc(n + 1);
    assert_non_null(s);
    size_t head = (size_t)(at - text);
    memcpy(s, text, head);
    strcpy(s + head, to);
    strcat(s, at + strlen(from));
    return s;
}

static void parse_fails(const char *text, const char *piece1, const char *piece2)
{
    char err[512] = "";
    arw_result *r = (arw_result *)1;
    assert_int_equal(arw_result_parse(text, strlen(text), "r.json", &r, err, sizeof err),
                     ARW_ERR_INVALID_ARGUMENT);
    assert_null(r);
    one_line(err, piece1, piece2);
}

static void test_bad_result(void **state)
{
    (void)state;
    size_t len = 0;
    char *good = default_result(&len);
    parse_fails("{\"feasible\": true,\n  \"model\": }\n", "r.json:2:12: malformed JSON", NULL);
    parse_fails("[1, 2]", "r.json: $: not an object", NULL);
    char *t = replaced(good, "\"cost\":\t", "\"cost\":\t\"x\", \"was\": ");
    parse_fails(t, "r.json: $: \"cost\" is not a number", NULL);
    free(t);
    t = replaced(good, "\"optimality\":", "\"optimality_was\":");
    parse_fails(t, "r.json: $: missing member \"optimality\"", NULL);
    free(t);
    t = replaced(good, "\"sha256\":\t\"", "\"sha256\":\t\"0");
    parse_fails(t, "r.json: $.inputs.profiles[0]: sha256 '0", "does not match the embedded text");
    free(t);

    /* well-formed, but not what the embedded inputs give */
    char err[512] = "";
    arw_result *r = NULL;
    t = replaced(good, "\"limit\":\t0.5,", "\"limit\":\t0.55,");
    assert_int_equal(arw_result_parse(t, strlen(t), "r.json", &r, err, sizeof err), ARW_OK);
    arw_report_files *f = (arw_report_files *)1;
    assert_int_equal(arw_report_files_from_result(r, &f, err, sizeof err), ARW_ERR_INVALID_ARGUMENT);
    assert_null(f);
    one_line(err, "r.json: $.requirements[0].limit: 0.55 is not what the embedded inputs give (0.5)",
             NULL);
    arw_result_destroy(r);
    free(t);
    t = replaced(good, "\"binding\":\ttrue", "\"binding\":\tfalse");
    assert_int_equal(arw_result_parse(t, strlen(t), "r.json", &r, err, sizeof err), ARW_OK);
    assert_int_equal(arw_report_files_from_result(r, &f, err, sizeof err), ARW_ERR_INVALID_ARGUMENT);
    one_line(err, "r.json: $.requirements[", "].binding: false is not what the embedded inputs give (true)");
    arw_result_destroy(r);
    free(t);
    free(good);
}

static void test_bad_create(void **state)
{
    (void)state;
    char err[512] = "";
    allocation c = {"unused", {default_profile}, 1, NULL, NULL, 10.0};
    inputs g;
    inputs_read(&c, &g);
    arw_allocator *a = allocate(&c, &g);
    arw_report_files *f = (arw_report_files *)1;
    assert_int_equal(arw_report_files_create(a, &g.in, 100.0, &f, err, sizeof err),
                     ARW_ERR_INVALID_ARGUMENT);
    assert_null(f);
    one_line(err, "design_margin_percent: 100 is out of range (allowed: 0 <= m < 100 %)", NULL);
    assert_int_equal(arw_report_files_create(a, NULL, 10.0, &f, err, sizeof err),
                     ARW_ERR_INVALID_ARGUMENT);
    one_line(err, "in: NULL", NULL);

    /* an allocator that has not run */
    arw_allocator *idle = arw_allocator_create();
    assert_int_equal(arw_report_files_create(idle, &g.in, 10.0, &f, err, sizeof err),
                     ARW_ERR_INVALID_ARGUMENT);
    one_line(err, "the allocator has not run", NULL);
    arw_allocator_destroy(idle);

    /* inputs that are not the allocator's: two profiles for one mission */
    arw_report_input two[2] = {g.p[0], g.p[0]};
    arw_report_inputs in2 = {2, two, NULL, NULL};
    assert_int_equal(arw_report_files_create(a, &in2, 10.0, &f, err, sizeof err),
                     ARW_ERR_INVALID_ARGUMENT);
    one_line(err, "the allocator has 3 requirements, but the inputs hold 6", NULL);

    /* a profile that does not parse, one with a NUL byte */
    arw_report_input bad = {"bad.json", "{\"latitude_deg\": 95}", 20, NULL};
    arw_report_inputs in3 = {1, &bad, NULL, NULL};
    assert_int_equal(arw_report_files_create(a, &in3, 10.0, &f, err, sizeof err),
                     ARW_ERR_INVALID_ARGUMENT);
    one_line(err, "bad.json: $.", NULL);
    arw_report_input nul = {"nul.json", "{\"a\": 1}\0x", 10, NULL};
    arw_report_inputs in4 = {1, &nul, NULL, NULL};
    assert_int_equal(arw_report_files_create(a, &in4, 10.0, &f, err, sizeof err),
                     ARW_ERR_INVALID_ARGUMENT);
    one_line(err, "profiles[0] (nul.json): a NUL byte at offset 8 (allowed: JSON text)", NULL);

    assert_null(arw_report_file_name(ARW_REPORT_FILE_COUNT));
    assert_string_equal(arw_report_file_name(0), "result.json");
    assert_string_equal(arw_report_file_name(3), "report.html");
    assert_int_equal(arw_report_files_create(a, &g.in, 10.0, &f, err, sizeof err), ARW_OK);
    assert_null(arw_report_files_text(f, "notes.txt", NULL));
    assert_non_null(arw_report_files_text(f, "sigma.csv", NULL));
    arw_report_files_destroy(f);
    arw_report_files_destroy(NULL);
    arw_result_destroy(NULL);
    arw_allocator_destroy(a);
    inputs_free(&g);
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: test_report_files ARWALLOC SOURCE_DIR\n");
        return 2;
    }
    cli = argv[1];
    src = argv[2];
    snprintf(default_profile, sizeof default_profile, "%s/mission_profiles/default.json", src);
    snprintf(equator_profile, sizeof equator_profile, "%s/mission_profiles/equator.json", src);
    snprintf(scratch, sizeof scratch, "/tmp/arw_report_files.XXXXXX");
    if (!mkdtemp(scratch)) {
        perror("mkdtemp");
        return 1;
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bundled_profile),
        cmocka_unit_test(test_two_profiles_files_margin),
        cmocka_unit_test(test_catalog_cost),
        cmocka_unit_test(test_bad_result),
        cmocka_unit_test(test_bad_create),
    };
    int failed = cmocka_run_group_tests(tests, NULL, NULL);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", scratch);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", scratch);
    return failed;
}
