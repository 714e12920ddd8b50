#!/usr/bin/env bash
# A sweep on a Slurm cluster: one MPI rank per core, rank 0 hands the spec's runs out.
#
#   sbatch scripts/slurm/experiment.sbatch assets/experiments/noise.yaml results/noise
#
# Needs on every node: the same sar build (or the same Debian packages), the spec, its config
# and its world files at the same paths (a shared file system); only rank 0 writes, under OUT.
# Rendered specs also need EGL on every node (docs/experiments.md: how to check).
# Run the same command again after a timeout or a lost node: finished runs are kept.
#SBATCH --job-name=sar-experiment
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=16
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=sar-experiment-%j.log
set -euo pipefail
spec=${1:?usage: sbatch experiment.sbatch SPEC OUT}
out=${2:?usage: sbatch experiment.sbatch SPEC OUT}
sar=${SAR:-${SLURM_SUBMIT_DIR:-$PWD}/build/sar}
# Each run is a process of its own; keep libraries from starting threads per core.
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
# A rank silent for 10 minutes (its node lost) is taken for dead and its run goes elsewhere;
# --enable-recovery keeps mpirun from ending the job when one rank dies.
exec mpirun --enable-recovery "$sar" experiment run "$spec" --out "$out" --rank-timeout 600
