/* eq8_ref.h - the Eq. 8 system matrix for the tests, built independently of
 * src/model/system.c (which writes the paper's blocks A1..A4 entry by entry):
 * here from the psi-angle error equations of a stationary local-level INS
 * (navigation frame East-North-Up), written in vector form,
 *
 *   psi'  = -omega_ie x psi + d_omega_ie + d_omega_en (+ w, the rate noise)
 *   dv'   = f x psi - 2 omega_ie x dv,         dv = (dvE, dvN, 0)
 *   dL'   = dvN / R,      dlambda' = dvE / (R cos L)
 *
 * with the Earth rate omega_ie = wE (0, cos L, sin L), the specific force at
 * rest f = (0, 0, g), the Earth-rate error of a latitude error
 * d_omega_ie = wE (0, -sin L, cos L) dL and the transport-rate error of a
 * velocity error d_omega_en = (-dvN, dvE, dvE tan L) / R.  The vertical
 * channel is left out (Eq. 8).  Column j of A is the rate of the state e_j,
 * state X = [psiE psiN psiU dvE dvN dL dlambda].
 *
 * test_expm.c checks this matrix against arw_model_system_matrix() (entry by
 * entry) and against the characteristic polynomial of docs/models.md. */
#ifndef ARW_TEST_EQ8_REF_H
#define ARW_TEST_EQ8_REF_H

#include <math.h>

/* c = a x b */
static inline void eq8_cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* xdot = A x from the error equations above. */
static inline void eq8_error_rates(double lat_rad, double radius_m, double gravity_mps2,
                                   double earth_rate, const double x[7], double xdot[7])
{
    const double sl = sin(lat_rad), cl = cos(lat_rad), tl = tan(lat_rad);
    const double psi[3] = {x[0], x[1], x[2]}, dv[3] = {x[3], x[4], 0.0}, dlat = x[5];
    const double w_ie[3] = {0.0, earth_rate * cl, earth_rate * sl};
    const double f[3] = {0.0, 0.0, gravity_mps2};
    const double dw_ie[3] = {0.0, -earth_rate * sl * dlat, earth_rate * cl * dlat};
    const double dw_en[3] = {-dv[1] / radius_m, dv[0] / radius_m, dv[0] * tl / radius_m};
    double w_x_psi[3], f_x_psi[3], w_x_dv[3];
    eq8_cross(w_ie, psi, w_x_psi);
    eq8_cross(f, psi, f_x_psi);
    eq8_cross(w_ie, dv, w_x_dv);
    for (int i = 0; i < 3; i++)
        xdot[i] = -w_x_psi[i] + dw_ie[i] + dw_en[i];
    for (int i = 0; i < 2; i++)
        xdot[3 + i] = f_x_psi[i] - 2.0 * w_x_dv[i];
    xdot[5] = dv[1] / radius_m;
    xdot[6] = dv[0] / (radius_m * cl);
}

/* a = A of Eq. 8, column by column. */
static inline void eq8_reference_matrix(double lat_rad, double radius_m, double gravity_mps2,
                                        double earth_rate, double a[7][7])
{
    for (int j = 0; j < 7; j++) {
        double e[7] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, col[7];
        e[j] = 1.0;
        eq8_error_rates(lat_rad, radius_m, gravity_mps2, earth_rate, e, col);
        for (int i = 0; i < 7; i++)
            a[i][j] = col[i];
    }
}

#endif
