/*
 * cli/validate_cmd.c - 'arwalloc validate': Monte Carlo on a strapdown
 * mechanisation against the fast model, and the paper's Fig. 1-3.
 *
 * parse options -> run an arw_montecarlo (progress bar on a terminal,
 * Ctrl-C stops it cleanly) -> the model's sigma at the same times from an
 * arw_predictor -> a table, CSV or JSON report, and SVG plots.  Units are
 * converted here, at the edge.
 */
#define _POSIX_C_SOURCE 200809L /* isatty, fileno */

#include <float.h>
#include <math.h>
#include <time.h>
#include <signal.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <sys/stat.h>
#include <unistd.h>

#include <arwalloc/arwalloc.h>

#include "cli/args.h"
#include "cli/cli.h"
#include "cli/mission_opts.h"
#include "out/json_out.h"
#include "out/validate_out.h"
#include "out/svg.h"

#define PREFIX CLI_PROGRAM " validate"

enum validate_option {
    OPT_RUNS = CLI_MISSION_OPT_COUNT, /* after the mission options */
    OPT_SEED,
    OPT_THREADS,
    OPT_IMU_RATE,
    OPT_PAPER,
    OPT_PLOT_DIR,
    OPT_FORMAT,
    OPT_OUTPUT,
    OPT_FORCE,
    OPT_HELP,
    OPT_COUNT
};

#define DEFAULT_RUNS 200
#define PAPER_RUNS 100
#define PAPER_HOURS 10
#define DEFAULT_SEED 1
#define DEFAULT_IMU_RATE_HZ 20
#define DEFAULT_DURATION_H CLI_MISSION_DEFAULT_DURATION_H
#define DEFAULT_STEP_MIN CLI_MISSION_DEFAULT_STEP_MIN
#define CONFIDENCE 0.99
#define MAX_SEED 9007199254740991.0 /* 2^53 - 1: exact in JSON readers */
#define STR_(x) #x
#define STR(x) STR_(x)

static const cli_option_spec specs[OPT_COUNT] = {
    CLI_MISSION_SPECS("0 <= time <= 100000 h, non-decreasing"),
    [OPT_RUNS] = {"--runs", NULL, true, "a whole number of runs from 1 to 1000000"},
    [OPT_SEED] = {"--seed", NULL, true, "a whole number from 0 to 9007199254740991"},
    [OPT_THREADS] = {"--threads", NULL, true, "a whole number from 0 (automatic) to 1024"},
    [OPT_IMU_RATE] = {"--imu-rate-hz", NULL, true, "1 to 10000 Hz"},
    [OPT_PAPER] = {"--paper", NULL, false, NULL},
    [OPT_PLOT_DIR] = {"--plot-dir", NULL, true,
                      "a directory, or a new one in an existing directory"},
    [OPT_FORMAT] = {"--format", NULL, true, "table, csv, json"},
    [OPT_OUTPUT] = {"-o", "--output", true, "a file name"},
    [OPT_FORCE] = {"--force", NULL, false, NULL},
    [OPT_HELP] = {"--help", "-h", false, NULL},
};

static const cli_mission_rules rules = {
    .max_grid_steps = 100000,
    .enu_excludes_attitude = false,
    .times_non_decreasing = true,
};

static const cli_range RANGE_RUNS = {1.0, ARW_MC_MAX_RUNS, false};
static const cli_range RANGE_SEED = {0.0, MAX_SEED, false};
static const cli_range RANGE_THREADS = {0.0, 1024.0, false};
static const cli_range RANGE_RATE = {1.0, 10000.0, false};

typedef struct validate_options {
    bool help, paper;
    bool given[OPT_COUNT]; /* the command's own options (the mission's: m.given) */
    cli_mission_opts m;    /* profile, latitude, times, gyros, attitude, model */
    double runs, seed, threads, imu_rate_hz;
    cli_format format;
    const char *output_path;
    const char *plot_dir;
    bool plot_dir_new; /* to be made when the plots are written */
    bool force;
} validate_options;

static void print_usage(FILE *f)
{
    fputs("Usage: arwalloc validate [PROFILE.json] [options]\n"
          "       arwalloc validate --paper [--plot-dir DIR] [options]\n"
          "\n"
          "Check the fast model on a mission by Monte Carlo: N runs of a strapdown\n"
          "mechanisation (ENU, vertical channel held, perfect alignment) on the ideal\n"
          "IMU of a vehicle at rest that follows the mission's attitude history, with\n"
          "gyro angle random walk added.  Reports the 1-sigma errors estimated from\n"
          "the runs with their 99 % chi-square band, the model's sigma, and the\n"
          "fraction of (time, output) points where the model lies inside the band.\n"
          "Profiles and the mission options are as for 'arwalloc predict'.\n"
          "\n"
          "Options (each also as --option=value):\n"
          "  --latitude-deg L        latitude, -89 to 89 deg (default " STR(ARW_PAPER_LATITUDE_DEG) ")\n"
          "  --times-h T1,T2,...     report times in h (>= 0, non-decreasing)\n"
          "  --duration-h T          report grid 0, S, 2S, ... up to T h (default "
          STR(DEFAULT_DURATION_H) ")\n"
          "  --step-min S            grid step in min (default " STR(DEFAULT_STEP_MIN) ")\n"
          "  --arw KX,KY,KZ          body-axis gyro ARW, deg/sqrt(h) (default "
          STR(ARW_PAPER_ARW_DEG_PER_SQRT_H) " each)\n"
          "  --arw-enu KE,KN,KU      noise in the east, north, up directions instead\n"
          "                          (the paper's Eq. 17), deg/sqrt(h)\n"
          "  --heading-deg H, --pitch-deg P, --roll-deg R   constant attitude, deg\n"
          "  --model M               the model compared: closed (default), exact, paper\n"
          "  --runs N                Monte Carlo runs (default " STR(DEFAULT_RUNS) ")\n"
          "  --seed S                seed of the random streams (default " STR(DEFAULT_SEED) ")\n"
          "  --threads N             worker threads, 0 = all cores (default 0); the\n"
          "                          numbers do not depend on it\n"
          "  --imu-rate-hz F         IMU rate (default " STR(DEFAULT_IMU_RATE_HZ) " Hz)\n"
          "  --paper                 the paper's Fig. 1-3: east, north and up equivalent\n"
          "                          ARW of 0.003 deg/sqrt(h), " STR(PAPER_RUNS) " runs, "
          STR(PAPER_HOURS) " h, L = 39.9121 deg,\n"
          "                          against the complete (closed) and the paper's model\n"
          "                          (the three cases use seeds S, S+1, S+2)\n"
          "  --plot-dir DIR          write SVG plots into DIR, made if new (one per output;\n"
          "                          fig1_east_position.svg, ... with --paper)\n"
          "  --format F              table (default; sigma ratios), csv or json\n"
          "  -o, --output FILE       write the report to FILE (atomically)\n"
          "  --force                 allow replacing existing files\n"
          "  -h, --help              show this help\n"
          "\n"
          "A progress bar with the time left goes to stderr when it is a terminal,\n"
          "otherwise a line every 10 s (ARWALLOC_PROGRESS_INTERVAL_S to change it;\n"
          "none for a shorter run).  Ctrl-C stops the\n"
          "runs; the report then covers the times reached (exit status 1).\n"
          "Exit status: 0 success, 1 runtime failure or interrupted, 2 bad command line.\n",
          f);
}

static cli_exit parse_whole(int opt, const char *value, cli_range range, double *out,
                            cli_error *err)
{
    cli_exit st = cli_parse_number(&specs[opt], value, range, out, err);
    if (st == CLI_EXIT_OK && *out != floor(*out)) {
        char q[CLI_QUOTE_SIZE];
        cli_error_set(err, "%s: '%s' is not a whole number (allowed: %s)", specs[opt].name,
                      cli_quote(q, value, strlen(value)), specs[opt].allowed);
        return CLI_EXIT_USAGE;
    }
    return st;
}

static cli_exit take_option(void *ctx, int opt, const char *value, cli_error *err)
{
    validate_options *o = ctx;
    if (opt < CLI_MISSION_OPT_COUNT)
        return cli_mission_take(&o->m, opt, value, err);
    cli_exit once = cli_set_once(o->given, specs, opt, err);
    if (once != CLI_EXIT_OK)
        return once;
    char q[CLI_QUOTE_SIZE];
    const cli_option_spec *spec = &specs[opt];
    switch (opt) {
    case OPT_RUNS:
        return parse_whole(opt, value, RANGE_RUNS, &o->runs, err);
    case OPT_SEED:
        return parse_whole(opt, value, RANGE_SEED, &o->seed, err);
    case OPT_THREADS:
        return parse_whole(opt, value, RANGE_THREADS, &o->threads, err);
    case OPT_IMU_RATE:
        return cli_parse_number(spec, value, RANGE_RATE, &o->imu_rate_hz, err);
    case OPT_PAPER:
        o->paper = true;
        return CLI_EXIT_OK;
    case OPT_PLOT_DIR: {
        /* an existing directory, or a new one (made when the plots are
         * written) whose parent exists */
        struct stat st;
        int exists = value[0] != '\0' && stat(value, &st) == 0;
        int ok = exists ? S_ISDIR(st.st_mode) : value[0] != '\0' && errno == ENOENT;
        if (ok && !exists) {
            char *parent = strdup(value);
            if (!parent) {
                cli_error_set(err, "out of memory");
                return CLI_EXIT_FAILURE;
            }
            size_t len = strlen(parent);
            while (len > 1 && parent[len - 1] == '/')
                parent[--len] = '\0';
            char *slash = strrchr(parent, '/');
            const char *up = !slash ? "." : slash == parent ? "/" : (*slash = '\0', parent);
            ok = stat(up, &st) == 0 && S_ISDIR(st.st_mode);
            free(parent);
        }
        if (!ok) {
            cli_error_set(err, "%s: '%s' is not a directory (allowed: %s)", spec->name,
                          cli_quote(q, value, strlen(value)), spec->allowed);
            return CLI_EXIT_USAGE;
        }
        o->plot_dir = value;
        o->plot_dir_new = !exists;
        return CLI_EXIT_OK;
    }
    case OPT_FORMAT:
        return cli_parse_format(spec, value, true, &o->format, err);
    case OPT_OUTPUT:
        o->output_path = value;
        return CLI_EXIT_OK;
    case OPT_FORCE:
        o->force = true;
        return CLI_EXIT_OK;
    default:
        return CLI_EXIT_OK;
    }
}

static cli_exit conflict(int a, int b, const char *why, cli_error *err)
{
    cli_error_set(err, "%s conflicts with %s (%s)", specs[a].name, specs[b].name, why);
    return CLI_EXIT_USAGE;
}

static cli_exit check_conflicts(const validate_options *o, cli_error *err)
{
    if (o->given[OPT_PAPER]) {
        for (int i = 0; i < CLI_MISSION_OPT_COUNT; i++) {
            if (o->m.given[i])
                return conflict(OPT_PAPER, i, "the paper's case is fixed", err);
        }
        if (o->m.profile_path != NULL) {
            cli_error_set(err, "--paper conflicts with a profile (the paper's case is fixed)");
            return CLI_EXIT_USAGE;
        }
    }
    return cli_mission_check_conflicts(&o->m, err);
}

/* The files --plot-dir will write, so that existing ones are refused before
 * the (long) run rather than after it. */
static const char *const plot_names[ARW_JSON_QUANTITY_COUNT] = {
    "validate_position_east_m.svg",   "validate_position_north_m.svg",
    "validate_position_horizontal_m.svg", "validate_velocity_east_mps.svg",
    "validate_velocity_north_mps.svg", "validate_velocity_horizontal_mps.svg",
    "validate_heading_deg.svg",       "validate_tilt_east_deg.svg",
    "validate_tilt_north_deg.svg",
};
/* Fig. 1 east position, Fig. 2 north velocity, Fig. 3 heading */
static const char *const paper_names[3] = {"fig1_east_position.svg", "fig2_north_velocity.svg",
                                           "fig3_heading.svg"};
static const arw_json_quantity paper_quantity[3] = {ARW_JSON_POSITION_EAST,
                                                    ARW_JSON_VELOCITY_NORTH, ARW_JSON_HEADING};

static char *join_path(const char *dir, const char *name)
{
    size_t n = strlen(dir) + strlen(name) + 2;
    char *p = malloc(n);
    if (p)
        snprintf(p, n, "%s/%s", dir, name);
    return p;
}

static cli_exit check_plot_files(const validate_options *o, cli_error *err)
{
    if (!o->plot_dir || o->force)
        return CLI_EXIT_OK;
    size_t n = o->paper ? 3 : ARW_JSON_QUANTITY_COUNT;
    for (size_t i = 0; i < n; i++) {
        char *p = join_path(o->plot_dir, o->paper ? paper_names[i] : plot_names[i]);
        if (!p) {
            cli_error_set(err, "out of memory");
            return CLI_EXIT_FAILURE;
        }
        struct stat st;
        bool exists = lstat(p, &st) == 0;
        if (exists) {
            char q[CLI_QUOTE_SIZE];
            cli_error_set(err, "--plot-dir: '%s' exists (allowed: a directory without it, or "
                          "--force to replace it)", cli_quote(q, p, strlen(p)));
        }
        free(p);
        if (exists)
            return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}

static cli_exit take_profile(void *ctx, const char *value, cli_error *err)
{
    validate_options *o = ctx;
    return cli_mission_take_profile(&o->m, value, PREFIX " --help", err);
}

static const cli_parser parser = {specs, OPT_COUNT, OPT_HELP, PREFIX " --help", take_option,
                                  take_profile};

static cli_exit parse_options(int argc, char **argv, validate_options *o, cli_error *err)
{
    memset(o, 0, sizeof *o);
    cli_mission_init(&o->m, specs, &rules);
    o->runs = DEFAULT_RUNS;
    o->seed = DEFAULT_SEED;
    o->imu_rate_hz = DEFAULT_IMU_RATE_HZ;
    o->format = CLI_FORMAT_TABLE;

    cli_exit st = cli_args_parse(&parser, argc, argv, o, &o->help, err);
    if (st != CLI_EXIT_OK || o->help)
        return st;
    st = check_conflicts(o, err);
    if (st == CLI_EXIT_OK && o->paper) {
        if (!o->given[OPT_RUNS])
            o->runs = PAPER_RUNS;
        o->m.duration_h = PAPER_HOURS;
        o->m.arw_deg_per_sqrt_h[0] = ARW_PAPER_ARW_DEG_PER_SQRT_H;
    }
    if (st == CLI_EXIT_OK)
        st = cli_mission_finish(&o->m, err);
    if (st == CLI_EXIT_OK && o->runs * (double)o->m.time_count > ARW_MC_MAX_POINTS) {
        cli_error_set(err, "--runs: %.0f runs x %zu report times is too many (allowed: runs x "
                      "report times <= %.0f)", o->runs, o->m.time_count, ARW_MC_MAX_POINTS);
        st = CLI_EXIT_USAGE;
    }
    if (st == CLI_EXIT_OK)
        st = check_plot_files(o, err);
    return st;
}

/* ---- run ---- */

static volatile sig_atomic_t interrupted = 0;

static void on_sigint(int sig)
{
    (void)sig;
    interrupted = 1;
}

typedef struct progress {
    bool tty;
    const char *label;
    int last_permille;
    double start_s, last_line_s; /* CLOCK_MONOTONIC */
    double interval_s;           /* without a terminal: a line this often */
} progress;

/* Without a terminal: a line every 10 s, or every ARWALLOC_PROGRESS_INTERVAL_S
 * (a positive number of seconds) when that is set. */
static double progress_interval_s(void)
{
    const char *e = getenv("ARWALLOC_PROGRESS_INTERVAL_S");
    char *end = NULL;
    double v = e && *e ? strtod(e, &end) : 0.0;
    return e && *e && end && *end == '\0' && v > 0.0 && isfinite(v) ? v : 10.0;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* "1 h 02 min", "3 min 05 s", "12 s" */
static void eta_text(double s, char *buf, size_t size)
{
    if (!(s >= 0.0) || !isfinite(s))
        snprintf(buf, size, "?");
    else if (s >= 3600.0)
        snprintf(buf, size, "%d h %02d min", (int)(s / 3600.0), (int)fmod(s / 60.0, 60.0));
    else if (s >= 60.0)
        snprintf(buf, size, "%d min %02d s", (int)(s / 60.0), (int)fmod(s, 60.0));
    else
        snprintf(buf, size, "%d s", (int)s);
}

static int on_progress(void *user, double fraction)
{
    progress *p = user;
    int permille = (int)(fraction * 1000.0);
    double t = now_s(), elapsed = t - p->start_s;
    char eta[32];
    eta_text(fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : NAN, eta, sizeof eta);
    if (p->tty && permille != p->last_permille) {
        p->last_permille = permille;
        int filled = permille * 30 / 1000;
        char bar[31];
        for (int i = 0; i < 30; i++)
            bar[i] = i < filled ? '#' : '.';
        bar[30] = '\0';
        fprintf(stderr, "\r\033[K" PREFIX ": %s [%s] %5.1f %%, %s left", p->label, bar,
                permille / 10.0, eta);
        fflush(stderr);
    } else if (!p->tty && t - p->last_line_s >= p->interval_s && fraction < 1.0) {
        /* a batch job's log: a line every interval, none for a short run */
        p->last_line_s = t;
        fprintf(stderr, PREFIX ": %s %.1f %% done, %s left\n", p->label, 100.0 * fraction, eta);
        fflush(stderr);
    }
    return interrupted != 0;
}

static void progress_end(progress *p)
{
    if (p->tty && p->last_permille >= 0) {
        fputs("\r\033[K", stderr);
        fflush(stderr);
    }
}

/* One validation's numbers in output units. */
typedef struct result {
    size_t n;           /* times reached */
    bool completed;
    double *times_h;
    arw_json_sigma_row *mc, *lo, *hi, *model, *paper;
    double inside, paper_inside;
} result;

static void result_free(result *r)
{
    free(r->times_h);
    free(r->mc);
    free(r->lo);
    free(r->hi);
    free(r->model);
    free(r->paper);
    memset(r, 0, sizeof *r);
}

/* library output index -> report quantity, and unit factor (rad -> deg) */
static const arw_json_quantity quantity_of[ARW_MC_QUANTITY_COUNT] = {
    [ARW_OUT_POSITION_EAST] = ARW_JSON_POSITION_EAST,
    [ARW_OUT_POSITION_NORTH] = ARW_JSON_POSITION_NORTH,
    [ARW_OUT_VELOCITY_EAST] = ARW_JSON_VELOCITY_EAST,
    [ARW_OUT_VELOCITY_NORTH] = ARW_JSON_VELOCITY_NORTH,
    [ARW_OUT_HEADING] = ARW_JSON_HEADING,
    [ARW_OUT_TILT_EAST] = ARW_JSON_TILT_EAST,
    [ARW_OUT_TILT_NORTH] = ARW_JSON_TILT_NORTH,
    [ARW_MC_POSITION_HORIZONTAL] = ARW_JSON_POSITION_HORIZONTAL,
    [ARW_MC_VELOCITY_HORIZONTAL] = ARW_JSON_VELOCITY_HORIZONTAL,
};

static double unit_of(int q)
{
    return (q == ARW_OUT_HEADING || q == ARW_OUT_TILT_EAST || q == ARW_OUT_TILT_NORTH)
               ? 1.0 / ARW_DEG_TO_RAD
               : 1.0;
}

typedef struct mission_setup {
    double latitude_rad;
    arw_earth earth;
    const arw_attitude_history *history; /* NULL: level, heading 0 */
    bool navigation_axes;
    double arw_rad_per_sqrt_s[3];
} mission_setup;

/* The model's sigma at the runs' step times; library-order rows. */
static cli_exit model_sigma(const mission_setup *ms, arw_model_kind kind, const double *t_s,
                            size_t n, double (*out)[ARW_MC_QUANTITY_COUNT], cli_error *err)
{
    arw_predictor *p = arw_predictor_create();
    arw_status st = p ? ARW_OK : ARW_ERR_NO_MEMORY;
    if (st == ARW_OK)
        st = arw_predictor_set_latitude(p, ms->latitude_rad);
    if (st == ARW_OK)
        st = arw_predictor_set_earth(p, &ms->earth);
    if (st == ARW_OK)
        st = arw_predictor_set_model(p, kind);
    if (st == ARW_OK) {
        if (ms->navigation_axes)
            st = arw_predictor_set_navigation_axes(p);
        else if (ms->history)
            st = arw_predictor_set_attitude_history(p, ms->history);
    }
    if (st == ARW_OK)
        st = arw_predictor_set_times(p, t_s, n);
    if (st == ARW_OK)
        st = arw_predictor_run(p);
    for (size_t k = 0; k < n && st == ARW_OK; k++) {
        arw_errors e;
        st = arw_predictor_errors(p, k, ms->arw_rad_per_sqrt_s, &e);
        for (int m = 0; m < ARW_OUTPUT_COUNT && st == ARW_OK; m++)
            out[k][m] = arw_errors_sigma(&e, (arw_output)m);
        out[k][ARW_MC_POSITION_HORIZONTAL] = e.position_horizontal_m;
        out[k][ARW_MC_VELOCITY_HORIZONTAL] = e.velocity_horizontal_mps;
    }
    if (st != ARW_OK) {
        const char *msg = p ? arw_predictor_errmsg(p) : "";
        cli_error_set(err, "model: %s", msg[0] ? msg : arw_status_to_string(st));
    }
    arw_predictor_destroy(p);
    return st == ARW_OK ? CLI_EXIT_OK : CLI_EXIT_FAILURE;
}

static void to_report_row(const double lib[ARW_MC_QUANTITY_COUNT], arw_json_sigma_row row)
{
    for (int q = 0; q < ARW_MC_QUANTITY_COUNT; q++)
        row[quantity_of[q]] = lib[q] * unit_of(q);
}

static cli_exit run_validation(const validate_options *o, const mission_setup *ms,
                               arw_model_kind kind, bool with_paper, uint64_t seed,
                               const char *label, result *res, cli_error *err)
{
    cli_exit status = CLI_EXIT_OK;
    size_t n = o->m.time_count;
    double *t_s = malloc(n * sizeof *t_s);
    arw_mc_point *pts = malloc(n * sizeof *pts);
    double(*mod)[ARW_MC_QUANTITY_COUNT] = malloc(n * sizeof *mod);
    double(*pap)[ARW_MC_QUANTITY_COUNT] = malloc(n * sizeof *pap);
    res->times_h = malloc(n * sizeof *res->times_h);
    res->mc = malloc(n * sizeof *res->mc);
    res->lo = malloc(n * sizeof *res->lo);
    res->hi = malloc(n * sizeof *res->hi);
    res->model = malloc(n * sizeof *res->model);
    res->paper = with_paper ? malloc(n * sizeof *res->paper) : NULL;
    arw_montecarlo *mc = arw_montecarlo_create();
    if (!t_s || !pts || !mod || !pap || !res->times_h || !res->mc || !res->lo || !res->hi ||
        !res->model || (with_paper && !res->paper) || !mc) {
        cli_error_set(err, "out of memory (%zu report times)", n);
        status = CLI_EXIT_FAILURE;
        goto done;
    }
    for (size_t k = 0; k < n; k++)
        t_s[k] = o->m.times_h[k] * ARW_HOUR_S;
    double t0 = now_s();
    progress pr = {isatty(fileno(stderr)) != 0, label, -1, t0, t0, progress_interval_s()};
    arw_status st = arw_montecarlo_set_latitude(mc, ms->latitude_rad);
    if (st == ARW_OK)
        st = arw_montecarlo_set_earth(mc, &ms->earth);
    if (st == ARW_OK)
        st = arw_montecarlo_set_attitude_history(mc, ms->history);
    if (st == ARW_OK)
        st = ms->navigation_axes ? arw_montecarlo_set_navigation_noise(mc, ms->arw_rad_per_sqrt_s)
                                 : arw_montecarlo_set_gyros(mc, ms->arw_rad_per_sqrt_s);
    if (st == ARW_OK)
        st = arw_montecarlo_set_runs(mc, (size_t)o->runs, seed);
    if (st == ARW_OK)
        st = arw_montecarlo_set_threads(mc, (int)o->threads);
    if (st == ARW_OK)
        st = arw_montecarlo_set_imu_rate(mc, o->imu_rate_hz);
    if (st == ARW_OK)
        st = arw_montecarlo_set_confidence(mc, CONFIDENCE);
    if (st == ARW_OK)
        st = arw_montecarlo_set_times(mc, t_s, n);
    if (st == ARW_OK)
        st = arw_montecarlo_set_progress(mc, on_progress, &pr);
    if (st == ARW_OK)
        st = arw_montecarlo_run(mc);
    progress_end(&pr);
    if (st != ARW_OK) {
        const char *msg = arw_montecarlo_errmsg(mc);
        cli_error_set(err, "%s", msg[0] ? msg : arw_status_to_string(st));
        status = CLI_EXIT_FAILURE;
        goto done;
    }
    res->n = arw_montecarlo_time_count(mc);
    res->completed = !arw_montecarlo_cancelled(mc);
    for (size_t k = 0; k < res->n; k++) {
        (void)arw_montecarlo_point(mc, k, &pts[k]);
        t_s[k] = pts[k].time_s;
    }
    if (res->n > 0) {
        status = model_sigma(ms, kind, t_s, res->n, mod, err);
        if (status == CLI_EXIT_OK && with_paper)
            status = model_sigma(ms, ARW_MODEL_PAPER, t_s, res->n, pap, err);
        if (status != CLI_EXIT_OK)
            goto done;
    }
    res->inside = arw_mc_inside_fraction(pts, (const double(*)[ARW_MC_QUANTITY_COUNT])mod, res->n);
    res->paper_inside =
        with_paper ? arw_mc_inside_fraction(pts, (const double(*)[ARW_MC_QUANTITY_COUNT])pap, res->n)
                   : NAN;
    for (size_t k = 0; k < res->n; k++) {
        res->times_h[k] = pts[k].time_s / ARW_HOUR_S;
        to_report_row(pts[k].sigma, res->mc[k]);
        to_report_row(pts[k].lower, res->lo[k]);
        to_report_row(pts[k].upper, res->hi[k]);
        to_report_row(mod[k], res->model[k]);
        if (with_paper)
            to_report_row(pap[k], res->paper[k]);
    }
done:
    arw_montecarlo_destroy(mc);
    free(t_s);
    free(pts);
    free(mod);
    free(pap);
    return status;
}

/* ---- write ---- */

static const char *const short_labels[ARW_JSON_QUANTITY_COUNT] = {
    "pos E", "pos N", "pos horiz", "vel E", "vel N", "vel horiz", "heading", "tilt E", "tilt N",
};
static const char *const long_labels[ARW_JSON_QUANTITY_COUNT] = {
    "east position (m)",       "north position (m)",    "horizontal position (m)",
    "east velocity (m/s)",     "north velocity (m/s)",  "horizontal velocity (m/s)",
    "heading (deg)",           "east tilt (deg)",       "north tilt (deg)",
};

static void write_head(FILE *f, const validate_options *o, const char *model)
{
    const double *k = o->m.arw_deg_per_sqrt_h;
    fprintf(f, "# arwalloc %s validate: Monte Carlo on a strapdown mechanisation against the "
            "%s model\n", arw_version(), model);
    if (o->m.mission) {
        const char *name = arw_mission_name(o->m.mission);
        fprintf(f, "# profile:   %s (%s)\n", name[0] ? name : "unnamed", o->m.profile_path);
    }
    fprintf(f, "# runs:      %.0f, seed %.0f, IMU %g Hz\n", o->runs, o->seed, o->imu_rate_hz);
    fprintf(f, "# latitude:  %.10g deg\n", o->m.latitude_deg);
    if (o->paper)
        fprintf(f, "# ARW:       %.10g deg/sqrt(h), east, north, up one at a time (Eq. 17)\n",
                k[0]);
    else if (o->m.navigation_axes)
        fprintf(f, "# ARW:       east %.10g, north %.10g, up %.10g deg/sqrt(h) (Eq. 17)\n", k[0],
                k[1], k[2]);
    else
        fprintf(f, "# ARW:       x %.10g, y %.10g, z %.10g deg/sqrt(h) (body gyros)\n", k[0],
                k[1], k[2]);
    fputs("# ratio:     sigma from the runs / sigma of the model; at 99 % the band is about\n",
          f);
    fprintf(f, "#            1 -+ %.3f\n", 2.5758 / sqrt(2.0 * o->runs));
}

static void write_ratio_table(FILE *f, const result *r, const arw_json_sigma_row *model)
{
    fprintf(f, "%9s", "time [h]");
    for (size_t q = 0; q < ARW_JSON_QUANTITY_COUNT; q++)
        fprintf(f, "  %9s", short_labels[q]);
    fputc('\n', f);
    for (size_t k = 0; k < r->n; k++) {
        fprintf(f, "%9.4g", r->times_h[k]);
        for (size_t q = 0; q < ARW_JSON_QUANTITY_COUNT; q++) {
            if (r->mc[k][q] > 0.0 && model[k][q] > 0.0)
                fprintf(f, "  %9.3f", r->mc[k][q] / model[k][q]);
            else
                fprintf(f, "  %9s", "-");
        }
        fputc('\n', f);
    }
}

static void write_fraction(FILE *f, const char *model, double frac)
{
    if (isnan(frac))
        fprintf(f, "# %s model inside the 99 %% band: no points after time 0\n", model);
    else
        fprintf(f, "# %s model inside the 99 %% band at %.4f of the (time, output) points\n",
                model, frac);
}

static void write_table(FILE *f, const validate_options *o, const result *r)
{
    const char *model = arw_model_kind_name(o->m.model);
    write_head(f, o, model);
    fputs("#\n", f);
    write_ratio_table(f, r, (const arw_json_sigma_row *)r->model);
    write_fraction(f, model, r->inside);
}

static void write_paper_table(FILE *f, const validate_options *o, const result res[3])
{
    static const char *const names[3] = {"east", "north", "up"};
    write_head(f, o, "closed and the paper's");
    for (int c = 0; c < 3; c++) {
        fprintf(f, "#\n# %s equivalent ARW, against the complete (closed) model:\n", names[c]);
        write_ratio_table(f, &res[c], (const arw_json_sigma_row *)res[c].model);
        write_fraction(f, "closed", res[c].inside);
        write_fraction(f, "paper", res[c].paper_inside);
    }
}

/* case_name: the paper's noise direction as a first column, or NULL */
static void write_csv(FILE *f, const result *r, const char *case_name, bool head)
{
    static const char *const part[4] = {"mc", "lower", "upper", "model"};
    if (!head)
        goto rows;
    if (case_name)
        fputs("noise,", f);
    fputs("time_h", f);
    for (size_t q = 0; q < ARW_JSON_QUANTITY_COUNT; q++)
        for (int j = 0; j < 4; j++)
            fprintf(f, ",%s_%s", arw_json_quantity_key((arw_json_quantity)q), part[j]);
    fputc('\n', f);
rows:
    for (size_t k = 0; k < r->n; k++) {
        if (case_name)
            fprintf(f, "%s,", case_name);
        fprintf(f, "%.17g", r->times_h[k]);
        for (size_t q = 0; q < ARW_JSON_QUANTITY_COUNT; q++)
            fprintf(f, ",%.17g,%.17g,%.17g,%.17g", r->mc[k][q], r->lo[k][q], r->hi[k][q],
                    r->model[k][q]);
        fputc('\n', f);
    }
}

static arw_json_validation json_case(const result *r, const char *model)
{
    arw_json_validation v = {
        .completed = r->completed,
        .n = r->n,
        .times_h = r->times_h,
        .mc_sigma = (const arw_json_sigma_row *)r->mc,
        .mc_lower = (const arw_json_sigma_row *)r->lo,
        .mc_upper = (const arw_json_sigma_row *)r->hi,
        .model = model,
        .model_sigma = (const arw_json_sigma_row *)r->model,
        .inside_band_fraction = r->inside,
        .paper_sigma = (const arw_json_sigma_row *)r->paper,
        .paper_inside_band_fraction = r->paper_inside,
    };
    return v;
}

static cli_exit write_json(FILE *f, const validate_options *o, const result *res,
                           cli_error *err)
{
    arw_json_validation_head head = {
        .runs = (size_t)o->runs,
        .seed = (uint64_t)o->seed,
        .imu_rate_hz = o->imu_rate_hz,
        .confidence = CONFIDENCE,
        .latitude_deg = o->m.latitude_deg,
        .navigation_axes = o->m.navigation_axes,
        .arw_deg_per_sqrt_h = {o->m.arw_deg_per_sqrt_h[0], o->m.arw_deg_per_sqrt_h[1],
                               o->m.arw_deg_per_sqrt_h[2]},
    };
    char *text = NULL;
    arw_status st;
    if (o->paper) {
        arw_json_validation cases[3];
        for (int c = 0; c < 3; c++)
            cases[c] = json_case(&res[c], "closed");
        st = arw_json_validation_paper_render(&head, cases, &text);
    } else {
        arw_json_validation v = json_case(&res[0], arw_model_kind_name(o->m.model));
        st = arw_json_validation_render(&head, &v, &text);
    }
    if (st != ARW_OK) {
        cli_error_set(err, "cannot write JSON: %s", arw_status_to_string(st));
        return CLI_EXIT_FAILURE;
    }
    fputs(text, f);
    fputc('\n', f);
    arw_json_free(text);
    return CLI_EXIT_OK;
}

/* One SVG file, written atomically. */
static cli_exit write_svg(const validate_options *o, const char *name, char *svg, cli_error *err)
{
    if (!svg) {
        cli_error_set(err, "out of memory drawing %s", name);
        return CLI_EXIT_FAILURE;
    }
    char *path = join_path(o->plot_dir, name);
    cli_output out = {0};
    cli_exit st = path ? cli_output_open(&out, path, o->force, err) : CLI_EXIT_FAILURE;
    if (!path)
        cli_error_set(err, "out of memory");
    if (st == CLI_EXIT_OK) {
        fputs(svg, out.stream);
        st = cli_output_commit(&out, err);
    }
    cli_output_discard(&out);
    free(path);
    free(svg);
    return st;
}

/* Column q of rows as a contiguous array. */
static double *column(const arw_json_sigma_row *rows, size_t n, size_t q)
{
    double *c = malloc((n ? n : 1) * sizeof *c);
    for (size_t k = 0; c && k < n; k++)
        c[k] = rows[k][q];
    return c;
}

static cli_exit write_plots(const validate_options *o, const result *r, cli_error *err)
{
    cli_exit status = CLI_EXIT_OK;
    const char *model = arw_model_kind_name(o->m.model);
    char mc_label[64], model_label[64], title[160];
    snprintf(mc_label, sizeof mc_label, "Monte Carlo, %.0f runs (99 %% band)", o->runs);
    snprintf(model_label, sizeof model_label, "%s model", model);
    for (size_t q = 0; q < ARW_JSON_QUANTITY_COUNT && status == CLI_EXIT_OK; q++) {
        double *y = column((const arw_json_sigma_row *)r->mc, r->n, q);
        double *lo = column((const arw_json_sigma_row *)r->lo, r->n, q);
        double *hi = column((const arw_json_sigma_row *)r->hi, r->n, q);
        double *m = column((const arw_json_sigma_row *)r->model, r->n, q);
        if (!y || !lo || !hi || !m) {
            cli_error_set(err, "out of memory");
            status = CLI_EXIT_FAILURE;
        } else {
            arw__svg_series s[2] = {
                {mc_label, r->times_h, y, r->n, lo, hi, ARW__SVG_POINTS, 0},
                {model_label, r->times_h, m, r->n, NULL, NULL, ARW__SVG_SOLID, 1},
            };
            snprintf(title, sizeof title, "1-sigma %s error: Monte Carlo against the %s model",
                     long_labels[q], model);
            arw__svg_plot p = {title, "time (h)", long_labels[q], 0, 0, s, 2, NULL, 0, true, false};
            status = write_svg(o, plot_names[q], arw__svg_render_plot(&p), err);
        }
        free(y);
        free(lo);
        free(hi);
        free(m);
    }
    return status;
}

static cli_exit write_paper_plots(const validate_options *o, const result res[3], cli_error *err)
{
    static const char *const names[3] = {"east", "north", "up"};
    static const char *const fig_title[3] = {
        "Fig. 1: 1-sigma east position error due to east / north / up ARW",
        "Fig. 2: 1-sigma north velocity error due to east / north / up ARW",
        "Fig. 3: 1-sigma heading error due to east / north / up ARW"};
    cli_exit status = CLI_EXIT_OK;
    for (int fig = 0; fig < 3 && status == CLI_EXIT_OK; fig++) {
        size_t q = paper_quantity[fig];
        double *cols[3][4] = {{NULL}};
        char labels[3][3][64];
        arw__svg_series s[9];
        bool ok = true;
        for (int c = 0; c < 3; c++) {
            const result *r = &res[c];
            cols[c][0] = column((const arw_json_sigma_row *)r->mc, r->n, q);
            cols[c][1] = column((const arw_json_sigma_row *)r->lo, r->n, q);
            cols[c][2] = column((const arw_json_sigma_row *)r->hi, r->n, q);
            cols[c][3] = column((const arw_json_sigma_row *)r->model, r->n, q);
            ok = ok && cols[c][0] && cols[c][1] && cols[c][2] && cols[c][3];
            snprintf(labels[c][0], 64, "%s: Monte Carlo, 99 %% band", names[c]);
            snprintf(labels[c][1], 64, "%s: complete model", names[c]);
            snprintf(labels[c][2], 64, "%s: paper's Eq. 15", names[c]);
        }
        double *pcols[3] = {NULL, NULL, NULL};
        for (int c = 0; c < 3; c++) {
            pcols[c] = column((const arw_json_sigma_row *)res[c].paper, res[c].n, q);
            ok = ok && pcols[c];
        }
        if (!ok) {
            cli_error_set(err, "out of memory");
            status = CLI_EXIT_FAILURE;
        } else {
            for (int c = 0; c < 3; c++) {
                const result *r = &res[c];
                s[3 * c] = (arw__svg_series){labels[c][0], r->times_h, cols[c][0], r->n,
                                             cols[c][1], cols[c][2], ARW__SVG_POINTS, c};
                s[3 * c + 1] = (arw__svg_series){labels[c][1], r->times_h, cols[c][3], r->n,
                                                 NULL, NULL, ARW__SVG_SOLID, c};
                s[3 * c + 2] = (arw__svg_series){labels[c][2], r->times_h, pcols[c], r->n,
                                                 NULL, NULL, ARW__SVG_DASHED, c};
            }
            arw__svg_plot p = {fig_title[fig], "time (h)", long_labels[q], 0, 0, s, 9,
                               NULL, 0, true, false};
            status = write_svg(o, paper_names[fig], arw__svg_render_plot(&p), err);
        }
        for (int c = 0; c < 3; c++) {
            for (int j = 0; j < 4; j++)
                free(cols[c][j]);
            free(pcols[c]);
        }
    }
    return status;
}

/* ---- the command ---- */

static cli_exit setup_mission(const validate_options *o, mission_setup *ms,
                              arw_attitude_history **own, cli_error *err)
{
    memset(ms, 0, sizeof *ms);
    *own = NULL;
    ms->latitude_rad = o->m.latitude_deg * ARW_DEG_TO_RAD;
    ms->earth = o->m.mission ? arw_mission_earth(o->m.mission) : arw_earth_default();
    ms->navigation_axes = o->m.navigation_axes;
    for (int i = 0; i < 3; i++)
        ms->arw_rad_per_sqrt_s[i] = o->m.arw_deg_per_sqrt_h[i] * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S;
    if (o->m.mission && o->m.attitude_from_profile) {
        ms->history = arw_mission_history(o->m.mission);
        return CLI_EXIT_OK;
    }
    const double *a = o->m.attitude_deg;
    if (a[0] == 0.0 && a[1] == 0.0 && a[2] == 0.0)
        return CLI_EXIT_OK; /* level, heading 0 */
    double t_last = o->m.times_h[o->m.time_count - 1] * ARW_HOUR_S;
    arw_status st = arw_history_constant(a[0] * ARW_DEG_TO_RAD, a[1] * ARW_DEG_TO_RAD,
                                         a[2] * ARW_DEG_TO_RAD, t_last > 1.0 ? t_last : 1.0, own);
    if (st != ARW_OK) {
        cli_error_set(err, "attitude: %s", arw_status_to_string(st));
        return CLI_EXIT_FAILURE;
    }
    ms->history = *own;
    return CLI_EXIT_OK;
}

cli_exit cli_validate(int argc, char **argv)
{
    validate_options opt;
    cli_error err = {{0}};
    cli_output out = {0};
    result res[3];
    memset(res, 0, sizeof res);
    arw_attitude_history *own = NULL;
    void (*old_handler)(int) = SIG_ERR;

    cli_exit status = parse_options(argc, argv, &opt, &err);
    if (status == CLI_EXIT_OK && opt.help) {
        print_usage(stdout);
        goto cleanup;
    }
    if (status == CLI_EXIT_OK)
        status = cli_output_open(&out, opt.output_path, opt.force, &err);
    mission_setup ms;
    if (status == CLI_EXIT_OK)
        status = setup_mission(&opt, &ms, &own, &err);
    if (status == CLI_EXIT_OK) {
        interrupted = 0;
        old_handler = signal(SIGINT, on_sigint);
        if (opt.paper) {
            static const char *const labels[3] = {"east ARW (1/3)", "north ARW (2/3)",
                                                  "up ARW (3/3)"};
            ms.navigation_axes = true;
            for (int c = 0; c < 3 && status == CLI_EXIT_OK && !interrupted; c++) {
                for (int i = 0; i < 3; i++)
                    ms.arw_rad_per_sqrt_s[i] =
                        i == c ? ARW_PAPER_ARW_DEG_PER_SQRT_H * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S
                               : 0.0;
                /* seeds S, S+1, S+2: three independent sets of runs */
                status = run_validation(&opt, &ms, ARW_MODEL_CLOSED, true,
                                        (uint64_t)opt.seed + (uint64_t)c, labels[c], &res[c], &err);
            }
        } else {
            status = run_validation(&opt, &ms, opt.m.model, false, (uint64_t)opt.seed, "runs",
                                    &res[0], &err);
        }
        if (old_handler != SIG_ERR)
            (void)signal(SIGINT, old_handler);
    }
    bool stopped = interrupted != 0;
    if (status == CLI_EXIT_OK && stopped && opt.paper) {
        cli_error_set(&err, "interrupted: the paper's figures need all three cases (nothing "
                      "written)");
        status = CLI_EXIT_FAILURE;
    }
    if (status == CLI_EXIT_OK) {
        if (opt.format == CLI_FORMAT_JSON)
            status = write_json(out.stream, &opt, res, &err);
        else if (opt.format == CLI_FORMAT_CSV && !opt.paper)
            write_csv(out.stream, &res[0], NULL, true);
        else if (opt.format == CLI_FORMAT_CSV) {
            static const char *const names[3] = {"east", "north", "up"};
            for (int c = 0; c < 3; c++)
                write_csv(out.stream, &res[c], names[c], c == 0);
        } else if (opt.paper)
            write_paper_table(out.stream, &opt, res);
        else
            write_table(out.stream, &opt, &res[0]);
    }
    if (status == CLI_EXIT_OK && opt.plot_dir && opt.plot_dir_new && mkdir(opt.plot_dir, 0777) != 0 &&
        errno != EEXIST) {
        char q[CLI_QUOTE_SIZE];
        cli_error_set(&err, "--plot-dir: cannot create '%s': %s",
                      cli_quote(q, opt.plot_dir, strlen(opt.plot_dir)), strerror(errno));
        status = CLI_EXIT_FAILURE;
    }
    if (status == CLI_EXIT_OK && opt.plot_dir)
        status = opt.paper ? write_paper_plots(&opt, res, &err) : write_plots(&opt, &res[0], &err);
    if (status == CLI_EXIT_OK)
        status = cli_output_commit(&out, &err);
    if (status == CLI_EXIT_OK && stopped) {
        fprintf(stderr, PREFIX ": interrupted at %g h of %g h: the report covers the %zu report "
                "times reached\n", res[0].n ? res[0].times_h[res[0].n - 1] : 0.0,
                opt.m.times_h[opt.m.time_count - 1], res[0].n);
        status = CLI_EXIT_FAILURE;
    } else if (status != CLI_EXIT_OK) {
        fprintf(stderr, PREFIX ": %s\n", err.msg);
    }
cleanup:
    cli_output_discard(&out);
    for (int c = 0; c < 3; c++)
        result_free(&res[c]);
    arw_history_destroy(own);
    cli_mission_free(&opt.m);
    return status;
}
