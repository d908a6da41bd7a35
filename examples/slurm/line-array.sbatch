#!/bin/sh
# One share of a railway line per array element: the spans of the line are dealt
# round robin over the array's elements (strainwatch reads SLURM_ARRAY_TASK_ID and
# SLURM_ARRAY_TASK_COUNT itself), each span with an archive of its own, so no two
# elements ever write the same file. Submit with submit.sh, which sizes the array
# and queues the overview job (line-index.sbatch) after it.
#
# Paths come from the environment (sbatch passes it on): LINE (the line file),
# ARCHIVES (folder of the span archives, on storage every node sees), INBOX (where
# the monitoring system drops records), REPORTS (the reports), STRAINWATCH (the
# program). Extra arguments go to 'strainwatch run', e.g. --shard 6/16 to redo one
# failed element alone: sbatch --array=5 line-array.sbatch --shard 6/16
#
#SBATCH --job-name=strainwatch-line
#SBATCH --array=0-15
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=1G
#SBATCH --time=02:00:00
#SBATCH --output=strainwatch-line-%A_%a.log
set -u
: "${LINE:?set LINE to the line file}" "${ARCHIVES:?set ARCHIVES}" "${INBOX:?set INBOX}" "${REPORTS:?set REPORTS}"
STRAINWATCH=${STRAINWATCH:-strainwatch}
# one core per element: LAPACK/BLAS and OpenMP read these when the program starts;
# strainwatch itself sizes its threads (ingest, calibration, llvmpipe's
# LP_NUM_THREADS) from SLURM_CPUS_PER_TASK, and FFTW runs single-threaded
THREADS=${SLURM_CPUS_PER_TASK:-1}
export OMP_NUM_THREADS="$THREADS" OPENBLAS_NUM_THREADS="$THREADS"

"$STRAINWATCH" --progress=never run --line "$LINE" -a "$ARCHIVES" --inbox "$INBOX" -o "$REPORTS" "$@"
rc=$?
# 1: finished, but records were rejected or spans wait for their baseline's
# calibration (each named above): the element's work is done and the overview may
# follow. Anything else: a span failed (named above, with the shard to rerun).
if [ "$rc" -eq 1 ]; then
  echo "strainwatch-line: element ${SLURM_ARRAY_TASK_ID:-?}: done with warnings (see above)" >&2
  rc=0
fi
exit "$rc"
