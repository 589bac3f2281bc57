/*
 * cli/alloc_inputs.h - what 'arwalloc allocate' and 'arwalloc sweep' read
 * before they allocate: the mission profiles (or the built-in default
 * mission), their requirements (each profile's own, or one --requirements
 * file for all) and the cost model (--cost, or the first profile's).
 *
 * Nothing here prints: failures are described in a cli_error.  The caller
 * owns what is loaded and releases it (arw_*_destroy) on success and on
 * failure alike: every slot that was not filled is NULL.
 */
#ifndef ARW_CLI_ALLOC_INPUTS_H
#define ARW_CLI_ALLOC_INPUTS_H

#include <stddef.h>

#include <arwalloc/arwalloc.h>

#include "cli/args.h"
#include "cli/cli.h"

/* The most profiles one command line may name. */
#define ALLOC_MAX_PROFILES 64

/* A positional argument: one more profile path in profiles[*n_profiles]
 * (room for ALLOC_MAX_PROFILES), or CLI_EXIT_USAGE with "'PATH': too many
 * profiles (allowed: at most 64)". */
cli_exit alloc_inputs_add_profile(const char **profiles, size_t *n_profiles, const char *path,
                                  cli_error *err);

/* Loads n_profiles profiles (none: the built-in default mission, label
 * "default mission") into missions[] and *n_missions; requirements: with
 * requirements_path, one set in *shared_reqs checked against every
 * mission's duration, else each profile's own in reqs[i]; the cost model in
 * *cost (cost_path, or the first profile that has one; cost NULL: none is
 * loaded).  missions[] and
 * reqs[] have room for max(n_profiles, 1) entries and start NULL.
 * CLI_EXIT_USAGE for bad input, CLI_EXIT_FAILURE when out of memory. */
cli_exit alloc_inputs_load(const char *const *profiles, size_t n_profiles,
                           const char *requirements_path, const char *cost_path,
                           arw_mission **missions, size_t *n_missions,
                           arw_requirement_set **reqs, arw_requirement_set **shared_reqs,
                           arw_cost_model **cost, cli_error *err);

#endif
