# strainwatch configuration (effective values, defaults filled in)
# from: preset yang-zhuang (assets/presets/yang-zhuang.yaml)
bridge:
  name: "yang-zhuang"
  joint_gap_m: 0.1  # gap between neighbouring girders, m
  section:
    plates:  # width_m horizontal, thickness_m vertical, z_m centroid above soffit
      - {name: "top slab", role: top, width_m: 12, thickness_m: 0.353, z_m: 2.8735, E_Pa: 35500000000}
      - {name: "webs", role: web, width_m: 1.274, thickness_m: 2.409, z_m: 1.4925, E_Pa: 35500000000}
      - {name: "bottom slab", role: bottom, width_m: 5.5, thickness_m: 0.288, z_m: 0.144, E_Pa: 35500000000}
    mass_kg_m: 35000
    damping_ratio: 0.02
    stiffness_factor: 2.392
  spans:
    - length_m: 32.6
      span_m: 31.5
      bearings: {start: fixed, end: sliding}
    - length_m: 32.6
      span_m: 31.5
      bearings: {start: fixed, end: sliding}
    - length_m: 32.6
      span_m: 31.5
      bearings: {start: fixed, end: sliding}
sensors:  # x_m from the fixed bearing; fibre: bottom or height above soffit, m
  - {id: "S01", span: 2, x_m: 0.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S02", span: 2, x_m: 1.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S03", span: 2, x_m: 2.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S04", span: 2, x_m: 3.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S05", span: 2, x_m: 4.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S06", span: 2, x_m: 5.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S07", span: 2, x_m: 6.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S08", span: 2, x_m: 7.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S09", span: 2, x_m: 8.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S10", span: 2, x_m: 9.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S11", span: 2, x_m: 10.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S12", span: 2, x_m: 11.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S13", span: 2, x_m: 12.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S14", span: 2, x_m: 13.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S15", span: 2, x_m: 14.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S16", span: 2, x_m: 15.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S17", span: 2, x_m: 16.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S18", span: 2, x_m: 17.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S19", span: 2, x_m: 18.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S20", span: 2, x_m: 19.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S21", span: 2, x_m: 20.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S22", span: 2, x_m: 21.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S23", span: 2, x_m: 22.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S24", span: 2, x_m: 23.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S25", span: 2, x_m: 24.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S26", span: 2, x_m: 25.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S27", span: 2, x_m: 26.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S28", span: 2, x_m: 27.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S29", span: 2, x_m: 28.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S30", span: 2, x_m: 29.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S31", span: 2, x_m: 30.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S32", span: 2, x_m: 31.3, fibre: "bottom", gauge_m: 0.1}
damage: []
mesh:
  max_element_m: 0.5
  modes: 10
traffic:
  trains:
    - {name: "CRH2", share: 0.8}
    - {name: "CRH380A", share: 0.2}
  speed_min_mps: 72
  speed_max_mps: 83
  loads:
    - {name: "normal", share: 0.6}
    - {name: "full", share: 0.2}
    - {name: "partial", share: 0.15}
    - {name: "empty", share: 0.05}
track:
  model: crts3
  contact: elastic
irregularity:
  spectrum: tbt3352
  min_wavelength_m: 2
  max_wavelength_m: 80
records:
  rate_hz: 400
  window_s: 40
  trigger_distance_m: 500
  noise_ue: 0.5
  drift_ue: 2
  offset_ue: 5
  dialect: "strainwatch-record 1"
simulation:
  step_s: 0  # 0: a quarter of the sample interval
  approach_m: 200
  modes_max_hz: 120
environment:
  enabled: false
  annual_mean_c: 14
  annual_amplitude_c: 14
  coldest_day: 20
  daily_amplitude_c: 4.5
  warmest_hour_utc: 7
  weather_sd_c: 3
  weather_correlation_days: 3
  girder_lag_h: 6
  reference_c: 15
  E_per_c: -0.002
  frozen_below_c: 0
  freeze_ramp_c: 3
  frozen_restraint: 0.31
  temperature_noise_c: 0.3
  temperature_channel_noise_c: 0.1
assessment:
  period: month
  alert_alpha_pct: 25
  watch_alpha_pct: 10
  watch_on_f1_drop: true
  beta_max_halfwidth_pct: 7.5
  calibration:
    alpha_min_pct: 5
    alpha_max_pct: 50
    alpha_step_pct: 5
    zone_length_m: 1
    fit_degree: 2
    model_sigma_pct: 0.5
fatigue:
  curves: []
  details:  # gauge on the detail, or x_m from the fixed bearing and z_m above soffit, m
    - {name: "tendon-mid", span: 2, x_m: 15.75, z_m: 0.2, E_Pa: 195000000000, curve: "EN1992-1-1:6.4N:curved-steel-ducts", gamma_M: 0, gamma_F: 0}
    - {name: "rebar-mid", span: 2, x_m: 15.75, z_m: 0.05, E_Pa: 200000000000, curve: "EN1992-1-1:6.3N:straight-bent-bars", gamma_M: 0, gamma_F: 0}
  traffic_growth: 0
  trains_per_day: 0
  damage_before: 0
  damage_watch: 0.5
  life_watch_years: 20
  life_cap_years: 1000
  gate_noise: 4
weighing:
  heavy_bogie_pct: 7
  imbalance_pct: 15
  axle_limit_kN: 0
  vehicle_limit_t: 0
  trusted_u_pct: 1
  model_u_pct: 0.15
  normalise: median_ratio
