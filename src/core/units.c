/* The units that records' column names and the configuration may name, by what
 * they measure, with the factor to strainwatch's unit of that quantity. */
#include <string.h>

#include "sw_core.h"

/* Standard acceleration of gravity, m/s² (3rd CGPM, 1901). */
#define STANDARD_GRAVITY_MPS2 9.80665

/* µ is accepted as the micro sign U+00B5 and as the Greek mu U+03BC. */
static const struct unit {
  const char *name;
  sw_quantity_t q;
  double factor;
} units[] = {
    {"microstrain", SW_QUANTITY_STRAIN, 1},
    {"ue", SW_QUANTITY_STRAIN, 1},
    {"µε", SW_QUANTITY_STRAIN, 1},
    {"με", SW_QUANTITY_STRAIN, 1},
    {"um/m", SW_QUANTITY_STRAIN, 1},
    {"µm/m", SW_QUANTITY_STRAIN, 1},
    {"μm/m", SW_QUANTITY_STRAIN, 1},
    {"strain", SW_QUANTITY_STRAIN, 1e6},
    {"m/m", SW_QUANTITY_STRAIN, 1e6},
    {"nanostrain", SW_QUANTITY_STRAIN, 1e-3},
    {"ne", SW_QUANTITY_STRAIN, 1e-3},
    {"nε", SW_QUANTITY_STRAIN, 1e-3},
    {"nm/m", SW_QUANTITY_STRAIN, 1e-3},
    {"mm", SW_QUANTITY_DISPLACEMENT, 1},
    {"m", SW_QUANTITY_DISPLACEMENT, 1e3},
    {"um", SW_QUANTITY_DISPLACEMENT, 1e-3},
    {"µm", SW_QUANTITY_DISPLACEMENT, 1e-3},
    {"μm", SW_QUANTITY_DISPLACEMENT, 1e-3},
    {"°C", SW_QUANTITY_TEMPERATURE, 1},
    {"℃", SW_QUANTITY_TEMPERATURE, 1},
    {"degC", SW_QUANTITY_TEMPERATURE, 1},
    {"C", SW_QUANTITY_TEMPERATURE, 1},
    {"m/s2", SW_QUANTITY_ACCELERATION, 1},
    {"m/s²", SW_QUANTITY_ACCELERATION, 1},
    {"m/s^2", SW_QUANTITY_ACCELERATION, 1},
    {"g", SW_QUANTITY_ACCELERATION, STANDARD_GRAVITY_MPS2},
    {"V/V", SW_QUANTITY_BRIDGE_RATIO, 1},
    {"mV/V", SW_QUANTITY_BRIDGE_RATIO, 1e-3},
    {"uV/V", SW_QUANTITY_BRIDGE_RATIO, 1e-6},
    {"µV/V", SW_QUANTITY_BRIDGE_RATIO, 1e-6},
    {"μV/V", SW_QUANTITY_BRIDGE_RATIO, 1e-6},
};

int sw_unit_find(const char *s, sw_quantity_t *q, double *factor) {
  for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
    if (strcmp(s, units[i].name) == 0) {
      *q = units[i].q;
      *factor = units[i].factor;
      return 0;
    }
  return -1;
}

const char *sw_units_expected(sw_quantity_t q) {
  switch (q) {
  case SW_QUANTITY_DISPLACEMENT: return "mm, m, µm or um";
  case SW_QUANTITY_TEMPERATURE: return "°C, degC or C";
  case SW_QUANTITY_ACCELERATION: return "m/s2, m/s² or g";
  case SW_QUANTITY_BRIDGE_RATIO: return "V/V, mV/V, µV/V or uV/V";
  default: return "m/m, strain, µm/m, um/m, ue, µε, microstrain, nm/m, ne or nanostrain";
  }
}
