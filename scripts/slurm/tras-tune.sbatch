#!/bin/bash
# A tuning campaign over several nodes with MPI (docs/mpi.md). Rank 0 runs the tuner, writes the
# journal and every file and does the assessment; the other ranks evaluate their slices of each
# batch on their cores (TBB). The result is bit-identical to one process.
#
#   sbatch scripts/slurm/tras-tune.sbatch scenarios/campaigns/paper_robust.yaml [RUN_ID]
#
# One rank per node, each with all the node's cores (--threads 0). Every rank reads the campaign
# and the files it names itself: the project folder (and `results/`) must be on a filesystem
# every node sees, at the same path. A run stopped by the time limit or a lost node is resumed
# with the printed command (the same RUN_ID; any number of nodes).
#SBATCH --job-name=tras-tune
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=02:00:00
#SBATCH --output=tras-tune-%j.out

set -euo pipefail
CAMPAIGN=${1:?usage: sbatch tras-tune.sbatch CAMPAIGN [RUN_ID]}
RUN_ID=${2:-slurm-${SLURM_JOB_ID}}
cd "${SLURM_SUBMIT_DIR}"
RESUME=()
# A journal of this run id already there: continue it (after a time limit or a lost node).
NAME=$(sed -n 's/^name:[[:space:]]*\([^[:space:]#]*\).*/\1/p' "$CAMPAIGN" | head -1)
[ -f "results/${NAME}/${RUN_ID}/journal.jsonl" ] && RESUME=(--resume)

# TBB uses the cores Slurm gave the task; OpenMPI's mpirun reads the allocation itself
# (srun --mpi=pmix works as well where Slurm has PMIx).
mpirun --map-by ppr:1:node --bind-to none --mca odls_base_sigkill_timeout 30 \
  ./build/tras tune "$CAMPAIGN" --run "$RUN_ID" "${RESUME[@]}" --threads 0 --quiet
