# bad-missing-bridge: no bridge section at all (the position of the document).
# Made from good-minimal.yaml by changing one thing; tests/cli/config_errors.sh checks
# the exit code and that stderr names FILE:LINE:COLUMN with LINE the line that ends
# in the marker "# <-- error", and holds each "expect:" fragment below.
# expect: missing required field 'bridge'
sensors:  # x_m from the fixed bearing; fibre: bottom or height above soffit, m  # <-- error
  - {id: "S01", span: 2, x_m: 4.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S02", span: 2, x_m: 15.3, fibre: "bottom", gauge_m: 0.1}
  - {id: "S03", span: 2, x_m: 27.3, fibre: "bottom", gauge_m: 0.1}
damage:  # bottom-flange modulus reduced by alpha over length_m centred at x_m
  - {span: 2, x_m: 16, length_m: 1, alpha: 0.3}
mesh:
  max_element_m: 0.5
  modes: 10
