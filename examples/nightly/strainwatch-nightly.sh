#!/bin/sh
# The nightly job of a bridge maintenance department: run from cron (see crontab).
# Edit the four paths; everything else is strainwatch's. The monitoring system drops
# its records into INBOX (any folder depth); strainwatch ingests only what is new,
# reports every span period that received passages and logs what it wrote.
set -u
STRAINWATCH=${STRAINWATCH:-/opt/strainwatch/build/strainwatch}
CONFIG=${CONFIG:-/etc/strainwatch/bridge.yaml}
ARCHIVE=${ARCHIVE:-/var/lib/strainwatch/archive.db}
INBOX=${INBOX:-/srv/monitoring/inbox}
REPORTS=${REPORTS:-/srv/reports/strainwatch}
LOG=${LOG:-/var/log/strainwatch/nightly-$(date -u +%Y%m%d).log}

mkdir -p "$(dirname "$LOG")" "$REPORTS" "$(dirname "$ARCHIVE")"
# one job at a time: a second start while the first still runs waits for it
exec 9> "$ARCHIVE.lock"
flock 9
# stdout: the paths written; stderr: progress lines and the summary
"$STRAINWATCH" --progress=never run -c "$CONFIG" -a "$ARCHIVE" --inbox "$INBOX" -o "$REPORTS" >> "$LOG" 2>&1
rc=$?
# 0: all reported; 1: some records rejected or a span not calibrated (named in the
# log); anything else: the job failed
echo "$(date -u +%Y-%m-%dT%H:%M:%SZ) strainwatch run exit $rc" >> "$LOG"
exit $rc
