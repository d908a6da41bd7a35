#!/bin/sh
# The systemd units of examples/systemd: systemd-analyze verify accepts the service
# and the timer without a word (it only warns about an unknown key or a bad value, so
# any output is a failure), with the service's /usr/bin/strainwatch replaced by the
# built BIN; systemd-sysusers accepts strainwatch.conf (dry run in a scratch root);
# the service runs the nightly command of examples/nightly and the timer fires at
# 02:30. systemd-analyze comes from the systemd package (scripts/setup.sh).
# Usage: sh systemd_units.sh BIN DATADIR
BIN=$1
DATA=$2
. "$(dirname "$0")/lib/harness.sh"
U=$(cd "$DATA/../../examples/systemd" && pwd)
if ! command -v systemd-analyze > /dev/null; then
  bad "systemd-analyze not found: install the systemd package (scripts/setup.sh)"
  finish
  exit 1
fi
case $BIN in /*) ;; *) BIN=$(pwd)/$BIN ;; esac

# the units as the package installs them, but running the built program
mkdir -p "$T/units"
sed "s#/usr/bin/strainwatch #$BIN #" "$U/strainwatch-nightly.service" > "$T/units/strainwatch-nightly.service"
cp "$U/strainwatch-nightly.timer" "$T/units/"
check 'grep -q "^ExecStart=$BIN " "$T/units/strainwatch-nightly.service"' "the service's ExecStart runs /usr/bin/strainwatch"
# systemd-analyze verify needs no running systemd; it reads the units given
(cd "$T/units" && systemd-analyze verify "$T/units/strainwatch-nightly.service" "$T/units/strainwatch-nightly.timer") \
  > "$T/out" 2> "$T/err"
rc=$?
check '[ $rc -eq 0 ]' "systemd-analyze verify: exit $rc: $(head -c 600 "$T/err")"
check '[ ! -s "$T/err" ] && [ ! -s "$T/out" ]' "systemd-analyze verify says nothing: $(cat "$T/err" "$T/out" | head -c 600)"

# the user of User= comes from strainwatch.conf
mkdir -p "$T/root"
systemd-sysusers --dry-run --root="$T/root" "$U/strainwatch.conf" > "$T/out" 2> "$T/err"
rc=$?
check '[ $rc -eq 0 ] && grep -q "Creating user .strainwatch" "$T/out" "$T/err"' \
  "systemd-sysusers accepts strainwatch.conf: exit $rc: $(head -c 400 "$T/err")"
check 'grep -qx "User=strainwatch" "$U/strainwatch-nightly.service"' "the service runs as the user of strainwatch.conf"

# what the units say: the nightly command, its state under /var/lib, the schedule
svc=$U/strainwatch-nightly.service
check 'grep -qx "ExecStart=/usr/bin/strainwatch --progress=never run -c /etc/strainwatch/bridge.yaml -a /var/lib/strainwatch/archive.db --inbox /var/lib/strainwatch/inbox -o /var/lib/strainwatch/reports" "$svc"' \
  "ExecStart is the nightly command"
check 'grep -qx "Type=oneshot" "$svc" && grep -qx "ProtectSystem=strict" "$svc" && grep -qx "NoNewPrivileges=yes" "$svc"' \
  "a hardened oneshot"
check 'grep -q "^StateDirectory=strainwatch strainwatch/inbox strainwatch/reports$" "$svc"' \
  "the archive, inbox and reports under the state directory"
check '! grep -q "^SuccessExitStatus" "$svc"' "exit 1 (records rejected, spans uncalibrated) is a failure"
check '! grep -qiE "^(StandardOutput|StandardError)=(file|append)" "$svc"' "logs to the journal only"
tim=$U/strainwatch-nightly.timer
check 'grep -qx "OnCalendar=\*-\*-\* 02:30:00" "$tim" && grep -qx "Persistent=true" "$tim"' "the timer: 02:30, persistent"
check 'grep -qx "WantedBy=timers.target" "$tim"' "the timer can be enabled"
finish
