/* Test trains defined by their axles (tests of trains in no library: the train's
 * configuration entry to simulate it, and the truth to check what was measured). */
#ifndef SW_TEST_AXLE_TRAINS_H
#define SW_TEST_AXLE_TRAINS_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#define AXLE_TRAINS_G 9.80665
#define AXLE_TRAINS_MAX_CARS 15

/* A car: its axles from the car front, their static loads in tonnes, the bogie of
 * each within the car. */
typedef struct car {
  double length_m;
  size_t n;
  double axle_m[6];
  double load_t[6];
  unsigned bogie_of[6];
} car_t;

typedef struct train {
  const char *name;
  size_t n_cars;
  car_t car[AXLE_TRAINS_MAX_CARS];
} train_t;

/* The train's `trains:` entry (cars of axle forces), appended to buf (room len). */
static inline void train_yaml(const train_t *t, char *buf, size_t len) {
  size_t k = strlen(buf);
  k += (size_t)snprintf(buf + k, len - k, "  - name: %s\n    cars:\n", t->name);
  for (size_t c = 0; c < t->n_cars; c++) {
    const car_t *car = &t->car[c];
    k += (size_t)snprintf(buf + k, len - k, "      - {length_m: %g, axles_m: [", car->length_m);
    for (size_t a = 0; a < car->n; a++)
      k += (size_t)snprintf(buf + k, len - k, "%s%g", a ? ", " : "", car->axle_m[a]);
    k += (size_t)snprintf(buf + k, len - k, "], axle_loads_N: [");
    for (size_t a = 0; a < car->n; a++)
      k += (size_t)snprintf(buf + k, len - k, "%s%.1f", a ? ", " : "", car->load_t[a] * 1e3 * AXLE_TRAINS_G);
    k += (size_t)snprintf(buf + k, len - k, "]}\n");
  }
}

/* The truth of a train from its definition: axle positions behind the first, loads
 * (N; load_N may be NULL), bogie and vehicle of each axle. Returns the number of
 * axles. */
static inline size_t train_truth(const train_t *t, double *axle_m, double *load_N, unsigned *bogie,
                                 unsigned *vehicle) {
  size_t n = 0;
  double front = 0, first = NAN;
  unsigned b0 = 0;
  for (size_t c = 0; c < t->n_cars; c++) {
    const car_t *car = &t->car[c];
    unsigned nb = 0;
    for (size_t a = 0; a < car->n; a++) {
      if (isnan(first)) first = front + car->axle_m[a];
      axle_m[n] = front + car->axle_m[a] - first;
      if (load_N) load_N[n] = car->load_t[a] * 1e3 * AXLE_TRAINS_G;
      bogie[n] = b0 + car->bogie_of[a];
      vehicle[n] = (unsigned)c;
      if (car->bogie_of[a] + 1 > nb) nb = car->bogie_of[a] + 1;
      n++;
    }
    b0 += nb;
    front += car->length_m;
  }
  return n;
}

#endif
