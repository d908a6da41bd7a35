#!/bin/sh
# Runs the unit tests that draw no OSMesa scene under valgrind memcheck, on the release
# build (scripts/test.sh calls it after the sanitizer stage): any invalid read or write,
# use of an uninitialised value, bad free or leak fails the stage. The suppressions in
# tests/valgrind.supp cover one-time allocations of system libraries only.
# Usage: sh scripts/valgrind.sh [BUILD_DIR]   (default build; it must be built)
set -eu
cd "$(dirname "$0")/.."
# --one TEST: memcheck over one test program, its log and status kept in $logs (for
# the xargs below, which exports build, supp and logs)
if [ "${1:-}" = --one ]; then
  t=$2
  t0=$(date +%s)
  if [ ! -x "$build/tests/$t" ]; then
    echo "not built" > "$logs/$t.status"
  elif (cd "$build/tests" && valgrind -q --error-exitcode=1 --leak-check=full --suppressions="$supp" "./$t") \
    > "$logs/$t.log" 2>&1; then
    echo "clean ($(($(date +%s) - t0)) s)" > "$logs/$t.status"
  else
    echo "FAILED ($(($(date +%s) - t0)) s)" > "$logs/$t.status"
  fi
  exit 0
fi
build=${1:-build}
command -v valgrind > /dev/null || { echo "valgrind.sh: valgrind not installed (scripts/setup.sh installs it)" >&2; exit 1; }

# Left out: test_render (OSMesa: llvmpipe's JIT and its threads, the module the stage
# excludes) and test_pipeline (simulation, ingest and calibration end to end: minutes
# under memcheck; it runs under the sanitizers like the command-line tests). The eight slowest programs run in their reduced mode (SW_VALGRIND=1, see
# tests/check.h: the same code paths and checks on a smaller problem; each says what
# it reduces): test_calibrate (4 of 32 sensors), test_locate (6-passage periods, two
# of the four cases), test_archive (1500 passages through the crash writers),
# test_sim, test_model, test_features, test_deflection and test_unknown_train (the 80 m/s
# statistics over eight more seeds left out). Their full problems run
# under AddressSanitizer and UndefinedBehaviorSanitizer in scripts/test.sh.
# test_plot (Cairo and Pango, no OSMesa) is in: about two minutes, beside the others.
# Longest first: xargs starts them in this order, two at a time.
TESTS=${SW_VALGRIND_TESTS:-"test_plot test_model test_model_conditions test_environment test_locate test_sim test_features test_calibrate test_deflection
  test_archive test_signal test_hdf5 test_mat test_template test_core test_config test_degree test_codes test_frequency
  test_match test_condition test_stored test_dialect test_unknown_train test_trains test_temperature test_modeshape test_bare_export test_rainflow test_fatigue
  test_health test_faultclass test_notify"}

export SW_VALGRIND=1 # the reduced mode of the slow test programs
export SW_TEST_DATA="$(pwd)/tests/data"
export FONTCONFIG_FILE="$(pwd)/tests/fonts.conf" # the fonts ctest gives the tests
export SW_BIN="$(pwd)/$build/strainwatch"
supp="$(pwd)/tests/valgrind.supp"
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
# two at a time, longest first: the stage takes about as long as its longest test
export build supp logs
start=$(date +%s)
# shellcheck disable=SC2086 # one test name a line
printf '%s\n' $TESTS | xargs -P "${SW_VALGRIND_JOBS:-2}" -n 1 sh "$(pwd)/scripts/valgrind.sh" --one
failed=""
for t in $TESTS; do
  st=$(cat "$logs/$t.status" 2> /dev/null || echo "not run")
  echo "valgrind: $t $st" >&2
  case $st in
  clean*) ;;
  *)
    grep '^==' "$logs/$t.log" 2> /dev/null | head -60 >&2
    failed="$failed $t"
    ;;
  esac
done
echo "valgrind: $(echo $TESTS | wc -w) test programs in $(($(date +%s) - start)) s${failed:+, failed:$failed}" >&2
[ -z "$failed" ]
