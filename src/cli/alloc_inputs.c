/*
 * cli/alloc_inputs.c - profiles, requirements and cost model for the
 * allocating subcommands (see alloc_inputs.h).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/alloc_inputs.h"
#include "cli/files.h"
#include "default_mission.h"

cli_exit alloc_inputs_add_profile(const char **profiles, size_t *n_profiles, const char *path,
                                  cli_error *err)
{
    if (*n_profiles == ALLOC_MAX_PROFILES) {
        char q[CLI_QUOTE_SIZE];
        cli_error_set(err, "'%s': too many profiles (allowed: at most %d)",
                      cli_quote(q, path, strlen(path)), ALLOC_MAX_PROFILES);
        return CLI_EXIT_USAGE;
    }
    profiles[(*n_profiles)++] = path;
    return CLI_EXIT_OK;
}

cli_exit alloc_inputs_load(const char *const *profiles, size_t n_profiles,
                           const char *requirements_path, const char *cost_path,
                           arw_mission **missions, size_t *n_missions,
                           arw_requirement_set **reqs, arw_requirement_set **shared_reqs,
                           arw_cost_model **cost, cli_error *err)
{
    char msg[512];
    arw_status st;
    if (n_profiles == 0) {
        st = arw_mission_parse((const char *)arw_default_mission, sizeof arw_default_mission,
                               "default mission", NULL, &missions[0], msg, sizeof msg);
        if (st != ARW_OK) {
            cli_error_set(err, "%s", msg);
            return CLI_EXIT_FAILURE;
        }
        *n_missions = 1;
    }
    for (size_t i = 0; i < n_profiles; i++) {
        st = arw_mission_load(profiles[i], &missions[i], msg, sizeof msg);
        if (st != ARW_OK) {
            cli_error_set(err, "%s", msg);
            return st == ARW_ERR_NO_MEMORY ? CLI_EXIT_FAILURE : CLI_EXIT_USAGE;
        }
        *n_missions = i + 1;
    }
    size_t len = 0;
    if (requirements_path) {
        char *text = cli_read_file(requirements_path, CLI_FILE_OPTION_FIRST, "--requirements",
                                   ARW_PROFILE_MAX_BYTES, ARW_PROFILE_MAX_BYTES >> 20, &len, err);
        if (!text)
            return CLI_EXIT_USAGE;
        st = arw_requirements_parse(text, len, requirements_path, 0.0, shared_reqs, msg, sizeof msg);
        free(text);
        if (st != ARW_OK) {
            cli_error_set(err, "%s", msg);
            return CLI_EXIT_USAGE;
        }
    }
    for (size_t i = 0; i < *n_missions; i++) {
        const char *label = n_profiles ? profiles[i] : "default mission";
        if (*shared_reqs) {
            st = arw_requirements_check_duration(*shared_reqs, arw_mission_duration_s(missions[i]),
                                                 requirements_path, msg, sizeof msg);
            if (st != ARW_OK) {
                cli_error_set(err, "%s (mission %s)", msg, label);
                return CLI_EXIT_USAGE;
            }
            continue;
        }
        if (!arw_mission_requirements_json(missions[i])) {
            cli_error_set(err, "%s: no requirements (give them in the profile's \"requirements\" "
                          "or with --requirements FILE)", label);
            return CLI_EXIT_USAGE;
        }
        /* messages say $.requirements[i], as in the profile */
        st = arw_requirements_parse_mission(missions[i], label, &reqs[i], msg, sizeof msg);
        if (st != ARW_OK) {
            cli_error_set(err, "%s", msg);
            return CLI_EXIT_USAGE;
        }
    }
    if (!cost) /* the caller needs no cost model */
        return CLI_EXIT_OK;
    if (cost_path) {
        char *text = cli_read_file(cost_path, CLI_FILE_OPTION_FIRST, "--cost",
                                   ARW_PROFILE_MAX_BYTES, ARW_PROFILE_MAX_BYTES >> 20, &len, err);
        if (!text)
            return CLI_EXIT_USAGE;
        st = arw_cost_parse(text, len, cost_path, cost, msg, sizeof msg);
        free(text);
    } else {
        const char *cj = NULL, *label = NULL;
        for (size_t i = 0; i < *n_missions && !cj; i++) {
            cj = arw_mission_cost_json(missions[i]);
            label = n_profiles ? profiles[i] : "default mission";
        }
        if (!cj) {
            cli_error_set(err, "no cost model (give one in a profile's \"cost\" or with --cost FILE)");
            return CLI_EXIT_USAGE;
        }
        st = arw_cost_parse(cj, strlen(cj), label, cost, msg, sizeof msg);
    }
    if (st != ARW_OK) {
        cli_error_set(err, "%s", msg);
        return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}
