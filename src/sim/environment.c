/* The seasons of the simulated world: the air temperature at the bridge from a time
 * stamp (yearly and daily cosines and seeded day-to-day weather), the girder's
 * effective temperature lagging it, and the model conditions they give. Every value
 * is a pure function of the configuration, the seed and the time, so a month
 * simulated alone has the weather it has inside a simulated year. */
#include <math.h>

#include "sw_sim.h"

#define DAY_S 86400.0
/* Terms of the weather's AR(1) sum kept, in correlation times: the first left out
 * weighs φ^K = e^-10 in amplitude, e^-20 in variance. */
#define WEATHER_MEMORY 10.0
/* The girder's lag integrated exactly over this many lag times before t; the older
 * history (weight e^-12) is taken at the value the window starts with. */
#define LAG_WINDOW 12.0

/* Days since 1970-01-01 of the civil date y-m-d (proleptic Gregorian; Hinnant,
 * "chrono-compatible low-level date algorithms", days_from_civil). */
static long long days_from_civil(long long y, long long m, long long d) {
  y -= m <= 2;
  long long era = (y >= 0 ? y : y - 399) / 400;
  long long yoe = y - era * 400;
  long long doy = (153 * (m > 2 ? m - 3 : m + 9) + 2) / 5 + d - 1;
  long long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

/* The year of day z since the epoch (Hinnant, civil_from_days). */
static long long year_of_day(long long z) {
  z += 719468;
  long long era = (z >= 0 ? z : z - 146096) / 146097;
  long long doe = z - era * 146097;
  long long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  long long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  long long mp = (5 * doy + 2) / 153;
  long long m = mp < 10 ? mp + 3 : mp - 9;
  return yoe + era * 400 + (m <= 2);
}

/* Day of the year of t as a real number (1.0 at 1 January 00:00 UTC) and the
 * year's length in days. */
static void day_of_year(long long t_s, double *doy, double *year_days) {
  long long day = (long long)floor((double)t_s / DAY_S);
  long long y = year_of_day(day);
  long long jan1 = days_from_civil(y, 1, 1);
  *year_days = (double)(days_from_civil(y + 1, 1, 1) - jan1);
  *doy = ((double)t_s - (double)jan1 * DAY_S) / DAY_S + 1.0;
}

/* A cosine of amplitude a and phase p (radians) seen through a first-order lag of
 * time constant tau at angular frequency w: a / √(1 + (wτ)²) cos(p - atan(wτ)). */
static double lagged_cosine(double a, double p, double w, double tau) {
  double wt = w * tau;
  return a / sqrt(1 + wt * wt) * cos(p - atan(wt));
}

/* The weather's departure at midnight starting day d: σ Σ_{k<K} φ^k e(d - k) /
 * √(Σ φ^2k), φ = exp(-1/days), e(j) a standard normal seeded by (seed, j) — an
 * AR(1) sequence of variance σ² (exactly) and day-to-day correlation φ (to e^-20),
 * a pure function of (seed, d). */
static double weather_day(const sw_cfg_environment_t *env, unsigned long long seed, long long d) {
  if (!(env->weather_sd_c > 0)) return 0.0;
  double phi = exp(-1.0 / env->weather_correlation_days);
  long long K = (long long)ceil(WEATHER_MEMORY * env->weather_correlation_days);
  double sum = 0, norm = 0, w = 1;
  for (long long k = 0; k < K; k++) {
    sw_rng_t r;
    sw_rng_seed(&r, sw_rng_derive(seed, (unsigned long long)(d - k)));
    sum += w * sw_rng_normal(&r);
    norm += w * w;
    w *= phi;
  }
  return env->weather_sd_c * sum / sqrt(norm);
}

/* The weather at t: the day values linearly interpolated within the day. */
static double weather_at(const sw_cfg_environment_t *env, unsigned long long seed, double t_s) {
  double day = floor(t_s / DAY_S);
  double frac = t_s / DAY_S - day;
  long long d = (long long)day;
  double w0 = weather_day(env, seed, d);
  return frac > 0 ? w0 + (weather_day(env, seed, d + 1) - w0) * frac : w0;
}

/* The weather through the first-order lag, g(t) = ∫₀^∞ e^{-s/τ}/τ w(t - s) ds,
 * exactly for the piecewise-linear w: over a segment [a, b] where w = w_a + m (u -
 * a), with E(u) = e^{-(t-u)/τ}, the integral is w_a (E(b) - E(a)) + m ((b - a) E(b)
 * - τ (E(b) - E(a))). Segments from t back to midnights over LAG_WINDOW τ; the
 * history before that at its first value. */
static double weather_lagged(const sw_cfg_environment_t *env, unsigned long long seed, double t_s,
                             double tau_s) {
  if (!(env->weather_sd_c > 0)) return 0.0;
  if (!(tau_s > 0)) return weather_at(env, seed, t_s);
  double t_lo = t_s - LAG_WINDOW * tau_s;
  double b = t_s, wb = weather_at(env, seed, t_s), g = 0;
  long long d = (long long)floor(t_s / DAY_S);
  if ((double)d * DAY_S == t_s) d--; /* t at midnight: the segment before it */
  for (;;) {
    double a = fmax((double)d * DAY_S, t_lo);
    double wa = a == (double)d * DAY_S ? weather_day(env, seed, d) : weather_at(env, seed, a);
    double Ea = exp(-(t_s - a) / tau_s), Eb = exp(-(t_s - b) / tau_s);
    double m = b > a ? (wb - wa) / (b - a) : 0.0;
    g += wa * (Eb - Ea) + m * ((b - a) * Eb - tau_s * (Eb - Ea));
    if (a <= t_lo) return g + Ea * wa;
    b = a;
    wb = wa;
    d--;
  }
}

void sw_environment_from_girder(const sw_cfg_environment_t *env, double girder_c,
                                sw_environment_state_t *out) {
  out->air_c = girder_c; /* a steady state: the air has been at the girder's temperature */
  out->girder_c = girder_c;
  out->E_factor = 1.0 + env->E_per_c * (girder_c - env->reference_c);
  double frozen = (env->frozen_below_c - girder_c) / env->freeze_ramp_c;
  out->end_restraint = env->frozen_restraint * fmin(fmax(frozen, 0.0), 1.0);
}

void sw_environment_at(const sw_cfg_environment_t *env, unsigned long long seed, long long t_s,
                       sw_environment_state_t *out) {
  if (!env->enabled) {
    out->air_c = env->reference_c;
    sw_environment_from_girder(env, env->reference_c, out);
    out->E_factor = 1.0; /* exactly, whatever the rounding of E_per_c · 0 */
    out->end_restraint = 0.0;
    return;
  }
  double doy, year_days;
  day_of_year(t_s, &doy, &year_days);
  double p_year = 2 * SW_PI * (doy - env->coldest_day) / year_days;
  double w_year = 2 * SW_PI / (year_days * DAY_S);
  double hour = ((double)t_s - floor((double)t_s / DAY_S) * DAY_S) / 3600.0;
  double p_day = 2 * SW_PI * (hour - env->warmest_hour_utc) / 24.0;
  double w_day = 2 * SW_PI / DAY_S;
  double tau = env->girder_lag_h * 3600.0;
  /* the yearly cosine is coldest at coldest_day: -A cos */
  double air = env->annual_mean_c - env->annual_amplitude_c * cos(p_year) +
               env->daily_amplitude_c * cos(p_day) + weather_at(env, seed, (double)t_s);
  double girder = env->annual_mean_c - lagged_cosine(env->annual_amplitude_c, p_year, w_year, tau) +
                  lagged_cosine(env->daily_amplitude_c, p_day, w_day, tau) +
                  weather_lagged(env, seed, (double)t_s, tau);
  sw_environment_from_girder(env, girder, out);
  out->air_c = air;
}
