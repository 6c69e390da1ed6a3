#!/usr/bin/env bash
# Renders a morphox scene as a Slurm job array: task i of the array renders the i-th of N
# contiguous chunks of the scene's frames, N = the number of tasks in the array.
#
#   sbatch --array=1-8 tools/slurm/morphox_array.sbatch scene.yaml [render options…]
#
# Options after the scene go to `morphox render` (e.g. --cache /shared/cache, --set …).
# MORPHOX names the binary (default: morphox on PATH). See tools/slurm/README.md.
#SBATCH --job-name=morphox
#SBATCH --array=1-4
#SBATCH --cpus-per-task=1
#SBATCH --output=morphox-%A_%a.log
set -euo pipefail
if (($# < 1)); then
  echo "usage: sbatch [--array=1-N] morphox_array.sbatch SCENE [render options...]" >&2
  exit 2
fi
# --skip-existing: a retried or resubmitted task resumes; a frame exists only once complete.
# --threads is taken from SLURM_CPUS_PER_TASK by morphox itself.
exec "${MORPHOX:-morphox}" render "$@" --frames-from-env slurm --skip-existing --progress lines
