# lib.sh - helpers for the shell tests (sourced).  $TORSOLAB is the program
# under test (set by make check); every failed check prints one FAIL line.

: "${TORSOLAB:?TORSOLAB must point to the torsolab binary}"
failures=0
checks=0
TMPD=$(mktemp -d "${TMPDIR:-/tmp}/torsolab-test.XXXXXX")
trap 'rm -rf "$TMPD"' EXIT

fail() {
	failures=$((failures + 1))
	echo "FAIL: $*"
}

# run CMD... : runs torsolab with the arguments, keeps stdout, stderr and status
run() {
	"$TORSOLAB" "$@" >"$TMPD/out" 2>"$TMPD/err"
	status=$?
}

# expect_status N DESCRIPTION
expect_status() {
	checks=$((checks + 1))
	[ "$status" -eq "$1" ] || fail "$2: exit status $status, expected $1 (stderr: $(head -c 300 "$TMPD/err"))"
}

# expect_stderr_line TEXT DESCRIPTION: stderr is exactly one line containing TEXT
expect_stderr_line() {
	checks=$((checks + 1))
	n=$(wc -l <"$TMPD/err")
	[ "$n" -eq 1 ] || fail "$2: stderr has $n lines: $(cat "$TMPD/err")"
	grep -qF -- "$1" "$TMPD/err" || fail "$2: stderr lacks '$1': $(cat "$TMPD/err")"
}

# expect_file_refused FILE TEXT DESCRIPTION: the run refused FILE as bad input
# (exit 65) in one line "torsolab: FILE:TEXT" and printed nothing
expect_file_refused() {
	expect_status 65 "$3"
	expect_stderr_line "torsolab: $1:$2" "$3"
	checks=$((checks + 1))
	test -s "$TMPD/out" && fail "$3: something was computed and printed"
}

# expect_stdout TEXT DESCRIPTION
expect_stdout() {
	checks=$((checks + 1))
	grep -qF -- "$1" "$TMPD/out" || fail "$2: stdout lacks '$1'"
}

# The study of the shard recipes (sweep_parallel.sh, sweep_slurm.sh): 4 x (3 + 2)
# Saltelli runs.  shard_study_one runs it in one process (one.csv);
# expect_shards_merge SHARD... merges the shards (merged.csv) and expects
# one.csv byte for byte, all 20 runs.
SHARD_STUDY="--design saltelli -n 4 --vary backset --vary friction --vary frame_stiffness"
shard_study_one() {
	run sweep $SHARD_STUDY -j 2 -o one.csv
	expect_status 0 "one process"
}
expect_shards_merge() {
	run sweep --merge "$@" -o merged.csv
	expect_status 0 "merge"
	checks=$((checks + 1))
	cmp -s one.csv merged.csv ||
		fail "merged shards differ from one process: $(diff one.csv merged.csv | head -3)"
	checks=$((checks + 1))
	[ "$(grep -vc '^#' merged.csv)" -eq 21 ] || fail "4 x (3 + 2) runs and the column line"
}

finish() {
	echo "$(basename "$0"): $checks checks, $failures failed"
	[ "$failures" -eq 0 ]
}
