/*
 * alloc/allocate_internal.h - private controls of the allocator (not
 * installed), for the tests.
 */
#ifndef ARW_ALLOC_ALLOCATE_INTERNAL_H
#define ARW_ALLOC_ALLOCATE_INTERNAL_H

#include "arwalloc/allocate.h"

/* The relative tolerance of the exact post-check (0: the built-in 1e-6).  A
 * negative one makes every post-check disagree, which exercises the failure
 * path. */
void arw__allocator_set_postcheck_tol(arw_allocator *a, double rel_tol);

/* Nonzero: no point passes the optimality check (a power-law run then fails
 * as one that no method certifies), which exercises that path. */
void arw__allocator_refuse_certificates(arw_allocator *a, int refuse);

#endif
