#!/bin/sh
# Installs the Debian 12 packages that strainwatch needs to build, test and run
# (clang-14 with libclang-rt-14-dev, which holds libFuzzer and the sanitizer
# runtimes, and llvm-14 for llvm-symbolizer: scripts/fuzz.sh; clang-format-14 for
# the format check of scripts/test.sh; systemd for
# systemd-analyze, which tests/cli/systemd_units.sh runs on examples/systemd; file,
# which cpack -G DEB needs to find the programs whose libraries dpkg-shlibdeps lists;
# tidy and chromium (headless), which check the static site's pages: tests/cli/lib/).
# Safe to rerun: apt-get skips what is already installed. Needs root (or sudo).
set -eu

PKGS="build-essential cmake pkg-config ninja-build
  libcairo2-dev libpango1.0-dev libglib2.0-dev libosmesa6-dev libpng-dev
  libfftw3-dev libnlopt-dev libcyaml-dev libyaml-dev libsqlite3-dev libjansson-dev
  libhdf5-dev libmatio-dev liblapacke-dev liblapack-dev libblas-dev libssl-dev
  fonts-dejavu-core fonts-dejavu-extra fonts-noto-cjk gettext
  poppler-utils imagemagick sqlite3 python3 valgrind scdoc systemd file tidy chromium
  slurm-wlm munge
  clang-14 libclang-rt-14-dev llvm-14 clang-format-14"

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=""
for p in $PKGS; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -n "$missing" ]; then
  echo "setup: installing:$missing" >&2
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  # shellcheck disable=SC2086
  $SUDO apt-get install -y -qq --no-install-recommends $missing >/dev/null
else
  echo "setup: all packages present" >&2
fi
