# A bridge of examples/slurm/line.yaml: three standard 32 m prestressed-concrete box
# girders (the section of the built-in Yang Zhuang preset, see assets/presets), five
# soffit strain sensors on every span, CRH2 and CRH380A traffic. Chainage DK1217+080.
bridge:
  name: dk1217-viaduct
  joint_gap_m: 0.1
  section:
    plates:
      - {name: top slab, role: top, width_m: 12.0, thickness_m: 0.353, z_m: 2.8735, E_Pa: 3.55e10}
      - {name: webs, role: web, width_m: 1.274, thickness_m: 2.409, z_m: 1.4925, E_Pa: 3.55e10}
      - {name: bottom slab, role: bottom, width_m: 5.5, thickness_m: 0.288, z_m: 0.144, E_Pa: 3.55e10}
    mass_kg_m: 35000
    damping_ratio: 0.02
    stiffness_factor: 2.392   # until 'calibrate' (or run's assessment.baseline) updates the model
  spans:
    - {length_m: 32.6, span_m: 31.5, bearings: {start: fixed, end: sliding}}
    - {length_m: 32.6, span_m: 31.5, bearings: {start: fixed, end: sliding}}
    - {length_m: 32.6, span_m: 31.5, bearings: {start: fixed, end: sliding}}
sensors:    # x_m from each span's fixed bearing
  - {id: A1, span: 1, x_m: 4.3}
  - {id: A2, span: 1, x_m: 8.3}
  - {id: A3, span: 1, x_m: 15.75}
  - {id: A4, span: 1, x_m: 23.3}
  - {id: A5, span: 1, x_m: 27.3}
  - {id: B1, span: 2, x_m: 4.3}
  - {id: B2, span: 2, x_m: 8.3}
  - {id: B3, span: 2, x_m: 15.75}
  - {id: B4, span: 2, x_m: 23.3}
  - {id: B5, span: 2, x_m: 27.3}
  - {id: C1, span: 3, x_m: 4.3}
  - {id: C2, span: 3, x_m: 8.3}
  - {id: C3, span: 3, x_m: 15.75}
  - {id: C4, span: 3, x_m: 23.3}
  - {id: C5, span: 3, x_m: 27.3}
traffic:
  trains: [{name: CRH2, share: 0.6}, {name: CRH380A, share: 0.4}]
assessment:
  period: month
  baseline: "2026-10"   # the healthy month every later one is compared with
