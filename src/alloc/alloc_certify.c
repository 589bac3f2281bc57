/*
 * alloc_certify.c - the certificate of an allocation: multipliers by
 * non-negative least squares (Lawson-Hanson), the KKT residual, and the
 * Lagrangian dual lower bound on the cost.
 */
#include "alloc/alloc_state.h"

/* ---- the certificate ---- */

/* Solves the small symmetric system M x = b (n <= NNLS_MAX) by Gaussian
 * elimination with partial pivoting; a ridge keeps dependent columns
 * solvable.  Returns -1 when it is singular even so. */
int arw__al_small_solve(int n, double M[NNLS_MAX][NNLS_MAX], double *b, double *x)
{
    for (int p = 0; p < n; p++) {
        int piv = p;
        for (int q = p + 1; q < n; q++)
            if (fabs(M[q][p]) > fabs(M[piv][p]))
                piv = q;
        if (!(fabs(M[piv][p]) > 0.0))
            return -1;
        for (int q = 0; q < n; q++) {
            double t = M[p][q];
            M[p][q] = M[piv][q];
            M[piv][q] = t;
        }
        double t = b[p];
        b[p] = b[piv];
        b[piv] = t;
        for (int q = p + 1; q < n; q++) {
            double f = M[q][p] / M[p][p];
            for (int c = p; c < n; c++)
                M[q][c] -= f * M[p][c];
            b[q] -= f * b[p];
        }
    }
    for (int p = n; p-- > 0;) {
        double v = b[p];
        for (int q = p + 1; q < n; q++)
            v -= M[p][q] * x[q];
        x[p] = v / M[p][p];
    }
    return 0;
}

/* Lawson-Hanson non-negative least squares: minimise |C lam - b| over
 * lam >= 0, C with n <= 3 rows and nc columns (col[c]).  The residual norm
 * is returned. */
static double nnls(int n, size_t nc, double (*col)[3], const double *b, double *lam)
{
    size_t P[NNLS_MAX];
    int np = 0;
    for (size_t c = 0; c < nc; c++)
        lam[c] = 0.0;
    double bn = 0.0;
    for (int j = 0; j < n; j++)
        bn += b[j] * b[j];
    bn = sqrt(bn);
    for (int outer = 0; outer < 4 * NNLS_MAX; outer++) {
        double r[3];
        for (int j = 0; j < n; j++) {
            r[j] = b[j];
            for (int p = 0; p < np; p++)
                r[j] -= col[P[p]][j] * lam[P[p]];
        }
        /* the most promising column not in P */
        size_t best = SIZE_MAX;
        double bw = 1e-15 * fmax(bn, 1e-300);
        for (size_t c = 0; c < nc; c++) {
            int inP = 0;
            for (int p = 0; p < np; p++)
                inP = inP || P[p] == c;
            if (inP)
                continue;
            double wv = 0.0, cn = 0.0;
            for (int j = 0; j < n; j++) {
                wv += col[c][j] * r[j];
                cn += col[c][j] * col[c][j];
            }
            wv /= fmax(sqrt(cn), 1e-300);
            if (wv > bw) {
                bw = wv;
                best = c;
            }
        }
        if (best == SIZE_MAX || np == NNLS_MAX)
            break;
        P[np++] = best;
        for (int inner = 0; inner < 4 * NNLS_MAX; inner++) {
            /* least squares on P: (C_P' C_P + ridge) z = C_P' b */
            double M[NNLS_MAX][NNLS_MAX], rhs[NNLS_MAX], z[NNLS_MAX];
            for (int p = 0; p < np; p++) {
                rhs[p] = 0.0;
                for (int j = 0; j < n; j++)
                    rhs[p] += col[P[p]][j] * b[j];
                for (int q = 0; q < np; q++) {
                    double v = 0.0;
                    for (int j = 0; j < n; j++)
                        v += col[P[p]][j] * col[P[q]][j];
                    M[p][q] = v;
                }
            }
            for (int p = 0; p < np; p++)
                M[p][p] *= 1.0 + 1e-13;
            if (arw__al_small_solve(np, M, rhs, z) != 0) {
                np--; /* a dependent column: drop it */
                break;
            }
            int allpos = 1;
            for (int p = 0; p < np; p++)
                allpos = allpos && z[p] > 0.0;
            if (allpos) {
                for (int p = 0; p < np; p++)
                    lam[P[p]] = z[p];
                break;
            }
            double alpha = 1.0;
            for (int p = 0; p < np; p++)
                if (z[p] <= 0.0)
                    alpha = fmin(alpha, lam[P[p]] / (lam[P[p]] - z[p]));
            for (int p = 0; p < np; p++)
                lam[P[p]] += alpha * (z[p] - lam[P[p]]);
            int keep = 0;
            for (int p = 0; p < np; p++) {
                if (lam[P[p]] > 1e-300)
                    P[keep++] = P[p];
                else
                    lam[P[p]] = 0.0;
            }
            np = keep;
        }
    }
    double rn = 0.0;
    for (int j = 0; j < n; j++) {
        double r = b[j];
        for (size_t c = 0; c < nc; c++)
            r -= col[c][j] * lam[c];
        rn += r * r;
    }
    return sqrt(rn);
}

/* L(w) = F(w) + sum lam_k G_k(w) over the linear points with lam_k > 0,
 * with its gradient and Hessian. */
static arw_status lagrangian(const arw_allocator *a, const double *lam, const double *w, double *L,
                             double *grad, double *hess)
{
    int n = a->n_var;
    double g[3], h[9], gk[3], hk[9];
    *L = arw__al_objective_full(a, w, g, h);
    for (size_t k = 0; k < a->n_pts; k++) {
        if (!(lam[k] > 0.0))
            continue;
        double gv;
        arw_status st = arw__al_constraint_full(a, &a->pts[k], w, &gv, gk, hk);
        if (st != ARW_OK)
            return st;
        *L += lam[k] * gv;
        for (int p = 0; p < n; p++) {
            g[p] += lam[k] * gk[p];
            for (int q = 0; q < n; q++)
                h[p * n + q] += lam[k] * hk[p * n + q];
        }
    }
    memcpy(grad, g, (size_t)n * sizeof *g);
    memcpy(hess, h, (size_t)n * (size_t)n * sizeof *h);
    return ARW_OK;
}

/* The norm of the gradient g at v with the components that push against
 * an active bound dropped. */
static double projected_norm(const arw_allocator *a, const double *v, const double *g)
{
    double s = 0.0;
    for (int j = 0; j < a->n_var; j++)
        if (!((v[j] <= a->lo[j] && g[j] > 0.0) || (v[j] >= a->hi[j] && g[j] < 0.0)))
            s += g[j] * g[j];
    return sqrt(s);
}

/* A lower bound on min over the box of the convex L(., lam): projected
 * Newton from w, then the bound from the tangent plane at the last iterate,
 *   L(x) >= L(v) + grad L(v) . (x - v)  for every x in the box. */
static arw_status dual_bound(const arw_allocator *a, const double *lam, const double *w0, double *bound)
{
    int n = a->n_var;
    double v[3], L, g[3], H[9];
    memcpy(v, w0, (size_t)n * sizeof *v);
    arw_status st = lagrangian(a, lam, v, &L, g, H);
    for (int it = 0; st == ARW_OK && it < 100; it++) {
        int fr[3], nf = 0;
        for (int j = 0; j < n; j++)
            if (!((v[j] <= a->lo[j] && g[j] > 0.0) || (v[j] >= a->hi[j] && g[j] < 0.0)))
                fr[nf++] = j;
        if (nf == 0)
            break;
        double M[NNLS_MAX][NNLS_MAX], rhs[NNLS_MAX], d[NNLS_MAX], tr = 0.0;
        for (int p = 0; p < nf; p++)
            tr += H[fr[p] * n + fr[p]];
        for (int p = 0; p < nf; p++) {
            rhs[p] = -g[fr[p]];
            for (int q = 0; q < nf; q++)
                M[p][q] = H[fr[p] * n + fr[q]];
            M[p][p] += 1e-12 * fmax(tr, 1e-300);
        }
        if (arw__al_small_solve(nf, M, rhs, d) != 0)
            break;
        /* a step is taken when L decreases, or (near the minimum, where L
         * no longer resolves the change) when L holds and the projected
         * gradient shrinks */
        double pg = projected_norm(a, v, g), step = 1.0;
        double x[3], Lx = L, gx[3], Hx[9];
        int moved = 0;
        for (int ls = 0; ls < 60; ls++, step *= 0.5) {
            memcpy(x, v, sizeof x);
            for (int p = 0; p < nf; p++)
                x[fr[p]] = fmin(a->hi[fr[p]], fmax(a->lo[fr[p]], v[fr[p]] + step * d[p]));
            st = lagrangian(a, lam, x, &Lx, gx, Hx);
            if (st != ARW_OK)
                return st;
            if (Lx < L || (Lx <= L + 4.0 * DBL_EPSILON * fabs(L) && projected_norm(a, x, gx) < pg)) {
                moved = 1;
                break;
            }
        }
        if (!moved)
            break;
        memcpy(v, x, sizeof v);
        L = Lx;
        memcpy(g, gx, sizeof g);
        memcpy(H, Hx, sizeof H);
        if (projected_norm(a, v, g) <= 1e-15)
            break;
    }
    if (st != ARW_OK)
        return st;
    double lb = L;
    for (int j = 0; j < n; j++)
        lb += fmin(g[j] * (a->lo[j] - v[j]), g[j] * (a->hi[j] - v[j]));
    *bound = lb;
    return ARW_OK;
}

/* The multipliers at w (non-negative least squares on the KKT conditions
 * over the nearly active points and bounds), the KKT residual and, for a
 * convex problem, the duality gap. */
#define ACTIVE_TOL 1e-7 /* in G = ln(value^2 / limit^2) */
arw_status arw__al_certify(arw_allocator *a, const double *w, int convex, double *lambda_pt,
                           double *kkt, double *gap)
{
    int n = a->n_var;
    size_t cap = a->n_pts + 6;
    double (*col)[3] = malloc(cap * sizeof *col);
    size_t *which = malloc(cap * sizeof *which); /* point index, or SIZE_MAX for a bound */
    double *lam = malloc(cap * sizeof *lam);
    arw_status st = (!col || !which || !lam) ? ARW_ERR_NO_MEMORY : ARW_OK;
    double gf[3] = {0, 0, 0}, b[3] = {0, 0, 0};
    size_t nc = 0;
    *kkt = NAN;
    *gap = NAN;
    if (st == ARW_OK) {
        arw__al_objective_full(a, w, gf, NULL);
        for (int j = 0; j < n; j++)
            b[j] = -gf[j];
        for (size_t k = 0; st == ARW_OK && k < a->n_pts; k++) {
            double g, gr[3];
            lambda_pt[k] = 0.0;
            if (a->pts[k].trivial)
                continue;
            st = arw__al_constraint_full(a, &a->pts[k], w, &g, gr, NULL);
            if (st == ARW_OK && g > -ACTIVE_TOL) {
                memcpy(col[nc], gr, sizeof gr);
                which[nc++] = k;
            }
        }
        for (int j = 0; j < n; j++) {
            if (w[j] - a->lo[j] <= 1e-9) {
                memset(col[nc], 0, sizeof col[nc]);
                col[nc][j] = -1.0;
                which[nc++] = SIZE_MAX;
            }
            if (a->hi[j] - w[j] <= 1e-9) {
                memset(col[nc], 0, sizeof col[nc]);
                col[nc][j] = 1.0;
                which[nc++] = SIZE_MAX;
            }
        }
    }
    if (st == ARW_OK) {
        double gn = 0.0;
        for (int j = 0; j < n; j++)
            gn += gf[j] * gf[j];
        double res = nnls(n, nc, col, b, lam);
        *kkt = res / fmax(sqrt(gn), 1e-300);
        for (size_t c = 0; c < nc; c++)
            if (which[c] != SIZE_MAX)
                lambda_pt[which[c]] = lam[c];
    }
    if (st == ARW_OK && convex) {
        double lb;
        st = dual_bound(a, lambda_pt, w, &lb);
        if (st == ARW_OK)
            *gap = fmax(0.0, expm1(arw__al_objective_full(a, w, NULL, NULL) - lb));
    }
    free(col);
    free(which);
    free(lam);
    return st;
}
