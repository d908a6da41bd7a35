#!/bin/sh
# The overview of a railway line after its array (submit.sh queues it with
# --dependency=afterok on the array): every bridge's REPORTS/<bridge>/index.pdf and
# the line's REPORTS/index.pdf and index.json, from the span archives. Same
# environment as line-array.sbatch.
#
#SBATCH --job-name=strainwatch-index
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=1G
#SBATCH --time=00:30:00
#SBATCH --output=strainwatch-index-%j.log
set -u
: "${LINE:?set LINE to the line file}" "${ARCHIVES:?set ARCHIVES}" "${REPORTS:?set REPORTS}"
STRAINWATCH=${STRAINWATCH:-strainwatch}
exec "$STRAINWATCH" index --line "$LINE" -a "$ARCHIVES" -o "$REPORTS"
