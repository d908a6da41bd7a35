# bad-notify-mail-to: a recipient that is no address
# Made from good-minimal.yaml by adding a notify section with one thing wrong;
# tests/cli/config_errors.sh checks the exit code and that stderr names
# FILE:LINE:COLUMN with LINE the line that ends in the marker "# <-- error", and
# holds each "expect:" fragment below.
# expect: notify.mail.to[2]
# expect: 'duty.example.org' is not an e-mail address, expected name@host
bridge:
  name: "test-bridge"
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
sensors:  # x_m from the fixed bearing; fibre: bottom or height above soffit, m
  - {id: "S01", span: 2, x_m: 4.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S02", span: 2, x_m: 15.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S03", span: 2, x_m: 27.3, fibre: "bottom", gauge_m: 0.1}
damage:  # bottom-flange modulus reduced by alpha over length_m centred at x_m
  - {span: 2, x_m: 16, length_m: 1, alpha: 0.3}
mesh:
  max_element_m: 0.5
  modes: 10
notify:
  mail:
    to: [bridges@example.org, "duty.example.org"]  # <-- error
