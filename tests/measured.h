/* measured.h - the worst error a test saw, printed next to its tolerance, so
 * that a tolerance can be kept close to what is measured (and the output
 * shows how close). */
#ifndef ARW_TEST_MEASURED_H
#define ARW_TEST_MEASURED_H

#include <stdio.h>
#include <string.h>

#include "testutil.h"

typedef struct arw_worst {
    double err;     /* the largest error seen (NaN sticks) */
    char what[200]; /* where */
} arw_worst;

/* Records err if it is the largest so far (or NaN). */
static inline void arw_worst_track(arw_worst *w, double err, const char *what)
{
    if (!(err <= w->err)) {
        w->err = err;
        snprintf(w->what, sizeof w->what, "%s", what);
    }
}

/* "label: worst 3.8e-13 (tolerance 4e-12 = 11 x worst) at <what>" */
static inline void arw_worst_report(const arw_worst *w, const char *label, double tol)
{
    print_message("%-52s worst %.2e (tolerance %.0e = %.0f x worst) at %s\n", label, w->err, tol,
                  w->err > 0.0 ? tol / w->err : 0.0, w->what[0] ? w->what : "-");
}

#endif
