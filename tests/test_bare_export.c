/* Records without column names, channels in bridge units, and a raw record's labels
 * mapped by a dialect (sw_bridge_strain, sw_record_parse_csv with columns by
 * position and rate_from, sw_record_map_columns). The bridge formulas are checked
 * against hand values and against a Wheatstone bridge of resistors computed here. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "sw_io.h"

/* ---- bridges ---- */

/* Output ratio V_out / V_ex of a Wheatstone bridge whose arms are R1 ... R4:
 * r = R1/(R1 + R2) - R4/(R3 + R4). */
static double wheatstone(double r1, double r2, double r3, double r4) {
  return r1 / (r1 + r2) - r4 / (r3 + r4);
}

/* The ratio a bridge of 350 ohm arms gives for strain eps (m/m): the active gauges
 * R (1 + GF e) where each arrangement puts them, as in the wiring diagrams of the
 * manufacturers (the first gauge in arm 1, tension positive). */
static double bridge_ratio(sw_bridge_t b, double eps, double gf, double nu) {
  const double R = 350.0;
  double t = R * (1 + gf * eps), c = R * (1 - gf * eps), p = R * (1 - gf * nu * eps);
  switch (b) {
  case SW_BRIDGE_QUARTER: return wheatstone(t, R, R, R);
  case SW_BRIDGE_HALF_BENDING: return wheatstone(t, c, R, R);
  case SW_BRIDGE_HALF_POISSON: return wheatstone(t, p, R, R);
  case SW_BRIDGE_FULL_BENDING: return wheatstone(t, c, t, c);
  case SW_BRIDGE_FULL_POISSON: return wheatstone(t, p, t, p);
  default: return 0;
  }
}

static void test_bridge_hand_values(void) {
  /* 1 mV/V, GF 2.0, nu 0.3, worked by hand:
   * quarter exact 4e-3 / (2 x 0.998) = 2004.008016 µε, linear 2000;
   * half-bending 2e-3 / 2 = 1000; full-bending 1e-3 / 2 = 500;
   * half-Poisson exact 4e-3 / (2 (1.3 - 2e-3 x 0.7)) = 4e-3 / 2.5972 = 1540.120129 µε, linear 4e-3 / 2.6 =
   * 1538.461538; full-Poisson exact 2e-3 / (2 (1.3 - 1e-3 x 0.7)) = 2e-3 / 2.5986 = 769.645194 µε, linear
   * 2e-3 / 2.6 = 769.230769 */
  const double r = 1e-3, gf = 2.0, nu = 0.3;
  CHECK_ABS(sw_bridge_strain(SW_BRIDGE_QUARTER, r, gf, nu, false), 2004.008016, 1e-6);
  CHECK_ABS(sw_bridge_strain(SW_BRIDGE_QUARTER, r, gf, nu, true), 2000.0, 1e-9);
  CHECK_ABS(sw_bridge_strain(SW_BRIDGE_HALF_BENDING, r, gf, nu, false), 1000.0, 1e-9);
  CHECK_ABS(sw_bridge_strain(SW_BRIDGE_HALF_BENDING, r, gf, nu, true), 1000.0, 1e-9);
  CHECK_ABS(sw_bridge_strain(SW_BRIDGE_FULL_BENDING, r, gf, nu, false), 500.0, 1e-9);
  CHECK_ABS(sw_bridge_strain(SW_BRIDGE_HALF_POISSON, r, gf, nu, false), 1540.120129, 1e-6);
  CHECK_ABS(sw_bridge_strain(SW_BRIDGE_HALF_POISSON, r, gf, nu, true), 1538.461538, 1e-6);
  CHECK_ABS(sw_bridge_strain(SW_BRIDGE_FULL_POISSON, r, gf, nu, false), 769.645194, 1e-6);
  CHECK_ABS(sw_bridge_strain(SW_BRIDGE_FULL_POISSON, r, gf, nu, true), 769.230769, 1e-6);
  /* compression: the quarter bridge's non-linearity has the other sign */
  CHECK_ABS(sw_bridge_strain(SW_BRIDGE_QUARTER, -r, gf, nu, false), -4e-3 / (2 * 1.002) * 1e6, 1e-9);
  CHECK_STR(sw_bridge_name(SW_BRIDGE_HALF_POISSON), "half-poisson");
}

static void test_bridge_against_resistors(void) {
  static const sw_bridge_t bridges[] = {SW_BRIDGE_QUARTER, SW_BRIDGE_HALF_BENDING, SW_BRIDGE_HALF_POISSON,
                                        SW_BRIDGE_FULL_BENDING, SW_BRIDGE_FULL_POISSON};
  static const double strains_ue[] = {-5000, -300, 0.5, 120, 3000, 20000};
  for (size_t b = 0; b < sizeof bridges / sizeof bridges[0]; b++)
    for (size_t k = 0; k < sizeof strains_ue / sizeof strains_ue[0]; k++) {
      double eps = strains_ue[k] * 1e-6, gf = 2.13, nu = 0.28;
      double r = bridge_ratio(bridges[b], eps, gf, nu);
      /* exact: the strain back to rounding */
      CHECK_ABS(sw_bridge_strain(bridges[b], r, gf, nu, false), strains_ue[k],
                1e-9 * fabs(strains_ue[k]) + 1e-9);
      /* linearised: off by the bridge's non-linearity, about GF ε / 2 of the value for
       * the quarter bridge (0.5 % at 5000 µε), none for the bending bridges */
      double lin = sw_bridge_strain(bridges[b], r, gf, nu, true);
      double rel = (lin - strains_ue[k]) / strains_ue[k];
      if (bridges[b] == SW_BRIDGE_HALF_BENDING || bridges[b] == SW_BRIDGE_FULL_BENDING)
        CHECK_ABS(rel, 0.0, 1e-9);
      else if (bridges[b] == SW_BRIDGE_QUARTER)
        CHECK_ABS(rel, -gf * eps / 2, 0.02 * fabs(gf * eps) + 1e-12);
      else /* the Poisson bridges: GF ε (1 - ν) / 2 */
        CHECK_ABS(rel, -gf * eps * (1 - nu) / 2, 0.02 * fabs(gf * eps) + 1e-12);
    }
}

/* ---- a bare export: comment lines, then numbers separated by blanks ---- */

static const sw_column_map_t bare_map[] = {
    {.column = "", .sensor = "S01", .kind = SW_KIND_STRAIN, .index = 2},
    {.column = "",
     .sensor = "S02",
     .kind = SW_KIND_STRAIN,
     .index = 3,
     .unit = "mV/V",
     .bridge = SW_BRIDGE_QUARTER,
     .gauge_factor = 2.0},
    {.column = "",
     .sensor = "S03",
     .kind = SW_KIND_STRAIN,
     .index = 5,
     .unit = "mV/V",
     .bridge = SW_BRIDGE_HALF_POISSON,
     .gauge_factor = 2.0,
     .poisson = 0.3,
     .linearised = true,
     .invert = true},
    {.column = "", .sensor = "", .kind = SW_KIND_STRAIN, .ignore = true, .index = 4},
};

static void bare_dialect(sw_dialect_t *d) {
  sw_dialect_default(d);
  snprintf(d->name, sizeof d->name, "daq");
  d->delimiter = ' ';
  d->time_column[0] = '\0';
  d->time_index = 1;
  snprintf(d->time_column, sizeof d->time_column, "column 1");
  snprintf(d->rate_from, sizeof d->rate_from, "at %%f Hz");
  d->span = 1;
  snprintf(d->bridge, sizeof d->bridge, "b");
  snprintf(d->key_start, sizeof d->key_start, "Start");
  d->columns = bare_map;
  d->n_columns = sizeof bare_map / sizeof bare_map[0];
}

static sw_status_t parse(sw_ctx_t *ctx, const sw_dialect_t *d, const char *text, sw_record_t **r) {
  sw_ctx_init(ctx);
  ctx->log = NULL;
  return sw_record_parse_csv(ctx, text, strlen(text), "bare.txt", d, NULL, 0, r);
}

static void bad(const sw_dialect_t *d, const char *text, const char *where, const char *what) {
  sw_ctx_t ctx;
  sw_record_t *r = NULL;
  CHECK(parse(&ctx, d, text, &r) == SW_EDATA);
  CHECK(r == NULL);
  CHECK_CONTAINS(ctx.msg, where);
  CHECK_CONTAINS(ctx.msg, what);
  sw_record_destroy(r);
}

#define BARE_HEAD                                                                                            \
  "# DAQ-9000 serial 4711\n"                                                                                 \
  "# Start: 2026-03-01T02:00:00Z\n"                                                                          \
  "# 4 channels sampled AT 500 hz, 16 bit\n"

static void test_bare(void) {
  sw_dialect_t d;
  bare_dialect(&d);
  sw_ctx_t ctx;
  sw_record_t *r = NULL;
  const char *text = BARE_HEAD "  0.000   12.5   1.0   9.99  -0.5\n"
                               "  0.002  -3.25   0.0   9.99   0.0\n"
                               "\t0.004 \t 0  -0.25  9.99  1e-1\n";
  CHECK(parse(&ctx, &d, text, &r) == SW_OK);
  if (!r) {
    fprintf(stderr, "%s\n", ctx.msg);
    return;
  }
  CHECK(r->n_channels == 3 && r->n_samples == 3);
  CHECK_ABS(r->rate_hz, 500.0, 1e-9);
  CHECK_STR(r->start_utc, "2026-03-01T02:00:00Z");
  CHECK_STR(r->channel[0], "S01");
  CHECK_STR(r->channel[1], "S02");
  CHECK_STR(r->channel[2], "S03");
  CHECK_ABS(r->ue[0], 12.5, 1e-12);
  CHECK_ABS(r->ue[3], -3.25, 1e-12);
  /* quarter bridge, exact: 1 mV/V at GF 2 is 2004.008016 µε; -0.25 mV/V is
   * 4 (-2.5e-4) / (2 (1 + 5e-4)) = -499.750125 µε */
  CHECK_ABS(r->ue[1], 2004.008016, 1e-6);
  CHECK_ABS(r->ue[4], 0.0, 1e-12);
  CHECK_ABS(r->ue[7], -499.750125, 1e-6);
  /* half-Poisson, linearised and inverted: -(-0.5 mV/V) 4 / (2 x 1.3) = 769.230769 µε;
   * 0.1 mV/V inverted: -153.846154 */
  CHECK_ABS(r->ue[2], 769.230769, 1e-6);
  CHECK_ABS(r->ue[8], -153.846154, 1e-6);
  sw_record_destroy(r);

  /* the rate from the time column when no rate_from is given */
  d.rate_from[0] = '\0';
  text = "# Start: 2026-03-01T02:00:00Z\n0.0 1 1 1 1\n0.004 2 2 2 2\n0.008 3 3 3 3\n";
  CHECK(parse(&ctx, &d, text, &r) == SW_OK);
  if (r) CHECK_ABS(r->rate_hz, 250.0, 1e-9);
  sw_record_destroy(r);
  r = NULL;
  /* rate_from and a time column that disagree */
  snprintf(d.rate_from, sizeof d.rate_from, "at %%f Hz");
  bad(&d, BARE_HEAD "0.0 1 1 1 1\n0.004 2 2 2 2\n", "bare.txt", "time column advances at 250 Hz");
}

static void test_bare_errors(void) {
  sw_dialect_t d;
  bare_dialect(&d);
  /* no header line with the rate */
  bad(&d, "# Start: 2026-03-01T02:00:00Z\n0.0 1 1 1 1\n", "bare.txt",
      "no header line matches rate_from \"at %f Hz\"");
  /* a field in no column entry */
  bad(&d, BARE_HEAD "0.0 1 1 1 1 7\n", "bare.txt:4:13", "field 6 is in no column entry of dialect daq");
  /* a position beyond the fields */
  bad(&d, BARE_HEAD "0.0 1 1 1\n", "bare.txt:4",
      "column 5 (S03) of dialect daq, but the first data line has 4 fields");
  /* a short line later */
  bad(&d, BARE_HEAD "0.0 1 1 1 1\n0.002 1 1 1\n", "bare.txt:5", "fields");
  /* a text where a number belongs */
  bad(&d, BARE_HEAD "0.0 1 1 1 1\n0.002 1 x 1 1\n", "bare.txt:5:", "x");
  /* nothing after the header */
  bad(&d, BARE_HEAD, "bare.txt", "no data: the file ends after 3 header lines");
  /* ignore_unknown_columns skips the extra field */
  d.ignore_unknown_columns = true;
  sw_ctx_t ctx;
  sw_record_t *r = NULL;
  CHECK(parse(&ctx, &d, BARE_HEAD "0.0 1 1 1 1 7\n0.002 1 1 1 1 7\n", &r) == SW_OK);
  if (r) CHECK(r->n_channels == 3);
  sw_record_destroy(r);

  /* a bridge channel without what it needs, and a bridge on a strain unit */
  sw_column_map_t m[2] = {{.column = "", .sensor = "S01", .kind = SW_KIND_STRAIN, .index = 2, .unit = "mV/V"},
                          {.column = "", .sensor = "S02", .kind = SW_KIND_STRAIN, .index = 3}};
  d.columns = m;
  d.n_columns = 2;
  d.ignore_unknown_columns = false;
  bad(&d, BARE_HEAD "0.0 1 1\n", "bare.txt:4:5",
      "a bridge output ratio in mV/V, expected gauge_factor and bridge");
  m[0].bridge = SW_BRIDGE_FULL_POISSON;
  m[0].gauge_factor = 2.1;
  bad(&d, BARE_HEAD "0.0 1 1\n", "bare.txt:4:5", "bridge full-poisson, expected poisson");
  m[0].poisson = 0.3;
  snprintf(m[0].unit, sizeof m[0].unit, "ue");
  bad(&d, BARE_HEAD "0.0 1 1\n", "bare.txt:4:5", "its unit 'ue' is already strain");
  m[0].unit[0] = '\0';
  bad(&d, BARE_HEAD "0.0 1 1\n", "bare.txt:4:5", "bridge full-poisson but no unit");
}

/* A column named with its unit in mV/V: the bridge comes from the column map. */
static void test_named_bridge_column(void) {
  sw_dialect_t d;
  sw_dialect_default(&d);
  snprintf(d.name, sizeof d.name, "named");
  d.unit_in_names = true;
  d.span = 1;
  snprintf(d.bridge, sizeof d.bridge, "b");
  static const sw_column_map_t m[] = {{.column = "SG1",
                                       .sensor = "S01",
                                       .kind = SW_KIND_STRAIN,
                                       .bridge = SW_BRIDGE_HALF_BENDING,
                                       .gauge_factor = 2.0},
                                      {.column = "SG2", .sensor = "S02", .kind = SW_KIND_STRAIN}};
  d.columns = m;
  d.n_columns = 2;
  const char *text = "# start_utc: 2026-03-01T02:00:00Z\n# sample_rate_hz: 100\n"
                     "time_s,SG1 (mV/V),SG2 (mV/V)\n0,0.5,1\n";
  bad(&d, text, "bare.txt:3:19", "column 'SG2 (mV/V)': a bridge output ratio in mV/V");
  text = "# start_utc: 2026-03-01T02:00:00Z\n# sample_rate_hz: 100\ntime_s,SG1 (mV/V),SG2 (ue)\n0,0.5,1\n";
  sw_ctx_t ctx;
  sw_record_t *r = NULL;
  CHECK(parse(&ctx, &d, text, &r) == SW_OK);
  if (r) {
    CHECK_ABS(r->ue[0], 500.0, 1e-9); /* half-bending: 2 x 0.5e-3 / 2 */
    CHECK_ABS(r->ue[1], 1.0, 1e-12);
  }
  sw_record_destroy(r);
}

/* ---- a raw record (as the MATLAB reader gives it) mapped by a dialect ---- */

static void test_map_columns(void) {
  sw_record_t *raw = NULL;
  sw_ctx_t cctx;
  sw_ctx_init(&cctx);
  CHECK(sw_record_create(&cctx, 4, 2, &raw) == SW_OK);
  if (!raw) return;
  static const char *const labels[] = {"SG01", "SG02 [mV/V]", "ACC1", "TEMP"};
  for (size_t c = 0; c < 4; c++)
    snprintf(raw->channel[c], SW_ID_MAX, "%s", labels[c]);
  const double v[] = {10, 0.25, 0.5, 21, -20, -0.25, 1.5, 21};
  memcpy(raw->ue, v, sizeof v);
  raw->rate_hz = 200;
  snprintf(raw->start_utc, sizeof raw->start_utc, "2026-05-02T03:04:05Z");
  sw_dialect_t d;
  sw_dialect_default(&d);
  snprintf(d.name, sizeof d.name, "campaign");
  d.matlab = true;
  d.unit_in_names = true;
  d.span = 3;
  snprintf(d.bridge, sizeof d.bridge, "north");
  static const sw_column_map_t m[] = {
      {.column = "SG01", .sensor = "S01", .kind = SW_KIND_STRAIN},
      {.column = "SG02",
       .sensor = "S02",
       .kind = SW_KIND_STRAIN,
       .bridge = SW_BRIDGE_FULL_BENDING,
       .gauge_factor = 2.0},
      {.column = "ACC1", .sensor = "A01", .kind = SW_KIND_ACCELERATION, .unit = "g"},
      {.column = "TEMP", .sensor = "", .kind = SW_KIND_STRAIN, .ignore = true}};
  d.columns = m;
  d.n_columns = 4;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.log = NULL;
  sw_record_t *r = NULL;
  CHECK(sw_record_map_columns(&ctx, raw, &d, "p.mat", &r) == SW_OK);
  if (r) {
    CHECK(r->n_channels == 3 && r->n_samples == 2);
    CHECK_STR(r->channel[1], "S02");
    CHECK(r->kind[2] == SW_KIND_ACCELERATION);
    CHECK_ABS(r->ue[0], 10, 1e-12);
    CHECK_ABS(r->ue[1], 125.0, 1e-9); /* full bending: 0.25e-3 / 2 */
    CHECK_ABS(r->ue[2], 0.5 * 9.80665, 1e-12);
    CHECK_ABS(r->ue[4], -125.0, 1e-9);
    CHECK_STR(r->passage, "2026-05-02T03:04:05Z");
    CHECK_STR(r->bridge, "north");
    CHECK(r->span == 3);
    CHECK_ABS(r->rate_hz, 200, 0);
  }
  sw_record_destroy(r);
  r = NULL;
  /* a label the map does not have */
  d.n_columns = 3;
  CHECK(sw_record_map_columns(&ctx, raw, &d, "p.mat", &r) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "p.mat: label 'TEMP': not in dialect campaign's column map");
  d.ignore_unknown_columns = true;
  CHECK(sw_record_map_columns(&ctx, raw, &d, "p.mat", &r) == SW_OK);
  sw_record_destroy(r);
  r = NULL;
  /* no start time */
  raw->start_utc[0] = '\0';
  CHECK(sw_record_map_columns(&ctx, raw, &d, "p.mat", &r) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "no start time");
  sw_record_destroy(raw);
}

int main(void) {
  test_bridge_hand_values();
  test_bridge_against_resistors();
  test_bare();
  test_bare_errors();
  test_named_bridge_column();
  test_map_columns();
  return check_summary();
}
