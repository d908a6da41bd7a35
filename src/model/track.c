/* The track under a wheel (CRTS III slab track, paper Table 3) and the vertical
 * irregularity spectra. */
#include <math.h>

#include "sw_model.h"

/* CRTS III data, paper Table 3 */
#define RAIL_E_PA 2.06e11
#define RAIL_I_M4 3.217e-5
#define FASTENER_K_N_M 5.0e7
#define FASTENER_C_NS_M 7.5e4
#define FASTENER_SPACING_M 0.63
#define SUPPORT_K_N_M 6.0e10
#define SUPPORT_C_NS_M 1.0e5
/* CRH wheel diameter 0.86 m (paper Table 1) */
#define WHEEL_RADIUS_M 0.43
/* Penalty stiffness standing in for rigid contact: ~500x the elastic element */
#define RIGID_K_N_M 1.0e11

void sw_track_crts3(double wheelset_load_N, bool rigid, sw_track_element_t *out) {
  /* Hertz contact P = (δ/G)^{3/2}, G = 4.57e-8 R^-0.149 m/N^{2/3} (conical tread);
   * tangent stiffness dP/dδ = 1.5 P^{1/3} / G per wheel, two wheels per wheelset */
  double G = 4.57e-8 * pow(WHEEL_RADIUS_M, -0.149);
  double Pw = wheelset_load_N / 2;
  double kc = 2 * 1.5 * cbrt(Pw > 0 ? Pw : 1.0) / G;
  /* rail on a Winkler foundation of the smeared fasteners: β = (k/4EI)^{1/4};
   * point stiffness 2k/β (= 8EIβ³) and damping 2c/β per rail, two rails */
  double kf = FASTENER_K_N_M / FASTENER_SPACING_M, cf = FASTENER_C_NS_M / FASTENER_SPACING_M;
  double beta = pow(kf / (4 * RAIL_E_PA * RAIL_I_M4), 0.25);
  double kr = 2 * (2 * kf / beta), cr = 2 * (2 * cf / beta);
  double ks = SUPPORT_K_N_M, cs = SUPPORT_C_NS_M;
  double k = 1.0 / (1.0 / kc + 1.0 / kr + 1.0 / ks);
  /* series Kelvin elements, small-loss limit: c = k² Σ c_i / k_i² [derived] */
  double c = k * k * (cr / (kr * kr) + cs / (ks * ks));
  *out = (sw_track_element_t){.k_N_m = k,
                              .c_Ns_m = c,
                              .k_contact_N_m = kc,
                              .k_rail_N_m = kr,
                              .c_rail_Ns_m = cr,
                              .k_support_N_m = ks,
                              .c_support_Ns_m = cs,
                              .spread_half_m = SW_PI / (2 * beta),
                              .rigid = rigid};
  if (rigid) {
    out->k_N_m = RIGID_K_N_M;
    out->c_Ns_m = 0;
  }
}

double sw_irregularity_psd(sw_spectrum_t spectrum, double n) {
  if (!(n > 0)) return 0;
  switch (spectrum) {
  case SW_SPECTRUM_TBT3352: {
    /* TB/T 3352-2014 ballastless track: S(f) = A / f^k, mm²/(1/m) */
    static const double br[3] = {0.0187, 0.0474, 0.1533};
    static const double A[4] = {1.0544e-5, 3.5588e-3, 1.9784e-2, 3.9488e-4};
    static const double K[4] = {3.3891, 1.9271, 1.3643, 3.4516};
    int i = 0;
    while (i < 3 && n >= br[i])
      i++;
    return A[i] / pow(n, K[i]) * 1e-6;
  }
  case SW_SPECTRUM_GERMAN_LOW:
  case SW_SPECTRUM_GERMAN_HIGH: {
    /* German high-speed spectrum S(Ω) = A_v Ω_c² / ((Ω² + Ω_r²)(Ω² + Ω_c²)) in
     * m²/(rad/m); per cycle/m: S(n) = 2π S(Ω = 2πn) */
    double Av = spectrum == SW_SPECTRUM_GERMAN_LOW ? 4.032e-7 : 1.080e-6;
    const double Oc = 0.8246, Or = 0.0206;
    double O = 2 * SW_PI * n;
    return 2 * SW_PI * Av * Oc * Oc / ((O * O + Or * Or) * (O * O + Oc * Oc));
  }
  default: return 0;
  }
}
