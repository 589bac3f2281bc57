/*
 * arwalloc/quantity.h - the navigation errors arwalloc speaks of, numbered
 * once for every layer: their names, the JSON and CSV keys with their units,
 * and the model outputs behind each.
 *
 *   quantity             name                 key                      unit
 *   position east        position_east        position_east_m          m
 *   position north       position_north       position_north_m         m
 *   position horizontal  position_horizontal  position_horizontal_m    m
 *   velocity east        velocity_east        velocity_east_mps        m/s
 *   velocity north       velocity_north       velocity_north_mps       m/s
 *   velocity horizontal  velocity_horizontal  velocity_horizontal_mps  m/s
 *   heading (psiU)       heading              heading_deg              deg
 *   tilt east (psiE)     tilt_east            tilt_east_deg            deg
 *   tilt north (psiN)    tilt_north           tilt_north_deg           deg
 *
 * Values inside the library are SI (m, m/s, rad); a key's unit is the one
 * written (deg for angles): arw_quantity_unit_per_si converts.  The
 * horizontal quantities are sqrt(east^2 + north^2) of the two outputs
 * behind them.
 */
#ifndef ARWALLOC_QUANTITY_H
#define ARWALLOC_QUANTITY_H

#include "arwalloc/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Quantities, in this order everywhere (requirements, JSON, CSV). */
typedef enum arw_quantity {
    ARW_Q_POSITION_EAST = 0,
    ARW_Q_POSITION_NORTH,
    ARW_Q_POSITION_HORIZONTAL,
    ARW_Q_VELOCITY_EAST,
    ARW_Q_VELOCITY_NORTH,
    ARW_Q_VELOCITY_HORIZONTAL,
    ARW_Q_HEADING,
    ARW_Q_TILT_EAST,
    ARW_Q_TILT_NORTH,
    ARW_QUANTITY_COUNT
} arw_quantity;

/* The model's seven scalar outputs, in this order in every array of the
 * model (arw_moments, sensitivities). */
typedef enum arw_output {
    ARW_OUT_POSITION_EAST = 0, /* R cos(L) dlambda, m */
    ARW_OUT_POSITION_NORTH,    /* R dL, m */
    ARW_OUT_VELOCITY_EAST,     /* dvE, m/s */
    ARW_OUT_VELOCITY_NORTH,    /* dvN, m/s */
    ARW_OUT_HEADING,           /* psiU, rad */
    ARW_OUT_TILT_EAST,         /* psiE, rad */
    ARW_OUT_TILT_NORTH,        /* psiN, rad */
    ARW_OUTPUT_COUNT
} arw_output;

/* "position_east", ...; "unknown" for other values (never NULL). */
ARW_API const char *arw_quantity_name(arw_quantity q);
/* "position_east_m", ...: the JSON key and CSV column; "unknown" otherwise. */
ARW_API const char *arw_quantity_key(arw_quantity q);
/* The key's unit: "m", "m/s" or "deg"; "" otherwise. */
ARW_API const char *arw_quantity_unit(arw_quantity q);
/* The factor from SI to the key's unit: 1 (m, m/s), 180/pi (deg); NaN
 * otherwise. */
ARW_API double arw_quantity_unit_per_si(arw_quantity q);
/* 1 for the two horizontal quantities. */
ARW_API int arw_quantity_is_horizontal(arw_quantity q);
/* The outputs behind q: east and north for a horizontal one, the output
 * twice for the others.  ARW_ERR_INVALID_ARGUMENT for other values. */
ARW_API arw_status arw_quantity_outputs(arw_quantity q, arw_output *east, arw_output *north);
/* The quantity of a model output. */
ARW_API arw_quantity arw_output_quantity(arw_output output);
/* The key of a model output (arw_quantity_key of its quantity), e.g.
 * "position_east_m"; "unknown" otherwise. */
ARW_API const char *arw_output_key(arw_output output);

#ifdef __cplusplus
}
#endif
#endif
