/*
 * alloc/alloc_state.h - what the allocator's files share (not installed):
 * the handle, its constraint points, the tolerances, and the functions one
 * file calls in another.
 *   allocate.c        the handle, the constraint points and their evaluation,
 *                     the results;
 *   alloc_gp.c        power-law costs: the geometric program in w = ln(u/U0)
 *                     (NLopt), its Newton polish;
 *   alloc_certify.c   the certificate: KKT multipliers (NNLS) and the
 *                     Lagrangian dual bound;
 *   alloc_catalog.c   catalog costs: exact enumeration.
 */
#ifndef ARW_ALLOC_ALLOC_STATE_H
#define ARW_ALLOC_ALLOC_STATE_H

#include "arwalloc/allocate.h"

#include <float.h>
#include <math.h>
#include <nlopt.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "alloc/allocate_internal.h"
#include "reqs/evaluate_internal.h"
#include "arwalloc/statistics.h"
#include "eval/mission_eval.h"
#include "core/core_internal.h"

#define MAX_EXCHANGE_ROUNDS 40
#define VIOLATION_TOL 1e-10  /* relative, a window's worst value over its limit */
#define FEASIBLE_TOL 1e-12   /* relative: a limit met up to round-off */
#define BINDING_TOL 1e-6     /* relative margin below which a limit binds */
#define POSTCHECK_TOL 1e-6   /* closed against exact */
#define WINDOW_SEED_STEP_S 5070.0 /* a Schuler period */

typedef arw__mission_eval mission;

/* One constraint: requirement r of mission m at time t, with the
 * sensitivities there. */
typedef struct {
    size_t m, r;
    double t;
    double s[ARW_MOMENT_COUNT][3];
    double l[3];  /* linear statistics: ln(k^2 U0 S_i / L^2) (-inf for S_i = 0) */
    int circle;   /* a CEP-type limit */
    int trivial;  /* no sensitivity (t = 0): met at any ARW */
} point;

struct arw_allocator {
    mission *missions;
    size_t n_missions;
    arw_cost_model *cost; /* a copy */
    /* solution */
    int ran, feasible;
    double arw[3], total_cost;
    arw_alloc_requirement *results;
    size_t n_results;
    /* problem */
    int group[3], n_var, var_of_axis[3];
    double u0, lo[3], hi[3];
    point *pts;
    size_t n_pts, cap_pts;
    double *lambda; /* per point, after a feasible run */
    /* the worst value and time of every requirement at the ARW of the last
     * arw__al_evaluate_all(), and the factor that takes that ARW to the result */
    double *worst_v, *worst_t;
    size_t n_worst;
    double worst_scale;
    int worst_valid;
    int catalog;
    size_t grade[3];
    size_t n_alt;
    size_t alt_grade[ARW_ALLOC_MAX_ALTERNATIVES][3];
    double alt_cost[ARW_ALLOC_MAX_ALTERNATIVES];
    double postcheck_tol; /* relative; 0: POSTCHECK_TOL */
    int refuse_certificates; /* tests: no point certifies */
    /* the geometric program: objective terms ln c_i (K_ref,i^2 / U0)^(p_i/2)
     * (-inf for a free axis) and exponents */
    double ob[3], op[3];
    int oom;
    /* the last arw__al_evaluate_all(): its ARW, results and the point set it saw */
    double eval_k[3], eval_excess, eval_wexcess;
    unsigned long pts_version, eval_version;
    char attempt_note[128];
    arw_alloc_optimality opt;
    char errmsg[512];
};

#define fail(h, st, ...) ARW__FAIL((h)->errmsg, (st), __VA_ARGS__)

#define NNLS_MAX 12

/* ---- shared between the allocator's files ---- */

arw_status arw__al_evaluate_all(arw_allocator *a, const double k[3], int add, double *excess,
                                double *window_excess);
arw_status arw__al_results(arw_allocator *a, const double k[3], const double kbest[3]);
arw_status arw__al_seed_points(arw_allocator *a);
double arw__al_objective_full(const arw_allocator *a, const double *w, double *grad, double *hess);
arw_status arw__al_point_prepare(const arw_allocator *a, point *pt);
arw_status arw__al_constraint_full(const arw_allocator *a, const point *pt, const double *w,
                                   double *g, double *grad, double *hess);
arw_status arw__al_run_power(arw_allocator *a);
int arw__al_small_solve(int n, double M[NNLS_MAX][NNLS_MAX], double *b, double *x);
arw_status arw__al_certify(arw_allocator *a, const double *w, int convex, double *lambda_pt,
                           double *kkt, double *gap);
arw_status arw__al_run_catalog(arw_allocator *a);

#endif
