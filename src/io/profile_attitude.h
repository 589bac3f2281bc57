/*
 * io/profile_attitude.h - internal: the reader of a mission profile's
 * "attitude" member, for io/profile.c.
 */
#ifndef ARW_IO_PROFILE_ATTITUDE_H
#define ARW_IO_PROFILE_ATTITUDE_H

#include <cjson/cJSON.h>

#include "arwalloc/mission.h"
#include "arwalloc/sha256.h"
#include "io/json_util.h"

/* root["attitude"] over a mission of duration_s -> *h: one of "segments",
 * "pattern", "samples", "samples_csv" (a path relative to c->base_dir) or
 * "rotation"; absent: level at heading 0 throughout.  For "samples_csv",
 * *csv_path (malloc'd, the caller frees) is the file read and csv_sha256
 * the hex digest of its bytes.  On error the message is in c (with the
 * JSON path) and *h is untouched. */
arw_status arw__profile_attitude(arw__jctx *c, const cJSON *root, double duration_s,
                                 arw_history **h, char **csv_path,
                                 char csv_sha256[ARW_SHA256_HEX_SIZE]);

#endif
