#!/usr/bin/env bash
# One shard of an experiment sweep per array task. From the repository's root (with npm ci done, on
# storage every node sees):
#
#   sbatch --array=0-(N-1) deploy/slurm/experiment.sbatch NAME [--runs DIR] [other experiment flags]
#
# Task I runs what `npm run experiment -- --config NAME --shard I/N --workers C …` runs, C being the
# task's CPUs (--cpus-per-task, default 1), as the task's own process: node with tsx's loader, not
# npm's and tsx's wrappers, so that a signal from scancel reaches it and no process outlives its task
# (Slurm's proctrack/linuxproc loses the children of a process that was killed). DIR (default runs) must be shared by the nodes: every task
# writes its runs to DIR/NAME/, and the last to finish writes DIR/NAME/summary.json. A task that was
# killed continues from its files when run again: resubmit it alone with the array's size,
#   sbatch --array=I --export=ALL,WALKER_SHARDS=N deploy/slurm/experiment.sbatch NAME [--runs DIR]
# or the whole array (finished runs are skipped).
#SBATCH --job-name=walker-experiment
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

if [[ -z "${SLURM_ARRAY_TASK_ID:-}" ]]; then
  echo "experiment.sbatch: submit it as a job array: sbatch --array=0-(N-1) deploy/slurm/experiment.sbatch NAME [--runs DIR]" >&2
  exit 2
fi
if [[ $# -lt 1 || "$1" == -* ]]; then
  echo "experiment.sbatch: the config's name comes first: sbatch --array=0-(N-1) deploy/slurm/experiment.sbatch NAME [--runs DIR]" >&2
  exit 2
fi
config="$1"
shift
shards="${WALKER_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?}}"

cd "${SLURM_SUBMIT_DIR:?}"
if [[ ! -f package.json || ! -f src/cli/experiment.ts ]]; then
  echo "experiment.sbatch: submit it from the Walker repository's root (submitted from $SLURM_SUBMIT_DIR)" >&2
  exit 2
fi

echo "experiment.sbatch: job ${SLURM_ARRAY_JOB_ID:-?} task $SLURM_ARRAY_TASK_ID on $(hostname -s): shard $SLURM_ARRAY_TASK_ID/$shards of $config"
exec node --import tsx src/cli/experiment.ts --config "$config" --shard "$SLURM_ARRAY_TASK_ID/$shards" --workers "${SLURM_CPUS_PER_TASK:-1}" "$@"
