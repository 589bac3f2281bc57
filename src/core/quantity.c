/*
 * core/quantity.c - the quantity tables (arwalloc/quantity.h).
 */
#include <math.h>

#include "arwalloc/quantity.h"
#include "core/core_internal.h"

const char *const arw__quantity_names[ARW_QUANTITY_COUNT] = {
    "position_east", "position_north", "position_horizontal",
    "velocity_east", "velocity_north", "velocity_horizontal",
    "heading",       "tilt_east",      "tilt_north"};

static const struct {
    const char *key, *unit;
    double per_si;
    arw_output east, north;
} table[ARW_QUANTITY_COUNT] = {
    [ARW_Q_POSITION_EAST] = {"position_east_m", "m", 1.0, ARW_OUT_POSITION_EAST,
                             ARW_OUT_POSITION_EAST},
    [ARW_Q_POSITION_NORTH] = {"position_north_m", "m", 1.0,
                              ARW_OUT_POSITION_NORTH, ARW_OUT_POSITION_NORTH},
    [ARW_Q_POSITION_HORIZONTAL] = {"position_horizontal_m", "m", 1.0,
                                   ARW_OUT_POSITION_EAST, ARW_OUT_POSITION_NORTH},
    [ARW_Q_VELOCITY_EAST] = {"velocity_east_mps", "m/s", 1.0,
                             ARW_OUT_VELOCITY_EAST, ARW_OUT_VELOCITY_EAST},
    [ARW_Q_VELOCITY_NORTH] = {"velocity_north_mps", "m/s", 1.0,
                              ARW_OUT_VELOCITY_NORTH, ARW_OUT_VELOCITY_NORTH},
    [ARW_Q_VELOCITY_HORIZONTAL] = {"velocity_horizontal_mps", "m/s", 1.0,
                                   ARW_OUT_VELOCITY_EAST, ARW_OUT_VELOCITY_NORTH},
    [ARW_Q_HEADING] = {"heading_deg", "deg", 1.0 / ARW_DEG_TO_RAD, ARW_OUT_HEADING,
                       ARW_OUT_HEADING},
    [ARW_Q_TILT_EAST] = {"tilt_east_deg", "deg", 1.0 / ARW_DEG_TO_RAD, ARW_OUT_TILT_EAST,
                         ARW_OUT_TILT_EAST},
    [ARW_Q_TILT_NORTH] = {"tilt_north_deg", "deg", 1.0 / ARW_DEG_TO_RAD,
                          ARW_OUT_TILT_NORTH, ARW_OUT_TILT_NORTH},
};

static const arw_quantity of_output[ARW_OUTPUT_COUNT] = {
    ARW_Q_POSITION_EAST, ARW_Q_POSITION_NORTH, ARW_Q_VELOCITY_EAST, ARW_Q_VELOCITY_NORTH,
    ARW_Q_HEADING,       ARW_Q_TILT_EAST,      ARW_Q_TILT_NORTH};

static int valid(arw_quantity q)
{
    return (unsigned)q < ARW_QUANTITY_COUNT;
}

const char *arw_quantity_name(arw_quantity q)
{
    return valid(q) ? arw__quantity_names[q] : "unknown";
}

const char *arw_quantity_key(arw_quantity q)
{
    return valid(q) ? table[q].key : "unknown";
}

const char *arw_quantity_unit(arw_quantity q)
{
    return valid(q) ? table[q].unit : "";
}

double arw_quantity_unit_per_si(arw_quantity q)
{
    return valid(q) ? table[q].per_si : (double)NAN;
}

int arw_quantity_is_horizontal(arw_quantity q)
{
    return q == ARW_Q_POSITION_HORIZONTAL || q == ARW_Q_VELOCITY_HORIZONTAL;
}

arw_status arw_quantity_outputs(arw_quantity q, arw_output *east, arw_output *north)
{
    if (!valid(q) || !east || !north)
        return ARW_ERR_INVALID_ARGUMENT;
    *east = table[q].east;
    *north = table[q].north;
    return ARW_OK;
}

arw_quantity arw_output_quantity(arw_output output)
{
    return (unsigned)output < ARW_OUTPUT_COUNT ? of_output[output] : ARW_QUANTITY_COUNT;
}

const char *arw_output_key(arw_output output)
{
    return arw_quantity_key(arw_output_quantity(output));
}
