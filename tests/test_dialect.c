/* Logger dialects of the CSV reader (issue 16): whitespace delimiter, time-stamp
 * columns (formats, ISO 8601, zones), units in column names by channel kind, column
 * kinds and ignored columns. The files are written here the way loggers write
 * them; every expected value is worked out by hand in the comments. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_io.h"

/* The column map of the monitoring export below. */
static const sw_column_map_t export_map[] = {
    {.column = "d5 (mm)", .sensor = "D05", .kind = SW_KIND_DISPLACEMENT, .ignore = false},
    {.column = "d6",
     .sensor = "D06",
     .kind = SW_KIND_DISPLACEMENT,
     .ignore = false}, /* matched with the unit cut off */
    {.column = "d7 [m]", .sensor = "D07", .kind = SW_KIND_DISPLACEMENT, .ignore = false},
    {.column = "G7", .sensor = "S07", .kind = SW_KIND_STRAIN, .ignore = false},
    {.column = "G8 (m/m)", .sensor = "S08", .kind = SW_KIND_STRAIN, .ignore = false},
    {.column = "Battery (V)", .sensor = "", .kind = SW_KIND_STRAIN, .ignore = true},
};

/* A dialect like the configuration makes of a logger's description. */
static void export_dialect(sw_dialect_t *d) {
  sw_dialect_default(d);
  snprintf(d->name, sizeof d->name, "monitor");
  d->delimiter = '\t';
  d->header_lines = 1;
  d->comment_prefix[0] = '\0';
  d->unit_in_names = true;
  d->time_column[0] = '\0';
  snprintf(d->time_columns[0], SW_ID_MAX, "Date");
  snprintf(d->time_columns[1], SW_ID_MAX, "Time");
  d->n_time_columns = 2;
  snprintf(d->time_format, sizeof d->time_format, "%%d-%%m-%%Y %%H:%%M:%%S");
  d->span = 2;
  snprintf(d->bridge, sizeof d->bridge, "b");
  d->columns = export_map;
  d->n_columns = sizeof export_map / sizeof export_map[0];
}

static sw_status_t parse_with(sw_ctx_t *ctx, const sw_dialect_t *d, const char *text, sw_record_t **r) {
  sw_ctx_init(ctx);
  ctx->log = NULL;
  return sw_record_parse_csv(ctx, text, strlen(text), "x.txt", d, NULL, 0, r);
}

/* text must be refused with SW_EDATA and a message holding where and what. */
static void bad_with(const sw_dialect_t *d, const char *text, const char *where, const char *what) {
  sw_ctx_t ctx;
  sw_record_t *r = NULL;
  CHECK(parse_with(&ctx, d, text, &r) == SW_EDATA);
  CHECK(r == NULL);
  CHECK_CONTAINS(ctx.msg, where);
  CHECK_CONTAINS(ctx.msg, what);
  sw_record_destroy(r);
}

/* The export's first two lines: a free-text header line and the columns. */
#define EXPORT_HEAD                                                                                          \
  "Messung Bruecke Nord\tExport 3.1\r\n"                                                                     \
  "Date\tTime\td5 (mm)\td6 (mm)\td7 [m]\tG7 (m/m)\tG8 (m/m)\tBattery (V)\r\n"

static void test_export(void) {
  sw_dialect_t d;
  export_dialect(&d);
  sw_ctx_t ctx;
  sw_record_t *r = NULL;
  /* 250 Hz: stamps 4 ms apart, day first, milliseconds; CRLF */
  const char *text = EXPORT_HEAD "20-03-2024\t14:03:27.124\t1.25\t-0.5\t0.0025\t1.5e-4\t-2.0e-5\t12.1\r\n"
                                 "20-03-2024\t14:03:27.128\t1.5\t0\t2.5\t0.000151\t0\t12.1\r\n"
                                 "20-03-2024\t14:03:27.132\t1.75\t0.5\t-1\t-3e-6\t1e-6\t12.0\r\n"
                                 "20-03-2024\t14:03:27.136\t2\t1\t0\t0\t0\t12.0\r\n";
  CHECK(parse_with(&ctx, &d, text, &r) == SW_OK);
  if (!r) {
    fprintf(stderr, "%s\n", ctx.msg);
    return;
  }
  CHECK(r->n_channels == 5); /* the battery column skipped, the time columns are not channels */
  CHECK(r->n_samples == 4);
  CHECK_STR(r->channel[0], "D05");
  CHECK_STR(r->channel[1], "D06");
  CHECK_STR(r->channel[2], "D07");
  CHECK_STR(r->channel[3], "S07");
  CHECK_STR(r->channel[4], "S08");
  CHECK(r->kind[0] == SW_KIND_DISPLACEMENT && r->kind[1] == SW_KIND_DISPLACEMENT &&
        r->kind[2] == SW_KIND_DISPLACEMENT);
  CHECK(r->kind[3] == SW_KIND_STRAIN && r->kind[4] == SW_KIND_STRAIN);
  /* row 0: 1.25 mm, -0.5 mm, 0.0025 m = 2.5 mm, 1.5e-4 m/m = 150 µε, -2e-5 m/m = -20 µε */
  CHECK_REL(r->ue[0], 1.25, 1e-12);
  CHECK_REL(r->ue[1], -0.5, 1e-12);
  CHECK_REL(r->ue[2], 2.5, 1e-12);
  CHECK_REL(r->ue[3], 150.0, 1e-12);
  CHECK_REL(r->ue[4], -20.0, 1e-12);
  /* row 1: 2.5 m = 2500 mm, 0.000151 m/m = 151 µε */
  CHECK_REL(r->ue[5 + 2], 2500.0, 1e-12);
  CHECK_REL(r->ue[5 + 3], 151.0, 1e-12);
  /* row 2: -1 m = -1000 mm, -3e-6 m/m = -3 µε, 1e-6 m/m = 1 µε */
  CHECK_REL(r->ue[10 + 2], -1000.0, 1e-12);
  CHECK_REL(r->ue[10 + 3], -3.0, 1e-12);
  CHECK_REL(r->ue[10 + 4], 1.0, 1e-12);
  CHECK_REL(r->rate_hz, 250.0, 1e-9); /* (27.136 - 27.124) s / 3 intervals = 4 ms */
  /* the first stamp's whole second, in UTC (no zone: UTC) */
  CHECK_STR(r->start_utc, "2024-03-20T14:03:27Z");
  CHECK_STR(r->passage, "2024-03-20T14:03:27Z");
  CHECK_STR(r->bridge, "b");
  CHECK(r->span == 2);
  sw_record_destroy(r);

  /* the same with a zone of +08:00: 14:03 local is 06:03 UTC */
  d.time_zone_s = 8 * 3600;
  CHECK(parse_with(&ctx, &d, text, &r) == SW_OK);
  if (r) CHECK_STR(r->start_utc, "2024-03-20T06:03:27Z");
  sw_record_destroy(r);
  /* -05:00: 14:03 local is 19:03 UTC */
  d.time_zone_s = -5 * 3600;
  CHECK(parse_with(&ctx, &d, text, &r) == SW_OK);
  if (r) CHECK_STR(r->start_utc, "2024-03-20T19:03:27Z");
  sw_record_destroy(r);
  /* a stamp before midnight at -05:00 is the next day in UTC */
  CHECK(parse_with(&ctx, &d,
                   EXPORT_HEAD "31-12-2024\t23:59:59.996\t1\t1\t1\t0\t0\t1\r\n"
                               "01-01-2025\t00:00:00.000\t1\t1\t1\t0\t0\t1\r\n",
                   &r) == SW_OK);
  if (r) {
    CHECK_STR(r->start_utc, "2025-01-01T04:59:59Z");
    CHECK_REL(r->rate_hz, 250.0, 1e-9); /* 4 ms over the year's end */
  }
  sw_record_destroy(r);
}

/* The export's stamp problems, each with its line and column. Lines: 1 header, 2
 * columns, 3 the first data line. */
static void test_stamp_errors(void) {
  sw_dialect_t d;
  export_dialect(&d);
#define ROW(stamp) "20-03-2024\t" stamp "\t1\t1\t1\t0\t0\t1\r\n"
  /* unparseable: "14:0x" — the minutes are "0" then 'x' where ':' is expected:
   * the time field starts at column 12 (after "20-03-2024\t"), "14:0" is 4
   * characters, so 'x' is column 16 */
  bad_with(&d, EXPORT_HEAD ROW("14:03:27.124") ROW("14:0x:27.128"),
           "x.txt:4:16:", "time stamp '20-03-2024 14:0x:27.128': expected ':' (time_format");
  /* a date that does not exist */
  bad_with(&d, EXPORT_HEAD "31-02-2024\t14:03:27.124\t1\t1\t1\t0\t0\t1\r\n",
           "x.txt:3:", "expected a day that the month has");
  /* before 1970 (start_utc could not say it) */
  bad_with(&d, EXPORT_HEAD "31-12-1969\t23:59:59.996\t1\t1\t1\t0\t0\t1\r\n",
           "x.txt:3:1:", "expected a time from 1970 to 9999 in UTC");
  /* a month name where %m wants digits */
  bad_with(&d, EXPORT_HEAD "20-Mar-2024\t14:03:27.124\t1\t1\t1\t0\t0\t1\r\n",
           "x.txt:3:4:", "expected a month number (%m)");
  /* repeated: line 5 has line 4's stamp */
  bad_with(&d, EXPORT_HEAD ROW("14:03:27.124") ROW("14:03:27.128") ROW("14:03:27.128") ROW("14:03:27.132"),
           "x.txt:5:1:", "repeated time stamp 2024-03-20T14:03:27.128Z (as on line 4), expected a later one");
  /* decreasing: 27.120 after 27.128 */
  bad_with(
      &d, EXPORT_HEAD ROW("14:03:27.124") ROW("14:03:27.128") ROW("14:03:27.120"), "x.txt:5:1:",
      "time stamp 2024-03-20T14:03:27.120Z is 0.008 s before 2024-03-20T14:03:27.128Z of line 4, expected "
      "stamps increasing");
  /* a gap: 27.132 missing, 8 ms = two intervals */
  bad_with(&d, EXPORT_HEAD ROW("14:03:27.124") ROW("14:03:27.128") ROW("14:03:27.136") ROW("14:03:27.140"),
           "x.txt:5:1:",
           "gap in the time stamps: 2024-03-20T14:03:27.136Z is 0.008 s after 2024-03-20T14:03:27.128Z of "
           "line 4, about 1 sample(s) missing, expected the next sample 0.004 s later");
  /* uneven: stamps 0, 4, 10, 14, 16, 20 ms (intervals 4, 6, 4, 2, 4); the
   * least-squares interval is sum((k - 2.5) t_k) / sum((k - 2.5)^2) = 70 / 17.5 = 4 ms,
   * so 250 Hz; 6 ms is 0.5 of an interval off, beyond 0.1 + the 1 ms resolution
   * (0.25 of an interval); no gap: 6 ms < 1.5 x 4 (the median) + 1 ms */
  bad_with(
      &d,
      EXPORT_HEAD ROW("14:03:27.124") ROW("14:03:27.128") ROW("14:03:27.134") ROW("14:03:27.138")
          ROW("14:03:27.140") ROW("14:03:27.144"),
      "x.txt:5:1:",
      "uneven time stamps: 2024-03-20T14:03:27.134Z is 0.006 s after 2024-03-20T14:03:27.128Z of line 4, "
      "expected 0.004 s (250 Hz) within 0.1 of a sample interval");
  /* the stamps' resolution (1 ms, a quarter of the interval) is allowed on top of
   * the tolerance: 5 ms and 3 ms intervals pass, |5/4 - 1| = 0.25 <= 0.1 + 0.25 */
  sw_ctx_t ctx;
  sw_record_t *r = NULL;
  CHECK(parse_with(&ctx, &d,
                   EXPORT_HEAD ROW("14:03:27.124") ROW("14:03:27.129") ROW("14:03:27.132")
                       ROW("14:03:27.136"),
                   &r) == SW_OK);
  sw_record_destroy(r);
  /* a time column missing from the file */
  bad_with(&d, "x\tx\r\nDate\td5 (mm)\r\n20-03-2024\t1\r\n",
           "x.txt:2:", "no time column 'Time', expected the columns Date, Time of dialect monitor");
#undef ROW
}

/* 400 Hz stamped in milliseconds (0, 3, 5, 8, 10 ... ms, rounded half up, as loggers
 * write them) for 40 s: every interval 2 or 3 ms, within the tolerance plus the
 * resolution; the rate is 400 Hz to the 1e-6 the feature extraction asks of it,
 * where the first-to-last interval would give 39.998 s / 15999 = 399.995 Hz. */
static void test_rounded_stamps(void) {
  sw_dialect_t d;
  export_dialect(&d);
  static const sw_column_map_t map1[] = {
      {.column = "G7", .sensor = "S07", .kind = SW_KIND_STRAIN, .ignore = false}};
  d.columns = map1;
  d.n_columns = 1;
  size_t n = 16000, cap = 64 + n * 40;
  char *text = malloc(cap);
  if (!text) return;
  size_t len = (size_t)snprintf(text, cap, "h\nDate\tTime\tG7\n");
  for (size_t k = 0; k < n; k++) {
    long ms = (long)((double)k * 2.5 + 0.5);
    long s = 10 * 3600 + ms / 1000;
    len += (size_t)snprintf(text + len, cap - len, "01-02-2025\t%02ld:%02ld:%02ld.%03ld\t1\n", s / 3600,
                            s / 60 % 60, s % 60, ms % 1000);
  }
  sw_ctx_t ctx;
  sw_record_t *r = NULL;
  CHECK(parse_with(&ctx, &d, text, &r) == SW_OK);
  if (r) {
    CHECK(r->n_samples == 16000);
    CHECK_REL(r->rate_hz, 400.0, 1e-6);
    CHECK_STR(r->start_utc, "2025-02-01T10:00:00Z");
  } else {
    fprintf(stderr, "%s\n", ctx.msg);
  }
  sw_record_destroy(r);
  free(text);
}

/* Units that do not fit the channel's kind, units nobody knows, columns not in the
 * map. */
static void test_units_and_columns(void) {
  sw_dialect_t d;
  export_dialect(&d);
  const char *row = "20-03-2024\t14:03:27.124\t1\t1\t1\t0\t0\t1\r\n";
  char text[1024];
  /* G7 in mm: column 6 of the column line starts after "Date\tTime\td5 (mm)\td6 (mm)\td7 [m]\t",
   * 5 + 5 + 8 + 8 + 7 = 33 characters, so at column 34 */
  snprintf(text, sizeof text,
           "h\r\nDate\tTime\td5 (mm)\td6 (mm)\td7 [m]\tG7 (mm)\tG8 (m/m)\tBattery (V)\r\n%s", row);
  bad_with(
      &d, text, "x.txt:2:34:",
      "column 'G7 (mm)': 'mm' is a unit of displacement, expected for a strain channel m/m, strain, µm/m");
  /* d6 in microstrain */
  snprintf(text, sizeof text,
           "h\r\nDate\tTime\td5 (mm)\td6 (ue)\td7 [m]\tG7 (m/m)\tG8 (m/m)\tBattery (V)\r\n%s", row);
  bad_with(&d, text, "x.txt:2:19:",
           "column 'd6 (ue)': 'ue' is a unit of strain, expected for a displacement channel mm, m, µm or um");
  /* a unit nobody knows */
  snprintf(text, sizeof text,
           "h\r\nDate\tTime\td5 (mm)\td6 (mm)\td7 [m]\tG7 (furlong)\tG8 (m/m)\tBattery (V)\r\n%s", row);
  bad_with(&d, text, "x.txt:2:34:",
           "column 'G7 (furlong)': unknown unit 'furlong', expected for a strain channel m/m, strain");
  /* a column not in the map: refused, or skipped with ignore_unknown_columns */
  snprintf(text, sizeof text,
           "h\r\nDate\tTime\td5 (mm)\td6 (mm)\td7 [m]\tG7 (m/m)\tG8 (m/m)\tBattery (V)\tT1 (degC)\r\n"
           "20-03-2024\t14:03:27.124\t1\t1\t1\t0\t0\t1\t20.5\r\n");
  bad_with(&d, text, "x.txt:2:64:",
           "unknown column 'T1 (degC)': not in dialect monitor's column map, expected one of its columns (or "
           "ignore_unknown_columns: true)");
  d.ignore_unknown_columns = true;
  d.rate_hz = 250; /* one sample: the rate declared */
  sw_ctx_t ctx;
  sw_record_t *r = NULL;
  CHECK(parse_with(&ctx, &d, text, &r) == SW_OK);
  if (r) CHECK(r->n_channels == 5);
  sw_record_destroy(r);

  /* temperature and acceleration channels: °C as they are, g to m/s² */
  static const sw_column_map_t map2[] = {
      {.column = "T1", .sensor = "T01", .kind = SW_KIND_TEMPERATURE, .ignore = false},
      {.column = "A1", .sensor = "A01", .kind = SW_KIND_ACCELERATION, .ignore = false},
      {.column = "A2", .sensor = "A02", .kind = SW_KIND_ACCELERATION, .ignore = false},
      {.column = "S1", .sensor = "S01", .kind = SW_KIND_STRAIN, .ignore = false}};
  d.columns = map2;
  d.n_columns = 4;
  d.ignore_unknown_columns = false;
  d.rate_hz = 100; /* one sample: the rate declared */
  CHECK(parse_with(&ctx, &d,
                   "h\nDate\tTime\tT1 [°C]\tA1 [g]\tA2 (m/s²)\tS1 [µm/m]\n"
                   "20-03-2024\t14:03:27.124\t20.5\t0.5\t-1.25\t3.5\n",
                   &r) == SW_OK);
  if (r) {
    CHECK(r->kind[0] == SW_KIND_TEMPERATURE && r->kind[1] == SW_KIND_ACCELERATION &&
          r->kind[3] == SW_KIND_STRAIN);
    CHECK_REL(r->ue[0], 20.5, 1e-12);
    CHECK_REL(r->ue[1], 0.5 * 9.80665, 1e-12); /* standard gravity */
    CHECK_REL(r->ue[2], -1.25, 1e-12);
    CHECK_REL(r->ue[3], 3.5, 1e-12);
    CHECK_REL(r->rate_hz, 100.0, 1e-12);
  }
  sw_record_destroy(r);
}

/* Runs of blanks and tabs as the delimiter, blanks at either end of a line. */
static void test_whitespace(void) {
  sw_dialect_t d;
  sw_dialect_default(&d);
  snprintf(d.name, sizeof d.name, "ws");
  d.delimiter = ' ';
  d.comment_prefix[0] = '\0';
  d.span = 1;
  snprintf(d.bridge, sizeof d.bridge, "b");
  snprintf(d.key_start, sizeof d.key_start, "start");
  const char *text = "start: 2026-11-07T15:36:40Z\n"
                     "  time_s   S1\tS2  \n"
                     "   0   1.5    -2\n"
                     "0.0025\t\t 3 4   \n"
                     " 0.005 5 \t 6\n";
  sw_ctx_t ctx;
  sw_record_t *r = NULL;
  d.header_lines = 1;
  CHECK(parse_with(&ctx, &d, text, &r) == SW_OK);
  if (r) {
    CHECK(r->n_channels == 2 && r->n_samples == 3);
    CHECK_STR(r->channel[1], "S2");
    CHECK_REL(r->ue[0], 1.5, 1e-12);
    CHECK_REL(r->ue[1], -2.0, 1e-12);
    CHECK_REL(r->ue[2], 3.0, 1e-12);
    CHECK_REL(r->ue[5], 6.0, 1e-12);
    CHECK_REL(r->rate_hz, 400.0, 1e-9);
    CHECK_STR(r->start_utc, "2026-11-07T15:36:40Z");
  } else {
    fprintf(stderr, "%s\n", ctx.msg);
  }
  sw_record_destroy(r);
  /* numbers with exponents read exactly (the nearest double, as the C literal) */
  CHECK(
      parse_with(&ctx, &d,
                 "start: 2026-11-07T15:36:40Z\ntime_s S1 S2\n0 1.2345e2 -7E-3\n2.5e-3 12.5e-1 3.000001e+05\n",
                 &r) == SW_OK);
  if (r) {
    CHECK(r->ue[0] == 123.45);
    CHECK(r->ue[1] == -0.007);
    CHECK(r->ue[2] == 1.25);
    CHECK(r->ue[3] == 300000.1);
    CHECK_REL(r->rate_hz, 400.0, 1e-12);
  }
  sw_record_destroy(r);
  /* a missing field is a count error, not an empty number */
  bad_with(&d, "start: 2026-11-07T15:36:40Z\ntime_s S1 S2\n0 1 2\n0.0025   3\n",
           "x.txt:4:", "2 columns, expected 3 as in the column line 2");
  /* a word among the numbers: its column counted from the line's start */
  bad_with(&d, "start: 2026-11-07T15:36:40Z\ntime_s S1 S2\n0 1 2\n0.0025  abc 3\n",
           "x.txt:4:9:", "S1: 'abc' is not a number");
}

/* ISO 8601 stamps, with Z, an offset or no zone (the dialect's); ';' and ','. */
static void test_iso_and_comma(void) {
  sw_dialect_t d;
  sw_dialect_default(&d);
  snprintf(d.name, sizeof d.name, "iso");
  d.delimiter = ';';
  d.decimal = ',';
  d.comment_prefix[0] = '\0';
  d.time_column[0] = '\0';
  snprintf(d.time_columns[0], SW_ID_MAX, "Zeit");
  d.n_time_columns = 1;
  d.span = 1;
  snprintf(d.bridge, sizeof d.bridge, "b");
  sw_ctx_t ctx;
  sw_record_t *r = NULL;
  /* 2 ms: 500 Hz; Z */
  CHECK(parse_with(&ctx, &d,
                   "Zeit;S1\n2024-03-20T14:03:27.124Z;1,5\n2024-03-20T14:03:27.126Z;2,5\n"
                   "2024-03-20T14:03:27.128Z;3,5\n",
                   &r) == SW_OK);
  if (r) {
    CHECK_STR(r->start_utc, "2024-03-20T14:03:27Z");
    CHECK_REL(r->rate_hz, 500.0, 1e-9);
    CHECK_REL(r->ue[2], 3.5, 1e-12);
  }
  sw_record_destroy(r);
  /* +08:00 in the stamp: 22:03 there is 14:03 UTC; a blank for the T, ',' as the
   * decimal of the seconds */
  CHECK(parse_with(&ctx, &d, "Zeit;S1\n2024-03-20 22:03:27,500+08:00;1\n2024-03-20 22:03:28,000+08:00;2\n",
                   &r) == SW_OK);
  if (r) {
    CHECK_STR(r->start_utc, "2024-03-20T14:03:27Z");
    CHECK_REL(r->rate_hz, 2.0, 1e-9);
  }
  sw_record_destroy(r);
  /* no zone in the stamp: the dialect's, +0800 here */
  d.time_zone_s = 8 * 3600;
  CHECK(parse_with(&ctx, &d, "Zeit;S1\n2024-03-20T02:00:00;1\n2024-03-20T02:00:01;2\n", &r) == SW_OK);
  if (r) CHECK_STR(r->start_utc, "2024-03-19T18:00:00Z");
  sw_record_destroy(r);
  /* a stamp's zone wins over the dialect's */
  CHECK(parse_with(&ctx, &d, "Zeit;S1\n2024-03-20T02:00:00-0100;1\n2024-03-20T02:00:01-0100;2\n", &r) ==
        SW_OK);
  if (r) CHECK_STR(r->start_utc, "2024-03-20T03:00:00Z");
  sw_record_destroy(r);
  /* a header start wins over the stamps */
  d.header_lines = 1;
  snprintf(d.key_start, sizeof d.key_start, "Start");
  CHECK(parse_with(&ctx, &d,
                   "Start=2024-03-20T03:00:05Z\nZeit;S1\n2024-03-20T02:00:00;1\n2024-03-20T02:00:01;2\n",
                   &r) == SW_OK);
  if (r) CHECK_STR(r->start_utc, "2024-03-20T03:00:05Z");
  sw_record_destroy(r);
  d.header_lines = 0;
  /* not ISO: the column of the fault (the 'T' is missing at column 11) */
  bad_with(&d, "Zeit;S1\n2024-03-20/02:00:00;1\n", "x.txt:2:11:",
           "time stamp '2024-03-20/02:00:00': expected 'T' between date and time (time_format \"ISO 8601\")");
  /* a declared rate that the stamps do not keep */
  d.rate_hz = 400;
  bad_with(&d, "Zeit;S1\n2024-03-20T02:00:00;1\n2024-03-20T02:00:01;2\n", "x.txt",
           "sample-rate mismatch: sample_rate_hz is 400 Hz but the time stamps advance at 1 Hz");
}

/* %b and %y, literal characters, one stamp column. */
static void test_format_parts(void) {
  sw_dialect_t d;
  sw_dialect_default(&d);
  snprintf(d.name, sizeof d.name, "fmt");
  d.comment_prefix[0] = '\0';
  d.time_column[0] = '\0';
  snprintf(d.time_columns[0], SW_ID_MAX, "When");
  d.n_time_columns = 1;
  snprintf(d.time_format, sizeof d.time_format, "%%d %%b %%y/%%Hh%%M'%%S");
  d.span = 1;
  snprintf(d.bridge, sizeof d.bridge, "b");
  sw_ctx_t ctx;
  sw_record_t *r = NULL;
  CHECK(parse_with(&ctx, &d, "When,S1\n7 nov 26/15h36'40.00,1\n7 Nov 26/15h36'40.25,2\n", &r) == SW_OK);
  if (r) {
    CHECK_STR(r->start_utc, "2026-11-07T15:36:40Z");
    CHECK_REL(r->rate_hz, 4.0, 1e-9);
  } else {
    fprintf(stderr, "%s\n", ctx.msg);
  }
  sw_record_destroy(r);
  bad_with(&d, "When,S1\n7 Nox 26/15h36'40.00,1\n", "x.txt:2:3:", "expected a month name Jan ... Dec (%b)");
}

/* Fixed zone offsets of the configuration's time_zone; named zones are refused. */
static void test_zones(void) {
  int z = 1;
  CHECK(sw_time_zone_parse("UTC", &z) == 0 && z == 0);
  CHECK(sw_time_zone_parse("Z", &z) == 0 && z == 0);
  CHECK(sw_time_zone_parse("+08:00", &z) == 0 && z == 28800);
  CHECK(sw_time_zone_parse("+0800", &z) == 0 && z == 28800);
  CHECK(sw_time_zone_parse("+05:30", &z) == 0 && z == 19800);
  CHECK(sw_time_zone_parse("-05:00", &z) == 0 && z == -18000);
  CHECK(sw_time_zone_parse("-05", &z) == 0 && z == -18000);
  CHECK(sw_time_zone_parse("Europe/Berlin", &z) == -1);
  CHECK(sw_time_zone_parse("+8", &z) == -1);
  CHECK(sw_time_zone_parse("+19:00", &z) == -1);
  CHECK(sw_time_zone_parse("+08:", &z) == -1);
  CHECK(sw_time_zone_parse("", &z) == -1);
}

int main(void) {
  test_zones();
  test_export();
  test_rounded_stamps();
  test_stamp_errors();
  test_units_and_columns();
  test_whitespace();
  test_iso_and_comma();
  test_format_parts();
  return check_summary();
}
