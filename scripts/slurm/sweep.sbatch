#!/usr/bin/env bash
#SBATCH --job-name=armcap-sweep
#SBATCH --array=1-8
#SBATCH --cpus-per-task=2
#SBATCH --requeue
#SBATCH --output=armcap-sweep-%A-%a.log
# One shard of an armcap sweep per task of a Slurm job array:
#
#   sbatch --array=1-8 scripts/slurm/sweep.sbatch SPEC.json OUTDIR
#   armcap pareto OUTDIR/shard-*.jsonl
#
# Any array range maps onto shards 1..N in order: --array=0-7, --array=1-15:2 (8 shards) and
# --array=10-80:10 all make 8 shards, task K of N being the K-th id of the range
# (K = (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_STEP + 1, N =
# SLURM_ARRAY_TASK_COUNT); a list of ids (--array=1,4,9) has no order to map and is refused.
# Each task runs its shard on the task's CPUs into OUTDIR/shard-K-of-N.jsonl with --resume, so
# a task that is preempted, times out or loses its node and is run again (--requeue) continues
# from the designs its file holds: together the tasks hold every design once.
# ARMCAP is the program (default: build/armcap).
#
# The same without Slurm: GNU parallel runs shards {} = 1..N, and a Kubernetes indexed Job
# (completionMode: Indexed, completions: N) gives each pod JOB_COMPLETION_INDEX from 0:
#
#   parallel armcap sweep SPEC.json --threads 1 --shard {}/8 --resume --out shard-{}.jsonl ::: $(seq 8)
#   armcap sweep SPEC.json --shard $((JOB_COMPLETION_INDEX + 1))/8 --resume --out shard-$((JOB_COMPLETION_INDEX + 1)).jsonl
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
min=${SLURM_ARRAY_TASK_MIN:-1}
step=${SLURM_ARRAY_TASK_STEP:-1}
max=${SLURM_ARRAY_TASK_MAX:-$((min + (SLURM_ARRAY_TASK_COUNT - 1) * step))}
n=$SLURM_ARRAY_TASK_COUNT
offset=$((SLURM_ARRAY_TASK_ID - min))
if [ "$step" -lt 1 ] || [ $((offset % step)) -ne 0 ] || [ $(((max - min) / step + 1)) -ne "$n" ]; then
  echo "armcap sweep: the array is not a range (ids $min-$max:$step, $n tasks): give --array=A-B or A-B:STEP" >&2
  exit 2
fi
k=$((offset / step + 1))
mkdir -p "$out"
exec "$armcap" sweep "$spec" --shard "$k/$n" --threads "${SLURM_CPUS_PER_TASK:-1}" --resume \
  --out "$out/shard-$k-of-$n.jsonl"
