/* xoshiro256** with splitmix64 seeding (Blackman & Vigna, "Scrambled linear
 * pseudorandom number generators", 2018; public-domain reference algorithm). */
#include <math.h>

#include "sw_core.h"

static unsigned long long splitmix64(unsigned long long *x) {
  unsigned long long z = (*x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void sw_rng_seed(sw_rng_t *r, unsigned long long seed) {
  unsigned long long x = seed;
  for (int i = 0; i < 4; i++)
    r->s[i] = splitmix64(&x);
}

static unsigned long long rotl(unsigned long long x, int k) { return (x << k) | (x >> (64 - k)); }

unsigned long long sw_rng_u64(sw_rng_t *r) {
  unsigned long long *s = r->s;
  unsigned long long result = rotl(s[1] * 5, 7) * 9;
  unsigned long long t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return result;
}

double sw_rng_uniform(sw_rng_t *r) { return (double)(sw_rng_u64(r) >> 11) * 0x1.0p-53; }

/* Normal deviates by the ziggurat method (Marsaglia & Tsang 2000, J. Stat. Softw.
 * 5(8)), 128 layers, tables computed at first use from the published constants
 * (r = 3.442619855899, v = 9.91256303526217e-3). Deterministic: only integer and
 * IEEE arithmetic. */
#define ZIG_N 128
static const double zig_r = 3.442619855899, zig_v = 9.91256303526217e-3;

typedef struct zig_tables {
  double x[ZIG_N + 1];
  double f[ZIG_N + 1];
} zig_tables_t;

static void zig_build(zig_tables_t *z) {
  /* x[0] is the base strip's pseudo-width v/f(r), x[1] = r, then
   * x[i+1] = sqrt(-2 ln(v/x[i] + f(x[i]))), x[N] = 0 */
  double f = exp(-0.5 * zig_r * zig_r);
  z->x[0] = zig_v / f;
  z->x[1] = zig_r;
  for (int i = 1; i < ZIG_N - 1; i++)
    z->x[i + 1] = sqrt(-2 * log(zig_v / z->x[i] + exp(-0.5 * z->x[i] * z->x[i])));
  z->x[ZIG_N] = 0;
  for (int i = 0; i <= ZIG_N; i++)
    z->f[i] = exp(-0.5 * z->x[i] * z->x[i]);
}

double sw_rng_normal(sw_rng_t *r) {
  /* the tables are pure functions of the constants: built once per process; a
   * race between threads writes identical values */
  static zig_tables_t zt;
  static int built;
  if (!__atomic_load_n(&built, __ATOMIC_ACQUIRE)) {
    zig_tables_t tmp;
    zig_build(&tmp);
    zt = tmp;
    __atomic_store_n(&built, 1, __ATOMIC_RELEASE);
  }
  for (;;) {
    unsigned long long u = sw_rng_u64(r);
    int i = (int)(u & (ZIG_N - 1));
    int neg = (int)((u >> 7) & 1);
    double x = (double)(u >> 11) * 0x1.0p-53 * zt.x[i];
    if (x < zt.x[i + 1]) return neg ? -x : x; /* inside the rectangle */
    if (i == 0) {
      /* the tail beyond r (Marsaglia 1964) */
      double a, b;
      do {
        double u1 = sw_rng_uniform(r), u2 = sw_rng_uniform(r);
        if (u1 <= 0) continue;
        a = -log(u1) / zig_r;
        b = -log(u2 > 0 ? u2 : 0x1.0p-53);
        if (b + b >= a * a) break;
      } while (1);
      x = zig_r + a;
      return neg ? -x : x;
    }
    /* the wedge: accept under the density */
    double y = zt.f[i + 1] + sw_rng_uniform(r) * (zt.f[i] - zt.f[i + 1]);
    if (y < exp(-0.5 * x * x)) return neg ? -x : x;
  }
}

unsigned long long sw_rng_derive(unsigned long long seed, unsigned long long index) {
  unsigned long long x = seed ^ (index * 0xd1b54a32d192ed03ULL);
  splitmix64(&x);
  return splitmix64(&x);
}
