/* CSV records: what fuzzing the reader found it let through (tests/fuzz/crashers/csv/),
 * each now refused with file, line and column: an empty bridge or passage id, a
 * sample rate from the time column beyond what the header may declare, a strain
 * that overflows on the way to microstrain. And what it must still read. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "sw_io.h"

#define HEAD "# strainwatch-record: 1\n# span: 1\n# start_utc: 2026-11-07T15:36:40Z\n"

/* Parses text in the built-in dialect as "r.csv". */
static sw_status_t parse(sw_ctx_t *ctx, const char *text, sw_record_t **r) {
  sw_dialect_t d;
  sw_dialect_default(&d);
  sw_ctx_init(ctx);
  ctx->log = NULL;
  return sw_record_parse_csv(ctx, text, strlen(text), "r.csv", &d, NULL, 0, r);
}

/* text must be refused with SW_EDATA and a message holding where and what. */
static void bad(const char *text, const char *where, const char *what) {
  sw_ctx_t ctx;
  sw_record_t *r = NULL;
  CHECK(parse(&ctx, text, &r) == SW_EDATA);
  CHECK(r == NULL);
  CHECK_CONTAINS(ctx.msg, where);
  CHECK_CONTAINS(ctx.msg, what);
  sw_record_destroy(r);
}

int main(void) {
  sw_ctx_t ctx;
  sw_record_t *r = NULL;

  /* a good record: ids, rate from the time column, strain in strain converted */
  CHECK(
      parse(&ctx,
            HEAD
            "# bridge: b\n# passage: p1\n# train:\n# unit: strain\ntime_s,S1,S2\n0,1e-6,-2e-6\n0.0025,0,0\n",
            &r) == SW_OK);
  if (r) {
    CHECK_STR(r->bridge, "b");
    CHECK_STR(r->passage, "p1");
    CHECK_STR(r->train, ""); /* an empty train is "not declared" */
    CHECK_REL(r->rate_hz, 400, 1e-9);
    CHECK_REL(r->ue[0], 1.0, 1e-12);
    CHECK_REL(r->ue[1], -2.0, 1e-12);
    CHECK(isnan(r->temperature_c)); /* no temperature_c: not measured */
  }
  sw_record_destroy(r);

  /* the girder's temperature from the header (issue 17), written back the same */
  CHECK(parse(&ctx, HEAD "# bridge: b\n# passage: p1\n# temperature_c: -12.5\ntime_s,S1\n0,1\n0.0025,1\n",
              &r) == SW_OK);
  if (r) CHECK(r->temperature_c == -12.5);
  sw_record_destroy(r);
  bad(HEAD "# bridge: b\n# passage: p1\n# temperature_c: warm\ntime_s,S1\n0,1\n0.0025,1\n",
      "r.csv:6:", "temperature_c: 'warm', expected the girder's temperature in degrees Celsius (-80 to 100)");
  bad(HEAD "# bridge: b\n# passage: p1\n# temperature_c: 120\ntime_s,S1\n0,1\n0.0025,1\n",
      "r.csv:6:", "temperature_c: '120'");

  /* a column named after a configured temperature sensor is a temperature channel
   * in degC, whatever the strain's unit (the built-in dialect has no column map) */
  {
    sw_dialect_t d;
    sw_dialect_default(&d);
    static const sw_column_map_t kinds[] = {
        {.column = "", .sensor = "T01", .kind = SW_KIND_TEMPERATURE, .ignore = false}};
    d.sensor_kinds = kinds;
    d.n_sensor_kinds = 1;
    const char *text =
        HEAD "# bridge: b\n# passage: p1\n# unit: strain\ntime_s,S1,T01\n0,1e-6,-3.5\n0.0025,0,-3.4\n";
    sw_ctx_init(&ctx);
    CHECK(sw_record_parse_csv(&ctx, text, strlen(text), "r.csv", &d, NULL, 0, &r) == SW_OK);
    if (r) {
      CHECK(r->n_channels == 2 && r->kind[0] == SW_KIND_STRAIN && r->kind[1] == SW_KIND_TEMPERATURE);
      CHECK_REL(r->ue[0], 1.0, 1e-12);             /* strain: 1e-6 in microstrain */
      CHECK(r->ue[1] == -3.5 && r->ue[3] == -3.4); /* the temperature as written */
    }
    sw_record_destroy(r);
    r = NULL;
  }

  /* ids that name something may not be empty (they become archive keys and folders) */
  bad(HEAD "# bridge:\n# passage: p1\ntime_s,S1\n0,1\n0.0025,1\n",
      "r.csv:4:", "bridge: empty, expected a name");
  bad(HEAD "# bridge: b\n# passage:   \ntime_s,S1\n0,1\n0.0025,1\n",
      "r.csv:5:", "passage: empty, expected a name");

  /* the rate from the time column has the header's bound: 1e6 Hz */
  bad(HEAD "# bridge: b\n# passage: p1\ntime_s,S1\n0,1\n1e-300,1\n", "r.csv:8:1:",
      "time_s: advances by 1e-300 s a sample (1e+300 Hz), expected a sample rate of at most 1e+06 Hz");
  bad(HEAD "# bridge: b\n# passage: p1\ntime_s,S1\n0,1\n5e-324,1\n", "r.csv:8:1:", "(inf Hz)");
  CHECK(parse(&ctx, HEAD "# bridge: b\n# passage: p1\ntime_s,S1\n0,1\n1e-6,1\n", &r) ==
        SW_OK); /* 1 MHz: allowed */
  sw_record_destroy(r);

  /* 1e303 strain is a finite number, but 1e309 microstrain is not */
  bad(HEAD "# bridge: b\n# passage: p1\n# unit: strain\ntime_s,S1\n0,1\n0.0025,-1e303\n",
      "r.csv:9:8:", "S1: '-1e303' is out of range in microstrain");
  return check_summary();
}
