#!/bin/sh
# Builds the libFuzzer harnesses of tests/fuzz/ with clang (ASan + UBSan) into
# build-fuzz/ and runs each for a bounded time on a copy of its seed corpus (the
# committed corpus never grows here). Fails if any harness finds a crash, a hang, a
# leak or a broken contract; the input is left in build-fuzz/findings/<target>/.
# One exception, reported but not failed: a fault inside libhdf5 itself on a damaged
# file (inside_lib below; README, "Fuzzing"), which strainwatch cannot prevent; for
# fuzz_mat, inside libmatio or the libhdf5 and zlib it calls.
#   SW_FUZZ_SECONDS   seconds per harness (default 20: the five, two at a time, take about a minute,
#                     and the first clang build 1.5 more on 2 cores)
#   SW_FUZZ_TARGETS   which harnesses (default: csv hdf5 yaml template mat)
#   SW_FUZZ_JOBS      build jobs (default: nproc)
#   SW_FUZZ_CC        the clang to build with (default: clang-14, whose libFuzzer
#                     libclang-rt-14-dev ships)
set -eu
cd "$(dirname "$0")/.."
seconds=${SW_FUZZ_SECONDS:-20}
targets=${SW_FUZZ_TARGETS:-"csv hdf5 yaml template mat"}
jobs=${SW_FUZZ_JOBS:-$(nproc 2>/dev/null || echo 2)}

# longest input: the seeds are 1-18 kB (records cut to a few dozen samples, the
# preset, the templates); room to grow, small enough to stay fast
max_len() {
  case $1 in
  hdf5 | mat) echo 65536 ;;
  *) echo 16384 ;;
  esac
}

# Memory limits. The HDF5 reader's largest allocation is a record at the limits of
# sw_io.h (512 MiB of strain, plus a 64 MiB chunk); libhdf5 allocates what a damaged
# file claims, up to 4 GiB at a time and two at once: one allocation above 1 GiB is
# reported with its stack (and so recognised as libhdf5's), and the resident limit
# leaves room for two just below it.
mem_limits() {
  case $1 in
  hdf5 | mat) echo "-rss_limit_mb=4096 -malloc_limit_mb=1024" ;;
  *) echo "-rss_limit_mb=2048 -malloc_limit_mb=2048" ;;
  esac
}

# libhdf5 asks for whatever size a damaged file claims (tens of GB seen): let malloc
# say no, as it would outside the sanitizer, so that the library's error path runs
# (the reader bounds its own allocations, and -malloc_limit_mb of mem_limits still
# reports any larger allocation that succeeds)
asan_extra() {
  case $1 in
  hdf5 | mat) echo ":allocator_may_return_null=1" ;;
  *) echo "" ;;
  esac
}

# symbolised stacks in a report (llvm-14)
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && [ -x /usr/bin/llvm-symbolizer-14 ]; then
  export ASAN_SYMBOLIZER_PATH=/usr/bin/llvm-symbolizer-14
fi

# Whether the leak report in log $1 is the library's own (libmatio 1.5.23 loses a byte
# or so of its bookkeeping inside Mat_VarReadInfo on some damaged v7.3 files, under its
# H5Literate callback): only direct leaks, each smaller than 64 bytes (a description
# libmatio returned and we forgot to free would be a matvar_t of some 200 bytes with
# indirect leaks of its name and dimensions), each stack in library frames ($2) down
# to the first of ours, which is the reader ($3), or to its end: libmatio has no frame
# pointers, and the fast unwinder (the slow one made fuzz_mat's mallocs time out)
# stops inside it, where our own allocations show our frames.
leak_inside_lib() {
  grep -q 'Indirect leak' "$1" && return 1
  awk -v lib="$2" -v reader="$3" '
    /^Direct leak of [0-9]+ byte/ { n++; if ($4 + 0 >= 64) big = 1; instack = 1; decided = 0; inlib = 0; next }
    instack && /^ *#[0-9]+ / {
      if (decided) next
      if ($0 ~ /in (calloc|malloc|realloc|strdup)|__interceptor/) next
      if ($0 ~ lib) { inlib++; next }
      decided = 1
      if (!(inlib > 0 && $0 ~ reader)) bad = 1
      next
    }
    instack && !/^ *#[0-9]+ / { if (!decided && inlib == 0) bad = 1; instack = 0 }
    END { exit !(n > 0 && !big && !bad) }
  ' "$1"
}

# Whether the report in log $1 of harness $2 is of a fault inside the library it
# reads with -- libhdf5 for hdf5 (the system's uninstrumented 1.10.8); for mat
# libmatio (1.5.23) and the libhdf5 and zlib it calls: every frame of the faulting
# stack, down to the first of ours, is in the library (or libc and the sanitizer
# runtime called from it); the first of ours is the reader (src/io/hdf5.c,
# src/io/mat.c) calling the library; and the memory involved, where the report names
# its allocation or release, was not allocated or freed by us (a buffer of ours that
# the library overran would show our frame there; the library reading memory it freed
# and the fuzzer reused shows the fuzzer's; a block the library allocated and freed,
# whose release shows our call of Mat_VarFree or Mat_Close as the freeing frame, as
# libmatio has no frame pointers, is the library's: libFuzzer reruns an input to look
# for leaks, and libhdf5 kept a damaged file's state from the first run, reading the
# block again). Contract failures are never the library's,
# leaks only as leak_inside_lib says. Other harnesses: never.
inside_lib() {
  case $2 in
  hdf5) lib='libhdf5' reader='/src/io/hdf5\.c:' release='' ;;
  mat) lib='libmatio|libhdf5|libz\.so' reader='/src/io/mat\.c:' release='Mat_VarFree|Mat_Close' ;;
  *) return 1 ;;
  esac
  grep -q 'contract broken\|runtime error' "$1" && return 1
  if grep -q 'LeakSanitizer' "$1"; then
    leak_inside_lib "$1" "$lib" "$reader"
    return
  fi
  awk -v lib="$lib" -v reader="$reader" -v release="$release" -v self="fuzz_$2\\\\+0x" '
    /ERROR: (AddressSanitizer|libFuzzer)/ { err = 1 }
    !err { next }
    /^ *#[0-9]+ / {
      if (!instack) { nstack++; instack = 1; decided = 0 }
      if (decided) next
      runtime = ($0 ~ self || $0 ~ /libc\.so|\/sysdeps\/|\/csu\/|fuzzer::|__sanitizer|__asan|__interceptor/) && $0 !~ /\/src\//
      if (runtime) next
      if ($0 ~ lib) { inlib++; next }
      decided = 1
      if (nstack == 1) { ok = inlib > 0 && $0 ~ reader }
      else if (inlib == 0 && $0 ~ /\/src\// && !(release != "" && $0 ~ reader && calls_release($0))) ok = 0
      next
    }
    # whether the source line of frame f (".../src/io/mat.c:791:5") calls the
    # library'"'"'s release: the library has no frame pointers, so a block it frees shows
    # our call of its free as the freeing frame
    function calls_release(f,    m, path, n, i, l) {
      if (!match(f, /\/[^ ]*\/src\/[^ :]*:[0-9]+/)) return 0
      m = substr(f, RSTART, RLENGTH)
      path = m; sub(/:[0-9]+$/, "", path)
      n = m; sub(/^.*:/, "", n)
      i = 0
      while ((getline l < path) > 0)
        if (++i == n + 0) { close(path); return l ~ release }
      close(path)
      return 0
    }
    { if (instack) { instack = 0; inlib = 0 } }
    END { exit !(err && ok) }
  ' "$1"
}

# --one TARGET: one harness for $seconds, its summary line into
# build-fuzz/findings/TARGET.summary (for the xargs below, which runs two at a time)
if [ "${1:-}" = --one ]; then
  t=$2
  status=0
  work=build-fuzz/findings/$t
  corpus=build-fuzz/corpus-run/$t
  rm -rf "$work" "$corpus"
  mkdir -p "$work" "$corpus"
  cp tests/fuzz/corpus/"$t"/* "$corpus/"
  echo "-- fuzz_$t" >&2
  start=$(date +%s)
  left=$seconds
  runs=0
  known=0
  result="no crash"
  n=0
  # a fault inside the library (see inside_lib) is kept and the fuzzing goes on for
  # the rest of the time; anything else fails the run
  while [ "$left" -gt 0 ]; do
    n=$((n + 1))
    log=$work/fuzz-$n.log
    rc=0
    # leaks are findings too; the system libraries' one-time allocations are not ours
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:symbolize=1$(asan_extra "$t") \
    LSAN_OPTIONS=suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      ./build-fuzz/tests/fuzz/fuzz_"$t" -max_total_time="$left" -max_len="$(max_len "$t")" \
        $(mem_limits "$t") -timeout=10 -print_final_stats=1 \
        -artifact_prefix="$work/" "$corpus" > "$log" 2>&1 || rc=$?
    r=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    runs=$((runs + ${r:-0}))
    [ "$rc" -eq 0 ] && break
    unit=$(sed -n 's/.*Test unit written to //p' "$log" | tail -n 1)
    # the library's wild read can land in a block of ours that an earlier input
    # freed, and the report then names our memory: such a unit is run once alone, and
    # is the library's fault only if that lone run's report is
    if ! inside_lib "$log" "$t" && [ -n "$unit" ] && grep -q 'freed by thread\|allocated by thread' "$log"; then
      ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:symbolize=1$(asan_extra "$t") \
      LSAN_OPTIONS=suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0 \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        ./build-fuzz/tests/fuzz/fuzz_"$t" $(mem_limits "$t") -timeout=10 "$unit" > "$log.alone" 2>&1 || true
      inside_lib "$log.alone" "$t" && log=$log.alone
    fi
    if inside_lib "$log" "$t"; then
      known=$((known + 1))
      case $t in hdf5) libname=libhdf5 ;; *) libname="libmatio (or the libhdf5 or zlib it calls)" ;; esac
      echo "fuzz_$t: a fault inside $libname, not in strainwatch (kept: ${unit:-?}, $log):" >&2
      grep -m 1 'ERROR:' "$log" >&2 || true
      result="no crash of ours; $known fault(s) inside $libname kept in $work/"
    else
      status=1
      tail -n 60 "$log" >&2
      echo "fuzz_$t: FAILED (exit $rc); input ${unit:-?}, log $log" >&2
      result="FAILED: input ${unit:-?}"
      break
    fi
    left=$((seconds - ($(date +%s) - start)))
  done

  echo "fuzz_$t: $runs executions in $(($(date +%s) - start)) s, $result" > "build-fuzz/findings/$t.summary"
  exit 0
fi

echo "== fuzzing: clang, libFuzzer, ASan + UBSan, ${seconds} s per harness ==" >&2
CC=${SW_FUZZ_CC:-clang-14} cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSW_FUZZ=ON -DSW_WERROR=ON >/dev/null
build_targets=""
for t in $targets; do build_targets="$build_targets fuzz_$t"; done
# shellcheck disable=SC2086
cmake --build build-fuzz -j "$jobs" --target $build_targets

# the harnesses two at a time (each is one process; SW_FUZZ_PARALLEL): the stage takes
# about half the sum of their times
# shellcheck disable=SC2086 # one target a line
for t in $targets; do rm -f "build-fuzz/findings/$t.summary"; done
mkdir -p build-fuzz/findings
printf '%s\n' $targets | SW_FUZZ_SECONDS=$seconds xargs -P "${SW_FUZZ_PARALLEL:-$jobs}" -n 1 sh "$0" --one
status=0
n_failed=0
for t in $targets; do
  line=$(cat "build-fuzz/findings/$t.summary" 2> /dev/null || echo "fuzz_$t: FAILED: not run")
  echo "$line"
  case $line in *FAILED*) status=1 n_failed=$((n_failed + 1)) ;; esac
done
n_all=$(echo "$targets" | wc -w)
echo "fuzz: $((n_all - n_failed)) passed, $n_failed failed"
exit $status
