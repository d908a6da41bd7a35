#!/bin/sh
# Builds the libFuzzer harnesses of tests/fuzz/ with clang (ASan + UBSan) into
# build-fuzz/ and runs each for a bounded time on a copy of its seed corpus (the
# committed corpus never grows here). Fails if any harness finds a crash, a hang, a
# leak or a broken contract; the input is left in build-fuzz/findings/<target>/.
#   SW_FUZZ_SECONDS   seconds per harness (default 25: the four take about 2 minutes)
#   SW_FUZZ_TARGETS   which harnesses (default: csv hdf5 yaml template)
#   SW_FUZZ_JOBS      build jobs (default: nproc)
#   SW_FUZZ_CC        the clang to build with (default: clang-14, whose libFuzzer
#                     libclang-rt-14-dev ships)
set -eu
cd "$(dirname "$0")/.."
seconds=${SW_FUZZ_SECONDS:-25}
targets=${SW_FUZZ_TARGETS:-"csv hdf5 yaml template"}
jobs=${SW_FUZZ_JOBS:-$(nproc 2>/dev/null || echo 2)}

echo "== fuzzing: clang, libFuzzer, ASan + UBSan, ${seconds} s per harness ==" >&2
CC=${SW_FUZZ_CC:-clang-14} cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSW_FUZZ=ON -DSW_WERROR=ON >/dev/null
build_targets=""
for t in $targets; do build_targets="$build_targets fuzz_$t"; done
# shellcheck disable=SC2086
cmake --build build-fuzz -j "$jobs" --target $build_targets

# record sizes: a CSV or HDF5 record of the fuzzing is a few kB (the seeds are 1-18 kB);
# configurations and templates are a few kB too
max_len() {
  case $1 in
  hdf5) echo 65536 ;;
  csv) echo 16384 ;;
  *) echo 16384 ;;
  esac
}

# symbolised stacks in a report (llvm-14)
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && [ -x /usr/bin/llvm-symbolizer-14 ]; then
  export ASAN_SYMBOLIZER_PATH=/usr/bin/llvm-symbolizer-14
fi

status=0
summary=""
for t in $targets; do
  work=build-fuzz/findings/$t
  rm -rf "$work" "build-fuzz/corpus-run/$t"
  mkdir -p "$work" "build-fuzz/corpus-run/$t"
  cp tests/fuzz/corpus/"$t"/* "build-fuzz/corpus-run/$t/"
  log=$work/fuzz.log
  echo "-- fuzz_$t" >&2
  # leaks are findings too; the system libraries' one-time allocations are not ours
  rc=0
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:symbolize=1 \
  LSAN_OPTIONS=suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ./build-fuzz/tests/fuzz/fuzz_"$t" -max_total_time="$seconds" -max_len="$(max_len "$t")" \
      -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=10 -print_final_stats=1 \
      -artifact_prefix="$work/" "build-fuzz/corpus-run/$t" > "$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  secs=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  if [ "$rc" -ne 0 ]; then
    status=1
    tail -n 60 "$log" >&2
    echo "fuzz_$t: FAILED (exit $rc); input and log in $work/" >&2
    summary="$summary
fuzz_$t: FAILED after ${runs:-?} executions (input in $work/)"
  else
    summary="$summary
fuzz_$t: ${runs:-?} executions in ${seconds} s (${secs:-?}/s), no crash"
  fi
done
echo "$summary" | sed '/^$/d'
exit $status
