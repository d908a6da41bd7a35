#!/bin/sh
# Queues the nightly line job on Slurm: the array of SHARDS elements (default 16)
# and the overview job after it (--dependency=afterok). Prints both job ids.
#   LINE=/etc/strainwatch/line.yaml ARCHIVES=/shared/strainwatch/archives \
#   INBOX=/shared/monitoring/inbox REPORTS=/shared/reports SHARDS=32 sh submit.sh
# Further arguments go to both sbatch calls (e.g. --partition=short, --account=...).
set -eu
: "${LINE:?set LINE to the line file}" "${ARCHIVES:?set ARCHIVES}" "${INBOX:?set INBOX}" "${REPORTS:?set REPORTS}"
SHARDS=${SHARDS:-16}
HERE=$(cd "$(dirname "$0")" && pwd)
LOGS=${LOGS:-$REPORTS/logs}
mkdir -p "$LOGS" "$ARCHIVES" "$REPORTS"
export LINE ARCHIVES INBOX REPORTS
array=$(sbatch --parsable "$@" --array=0-$((SHARDS - 1)) --output="$LOGS/line-%A_%a.log" "$HERE/line-array.sbatch")
array=${array%%;*}
index=$(sbatch --parsable "$@" --dependency=afterok:"$array" --kill-on-invalid-dep=yes \
  --output="$LOGS/index-%j.log" "$HERE/line-index.sbatch")
echo "array=$array index=${index%%;*}"
