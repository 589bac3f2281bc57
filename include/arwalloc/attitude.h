/*
 * arwalloc/attitude.h - body-to-navigation attitude (convention stated once).
 *
 *   C_b^n = Rz(-heading) * Rx(pitch) * Ry(roll)
 *
 * Body frame b: x right, y forward, z up.  Heading clockwise from north,
 * pitch positive nose-up, roll positive right-wing-down.  Elementary
 * rotations: Rx(a) = [[1,0,0],[0,c,-s],[0,s,c]], Ry(a) = [[c,0,s],[0,1,0],
 * [-s,0,c]], Rz(a) = [[c,-s,0],[s,c,0],[0,0,1]].  At zero attitude C_b^n = I
 * (x gyro east, y north, z up); heading 90 deg puts the y (forward) axis on
 * east.
 */
#ifndef ARWALLOC_ATTITUDE_H
#define ARWALLOC_ATTITUDE_H

#include "arwalloc/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Given angles in rad (finite).  Returned: c_bn, row = navigation axis (E, N,
 * U), column = body axis (x, y, z).  ARW_ERR_NOT_FINITE leaves c_bn unchanged. */
ARW_API arw_status arw_attitude_dcm(double heading_rad, double pitch_rad, double roll_rad,
                                    double c_bn[3][3]);

/* Heading, pitch and roll (rad) of a C_b^n (the inverse of arw_attitude_dcm):
 * heading in (-pi, pi], pitch in [-pi/2, pi/2], roll in (-pi, pi].  At pitch
 * +-90 deg only one rotation about the vertical is defined: roll is 0 then
 * and heading takes it all. */
ARW_API void arw_attitude_angles(double c_bn[3][3], double *heading_rad, double *pitch_rad,
                                 double *roll_rad);

#ifdef __cplusplus
}
#endif
#endif
