# Fatigue resistance (S-N) curves of steel: the stress range delta_sigma that N cycles
# of constant amplitude take to failure. Every curve passes through the reference point
# (N_ref, delta_sigma_ref_MPa) and has the slope m1 (delta_sigma^m1 N = const) up to
# N_knee, m2 from there to N_cutoff, below whose stress range cycles do no damage;
# without N_knee the curve keeps m1, without N_cutoff it has no cut-off. gamma_M divides
# the resistance, gamma_F multiplies the measured ranges (the partial factors the source
# recommends; a detail of the configuration may give its own). A department adds rows in
# this form, or curves of its own in the configuration (fatigue.curves).
#
# Sources:
#   EN 1992-1-1:2004, 6.8.4 and Figure 6.30: the S-N curve of reinforcing and
#   prestressing steel, slope k1 up to N* and k2 beyond, through (N*, delta_sigma_Rsk);
#   Table 6.3N (reinforcing steel) and Table 6.4N (prestressing steel), the recommended
#   values. gamma_S,fat = 1.15 (Table 2.1N, fatigue, reinforcing and prestressing steel);
#   gamma_F,fat = 1.0 (2.4.2.3 (1), recommended). Table 6.3N, note to the straight and
#   bent bars: for bent bars delta_sigma_Rsk is to be multiplied by
#   zeta = 0.35 + 0.026 D/phi (D the mandrel diameter): give such a bar a curve of its own.
#   EN 1993-1-9:2005, 7.1 and Figure 7.1: detail category delta_sigma_C is the range at
#   2e6 cycles, slope m = 3 to the constant-amplitude limit at N_D = 5e6, m = 5 to the
#   cut-off at N_L = 1e8 (Tables 8.1 to 8.10 give each detail its category).
#   gamma_Mf: Table 3.1, recommended values 1.00 to 1.35; 1.35 (safe-life method, high
#   consequence of failure) here, the one that assumes no inspection finds a crack in time.
curves:
  - id: "EN1992-1-1:6.3N:straight-bent-bars"
    name: "reinforcing steel, straight and bent bars"
    source: "EN 1992-1-1:2004, Table 6.3N, row 1"
    N_ref: 1.0e6
    delta_sigma_ref_MPa: 162.5
    m1: 5
    N_knee: 1.0e6
    m2: 9
    gamma_M: 1.15
    gamma_F: 1.0
  - id: "EN1992-1-1:6.3N:welded-bars"
    name: "reinforcing steel, welded bars including tack welding and butt joints"
    source: "EN 1992-1-1:2004, Table 6.3N, row 2"
    N_ref: 1.0e7
    delta_sigma_ref_MPa: 58.5
    m1: 3
    N_knee: 1.0e7
    m2: 5
    gamma_M: 1.15
    gamma_F: 1.0
  - id: "EN1992-1-1:6.3N:splicing-devices"
    name: "reinforcing steel, splicing devices"
    source: "EN 1992-1-1:2004, Table 6.3N, row 3"
    N_ref: 1.0e7
    delta_sigma_ref_MPa: 35
    m1: 3
    N_knee: 1.0e7
    m2: 5
    gamma_M: 1.15
    gamma_F: 1.0
  - id: "EN1992-1-1:6.4N:pre-tensioning"
    name: "prestressing steel, pre-tensioning"
    source: "EN 1992-1-1:2004, Table 6.4N, row 1"
    N_ref: 1.0e6
    delta_sigma_ref_MPa: 185
    m1: 5
    N_knee: 1.0e6
    m2: 9
    gamma_M: 1.15
    gamma_F: 1.0
  - id: "EN1992-1-1:6.4N:single-strands-plastic-ducts"
    name: "prestressing steel, post-tensioning, single strands in plastic ducts"
    source: "EN 1992-1-1:2004, Table 6.4N, row 2a"
    N_ref: 1.0e6
    delta_sigma_ref_MPa: 185
    m1: 5
    N_knee: 1.0e6
    m2: 9
    gamma_M: 1.15
    gamma_F: 1.0
  - id: "EN1992-1-1:6.4N:straight-or-curved-plastic-ducts"
    name: "prestressing steel, post-tensioning, straight tendons or curved tendons in plastic ducts"
    source: "EN 1992-1-1:2004, Table 6.4N, row 2b"
    N_ref: 1.0e6
    delta_sigma_ref_MPa: 150
    m1: 5
    N_knee: 1.0e6
    m2: 10
    gamma_M: 1.15
    gamma_F: 1.0
  - id: "EN1992-1-1:6.4N:curved-steel-ducts"
    name: "prestressing steel, post-tensioning, curved tendons in steel ducts"
    source: "EN 1992-1-1:2004, Table 6.4N, row 2c"
    N_ref: 1.0e6
    delta_sigma_ref_MPa: 120
    m1: 5
    N_knee: 1.0e6
    m2: 7
    gamma_M: 1.15
    gamma_F: 1.0
  - id: "EN1992-1-1:6.4N:splicing-devices"
    name: "prestressing steel, post-tensioning, splicing devices"
    source: "EN 1992-1-1:2004, Table 6.4N, row 2d"
    N_ref: 1.0e6
    delta_sigma_ref_MPa: 80
    m1: 5
    N_knee: 1.0e6
    m2: 5
    gamma_M: 1.15
    gamma_F: 1.0
  - {id: "EN1993-1-9:160", name: "steel detail category 160", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 160, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
  - {id: "EN1993-1-9:140", name: "steel detail category 140", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 140, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
  - {id: "EN1993-1-9:125", name: "steel detail category 125", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 125, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
  - {id: "EN1993-1-9:112", name: "steel detail category 112", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 112, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
  - {id: "EN1993-1-9:100", name: "steel detail category 100", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 100, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
  - {id: "EN1993-1-9:90", name: "steel detail category 90", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 90, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
  - {id: "EN1993-1-9:80", name: "steel detail category 80", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 80, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
  - {id: "EN1993-1-9:71", name: "steel detail category 71", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 71, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
  - {id: "EN1993-1-9:63", name: "steel detail category 63", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 63, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
  - {id: "EN1993-1-9:56", name: "steel detail category 56", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 56, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
  - {id: "EN1993-1-9:50", name: "steel detail category 50", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 50, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
  - {id: "EN1993-1-9:45", name: "steel detail category 45", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 45, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
  - {id: "EN1993-1-9:40", name: "steel detail category 40", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 40, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
  - {id: "EN1993-1-9:36", name: "steel detail category 36", source: "EN 1993-1-9:2005, Figure 7.1", N_ref: 2.0e6, delta_sigma_ref_MPa: 36, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: 1.0e8, gamma_M: 1.35, gamma_F: 1.0}
