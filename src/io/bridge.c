/* Strain from a strain gauge bridge's output ratio. r = V_out / V_ex of a Wheatstone
 * bridge of four equal arms, arm 1 (and in a full bridge arm 3, opposite) holding
 * the active gauge R (1 + GF ε), its neighbour arm 2 a gauge strained -ε (bending) or
 * -ν ε (Poisson) or a completion resistor; r = R1/(R1 + R2) - R4/(R3 + R4). Solved for
 * ε with x = GF ε:
 *   quarter:       r = x / (2 (2 + x))                   ε = 4r / (GF (1 - 2r))
 *   half-bending:  r = x / 2                             ε = 2r / GF
 *   half-Poisson:  r = x (1+ν) / (2 (2 + x (1-ν)))       ε = 4r / (GF ((1+ν) - 2r (1-ν)))
 *   full-bending:  r = x                                 ε = r / GF
 *   full-Poisson:  r = x (1+ν) / (2 + x (1-ν))           ε = 2r / (GF ((1+ν) - r (1-ν)))
 * (Vishay Precision Group, Tech Note TN-507-1, "Errors Due to Wheatstone Bridge
 * Nonlinearity", with r of the opposite sign: positive here for tension.) The
 * linearised forms drop the r terms of the denominators. */
#include "sw_io.h"

const char *sw_bridge_name(sw_bridge_t b) {
  static const char *const names[SW_BRIDGE_COUNT] = {"none",         "quarter",      "half-bending",
                                                     "half-poisson", "full-bending", "full-poisson"};
  return (unsigned)b < SW_BRIDGE_COUNT ? names[b] : "?";
}

double sw_bridge_strain(sw_bridge_t b, double r, double gf, double nu, bool linearised) {
  double e;
  switch (b) {
  case SW_BRIDGE_QUARTER: e = linearised ? 4 * r / gf : 4 * r / (gf * (1 - 2 * r)); break;
  case SW_BRIDGE_HALF_BENDING: e = 2 * r / gf; break;
  case SW_BRIDGE_HALF_POISSON:
    e = linearised ? 4 * r / (gf * (1 + nu)) : 4 * r / (gf * ((1 + nu) - 2 * r * (1 - nu)));
    break;
  case SW_BRIDGE_FULL_BENDING: e = r / gf; break;
  case SW_BRIDGE_FULL_POISSON:
    e = linearised ? 2 * r / (gf * (1 + nu)) : 2 * r / (gf * ((1 + nu) - r * (1 - nu)));
    break;
  default: return r;
  }
  return e * 1e6;
}
