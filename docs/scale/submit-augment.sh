#!/bin/bash
# Submits the augment array and the merge that waits for all of it to succeed.
set -euo pipefail
cd "$(dirname "$0")"
mkdir -p logs
array=$(sbatch --parsable augment-array.sbatch)
sbatch --dependency=afterok:"$array" merge.sbatch
