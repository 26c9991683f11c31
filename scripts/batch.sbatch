#!/usr/bin/env bash
# pinch batch as a Slurm job array: each task runs its share of the manifest's jobs (task i of N takes jobs
# i, i + N, ...), with as many MPI ranks as the task has; a second job, after every task, merges the summary.
#   sbatch --array=0-99 scripts/batch.sbatch MANIFEST.json OUT
#   sbatch --dependency=afterany:JOBID --wrap "build/pinch batch MANIFEST.json -o OUT --merge"
#SBATCH --job-name=pinch-batch
#SBATCH --ntasks=4
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=1G
#SBATCH --time=04:00:00
set -euo pipefail
manifest=$1 out=$2
# Slurm sets SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT; mpirun adds each rank: the jobs go to task * ranks + rank
mpirun -np "${SLURM_NTASKS:-1}" build/pinch batch "$manifest" -o "$out" --threads 1
