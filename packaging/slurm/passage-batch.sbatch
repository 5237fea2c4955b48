#!/bin/bash
# A Slurm job array that plans a passage manifest: each array task runs
# `passage-cli batch` on its share of the jobs (the task's index within the
# array, from SLURM_ARRAY_TASK_ID/_MIN/_STEP/_COUNT) and writes its own
# results file, RESULTS_DIR/part.<shard>.jsonl (shard = 0 .. tasks-1).
#
#   sbatch --array=0-31 packaging/slurm/passage-batch.sbatch MANIFEST.jsonl RESULTS_DIR
#
# Merge the parts when every task has finished (each job id is in exactly one):
#   cat RESULTS_DIR/part.*.jsonl > results.jsonl
# Resubmitting the same command reruns only what is not done: each task skips
# the ids already "ok" in its part and runs the failed ones again (keep the
# same --array size, or the shares change; a changed size still never plans
# a job twice into one part, but may plan it again into another part).
# A task exits 3 when one of its jobs failed (sacct shows it FAILED; the
# result line says why), 2 when the manifest cannot be read.
# PASSAGE_CLI names the program when it is not on PATH.
#SBATCH --job-name=passage-batch
#SBATCH --array=0-3
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=passage-batch-%A_%a.log
set -euo pipefail
if [[ $# -lt 1 || $# -gt 2 ]]; then
    echo "usage: sbatch [--array=0-N] passage-batch.sbatch MANIFEST.jsonl [RESULTS_DIR]" >&2
    exit 2
fi
manifest=$1
results=${2:-results}
mkdir -p "$results"
exec "${PASSAGE_CLI:-passage-cli}" batch "$manifest" --out "$results/part.{shard}.jsonl"
