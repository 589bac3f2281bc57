/*
 * core/sha256.c - SHA-256 (FIPS 180-4, Secure Hash Standard, Aug 2015,
 * Sections 4.1.2, 4.2.2, 5.1.1, 5.3.3 and 6.2), for the input digests of a
 * requirement report.
 *
 * Written from the standard; tests/test_sha256.c checks it against the NIST
 * example vectors ("abc", the 448-bit message, one million 'a') and against
 * hashlib for lengths around the 55/56/64-byte padding boundaries, fed whole
 * and in pieces.
 */
#include <string.h>

#include "arwalloc/sha256.h"

/* Section 4.2.2: the first 32 bits of the fractional parts of the cube roots
 * of the first 64 primes. */
static const uint32_t k256[64] = {
    0x428a2f98u, 0x71374491u, 0xb5c0fbcfu, 0xe9b5dba5u, 0x3956c25bu, 0x59f111f1u, 0x923f82a4u,
    0xab1c5ed5u, 0xd807aa98u, 0x12835b01u, 0x243185beu, 0x550c7dc3u, 0x72be5d74u, 0x80deb1feu,
    0x9bdc06a7u, 0xc19bf174u, 0xe49b69c1u, 0xefbe4786u, 0x0fc19dc6u, 0x240ca1ccu, 0x2de92c6fu,
    0x4a7484aau, 0x5cb0a9dcu, 0x76f988dau, 0x983e5152u, 0xa831c66du, 0xb00327c8u, 0xbf597fc7u,
    0xc6e00bf3u, 0xd5a79147u, 0x06ca6351u, 0x14292967u, 0x27b70a85u, 0x2e1b2138u, 0x4d2c6dfcu,
    0x53380d13u, 0x650a7354u, 0x766a0abbu, 0x81c2c92eu, 0x92722c85u, 0xa2bfe8a1u, 0xa81a664bu,
    0xc24b8b70u, 0xc76c51a3u, 0xd192e819u, 0xd6990624u, 0xf40e3585u, 0x106aa070u, 0x19a4c116u,
    0x1e376c08u, 0x2748774cu, 0x34b0bcb5u, 0x391c0cb3u, 0x4ed8aa4au, 0x5b9cca4fu, 0x682e6ff3u,
    0x748f82eeu, 0x78a5636fu, 0x84c87814u, 0x8cc70208u, 0x90befffau, 0xa4506cebu, 0xbef9a3f7u,
    0xc67178f2u,
};

/* ROTR^n(x), Section 3.2 */
static uint32_t rotr(uint32_t x, unsigned n)
{
    return (x >> n) | (x << (32u - n));
}

/* Section 6.2.2: one 512-bit block. */
static void compress(uint32_t h[8], const unsigned char block[64])
{
    uint32_t w[64];
    for (int t = 0; t < 16; t++)
        w[t] = (uint32_t)block[4 * t] << 24 | (uint32_t)block[4 * t + 1] << 16 |
               (uint32_t)block[4 * t + 2] << 8 | (uint32_t)block[4 * t + 3];
    for (int t = 16; t < 64; t++) {
        /* sigma0 = ROTR^7 ^ ROTR^18 ^ SHR^3, sigma1 = ROTR^17 ^ ROTR^19 ^ SHR^10 (4.6, 4.7) */
        uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
        uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
        w[t] = s1 + w[t - 7] + s0 + w[t - 16];
    }
    uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
    for (int t = 0; t < 64; t++) {
        /* Sigma1(e) = ROTR^6 ^ ROTR^11 ^ ROTR^25, Ch(e,f,g) = (e & f) ^ (~e & g) (4.2, 4.5) */
        uint32_t t1 = hh + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) +
                      k256[t] + w[t];
        /* Sigma0(a) = ROTR^2 ^ ROTR^13 ^ ROTR^22, Maj(a,b,c) (4.3, 4.4) */
        uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
        hh = g;
        g = f;
        f = e;
        e = d + t1;
        d = c;
        c = b;
        b = a;
        a = t1 + t2;
    }
    h[0] += a;
    h[1] += b;
    h[2] += c;
    h[3] += d;
    h[4] += e;
    h[5] += f;
    h[6] += g;
    h[7] += hh;
}

void arw_sha256_init(arw_sha256 *ctx)
{
    /* Section 5.3.3: the fractional parts of the square roots of the first 8 primes */
    static const uint32_t h0[8] = {0x6a09e667u, 0xbb67ae85u, 0x3c6ef372u, 0xa54ff53au,
                                   0x510e527fu, 0x9b05688cu, 0x1f83d9abu, 0x5be0cd19u};
    memcpy(ctx->h_, h0, sizeof h0);
    ctx->length_bytes_ = 0;
    ctx->fill_ = 0;
}

void arw_sha256_update(arw_sha256 *ctx, const void *data, size_t n)
{
    const unsigned char *p = data;
    ctx->length_bytes_ += (uint64_t)n;
    while (n > 0) {
        size_t take = 64 - ctx->fill_;
        if (take > n)
            take = n;
        memcpy(ctx->block_ + ctx->fill_, p, take);
        ctx->fill_ += take;
        p += take;
        n -= take;
        if (ctx->fill_ == 64) {
            compress(ctx->h_, ctx->block_);
            ctx->fill_ = 0;
        }
    }
}

void arw_sha256_final(arw_sha256 *ctx, unsigned char digest[ARW_SHA256_BYTES])
{
    /* Section 5.1.1: append bit 1, zeros to 448 mod 512 bits, then the
     * message length in bits as a 64-bit big-endian number. */
    uint64_t bits = ctx->length_bytes_ * 8u;
    ctx->block_[ctx->fill_++] = 0x80;
    if (ctx->fill_ > 56) {
        memset(ctx->block_ + ctx->fill_, 0, 64 - ctx->fill_);
        compress(ctx->h_, ctx->block_);
        ctx->fill_ = 0;
    }
    memset(ctx->block_ + ctx->fill_, 0, 56 - ctx->fill_);
    for (int i = 0; i < 8; i++)
        ctx->block_[56 + i] = (unsigned char)(bits >> (56 - 8 * i));
    compress(ctx->h_, ctx->block_);
    for (int i = 0; i < 8; i++) {
        digest[4 * i] = (unsigned char)(ctx->h_[i] >> 24);
        digest[4 * i + 1] = (unsigned char)(ctx->h_[i] >> 16);
        digest[4 * i + 2] = (unsigned char)(ctx->h_[i] >> 8);
        digest[4 * i + 3] = (unsigned char)ctx->h_[i];
    }
    memset(ctx, 0, sizeof *ctx);
}

void arw_sha256_hex(const void *data, size_t n, char hex[ARW_SHA256_HEX_SIZE])
{
    static const char digits[] = "0123456789abcdef";
    unsigned char d[ARW_SHA256_BYTES];
    arw_sha256 ctx;
    arw_sha256_init(&ctx);
    arw_sha256_update(&ctx, data, n);
    arw_sha256_final(&ctx, d);
    for (int i = 0; i < ARW_SHA256_BYTES; i++) {
        hex[2 * i] = digits[d[i] >> 4];
        hex[2 * i + 1] = digits[d[i] & 15];
    }
    hex[2 * ARW_SHA256_BYTES] = '\0';
}
