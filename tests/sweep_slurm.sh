#!/bin/sh
# sweep_slurm.sh - the Slurm recipe of doc/studies.md (scripts/sweep-slurm.sh
# under `sbatch --array`): a Saltelli study in 4 array tasks, merged, equals
# the one-process file byte for byte.  Optional: skipped (77) unless a Slurm
# controller answers here with a node that can take jobs (sinfo), so it runs
# only where Slurm is installed and started -- on this project's development
# machine a one-node slurm-wlm (doc/studies.md says how), not in CI.
. "${top_srcdir:-..}/tests/lib.sh"
cd "$TMPD" || exit 1
command -v sbatch >/dev/null 2>&1 || { echo "no sbatch: skipped"; exit 77; }
nodes=$(timeout 10 sinfo -h -o '%t' 2>/dev/null | grep -c -E '^(idle|mix|alloc)')
[ "${nodes:-0}" -ge 1 ] || { echo "no Slurm node answers (sinfo): skipped"; exit 77; }

shard_study_one
STUDY=$SHARD_STUDY
# the array's tasks inherit this environment (sbatch --export=ALL, the
# default): TORSOLAB, TORSOLAB_DATADIR and STUDY reach the script
export TORSOLAB STUDY
timeout 600 sbatch --wait --quiet --array=0-3 --chdir="$TMPD" \
	"$top_srcdir/scripts/sweep-slurm.sh" >"$TMPD/out" 2>"$TMPD/err"
status=$?
expect_status 0 "sbatch --wait ran the four array tasks"
expect_shards_merge study-shard0.csv study-shard1.csv study-shard2.csv study-shard3.csv
finish
