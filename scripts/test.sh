#!/bin/sh
# Checks the formatting, builds strainwatch twice from scratch-or-incremental and runs
# the whole test suite: once as released (warnings are errors), once with AddressSanitizer and
# UndefinedBehaviorSanitizer; then fuzzes the input readers for a bounded time
# (scripts/fuzz.sh, SW_FUZZ_SECONDS per harness). Run scripts/setup.sh first on a new
# machine.
set -eu
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

echo "== format (clang-format, .clang-format) ==" >&2
cf=$(command -v clang-format-14 || command -v clang-format || true)
[ -n "$cf" ] || { echo "test: clang-format not found (scripts/setup.sh installs clang-format-14)" >&2; exit 1; }
# every C file of the project; a difference fails with the places named
find src tests bench -name '*.c' -o -name '*.h' | sort | xargs "$cf" --dry-run --Werror

echo "== release build (warnings as errors) ==" >&2
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSW_WERROR=ON >/dev/null
cmake --build build
ctest --test-dir build --output-on-failure -j "$jobs"

echo "== ASan + UBSan build ==" >&2
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSW_SANITIZE=ON -DSW_WERROR=ON >/dev/null
cmake --build build-asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
LSAN_OPTIONS=suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs"

echo "== fuzzing (clang, libFuzzer) ==" >&2
sh scripts/fuzz.sh

echo "== valgrind memcheck (release build, the tests that draw no OSMesa scene) ==" >&2
sh scripts/valgrind.sh build
