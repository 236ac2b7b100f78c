#!/bin/sh
# sweep_parallel.sh - the GNU parallel recipe of torsolab(1) and
# doc/studies.md: a Saltelli study in 4 shards run by `parallel`, merged,
# equals the one-process file byte for byte.  Skipped (77) without parallel.
. "${top_srcdir:-..}/tests/lib.sh"
cd "$TMPD" || exit 1
command -v parallel >/dev/null 2>&1 || { echo "GNU parallel not installed: skipped"; exit 77; }
parallel --version 2>/dev/null | grep -q 'GNU parallel' || { echo "not GNU parallel: skipped"; exit 77; }

shard_study_one
# --will-cite: no citation notice on stderr; TORSOLAB exported for the jobs
export TORSOLAB
parallel --will-cite -j 2 '"$TORSOLAB" sweep '"$SHARD_STUDY"' -j 1 --shard {}/4 -o shard{}.csv' \
	::: 0 1 2 3 >"$TMPD/out" 2>"$TMPD/err"
status=$?
expect_status 0 "parallel ran the four shards"
expect_shards_merge shard0.csv shard1.csv shard2.csv shard3.csv
finish
