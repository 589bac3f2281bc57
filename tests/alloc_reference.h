/*
 * alloc_reference.h - an independent solver of the allocation problem, for
 * tests/test_allocate_property.c.
 *
 * It shares no code with src/alloc/allocate.c.  From the library it uses the
 * public model only (arw_model_sensitivity, arw_model_sensitivity_history),
 * the parsed requirements and cost model (arw_requirements_get,
 * arw_cost_axis, arw_cost_same_for), and arw_requirement_value for the CEP
 * radius (the other statistics are computed here from the sensitivities:
 * value^2 = k^2 sum_i u_i S_i, and checked against arw_requirement_value
 * when a problem is built).
 *
 * The problem, in x_g = ln(K_g^2) - mid_g for each group g of tied axes:
 *   minimise F(x) = ln(cost) = ln sum_i c_i (Kref_i / K_i)^p_i
 *   subject to g(x) = ln(value / limit) <= 0 at every constraint time,
 *              lo_g <= x_g <= hi_g.
 * For sigma, probability and DRMS limits g is a log-sum-exp of x (convex);
 * for CEP limits it is smooth but need not be convex.  Every g satisfies
 * g(x - c 1) = g(x) - c / 2 (every statistic is homogeneous of degree 1 in
 * K), which the solver uses to find strictly feasible points.
 *
 * Windows are sampled: every step_s (the mission's), the window's ends, the
 * listed kink times of the attitude (segment switches, where the sigma
 * curves have corners), and then, around every sampled local maximum within
 * 1 % of the window's largest sample (at most 8 per window), two levels of
 * resampling with 20 points on each side (brackets of one step either
 * side, then of 1/21 of that) and a parabola through the best three points.
 * The solver works on the sampled set (a relaxation: its optimum is a lower
 * bound, cost_lb) with the refined peak times added to it in rounds until
 * the refined maxima are met to 1e-12 (or the point moves by less than
 * 1e-3 in x); cost_ub is the cost of that point scaled down (K / max ratio)
 * to meet the refined maxima.  CEP values at many samples are screened by
 * r(P) = sqrt(l1) rho(l2 / l1) with rho increasing and tabulated, which
 * brackets the radius without computing it.
 *
 * Solver: a log-barrier interior-point method (damped Newton on the
 * Jacobi-scaled Hessian, analytic derivatives for the convex constraints,
 * central differences along e_i - e_j for CEP (homogeneity gives the rest),
 * a shifted Hessian where it is not positive definite), t up to m / 1e-12
 * (m / 1e-10 with CEP limits), on a working set of constraint times grown
 * by a cutting-plane loop over every sample (the most violated time of each
 * requirement joins the set until none is violated by more than 1e-13).
 * ref_extent solves min / max x_g subject to the same constraints and
 * cost <= cost_lb (1 + delta) by the same method.
 */
#ifndef ARW_ALLOC_REFERENCE_H
#define ARW_ALLOC_REFERENCE_H

#include <stddef.h>

#include "arwalloc/arwalloc.h"

/* One mission as the reference sees it. */
typedef struct ref_mission_spec {
    double latitude_rad;
    const arw_history *history; /* used when !constant */
    int constant;                        /* 1: c_bn holds for the whole mission */
    double c_bn[3][3];
    double duration_s;
    const double *kinks_s; /* attitude switch times (sampled exactly) */
    size_t n_kinks;
    double step_s; /* window sampling step */
    const arw_requirements *reqs;
} ref_mission_spec;

typedef struct ref_problem ref_problem;

/* Samples every mission and computes the sensitivities (closed model).
 * NULL on failure (the message in err). */
ref_problem *ref_create(const ref_mission_spec *m, size_t n_missions, char *err, size_t err_size);
void ref_destroy(ref_problem *p);

/* The same missions and times with other limits (sets parsed from the same
 * text but for the limits); 0 on success. */
int ref_rebind(ref_problem *p, const arw_requirements *const *sets);

/* Power-law or catalog cost model (bounds, ties); 0 on success. */
int ref_set_cost(ref_problem *p, const arw_cost_model *cost);

size_t ref_requirement_count(const ref_problem *p);
/* mission and index of requirement k (in the allocator's order) */
void ref_requirement_where(const ref_problem *p, size_t k, size_t *mission, size_t *index);
int ref_requirement_is_cep(const ref_problem *p, size_t k);
double ref_requirement_limit(const ref_problem *p, size_t k);

/* Effective ARW bounds per axis (rad/sqrt(s)): the cost model's, the
 * allocator's defaults where absent, intersected over tied axes. */
void ref_bounds(const ref_problem *p, double kmin[3], double kmax[3]);

/* Power-law cost at K. */
double ref_cost(const ref_problem *p, const double k[3]);

/* value / limit of every requirement at K (ratio[k], may be NULL), the worst
 * time (when, may be NULL) and the largest ratio (returned).  refine = 0:
 * the samples only (a lower bound of each window's maximum); 1: refined
 * around the sampled maxima (windows), the independent check; 2: as 1, and
 * the best refined time of every window joins its samples (for later
 * solves and ref_max_g). */
double ref_eval(ref_problem *p, const double k[3], int refine, double *ratio, double *when);
/* The requirement values (SI) at K, refined. */
void ref_values(ref_problem *p, const double k[3], double *value_si);

typedef struct ref_solution {
    int ok;             /* 0: the solver failed (message in ref_errmsg) */
    int feasible;       /* 0: the best gyros allowed fail */
    double k[3];        /* rad/sqrt(s) */
    double cost;        /* at k */
    double cost_lb;     /* the optimum over the sampled constraints (a lower bound) */
    double cost_ub;     /* k scaled to meet the refined maxima (INFINITY if a bound blocks it) */
    double max_ratio;   /* refined, at k */
    double x[3];        /* solver variables at k */
    int rounds;         /* refinement rounds */
    long newton_steps;
} ref_solution;

/* 0: solves use the samples as they are (no refinement rounds; cost_ub is
 * then computed from the samples too).  Default 1. */
void ref_set_refine(ref_problem *p, int refine);

/* The global optimum of a convex problem (a local one with CEP limits, from
 * the best gyros allowed). */
int ref_solve(ref_problem *p, ref_solution *out);
/* A local optimum from K0 (first made strictly feasible by scaling). */
int ref_solve_local(ref_problem *p, const double k0[3], ref_solution *out);
/* Extent of the near-optimal set {feasible (sampled), cost <= sol->cost_lb
 * (1 + delta)} along every axis: ARW from klo[i] to khi[i]. */
int ref_extent(ref_problem *p, const ref_solution *sol, double delta, double klo[3],
               double khi[3]);
/* max over every requirement at every sample (and refined peak time added
 * so far) of ln(value / limit) at K: 0 on the boundary.  Cheap. */
double ref_max_g(ref_problem *p, const double k[3]);

const char *ref_errmsg(const ref_problem *p);

#endif
