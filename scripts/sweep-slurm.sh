#!/bin/sh
# sweep-slurm.sh - a torsolab study as a Slurm job array: task K of N runs
# shard K/N of the design (`torsolab sweep --shard K/N`), one core each;
# merge the shards when the array is done.  doc/studies.md.
#
# Run under sbatch on a one-node Slurm (Debian's slurm-wlm 22.05, one
# machine as controller and node) by tests/sweep_slurm.sh, which skips where
# no Slurm answers (CI); not run on a multi-node cluster.
#
# Submit (N = 8 shards: tasks 0 to 7), then merge after the array:
#     sbatch --array=0-7 scripts/sweep-slurm.sh
#     torsolab sweep --merge study-shard*.csv -o study.csv
# (or chain the merge: sbatch --dependency=afterok:JOBID --wrap '...').
# Every shard must see the same model, seat, pulse and ranges files (the
# header records their paths and checksums and --merge compares them), and
# use the same STUDY options.
#
#SBATCH --job-name=torsolab-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=study-shard%a.log

: "${SLURM_ARRAY_TASK_ID:?run me with sbatch --array=0-N}"
# Slurm sets the task count for --array=0-N; fall back to max id + 1
N=${SLURM_ARRAY_TASK_COUNT:-$((${SLURM_ARRAY_TASK_MAX:?} + 1))}
TORSOLAB=${TORSOLAB:-torsolab}
# 22 ranges: more than a Sobol base holds (20), so a random base
STUDY=${STUDY:---design saltelli -n 1024 --ranges --base random}

# shellcheck disable=SC2086  # STUDY is a list of options
exec "$TORSOLAB" sweep $STUDY -j "${SLURM_CPUS_PER_TASK:-1}" \
	--shard "$SLURM_ARRAY_TASK_ID/$N" -o "study-shard$SLURM_ARRAY_TASK_ID.csv" --force
