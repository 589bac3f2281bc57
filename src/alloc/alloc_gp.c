/*
 * alloc_gp.c - power-law costs: the geometric program in w = ln(u / U0),
 * solved with NLopt from several starts, Newton-polished on the active set
 * and certified (alloc_certify.c).
 */
#include "alloc/alloc_state.h"

/* ---- the geometric program in w ----
 *
 * Variables w_j = ln(u_g / U0) for each group g of tied axes (u = K^2).
 * Objective, the log of the cost (a log-sum-exp of affine terms, convex):
 *   F(w) = ln sum_i exp(b_i - p_i w_j(i) / 2),  b_i = ln c_ref,i + (p_i / 2) ln(K_ref,i^2 / U0)
 * Constraints at each point (a requirement at one time):
 *   sigma, probability, DRMS:  G(w) = ln sum_i exp(l_i + w_j(i)) <= 0,
 *     l_i = ln(k^2 U0 S_i / L^2)   (value^2 = k^2 sum_i u_i S_i; convex)
 *   CEP, CEP95:  G(w) = 2 ln(r_p(P(u)) / L) <= 0   (need not be convex)
 * Both sides are scale-free: a cost multiplied by any factor shifts F by a
 * constant and leaves its gradient, and so the whole solve, unchanged; a
 * limit written in other units gives the same l_i. */

/* ln sum_i exp(x_i) over n <= 3 terms (-inf terms allowed; all -inf gives
 * -inf), and the weights exp(x_i - result). */
static double lse(const double *x, int n, double *wt)
{
    double mx = -INFINITY;
    for (int i = 0; i < n; i++)
        mx = fmax(mx, x[i]);
    if (mx == -INFINITY) {
        for (int i = 0; wt && i < n; i++)
            wt[i] = 0.0;
        return -INFINITY;
    }
    double sum = 0.0;
    for (int i = 0; i < n; i++)
        sum += exp(x[i] - mx);
    double v = mx + log(sum);
    for (int i = 0; wt && i < n; i++)
        wt[i] = exp(x[i] - v);
    return v;
}

static void arw_of_w(const arw_allocator *a, const double *w, double k[3])
{
    for (int i = 0; i < 3; i++)
        k[i] = sqrt(a->u0 * exp(w[a->var_of_axis[i]]));
}

/* F(w), its gradient and (hess != NULL) its Hessian, n x n row-major. */
double arw__al_objective_full(const arw_allocator *a, const double *w, double *grad, double *hess)
{
    double x[3], wt[3];
    int n = a->n_var;
    for (int i = 0; i < 3; i++)
        x[i] = a->ob[i] - 0.5 * a->op[i] * w[a->var_of_axis[i]];
    double f = lse(x, 3, wt);
    double g[3] = {0, 0, 0};
    for (int i = 0; i < 3; i++)
        g[a->var_of_axis[i]] += -0.5 * a->op[i] * wt[i];
    for (int j = 0; grad && j < n; j++)
        grad[j] = g[j];
    if (hess) {
        for (int p = 0; p < n * n; p++)
            hess[p] = 0.0;
        for (int i = 0; i < 3; i++) {
            int j = a->var_of_axis[i];
            double d = -0.5 * a->op[i];
            hess[j * n + j] += wt[i] * d * d;
        }
        for (int p = 0; p < n; p++)
            for (int q = 0; q < n; q++)
                hess[p * n + q] -= g[p] * g[q];
    }
    return f;
}

static double objective(unsigned n, const double *w, double *grad, void *data)
{
    (void)n;
    return arw__al_objective_full(data, w, grad, NULL);
}

/* The cost at w, in the user's unit. */
static double cost_of_w(const arw_allocator *a, const double *w)
{
    double c = 0.0;
    for (int i = 0; i < 3; i++)
        if (a->ob[i] > -INFINITY)
            c += exp(a->ob[i] - 0.5 * a->op[i] * w[a->var_of_axis[i]]);
    return c;
}

/* The statistic's multiplier k of a linear requirement (value^2 = k^2 sum u S). */
static arw_status linear_k(const arw_requirement *r, double *kk)
{
    switch (r->statistic.kind) {
    case ARW_STATISTIC_K_SIGMA:
    case ARW_STATISTIC_DRMS: *kk = r->statistic.value; return ARW_OK;
    case ARW_STATISTIC_PROBABILITY: return arw_stat_two_sided_quantile(r->statistic.value, kk);
    default: return ARW_ERR_INVALID_ARGUMENT;
    }
}

/* The quantity's variance per unit u_i (the sum of east and north for the
 * horizontal ones). */
static double quantity_sensitivity(const arw_requirement *r, double s[ARW_MOMENT_COUNT][3], int i)
{
    int e, n;
    arw__quantity_outputs(r->quantity, &e, &n);
    return s[e][i] + (n != e ? s[n][i] : 0.0);
}

/* The point's constant terms l_i (linear) and whether it can bind at all
 * (a point with no sensitivity, at t = 0, cannot). */
arw_status arw__al_point_prepare(const arw_allocator *a, point *pt)
{
    const arw_requirement *r = arw_requirements_get(a->missions[pt->m].reqs, pt->r);
    pt->circle = r->statistic.kind == ARW_STATISTIC_CIRCLE;
    pt->trivial = 1;
    if (pt->circle) {
        int e = r->quantity == ARW_Q_POSITION_HORIZONTAL ? ARW_OUT_POSITION_EAST : ARW_OUT_VELOCITY_EAST;
        for (int i = 0; i < 3; i++)
            if (pt->s[e][i] + pt->s[e + 1][i] > 0.0)
                pt->trivial = 0;
        return ARW_OK;
    }
    double kk;
    arw_status st = linear_k(r, &kk);
    if (st != ARW_OK)
        return st;
    for (int i = 0; i < 3; i++) {
        double q = quantity_sensitivity(r, pt->s, i);
        /* ln(k^2 U0 q / L^2), each factor in logs (no overflow) */
        pt->l[i] = q > 0.0 ? 2.0 * log(kk) + log(a->u0) + log(q) - 2.0 * log(r->limit_si) : -INFINITY;
        if (q > 0.0)
            pt->trivial = 0;
    }
    return ARW_OK;
}

/* G at w, its gradient, and (hess != NULL, linear points only) its Hessian. */
arw_status arw__al_constraint_full(const arw_allocator *a, const point *pt, const double *w,
                                   double *g, double *grad, double *hess)
{
    int n = a->n_var;
    double gr[3] = {0, 0, 0};
    if (pt->circle) {
        const arw_requirement *r = arw_requirements_get(a->missions[pt->m].reqs, pt->r);
        int cov = r->quantity == ARW_Q_POSITION_HORIZONTAL ? ARW_MOMENT_POSITION_EN : ARW_MOMENT_VELOCITY_EN;
        int e = r->quantity == ARW_Q_POSITION_HORIZONTAL ? ARW_OUT_POSITION_EAST : ARW_OUT_VELOCITY_EAST;
        double P[2][2] = {{0, 0}, {0, 0}}, Pi[3][2][2], u[3];
        for (int i = 0; i < 3; i++) {
            u[i] = a->u0 * exp(w[a->var_of_axis[i]]);
            Pi[i][0][0] = fmax(pt->s[e][i], 0.0);
            Pi[i][1][1] = fmax(pt->s[e + 1][i], 0.0);
            Pi[i][0][1] = Pi[i][1][0] = pt->s[cov][i];
            for (int x = 0; x < 2; x++)
                for (int y = 0; y < 2; y++)
                    P[x][y] += u[i] * Pi[i][x][y];
        }
        double cmax = sqrt(P[0][0] * P[1][1]);
        P[0][1] = P[1][0] = fmax(-cmax, fmin(cmax, P[0][1]));
        double rad, dr[2][2];
        arw_status st = arw_stat_circular_radius_grad(P, r->statistic.value, &rad, dr);
        if (st != ARW_OK)
            return st;
        if (!(rad > 0.0))
            return ARW_ERR_NUMERICAL;
        *g = 2.0 * log(rad / r->limit_si);
        for (int i = 0; i < 3; i++) {
            double d = 0.0; /* dr/du_i */
            for (int x = 0; x < 2; x++)
                for (int y = 0; y < 2; y++)
                    d += dr[x][y] * Pi[i][x][y];
            gr[a->var_of_axis[i]] += 2.0 * d * u[i] / rad;
        }
        for (int j = 0; grad && j < n; j++)
            grad[j] = gr[j];
        return ARW_OK;
    }
    double x[3], wt[3];
    for (int i = 0; i < 3; i++)
        x[i] = pt->l[i] + w[a->var_of_axis[i]];
    *g = lse(x, 3, wt);
    for (int i = 0; i < 3; i++)
        gr[a->var_of_axis[i]] += wt[i];
    for (int j = 0; grad && j < n; j++)
        grad[j] = gr[j];
    if (hess) {
        for (int p = 0; p < n * n; p++)
            hess[p] = 0.0;
        for (int i = 0; i < 3; i++) {
            int j = a->var_of_axis[i];
            hess[j * n + j] += wt[i];
        }
        for (int p = 0; p < n; p++)
            for (int q = 0; q < n; q++)
                hess[p * n + q] -= gr[p] * gr[q];
    }
    return ARW_OK;
}

typedef struct {
    arw_allocator *a;
    const size_t *idx; /* the points that can bind */
    arw_status st;
} mc_data;

static void mconstraint(unsigned m, double *result, unsigned n, const double *w, double *grad, void *data)
{
    mc_data *d = data;
    for (unsigned k = 0; k < m; k++) {
        arw_status st = arw__al_constraint_full(d->a, &d->a->pts[d->idx[k]], w, &result[k],
                                        grad ? &grad[k * n] : NULL, NULL);
        if (st != ARW_OK || !isfinite(result[k])) {
            d->st = st != ARW_OK ? st : ARW_ERR_NOT_FINITE;
            result[k] = HUGE_VAL;
            for (unsigned j = 0; grad && j < n; j++)
                grad[k * n + j] = 0.0;
        }
    }
}

/* One optimiser run from w (updated in place).  0 when it produced a finite
 * point, else -1 (with the reason in a->attempt_note). */
static int solve_with(arw_allocator *a, nlopt_algorithm alg, double *w)
{
    size_t m = 0;
    size_t *idx = malloc((a->n_pts ? a->n_pts : 1) * sizeof *idx);
    double *tol = malloc((a->n_pts ? a->n_pts : 1) * sizeof *tol);
    nlopt_opt opt = nlopt_create(alg, (unsigned)a->n_var);
    int ok = -1;
    if (!idx || !tol || !opt) {
        a->oom = 1;
        goto cleanup;
    }
    for (size_t k = 0; k < a->n_pts; k++)
        if (!a->pts[k].trivial) {
            tol[m] = 1e-14;
            idx[m++] = k;
        }
    mc_data d = {a, idx, ARW_OK};
    double xtol[3] = {1e-13, 1e-13, 1e-13};
    if (nlopt_set_lower_bounds(opt, a->lo) < 0 || nlopt_set_upper_bounds(opt, a->hi) < 0 ||
        nlopt_set_min_objective(opt, objective, a) < 0 ||
        (m > 0 && nlopt_add_inequality_mconstraint(opt, (unsigned)m, mconstraint, &d, tol) < 0) ||
        nlopt_set_xtol_abs(opt, xtol) < 0 ||
        nlopt_set_maxeval(opt, 3000) < 0) {
        snprintf(a->attempt_note, sizeof a->attempt_note, "set-up failed");
        goto cleanup;
    }
    double w0[3], f;
    memcpy(w0, w, sizeof w0);
    nlopt_result res = nlopt_optimize(opt, w, &f);
    int finite = 1;
    for (int j = 0; j < a->n_var; j++)
        finite = finite && isfinite(w[j]) && w[j] >= a->lo[j] && w[j] <= a->hi[j];
    if (d.st == ARW_ERR_NO_MEMORY)
        a->oom = 1;
    if (!finite || res == NLOPT_OUT_OF_MEMORY || res == NLOPT_INVALID_ARGS) {
        memcpy(w, w0, sizeof w0);
        snprintf(a->attempt_note, sizeof a->attempt_note, "no usable point");
        goto cleanup;
    }
    ok = 0;
cleanup:
    free(idx);
    free(tol);
    nlopt_destroy(opt);
    return ok;
}

/* The Hessian of G at w: exact for a linear point, by central differences of
 * the exact gradient for a CEP one. */
static arw_status constraint_hessian(const arw_allocator *a, const point *pt, const double *w,
                                     double *hess)
{
    int n = a->n_var;
    double g, gr[3];
    if (!pt->circle)
        return arw__al_constraint_full(a, pt, w, &g, gr, hess);
    for (int j = 0; j < n; j++) {
        double wp[3], wm[3], gp[3], gm[3], h = 1e-5;
        memcpy(wp, w, sizeof wp);
        memcpy(wm, w, sizeof wm);
        wp[j] += h;
        wm[j] -= h;
        arw_status st = arw__al_constraint_full(a, pt, wp, &g, gp, NULL);
        if (st == ARW_OK)
            st = arw__al_constraint_full(a, pt, wm, &g, gm, NULL);
        if (st != ARW_OK)
            return st;
        for (int q = 0; q < n; q++)
            hess[q * n + j] = (gp[q] - gm[q]) / (2.0 * h);
    }
    for (int p = 0; p < n; p++) /* symmetric */
        for (int q = 0; q < p; q++)
            hess[p * n + q] = hess[q * n + p] = 0.5 * (hess[p * n + q] + hess[q * n + p]);
    return ARW_OK;
}

/* Newton on the KKT equations of the active set found at w (the points with
 * a positive multiplier, at most one per free variable, and the variables at
 * a bound):  grad F + J' lam = 0, G_A(w) = 0.  An optimiser stops at about
 * 1e-8 in w; this takes the point to round-off, so that the answer does not
 * depend on the optimiser's path (or on the cost's scale).  w changes only
 * when every point still meets its limit and the KKT equations improved. */
/* The limits the polish holds: those with the largest multipliers, at most
 * nf (the free variables); a limit whose gradient is that of one already
 * held is the same equation (the same time twice): its multiplier joins
 * that one's. */
static arw_status active_set(const arw_allocator *a, const double *w, const double *lambda_pt,
                             int nf, size_t act[3], double lam[3], int *n_active)
{
    int n = a->n_var, na = 0;
    for (size_t k = 0; k < a->n_pts; k++) { /* the largest multipliers, at most nf */
        if (!(lambda_pt[k] > 0.0))
            continue;
        double gk[3], g;
        arw_status sp = arw__al_constraint_full(a, &a->pts[k], w, &g, gk, NULL);
        if (sp != ARW_OK)
            return sp;
        int dup = -1;
        for (int q = 0; q < na && dup < 0; q++) {
            double gq[3], d = 0.0, nq = 0.0;
            sp = arw__al_constraint_full(a, &a->pts[act[q]], w, &g, gq, NULL);
            if (sp != ARW_OK)
                return sp;
            for (int j = 0; j < n; j++) {
                d += (gk[j] - gq[j]) * (gk[j] - gq[j]);
                nq += gq[j] * gq[j];
            }
            if (d <= 1e-24 * nq)
                dup = q;
        }
        if (dup >= 0) {
            lam[dup] += lambda_pt[k];
            continue;
        }
        if (na < nf) {
            act[na] = k;
            lam[na++] = lambda_pt[k];
        } else if (na > 0) {
            int lo = 0;
            for (int q = 1; q < na; q++)
                if (lam[q] < lam[lo])
                    lo = q;
            if (lambda_pt[k] > lam[lo]) {
                act[lo] = k;
                lam[lo] = lambda_pt[k];
            }
        }
    }
    *n_active = na;
    return ARW_OK;
}

/* Every point still meets its limit at v (to the optimiser's own
 * tolerance): 1, else 0. */
static arw_status still_feasible(const arw_allocator *a, const double *v, int *ok)
{
    *ok = 0;
    for (size_t k = 0; k < a->n_pts; k++) {
        if (a->pts[k].trivial)
            continue;
        double g;
        arw_status st = arw__al_constraint_full(a, &a->pts[k], v, &g, NULL, NULL);
        if (st != ARW_OK)
            return st;
        if (!(g <= 1e-12))
            return ARW_OK;
    }
    *ok = 1;
    return ARW_OK;
}

static arw_status polish(arw_allocator *a, double *w, const double *lambda_pt)
{
    int n = a->n_var, fr[3], nf = 0;
    for (int j = 0; j < n; j++)
        if (w[j] - a->lo[j] > 1e-9 && a->hi[j] - w[j] > 1e-9)
            fr[nf++] = j;
    size_t act[3];
    double lam[3];
    int na = 0;
    arw_status sa = active_set(a, w, lambda_pt, nf, act, lam, &na);
    if (sa != ARW_OK)
        return sa;
    if (nf == 0 || na == 0)
        return ARW_OK;
    double v[3];
    memcpy(v, w, sizeof v);
    double first = INFINITY, last = INFINITY;
    for (int it = 0; it < 60; it++) {
        double gf[3], H[9], M[NNLS_MAX][NNLS_MAX], rhs[NNLS_MAX], d[NNLS_MAX];
        arw__al_objective_full(a, v, gf, H);
        double gl[3], J[3][3], Gv[3];
        memcpy(gl, gf, sizeof gl);
        for (int q = 0; q < na; q++) {
            double gk[3], hk[9];
            arw_status st = arw__al_constraint_full(a, &a->pts[act[q]], v, &Gv[q], gk, NULL);
            if (st == ARW_OK)
                st = constraint_hessian(a, &a->pts[act[q]], v, hk);
            if (st != ARW_OK)
                return st;
            for (int p = 0; p < n; p++) {
                gl[p] += lam[q] * gk[p];
                J[q][p] = gk[p];
                for (int r = 0; r < n; r++)
                    H[p * n + r] += lam[q] * hk[p * n + r];
            }
        }
        double res = 0.0;
        for (int p = 0; p < nf; p++)
            res += gl[fr[p]] * gl[fr[p]];
        for (int q = 0; q < na; q++)
            res += Gv[q] * Gv[q];
        res = sqrt(res);
        if (it == 0)
            first = res;
        last = res;
        if (!isfinite(res) || res <= 1e-14)
            break;
        int sz = nf + na;
        for (int p = 0; p < sz; p++)
            for (int q = 0; q < sz; q++)
                M[p][q] = 0.0;
        for (int p = 0; p < nf; p++) {
            for (int q = 0; q < nf; q++)
                M[p][q] = H[fr[p] * n + fr[q]];
            for (int q = 0; q < na; q++)
                M[p][nf + q] = M[nf + q][p] = J[q][fr[p]];
            rhs[p] = -gl[fr[p]];
        }
        for (int q = 0; q < na; q++)
            rhs[nf + q] = -Gv[q];
        if (arw__al_small_solve(sz, M, rhs, d) != 0)
            break;
        /* a flat cost (small exponents) can leave the optimiser far from
         * the optimum along the limits: steps are capped at 0.5 in ln u */
        double big = 0.0;
        for (int p = 0; p < nf; p++)
            big = fmax(big, fabs(d[p]));
        if (!isfinite(big))
            return ARW_OK;
        double scale = big > 0.5 ? 0.5 / big : 1.0;
        int keep = 0;
        for (int p = 0; p < nf; p++) {
            double x = v[fr[p]] + scale * d[p];
            v[fr[p]] = fmin(a->hi[fr[p]], fmax(a->lo[fr[p]], x));
            if (x > a->lo[fr[p]] && x < a->hi[fr[p]])
                fr[keep++] = fr[p];
            /* else: at its bound from now on */
        }
        for (int q = 0; q < na; q++)
            lam[q] += scale * d[nf + q];
        if (keep < nf) {
            nf = keep;
            while (na > nf) { /* no more limits held than free variables */
                int lo = 0;
                for (int q = 1; q < na; q++)
                    if (lam[q] < lam[lo])
                        lo = q;
                act[lo] = act[na - 1];
                lam[lo] = lam[na - 1];
                na--;
            }
            first = INFINITY; /* a new system */
            if (nf == 0)
                break;
            continue;
        }
        if (big <= 1e-16)
            break;
    }
    if (!(last < first))
        return ARW_OK;
    for (int q = 0; q < na; q++)
        if (!(lam[q] > 0.0))
            return ARW_OK;
    int ok;
    arw_status sf = still_feasible(a, v, &ok);
    if (sf == ARW_OK && ok)
        memcpy(w, v, sizeof v);
    return sf;
}

/* ---- power-law costs ---- */

/* Scales w down until every limit is met (every statistic grows like
 * sqrt(u), so a common shift of 2 ln(1 + excess) meets the worst one; axes
 * at their lower bound or fixed stay, and the loop goes on for the others). */
static arw_status onto_limits(arw_allocator *a, double *w, double *excess)
{
    double k[3], wex;
    arw_of_w(a, w, k);
    arw_status st = arw__al_evaluate_all(a, k, 0, excess, &wex);
    for (int it = 0; st == ARW_OK && *excess > 0.0 && it < 8; it++) {
        double shift = 2.0 * log1p(*excess) * (1.0 + 1e-12) + 1e-15;
        int moved = 0;
        for (int j = 0; j < a->n_var; j++) {
            double nw = fmax(a->lo[j], w[j] - shift);
            moved = moved || nw != w[j];
            w[j] = nw;
        }
        if (!moved)
            break;
        arw_of_w(a, w, k);
        st = arw__al_evaluate_all(a, k, 0, excess, &wex);
    }
    return st;
}

/* One attempt: the exchange rounds with the given methods from w, then the
 * point onto the limits.  0 when the windows settled. */
static int attempt(arw_allocator *a, nlopt_algorithm first, int polish, double *w, arw_status *st)
{
    for (int round = 0; round < MAX_EXCHANGE_ROUNDS; round++) {
        if (solve_with(a, first, w) != 0)
            return -1;
        if (polish && solve_with(a, NLOPT_LD_SLSQP, w) != 0)
            return -1;
        if (a->oom) {
            *st = ARW_ERR_NO_MEMORY;
            return -1;
        }
        double k[3], excess, wexcess;
        arw_of_w(a, w, k);
        *st = arw__al_evaluate_all(a, k, 1, &excess, &wexcess);
        if (*st != ARW_OK)
            return -1;
        if (!(wexcess > VIOLATION_TOL))
            return 0;
    }
    snprintf(a->attempt_note, sizeof a->attempt_note,
             "the window limits still moved after %d rounds", MAX_EXCHANGE_ROUNDS);
    return -1;
}

/* The bounds of each variable in w and the objective's terms, from the
 * cost model: a free gyro (cost 0) is fixed at its best allowed. */
static arw_status power_setup(arw_allocator *a)
{
    const arw_axis_cost *c0 = arw_cost_axis(a->cost, 0);
    a->u0 = c0->reference_arw_rad_per_sqrt_s * c0->reference_arw_rad_per_sqrt_s;
    int has_cost[3] = {0, 0, 0};
    for (int j = 0; j < a->n_var; j++) {
        a->lo[j] = -HUGE_VAL;
        a->hi[j] = HUGE_VAL;
    }
    for (int i = 0; i < 3; i++) {
        const arw_axis_cost *c = arw_cost_axis(a->cost, i);
        double kmin = c->bounds_rad_per_sqrt_s[0], kmax = c->bounds_rad_per_sqrt_s[1];
        /* the defaults give way to a bound beyond them */
        if (!(kmin > 0.0))
            kmin = fmin(ARW_ALLOC_DEFAULT_MIN_DEG_PER_SQRT_H * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S, kmax);
        if (!isfinite(kmax))
            kmax = fmax(ARW_ALLOC_DEFAULT_MAX_DEG_PER_SQRT_H * ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S, kmin);
        if (!(kmin <= kmax))
            return fail(a, ARW_ERR_OUT_OF_RANGE,
                        "the %c gyro's ARW bounds allow nothing: [%.6g, %.6g] deg/sqrt(h)", "xyz"[i],
                        kmin / ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S,
                        kmax / ARW_DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S);
        int j = a->var_of_axis[i];
        a->lo[j] = fmax(a->lo[j], log(kmin * kmin / a->u0));
        a->hi[j] = fmin(a->hi[j], log(kmax * kmax / a->u0));
        double kr2 = c->reference_arw_rad_per_sqrt_s * c->reference_arw_rad_per_sqrt_s;
        if (c->reference_cost > 0.0) {
            a->ob[i] = log(c->reference_cost) + 0.5 * c->exponent * log(kr2 / a->u0);
            a->op[i] = c->exponent;
            has_cost[j] = 1;
        } else { /* a free gyro: it takes its best allowed */
            a->ob[i] = -INFINITY;
            a->op[i] = 0.0;
        }
        if (!isfinite(c->reference_cost) || !(c->exponent > 0.0) || !isfinite(c->exponent) ||
            !(kr2 > 0.0) || (c->reference_cost > 0.0 && !isfinite(a->ob[i])))
            return fail(a, ARW_ERR_OUT_OF_RANGE, "the %c gyro's cost model is out of range",
                        "xyz"[i]);
    }
    for (int j = 0; j < a->n_var; j++) {
        if (!(a->lo[j] <= a->hi[j]))
            return fail(a, ARW_ERR_OUT_OF_RANGE,
                        "tied axes have ARW bounds that do not overlap (they need a common ARW)");
        if (!has_cost[j])
            a->hi[j] = a->lo[j];
    }
    return ARW_OK;
}

/* The best point of a search: certified when have_ok (some point passed
 * the certificate), else the cheapest that met every limit (cost infinite:
 * none did). */
typedef struct {
    double w[3], cost, kkt, gap;
    int have_ok, attempts;
} power_best;

/* The solver plan: each attempt from the start (or warm, from the best so
 * far), scaled onto the limits, certified, polished and certified again;
 * it stops at a point certified at round-off. */

static arw_status power_search(arw_allocator *a, int convex, const double start[3], power_best *b)
{
    double w[3], excess;
    arw_status st = ARW_OK;
    static const struct {
        nlopt_algorithm alg;
        int polish, warm;
        const char *name;
    } plan[] = {
        {NLOPT_LD_SLSQP, 0, 0, "SLSQP"},
        {NLOPT_LD_SLSQP, 0, 1, "SLSQP restarted"},
        {NLOPT_LD_SLSQP, 0, 1, "SLSQP restarted twice"},
        {NLOPT_LD_CCSAQ, 1, 0, "CCSA and SLSQP"},
        {NLOPT_LD_SLSQP, 0, 1, "CCSA and SLSQP restarted"},
        {NLOPT_LD_CCSAQ, 0, 0, "CCSA"},
    };
    for (size_t p = 0; p < sizeof plan / sizeof plan[0]; p++) {
        if (plan[p].warm)
            memcpy(w, isfinite(b->cost) ? b->w : start, sizeof w);
        else
            memcpy(w, start, sizeof w);
        a->attempt_note[0] = '\0';
        b->attempts++;
        if (attempt(a, plan[p].alg, plan[p].polish, w, &st) != 0) {
            if (st != ARW_OK)
                return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
            continue;
        }
        st = onto_limits(a, w, &excess);
        if (st != ARW_OK)
            return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
        if (!(excess <= FEASIBLE_TOL))
            continue;
        double *lam = realloc(a->lambda, (a->n_pts + 1) * sizeof *lam);
        if (!lam)
            return fail(a, ARW_ERR_NO_MEMORY, "out of memory for the multipliers");
        a->lambda = lam;
        double kkt, gap;
        st = arw__al_certify(a, w, convex, a->lambda, &kkt, &gap);
        if (st == ARW_OK)
            st = polish(a, w, a->lambda);
        if (st == ARW_OK)
            st = onto_limits(a, w, &excess);
        if (st == ARW_OK && !(excess <= FEASIBLE_TOL))
            continue;
        if (st == ARW_OK)
            st = arw__al_certify(a, w, convex, a->lambda, &kkt, &gap);
        if (st != ARW_OK)
            return fail(a, st, "checking optimality: %s", arw_status_to_string(st));
        double cost = cost_of_w(a, w);
        /* certified: within the tolerances; the search stops at once only
         * when the point is at round-off (then it does not depend on the
         * path, or on the cost's scale), else the next method may do better */
        double tol_scale = a->refuse_certificates ? -1.0 : 1.0;
        int ok = kkt <= tol_scale * ARW_ALLOC_KKT_TOL && (!convex || gap <= tol_scale * ARW_ALLOC_GAP_TOL);
        int sharp = ok && kkt <= 1e-10 && (!convex || gap <= 1e-10);
        int better = ok ? (!b->have_ok || (convex ? gap < b->gap : kkt < b->kkt)) : (!b->have_ok && cost < b->cost);
        if (better) {
            memcpy(b->w, w, sizeof w);
            b->cost = cost;
            b->kkt = kkt;
            b->gap = gap;
            snprintf(a->opt.method, sizeof a->opt.method,
                     "%s (NLopt) on the geometric program in ln K^2, Newton-polished; %s",
                     plan[p].name, convex ? "KKT and dual bound" : "KKT");
        }
        b->have_ok = b->have_ok || ok;
        if (sharp)
            break;
    }
    return ARW_OK;
}

/* The message of a run that no attempt certified. */
static arw_status uncertified(arw_allocator *a, int convex, const power_best *b)
{
    if (!isfinite(b->cost))
        return fail(a, ARW_ERR_NUMERICAL,
                    "no allocation could be certified: %d solver starts found no point that "
                    "meets every limit%s%s; nothing is reported as an optimum (limits or "
                    "bounds many orders of magnitude apart can cause this)",
                    b->attempts, a->attempt_note[0] ? ": " : "", a->attempt_note);
    char gap_text[96] = "";
    if (convex)
        snprintf(gap_text, sizeof gap_text, " and is proved within %.2g of the least cost (needed %.0g)",
                 b->gap, ARW_ALLOC_GAP_TOL);
    return fail(a, ARW_ERR_NUMERICAL,
                "no allocation could be certified as the least cost: the best found (cost %.6g) "
                "meets the optimality conditions to %.2g (needed %.0g)%s after %d solver starts; "
                "nothing is reported as an optimum (limits or bounds many orders of magnitude "
                "apart can cause this)",
                b->cost, b->kkt, ARW_ALLOC_KKT_TOL, gap_text, b->attempts);
}

arw_status arw__al_run_power(arw_allocator *a)
{
    arw_status st = power_setup(a);
    if (st != ARW_OK)
        return st;
    int convex = 1;
    for (size_t m = 0; m < a->n_missions; m++)
        for (size_t r = 0; r < arw_requirements_count(a->missions[m].reqs); r++)
            if (arw_requirements_get(a->missions[m].reqs, r)->statistic.kind == ARW_STATISTIC_CIRCLE)
                convex = 0;
    st = arw__al_seed_points(a);
    if (st != ARW_OK)
        return st;
    /* feasible at all?  the best gyros allowed */
    double w[3], kbest[3], excess, wexcess;
    for (int j = 0; j < a->n_var; j++)
        w[j] = a->lo[j];
    arw_of_w(a, w, kbest);
    st = arw__al_evaluate_all(a, kbest, 0, &excess, &wexcess);
    if (st != ARW_OK)
        return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
    memset(&a->opt, 0, sizeof a->opt);
    a->opt.kkt_residual = NAN;
    a->opt.duality_gap = NAN;
    if (excess > VIOLATION_TOL) {
        memcpy(a->arw, kbest, sizeof a->arw);
        a->total_cost = cost_of_w(a, w);
        a->feasible = 0;
        a->opt.certified = 1;
        a->opt.guarantee = ARW_ALLOC_INFEASIBLE;
        a->opt.max_violation = excess;
        snprintf(a->opt.method, sizeof a->opt.method, "the best gyros allowed fail a requirement");
        return arw__al_results(a, kbest, kbest);
    }
    int all_fixed = 1;
    for (int j = 0; j < a->n_var; j++)
        all_fixed = all_fixed && a->lo[j] == a->hi[j];
    free(a->lambda);
    a->lambda = calloc(a->n_pts + 1, sizeof *a->lambda);
    if (!a->lambda)
        return fail(a, ARW_ERR_NO_MEMORY, "out of memory for the multipliers");
    power_best b = {{0.0, 0.0, 0.0}, INFINITY, NAN, NAN, 0, 0};
    if (all_fixed) { /* one point: the best gyros allowed */
        st = onto_limits(a, w, &excess);
        if (st != ARW_OK)
            return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
        memcpy(b.w, w, sizeof w);
        b.cost = cost_of_w(a, w);
        b.have_ok = 1;
        b.kkt = 0.0;
        b.gap = 0.0;
        snprintf(a->opt.method, sizeof a->opt.method, "every ARW fixed by its bounds or free");
    }
    /* start where every limit is met with room: the best gyros scaled until
     * the worst requirement is at about half its limit (statistics grow like
     * sqrt(u)) */
    double lift = 2.0 * (log(0.5) - log1p(fmax(excess, -1.0 + 1e-300)));
    double start[3];
    for (int j = 0; j < a->n_var; j++)
        start[j] = fmin(a->hi[j], a->lo[j] + fmax(0.0, lift));
    if (!all_fixed) {
        st = power_search(a, convex, start, &b);
        if (st != ARW_OK)
            return st;
        if (!b.have_ok)
            return uncertified(a, convex, &b);
    }
    memcpy(w, b.w, sizeof w);
    st = onto_limits(a, w, &excess); /* the worst values at the answer */
    if (st != ARW_OK)
        return fail(a, st, "evaluating the requirements: %s", arw_status_to_string(st));
    arw_of_w(a, w, a->arw);
    a->total_cost = cost_of_w(a, w);
    a->feasible = 1;
    if (all_fixed) {
        for (size_t k = 0; k < a->n_pts; k++)
            a->lambda[k] = 0.0;
    } else {
        st = arw__al_certify(a, w, convex, a->lambda, &b.kkt, &b.gap);
        if (st != ARW_OK)
            return fail(a, st, "checking optimality: %s", arw_status_to_string(st));
    }
    a->opt.certified = 1;
    a->opt.guarantee = convex ? ARW_ALLOC_GLOBAL : ARW_ALLOC_LOCAL;
    a->opt.kkt_residual = b.kkt;
    a->opt.duality_gap = convex ? b.gap : NAN;
    a->opt.max_violation = excess;
    return arw__al_results(a, a->arw, kbest);
}
