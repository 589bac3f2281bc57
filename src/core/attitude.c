/* attitude.c - C_b^n from heading, pitch, roll (convention in attitude.h). */
#include "arwalloc/attitude.h"

#include <math.h>
#include <string.h>

static void matmul3(double a[3][3], double b[3][3], double c[3][3])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
}

arw_status arw_attitude_dcm(double heading_rad, double pitch_rad, double roll_rad,
                            double c_bn[3][3])
{
    if (!c_bn)
        return ARW_ERR_INVALID_ARGUMENT;
    if (!isfinite(heading_rad) || !isfinite(pitch_rad) || !isfinite(roll_rad))
        return ARW_ERR_NOT_FINITE;
    /* C_b^n = Rz(-heading) Rx(pitch) Ry(roll) */
    double ch = cos(-heading_rad), sh = sin(-heading_rad);
    double cp = cos(pitch_rad), sp = sin(pitch_rad);
    double cr = cos(roll_rad), sr = sin(roll_rad);
    double rz[3][3] = {{ch, -sh, 0}, {sh, ch, 0}, {0, 0, 1}};
    double rx[3][3] = {{1, 0, 0}, {0, cp, -sp}, {0, sp, cp}};
    double ry[3][3] = {{cr, 0, sr}, {0, 1, 0}, {-sr, 0, cr}};
    double t[3][3], c[3][3];
    matmul3(rz, rx, t);
    matmul3(t, ry, c);
    memcpy(c_bn, c, sizeof c);
    return ARW_OK;
}

/* The inverse, from row U = [-cos p sin r, sin p, cos p cos r] and column
 * y = [sin h cos p, cos h cos p, sin p].  Pitch by atan2 against
 * cos p = hypot(C[U][x], C[U][z]), well conditioned near +-90 deg; there only
 * h - r is defined, and column x = Rz(-h) e_x = [cos h, -sin h, 0] gives h. */
void arw_attitude_angles(double c_bn[3][3], double *heading_rad, double *pitch_rad,
                         double *roll_rad)
{
    double cp = hypot(c_bn[2][0], c_bn[2][2]);
    double h;
    *pitch_rad = atan2(c_bn[2][1], cp);
    if (cp > 1e-12) {
        double r = atan2(-c_bn[2][0], c_bn[2][2]);
        *roll_rad = r <= -ARW_PI ? r + 2.0 * ARW_PI : r;
        h = atan2(c_bn[0][1], c_bn[1][1]);
    } else {
        *roll_rad = 0.0;
        h = atan2(-c_bn[1][0], c_bn[0][0]);
    }
    *heading_rad = h <= -ARW_PI ? h + 2.0 * ARW_PI : h;
}
