#!/bin/bash
#SBATCH --job-name=jump-library
#SBATCH --array=1-100
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=logs/library_%A_%a.log
# One shard of the pre-motion library per array task (docs/library.md, "Sharding and merging"). Submit from the
# repository root (logs/ must exist); LIBRARY_SHARDS must equal the array's size, SCRATCH names the shards' home.
set -euo pipefail
spec="${LIBRARY_SPEC:-config/library/full.yaml}"
shards="${LIBRARY_SHARDS:-100}"
build/bin/jump_planner library --spec "$spec" \
    --out "$SCRATCH/library/shard_${SLURM_ARRAY_TASK_ID}" \
    --shard "${SLURM_ARRAY_TASK_ID}/${shards}" --threads "$SLURM_CPUS_PER_TASK"
