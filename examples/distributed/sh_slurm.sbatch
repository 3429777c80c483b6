#!/bin/sh
# An SH batch as a Slurm job array: 64 tasks, each one shard; `--shard auto` reads the task's index
# and the array's size from Slurm. Submit it, then merge once the array is done:
#   find /data/maps -name '*.exr' | sort > maps.txt
#   jobid=$(sbatch --parsable sh_slurm.sbatch)
#   sbatch --dependency=afterok:$jobid --wrap 'probebake merge parts/*.part -o sh.jsonl'
# A task that failed can be resubmitted alone: `probebake merge --missing parts/*.part` lists them.
#SBATCH --job-name=probebake-sh
#SBATCH --array=0-63
#SBATCH --cpus-per-task=2
#SBATCH --output=logs/%A_%a.log
set -eu
mkdir -p parts
probebake sh @maps.txt --json -q --shard auto -o "parts/$SLURM_ARRAY_TASK_ID.part"
