#!/bin/sh
# A probe bake as a Slurm job array: 32 tasks, each one shard of the probes (every 32nd probe, over
# every set); `--shard auto` reads the task's index and the array's size from Slurm. Every task
# loads the scene and builds its BVH (the fixed cost per shard, README "Splitting a job over
# machines"), so give each task several cores rather than many tasks one. Submit, then merge:
#   jobid=$(sbatch --parsable probes_slurm.sbatch)
#   sbatch --dependency=afterok:$jobid --wrap 'probebake merge parts/*.part -o level.json'
# merge fills probes inside geometry from their neighbours (which other tasks baked) and writes
# level.json + level.bin byte for byte as one process would. A failed task can be resubmitted
# alone (sbatch --array=ID): `probebake merge --missing parts/*.part` lists the missing ones.
#SBATCH --job-name=probebake-probes
#SBATCH --array=0-31
#SBATCH --cpus-per-task=8
#SBATCH --output=logs/%A_%a.log
set -eu
mkdir -p parts
probebake probes level.glb --bake level_bake.json -q -j "$SLURM_CPUS_PER_TASK" --shard auto -o "parts/$SLURM_ARRAY_TASK_ID.part"
