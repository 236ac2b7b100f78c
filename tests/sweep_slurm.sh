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

STUDY="--design saltelli -n 4 --vary backset --vary friction --vary frame_stiffness"
run sweep $STUDY -j 2 -o one.csv
expect_status 0 "one process"
# the array's tasks inherit this environment (sbatch --export=ALL, the
# default): TORSOLAB, TORSOLAB_DATADIR and STUDY reach the script
export TORSOLAB STUDY
timeout 600 sbatch --wait --quiet --array=0-3 --chdir="$TMPD" \
	"$top_srcdir/scripts/sweep-slurm.sh" >"$TMPD/out" 2>"$TMPD/err"
status=$?
expect_status 0 "sbatch --wait ran the four array tasks"
run sweep --merge study-shard0.csv study-shard1.csv study-shard2.csv study-shard3.csv \
	-o merged.csv
expect_status 0 "merge"
checks=$((checks + 1))
cmp -s one.csv merged.csv || fail "merged shards differ from one process: $(diff one.csv merged.csv | head -3)"
checks=$((checks + 1))
[ "$(grep -vc '^#' merged.csv)" -eq 21 ] || fail "4 x (3 + 2) runs and the column line"
finish
