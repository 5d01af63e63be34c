#!/bin/bash
# The merge after the eval array: the report on stdout, its figures in report.json.
#SBATCH --job-name=graspkit-eval-merge
#SBATCH --cpus-per-task=2
#SBATCH --mem=8G
#SBATCH --time=00:10:00
#SBATCH --output=logs/%x-%j.out
set -euo pipefail
OUT=${OUT:-/shared/runs/model-a/eval}
graspkit merge "$OUT"/part-*.json --out "$OUT/report.json" --overwrite
