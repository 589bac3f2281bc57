/*
 * mission/mission_internal.h - what only the profile reader adds to a
 * mission it has built (not installed).
 */
#ifndef ARW_MISSION_MISSION_INTERNAL_H
#define ARW_MISSION_MISSION_INTERNAL_H

#include "arwalloc/mission.h"

/* The profile's "requirements" and "cost" members as JSON text, and its
 * attitude CSV's path and digest (each NULL when absent); the mission takes
 * the three strings (malloc'd) and copies the digest.  Called once, before
 * the mission is handed out. */
void arw__mission_attach(arw_mission *m, char *requirements_json, char *cost_json,
                         char *attitude_csv_path, const char *attitude_csv_sha256);

#endif
