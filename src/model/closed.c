/*
 * closed.c - the complete closed-form response of Eq. 8 (the CLOSED model).
 *
 * Departure from the paper: Eq. 14 lists eleven of the twenty-one weight
 * functions, with the approximate frequencies omega_s +- omega_f.  Here every
 * output responds to every axis, with the exact modal frequencies of A
 * (docs/derivations.md, section 3):
 *   0,  +-j Omega,  +-j (W - wf),  +-j (W + wf),   W = sqrt(ws^2 + wf^2),
 * so the characteristic polynomial is lambda (lambda^2 + Omega^2) Q4(lambda)
 * with Q4(lambda) = (lambda^2 + ws^2)^2 + 4 wf^2 lambda^2.
 *
 * Spectral (Sylvester) decomposition, the Schuler-Foucault pair kept
 * together so that nothing divides by wf:
 *   E0   = (A^2 + Omega^2 I) Q4(A) / (Omega^2 ws^4)          (eigenvalue 0)
 *   EOm  = A^2 Q4(A) / (-Omega^2 Q4(j Omega))                (+-j Omega)
 *   ESF  = I - E0 - EOm                                      (the quartet)
 *   exp(A s) = E0 + EOm cos(Omega s) + (A EOm / Omega) sin(Omega s)
 *            + [y0(s) I + y1(s) A + y2(s) A^2 + y3(s) A^3] ESF
 * where on the quartet's subspace (A^4 + a2 A^2 + a0 = 0, a2 = 2 ws^2 +
 * 4 wf^2, a0 = ws^4) the resolvent gives y3 = h, y2 = h', y1 = h'' + a2 h,
 * y0 = h''' + a2 h', with h = L^-1[1/Q4(s)]:
 *   h(s) = [sin(W s) cos(wf s)/W - cos(W s) sin(wf s)/wf] / (2 ws^2),
 * finite as wf -> 0.  Derivatives act on the basis coefficients exactly.
 *
 * F(s) = H exp(A s) B, B = [I3; 0].  The variance integrals of Eq. 13 are
 * then quadratic forms in the Gram matrix of gram.c.  For W s < 1 the
 * modal form is a difference of large terms (a position response that starts
 * like g t^2/2 is R (1 - cos) in modal form), so there the Taylor series
 * F(s) = sum_n H A^n B s^n / n! is used (26 terms: truncation below 1e-20
 * at W s = 1).
 */
#include <math.h>
#include <string.h>

#include "model/model_internal.h"

const int arw__moment_out[ARW_MOMENT_COUNT][2] = {
    {ARW_OUT_POSITION_EAST, ARW_OUT_POSITION_EAST}, {ARW_OUT_POSITION_NORTH, ARW_OUT_POSITION_NORTH},
    {ARW_OUT_VELOCITY_EAST, ARW_OUT_VELOCITY_EAST}, {ARW_OUT_VELOCITY_NORTH, ARW_OUT_VELOCITY_NORTH},
    {ARW_OUT_HEADING, ARW_OUT_HEADING},             {ARW_OUT_TILT_EAST, ARW_OUT_TILT_EAST},
    {ARW_OUT_TILT_NORTH, ARW_OUT_TILT_NORTH},       {ARW_OUT_POSITION_EAST, ARW_OUT_POSITION_NORTH},
    {ARW_OUT_VELOCITY_EAST, ARW_OUT_VELOCITY_NORTH},
};

static void mat_mul(double a[7][7], double b[7][7], double c[7][7])
{
    double t[7][7];
    for (int i = 0; i < 7; i++)
        for (int j = 0; j < 7; j++) {
            double s = 0.0;
            for (int k = 0; k < 7; k++)
                s += a[i][k] * b[k][j];
            t[i][j] = s;
        }
    memcpy(c, t, sizeof t);
}

/* Output map H: the value of output o for state x. */
static double output_of_state(const arw_model *m, int o, const double x[7])
{
    double h[7], y = 0.0;
    arw__output_row(m, o, h);
    for (int i = 0; i < 7; i++)
        y += h[i] * x[i];
    return y;
}

/* v' for f = sum v_j phi_j over the quartet (phi3..phi6, stored at 0..3):
 *   phi3' = -W phi4 - wf^2 phi5,  phi4' = W phi3 - wf^2 phi6,
 *   phi5' = phi3 - W phi6,        phi6' = W phi5 + phi4. */
static void quartet_derivative(double W, double wf2, const double v[4], double d[4])
{
    double r[4];
    r[0] = W * v[1] + v[2];
    r[1] = -W * v[0] + v[3];
    r[2] = -wf2 * v[0] + W * v[3];
    r[3] = -wf2 * v[1] - W * v[2];
    memcpy(d, r, sizeof r);
}

arw_status arw__closed_init(arw_model *m)
{
    const double om = m->omega_, ws2 = m->ws_ * m->ws_, wf2 = m->wf_ * m->wf_, W = m->w_;
    double I[7][7] = {{0}}, A[7][7], A2[7][7], A3[7][7], Q4[7][7], T[7][7];
    double E0[7][7], EOm[7][7], AEOm[7][7], ESF[7][7];
    memcpy(A, m->a_, sizeof A);
    for (int i = 0; i < 7; i++)
        I[i][i] = 1.0;
    mat_mul(A, A, A2);
    mat_mul(A2, A, A3);
    /* Q4(A) = (A^2 + ws^2 I)^2 + 4 wf^2 A^2 */
    for (int i = 0; i < 7; i++)
        for (int j = 0; j < 7; j++)
            T[i][j] = A2[i][j] + ws2 * I[i][j];
    mat_mul(T, T, Q4);
    for (int i = 0; i < 7; i++)
        for (int j = 0; j < 7; j++)
            Q4[i][j] += 4.0 * wf2 * A2[i][j];
    /* E0 = (A^2 + Omega^2 I) Q4(A) / (Omega^2 ws^4) */
    for (int i = 0; i < 7; i++)
        for (int j = 0; j < 7; j++)
            T[i][j] = A2[i][j] + om * om * I[i][j];
    mat_mul(T, Q4, E0);
    /* EOm = A^2 Q4(A) / (-Omega^2 Q4(j Omega)), Q4(j Omega) = (ws^2 - Omega^2)^2 - 4 wf^2 Omega^2 */
    mat_mul(A2, Q4, EOm);
    double q4jom = (ws2 - om * om) * (ws2 - om * om) - 4.0 * wf2 * om * om;
    for (int i = 0; i < 7; i++)
        for (int j = 0; j < 7; j++) {
            E0[i][j] /= om * om * ws2 * ws2;
            EOm[i][j] /= -om * om * q4jom;
        }
    for (int i = 0; i < 7; i++)
        for (int j = 0; j < 7; j++)
            ESF[i][j] = I[i][j] - E0[i][j] - EOm[i][j];
    mat_mul(A, EOm, AEOm);

    /* y_k over (phi3..phi6): h = (phi4/W - phi5)/(2 ws^2) */
    double h[4] = {0.0, 1.0 / (W * 2.0 * ws2), -1.0 / (2.0 * ws2), 0.0}, h1[4], h2[4], h3[4];
    quartet_derivative(W, wf2, h, h1);
    quartet_derivative(W, wf2, h1, h2);
    quartet_derivative(W, wf2, h2, h3);
    const double a2 = 2.0 * ws2 + 4.0 * wf2;
    double y[4][4];
    for (int j = 0; j < 4; j++) {
        y[0][j] = h3[j] + a2 * h1[j];
        y[1][j] = h2[j] + a2 * h[j];
        y[2][j] = h1[j];
        y[3][j] = h[j];
    }
    /* P_k = A^k ESF */
    double P[4][7][7];
    memcpy(P[0], ESF, sizeof ESF);
    mat_mul(A, ESF, P[1]);
    mat_mul(A2, ESF, P[2]);
    mat_mul(A3, ESF, P[3]);

    /* coef_[o][a][basis]: column a of the state response (B = [I3; 0]) */
    for (int a = 0; a < 3; a++) {
        double col[ARW_BASIS][7];
        for (int i = 0; i < 7; i++) {
            col[0][i] = E0[i][a];
            col[1][i] = EOm[i][a];
            col[2][i] = AEOm[i][a] / om;
            for (int j = 0; j < 4; j++)
                col[3 + j][i] = y[0][j] * P[0][i][a] + y[1][j] * P[1][i][a] +
                                y[2][j] * P[2][i][a] + y[3][j] * P[3][i][a];
        }
        for (int o = 0; o < ARW_OUTPUT_COUNT; o++)
            for (int b = 0; b < ARW_BASIS; b++)
                m->coef_[o][a][b] = output_of_state(m, o, col[b]);
    }
    /* the full state transition in the same basis */
    for (int i = 0; i < 7; i++)
        for (int k = 0; k < 7; k++) {
            m->phi_[0][i][k] = E0[i][k];
            m->phi_[1][i][k] = EOm[i][k];
            m->phi_[2][i][k] = AEOm[i][k] / om;
            for (int j = 0; j < 4; j++)
                m->phi_[3 + j][i][k] = y[0][j] * P[0][i][k] + y[1][j] * P[1][i][k] +
                                       y[2][j] * P[2][i][k] + y[3][j] * P[3][i][k];
        }

    /* Taylor: X_0 = B, X_{n+1} = A X_n / (n + 1); f_n = H X_n */
    for (int a = 0; a < 3; a++) {
        double x[7] = {0}, nx[7];
        x[a] = 1.0;
        for (int n = 0; n < ARW_TAYLOR_TERMS; n++) {
            for (int o = 0; o < ARW_OUTPUT_COUNT; o++)
                m->taylor_[o][a][n] = output_of_state(m, o, x);
            for (int i = 0; i < 7; i++) {
                double s = 0.0;
                for (int k = 0; k < 7; k++)
                    s += A[i][k] * x[k];
                nx[i] = s / (n + 1.0);
            }
            memcpy(x, nx, sizeof x);
        }
    }
    for (int o = 0; o < ARW_OUTPUT_COUNT; o++)
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < ARW_BASIS; b++)
                if (!isfinite(m->coef_[o][a][b]))
                    return ARW_ERR_NUMERICAL;
    return ARW_OK;
}

void arw__closed_resp(const arw_model *m, int o, int a, arw__resp *r)
{
    memcpy(r->c, m->coef_[o][a], sizeof r->c);
    memcpy(r->f, m->taylor_[o][a], sizeof r->f);
}

void arw__closed_pairs(const arw_model *m, double t, const arw__resp *const *x,
                       const arw__resp *const *y, size_t n, double *out)
{
    if (m->w_ * t >= ARW_TAYLOR_SWITCH) {
        arw__rates r = {m->omega_, m->w_, m->wf_};
        double G[ARW_BASIS][ARW_BASIS];
        arw__gram(&r, t, G);
        for (size_t k = 0; k < n; k++) {
            double s = 0.0;
            for (int i = 0; i < ARW_BASIS; i++) {
                double gy = 0.0;
                for (int j = 0; j < ARW_BASIS; j++)
                    gy += G[i][j] * y[k]->c[j];
                s += x[k]->c[i] * gy;
            }
            out[k] = s;
        }
        return;
    }
    /* integral_0^t (sum_i f_i s^i)(sum_j g_j s^j) ds = t sum_ij (f_i t^i)(g_j t^j)/(i+j+1) */
    for (size_t k = 0; k < n; k++) {
        double fx[ARW_TAYLOR_TERMS], fy[ARW_TAYLOR_TERMS], p = 1.0;
        for (int i = 0; i < ARW_TAYLOR_TERMS; i++) {
            fx[i] = x[k]->f[i] * p;
            fy[i] = y[k]->f[i] * p;
            p *= t;
        }
        double s = 0.0;
        /* smallest terms first */
        for (int d = 2 * ARW_TAYLOR_TERMS - 2; d >= 0; d--) {
            double c = 0.0;
            int lo = d - (ARW_TAYLOR_TERMS - 1) > 0 ? d - (ARW_TAYLOR_TERMS - 1) : 0;
            int hi = d < ARW_TAYLOR_TERMS - 1 ? d : ARW_TAYLOR_TERMS - 1;
            for (int i = lo; i <= hi; i++)
                c += fx[i] * fy[d - i];
            s += c / (d + 1.0);
        }
        out[k] = s * t;
    }
}
