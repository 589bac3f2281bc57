/* fuzz_profile.c - libFuzzer harness for the mission-profile loader.
 *
 * Input starting with 't' (a CSV starts with its header "time_s,..."): the
 * attitude CSV reader, fed in chunks of 1 to 13 bytes so that every line can
 * straddle a chunk boundary, for a 60 s mission.  Any other input: a
 * profile, through arw_mission_parse (label "fuzz").  A relative
 * "samples_csv" is resolved against $ARW_FUZZ_BASE_DIR (unset: the current
 * directory); inputs whose "samples_csv" is absolute or climbs with ".."
 * are skipped, so the fuzzer cannot open devices or FIFOs and block.
 *
 * Beyond crashes, leaks and undefined behaviour it checks the contract:
 * every failure has a one-line message that starts with the label, the
 * mission is NULL, and ARW_ERR_NO_MEMORY never happens (nothing here runs
 * out of memory, so it would mean that cJSON refused text the loader's own
 * syntax check accepted).  On success the getters and the history are
 * exercised.
 *
 * Build and run (clang; from the repository root; the seed corpus is copied
 * so that the fuzzer's new inputs do not land in the repository):
 *   clang -g -O1 -fsanitize=fuzzer,address,undefined -I include -I src \
 *     tests/fuzz_profile.c src/io/json_util.c src/io/profile.c src/io/profile_attitude.c \
 *     src/io/csv_attitude.c $(ls src/mission/[a-z]*.c src/core/[a-z]*.c) \
 *     -lcjson -lm -o fuzz_profile
 *   cp -r tests/fuzz_corpus "$TMP/corpus"
 *   ARW_FUZZ_BASE_DIR=tests/profile_cases ./fuzz_profile -max_total_time=30 "$TMP/corpus"
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "arwalloc/mission.h"
#include "io/io_internal.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A failure's message: one line, starting with label or, for a CSV's own
 * messages, with other (the CSV path starts with the base directory). */
static void check_message(arw_status st, const char *err, const char *label, const char *other)
{
    if (st == ARW_OK)
        return;
    int prefix_ok = strncmp(err, label, strlen(label)) == 0 ||
                    (other && strncmp(err, other, strlen(other)) == 0);
    if (st == ARW_ERR_NO_MEMORY || err[0] == '\0' || strchr(err, '\n') != NULL || !prefix_ok) {
        fprintf(stderr, "contract broken: status %d, message '%s'\n", (int)st, err);
        abort();
    }
}

/* 1 if the profile names a CSV the harness should not open. */
static int unsafe_csv(const uint8_t *data, size_t size)
{
    if (size == 0 || memchr(data, '\0', size) != NULL)
        return 0; /* the loader rejects it before any file is opened */
    cJSON *root = cJSON_ParseWithLength((const char *)data, size);
    if (!root)
        return 0;
    const cJSON *att = cJSON_GetObjectItemCaseSensitive(root, "attitude");
    const cJSON *csv = cJSON_GetObjectItemCaseSensitive(att, "samples_csv");
    int unsafe = 0;
    if (cJSON_IsString(csv) && csv->valuestring)
        unsafe = csv->valuestring[0] == '/' || strstr(csv->valuestring, "..") != NULL;
    cJSON_Delete(root);
    return unsafe;
}

static void fuzz_csv(const uint8_t *data, size_t size)
{
    char err[512] = "";
    arw__csv_reader rd;
    arw__csv_init(&rd, "fuzz.csv", 60.0, err, sizeof err);
    arw_status st = ARW_OK;
    size_t chunk = 1 + size % 13;
    for (size_t i = 0; i < size && st == ARW_OK; i += chunk)
        st = arw__csv_feed(&rd, (const char *)data + i, size - i < chunk ? size - i : chunk);
    arw_attitude_sample *s = NULL;
    size_t n = 0;
    if (st == ARW_OK)
        st = arw__csv_finish(&rd, &s, &n);
    arw__csv_release(&rd);
    check_message(st, err, "fuzz.csv", NULL);
    if (st == ARW_OK) {
        arw_history *h = NULL;
        if (arw_history_from_samples(s, n, 60.0, &h, err, sizeof err) != ARW_OK)
            abort(); /* the reader accepted what the constructor refuses */
        arw_history_destroy(h);
    }
    free(s);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 0 && data[0] == 't') {
        fuzz_csv(data, size);
        return 0;
    }
    if (unsafe_csv(data, size))
        return 0;
    char err[1024] = "";
    arw_mission *m = NULL;
    const char *base_dir = getenv("ARW_FUZZ_BASE_DIR");
    arw_status st = arw_mission_parse((const char *)data, size, "fuzz", base_dir, &m, err,
                                      sizeof err);
    check_message(st, err, "fuzz", base_dir ? base_dir : "");
    if ((st == ARW_OK) != (m != NULL))
        abort();
    if (m) {
        const arw_history *h = arw_mission_history(m);
        double d = arw_mission_duration_s(m), c[3][3], k[3];
        if (!h || arw_history_dcm(h, 0.0, c) != ARW_OK || arw_history_dcm(h, d, c) != ARW_OK ||
            arw_history_dcm(h, 0.5 * d, c) != ARW_OK)
            abort();
        (void)arw_mission_gyros(m, k);
        (void)arw_mission_earth(m);
        const char *req = arw_mission_requirements_json(m), *cost = arw_mission_cost_json(m);
        if ((req && !req[0]) || (cost && !cost[0]) || !arw_mission_name(m) ||
            !arw_mission_description(m))
            abort();
        arw_mission_destroy(m);
    }
    return 0;
}
