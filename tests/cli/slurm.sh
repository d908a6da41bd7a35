#!/bin/sh
# The Slurm example on a real (one-node, loopback) Slurm: munged, slurmctld and
# slurmd started here in the foreground, examples/slurm/submit.sh run over a
# generated line of 3 bridges x 3 spans, and the reports and overviews it writes
# compared byte for byte with a single-process 'run --line' of the same line. The
# daemons started here, and only those, are stopped by their process ids.
# Needs slurm-wlm and munge (scripts/setup.sh) and root (slurmd); the sanitizer
# build skips it (its end-to-end path is covered by line.sh there).
BIN=$1
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
. "$(dirname "$0")/lib/harness.sh"
if [ "${SW_QUICK:-0}" = 1 ]; then echo "skipped: the Slurm test runs in the release build"; exit 0; fi
for p in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$p" > /dev/null || { bad "$p not installed (scripts/setup.sh installs slurm-wlm and munge)"; finish; exit 1; }
done
[ "$(id -u)" -eq 0 ] || { bad "slurmd needs root here"; finish; exit 1; }
export SOURCE_DATE_EPOCH=1765000000
t0=$(date +%s)
NB=3
NS=3
P=4
make_line "$T/l" $NB $NS
simulate_line "$T/l" "$T/in" $NB $P
check '[ $? -eq 0 ]' "a line of 3 bridges x 3 spans simulated"

# ---- the daemons: ports free on loopback, state in $T, all in the foreground ----
S="$T/slurm"
mkdir -p "$S/state" "$S/spool" "$S/munge"
chmod 700 "$S/munge"
dd if=/dev/urandom of="$S/munge/munge.key" bs=1024 count=1 2> /dev/null
chmod 600 "$S/munge/munge.key"
port=$(python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
ctld_port=${port% *}
d_port=${port#* }
H=$(hostname -s)
mem_mb=$(awk '/^MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
cat > "$S/slurm.conf" << CONF
ClusterName=strainwatch-test
SlurmctldHost=$H(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
AuthType=auth/munge
AuthInfo=socket=$S/munge/sock
CredType=cred/munge
StateSaveLocation=$S/state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
ReturnToService=2
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
MinJobAge=600
SlurmctldLogFile=$S/slurmctld.log
SlurmdLogFile=$S/slurmd.log
NodeName=$H NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=$H Default=YES MaxTime=INFINITE State=UP
CONF
# Slurm 22.05's slurmd loads a cgroup plugin even when no plugin uses cgroups, and its
# default (autodetect) refuses to start where no cgroup file system is mounted
# (containers, chroots); the v1 plugin named outright touches no mount unless a
# cgroup plugin above needs one, and none does here.
printf 'CgroupPlugin=cgroup/v1\n' > "$S/cgroup.conf"
export SLURM_CONF="$S/slurm.conf"
munged -F --force --socket="$S/munge/sock" --key-file="$S/munge/munge.key" --pid-file="$S/munge/pid" \
  --log-file="$S/munge/log" --seed-file="$S/munge/seed" > "$S/munged.out" 2>&1 &
munge_pid=$!
daemons="$munge_pid"
stop_daemons() {
  # exactly the processes started here: TERM, then KILL after 20 s
  for p in $daemons; do kill "$p" 2> /dev/null; done
  for i in $(seq 1 40); do
    alive=""
    for p in $daemons; do kill -0 "$p" 2> /dev/null && alive="$alive $p"; done
    [ -z "$alive" ] && return 0
    sleep 0.5
  done
  for p in $alive; do kill -9 "$p" 2> /dev/null; done
}
trap 'stop_daemons; rm -rf "$T"' EXIT
trap 'exit 1' HUP INT PIPE TERM
for i in $(seq 1 50); do [ -S "$S/munge/sock" ] && break; sleep 0.1; done
slurmctld -D -f "$S/slurm.conf" > "$S/slurmctld.out" 2>&1 &
ctld_pid=$!
daemons="$daemons $ctld_pid"
for i in $(seq 1 100); do scontrol ping 2> /dev/null | grep -q UP && break; sleep 0.2; done
slurmd -D -f "$S/slurm.conf" -N "$H" > "$S/slurmd.out" 2>&1 &
d_pid=$!
daemons="$daemons $d_pid"
for i in $(seq 1 100); do sinfo -h -o %t 2> /dev/null | grep -q idle && break; sleep 0.2; done
check 'sinfo -h -o %t | grep -q idle' "one idle node on loopback ($(tail -n 3 "$S/slurmctld.out" "$S/slurmd.out" | tr "\n" " "))"

# ---- the example, as an operator submits it ----
mkdir -p "$T/bin"
cp "$BIN" "$T/bin/strainwatch"
ids=$(cd "$T" && PATH="$T/bin:$PATH" LINE="$T/l/line.yaml" ARCHIVES="$T/a-slurm" INBOX="$T/in" REPORTS="$T/o-slurm" \
  SHARDS=3 sh "$ROOT/examples/slurm/submit.sh" 2> "$T/submit.err")
check 'echo "$ids" | grep -q "^array=[0-9]* index=[0-9]*$"' "submit.sh queues the array and the overview: $ids $(cat "$T/submit.err")"
array=$(echo "$ids" | sed 's/^array=\([0-9]*\).*/\1/')
index=$(echo "$ids" | sed 's/.*index=//')
dep=$(scontrol show job "$index" | grep -o "Dependency=[^ ]*")
check 'echo "$dep" | grep -q "afterok:$array"' "the overview waits for the array: $dep"
# wait for the overview job (and so the array) to finish
for i in $(seq 1 600); do
  st=$(scontrol show job "$index" 2> /dev/null | grep -o "JobState=[A-Z_]*" | cut -d= -f2)
  case "$st" in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) break ;; esac
  sleep 0.5
done
check '[ "$st" = COMPLETED ]' "the overview job completed ($st after $(($(date +%s) - t0)) s)"
for k in 0 1 2; do
  es=$(scontrol show job "${array}_$k" 2> /dev/null | grep -o "ExitCode=[0-9:]*" | head -1)
  check '[ "$es" = "ExitCode=0:0" ]' "array element $k exit 0 ($es)"
  log="$T/o-slurm/logs/line-${array}_$k.log"
  check 'grep -q "shard $((k + 1))/3: 3 of 9 span(s), 1 thread(s)" "$log"' \
    "element $k did shard $((k + 1))/3, one thread: $(grep shard "$log" 2> /dev/null)"
done
check '[ -f "$T/o-slurm/index.pdf" ] && ls "$T/o-slurm/logs/index-$index.log" > /dev/null' "the overview written by its own job"

# ---- the same line in one process ----
"$BIN" --progress=never run --line "$T/l/line.yaml" -a "$T/a-one" --inbox "$T/in" -o "$T/o-one" > /dev/null 2> "$T/one.err"
check '[ $? -eq 0 ]' "single-process run exit 0 ($(tail -c 300 "$T/one.err"))"
check '[ "$(find "$T/o-one" -name report.pdf | wc -l)" -eq 18 ]' "18 span reports (9 spans, 2 periods)"
rm -rf "$T/o-slurm/logs"
check 'diff -r -x .site-cache -x "run-summary*.json" "$T/o-one" "$T/o-slurm" > "$T/diff"' "Slurm and one process: the same bytes ($(head -5 "$T/diff" 2> /dev/null))"

stop_daemons
gone=1
for p in $daemons; do kill -0 "$p" 2> /dev/null && gone=0; done
check '[ $gone -eq 1 ]' "the daemons started here are stopped"
echo "slurm test: $(($(date +%s) - t0)) s"
finish
