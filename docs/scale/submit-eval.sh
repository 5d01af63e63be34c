#!/bin/bash
# Submits the eval array and the merge that waits for all of it to succeed.
set -euo pipefail
cd "$(dirname "$0")"
mkdir -p logs
array=$(sbatch --parsable eval-array.sbatch)
sbatch --dependency=afterok:"$array" eval-merge.sbatch
