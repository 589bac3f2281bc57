/*
 * arwalloc/sha256.h - SHA-256 (FIPS 180-4), the digest of every input a
 * report names.
 *
 * arw_sha256 is a caller-owned struct (no pointers inside); its members are
 * private.  The functions cannot fail.
 */
#ifndef ARWALLOC_SHA256_H
#define ARWALLOC_SHA256_H

#include <stddef.h>
#include <stdint.h>

#include "arwalloc/common.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ARW_SHA256_BYTES 32
#define ARW_SHA256_HEX_SIZE 65 /* 64 lower-case hex digits and a NUL */

typedef struct arw_sha256 {
    uint32_t h_[8];
    uint64_t length_bytes_;
    unsigned char block_[64];
    size_t fill_;
} arw_sha256;

ARW_API void arw_sha256_init(arw_sha256 *ctx);
/* Any number of calls, with any split of the message. */
ARW_API void arw_sha256_update(arw_sha256 *ctx, const void *data, size_t n);
/* The digest; ctx is wiped and must be initialised again before reuse. */
ARW_API void arw_sha256_final(arw_sha256 *ctx, unsigned char digest[ARW_SHA256_BYTES]);
/* The digest of data[0..n) as lower-case hex. */
ARW_API void arw_sha256_hex(const void *data, size_t n, char hex[ARW_SHA256_HEX_SIZE]);

#ifdef __cplusplus
}
#endif
#endif
