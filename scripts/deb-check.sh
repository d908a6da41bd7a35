#!/bin/sh
# Builds the Debian package and installs it in a bare Debian 12, as a department
# would: a Release build in a fresh folder (prefix /usr, cpack -G DEB), then in a
# chroot made by `debootstrap --variant=minbase bookworm` (no compiler, no libraries,
# nothing of this machine) `apt-get install ./strainwatch_*.deb`, with apt taking the
# dependencies from the mirror. There, in an empty folder, `strainwatch demo` from
# PATH must write its reports, `--version` and `report --help` must work, a report
# with the installed zh-CN template must be set in Noto Sans CJK, `man strainwatch`
# must show the manual page, and once systemd is installed there the package's
# postinst must make the strainwatch user, leaving the timer disabled.
#
# Usage, as root, from anywhere in the checkout:  sh scripts/deb-check.sh
# The base system is made once (a few minutes) and kept in $DEB_CHECK_DIR (default:
# strainwatch-deb-check beside the system's temporary files); every run starts from
# a fresh copy of it. DEB_CHECK_BASE_FROM=DIR: take a ready minbase bookworm tree
# (one with /bin/bash) as the base instead of running debootstrap; DIR is only read.
# Logs: $DEB_CHECK_DIR/*.log. Prints a line per check with its time; exit 0 only when
# every check passes.
set -u
proj=$(cd "$(dirname "$0")/.." && pwd)
[ "$(id -u)" = 0 ] || { echo "deb-check: needs root (debootstrap, chroot, mount)"; exit 2; }
DIR=${DEB_CHECK_DIR:-$(dirname "$(mktemp -u)")/strainwatch-deb-check}
mkdir -p "$DIR" || exit 2
base=$DIR/base root=$DIR/root
W=$(mktemp -d)
fails=0
t_all=$(date +%s)

unmount() {
  for m in dev/pts dev proc; do umount "$root/$m" 2> /dev/null; done
  umount -R "$root/sys" 2> /dev/null
}
cleanup() {
  unmount
  rm -rf "$W"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

t0=0
start() { t0=$(date +%s); }
# result OK|FAIL WHAT [DETAIL]: the line of one check with its time
result() {
  printf '%-4s %-70s %4d s\n' "$1" "$2" "$(($(date +%s) - t0))"
  [ "$1" = ok ] || fails=$((fails + 1))
  if [ $# -gt 2 ] && [ -n "$3" ]; then printf '%s\n' "$3" | sed 's/^/     | /'; fi
}
# inside CMD: runs CMD with sh in the chroot, a clean environment
inside() {
  chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    TERM=dumb LANG=C.UTF-8 DEBIAN_FRONTEND=noninteractive /bin/sh -c "$1"
}

# ---- 1. the package ----
start
for t in cmake ninja cpack dpkg-shlibdeps file scdoc; do
  command -v "$t" > /dev/null || { result FAIL "build tools: $t missing (sh scripts/setup.sh)"; exit 1; }
done
log=$DIR/build.log
if cmake -S "$proj" -B "$W/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSW_WERROR=OFF \
  -DCMAKE_INSTALL_PREFIX=/usr > "$log" 2>&1 &&
  cmake --build "$W/build" --target strainwatch man >> "$log" 2>&1 &&
  (cd "$W/build" && cpack -G DEB) >> "$log" 2>&1; then
  deb=$(ls "$W/build"/strainwatch_*.deb 2> /dev/null | head -n 1)
fi
if [ -n "${deb:-}" ]; then
  cp "$deb" "$DIR/" && result ok "package built: $(basename "$deb") ($(wc -c < "$deb") bytes)"
else
  result FAIL "package built (see $log)" "$(tail -n 8 "$log")"
  exit 1
fi

# ---- 2. the bare Debian 12, once ----
start
if [ ! -x "$base/bin/bash" ]; then
  rm -rf "$base"
  if [ -n "${DEB_CHECK_BASE_FROM:-}" ] && [ -x "$DEB_CHECK_BASE_FROM/bin/bash" ]; then
    cp -a "$DEB_CHECK_BASE_FROM" "$base" || { result FAIL "base system copied from $DEB_CHECK_BASE_FROM"; exit 1; }
    how="copied from $DEB_CHECK_BASE_FROM"
  else
    if ! command -v debootstrap > /dev/null; then
      apt-get update -qq > /dev/null 2>&1
      apt-get install -y -qq debootstrap > /dev/null 2>&1 || { result FAIL "base system: cannot install debootstrap"; exit 1; }
    fi
    mirror=$(apt-cache policy 2> /dev/null | awk '$2 ~ /^https?:/ && $3 ~ /^bookworm\// {print $2; exit}')
    [ -n "$mirror" ] || { result FAIL "base system: no bookworm package source in apt-cache policy"; exit 1; }
    if ! debootstrap --variant=minbase bookworm "$base" "$mirror" > "$DIR/debootstrap.log" 2>&1; then
      result FAIL "base system: debootstrap failed (see $DIR/debootstrap.log)" "$(tail -n 5 "$DIR/debootstrap.log")"
      rm -rf "$base"
      exit 1
    fi
    how="debootstrap --variant=minbase bookworm $mirror"
  fi
else
  how="kept in $base"
fi
result ok "base system ($how)"

# ---- 3. a fresh copy with the package installed by apt ----
start
unmount
if grep -qs " $root/" /proc/mounts; then
  result FAIL "fresh root: something is still mounted under $root, not removing it"
  exit 1
fi
rm -rf --one-file-system "$root" && cp -a "$base" "$root" || { result FAIL "fresh root: copy of $base"; exit 1; }
mkdir -p "$root/srv/deb" && cp "$deb" "$root/srv/deb/"
cp /etc/resolv.conf "$root/etc/resolv.conf" 2> /dev/null
mount --bind /dev "$root/dev" && mount --bind /dev/pts "$root/dev/pts" &&
  mount -t proc proc "$root/proc" && mount --rbind /sys "$root/sys" && mount --make-rslave "$root/sys" ||
  { result FAIL "fresh root: mounting /dev, /proc, /sys"; exit 1; }
result ok "fresh root from the base"

start
log=$DIR/install.log
if inside "apt-get update && apt-get install -y /srv/deb/$(basename "$deb")" > "$log" 2>&1 &&
  [ -x "$root/usr/bin/strainwatch" ]; then
  result ok "apt-get install ./$(basename "$deb") ($(grep -c '^Setting up ' "$log") packages set up)"
else
  result FAIL "apt-get install ./$(basename "$deb") (see $log)" "$(tail -n 8 "$log")"
  exit 1
fi

# ---- 4. the program as a user finds it ----
start
ver=$(sed -n 's/^project(strainwatch VERSION \([0-9][0-9.]*\).*/\1/p' "$proj/CMakeLists.txt")
out=$(inside "cd / && strainwatch --version" 2>&1)
if [ "$out" = "strainwatch $ver" ]; then result ok "strainwatch --version: $out"; else
  result FAIL "strainwatch --version: expected 'strainwatch $ver'" "$out"; fi

start
out=$(inside "cd / && strainwatch report --help && strainwatch run --help && strainwatch config show" 2>&1)
rc=$?
if [ $rc = 0 ] && printf '%s' "$out" | grep -q "usage: strainwatch report"; then
  result ok "strainwatch report --help, run --help, config show"
else result FAIL "strainwatch report --help, run --help, config show: exit $rc" "$(printf '%s' "$out" | tail -n 5)"; fi

start
log=$DIR/demo.log
inside "d=\$(mktemp -d /srv/demo.XXXXXX) && cd \$d && echo \$d > /srv/demo-dir && strainwatch demo" \
  > "$DIR/demo.out" 2> "$log"
rc=$?
d=$(cat "$root/srv/demo-dir" 2> /dev/null)
why=""
[ $rc = 0 ] || why="exit $rc; $(tail -n 5 "$log")"
n=0
while read -r p; do
  case $p in /*) ;; *) p=$d/$p ;; esac
  n=$((n + 1))
  [ -d "$root$p" ] || why="$why; printed $p, which does not exist"
  [ "$(head -c 5 "$root$p/report.pdf" 2> /dev/null)" = "%PDF-" ] || why="$why; no PDF $p/report.pdf"
done < "$DIR/demo.out"
[ $n = 2 ] || why="$why; printed $n report folders, expected 2"
pdfs=$(find "$root$d" -name '*.pdf' 2> /dev/null | wc -l)
for f in $(find "$root$d" -name '*.pdf' 2> /dev/null); do
  [ "$(head -c 5 "$f")" = "%PDF-" ] || why="$why; $f does not start with %PDF"
done
[ "$pdfs" -gt 2 ] || why="$why; only $pdfs PDF files"
grep -aq "BaseFont /[A-Z]*+DejaVuSans" "$root$d/strainwatch-demo/reports/yang-zhuang/span-2/2026-11/report.pdf" ||
  why="$why; report.pdf not set in DejaVu Sans"
if [ -z "$why" ]; then result ok "strainwatch demo in an empty folder: $n report folders, $pdfs PDF files"; else
  result FAIL "strainwatch demo in an empty folder (see $log)" "${why#; }"; fi

start
log=$DIR/report-zh.log
a=$d/strainwatch-demo/archive.db
inside "cd $d && strainwatch report -a $a --period 2026-11 --span 2 -o zh \
  --template /usr/share/strainwatch/templates/zh-CN.tmpl" > "$log" 2>&1
rc=$?
zh=$(find "$root$d/zh" -name report.pdf 2> /dev/null | head -n 1)
if [ $rc = 0 ] && [ -n "$zh" ] && [ "$(head -c 5 "$zh")" = "%PDF-" ] && grep -aq "BaseFont /[A-Z]*+NotoSansCJK" "$zh"; then
  result ok "report --template /usr/share/strainwatch/templates/zh-CN.tmpl: Noto Sans CJK"
else
  result FAIL "report --template /usr/share/strainwatch/templates/zh-CN.tmpl: exit $rc (see $log)" \
    "$( [ -n "$zh" ] && ! grep -aq NotoSansCJK "$zh" && echo "report.pdf has no Noto Sans CJK font"; tail -n 3 "$log")"
fi

start
log=$DIR/man.log
inside "apt-get install -y man-db" > "$log" 2>&1 || true
out=$(inside "man -P cat strainwatch" 2>&1)
rc=$?
if [ $rc = 0 ] && printf '%s' "$out" | grep -q "strainwatch"; then result ok "man strainwatch"; else
  result FAIL "man strainwatch: exit $rc: no manual page in the package" \
    "$(printf '%s' "$out" | head -n 2)"; fi

# optional: the units as installed, verified by the host's systemd-analyze (the
# chroot has no systemd) with ExecStart pointing at the chroot's program
start
u=$root/usr/lib/systemd/system
if command -v systemd-analyze > /dev/null; then
  mkdir -p "$W/units"
  sed "s#^ExecStart=/usr/bin/strainwatch #ExecStart=$root/usr/bin/strainwatch #" "$u/strainwatch-nightly.service" \
    > "$W/units/strainwatch-nightly.service" && cp "$u/strainwatch-nightly.timer" "$W/units/"
  out=$(systemd-analyze verify "$W/units/strainwatch-nightly.service" "$W/units/strainwatch-nightly.timer" 2>&1)
  rc=$?
  if [ $rc = 0 ] && [ -z "$out" ] && grep -q "^ExecStart=/usr/bin/strainwatch " "$u/strainwatch-nightly.service"; then
    result ok "systemd-analyze verify of the installed units (on the host)"
  else
    result FAIL "systemd-analyze verify of the installed units (on the host): exit $rc" "$out"
  fi
else
  result ok "systemd-analyze verify of the installed units: skipped, no systemd-analyze on the host"
fi

# the postinst on a machine with systemd: the strainwatch user of sysusers.d, and
# the units as installed verified by the chroot's own systemd-analyze
start
log=$DIR/systemd.log
inside "apt-get install -y systemd && apt-get install -y --reinstall /srv/deb/$(basename "$deb") &&
  getent passwd strainwatch && systemd-analyze verify /usr/lib/systemd/system/strainwatch-nightly.service \
  /usr/lib/systemd/system/strainwatch-nightly.timer && ! systemctl is-enabled strainwatch-nightly.timer" > "$log" 2>&1
rc=$?
if [ $rc = 0 ] && grep -q "^strainwatch:x:" "$log" && grep -qx disabled "$log"; then
  result ok "with systemd: postinst makes the strainwatch user, units verify, timer disabled"
else
  result FAIL "with systemd: postinst makes the strainwatch user, units verify, timer disabled (see $log)" \
    "$(tail -n 5 "$log")"
fi

echo "deb-check: $fails check(s) failed, $(($(date +%s) - t_all)) s in all; logs in $DIR"
[ $fails = 0 ]
