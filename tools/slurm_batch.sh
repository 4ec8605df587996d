#!/usr/bin/env bash
# Slurm job array: one ipvf_batch shard per array task, then a merge.
#   sbatch --array=0-15 tools/slurm_batch.sh INPUT_DIR OUTPUT_ROOT [FLAGFILE]   (from the repo root)
# Task K writes OUTPUT_ROOT/shard_K (--shard=K/N, N = the array size). When every task is done:
#   build/ipvf_batch --merge=$(ls -d OUTPUT_ROOT/shard_* | paste -sd,) --output_dir=OUTPUT_ROOT
# Re-submitting the same array resumes: finished meshes are skipped (--resume).
#SBATCH --job-name=ipvf
#SBATCH --cpus-per-task=2
#SBATCH --mem=8G
#SBATCH --time=12:00:00
#SBATCH --output=ipvf_%A_%a.log
set -euo pipefail
input=${1:?usage: sbatch --array=0-N tools/slurm_batch.sh INPUT_DIR OUTPUT_ROOT [FLAGFILE]}
root=${2:?output root missing}
flagfile=${3:-}
k=${SLURM_ARRAY_TASK_ID:?run under sbatch --array}
n=${SLURM_ARRAY_TASK_COUNT:?run under sbatch --array}
# Slurm runs a copy of this script from its spool folder: submit from the repository root.
here=${SLURM_SUBMIT_DIR:-$(cd "$(dirname "$0")/.." && pwd)}
args=(--input_dir="$input" --output_dir="$root/shard_$k" --shard="$k/$n" --resume --jobs=1)
[ -n "$flagfile" ] && args+=(--flagfile="$flagfile")
exec "$here/build/ipvf_batch" "${args[@]}"
