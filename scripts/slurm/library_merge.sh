#!/bin/bash
#SBATCH --job-name=jump-library-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=logs/library_merge_%j.log
# Merges every shard of scripts/slurm/library_array.sh into one library (run after the array: afterok).
set -euo pipefail
build/bin/jump_planner merge --out "${LIBRARY_OUT:-results/library-full}" "$SCRATCH"/library/shard_*
