/*
 * arwalloc/allocate.h - per-axis gyro ARW at least cost (power-law or catalog costs).
 *
 * An opaque handle: create, add missions, set the cost, run, read, destroy.
 * Power-law costs: the problem is solved as a geometric program in
 * w_g = ln(K_g^2 / U0) for each group of tied axes, minimising ln(cost)
 * subject to ln(value^2 / limit^2) <= 0: both are log-sum-exp functions of w
 * for sigma, probability and DRMS limits, so the problem is convex and the
 * optimum global, and neither depends on the cost's scale.  A CEP limit is
 * handled the same way, but need not be convex: for CEP limits the result is
 * a local optimum.  Every answer is certified (arw_allocator_optimality).
 *
 * Requirements over a window are met at the window's true maximum: at
 * constant attitude at its end (every variance grows with time); otherwise
 * the constraints start with the window's ends and a point every Schuler
 * period, and after each solve every local maximum of each window above its
 * limit (a fine search of the whole window) joins them until none is.
 *
 * The allocator copies what it is given: the requirement sets, the cost
 * model and the histories (arw_history_copy: copies share the data), so
 * the caller may destroy them as soon as the call returns.
 */
#ifndef ARWALLOC_ALLOCATE_H
#define ARWALLOC_ALLOCATE_H

#include <stddef.h>

#include "arwalloc/common.h"
#include "arwalloc/mission.h"
#include "arwalloc/model.h"
#include "arwalloc/requirements.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ARW bounds used for an axis whose cost model gives none, deg/sqrt(h);
 * a given maximum below the default minimum (or minimum above the default
 * maximum) takes the default's place. */
#define ARW_ALLOC_DEFAULT_MIN_DEG_PER_SQRT_H 1e-6
#define ARW_ALLOC_DEFAULT_MAX_DEG_PER_SQRT_H 10.0

typedef struct arw_allocator arw_allocator;

/* The outcome for one requirement of one mission, at the allocated ARW. */
typedef struct arw_alloc_requirement {
    size_t mission;        /* index in the order missions were added */
    size_t requirement;    /* index in that mission's set */
    double predicted_si;   /* worst value over its times or window (closed model) */
    double exact_si;       /* the same, by the exact model at the same time */
    double limit_si;
    double margin_percent; /* 100 (limit - predicted) / limit */
    int binding;           /* the limit is met with no margin to spare */
    double worst_time_s;
    double best_si;        /* infeasible runs: the value with the best gyros allowed (else 0) */
    double multiplier;     /* KKT multiplier of the limit (0 when it does not bind) */
    double cost_per_percent; /* cost increase per 1 % tighter limit, 0.02 * multiplier */
} arw_alloc_requirement;

ARW_API arw_allocator *arw_allocator_create(void);
ARW_API void arw_allocator_destroy(arw_allocator *a);

/* A mission: Earth (NULL: default), latitude, attitude history (copied) and
 * its requirements (copied; times must lie within the history's duration). */
ARW_API arw_status arw_allocator_add_mission(arw_allocator *a, const arw_earth *earth,
                                             double latitude_rad, const arw_history *h,
                                             const arw_requirements *reqs);
/* Power-law costs on every axis, or catalog costs on every axis (discrete
 * grades: the cheapest feasible combination is found exactly, by
 * enumerating the combinations in order of cost; tied axes take grades of
 * equal ARW).  A mix of the two: ARW_ERR_INVALID_ARGUMENT.  The model is
 * copied. */
ARW_API arw_status arw_allocator_set_cost(arw_allocator *a, const arw_cost_model *cost);

/* Solves.  ARW_OK also when the problem is infeasible: see
 * arw_allocator_feasible().  ARW_ERR_NUMERICAL when the optimiser fails or
 * the exact model disagrees with the closed one at the solution (the
 * message says which). */
ARW_API arw_status arw_allocator_run(arw_allocator *a);

ARW_API int arw_allocator_feasible(const arw_allocator *a);
ARW_API arw_status arw_allocator_arw(const arw_allocator *a, double arw_rad_per_sqrt_s[3]);
ARW_API double arw_allocator_cost(const arw_allocator *a);
ARW_API size_t arw_allocator_requirement_count(const arw_allocator *a);
ARW_API arw_status arw_allocator_requirement(const arw_allocator *a, size_t k,
                                             arw_alloc_requirement *out);
/* Catalog costs: the grade chosen for each axis (indices into that axis's
 * grades), and the next-best feasible combinations in order of cost (at
 * most ARW_ALLOC_MAX_ALTERNATIVES). */
#define ARW_ALLOC_MAX_ALTERNATIVES 3
ARW_API arw_status arw_allocator_grades(const arw_allocator *a, size_t grade[3]);
ARW_API size_t arw_allocator_alternative_count(const arw_allocator *a);
ARW_API arw_status arw_allocator_alternative(const arw_allocator *a, size_t k, size_t grade[3],
                                             double *cost);

/* The certificate of a run's answer.
 *
 * Power-law costs: the problem is solved as a geometric program, in
 * w = ln(K^2): minimise ln(cost) subject to ln(value^2 / limit^2) <= 0 for
 * every requirement at every constraint time, within the ARW bounds.  The
 * answer is certified only when, at the returned point,
 *   - every requirement is met (max_violation <= 0, windows at their true
 *     maximum),
 *   - the KKT conditions hold: kkt_residual, the norm of
 *     grad ln(cost) + sum multiplier * grad constraint (bounds included,
 *     every multiplier >= 0), relative to |grad ln(cost)|, is at most
 *     ARW_ALLOC_KKT_TOL, and
 *   - sigma, probability and DRMS limits only (a convex problem): the
 *     Lagrangian dual bound at those multipliers proves the cost within
 *     duality_gap (relative) of the least cost, at most ARW_ALLOC_GAP_TOL;
 *     the optimum is then global.  With CEP limits the problem need not be
 *     convex: the certificate is the KKT conditions (a local optimum), and
 *     duality_gap is NaN.
 * Catalog costs are certified by enumeration: every combination of grades
 * within the bounds cheaper than the answer was evaluated and fails.  An
 * infeasible answer is certified by the best gyros allowed failing (every
 * statistic grows with every ARW).
 *
 * arw_allocator_run() returns ARW_OK only with a certified answer; when no
 * method certifies it returns ARW_ERR_NUMERICAL, and the message says what
 * was tried. */
#define ARW_ALLOC_KKT_TOL 1e-6
#define ARW_ALLOC_GAP_TOL 1e-9

typedef enum arw_alloc_guarantee {
    ARW_ALLOC_GLOBAL = 0,     /* power law, convex: KKT and the dual bound */
    ARW_ALLOC_LOCAL,          /* power law with CEP limits: KKT */
    ARW_ALLOC_EXHAUSTIVE,     /* catalog: enumeration */
    ARW_ALLOC_INFEASIBLE      /* the best gyros allowed fail */
} arw_alloc_guarantee;

/* "global", "local", "exhaustive", "infeasible"; "unknown" otherwise
 * (never NULL). */
ARW_API const char *arw_alloc_guarantee_name(arw_alloc_guarantee g);

typedef struct arw_alloc_optimality {
    int certified;           /* 1 after a successful run */
    arw_alloc_guarantee guarantee;
    double kkt_residual;     /* relative; NaN for catalog and infeasible runs */
    double duality_gap;      /* relative cost gap proved; NaN where not available */
    double max_violation;    /* max over requirements of value / limit - 1 (<= 0 when met) */
    char method[96];         /* how the answer was found and certified, for reports */
} arw_alloc_optimality;

/* The certificate of the last successful run (ARW_ERR_STATE before one). */
ARW_API arw_status arw_allocator_optimality(const arw_allocator *a, arw_alloc_optimality *out);

/* Requirement k (as arw_allocator_requirement numbers them) at other ARW,
 * after a run: its worst value over its times or window, found as the run
 * finds it, and where.  For margins at a stated specification.  Does not
 * change the run's results; safe to call from several threads at once. */
ARW_API arw_status arw_allocator_evaluate(const arw_allocator *a,
                                          const double arw_rad_per_sqrt_s[3], size_t k,
                                          double *value_si, double *worst_time_s);

/* First-order optimality at the solution: the norm of grad cost + sum of
 * multiplier * grad constraint (bounds included), relative to |grad cost|,
 * with every multiplier >= 0 (a feasible run only; NaN otherwise). */
ARW_API double arw_allocator_kkt_residual(const arw_allocator *a);

/* The last message ("" when none). */
ARW_API const char *arw_allocator_errmsg(const arw_allocator *a);

#ifdef __cplusplus
}
#endif
#endif
