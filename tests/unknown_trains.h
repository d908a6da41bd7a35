/* The trains in no library and the short span of the tests of measured trains
 * (tests/test_unknown_train.c, tests/test_unknown_long.c), which the benchmarks of
 * those measurements (bench/bench_axle_bound.c, bench/bench_assess.c) use as well.
 * Each train behind a function, so a file that uses some of them is not warned of
 * the others. */
#ifndef SW_TEST_UNKNOWN_TRAINS_H
#define SW_TEST_UNKNOWN_TRAINS_H

#include "axle_trains.h"

/* Railcars of two and three 24 m cars, bogies of 2.6 m with pivots 15.4 m apart: a
 * powered car of 15 t axles, then trailers. */
#define UNKNOWN_RC_CAR(t)                                                                                    \
  {                                                                                                          \
    24.0, 4, {3.0, 5.6, 18.4, 21.0}, {t, t, t, t}, { 0, 0, 1, 1 }                                            \
  }
/* A Co'Co' locomotive: bogies of three axles 1.85 m apart, pivots 11.1 m apart,
 * 22.5 t a axle. */
#define UNKNOWN_COCO                                                                                         \
  {                                                                                                          \
    20.0, 6, {2.6, 4.45, 6.3, 13.7, 15.55, 17.4}, {22.5, 22.5, 22.5, 22.5, 22.5, 22.5}, { 0, 0, 0, 1, 1, 1 } \
  }
/* A four-axle wagon of 14.0 m over buffers, bogies of 1.8 m, pivots 8.4 m apart,
 * the axles of its two bogies t1 and t2 tonnes. */
#define UNKNOWN_WAGON(t1, t2)                                                                                \
  {                                                                                                          \
    14.0, 4, {1.9, 3.7, 10.3, 12.1}, {t1, t1, t2, t2}, { 0, 0, 1, 1 }                                        \
  }

/* The two-car railcar of the 32 m girder, "RC2". */
static inline const train_t *unknown_rc2(void) {
  static const train_t t = {"RC2", 2, {UNKNOWN_RC_CAR(15.0), UNKNOWN_RC_CAR(13.0)}};
  return &t;
}

/* The three-car railcar of the 32 m girder, "RC3". */
static inline const train_t *unknown_rc3(void) {
  static const train_t t = {"RC3", 3, {UNKNOWN_RC_CAR(15.0), UNKNOWN_RC_CAR(13.0), UNKNOWN_RC_CAR(14.0)}};
  return &t;
}

/* The freight train of the 32 m girder, "FRT": the locomotive and fourteen wagons
 * (20.4 to 21.4 t a axle), 62 axles, as bench_assess's. */
static inline const train_t *unknown_freight_long(void) {
  static const train_t t = {"FRT",
                            15,
                            {UNKNOWN_COCO, UNKNOWN_WAGON(20.4, 21.4), UNKNOWN_WAGON(20.5, 21.4),
                             UNKNOWN_WAGON(20.6, 21.4), UNKNOWN_WAGON(20.7, 21.4), UNKNOWN_WAGON(20.8, 21.4),
                             UNKNOWN_WAGON(20.4, 21.4), UNKNOWN_WAGON(20.5, 21.4), UNKNOWN_WAGON(20.6, 21.4),
                             UNKNOWN_WAGON(20.7, 21.4), UNKNOWN_WAGON(20.8, 21.4), UNKNOWN_WAGON(20.4, 21.4),
                             UNKNOWN_WAGON(20.5, 21.4), UNKNOWN_WAGON(20.6, 21.4),
                             UNKNOWN_WAGON(20.7, 21.4)}};
  return &t;
}

/* The freight train of the short span, "FRT": the locomotive and seven wagons of 20
 * to 22.5 t a axle, 34 axles. */
static inline const train_t *unknown_freight_short(void) {
  static const train_t t = {"FRT",
                            8,
                            {UNKNOWN_COCO, UNKNOWN_WAGON(22.5, 22.5), UNKNOWN_WAGON(20.0, 20.0),
                             UNKNOWN_WAGON(21.0, 21.5), UNKNOWN_WAGON(22.5, 22.5), UNKNOWN_WAGON(20.5, 20.0),
                             UNKNOWN_WAGON(22.0, 22.0), UNKNOWN_WAGON(21.0, 21.0)}};
  return &t;
}

/* The two-car diesel railcar of the short span, "DMU2": as RC2. */
static inline const train_t *unknown_dmu2(void) {
  static const train_t t = {"DMU2", 2, {UNKNOWN_RC_CAR(15.0), UNKNOWN_RC_CAR(13.0)}};
  return &t;
}

/* The short span: one 16 m span (16.6 m girder) of a 1.5 m deep box, seven soffit
 * gauges every 2 m and three compression gauges on the top slab (1.45 m above the
 * soffit) at the same sections as three of them. 250 Hz: the speed bands of the
 * kinks reach 100 Hz, enough for a bogie's axles 1.8 m apart at 80 m/s (22 ms). */
#define UNKNOWN_SHORT_SPAN_YAML                                                                              \
  "bridge:\n"                                                                                                \
  "  name: test-short\n"                                                                                     \
  "  section:\n"                                                                                             \
  "    plates:\n"                                                                                            \
  "      - {name: top slab, role: top, width_m: 8.0, thickness_m: 0.3, z_m: 1.35, E_Pa: 3.45e10}\n"          \
  "      - {name: webs, role: web, width_m: 1.2, thickness_m: 1.0, z_m: 0.7, E_Pa: 3.45e10}\n"               \
  "      - {name: bottom slab, role: bottom, width_m: 4.0, thickness_m: 0.2, z_m: 0.1, E_Pa: 3.45e10}\n"     \
  "    mass_kg_m: 14000\n"                                                                                   \
  "    damping_ratio: 0.02\n"                                                                                \
  "  spans:\n"                                                                                               \
  "    - {length_m: 16.6, span_m: 16.0, bearings: {start: fixed, end: sliding}}\n"                           \
  "sensors:\n"                                                                                               \
  "  - {id: B02, span: 1, x_m: 2.0, gauge_m: 0.2}\n"                                                         \
  "  - {id: B04, span: 1, x_m: 4.0, gauge_m: 0.2}\n"                                                         \
  "  - {id: B06, span: 1, x_m: 6.0, gauge_m: 0.2}\n"                                                         \
  "  - {id: B08, span: 1, x_m: 8.0, gauge_m: 0.2}\n"                                                         \
  "  - {id: B10, span: 1, x_m: 10.0, gauge_m: 0.2}\n"                                                        \
  "  - {id: B12, span: 1, x_m: 12.0, gauge_m: 0.2}\n"                                                        \
  "  - {id: B14, span: 1, x_m: 14.0, gauge_m: 0.2}\n"                                                        \
  "  - {id: T04, span: 1, x_m: 4.0, fibre: \"1.45\", gauge_m: 0.2}\n"                                        \
  "  - {id: T08, span: 1, x_m: 8.0, fibre: \"1.45\", gauge_m: 0.2}\n"                                        \
  "  - {id: T12, span: 1, x_m: 12.0, fibre: \"1.45\", gauge_m: 0.2}\n"                                       \
  "mesh: {max_element_m: 0.4, modes: 6}\n"                                                                   \
  "records: {rate_hz: 250}\n"

#endif
