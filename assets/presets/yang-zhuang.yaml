# Built-in preset "yang-zhuang": the Yang Zhuang bridge of Li, Li, Lv and Li (2015),
# "Condition assessment for high-speed railway bridges based on train-induced strain
# response", Structural Engineering and Mechanics 54(2), §2.4: three simply supported
# prestressed-concrete box girders of the Beijing–Shanghai high-speed line.
#
# Sources of the numbers:
# - Girder 32.6 m, calculation span 31.5 m, height 3.05 m, top width 12.0 m: the
#   standard 32 m PC box girder of the Beijing–Shanghai line (paper Fig. 7).
# - Section: plates chosen so the plate model reproduces the published section
#   properties A = 8.889 m², I = 10.947 m⁴, centroid 1.91 m above the soffit (public
#   3×32 m train–bridge model); top slab 12.0 m wide, bottom slab 5.5 m wide, the two
#   webs summed. Solving those three equations for the three thicknesses gives
#   0.353 m (top, incl. haunches), 0.288 m (bottom) and 2 × 0.637 m (webs).
# - C50 concrete, E = 3.55e10 Pa (paper).
# - Mass 35 000 kg/m: self-weight 8.889 m² × 2500 kg/m³ ≈ 22.2 t/m plus ≈ 12.8 t/m of
#   slab track, parapets and cable troughs.
# - Damping ratio 2 % (usual for PC girders; EN 1991-2 lower bound 1 %).
# - stiffness_factor: the effective-stiffness calibration. The design section gives
#   f1 ≈ 5.3 Hz; the paper identifies 8.158 Hz on the healthy bridge (§4.1), so EI is
#   scaled until the model's span-2 first frequency is 8.158 Hz (see README).
# - Sensors: 32 long-gauge strain sensors on the soffit of span 2 at 0.3 m + k·1.0 m
#   from the fixed bearing (the paper's sensor 5 is at 4.3 m, Fig. 12(3)).
bridge:
  name: yang-zhuang
  joint_gap_m: 0.1
  section:
    plates:
      - {name: top slab, role: top, width_m: 12.0, thickness_m: 0.353, z_m: 2.8735, E_Pa: 3.55e10}
      - {name: webs, role: web, width_m: 1.274, thickness_m: 2.409, z_m: 1.4925, E_Pa: 3.55e10}
      - {name: bottom slab, role: bottom, width_m: 5.5, thickness_m: 0.288, z_m: 0.144, E_Pa: 3.55e10}
    mass_kg_m: 35000
    damping_ratio: 0.02
    stiffness_factor: 2.392
  spans:
    - {length_m: 32.6, span_m: 31.5, bearings: {start: fixed, end: sliding}}
    - {length_m: 32.6, span_m: 31.5, bearings: {start: fixed, end: sliding}}
    - {length_m: 32.6, span_m: 31.5, bearings: {start: fixed, end: sliding}}
sensors:
  - {id: S01, span: 2, x_m: 0.3, fibre: bottom, gauge_m: 0.1}
  - {id: S02, span: 2, x_m: 1.3, fibre: bottom, gauge_m: 0.1}
  - {id: S03, span: 2, x_m: 2.3, fibre: bottom, gauge_m: 0.1}
  - {id: S04, span: 2, x_m: 3.3, fibre: bottom, gauge_m: 0.1}
  - {id: S05, span: 2, x_m: 4.3, fibre: bottom, gauge_m: 0.1}
  - {id: S06, span: 2, x_m: 5.3, fibre: bottom, gauge_m: 0.1}
  - {id: S07, span: 2, x_m: 6.3, fibre: bottom, gauge_m: 0.1}
  - {id: S08, span: 2, x_m: 7.3, fibre: bottom, gauge_m: 0.1}
  - {id: S09, span: 2, x_m: 8.3, fibre: bottom, gauge_m: 0.1}
  - {id: S10, span: 2, x_m: 9.3, fibre: bottom, gauge_m: 0.1}
  - {id: S11, span: 2, x_m: 10.3, fibre: bottom, gauge_m: 0.1}
  - {id: S12, span: 2, x_m: 11.3, fibre: bottom, gauge_m: 0.1}
  - {id: S13, span: 2, x_m: 12.3, fibre: bottom, gauge_m: 0.1}
  - {id: S14, span: 2, x_m: 13.3, fibre: bottom, gauge_m: 0.1}
  - {id: S15, span: 2, x_m: 14.3, fibre: bottom, gauge_m: 0.1}
  - {id: S16, span: 2, x_m: 15.3, fibre: bottom, gauge_m: 0.1}
  - {id: S17, span: 2, x_m: 16.3, fibre: bottom, gauge_m: 0.1}
  - {id: S18, span: 2, x_m: 17.3, fibre: bottom, gauge_m: 0.1}
  - {id: S19, span: 2, x_m: 18.3, fibre: bottom, gauge_m: 0.1}
  - {id: S20, span: 2, x_m: 19.3, fibre: bottom, gauge_m: 0.1}
  - {id: S21, span: 2, x_m: 20.3, fibre: bottom, gauge_m: 0.1}
  - {id: S22, span: 2, x_m: 21.3, fibre: bottom, gauge_m: 0.1}
  - {id: S23, span: 2, x_m: 22.3, fibre: bottom, gauge_m: 0.1}
  - {id: S24, span: 2, x_m: 23.3, fibre: bottom, gauge_m: 0.1}
  - {id: S25, span: 2, x_m: 24.3, fibre: bottom, gauge_m: 0.1}
  - {id: S26, span: 2, x_m: 25.3, fibre: bottom, gauge_m: 0.1}
  - {id: S27, span: 2, x_m: 26.3, fibre: bottom, gauge_m: 0.1}
  - {id: S28, span: 2, x_m: 27.3, fibre: bottom, gauge_m: 0.1}
  - {id: S29, span: 2, x_m: 28.3, fibre: bottom, gauge_m: 0.1}
  - {id: S30, span: 2, x_m: 29.3, fibre: bottom, gauge_m: 0.1}
  - {id: S31, span: 2, x_m: 30.3, fibre: bottom, gauge_m: 0.1}
  - {id: S32, span: 2, x_m: 31.3, fibre: bottom, gauge_m: 0.1}
damage: []
mesh:
  max_element_m: 0.5
  modes: 10
# The simulated world's seasons (README, The temperature model). A climate for the
# middle of the Beijing–Shanghai line, between Jinan and Xuzhou. Off until the
# assessment normalises for temperature (issue 17): switch on with enabled: true.
environment:
  enabled: false
  # China Meteorological Administration climate normals (1981–2010), approximate:
  # Jinan yearly mean about 14.7 °C, January about -0.4 °C, July about 27.5 °C;
  # Xuzhou about 14.5, 0.4 and 27.0 °C. A cosine cannot hold the mean, January and
  # July at once; this one gives January about 0 °C and July about 28 °C.
  annual_mean_c: 14.0             # CMA normals, approximate (above)
  annual_amplitude_c: 14.0        # CMA normals, approximate: half of July minus January
  coldest_day: 20                 # CMA normals, approximate: the coldest days fall in late January
  daily_amplitude_c: 4.5          # CMA normals, approximate: mean daily range about 9 °C
  warmest_hour_utc: 7             # assumption: daily maximum about 15:00 Beijing time (UTC+8)
  weather_sd_c: 3.0               # assumption: day-to-day departures of daily means in a continental monsoon climate
  weather_correlation_days: 3.0   # assumption: synoptic weather systems last a few days
  girder_lag_h: 6                 # assumption: a 3 m deep concrete box girder's effective temperature lags the air by hours
  reference_c: 15                 # assumption: about the yearly mean; E factor 1 there
  E_per_c: -0.002                 # -0.2 %/°C (issue 17: 4 % for 20 °C), within the range reported for concrete
  frozen_below_c: 0               # Peeters & De Roeck 2001 (Z24): the stiffening sets in near 0 °C
  freeze_ramp_c: 3                # assumption: bearings, joints and ballast freeze over a few degrees
  frozen_restraint: 0.31          # chosen so full freeze raises f1 by 6 % (Z24 and others: several % to over 10 %)
  temperature_noise_c: 0.3        # assumption: a girder temperature sensor's error
  temperature_channel_noise_c: 0.1  # assumption: per-sample noise of a temperature channel
# Fatigue of the steel in span 2's concrete (issue 20; README, Configuration reference,
# fatigue): the stress of a detail is its modulus times the strain at its place, from
# the soffit gauges by plane sections. Both details are at mid-span, 31.5 m / 2 =
# 15.75 m from the fixed bearing (x_m counts as the sensors' x_m do).
fatigue:
  details:
    # Prestressing tendon. z_m 0.20: the tendons' centroid near the soffit, a
    # representative value for this girder type, not taken from a drawing of it.
    # E_Pa 1.95e11: EN 1992-1-1:2004, 3.3.6(3), strands. Curve: EN 1992-1-1:2004,
    # Table 6.4N, row 2c: post-tensioning, curved tendons in steel ducts.
    - {name: tendon-mid, span: 2, x_m: 15.75, z_m: 0.20, E_Pa: 1.95e11, curve: "EN1992-1-1:6.4N:curved-steel-ducts"}
    # Reinforcing bar of the bottom flange. z_m 0.05: a bar of the flange's bottom
    # layer (cover and half a bar), likewise representative, not from a drawing.
    # E_Pa 2.0e11: EN 1992-1-1:2004, 3.2.7(4). Curve: EN 1992-1-1:2004, Table 6.3N, row 1:
    # straight and bent bars.
    - {name: rebar-mid, span: 2, x_m: 15.75, z_m: 0.05, E_Pa: 2.0e11, curve: "EN1992-1-1:6.3N:straight-bent-bars"}
