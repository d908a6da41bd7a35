/* strainwatch report: the figures of a span's condition report built from the
 * program's own data — records and passage features, the span assessment, the
 * calibration, earlier assessments — on the plot and render modules; the report
 * templates (templates/README.md) and the paged PDF/PNG layout of a span's report. */
#ifndef SW_REPORT_H
#define SW_REPORT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include <jansson.h>

#include "sw_assess.h"
#include "sw_io.h"
#include "sw_model.h"
#include "sw_plot.h"
#include "sw_render.h"

/* 1) Strain time history of record r (features f, span sp) at sensor id: offset
 * removed (median of the record's first second), forced and free stages shaded, the
 * times the axles pass the sensor marked. SW_EDATA when the record has no such
 * channel. Caller destroys the chart. */
sw_status_t sw_fig_history(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_model_t *sp, const sw_record_t *r,
                           const sw_passage_features_t *f, const char *sensor, sw_chart_t **out);

/* 2) Amplitude spectrum (Hann window, FFTW) of the free vibration at the sensor —
 * free_skip_s after the last axle left, free_s long — with the identified f1 and the
 * half-power band f1 (1 ± ζ). */
sw_status_t sw_fig_spectrum(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_record_t *r,
                            const sw_passage_features_t *f, const sw_feature_options_t *o, const char *sensor,
                            sw_chart_t **out);

/* 3) Deflection along the span from the strain of passage f (paper Eqs. 8-9, NLopt
 * refined) at the reference position of its largest mid-span deflection; limit_m
 * (NAN: none) drawn with its label. */
sw_status_t sw_fig_deflection(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_model_t *sp,
                              const sw_passage_features_t *f, double limit_m, const char *limit_label,
                              sw_chart_t **out);

/* 4) Median peak strain per sensor of the baseline and of the period. */
sw_status_t sw_fig_envelope(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_model_t *sp,
                            const sw_passage_features_t *const *base, size_t nb,
                            const sw_passage_features_t *const *cur, size_t nc, const char *base_label,
                            const char *cur_label, sw_chart_t **out);

/* 5) Degradation map: the z-score of every sensor's change, the threshold, the
 * flagged sensors with α ± its interval. */
sw_status_t sw_fig_degradation(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_model_t *sp,
                               const sw_span_assessment_t *a, double threshold, sw_chart_t **out);

/* 6) Strain mode shapes (median mode amplitude per sensor, normalised at the β
 * reference) of the baseline and the period, with β at the flagged sensors. */
sw_status_t sw_fig_modes(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_model_t *sp,
                         const sw_span_assessment_t *a, const char *base_label, const char *cur_label,
                         sw_chart_t **out);

/* 7) The calibration curve β(α) of finding i's sensor with the estimate and its
 * interval (when α came from the strain change, the β(α) equivalent of the estimate
 * is shown). SW_EDATA without a curve for that sensor. */
sw_status_t sw_fig_calibration(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_calibration_t *cal,
                               const sw_span_assessment_t *a, size_t i, sw_chart_t **out);

/* 8) Trends over the span assessments of periods[i] (the span's assessment JSON of
 * each, oldest first): f1 — and beside it f1 at the reference temperature reference_c
 * (NAN: unknown) where the assessments have it —, d_max and α at every location
 * flagged in any of them, with the strictest normative code limits as lines. SW_EDATA
 * if a text is not an assessment. */
sw_status_t sw_fig_trends_tr(sw_ctx_t *ctx, const sw_tr_t *tr, const char *const *periods,
                             const char *const *span_json, size_t n, const char *title, double reference_c,
                             sw_chart_t **out);
/* The same in English (sw_fig_trends_tr with no catalogue). */
sw_status_t sw_fig_trends(sw_ctx_t *ctx, const char *const *periods, const char *const *span_json, size_t n,
                          const char *title, double reference_c, sw_chart_t **out);

/* 10) f1 against the girder's temperature (issue 17): the baseline's and the period's
 * passages with a temperature (their trusted free vibrations, every one with a
 * frequency when the assessment used the weak ones: a->freq.from_weak) and the
 * calibration's model of that f1 over the plotted temperatures with its ±2σ band,
 * the freezing knee and the reference temperature; the extrapolation noted. SW_EDATA
 * when the calibration has no temperature model or no passage of the period has a
 * temperature. */
sw_status_t sw_fig_temperature(sw_ctx_t *ctx, const sw_tr_t *tr, unsigned span,
                               const sw_span_calibration_t *cal, const sw_span_assessment_t *a,
                               const sw_passage_features_t *const *base, size_t nb,
                               const sw_passage_features_t *const *cur, size_t nc, const char *base_label,
                               const char *cur_label, sw_chart_t **out);

/* 11) Fatigue (issue 20): the S-N diagram of the span's governing detail in
 * assessment a — its design curve (sw_sn_range: the measured ranges it takes, partial
 * factors in) from 10^4 cycles to the cut-off with knee and cut-off marked, the
 * period's ranges as the cumulative exceedance spectrum, the equivalent range at
 * SW_FATIGUE_N_EQ — and, below, the cumulative damage of every detail over the span
 * assessments of periods[i] (span_json, oldest first). SW_EDATA when the span has no
 * fatigue details or an assessment text is not one. */
sw_status_t sw_fig_fatigue(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_assessment_t *a,
                           const char *const *periods, const char *const *span_json, size_t n,
                           const char *title, sw_chart_t **out);

/* 12) Loads (issue 21): the period's train-mass histogram per train type from
 * assessment a's load statistics (a->loads, filled by sw_pipeline_assess_span).
 * SW_EDATA when no passage of the period was weighed. */
sw_status_t sw_fig_loads(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_assessment_t *a, const char *title,
                         sw_chart_t **out);
/* Figure 14: the gauges' health (issue 24) from assessment a's a->health (filled by
 * sw_pipeline_assess_span): per gauge its usable share, noise over the baseline's, zero
 * level's walk apart from the others and sensitivity changes against the rules' limits.
 * SW_EDATA when the health was not assessed. */
sw_status_t sw_fig_health(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_assessment_t *a, const char *title,
                          sw_chart_t **out);
/* Figure 13: the calibration's influence lines of span sp (issue 21): the calibrated
 * and the updated model's lines of the sensor nearest mid-span, the one nearest a
 * quarter and the calibrated two of largest scale difference, and every sensor's scale
 * and choice. SW_EDATA when the calibration has no influence lines. */
sw_status_t sw_fig_infl(sw_ctx_t *ctx, const sw_tr_t *tr, const sw_span_model_t *sp,
                        const sw_span_calibration_t *cal, const char *title, sw_chart_t **out);

/* 9) The 3-D girder deformed under the identified train of passage f at the
 * reference position of its largest mid-span strain (static solution on the model),
 * coloured by bottom-fibre strain, the located degradation (a zone of zone_m at each
 * finding) outlined; drawn with renderer r focused on the span. */
sw_status_t sw_fig_render(sw_ctx_t *ctx, const sw_tr_t *tr, sw_renderer_t *r, const sw_bridge_model_t *model,
                          const sw_train_library_t *lib, const sw_span_model_t *sp,
                          const sw_passage_features_t *f, const sw_span_assessment_t *a, double zone_m,
                          const char *period);

/* ---- overviews: the latest condition of many spans ---- */

/* One row: a span's latest stored assessment (json NULL: none yet). */
typedef struct sw_index_row {
  char bridge[SW_ID_MAX];
  unsigned span;
  char period[16], baseline[SW_ID_MAX];
  char *json;
} sw_index_row_t;

typedef struct sw_index_rows {
  sw_index_row_t *row;
  size_t n, cap;
} sw_index_rows_t;

/* Appends the latest stored assessment of every span of bridge in archive a. */
sw_status_t sw_index_rows_add_archive(sw_ctx_t *ctx, sw_index_rows_t *rows, sw_archive_t *a,
                                      const char *bridge);
/* Appends a span that has no assessment yet. */
sw_status_t sw_index_rows_add_empty(sw_ctx_t *ctx, sw_index_rows_t *rows, const char *bridge, unsigned span);
/* Moves the rows of src to the end of dst (src is left empty). */
sw_status_t sw_index_rows_take(sw_ctx_t *ctx, sw_index_rows_t *dst, sw_index_rows_t *src);
void sw_index_rows_free(sw_index_rows_t *rows);

/* Writes an overview into dir: index.json and index.pdf, a row per span with period,
 * baseline, condition, f1, d_max, findings with α and the relative path of its
 * report. For one bridge (line NULL; dir is OUT/<bridge>/) or for a whole line (line
 * its name; dir is OUT/, rows of several bridges, a bridge column). generated is the
 * time printed. index.pdf in tr's language (NULL: English); index.json's keys and
 * enumerations English. Both written atomically; PDF dates from SOURCE_DATE_EPOCH. */
sw_status_t sw_report_index_write(sw_ctx_t *ctx, const sw_index_rows_t *rows, const char *line,
                                  const char *bridge, const char *dir, const char *generated,
                                  const sw_tr_t *tr);

/* The overview of bridge in dir (OUT/<bridge>/) from the latest stored assessment of
 * every span in archive a. */
sw_status_t sw_report_line_index(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, const char *dir,
                                 const char *generated, const sw_tr_t *tr);

/* The passage of a period whose d_max is the period's median (the representative
 * passage of the report's single-passage figures); NULL if none has one. */
const sw_passage_features_t *sw_report_median_passage(const sw_passage_features_t *const *p, size_t n);

/* ==================================================================== templates ==== */
/* A report template: a line-oriented layout description (format in templates/README.md),
 * parsed once, then laid out for each span. */

typedef enum sw_template_op {
  SW_TEMPLATE_HEADING,   /* level, text */
  SW_TEMPLATE_TEXT,      /* text: a wrapped paragraph (Pango markup); name: only when that key has a value */
  SW_TEMPLATE_CONDITION, /* the traffic light with the condition word and its reasons */
  SW_TEMPLATE_TABLE,     /* name: code_checks, findings, passages, temperature, fatigue or loads */
  SW_TEMPLATE_FIGURE,    /* name, height (fraction of the text height), text: caption */
  SW_TEMPLATE_LOGO,      /* name: PNG path (resolved against the template's folder), height in mm */
  SW_TEMPLATE_PAGEBREAK,
  SW_TEMPLATE_SPACE /* height in points */
} sw_template_op_t;

typedef struct sw_template_item {
  sw_template_op_t op;
  size_t line; /* of the directive in the template file */
  int level;   /* heading 1..3 */
  char *text;  /* heading, paragraph or caption (placeholders unexpanded); may be NULL */
  char *name;  /* table, figure or logo path */
  double height;
} sw_template_item_t;

/* Labels a template may set (`label NAME TEXT`): the fixed words of the layout. */
// clang-format off: one label a line (clang-format folds this X-macro list differently on every run)
#define SW_TEMPLATE_LABELS(X)                                                                                  \
  X(good, SW_N_("good"))                                                                                       \
  X(watch, SW_N_("watch"))                                                                                     \
  X(alert, SW_N_("alert"))                                                                                     \
  X(pass, SW_N_("pass"))                                                                                       \
  X(fail, SW_N_("fail"))                                                                                       \
  X(informative, SW_N_("informative"))                                                                         \
  X(not_evaluated, SW_N_("not evaluated"))                                                                     \
  X(yes, SW_N_("yes"))                                                                                         \
  X(no, SW_N_("no"))                                                                                           \
  X(figure_missing, SW_N_("Figure not available for this period: "))                                           \
  X(no_findings, SW_N_("No degradation located."))                                                             \
  X(not_located, SW_N_("Degradation was not located: too few passages matched the baseline."))                 \
  X(condition, SW_N_("Condition"))                                                                             \
  X(cc_code, SW_N_("Code"))                                                                                    \
  X(cc_check, SW_N_("Check"))                                                                                  \
  X(cc_quantity, SW_N_("Quantity"))                                                                            \
  X(frequency, SW_N_("frequency"))                                                                             \
  X(deflection, SW_N_("deflection"))                                                                           \
  X(cc_value, SW_N_("Value"))                                                                                  \
  X(cc_limit, SW_N_("Limit"))                                                                                  \
  X(cc_margin, SW_N_("Margin"))                                                                                \
  X(cc_result, SW_N_("Result"))                                                                                \
  X(fd_sensor, SW_N_("Sensor"))                                                                                \
  X(fd_x, SW_N_("x (m)"))                                                                                      \
  X(fd_delta, SW_N_("Δε (µε)"))                                                                                \
  X(fd_z, SW_N_("z"))                                                                                          \
  X(fd_beta, SW_N_("β (%)"))                                                                                   \
  X(fd_alpha, SW_N_("α ± interval (%)"))                                                                       \
  X(fd_basis, SW_N_("Basis"))                                                                                  \
  X(ps_item, SW_N_("Passages"))                                                                                \
  X(ps_count, SW_N_("Count"))                                                                                  \
  X(ps_total, SW_N_("in the period"))                                                                          \
  X(ps_used, SW_N_("used"))                                                                                    \
  X(ps_unmatched, SW_N_("unmatched to the baseline"))                                                          \
  X(ps_rejected, SW_N_("rejected"))                                                                            \
  X(ps_left_out, SW_N_("left out: train in no library, no baseline passage of its layout"))                    \
  X(tp_item, SW_N_("Temperature and f₁"))                                                                      \
  X(tp_period, SW_N_("Period"))                                                                                \
  X(tp_baseline, SW_N_("Baseline"))                                                                            \
  X(tp_range, SW_N_("Girder temperature, min … max (°C)"))                                                     \
  X(tp_median, SW_N_("Girder temperature, median (°C)"))                                                       \
  X(tp_reference, SW_N_("Reference temperature (°C)"))                                                         \
  X(tp_f1, SW_N_("f₁ as measured, median (Hz)"))                                                               \
  X(tp_f1_reference, SW_N_("f₁ at the reference temperature, median (Hz)"))                                    \
  X(tp_change, SW_N_("Change of f₁ as measured (%), z"))                                                       \
  X(tp_change_reference, SW_N_("Change of f₁ at the reference temperature (%), z"))                            \
  X(tp_extrapolated, SW_N_("Temperature extrapolated"))                                                        \
  X(tp_extrapolated_note,                                                                                      \
    SW_N_("Temperature extrapolated: the period lies beyond the baseline's temperatures; the correction "      \
          "there is "                                                                                          \
          "the configured one, and half of it is added to the uncertainty of the change."))                    \
  X(tp_not_normalised, SW_N_("f₁ is compared as measured: the calibration has no temperature model, or the " \
                             "period's passages have no girder temperature."))                                 \
  X(ft_detail, SW_N_("Detail"))                                                                                \
  X(ft_curve, SW_N_("S-N curve (source)"))                                                                     \
  X(ft_equivalent, SW_N_("Δσ at 2·10⁶ (MPa)"))                                                                 \
  X(ft_damage_period, SW_N_("D in the period"))                                                                \
  X(ft_damage_total, SW_N_("D so far"))                                                                        \
  X(ft_life, SW_N_("Remaining life (years)"))                                                                  \
  X(ft_governing, SW_N_("governing"))                                                                          \
  X(ft_path, SW_N_("Stress of the governing detail"))                                                          \
  X(ft_basis, SW_N_("Damage rate"))                                                                            \
  X(ft_none, SW_N_("No fatigue details configured."))                                                          \
  X(ft_negligible, SW_N_("negligible"))                                                                        \
  X(ft_accumulating, SW_N_("accumulating within the configured limits"))                                       \
  X(ft_watch, SW_N_("to be watched: a configured limit is reached"))                                           \
  X(ld_train, SW_N_("Train"))                                                                                  \
  X(ld_passages, SW_N_("Passages"))                                                                            \
  X(ld_weighed, SW_N_("Weighed (trusted)"))                                                                    \
  X(ld_mean, SW_N_("Mass, mean ± sd (t)"))                                                                     \
  X(ld_range, SW_N_("Min … max (t)"))                                                                          \
  X(ld_heaviest_vehicles, SW_N_("The heaviest vehicles"))                                                      \
  X(ld_heaviest_axles, SW_N_("The heaviest axles"))                                                            \
  X(ld_passage, SW_N_("Passage"))                                                                              \
  X(ld_vehicle, SW_N_("Vehicle"))                                                                              \
  X(ld_axle, SW_N_("Axle"))                                                                                    \
  X(ld_mass, SW_N_("Mass ± u (t)"))                                                                            \
  X(ld_load, SW_N_("Load ± u (kN)"))                                                                           \
  X(ld_over, SW_N_("Over the limit"))                                                                          \
  X(ld_over_mark, SW_N_("over"))                                                                               \
  X(ld_vehicles_over, SW_N_("Vehicles over the limit"))                                                        \
  X(ld_axles_over, SW_N_("Axles over the limit"))                                                              \
  X(ld_no_limit, SW_N_("no limit configured"))                                                                 \
  X(ld_heavy_bogies, SW_N_("Heavy bogies"))                                                                    \
  X(ld_at_vehicle, SW_N_("vehicle"))                                                                           \
  X(ld_at_bogie, SW_N_("bogie"))                                                                               \
  X(ld_at_axle, SW_N_("axle"))                                                                                 \
  X(ld_none_flagged, SW_N_("none"))                                                                            \
  X(ld_imbalance, SW_N_("Imbalance within a bogie"))                                                           \
  X(ld_not_observable, SW_N_("not observable: the data separated no bogie's axles"))                           \
  X(ld_no_imbalance, SW_N_("no axle over the level of its bogie's others"))                                    \
  X(ld_none, SW_N_("No passage of the period was weighed."))                                                   \
  X(hl_gauge, SW_N_("Gauge"))                                                                                  \
  X(hl_usable, SW_N_("Usable (%)"))                                                                            \
  X(hl_unusable, SW_N_("Unusable: why"))                                                                       \
  X(hl_offset, SW_N_("Zero (µε)"))                                                                             \
  X(hl_drift, SW_N_("Zero walk (µε/month)"))                                                                   \
  X(hl_noise, SW_N_("Noise (µε), × baseline"))                                                                 \
  X(hl_sens_model, SW_N_("Δ sens. model (%)"))                                                                 \
  X(hl_sens_neighbours, SW_N_("Δ sens. neighbours (%)"))                                                       \
  X(hl_attention, SW_N_("Attention"))                                                                          \
  X(hl_attention_mark, SW_N_("check"))                                                                         \
  X(hl_none_needed, SW_N_("none"))                                                                             \
  X(hl_reasons, SW_N_("Why"))                                                                                  \
  X(hl_not_assessed, SW_N_("The gauges' health is not in this assessment (stored before it was assessed)."))   \
  X(cls_degradation, SW_N_("degradation"))                                                                     \
  X(cls_gauge_fault, SW_N_("possible gauge fault"))                                                            \
  X(cls_undecided, SW_N_("undecided"))                                                                         \
  X(fe_line, SW_N_("Evidence"))                                                                                \
  X(fe_predicted, SW_N_("Predicted (%)"))                                                                      \
  X(fe_alternative, SW_N_("Gauge fault (%)"))                                                                  \
  X(fe_observed, SW_N_("Observed ± σ (%)"))                                                                    \
  X(fe_z, SW_N_("z: predicted / fault"))                                                                       \
  X(fe_weighed, SW_N_("Weighed"))                                                                              \
  X(fe_frequency, SW_N_("first frequency"))                                                                    \
  X(fe_deflection, SW_N_("deflection (from strain)"))                                                          \
  X(fe_strain_mode, SW_N_("strain mode β"))                                                                    \
  X(fe_redundant, SW_N_("gauge at the same section"))                                                          \
  X(fe_resolves, SW_N_("resolves α from"))                                                                     \
  X(fe_none, SW_N_("No evidence: the calibration predates it or gives no degree here."))                       \
  X(fe_unresolved, SW_N_("too close to tell"))                                                                 \
  X(fe_shared, SW_N_("shares the gauge"))
// clang-format on

typedef enum sw_template_label {
#define SW_TEMPLATE_LABEL_ENUM(name, dflt) SW_LABEL_##name,
  SW_TEMPLATE_LABELS(SW_TEMPLATE_LABEL_ENUM)
#undef SW_TEMPLATE_LABEL_ENUM
      SW_LABEL_COUNT
} sw_template_label_t;

typedef enum sw_template_meta {
  SW_TEMPLATE_META_TITLE,
  SW_TEMPLATE_META_SUBJECT,
  SW_TEMPLATE_META_KEYWORDS,
  SW_TEMPLATE_META_AUTHOR,
  SW_TEMPLATE_META_COUNT
} sw_template_meta_t;

typedef struct sw_template {
  char *path;   /* the file name errors are reported against */
  char *font;   /* Pango family list, default "DejaVu Sans" */
  char *lang;   /* Pango language tag, default "en" */
  char *header; /* page header and footer (placeholders, {page}, {pages}) */
  char *footer;
  size_t header_line, footer_line;
  char *meta[SW_TEMPLATE_META_COUNT];
  size_t meta_line[SW_TEMPLATE_META_COUNT];
  char *label[SW_LABEL_COUNT];
  bool label_given[SW_LABEL_COUNT]; /* set by the template's `label` (else the catalogue's) */
  /* the text (headings, paragraphs, captions, header, footer, meta) is English to be
   * looked up in the catalogue: the built-in default-en.tmpl for another language */
  bool text_from_catalogue;
  sw_template_item_t *item;
  size_t n_items;
} sw_template_t;

/* Parses a template from text (len bytes, UTF-8); name is the file name used in errors.
 * SW_ECONFIG "NAME:LINE: ..." for an unknown directive, label, table, figure or
 * placeholder, a bad option or value, bad Pango markup. Caller destroys the template. */
sw_status_t sw_template_parse(sw_ctx_t *ctx, const char *text, size_t len, const char *name,
                              sw_template_t **out);
/* Reads and parses the template file at path (SW_ENOINPUT when it cannot be read). */
sw_status_t sw_template_load(sw_ctx_t *ctx, const char *path, sw_template_t **out);
/* The template compiled into the program for language lang: "zh-CN" has its own,
 * every other language the English one ("en"; for another tag with its `lang` set to
 * it, its fixed words and its text then from the catalogue: sw_template_translate). */
sw_status_t sw_template_builtin(sw_ctx_t *ctx, const char *lang, sw_template_t **out);
/* The labels template t does not set itself (`label NAME TEXT`) taken from catalogue
 * tr (their English defaults translated; tr NULL: kept): a template's own label wins
 * over the catalogue (templates/README.md). For the built-in English template of a
 * language without its own (text_from_catalogue) also its headings, paragraphs,
 * captions, header, footer and meta text, each the catalogue's translation of the
 * whole line when it has one (else the English); a translation is checked as the
 * template's text is (placeholders, markup): SW_ECONFIG naming the line. */
sw_status_t sw_template_translate(sw_ctx_t *ctx, sw_template_t *t, const sw_tr_t *tr);
/* Frees a template; NULL and half-built ones are fine. */
void sw_template_destroy(sw_template_t *t);
/* Whether NAME is a figure a template may place (strain-history, spectrum, deflection,
 * strain-envelope, degradation, strain-modes, calibration, trends, girder, temperature,
 * fatigue, loads). */
bool sw_template_figure_known(const char *name);

/* Whether vars (see sw_template_expand) has a value for key: present and not null. */
bool sw_template_has_value(const json_t *vars, const char *key);

/* Expands the placeholders of text (of template line `line`) from vars, a JSON object
 * holding the span assessment and bridge, period, program_version, generated (and page,
 * pages in headers and footers). Numbers are printed with the decimals of {key:N},
 * otherwise as many as needed up to 4 significant digits; null and absent values as
 * "—", booleans as the template's yes/no. With markup the values are escaped for Pango
 * markup. Returns a new string (caller frees), or NULL with SW_ECONFIG in ctx. */
char *sw_template_expand(sw_ctx_t *ctx, const sw_template_t *t, const char *text, size_t line,
                         const json_t *vars, bool markup);

/* ======================================================================= layout ==== */

/* One figure handed to the layout by name (several may share a name: one calibration
 * chart per finding). Either a chart (vector, drawn with sw_chart_draw) or an ARGB32
 * image (drawn as a raster); both borrowed for the call. */
typedef struct sw_report_figure {
  const char *name;
  sw_chart_t *chart;
  const unsigned char *argb;
  size_t w_px, h_px, stride;
} sw_report_figure_t;

typedef struct sw_report_layout_opts {
  const char *pdf_path; /* report.pdf, written atomically; NULL: none */
  const char *png_dir;  /* page-1.png ... written here; NULL: none */
  double png_dpi;       /* resolution of the page PNGs, 30 to 600 */
  const sw_tr_t *tr;    /* the language of the tables' own words and the code names (NULL: English) */
} sw_report_layout_opts_t;

/* Lays template t out on A4 portrait pages for the span assessment in vars (see
 * sw_template_expand) with figures figs[0..n_figs): a vector PDF (fonts embedded,
 * metadata, one bookmark per heading, dates from SOURCE_DATE_EPOCH when set) and a PNG
 * of every page. A figure the template names that is not in figs gets the
 * figure_missing note. Writes the page count to *n_pages (may be NULL). */
sw_status_t sw_report_layout(sw_ctx_t *ctx, const sw_template_t *t, const json_t *vars,
                             const sw_report_figure_t *figs, size_t n_figs, const sw_report_layout_opts_t *o,
                             size_t *n_pages);

/* ===================================================================== site ==== */
/* ---- the static site (issue 22): HTML pages beside the PDFs ---- */

typedef struct sw_site_stats {
  size_t pages;         /* files of the site: pages, the stylesheet, the spans' trends SVGs */
  size_t written;       /* of them written this time (new, or their content changed) */
  size_t largest_bytes; /* the largest page (without its images) */
  size_t periods;       /* span-periods found */
} sw_site_stats_t;

/* Writes the static site of output folder dir from what the reports left there
 * (DIR/<bridge>/span-<n>/<period>/assessment.json and the files beside it): the line's
 * DIR/index.html (a row per span, its latest condition; a small script of its own
 * sorts and filters, the table reads without it), a page per bridge
 * (<bridge>/index.html: spans x periods, a traffic light each), per span
 * (span-<n>/index.html, every period, the trends over them as trends.svg drawn by
 * sw_fig_trends) and per span-period (<period>/index.html: the numbers, the tables,
 * the figures' PNGs, report.pdf one click away), and DIR/site.css. title names the
 * line (NULL: the word for an overview); the spans of expected (may be NULL: a line's
 * rows, sw_pipeline_line_index) that no report folder holds are listed on the line's
 * page as not assessed yet. The words and the pages' lang are template t's
 * (its labels, its lang: en or zh-CN for the site's own words). Links are relative;
 * no page holds a time of writing; every file is written atomically and only when its
 * content changed (compared first), so an unchanged site keeps its files. The paths
 * written are printed to out (may be NULL); stats may be NULL. */
sw_status_t sw_report_site_write(sw_ctx_t *ctx, const char *dir, const char *title, const sw_template_t *t,
                                 const sw_index_rows_t *expected, FILE *out, sw_site_stats_t *stats);

#endif
