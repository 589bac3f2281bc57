/*
 * sim/mc_compare.c - the model beside a Monte Carlo (arwalloc/validate.h,
 * arw_montecarlo_model_sigma): for each point the runs reported, the model's
 * 1-sigma at the same time, from an arw_predictor set up as the runs were.
 */
#include "arwalloc/validate.h"

#include <stdlib.h>

#include "arwalloc/predict.h"
#include "core/core_internal.h"

arw_status arw_montecarlo_model_sigma(const arw_montecarlo_mission *m, arw_model_kind kind,
                                      const arw_montecarlo_estimate *pts, size_t n,
                                      double (*model_sigma)[ARW_QUANTITY_COUNT], char *err,
                                      size_t err_size)
{
    if (err && err_size)
        err[0] = '\0';
    if (!m || (n > 0 && (!pts || !model_sigma))) {
        arw__set_err(err, err_size, "no %s given",
                     !m ? "mission" : !pts ? "Monte Carlo points" : "place for the sigma");
        return ARW_ERR_INVALID_ARGUMENT;
    }
    if (n == 0)
        return ARW_OK;
    double *t_s = malloc(n * sizeof *t_s);
    arw_predictor *p = arw_predictor_create();
    arw_status st = t_s && p ? ARW_OK : ARW_ERR_NO_MEMORY;
    for (size_t k = 0; k < n && st == ARW_OK; k++)
        t_s[k] = pts[k].time_s;
    if (st == ARW_OK)
        st = arw_predictor_set_latitude(p, m->latitude_rad);
    if (st == ARW_OK && m->earth)
        st = arw_predictor_set_earth(p, m->earth);
    if (st == ARW_OK)
        st = arw_predictor_set_model(p, kind);
    if (st == ARW_OK) {
        if (m->navigation_noise)
            st = arw_predictor_set_navigation_axes(p);
        else if (m->history)
            st = arw_predictor_set_attitude_history(p, m->history);
    }
    if (st == ARW_OK)
        st = arw_predictor_set_times(p, t_s, n);
    if (st == ARW_OK)
        st = arw_predictor_run(p);
    for (size_t k = 0; k < n && st == ARW_OK; k++) {
        arw_errors e;
        st = arw_predictor_errors(p, k, m->arw_rad_per_sqrt_s, &e);
        if (st != ARW_OK)
            break;
        for (int o = 0; o < ARW_OUTPUT_COUNT; o++)
            model_sigma[k][arw_output_quantity((arw_output)o)] = arw_errors_sigma(&e, (arw_output)o);
        model_sigma[k][ARW_Q_POSITION_HORIZONTAL] = e.position_horizontal_m;
        model_sigma[k][ARW_Q_VELOCITY_HORIZONTAL] = e.velocity_horizontal_mps;
    }
    if (st != ARW_OK) {
        const char *msg = p ? arw_predictor_errmsg(p) : "";
        arw__set_err(err, err_size, "%s", msg[0] ? msg : arw_status_to_string(st));
    }
    arw_predictor_destroy(p);
    free(t_s);
    return st;
}
