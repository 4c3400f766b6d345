#!/bin/bash
# A hisnet design study across a Slurm allocation (docs/DESIGN.md, "Studies on MPI").
#   sbatch examples/cluster/design.slurm            # submit
#   sbatch examples/cluster/design.slurm            # resubmit after a timeout or a failure:
#                                                   # it resumes from $OUT/runs.jsonl
# Rank 0 owns $OUT (report, runs.jsonl); every rank reads the JIT cache of compiled models.
#SBATCH --job-name=hisnet-design
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=hisnet-design-%j.log
set -euo pipefail

HISNET=${HISNET:-$PWD/build/bin/hisnet}
ELEMENTS=${ELEMENTS:-R=2,I=2,C=2}
# On the shared file system: rank 0 writes here, and a resubmitted job must see it.
OUT=${OUT:-$PWD/hisnet-out-${ELEMENTS//[=,]/}}
# The compiled models, shared by every rank and every job (content-addressed by structure).
export HISNET_JIT_CACHE=${HISNET_JIT_CACHE:-$PWD/.hisnet-jit}

# Size the job first if you like (writes nothing): candidates, families, models to compile and
# the CPU time estimated from 3 candidates optimised with these settings.
#   "$HISNET" design --elements "$ELEMENTS" --max-candidates 1000000 --dry-run
# Compile the on-demand models once, on one node, in batch libraries (64 networks per compiler
# run, every core of this task): the ranks then only load them from the shared cache.
"$HISNET" compile --elements "$ELEMENTS" --threads "$SLURM_CPUS_PER_TASK"

# One study on every task of the allocation; --threads is per rank.
srun --mpi=pmix "$HISNET" design --elements "$ELEMENTS" --threads "$SLURM_CPUS_PER_TASK" \
  --max-candidates 1000000 --no-plots --out "$OUT"
