#!/bin/bash
# A Slurm job array for graspkit augment: one shard per array task. graspkit reads the
# task's index and the array's size itself (--shard auto), so the array's range is the one
# place the shard count is written. Submit with submit-augment.sh (the merge runs after).
#SBATCH --job-name=graspkit-augment
#SBATCH --array=0-3
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=02:00:00
#SBATCH --output=logs/%x-%A_%a.out
set -euo pipefail
SRC=${SRC:-/shared/datasets/tabletop/labelme}
CONFIG=${CONFIG:-/shared/configs/sorting_paper.yaml}
OUT=${OUT:-/shared/runs/tabletop-augment}
# --overwrite: a task that Slurm requeues rewrites its own part (parts are written
# atomically, so a killed task leaves nothing half-written to overwrite).
graspkit augment "$SRC" "$OUT/part-$SLURM_ARRAY_TASK_ID" --config "$CONFIG" --seed 7 --copies 4 --to coco \
  --threads "${SLURM_CPUS_PER_TASK:-0}" --shard auto --overwrite --quiet
