#!/bin/sh
# The Debian package as cpack builds it from this build directory: its name, the
# files a department's IT expects where the FHS puts them (the program, the manual
# page, the bash completion, the nightly units and their user, the templates, the
# documentation with the examples), the dependencies (the linked libraries through
# dpkg-shlibdeps and the fonts the figures need), the maintainer scripts, and the
# packaged program itself running. Installing it on a bare Debian 12 is
# scripts/deb-check.sh (a chroot and the mirror; not part of the test suite).
# The sanitizer build skips it (its program links the sanitizer runtimes).
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
if [ "${SW_QUICK:-0}" = 1 ]; then echo "skipped: the package test runs in the release build"; exit 0; fi
B=$(cd "$(dirname "$BIN")" && pwd)
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
for p in cpack dpkg-deb dpkg-shlibdeps file objdump; do
  command -v "$p" > /dev/null || { bad "$p not installed (scripts/setup.sh installs build-essential, cmake, file)"; finish; exit 1; }
done
ver=$(sed -n 's/^project(strainwatch VERSION \([0-9][0-9.]*\).*/\1/p' "$ROOT/CMakeLists.txt")
arch=$(dpkg --print-architecture)
deb="$T/strainwatch_${ver}_${arch}.deb"

# the package, built into the scratch folder (cpack's own staging too)
(cd "$B" && cpack -G DEB -B "$T" > "$T/cpack.log" 2>&1)
check '[ -f "$deb" ]' "cpack -G DEB writes strainwatch_${ver}_${arch}.deb ($(tail -n 3 "$T/cpack.log" | tr "\n" " "))"
[ -f "$deb" ] || { finish; exit 1; }

f() { dpkg-deb -f "$deb" "$1"; }
check '[ "$(f Package)" = strainwatch ] && [ "$(f Version)" = "$ver" ] && [ "$(f Architecture)" = "$arch" ]' \
  "control: Package strainwatch, Version $ver, Architecture $arch (got $(f Package) $(f Version) $(f Architecture))"
check '[ "$(f Section)" = science ]' "control: Section science (got '$(f Section)')"

# Depends: every library the program links, as dpkg-shlibdeps names them, and the fonts
dep=$(f Depends)
for lib in libc6 libcairo2 libpango-1.0-0 libpangocairo-1.0-0 libosmesa6 libpng16-16 libfftw3-double3 \
  libnlopt0 libcyaml1 libyaml-0-2 libsqlite3-0 libjansson4 libhdf5-103-1 liblapacke libglib2.0-0 libssl3; do
  check 'echo "$dep" | tr "," "\n" | grep -q "^ *$lib\( \|$\)"' "Depends names $lib (dpkg-shlibdeps): $dep"
done
for font in fonts-dejavu-core fonts-dejavu-extra fonts-noto-cjk; do
  check 'echo "$dep" | tr "," "\n" | grep -q "^ *$font$"' "Depends names $font (the figures' and templates' fonts): $dep"
done
# every shared library the packaged program needs is one the Depends line brings
dpkg-deb -x "$deb" "$T/x"
missing=""
for so in $(objdump -p "$T/x/usr/bin/strainwatch" 2> /dev/null | awk '$1 == "NEEDED" {print $2}'); do
  path=$(ldconfig -p | awk -v s="$so" '$1 == s {print $NF; exit}')
  pkg=$(dpkg -S "$(readlink -f "$path")" 2> /dev/null | head -n 1 | cut -d: -f1)
  [ -n "$pkg" ] || pkg=$(dpkg -S "$path" 2> /dev/null | head -n 1 | cut -d: -f1)
  echo "$dep" | tr "," "\n" | grep -q "^ *$pkg\( \|$\)" || missing="$missing $so($pkg)"
done
check '[ -z "$missing" ]' "every NEEDED library's package is in Depends; not:$missing"

# the files, where the FHS puts them
list=$(dpkg-deb -c "$deb" | awk '{print $6}')
for p in ./usr/bin/strainwatch ./usr/share/man/man1/strainwatch.1 \
  ./usr/share/bash-completion/completions/strainwatch \
  ./usr/lib/systemd/system/strainwatch-nightly.service ./usr/lib/systemd/system/strainwatch-nightly.timer \
  ./usr/lib/sysusers.d/strainwatch.conf \
  ./usr/share/strainwatch/templates/default-en.tmpl ./usr/share/strainwatch/templates/zh-CN.tmpl \
  ./usr/share/doc/strainwatch/README.md ./usr/share/doc/strainwatch/examples/README.md \
  ./usr/share/doc/strainwatch/examples/two-span-bridge.yaml ./usr/share/doc/strainwatch/examples/nightly/crontab \
  ./usr/share/locale/zh_CN/LC_MESSAGES/strainwatch.mo; do
  check 'echo "$list" | grep -qx "$p"' "the package holds $p"
done
check '! echo "$list" | grep -v "^\./usr/" | grep -q "[^/]$"' \
  "every file below /usr: $(echo "$list" | grep -v '^\./usr/' | grep '[^/]$' | tr '\n' ' ')"
check '! echo "$list" | grep -q "/usr/local/"' "nothing below /usr/local"
check 'grep -q "^ExecStart=/usr/bin/strainwatch " "$T/x/usr/lib/systemd/system/strainwatch-nightly.service"' \
  "the packaged service runs /usr/bin/strainwatch"
check 'cmp -s "$T/x/usr/share/strainwatch/templates/default-en.tmpl" "$ROOT/templates/default-en.tmpl"' \
  "the packaged default template is the repository's"

# the maintainer scripts: the user made, the timer never enabled by the package
dpkg-deb -e "$deb" "$T/ctl"
check '[ -x "$T/ctl/postinst" ] && grep -q "systemd-sysusers" "$T/ctl/postinst"' "postinst applies the sysusers.d user"
check '! grep -Eq "systemctl +(--[a-z-]+ +)*enable|deb-systemd-helper +enable" "$T/ctl/postinst"' \
  "postinst does not enable the timer"
for s in postinst prerm postrm; do
  [ -f "$T/ctl/$s" ] && check 'sh -n "$T/ctl/$s"' "$s is valid sh"
done

# the packaged program runs (on this machine's libraries) and finds its built-in data
out=$("$T/x/usr/bin/strainwatch" --version 2>&1)
check '[ "$out" = "strainwatch $ver" ]' "the packaged program: --version says 'strainwatch $ver' (got '$out')"
check '(cd / && "$T/x/usr/bin/strainwatch" config show > "$T/cfg.yaml") && grep -q "yang-zhuang" "$T/cfg.yaml"' \
  "the packaged program prints the built-in preset from any folder"
check '! objdump -h "$T/x/usr/bin/strainwatch" | grep -q "\.debug_info"' "the packaged program is stripped"
# its messages in Chinese from the packaged catalogue (share/locale beside bin/), as
# the build tree's program from the build's: the same words, the same exit code
"$T/x/usr/bin/strainwatch" --no-such-option > /dev/null 2> "$T/en.err"
en=$?
LANGUAGE=zh_CN LC_ALL=C.UTF-8 "$T/x/usr/bin/strainwatch" --no-such-option > /dev/null 2> "$T/zh.err"
zh=$?
LANGUAGE=zh_CN LC_ALL=C.UTF-8 "$BIN" --no-such-option > /dev/null 2> "$T/zh-build.err"
check '[ $en -eq 64 ] && [ $zh -eq 64 ] && ! cmp -s "$T/en.err" "$T/zh.err" && cmp -s "$T/zh.err" "$T/zh-build.err"' \
  "the packaged program's messages follow LANGUAGE from its packaged catalogue (exit $en and $zh: $(head -c 200 "$T/zh.err"))"
finish
