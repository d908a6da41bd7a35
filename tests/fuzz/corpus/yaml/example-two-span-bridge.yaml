# An example configuration: a two-span railway viaduct of 24 m simply supported
# concrete box girders, instrumented on both spans, with a four-car EMU of its own
# and the CSV export of a data logger. Units: SI (m, kg, N, Pa, s) unless a key says.
bridge:
  name: example-viaduct
  joint_gap_m: 0.1
  section:
    plates:   # width_m horizontal, thickness_m vertical, z_m centroid above the soffit
      - {name: deck, role: top, width_m: 11.0, thickness_m: 0.30, z_m: 2.25, E_Pa: 3.45e10}
      - {name: webs, role: web, width_m: 1.0, thickness_m: 1.85, z_m: 1.175, E_Pa: 3.45e10}
      - {name: bottom slab, role: bottom, width_m: 5.0, thickness_m: 0.25, z_m: 0.125, E_Pa: 3.45e10}
    mass_kg_m: 26000          # girder, slab track and fittings
    damping_ratio: 0.02
    stiffness_factor: 1.0     # calibrate to the measured first frequency
  spans:
    - {length_m: 24.6, span_m: 23.5, bearings: {start: fixed, end: sliding}}
    - {length_m: 24.6, span_m: 23.5, bearings: {start: sliding, end: fixed}}
sensors:    # x_m from each span's fixed bearing
  - {id: A1, span: 1, x_m: 2.0}
  - {id: A2, span: 1, x_m: 5.0}
  - {id: A3, span: 1, x_m: 8.0}
  - {id: A4, span: 1, x_m: 11.0}
  - {id: A5, span: 1, x_m: 12.5}
  - {id: A6, span: 1, x_m: 15.5}
  - {id: A7, span: 1, x_m: 18.5}
  - {id: A8, span: 1, x_m: 21.5}
  - {id: B1, span: 2, x_m: 2.0, gauge_m: 0.5}
  - {id: B2, span: 2, x_m: 5.0, gauge_m: 0.5}
  - {id: B3, span: 2, x_m: 8.0, gauge_m: 0.5}
  - {id: B4, span: 2, x_m: 11.0, gauge_m: 0.5}
  - {id: B5, span: 2, x_m: 12.5, gauge_m: 0.5}
  - {id: B6, span: 2, x_m: 15.5, gauge_m: 0.5}
  - {id: B7, span: 2, x_m: 18.5, gauge_m: 0.5}
  - {id: B8, span: 2, x_m: 21.5, gauge_m: 0.5}
traffic:
  trains: [{name: EMU4, share: 0.7}, {name: CRH2, share: 0.3}]
  speed_min_mps: 45
  speed_max_mps: 70
records:
  rate_hz: 400
  window_s: 30
  trigger_distance_m: 300
trains:
  - name: EMU4
    source: "illustrative four-car regional EMU"
    passenger_kg: 75
    load_factors: {empty: 0, partial: 0.5, normal: 1.0, full: 2.0}
    suspensions:
      - {name: bogie, wheelset_kg: 1600, bogie_kg: 2600, bogie_pitch_kgm2: 1600, body_pitch_radius_m: 6.0,
         k1_N_m: 2.0e6, c1_Ns_m: 3.0e4, k2_N_m: 0.45e6, c2_Ns_m: 6.0e4}
    cars:
      - {length_m: 24.5, axles_m: [3.0, 5.5, 19.0, 21.5], curb_kg: 38000, seats: 60, suspension: bogie}
      - {length_m: 24.0, axles_m: [2.5, 5.0, 19.0, 21.5], curb_kg: 40000, seats: 80, suspension: bogie}
      - {length_m: 24.0, axles_m: [2.5, 5.0, 19.0, 21.5], curb_kg: 40000, seats: 80, suspension: bogie}
      - {length_m: 24.5, axles_m: [3.0, 5.5, 19.0, 21.5], curb_kg: 38000, seats: 60, suspension: bogie}
dialects:
  - name: logger-x       # the semicolon export of a data logger, decimal comma
    files: "*.dat"
    delimiter: ";"
    decimal: ","
    header_lines: 2
    unit_in_names: true
    time_column: "Zeit"
    span: 1
    keys: {start_utc: "Startzeit", train: "Zug", passage: "Ereignis", rate_hz: "Rate"}
    columns:
      - {column: "DMS1", sensor: A1}
      - {column: "DMS2", sensor: A2}
      - {column: "DMS3", sensor: A3}
      - {column: "DMS4", sensor: A4}
      - {column: "DMS5", sensor: A5}
      - {column: "DMS6", sensor: A6}
      - {column: "DMS7", sensor: A7}
      - {column: "DMS8", sensor: A8}
