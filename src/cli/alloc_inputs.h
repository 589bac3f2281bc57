/*
 * cli/alloc_inputs.h - what 'arwalloc allocate' and 'arwalloc sweep' read
 * before they allocate (arw_inputs_load, arwalloc/io.h): the mission
 * profiles (or the built-in default mission), their requirements (each
 * profile's own, or one --requirements file for all) and the cost model
 * (--cost, or the first profile's).
 *
 * Nothing here prints: failures are described in a cli_error.
 */
#ifndef ARW_CLI_ALLOC_INPUTS_H
#define ARW_CLI_ALLOC_INPUTS_H

#include <stdbool.h>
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
 * "default mission"), the requirements (requirements_path, or each
 * profile's) and, with with_cost, the cost model (cost_path, or the first
 * profile's) into *out (the caller releases it with arw_inputs_destroy).
 * CLI_EXIT_USAGE for bad input, CLI_EXIT_FAILURE when out of memory. */
cli_exit alloc_inputs_load(const char *const *profiles, size_t n_profiles,
                           const char *requirements_path, const char *cost_path, bool with_cost,
                           arw_inputs **out, cli_error *err);

#endif
