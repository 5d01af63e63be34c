#!/bin/bash
# A Slurm job array for graspkit eval: each task matches the images of its shard and
# writes its part (--partial); eval-merge.sbatch prints the report one eval prints.
#SBATCH --job-name=graspkit-eval
#SBATCH --array=0-9
#SBATCH --cpus-per-task=2
#SBATCH --mem=8G
#SBATCH --time=00:30:00
#SBATCH --output=logs/%x-%A_%a.out
set -euo pipefail
GT=${GT:-/shared/datasets/val2017/annotations/instances_val2017.json}
DET=${DET:-/shared/runs/model-a/detections.json}
OUT=${OUT:-/shared/runs/model-a/eval}
mkdir -p "$OUT"
graspkit eval --gt "$GT" --det "$DET" --metric coco --threads "${SLURM_CPUS_PER_TASK:-0}" \
  --shard auto --partial "$OUT/part-$SLURM_ARRAY_TASK_ID.json" --overwrite
