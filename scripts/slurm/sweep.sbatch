#!/usr/bin/env bash
#SBATCH --job-name=armcap-sweep
#SBATCH --array=1-8
#SBATCH --cpus-per-task=2
#SBATCH --output=armcap-sweep-%A-%a.log
# One shard of an armcap sweep per task of a Slurm job array:
#
#   sbatch --array=1-8 scripts/slurm/sweep.sbatch SPEC.json OUTDIR
#   armcap pareto OUTDIR/shard-*.jsonl
#
# Task SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT (counted from SLURM_ARRAY_TASK_MIN, so
# --array=0-7 works too) runs shard K/N on the task's CPUs and writes OUTDIR/shard-K-of-N.jsonl;
# together the tasks hold every design once. ARMCAP is the program (default: build/armcap).
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: sbatch --array=1-N $0 SPEC.json OUTDIR" >&2
  exit 2
fi
spec=$1
out=$2
armcap=${ARMCAP:-build/armcap}
: "${SLURM_ARRAY_TASK_ID:?run as a job array (sbatch --array=1-N), or set SLURM_ARRAY_TASK_ID}"
: "${SLURM_ARRAY_TASK_COUNT:?run as a job array (sbatch --array=1-N), or set SLURM_ARRAY_TASK_COUNT}"
k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
n=$SLURM_ARRAY_TASK_COUNT
mkdir -p "$out"
exec "$armcap" sweep "$spec" --shard "$k/$n" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$out/shard-$k-of-$n.jsonl"
