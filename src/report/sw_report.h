/* strainwatch report: the figures of a span's condition report built from the
 * program's own data — records and passage features, the span assessment, the
 * calibration, earlier assessments — on the plot and render modules. */
#ifndef SW_REPORT_H
#define SW_REPORT_H

#include <stdbool.h>
#include <stddef.h>

#include "sw_assess.h"
#include "sw_io.h"
#include "sw_model.h"
#include "sw_plot.h"
#include "sw_render.h"

/* 1) Strain time history of record r (features f, span sp) at sensor id: offset
 * removed (median of the record's first second), forced and free stages shaded, the
 * times the axles pass the sensor marked. SW_EDATA when the record has no such
 * channel. Caller destroys the chart. */
sw_status_t sw_fig_history(sw_ctx_t *ctx, const sw_span_model_t *sp, const sw_record_t *r,
                           const sw_passage_features_t *f, const char *sensor, sw_chart_t **out);

/* 2) Amplitude spectrum (Hann window, FFTW) of the free vibration at the sensor —
 * free_skip_s after the last axle left, free_s long — with the identified f1 and the
 * half-power band f1 (1 ± ζ). */
sw_status_t sw_fig_spectrum(sw_ctx_t *ctx, const sw_record_t *r, const sw_passage_features_t *f,
                            const sw_feature_options_t *o, const char *sensor, sw_chart_t **out);

/* 3) Deflection along the span from the strain of passage f (paper Eqs. 8-9, NLopt
 * refined) at the reference position of its largest mid-span deflection; limit_m
 * (NAN: none) drawn with its label. */
sw_status_t sw_fig_deflection(sw_ctx_t *ctx, const sw_span_model_t *sp, const sw_passage_features_t *f,
                              double limit_m, const char *limit_label, sw_chart_t **out);

/* 4) Median peak strain per sensor of the baseline and of the period. */
sw_status_t sw_fig_envelope(sw_ctx_t *ctx, const sw_span_model_t *sp, const sw_passage_features_t *const *base,
                            size_t nb, const sw_passage_features_t *const *cur, size_t nc, const char *base_label,
                            const char *cur_label, sw_chart_t **out);

/* 5) Degradation map: the z-score of every sensor's change, the threshold, the
 * flagged sensors with α ± its interval. */
sw_status_t sw_fig_degradation(sw_ctx_t *ctx, const sw_span_model_t *sp, const sw_span_assessment_t *a,
                               double threshold, sw_chart_t **out);

/* 6) Strain mode shapes (median mode amplitude per sensor, normalised at the β
 * reference) of the baseline and the period, with β at the flagged sensors. */
sw_status_t sw_fig_modes(sw_ctx_t *ctx, const sw_span_model_t *sp, const sw_span_assessment_t *a,
                         const sw_passage_features_t *const *base, size_t nb,
                         const sw_passage_features_t *const *cur, size_t nc, const char *base_label,
                         const char *cur_label, sw_chart_t **out);

/* 7) The calibration curve β(α) of finding i's sensor with the estimate and its
 * interval (when α came from the strain change, the β(α) equivalent of the estimate
 * is shown). SW_EDATA without a curve for that sensor. */
sw_status_t sw_fig_calibration(sw_ctx_t *ctx, const sw_span_calibration_t *cal, const sw_span_assessment_t *a,
                               size_t i, sw_chart_t **out);

/* 8) Trends over the span assessments of periods[i] (the span's assessment JSON of
 * each, oldest first): f1, d_max and α at every location flagged in any of them,
 * with the strictest normative code limits as lines. SW_EDATA if a text is not an
 * assessment. */
sw_status_t sw_fig_trends(sw_ctx_t *ctx, const char *const *periods, const char *const *span_json, size_t n,
                          const char *title, sw_chart_t **out);

/* 9) The 3-D girder deformed under the identified train of passage f at the
 * reference position of its largest mid-span strain (static solution on the model),
 * coloured by bottom-fibre strain, the located degradation (a zone of zone_m at each
 * finding) outlined; drawn with renderer r focused on the span. */
sw_status_t sw_fig_render(sw_ctx_t *ctx, sw_renderer_t *r, const sw_bridge_model_t *model,
                          const sw_train_library_t *lib, const sw_span_model_t *sp, const sw_passage_features_t *f,
                          const sw_span_assessment_t *a, double zone_m, const char *period);

/* The passage of a period whose d_max is the period's median (the representative
 * passage of the report's single-passage figures); NULL if none has one. */
const sw_passage_features_t *sw_report_median_passage(const sw_passage_features_t *const *p, size_t n);

#endif
