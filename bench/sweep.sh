#!/bin/sh
# sweep.sh - runs per second of `torsolab sweep` (make bench): a Latin
# hypercube of RUNS runs over every range of the shipped ranges file (22,
# seat and model values; the flexible torso), with -j 1 and -j 2, each
# REPS times; the median rate of each, and the parallel efficiency of the
# medians (rate at -j 2 over twice the rate at -j 1).  The load average is
# printed before and after: on a shared machine more runnable processes
# than cores lower every figure.  Speed is measured here, never asserted.
: "${TORSOLAB:?TORSOLAB must point to the torsolab binary}"
RUNS=${RUNS:-300}
REPS=${REPS:-5}
TMPD=$(mktemp -d "${TMPDIR:-/tmp}/torsolab-bench.XXXXXX")
trap 'rm -rf "$TMPD"' EXIT
load() {
	echo "bench sweep: load average $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)" \
		"($1)"
}
load before
for j in 1 2; do
	: >"$TMPD/rates$j"
	r=0
	while [ "$r" -lt "$REPS" ]; do
		t0=$(date +%s.%N)
		"$TORSOLAB" sweep --design lhs -n "$RUNS" --ranges -j "$j" -o "$TMPD/j$j.csv" \
			--force || exit 1
		t1=$(date +%s.%N)
		echo "$t0 $t1" | awk -v n="$RUNS" '{ printf "%.1f\n", n / ($2 - $1) }' >>"$TMPD/rates$j"
		r=$((r + 1))
	done
	sort -n "$TMPD/rates$j" | awk -v j="$j" -v n="$RUNS" '
		{ v[NR] = $1 }
		END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
		      printf "bench sweep: %d runs, -j %d: median %.1f runs/s (of %d: %.1f .. %.1f)\n",
		             n, j, m, NR, v[1], v[NR]
		      print m > "/dev/stderr" }' 2>"$TMPD/median$j"
done
echo "$(cat "$TMPD/median1") $(cat "$TMPD/median2")" |
	awk '{ printf "bench sweep: -j 2 parallel efficiency %.0f %% (of the medians)\n", 100 * $2 / (2 * $1) }'
load after
cmp -s "$TMPD/j1.csv" "$TMPD/j2.csv" || echo "bench sweep: -j 1 and -j 2 files differ!"
