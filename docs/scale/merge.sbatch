#!/bin/bash
# The merge after the array: every part of the run, in any order. graspkit refuses a
# missing part, a part given twice and parts of another run, naming them.
#SBATCH --job-name=graspkit-merge
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=00:30:00
#SBATCH --output=logs/%x-%j.out
set -euo pipefail
OUT=${OUT:-/shared/runs/tabletop-augment}
graspkit merge "$OUT"/part-* --out "$OUT/merged" --overwrite
