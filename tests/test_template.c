/* Report templates: a good template parses into its directives; every error names
 * the file, the line and the offending word; placeholders are filled from a span
 * assessment; the built-in templates parse; the layout writes its pages. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "sw_report.h"

#define LEN(s) strlen(s)

/* Parses text as "t.tmpl"; returns the status and leaves the message in ctx. */
static sw_status_t parse(sw_ctx_t *ctx, const char *text, sw_template_t **t) {
  sw_ctx_init(ctx);
  return sw_template_parse(ctx, text, LEN(text), "t.tmpl", t);
}

/* text must fail with SW_ECONFIG and a message holding both where and what. */
static void bad(const char *text, const char *where, const char *what) {
  sw_ctx_t ctx;
  sw_template_t *t = NULL;
  CHECK(parse(&ctx, text, &t) == SW_ECONFIG);
  CHECK(t == NULL);
  CHECK_CONTAINS(ctx.msg, where);
  CHECK_CONTAINS(ctx.msg, what);
}

static const char *good = "# a comment\n"
                          "font DejaVu Sans\n"
                          "meta title Report {bridge} span {span}\n"
                          "header {bridge} | page {page} of {pages}\n"
                          "label alert ALARM\n"
                          "\n"
                          "heading 1 Span {span}\n"
                          "condition\n"
                          "text f1 = <b>{f1_hz:2} Hz</b>, \\\n"
                          "  d = {d_max_mm} mm\n"
                          "table code_checks\n"
                          "figure degradation height=0.3 The map.\n"
                          "figure girder\n"
                          "pagebreak\n"
                          "space 12\n"
                          "heading 2 Braces {{literal}}\n";

/* The text of the PDF template text lays out for the assessment JSON vars (pdftotext
 * -raw; NULL when the tool is missing). Caller g_free()s. */
static char *laid_out_text(const char *text, const char *vars) {
  if (access("/usr/bin/pdftotext", X_OK) != 0) return NULL;
  sw_ctx_t ctx;
  sw_template_t *t = NULL;
  char *out = NULL;
  json_error_t je;
  json_t *v = json_loads(vars, 0, &je);
  CHECK(v != NULL);
  CHECK(parse(&ctx, text, &t) == SW_OK);
  char dir[] = "/tmp/sw-test-template-XXXXXX";
  CHECK(mkdtemp(dir) != NULL);
  char pdf[256], cmd[400], png[256];
  snprintf(pdf, sizeof pdf, "%s/report.pdf", dir);
  sw_report_layout_opts_t lo = {.pdf_path = pdf, .png_dir = NULL, .png_dpi = 40};
  if (t && v) {
    sw_ctx_init(&ctx);
    CHECK(sw_report_layout(&ctx, t, v, NULL, 0, &lo, NULL) == SW_OK);
    snprintf(cmd, sizeof cmd, "/usr/bin/pdftotext -q -raw '%s' -", pdf);
    FILE *p = popen(cmd, "r");
    GString *g = g_string_new(NULL);
    char buf[512];
    size_t n;
    while (p && (n = fread(buf, 1, sizeof buf, p)) > 0)
      g_string_append_len(g, buf, (gssize)n);
    if (p) CHECK(pclose(p) == 0);
    out = g_string_free(g, FALSE);
  }
  remove(pdf);
  snprintf(png, sizeof png, "%s/page-1.png", dir);
  remove(png);
  rmdir(dir);
  sw_template_destroy(t);
  json_decref(v);
  return out;
}

/* The temperature table (issue 17): normalised and extrapolated, and not normalised. */
static void test_temperature_table(void) {
  const char *norm = "{\"f1_hz\": 8.4312, \"f1_baseline_hz\": 8.2101, \"f1_normalised_hz\": 8.1502,"
                     " \"f1_baseline_normalised_hz\": 8.1624, \"f1_change_pct\": -0.149, \"f1_z\": -1.27,"
                     " \"f1_change_measured_pct\": 2.693, \"f1_z_measured\": 14.04,"
                     " \"temperature_extrapolated\": true, \"temperature\": {\"normalised\": true,"
                     " \"reference_c\": 15, \"period_c\": {\"min\": -8.96, \"median\": -3.04, \"max\": 2.2},"
                     " \"baseline_c\": {\"min\": -2.5, \"max\": 28.04}}}";
  char *s = laid_out_text("table temperature\n", norm);
  if (!s) {
    printf("pdftotext missing: the temperature table's text not checked\n");
    return;
  }
  CHECK_CONTAINS(s, "Girder temperature, min … max (°C) −9.0 … 2.2 −2.5 … 28.0");
  CHECK_CONTAINS(s, "Girder temperature, median (°C) −3.0");
  CHECK_CONTAINS(s, "Reference temperature (°C) 15.0 15.0");
  CHECK_CONTAINS(s, "as measured, median (Hz) 8.431 8.210");
  CHECK_CONTAINS(s, "at the reference temperature, median (Hz) 8.150 8.162");
  CHECK_CONTAINS(s, "2.69 (z 14.0)");
  CHECK_CONTAINS(s, "−0.15 (z −1.3)");
  CHECK_CONTAINS(s, "Temperature extrapolated yes");
  CHECK_CONTAINS(s, "Temperature extrapolated: the period lies beyond the baseline");
  g_free(s);
  /* measured temperatures, no model: the measured rows and the note, nothing at the reference */
  s = laid_out_text(
      "table temperature\n",
      "{\"f1_hz\": 8.4312, \"f1_baseline_hz\": 8.2101, \"f1_change_pct\": 2.693, \"f1_z\": 14.04,"
      " \"f1_normalised_hz\": null, \"temperature_extrapolated\": false, \"temperature\":"
      " {\"normalised\": false, \"reference_c\": null, \"period_c\": {\"min\": 1, \"median\": 2,"
      " \"max\": 3}, \"baseline_c\": {\"min\": null, \"max\": null}}}");
  CHECK(s != NULL);
  CHECK_CONTAINS(s, "Girder temperature, min … max (°C) 1.0 … 3.0 —");
  CHECK_CONTAINS(s, "2.69 (z 14.0)");
  CHECK_CONTAINS(s, "f₁ is compared as measured");
  CHECK(s && strstr(s, "Reference temperature") == NULL && strstr(s, "extrapolated") == NULL);
  g_free(s);
  /* an assessment of schema 3 (no temperature at all): only the note */
  s = laid_out_text("table temperature\n", "{\"f1_hz\": 8.4312, \"f1_change_pct\": 0.5}");
  CHECK(s != NULL);
  CHECK_CONTAINS(s, "f₁ is compared as measured");
  CHECK(s && strstr(s, "Girder temperature") == NULL);
  g_free(s);
}

/* Reads a whole file into a GLib string (NULL if it cannot be read). */
static char *file_text(const char *path) {
  char *s = NULL;
  return g_file_get_contents(path, &s, NULL, NULL) ? s : NULL;
}

/* The overview's temperature columns (issue 17): f1 at the reference temperature and
 * the period's median temperature in index.json and index.pdf, with the note. */
static void test_index_temperature(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  char dir[] = "/tmp/sw-test-index-XXXXXX";
  CHECK(mkdtemp(dir) != NULL);
  sw_index_rows_t rows = {0};
  CHECK(sw_index_rows_add_empty(&ctx, &rows, "b", 1) == SW_OK);
  CHECK(sw_index_rows_add_empty(&ctx, &rows, "b", 2) == SW_OK);
  CHECK(sw_index_rows_add_empty(&ctx, &rows, "b", 3) == SW_OK);
  if (rows.n == 3) {
    snprintf(rows.row[0].period, sizeof rows.row[0].period, "2027-01");
    snprintf(rows.row[1].period, sizeof rows.row[1].period, "2026-11");
    rows.row[0].json = strdup("{\"schema\": 4, \"span\": 1, \"condition\": \"good\", \"f1_hz\": 8.4312,"
                              " \"f1_normalised_hz\": 8.1502, \"temperature_extrapolated\": true,"
                              " \"d_max_mm\": 0.41, \"temperature\": {\"normalised\": true,"
                              " \"period_c\": {\"min\": -8.9, \"median\": -3.04, \"max\": 2.2}},"
                              " \"fatigue\": {\"governing\": \"tendon-mid\", \"details\": [{\"name\":"
                              " \"rebar-mid\", \"remaining_life_years\": 40}, {\"name\": \"tendon-mid\","
                              " \"remaining_life_years\": 1000, \"remaining_life_capped\": true}]}}");
    /* an assessment of schema 3: no temperature */
    rows.row[1].json = strdup(
        "{\"schema\": 3, \"span\": 2, \"condition\": \"watch\", \"f1_hz\": 7.9021, \"d_max_mm\": 0.52}");
  }
  CHECK(sw_report_index_write(&ctx, &rows, NULL, "b", dir, "2026-12-01 00:00 UTC", NULL) == SW_OK);
  if (ctx.status) fprintf(stderr, "%s\n", ctx.msg);
  char p[300];
  snprintf(p, sizeof p, "%s/index.json", dir);
  char *js = file_text(p);
  json_error_t je;
  json_t *j = js ? json_loads(js, 0, &je) : NULL;
  json_t *sp = json_object_get(j, "spans");
  CHECK(json_array_size(sp) == 3);
  CHECK(json_real_value(json_object_get(json_array_get(sp, 0), "f1_normalised_hz")) == 8.1502);
  CHECK(json_real_value(json_object_get(json_array_get(sp, 0), "temperature_c")) == -3.04);
  CHECK(json_is_true(json_object_get(json_array_get(sp, 0), "temperature_extrapolated")));
  CHECK(json_is_null(json_object_get(json_array_get(sp, 1), "f1_normalised_hz")));
  CHECK(json_is_null(json_object_get(json_array_get(sp, 1), "temperature_c")));
  CHECK_STR(json_string_value(json_object_get(json_array_get(sp, 0), "fatigue_governing")), "tendon-mid");
  CHECK(json_number_value(json_object_get(json_array_get(sp, 0), "fatigue_life_years")) == 1000);
  CHECK(json_is_true(json_object_get(json_array_get(sp, 0), "fatigue_life_capped")));
  CHECK(json_is_null(json_object_get(json_array_get(sp, 1), "fatigue_governing")));
  json_decref(j);
  g_free(js);
  snprintf(p, sizeof p, "%s/index.pdf", dir);
  if (access("/usr/bin/pdftotext", X_OK) == 0) {
    char cmd[700], txt[300];
    snprintf(txt, sizeof txt, "%s/index.txt", dir);
    snprintf(cmd, sizeof cmd, "/usr/bin/pdftotext -q -raw '%s' '%s'", p, txt);
    CHECK(system(cmd) == 0);
    char *t = file_text(txt);
    CHECK(t != NULL);
    CHECK_CONTAINS(t, "f1 (Hz) f1 ref T (°C) dmax (mm) Life (a)");
    CHECK_CONTAINS(t, "8.431 8.150* −3.0 0.410 > 1000");
    CHECK_CONTAINS(t, "7.902 — — 0.520 —");
    CHECK_CONTAINS(t, "Life (a): the governing fatigue detail's remaining life in years");
    CHECK_CONTAINS(t, "f1 ref: f1 at the reference temperature");
    CHECK_CONTAINS(t, "*: temperature extrapolated");
    g_free(t);
    remove(txt);
  } else {
    printf("pdftotext missing: the overview's text not checked\n");
  }
  remove(p);
  /* the line's overview: a bridge column before them all, the life column too */
  CHECK(sw_report_index_write(&ctx, &rows, "line-7", "b", dir, "2026-12-01 00:00 UTC", NULL) == SW_OK);
  if (access("/usr/bin/pdftotext", X_OK) == 0) {
    char cmd[700];
    snprintf(cmd, sizeof cmd, "/usr/bin/pdftotext -q -raw '%s' - | grep -q '^b 1 2027-01 .* 0.410 > 1000'",
             p);
    CHECK(system(cmd) == 0);
  }
  const char *keep = getenv("SW_KEEP_INDEX"); /* a copy to look at */
  if (keep) {
    char cmd[700];
    snprintf(cmd, sizeof cmd, "cp '%s' '%s'", p, keep);
    CHECK(system(cmd) == 0);
  }
  remove(p);
  snprintf(p, sizeof p, "%s/index.json", dir);
  remove(p);
  rmdir(dir);
  sw_index_rows_free(&rows);
}

/* A passage of span 2 at temperature T (NAN: none) with first frequency f1. */
static sw_passage_features_t *tpassage(double T, double f1) {
  sw_passage_features_t *f = NULL;
  if (sw_features_create(NULL, 1, 0, &f) != SW_OK) abort();
  f->span = 2;
  f->temperature_c = T;
  f->f1_hz = f1;
  f->free_weak = false;
  return f;
}

/* Figure 10 from passages whose f1 follows a known law: drawn with the period's
 * passages on its axes and one far outlier off the scale, and left out (SW_EDATA with
 * the reason) without a temperature model or without the period's temperatures. */
static void test_fig_temperature(void) {
  enum { NB = 60, NC = 20 };
  sw_passage_features_t *b[NB], *c[NC], *cn[NC];
  sw_rng_t g;
  sw_rng_seed(&g, 5);
  /* 8.0 Hz at 15 degC, -0.2 %/degC, 0.01 Hz of scatter; a baseline of 5 to 28 degC */
  for (size_t i = 0; i < NB; i++) {
    double T = 5 + 23.0 * (double)i / (NB - 1);
    b[i] = tpassage(T, 8.0 * (1 - 0.002 * (T - 15)) + 0.01 * sw_rng_normal(&g));
  }
  for (size_t i = 0; i < NC; i++) {
    double T = 10.0 * (double)i / (NC - 1);
    c[i] = tpassage(T, 8.0 * (1 - 0.002 * (T - 15)) + 0.01 * sw_rng_normal(&g));
    cn[i] = tpassage(NAN, c[i]->f1_hz);
  }
  c[7]->f1_hz = 13.0; /* another mode taken for the first */
  sw_span_calibration_t *cal = calloc(1, sizeof *cal), *none = calloc(1, sizeof *none);
  sw_span_assessment_t *a = calloc(1, sizeof *a);
  if (!cal || !none || !a) abort();
  sw_temperature_options_t o;
  sw_temperature_options_default(&o);
  CHECK(sw_temperature_fit(NULL, (const sw_passage_features_t *const *)b, NB, &o, &cal->temperature) ==
        SW_OK);
  CHECK(cal->temperature.n == NB);
  a->freq.normalised = a->freq.extrapolated = true;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_chart_t *ch = NULL;
  CHECK(sw_fig_temperature(&ctx, NULL, 2, cal, a, (const sw_passage_features_t *const *)b, NB,
                           (const sw_passage_features_t *const *)c, NC, "2026-09", "2027-01", &ch) == SW_OK);
  if (ctx.status) fprintf(stderr, "%s\n", ctx.msg);
  if (ch) {
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 800, 500);
    cairo_t *cr = cairo_create(sf);
    CHECK(sw_chart_draw(&ctx, ch, cr, 0, 0, 800, 500) == SW_OK);
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
    double lo, hi;
    sw_axes_limits_get(sw_chart_axes(ch, 0), SW_AXIS_X, &lo, &hi);
    CHECK(lo <= 0 && hi >= 28); /* both periods' temperatures */
    sw_axes_limits_get(sw_chart_axes(ch, 0), SW_AXIS_Y, &lo, &hi);
    /* the law's f1 from 0 to 28 degC (8.24 to 7.79 Hz) with its scatter, not the 13 Hz outlier */
    CHECK(lo < 7.79 && lo > 7.6 && hi > 8.24 && hi < 8.5);
    if (!(lo < 7.79 && lo > 7.6 && hi > 8.24 && hi < 8.5)) fprintf(stderr, "  f1 axis %g .. %g\n", lo, hi);
    sw_chart_destroy(ch);
  }
  /* no temperature model: left out, and why */
  sw_ctx_init(&ctx);
  CHECK(sw_fig_temperature(&ctx, NULL, 2, none, a, (const sw_passage_features_t *const *)b, NB,
                           (const sw_passage_features_t *const *)c, NC, "2026-09", "2027-01",
                           &ch) == SW_EDATA);
  CHECK(ch == NULL);
  CHECK_CONTAINS(ctx.msg, "span 2: the calibration has no temperature model");
  CHECK(sw_fig_temperature(&ctx, NULL, 2, NULL, a, NULL, 0, (const sw_passage_features_t *const *)c, NC, NULL,
                           NULL, &ch) == SW_EDATA);
  /* the period's passages have no temperature */
  sw_ctx_init(&ctx);
  CHECK(sw_fig_temperature(&ctx, NULL, 2, cal, a, (const sw_passage_features_t *const *)b, NB,
                           (const sw_passage_features_t *const *)cn, NC, "2026-09", "2027-01",
                           &ch) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "no passage of the period has a girder temperature");
  sw_temperature_model_free(&cal->temperature);
  free(cal), free(none), free(a);
  for (size_t i = 0; i < NB; i++)
    sw_features_destroy(b[i]);
  for (size_t i = 0; i < NC; i++)
    sw_features_destroy(c[i]), sw_features_destroy(cn[i]);
}

/* A fatigue block of two details (issue 20), tendon-mid governing with its life capped. */
static const char *fatigue_json =
    "\"fatigue\": {\"governing\": \"tendon-mid\", \"traffic_basis\": \"the period's counted passages as all"
    " of its traffic (30 days)\", \"watch\": false, \"details\": ["
    "{\"name\": \"tendon-mid\", \"curve\": \"EN1992-1-1:6.4N:curved-steel-ducts\", \"curve_source\":"
    " \"EN 1992-1-1:2004, Table 6.4N, row 2c\", \"path\": \"plane sections: S16, S17\","
    " \"equivalent_range_MPa\": 0.338, \"damage_period\": 7.535e-18, \"damage_total\": 1.2049e-17,"
    " \"remaining_life_years\": 1000, \"remaining_life_capped\": true},"
    "{\"name\": \"rebar-mid\", \"curve\": \"EN1992-1-1:6.3N:straight-bent-bars\", \"curve_source\":"
    " \"EN 1992-1-1:2004, Table 6.3N, row 1\", \"equivalent_range_MPa\": 0.5378, \"damage_period\": 0.0021,"
    " \"damage_total\": 0.25, \"remaining_life_years\": 47.3, \"remaining_life_capped\": false}]}";

/* The fatigue table and placeholders: every detail with its curve, source, damage and
 * life (capped: "> 1000"), the governing detail's path and the basis as notes; without
 * details one line, the placeholders "—" and the figure not available. */
static void test_fatigue_table(void) {
  const char *tmpl = "heading 1 Fatigue\n"
                     "text Damage {fatigue_level}: {fatigue_governing} D {fatigue_damage_total} so far, "
                     "{fatigue_damage_period} in the period, {fatigue_equivalent_range_MPa:2} MPa, "
                     "life {fatigue_life} years ({fatigue_basis}).\n"
                     "text if=fatigue_governing Governed by {fatigue_governing}.\n"
                     "table fatigue\n"
                     "figure fatigue\n";
  char vars[2048];
  snprintf(vars, sizeof vars, "{%s}", fatigue_json);
  char *s = laid_out_text(tmpl, vars);
  if (!s) {
    printf("pdftotext missing: the fatigue table's text not checked\n");
    return;
  }
  CHECK_CONTAINS(s,
                 "Damage negligible: tendon-mid D 1.2 × 10⁻¹⁷ so far, 7.5 × 10⁻¹⁸ in the period, 0.34 MPa");
  CHECK_CONTAINS(s, "life > 1000"); /* (pdftotext prints the no-break space as a space) */
  CHECK_CONTAINS(s, "years (the period's counted passages");
  CHECK_CONTAINS(s, "Detail S-N curve (source)");
  CHECK_CONTAINS(s, "Remaining");
  CHECK_CONTAINS(s, "tendon-mid\ngoverning\nEN1992-1-1:6.4N:curved-steel-");
  CHECK_CONTAINS(s, "0.338 7.5 × 10⁻¹⁸ 1.2 × 10⁻¹⁷ > 1000");
  CHECK_CONTAINS(s, "EN 1992-1-1:2004, Table 6.4N, row 2c");
  CHECK_CONTAINS(s, "rebar-mid EN1992-1-1:6.3N:straight-bent-bars");
  CHECK_CONTAINS(s, "0.538 0.0021 0.25 47");
  CHECK_CONTAINS(s, "Stress of the governing detail: plane sections: S16, S17");
  CHECK_CONTAINS(s, "Damage rate: the period's counted passages as all of its traffic (30 days)");
  CHECK_CONTAINS(s, "Figure not available for this period: fatigue");
  CHECK_CONTAINS(s, "Governed by tendon-mid.");
  g_free(s);
  /* no details: one line, the placeholders unknown */
  s = laid_out_text(tmpl, "{\"fatigue\": {\"governing\": null, \"details\": []}}");
  CHECK(s != NULL);
  CHECK_CONTAINS(s, "No fatigue details configured.");
  CHECK_CONTAINS(s, "Damage —: — D — so far");
  CHECK(s && strstr(s, "S-N curve") == NULL && strstr(s, "Governed by") == NULL); /* text if= left out */
  g_free(s);
  /* an assessment stored before issue 20 has no fatigue block */
  s = laid_out_text(tmpl, "{\"f1_hz\": 8.1}");
  CHECK(s != NULL);
  CHECK_CONTAINS(s, "No fatigue details configured.");
  g_free(s);
}

/* A loads block (issue 21): two types, a vehicle limit of 60 t that one vehicle is
 * over, no axle limit, a heavy bogie and an imbalanced axle of a separated bogie. */
static const char *loads_json =
    "\"loads\": {\"passages\": 12, \"weighed\": 11, \"trusted\": 10, \"trusted_u_pct\": 1.0,"
    " \"heavy_bogie_pct\": 7.0, \"imbalance_pct\": 15.0, \"axle_limit_kN\": null, \"vehicle_limit_t\": 60.0,"
    " \"types\": [{\"train\": \"CRH2\", \"passages\": 8, \"weighed\": 7, \"trusted\": 6, \"mean_mass_t\": "
    "402.25,"
    " \"sd_mass_t\": 8.5, \"min_mass_t\": 390.0, \"max_mass_t\": 415.5, \"histogram\": [3, 4]},"
    " {\"train\": \"unknown\", \"passages\": 4, \"weighed\": 4, \"trusted\": 4, \"mean_mass_t\": 1210.0,"
    " \"sd_mass_t\": null, \"min_mass_t\": 1210.0, \"max_mass_t\": 1210.0, \"histogram\": [0, 4]}],"
    " \"vehicles_weighed\": 88, \"axles_weighed\": 352, \"vehicles_over_limit\": 1, \"axles_over_limit\": 0,"
    " \"heaviest_vehicles\": [{\"passage\": \"P-0007\", \"train\": \"CRH2\", \"vehicle\": 3, \"mass_t\": "
    "61.234,"
    " \"mass_u_t\": 0.385, \"over_limit\": true}, {\"passage\": \"P-0002\", \"train\": \"CRH2\", "
    "\"vehicle\": 6,"
    " \"mass_t\": 59.5, \"mass_u_t\": 0.4, \"over_limit\": false}],"
    " \"heaviest_axles\": [{\"passage\": \"P-0007\", \"train\": \"CRH2\", \"axle\": 11, \"vehicle\": 3,"
    " \"load_kN\": 152.25, \"load_u_kN\": 1.75, \"over_limit\": false}],"
    " \"heavy_bogies\": {\"count\": 1, \"passages\": 1, \"flags\": [{\"passage\": \"P-0007\", \"vehicle\": 3,"
    " \"bogie\": 2, \"excess_pct\": 9.4}]},"
    " \"imbalance\": {\"observable\": true, \"count\": 1, \"axles\": [{\"passage\": \"P-0009\", \"vehicle\": "
    "1,"
    " \"bogie\": 1, \"axle\": 2, \"excess_pct\": 21.2}]}}";

/* The loads table and placeholders: the types, the heaviest vehicles (the one over the
 * limit marked) and axles (no limit: "—"), the counts, flags and imbalance as notes;
 * nothing weighed: one line, the weighed-only text left out; every bogie joined: "not
 * observable". */
static void test_loads_table(void) {
  const char *tmpl =
      "heading 1 Loads\n"
      "text if=loads_types {loads.weighed} of {loads.passages} weighed: {loads_types}; "
      "heaviest {loads_heaviest_vehicle_t:1} t, {loads_heaviest_axle_kN:1} kN. Within: "
      "{loads_imbalance}.\n"
      "text if=loads.vehicle_limit_t Over {loads.vehicle_limit_t} t: {loads.vehicles_over_limit}.\n"
      "text if=loads.axle_limit_kN Over {loads.axle_limit_kN} kN: {loads.axles_over_limit}.\n"
      "table loads\n"
      "figure loads\n";
  char vars[4096];
  snprintf(vars, sizeof vars, "{%s}", loads_json);
  char *s = laid_out_text(tmpl, vars);
  if (!s) {
    printf("pdftotext missing: the loads table's text not checked\n");
    return;
  }
  CHECK_CONTAINS(s, "11 of 12 weighed: CRH2 402.2 t (7), unknown 1210.0 t (4); heaviest 61.2 t, 152.2 kN.");
  CHECK_CONTAINS(s, "P-0009 (vehicle 1, bogie 1, axle 2) +21 %.");
  CHECK_CONTAINS(s, "Over 60 t: 1.");
  CHECK(strstr(s, "kN: ") == NULL); /* no axle limit: its sentence left out */
  CHECK_CONTAINS(s, "CRH2 8 7 (6) 402.2 ± 8.5 390.0 … 415.5");
  CHECK_CONTAINS(s, "unknown 4 4 (4) 1210.0 1210.0 … 1210.0");
  CHECK_CONTAINS(s, "The heaviest vehicles");
  CHECK_CONTAINS(s, "CRH2 P-0007 3 61.23 ± 0.39 over");
  CHECK_CONTAINS(s, "CRH2 P-0002 6 59.50 ± 0.40\n");
  CHECK_CONTAINS(s, "CRH2 P-0007 3 11 152.2 ± 1.8 —");
  CHECK_CONTAINS(s, "Vehicles over the limit: 1 / 88 (> 60 t)");
  CHECK_CONTAINS(s, "Axles over the limit: no limit configured");
  CHECK_CONTAINS(s, "Heavy bogies: 1 (> 7 %): P-0007 (vehicle 3, bogie 2) +9 %");
  CHECK_CONTAINS(s, "Imbalance within a bogie: 1: P-0009 (vehicle 1, bogie 1, axle 2) +21 %");
  CHECK_CONTAINS(s, "Figure not available for this period: loads");
  g_free(s);
  /* every bogie joined: not observable, said so */
  char *j = g_strdup(vars);
  char *o = strstr(j, "\"observable\": true");
  memcpy(o, "\"observable\":false", strlen("\"observable\":false"));
  s = laid_out_text(tmpl, j);
  CHECK(s != NULL);
  CHECK_CONTAINS(s, "observable: the data separated no bogie's axles.");
  CHECK_CONTAINS(s, "Imbalance within a bogie: not observable: the data separated no bogie's axles");
  g_free(s);
  g_free(j);
  /* nothing weighed, and an assessment stored before issue 21 (no loads block) */
  static const char *const none[] = {"{\"loads\": {\"passages\": 3, \"weighed\": 0}}", "{\"f1_hz\": 8.1}"};
  for (int i = 0; i < 2; i++) {
    s = laid_out_text(tmpl, none[i]);
    CHECK(s != NULL);
    CHECK_CONTAINS(s, "No passage of the period was weighed.");
    CHECK(s && strstr(s, "weighed:") == NULL && strstr(s, "Over ") == NULL);
    g_free(s);
  }
}

/* Figure 11 from an assessment with one detail: both panels (the damage of two stored
 * periods), the S-N curve and the spectrum on log axes; SW_EDATA without details. */
static void test_fig_fatigue(void) {
  sw_span_assessment_t *a = calloc(1, sizeof *a);
  if (!a) abort();
  sw_fatigue_assessment_t *fa = &a->fatigue;
  sw_fatigue_detail_result_t *r = &fa->detail[0];
  snprintf(r->name, sizeof r->name, "tendon-mid");
  snprintf(r->curve, sizeof r->curve, "EN1992-1-1:6.4N:curved-steel-ducts");
  r->sn = (sw_cfg_sn_curve_t){.N_ref = 1e6,
                              .delta_sigma_ref_MPa = 120,
                              .m1 = 5,
                              .N_knee = 1e6,
                              .m2 = 9,
                              .gamma_M = 1.15,
                              .gamma_F = 1};
  r->equivalent_range_MPa = 0.34;
  for (int k = 0; k < 30; k++)
    sw_fatigue_counts_add_cycle(&r->histogram, 0.25 + 0.06 * k, 300.0 / (1 + k));
  const char *per[2] = {"2026-09", "2026-11"};
  char j0[1024], j1[1024];
  snprintf(j0, sizeof j0,
           "{\"schema\": 5, \"span\": 2, \"fatigue\": {\"governing\": \"tendon-mid\", \"details\":"
           " [{\"name\": \"tendon-mid\", \"damage_total\": 4.5e-18}]}}");
  snprintf(j1, sizeof j1, "{\"schema\": 5, \"span\": 2, %s}", fatigue_json);
  const char *txt[2] = {j0, j1};
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_chart_t *ch = NULL;
  CHECK(sw_fig_fatigue(&ctx, NULL, a, per, txt, 2, "fatigue", &ch) == SW_EDATA); /* no details */
  CHECK(ch == NULL);
  CHECK_CONTAINS(ctx.msg, "no fatigue details");
  fa->n = 1;
  fa->governing = 0;
  sw_ctx_init(&ctx);
  CHECK(sw_fig_fatigue(&ctx, NULL, a, per, txt, 2, "fatigue", &ch) == SW_OK);
  if (ctx.status) fprintf(stderr, "%s\n", ctx.msg);
  if (ch) {
    CHECK(sw_chart_panels(ch) == 2);
    cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 800, 600);
    cairo_t *cr = cairo_create(sf);
    CHECK(sw_chart_draw(&ctx, ch, cr, 0, 0, 800, 600) == SW_OK);
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
    double lo, hi;
    sw_axes_limits_get(sw_chart_axes(ch, 0), SW_AXIS_X, &lo, &hi);
    CHECK(lo <= 10 && hi >= 1e10); /* the spectrum's 10 largest cycles to the curve's end */
    sw_axes_limits_get(sw_chart_axes(ch, 0), SW_AXIS_Y, &lo, &hi);
    CHECK(lo <= 0.25 && hi >= 200); /* the spectrum and the curve at 10^4 cycles */
    sw_axes_limits_get(sw_chart_axes(ch, 1), SW_AXIS_Y, &lo, &hi);
    CHECK(lo <= 4.5e-18 && hi >= 0.25); /* both details' damage */
    sw_chart_destroy(ch);
  }
  free(a);
}

/* A good template parsed into its items; joined lines. */
static void test_good(void) {
  sw_ctx_t ctx;
  sw_template_t *t = NULL;

  /* ---- a good template ---- */
  CHECK(parse(&ctx, good, &t) == SW_OK);
  if (t) {
    CHECK(t->n_items == 9);
    CHECK(t->item[0].op == SW_TEMPLATE_HEADING && t->item[0].level == 1 && t->item[0].line == 7);
    CHECK_STR(t->item[0].text, "Span {span}");
    CHECK(t->item[1].op == SW_TEMPLATE_CONDITION);
    /* a continued line keeps the number of its first line */
    CHECK(t->item[2].op == SW_TEMPLATE_TEXT && t->item[2].line == 9);
    CHECK_STR(t->item[2].text, "f1 = <b>{f1_hz:2} Hz</b>, d = {d_max_mm} mm");
    CHECK(t->item[3].op == SW_TEMPLATE_TABLE);
    CHECK_STR(t->item[3].name, "code_checks");
    CHECK(t->item[4].op == SW_TEMPLATE_FIGURE);
    CHECK_STR(t->item[4].name, "degradation");
    CHECK_ABS(t->item[4].height, 0.3, 0);
    CHECK_STR(t->item[4].text, "The map.");
    CHECK(t->item[5].op == SW_TEMPLATE_FIGURE && t->item[5].text == NULL);
    CHECK_ABS(t->item[5].height, 0.4, 0); /* the default */
    CHECK(t->item[6].op == SW_TEMPLATE_PAGEBREAK);
    CHECK(t->item[7].op == SW_TEMPLATE_SPACE);
    CHECK_ABS(t->item[7].height, 12, 0);
    CHECK_STR(t->label[SW_LABEL_alert], "ALARM");
    CHECK_STR(t->label[SW_LABEL_good], "good"); /* the default */
    CHECK_STR(t->meta[SW_TEMPLATE_META_TITLE], "Report {bridge} span {span}");

    /* ---- placeholders from an assessment ---- */
    json_error_t je;
    json_t *v = json_loads(
        "{\"span\": 2, \"bridge\": \"yang-zhuang\", \"f1_hz\": 8.13421, \"d_max_mm\": 0.36249,"
        " \"f1_z\": -5.04, \"f1_significant\": true, \"baseline\": null, \"f1_change_pct\": -0.0001,"
        " \"condition_reasons\": \"a < b & c\","
        " \"model_update\": {\"stiffness_factor\": 1.0412}, \"page\": 3, \"pages\": 7}",
        0, &je);
    CHECK(v != NULL);
    char *s =
        sw_template_expand(&ctx, t, "{bridge} span {span}: f1 {f1_hz:2} Hz, d {d_max_mm} mm", 1, v, false);
    CHECK_STR(s, "yang-zhuang span 2: f1 8.13 Hz, d 0.3625 mm");
    free(s);
    s = sw_template_expand(&ctx, t,
                           "{f1_z:1} {f1_significant} {baseline} {located} {model_update.stiffness_factor:3}",
                           1, v, false);
    CHECK_STR(s, "-5.0 yes — — 1.041");
    free(s);
    s = sw_template_expand(&ctx, t, "{f1_change_pct:2} {span:1} {{x}}", 1, v, false);
    CHECK_STR(s, "0.00 2.0 {x}"); /* no "-0.00" */
    free(s);
    /* values are escaped for markup, not the template's own markup */
    s = sw_template_expand(&ctx, t, "<b>{condition_reasons}</b>", 1, v, true);
    CHECK_STR(s, "<b>a &lt; b &amp; c</b>");
    free(s);
    s = sw_template_expand(&ctx, t, "{page}/{pages}", 1, v, false);
    CHECK_STR(s, "3/7");
    free(s);

    /* ---- the layout of this template (no figures: their notes) ---- */
    char dir[] = "/tmp/sw-test-template-XXXXXX";
    CHECK(mkdtemp(dir) != NULL);
    char pdf[256], png[256];
    snprintf(pdf, sizeof pdf, "%s/report.pdf", dir);
    json_object_set_new(v, "condition", json_string("alert"));
    json_object_set_new(
        v, "code_checks",
        json_loads("[{\"code\":\"EN\",\"name\":\"f1\",\"quantity\":\"frequency\",\"limit\":3.1,"
                   "\"value\":8.1,\"margin\":1.6,\"evaluated\":true,\"pass\":true}]",
                   0, &je));
    sw_report_layout_opts_t lo = {.pdf_path = pdf, .png_dir = dir, .png_dpi = 40};
    size_t pages = 0;
    sw_ctx_init(&ctx);
    CHECK(sw_report_layout(&ctx, t, v, NULL, 0, &lo, &pages) == SW_OK);
    CHECK(pages == 2);
    struct stat sb;
    CHECK(stat(pdf, &sb) == 0 && sb.st_size > 1000);
    for (size_t i = 1; i <= 2; i++) {
      snprintf(png, sizeof png, "%s/page-%zu.png", dir, i);
      CHECK(stat(png, &sb) == 0 && sb.st_size > 100);
      remove(png);
    }
    snprintf(png, sizeof png, "%s/page-3.png", dir);
    CHECK(stat(png, &sb) != 0);
    remove(pdf);
    /* a bad resolution */
    lo.png_dpi = 5;
    CHECK(sw_report_layout(&ctx, t, v, NULL, 0, &lo, &pages) == SW_EUSAGE);
    rmdir(dir);
    json_decref(v);
  }
  sw_template_destroy(t);
  sw_template_destroy(NULL);

  /* "word\\" joins without a space (Chinese), " \\" with one; not laid out here: cairo 1.16
   * leaks in finishing a PDF with a CJK font subset, and LSan would report it */
  CHECK(parse(&ctx, "text 中文\\\n   继续 \\\n  next\n", &t) == SW_OK);
  if (t) CHECK_STR(t->item[0].text, "中文继续 next");
  sw_template_destroy(t);
}

/* Every error names file:line and the offending word. */
static void test_errors(void) {
  sw_ctx_t ctx;
  sw_template_t *t = NULL;

  /* ---- every error names file:line and the offending word ---- */
  bad("text ok\nparagraph hello\n", "t.tmpl:2:", "unknown directive 'paragraph'");
  /* header and footer are markup too, each side of " | " on its own (the layout sets
   * them apart); found by tests/fuzz/fuzz_template */
  bad("text x\nheader a & b\n", "t.tmpl:2:", "bad markup");
  bad("footer <b>{bridge} | {page}</b>\ntext x\n", "t.tmpl:1:", "bad markup");
  CHECK(parse(&ctx, "header <b>{bridge}</b> | <i>{page}</i> of {pages}\ntext x\n", &t) == SW_OK);
  sw_template_destroy(t);
  bad("\n\ntext f1 is {f1_hzz}\n", "t.tmpl:3:", "unknown placeholder {f1_hzz}");
  bad("text {page}\n", "t.tmpl:1:", "{page}");
  bad("heading 1 x {span\n", "t.tmpl:1:", "not closed");
  bad("text a } b\n", "t.tmpl:1:", "'}'");
  bad("text {f1_hz:x}\n", "t.tmpl:1:", "{f1_hz:x}");
  bad("text x\nfigure girders\n", "t.tmpl:2:", "unknown figure 'girders'");
  bad("figure trends height=2\n", "t.tmpl:1:", "height=2");
  bad("table damage\n", "t.tmpl:1:", "unknown table 'damage'");
  bad("table\n", "t.tmpl:1:", "table");
  bad("heading 4 x\n", "t.tmpl:1:", "LEVEL 1, 2 or 3");
  bad("heading 1\n", "t.tmpl:1:", "no text");
  bad("label colour red\n", "t.tmpl:1:", "unknown label 'colour'");
  bad("meta date today\n", "t.tmpl:1:", "meta 'date'");
  bad("text <b>open\n", "t.tmpl:1:", "bad markup");
  bad("space -3\n", "t.tmpl:1:", "space '-3'");
  bad("condition now\n", "t.tmpl:1:", "condition takes nothing");
  bad("header {nope}\n", "t.tmpl:1:", "unknown placeholder {nope}");
  bad("# only comments\n\n", "t.tmpl", "lays out nothing");
  bad("text \xff\n", "t.tmpl", "not UTF-8");
}

/* A file that is not there; the built-in templates. */
/* The labels a template leaves to the catalogue are translated, its own stay (issue 23):
 * the zh_CN catalogue of the build tree, beside the program (SW_BIN). */
static void test_translate(void) {
  const char *bin = getenv("SW_BIN");
  if (!bin) return;
  char dir[4096];
  snprintf(dir, sizeof dir, "%s", bin);
  char *slash = strrchr(dir, '/');
  if (!slash) return;
  snprintf(slash, sizeof dir - (size_t)(slash - dir), "/locale");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_tr_t *tr = NULL;
  CHECK(sw_tr_open(&ctx, dir, "zh-CN", &tr) == SW_OK && tr);
  CHECK_STR(sw_tr(tr, "Condition"), "状态");
  CHECK_STR(sw_tr(tr, "a message no catalogue has"), "a message no catalogue has");
  CHECK_STR(sw_trn(tr, "degradation located at %zu sensor, degree not calibrated",
                   "degradation located at %zu sensors, degree not calibrated", 3),
            "%zu 个测点处识别到损伤，损伤程度未标定");
  CHECK_STR(sw_trc(tr, "figure", "girder"), "三维梁体");
  CHECK_STR(sw_trn(NULL, "one", "many", 1), "one");
  CHECK_STR(sw_trn(NULL, "one", "many", 2), "many");
  const char *text = "label good fine\nheading 1 Span\n";
  sw_template_t *t = NULL;
  CHECK(sw_template_parse(&ctx, text, strlen(text), "t.tmpl", &t) == SW_OK);
  CHECK(t && sw_template_translate(&ctx, t, tr) == SW_OK);
  if (t) {
    CHECK_STR(t->label[SW_LABEL_good], "fine");  /* the template's own wins */
    CHECK_STR(t->label[SW_LABEL_alert], "警报"); /* the catalogue's */
    CHECK_STR(t->label[SW_LABEL_cc_code], "规范");
  }
  sw_template_destroy(t);
  /* a template given with --template keeps its text; the built-in English one for a
   * language without its own (text_from_catalogue, as sw_template_builtin sets it)
   * takes its headings, paragraphs, captions, header and title from the catalogue */
  text = "heading 2 Dynamic characteristics\n";
  t = NULL;
  CHECK(sw_template_parse(&ctx, text, strlen(text), "own.tmpl", &t) == SW_OK && t);
  CHECK(t && !t->text_from_catalogue && sw_template_translate(&ctx, t, tr) == SW_OK);
  if (t) CHECK_STR(t->item[0].text, "Dynamic characteristics");
  sw_template_destroy(t);
  t = NULL;
  CHECK(sw_template_builtin(&ctx, "en", &t) == SW_OK && t && !t->text_from_catalogue);
  if (t) {
    t->text_from_catalogue = true;
    CHECK(sw_template_translate(&ctx, t, tr) == SW_OK);
    size_t dyn = 0, english = 0;
    for (size_t j = 0; j < t->n_items; j++) {
      const sw_template_item_t *it = &t->item[j];
      if (it->op == SW_TEMPLATE_HEADING) dyn += strcmp(it->text, "动力特性") == 0;
      if (it->op == SW_TEMPLATE_HEADING) english += strcmp(it->text, "Dynamic characteristics") == 0;
    }
    CHECK(dyn == 1 && english == 0);
    CHECK_STR(t->header, "状态评估报告 · {bridge} · 第 {span} 跨 | 监测期 {period}");
    CHECK_STR(t->meta[SW_TEMPLATE_META_TITLE], "{bridge} 第 {span} 跨 {period} 状态评估报告");
  }
  sw_template_destroy(t);
  sw_tr_close(tr);
  tr = NULL;
  /* a catalogue whose translation of a line has an unknown placeholder: refused at
   * the line, naming the catalogue (msgfmt makes it in a scratch folder) */
  char tmp[] = "/tmp/sw-test-template-XXXXXX";
  if (mkdtemp(tmp)) {
    char po[4200], cmd[8192];
    snprintf(po, sizeof po, "%s/xq.po", tmp);
    FILE *f = fopen(po, "w");
    CHECK(f != NULL);
    if (f) {
      fputs("msgid \"\"\nmsgstr \"Content-Type: text/plain; charset=UTF-8\\n\"\n\n"
            "msgid \"Dynamic characteristics\"\nmsgstr \"{nope} x\"\n",
            f);
      fclose(f);
    }
    snprintf(cmd, sizeof cmd, "mkdir -p %s/xq/LC_MESSAGES && msgfmt -o %s/xq/LC_MESSAGES/strainwatch.mo %s",
             tmp, tmp, po);
    CHECK(system(cmd) == 0);
    CHECK(sw_tr_open(&ctx, tmp, "xq", &tr) == SW_OK && tr);
    t = NULL;
    CHECK(sw_template_builtin(&ctx, "xq", &t) == SW_OK && t && t->text_from_catalogue);
    CHECK(t && sw_template_translate(&ctx, t, tr) == SW_ECONFIG);
    CHECK(strstr(ctx.msg, "the xq catalogue's translation: templates/default-en.tmpl:") &&
          strstr(ctx.msg, "unknown placeholder {nope}"));
    if (!strstr(ctx.msg, "unknown placeholder {nope}")) fprintf(stderr, "  %s\n", ctx.msg);
    sw_template_destroy(t);
    sw_tr_close(tr);
    tr = NULL;
    snprintf(cmd, sizeof cmd, "rm -rf %s", tmp);
    CHECK(system(cmd) == 0);
  }
  /* a language with no catalogue: SW_EUSAGE naming it; en needs none */
  CHECK(sw_tr_open(&ctx, dir, "tlh", &tr) == SW_EUSAGE && !tr && strstr(ctx.msg, "--lang tlh"));
  CHECK(sw_tr_open(&ctx, dir, "en", &tr) == SW_OK && !tr);
  CHECK(sw_tr_open(&ctx, dir, "../x", &tr) == SW_EUSAGE);
}

static void test_builtin(void) {
  sw_ctx_t ctx;
  sw_template_t *t = NULL;

  /* ---- a file that is not there; the built-in templates ---- */
  sw_ctx_init(&ctx);
  CHECK(sw_template_load(&ctx, "/nonexistent/x.tmpl", &t) == SW_ENOINPUT);
  CHECK(t == NULL);
  const char *langs[] = {"en", "zh-CN"};
  for (size_t i = 0; i < 2; i++) {
    sw_ctx_init(&ctx);
    CHECK(sw_template_builtin(&ctx, langs[i], &t) == SW_OK);
    if (!t) {
      fprintf(stderr, "%s\n", ctx.msg);
      continue;
    }
    CHECK(t->n_items > 10);
    size_t figs = 0, temp_fig = 0, temp_table = 0, fat_fig = 0, fat_table = 0, load_fig = 0, load_table = 0,
           il_fig = 0, hl_fig = 0, hl_table = 0;
    for (size_t j = 0; j < t->n_items; j++) {
      hl_fig += t->item[j].op == SW_TEMPLATE_FIGURE && strcmp(t->item[j].name, "health") == 0;
      hl_table += t->item[j].op == SW_TEMPLATE_TABLE && strcmp(t->item[j].name, "health") == 0;
      figs += t->item[j].op == SW_TEMPLATE_FIGURE;
      temp_fig += t->item[j].op == SW_TEMPLATE_FIGURE && strcmp(t->item[j].name, "temperature") == 0;
      temp_table += t->item[j].op == SW_TEMPLATE_TABLE && strcmp(t->item[j].name, "temperature") == 0;
      fat_fig += t->item[j].op == SW_TEMPLATE_FIGURE && strcmp(t->item[j].name, "fatigue") == 0;
      fat_table += t->item[j].op == SW_TEMPLATE_TABLE && strcmp(t->item[j].name, "fatigue") == 0;
      load_fig += t->item[j].op == SW_TEMPLATE_FIGURE && strcmp(t->item[j].name, "loads") == 0;
      load_table += t->item[j].op == SW_TEMPLATE_TABLE && strcmp(t->item[j].name, "loads") == 0;
      il_fig += t->item[j].op == SW_TEMPLATE_FIGURE && strcmp(t->item[j].name, "influence-lines") == 0;
    }
    CHECK(figs == 14);
    /* and the gauges' health, figure and table (issue 24) */
    CHECK(hl_fig == 1 && hl_table == 1);
    /* and the weighing's influence lines (issue 21) */
    CHECK(il_fig == 1);
    /* both place the fatigue figure and table (issue 20) */
    CHECK(fat_fig == 1 && fat_table == 1);
    /* and the loads figure and table (issue 21) */
    CHECK(load_fig == 1 && load_table == 1);
    /* both place f1 against temperature and the temperature table (issue 17) */
    CHECK(temp_fig == 1 && temp_table == 1);
    /* the Chinese template words the temperature table itself */
    if (i == 1)
      for (int l = SW_LABEL_tp_item; l <= SW_LABEL_ld_none; l++) {
        CHECK(g_utf8_validate(t->label[l], -1, NULL) && strstr(t->label[l], "Temperature") == NULL &&
              strstr(t->label[l], "temperature") == NULL && strstr(t->label[l], "Period") == NULL &&
              strstr(t->label[l], "Baseline") == NULL);
        bool cjk = false;
        for (const char *c = t->label[l]; *c; c = g_utf8_next_char(c))
          cjk = cjk || (g_utf8_get_char(c) >= 0x4E00 && g_utf8_get_char(c) <= 0x9FFF);
        CHECK(cjk);
        if (!cjk) fprintf(stderr, "  zh-CN label %d is not Chinese: %s\n", l, t->label[l]);
      }
    sw_template_destroy(t);
  }
  /* a language without a template of its own: the English one in that language (its
   * words from the catalogue, sw_template_translate) */
  CHECK(sw_template_builtin(&ctx, "fr", &t) == SW_OK);
  if (t) CHECK(strcmp(t->lang, "fr") == 0 && strcmp(t->label[SW_LABEL_condition], "Condition") == 0);
  sw_template_destroy(t);
  t = NULL;
  test_translate();
  CHECK(sw_template_figure_known("girder") && !sw_template_figure_known("girders"));
  CHECK(sw_template_figure_known("temperature"));
  bad("table temperatures\n", "t.tmpl:1:", "unknown table 'temperatures'");
  bad("text {temperature.period_c.mean}\n", "t.tmpl:1:", "unknown placeholder {temperature.period_c.mean}");
}

int main(void) {

  /* text if=KEY: a known key, and text after it */
  bad("text if=fatigue_lief Life {fatigue_life}.\n", "t.tmpl:1", "unknown placeholder fatigue_lief");
  bad("heading 1 A\ntext if=fatigue_life\n", "t.tmpl:2", "no text");

  test_good();
  test_errors();
  test_builtin();
  test_temperature_table();
  test_index_temperature();
  test_fig_temperature();
  test_fatigue_table();
  test_loads_table();
  test_fig_fatigue();
  return check_summary();
}
