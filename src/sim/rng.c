/* rng.c - xoshiro256** streams and Gaussian deviates (see sim_internal.h). */
#include <math.h>

#include "sim/sim_internal.h"

#define GOLDEN_GAMMA 0x9E3779B97F4A7C15ull

/* SplitMix64's output function (Steele, Lea & Flood, OOPSLA 2014). */
static uint64_t mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

void arw__rng_seed(arw__rng *r, uint64_t seed, uint64_t stream)
{
    uint64_t x = mix64(seed) + (stream + 1u) * GOLDEN_GAMMA;
    for (int i = 0; i < 4; i++) {
        x += GOLDEN_GAMMA;
        r->s[i] = mix64(x);
    }
    if ((r->s[0] | r->s[1] | r->s[2] | r->s[3]) == 0) /* cannot happen in practice */
        r->s[0] = GOLDEN_GAMMA;
    r->has_spare = 0;
    r->spare = 0.0;
}

static uint64_t rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

void arw__rng_set_state(arw__rng *r, const uint64_t s[4])
{
    for (int i = 0; i < 4; i++)
        r->s[i] = s[i];
    r->spare = 0.0;
    r->has_spare = 0;
}

uint64_t arw__rng_next(arw__rng *r)
{
    uint64_t *s = r->s;
    const uint64_t result = rotl(s[1] * 5u, 7) * 9u;
    const uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

double arw__rng_uniform(arw__rng *r)
{
    return (double)(arw__rng_next(r) >> 11) * 0x1.0p-53;
}

double arw__rng_gauss(arw__rng *r)
{
    if (r->has_spare) {
        r->has_spare = 0;
        return r->spare;
    }
    double u, v, s;
    do {
        u = 2.0 * arw__rng_uniform(r) - 1.0;
        v = 2.0 * arw__rng_uniform(r) - 1.0;
        s = u * u + v * v;
    } while (!(s < 1.0 && s > 0.0));
    double f = sqrt(-2.0 * log(s) / s);
    r->spare = v * f;
    r->has_spare = 1;
    return u * f;
}
