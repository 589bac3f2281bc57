/* status.c - status strings, the library version, one-line messages. */
#include "arwalloc/common.h"
#include "core/core_internal.h"

#include <stdarg.h>
#include <stdio.h>

const char *arw_status_to_string(arw_status status)
{
    switch (status) {
    case ARW_OK: return "success";
    case ARW_ERR_INVALID_ARGUMENT: return "invalid argument";
    case ARW_ERR_OUT_OF_RANGE: return "value out of range";
    case ARW_ERR_NOT_FINITE: return "value is not finite";
    case ARW_ERR_LATITUDE: return "latitude beyond +-89 deg (the local-level model is singular at the poles)";
    case ARW_ERR_NO_MEMORY: return "out of memory";
    case ARW_ERR_NUMERICAL: return "numerical failure";
    case ARW_ERR_STATE: return "call made in the wrong order";
    }
    return "unknown status";
}

const char *arw_version(void)
{
    return ARWALLOC_VERSION_STRING;
}

void arw__set_err(char *err, size_t err_size, const char *fmt, ...)
{
    if (!err || err_size == 0)
        return;
    va_list ap;
    va_start(ap, fmt);
    (void)vsnprintf(err, err_size, fmt, ap);
    va_end(ap);
}

arw_status arw__fail(char *errmsg, size_t size, arw_status st, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    (void)vsnprintf(errmsg, size, fmt, ap);
    va_end(ap);
    return st;
}
