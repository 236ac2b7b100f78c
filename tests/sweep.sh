#!/bin/sh
# sweep.sh - torsolab sweep: a row equals `impact --metrics` of the same
# values, the file is the same for -j 1 and -j 2, shards merge into the
# one-process file and a missing or doubled run is refused, an interrupted
# study keeps its finished rows and --resume completes it, a run that fails
# says why in its status, --analyse reads a Saltelli file, and bad input
# gives one line and the documented status.  Small studies: a run is ~25 ms.
. "${top_srcdir:-..}/tests/lib.sh"
cd "$TMPD" || exit 1

SEAT=$top_srcdir/data/seats/paper-seat.ini

# -- a row is impact --metrics of its values ------------------------------
run sweep --vary seat:head_restraint.backset=0.03:0.06:4 -j 2 -o grid.csv
expect_status 0 "grid sweep"
row=$(grep '^1,' grid.csv)
# -o - is standard output (GNU's convention, as impact --csv -): the same rows, no file '-'
run sweep --vary seat:head_restraint.backset=0.03:0.06:4 -j 2 -o -
expect_status 0 "grid sweep to -o -"
checks=$((checks + 1))
[ ! -e ./- ] || fail "-o - wrote a file named '-'"
checks=$((checks + 1))
[ "$(grep -v '^#' "$TMPD/out")" = "$(grep -v '^#' grid.csv)" ] ||
	fail "-o - gives other rows than -o grid.csv"
checks=$((checks + 1))
[ "$(echo "$row" | cut -d, -f2)" = 0.04 ] || fail "row 1 has backset 0.04: $row"
sed 's/^backset = 0.063 /backset = 0.04 /' "$SEAT" >seat04.ini
run impact --metrics -s seat04.ini
expect_status 0 "impact of the same seat"
cp "$TMPD/out" metrics04.csv
# the metrics column by column: impact's value column, in its row order
cols=$(grep '^run,' grid.csv)
n=$(awk -F, 'NR > 1 && $1 != "head_torso_rotation_pattern" && $1 != "nkm_case"' metrics04.csv | wc -l)
i=0
awk -F, 'NR > 1 && $1 != "head_torso_rotation_pattern" && $1 != "nkm_case" { print $1 "," $3 }' \
	metrics04.csv >want.txt
while IFS=, read -r name value; do
	i=$((i + 1))
	col=$(echo "$cols" | tr ',' '\n' | grep -n "^flexible\.$name\$" | cut -d: -f1)
	got=$(echo "$row" | cut -d, -f"$col")
	checks=$((checks + 1))
	[ "$got" = "$value" ] || fail "row 1 $name: sweep '$got', impact --metrics '$value'"
done <want.txt
checks=$((checks + 1))
[ "$i" -eq "$n" ] && [ "$n" -ge 25 ] || fail "compared $i of $n metrics"
checks=$((checks + 1))
echo "$row" | grep -q ',retraction only,.*,ok$' || fail "row 1 ends with its pattern and ok: $row"
grep -q '^# seat: .*paper-seat.ini fnv1a64=[0-9a-f]\{16\}$' grid.csv || fail "header names the seat with its checksum"
checks=$((checks + 1))

# -- the same file for any -j ---------------------------------------------
LHS="--design lhs -n 8 --seed 7 --vary backset --vary pulse:delta_v=12:20 --torso both"
run sweep $LHS -j 1 -o j1.csv
expect_status 0 "lhs -j 1"
run sweep $LHS -j 2 -o j2.csv
expect_status 0 "lhs -j 2"
checks=$((checks + 1))
cmp -s j1.csv j2.csv || fail "-j 1 and -j 2 files differ: $(diff j1.csv j2.csv | head -3)"
checks=$((checks + 1))
[ "$(grep -vc '^#' j1.csv)" -eq 9 ] || fail "8 rows and the column line"
run sweep $LHS -j 2 -o j2.csv
expect_status 73 "-o over an existing file"
expect_stderr_line "j2.csv: exists (not overwritten)" "-o refuses without --force"
run sweep $LHS -j 2 -o j2.csv --force
expect_status 0 "--force"

# -- shards and merge ------------------------------------------------------
for k in 0 1 2; do
	run sweep $LHS -j 1 --shard $k/3 -o shard$k.csv
	expect_status 0 "shard $k/3"
done
checks=$((checks + 1))
grep -q '^# shard: 1/3$' shard1.csv || fail "a shard says which it is"
checks=$((checks + 1))
[ "$(grep -v '^#' shard1.csv | cut -d, -f1 | tail -n +2 | tr '\n' ' ')" = "1 4 7 " ] ||
	fail "shard 1/3 holds runs 1 4 7"
run sweep --merge shard2.csv shard0.csv shard1.csv -o merged.csv
expect_status 0 "merge"
checks=$((checks + 1))
cmp -s merged.csv j1.csv || fail "merged shards differ from the one-process file"
run sweep --merge shard0.csv shard1.csv
expect_status 65 "merge with a shard missing"
expect_stderr_line "2 of 8 runs are in none of the files: run 2, 5" "missing runs named"
grep -v '^#' shard1.csv | tail -n +2 | head -n 1 >dup.txt
cp shard2.csv shard2dup.csv
cat dup.txt >>shard2dup.csv
run sweep --merge shard0.csv shard1.csv shard2dup.csv
expect_status 65 "merge with a run twice"
# (both torsos: the header has the "# paper:" line too)
expect_stderr_line "shard2dup.csv:16: run 1 is also at shard1.csv:14" "the doubled run, both places"
sed 's/--seed 7/--seed 8/' shard2.csv >shard2other.csv
run sweep --merge shard0.csv shard1.csv shard2other.csv
expect_status 65 "merge of another study's shard"
expect_stderr_line "header differs" "headers must agree"

# -- interrupted, then resumed ---------------------------------------------
# 200 runs, stopped once the first rows reach the file: a fixed sleep (it
# was 0.3 s for 40 runs) let a fast run finish them all before the signal
SOB="--design sobol -n 200 --vary backset --vary friction"
run sweep $SOB -j 2 -o full.csv
expect_status 0 "sobol 200"
"$TORSOLAB" sweep $SOB -j 2 -o part.csv 2>part.err &
pid=$!
i=0
while [ "$i" -lt 400 ] && kill -0 $pid 2>/dev/null; do
	[ "$(cat part.csv.tmp.* 2>/dev/null | grep -vc '^#')" -ge 2 ] && break
	sleep 0.02
	i=$((i + 1))
done
kill -TERM $pid 2>/dev/null
wait $pid
st=$?
checks=$((checks + 1))
if [ "$st" -eq 130 ]; then
	grep -q '^# incomplete: [0-9]* of 200 runs' part.csv || fail "an interrupted file says so"
	grep -q 'stopped by signal 15' part.err || fail "the stop is reported: $(cat part.err)"
	checks=$((checks + 1))
	[ "$(grep -vc '^#' part.csv)" -lt 201 ] || fail "interrupted, yet every row is there"
elif [ "$st" -ne 0 ]; then
	fail "interrupted sweep: status $st, expected 130 (or 0 if it finished first)"
fi
ls part.csv.tmp.* >/dev/null 2>&1 && fail "a temporary file left behind"
run sweep $SOB -j 2 --resume part.csv
expect_status 0 "resume"
checks=$((checks + 1))
cmp -s part.csv full.csv || fail "resumed file differs from the uninterrupted one"
run sweep --design sobol -n 40 --vary backset -j 2 --resume part.csv
expect_status 65 "resume with other options"
expect_stderr_line "part.csv: its header differs from this command's" "resume checks the header"

# -- a failed run says why -------------------------------------------------
run sweep --vary seat:contact.friction=-0.5:0.5:3 -j 2
expect_status 0 "a study with an impossible value"
checks=$((checks + 1))
grep -q "^0,-0.5,,.*,range 'seat:contact.friction': \[contact\] friction must be >= 0 (got -0.5)$" \
	"$TMPD/out" || fail "row 0 has empty metrics and its reason: $(grep '^0,' "$TMPD/out" | tail -c 200)"
checks=$((checks + 1))
grep -q '^2,0.5,[0-9].*,ok$' "$TMPD/out" || fail "row 2 ran"
checks=$((checks + 1))
grep -v '^#' "$TMPD/out" | grep -qi nan && fail "a NaN in a study file"

# -- analyse -----------------------------------------------------------------
run sweep --design saltelli -n 4 --vary backset --vary friction -j 2 -o sal.csv
expect_status 0 "saltelli 4 x 4"
checks=$((checks + 1))
[ "$(grep -vc '^#' sal.csv)" -eq 17 ] || fail "saltelli: 16 runs"
run sweep --analyse sal.csv --bootstrap 50
expect_status 0 "analyse"
expect_stdout "metric,value,S1,S1_low,S1_high,ST,ST_low,ST_high,base_rows,note" "Sobol columns"
expect_stdout "flexible.nic_max,backset," "NIC against the backset"
run sweep --analyse j1.csv
expect_status 0 "analyse an lhs file"
expect_stdout "metric,value,SRC,R2,runs,note" "SRC columns"
# failed runs are left out, and --analyse says where they lie (a soft T1 neck
# stalls the settling: both failures at the low end of its range)
run sweep --vary T1.stiffness=9.11:200:3 --vary backset=0.03:0.05:2 -o fail.csv
expect_status 0 "a study with failing runs"
run sweep --analyse fail.csv
expect_status 0 "analyse a study with failing runs"
expect_stdout "# failed runs: 2 of 6, left out; their median place in each range (0 low, 1 high): T1.stiffness 0.00 backset 0.50" \
	"where the failed runs lie"
run sweep --analyse "$SEAT"
expect_status 65 "analyse a seat file"
expect_stderr_line "paper-seat.ini:" "names the file and line"

# -- accept (rejection ABC over a study of both torsos) ----------------------
run sweep --torso both --design lhs -n 6 --vary backset --vary friction -j 2 -o both.csv
expect_status 0 "a study of both torsos"
checks=$((checks + 1))
head -n 20 both.csv | grep -q '^run,.*,paper.t1_peak_points,paper.t1_slope_points,paper.c1_t1_flexible_mm,paper.c1_t1_rigid_mm,paper.patterns,paper.distance,paper.accept,status$' ||
	fail "both torsos: the paper.* columns before status"
# the distance column is max(|points| / 10, |mm| / 15) of the four before it
checks=$((checks + 1))
awk -F, '/^run,/ { for (i = 1; i <= NF; i++) c[$i] = i; next } /^#/ { next }
	{ a = $c["paper.t1_peak_points"] / 10; b = $c["paper.t1_slope_points"] / 10;
	  d = $c["paper.c1_t1_flexible_mm"] / 15; e = $c["paper.c1_t1_rigid_mm"] / 15;
	  m = 0; if (a < 0) a = -a; if (b < 0) b = -b; if (d < 0) d = -d; if (e < 0) e = -e;
	  m = a; if (b > m) m = b; if (d > m) m = d; if (e > m) m = e;
	  x = m - $c["paper.distance"]; if (x < 0) x = -x; if (x > 1e-6 * (1 + m)) bad++ }
	END { exit bad > 0 }' both.csv || fail "paper.distance is not the max norm of its summaries"
run sweep --accept both.csv --bins 4
expect_status 0 "accept"
expect_stdout "# accepted: " "accept gives the accepted share"
expect_stdout "value,prior_low,prior_high,accepted,mean,sd,min,q05,q25,median,q75,q95,max,median_in_range" "accept: per-value columns"
expect_stdout "backset,0.02,0.085," "accept: the backset's prior range"
expect_stdout "value,bin,bin_low,bin_high,prior_runs,accepted_runs" "accept: bins"
expect_stdout "closest,run,distance,backset,friction" "accept: the closest runs"
# tolerances wide enough to take every run with the paper's patterns
run sweep --accept both.csv --abc-points 1e6 --abc-mm 1e6
expect_status 0 "accept, wide tolerances"
checks=$((checks + 1))
want=$(awk -F, '/^run,/ { for (i = 1; i <= NF; i++) c[$i] = i; next } /^#/ { next }
	$NF == "ok" && $c["paper.patterns"] == 1 { n++ } END { print n + 0 }' both.csv)
grep -q "^# accepted: $want of 6 runs" "$TMPD/out" ||
	fail "wide tolerances accept the $want runs with the paper's patterns: $(grep accepted "$TMPD/out")"
run sweep --accept sal.csv
expect_status 65 "accept a one-torso study"
expect_stderr_line "--accept needs a study of both torsos" "accept says why"
run sweep --accept both.csv --abc-points 0
expect_status 2 "accept with a zero tolerance"
# options that do nothing in a mode are refused, not ignored
for opts in "--analyse both.csv --levels 3" "--merge both.csv --vary backset" \
	"--accept both.csv --seed 3" "--vary backset --bootstrap 10" \
	"--analyse both.csv --bins 3" "--vary backset --abc-mm 5"; do
	# shellcheck disable=SC2086  # a list of options
	run sweep $opts
	expect_status 2 "sweep $opts"
	expect_stderr_line "does not apply to" "sweep $opts: its message"
done
run sweep --accept both.csv --analyse both.csv
expect_status 2 "accept and analyse together"

# -- bad input: one line, documented status --------------------------------
run sweep --vary nosuch
expect_status 2 "unknown name"
expect_stderr_line "'nosuch' is neither a range of the ranges file nor a parameter's name" "unknown name"
run sweep --vary seat:backrest.stiff=1:2
expect_status 2 "unknown key"
expect_stderr_line "[backrest] has no numeric key 'stiff'" "unknown key"
run sweep --vary backset=0.08:0.02
expect_status 2 "low above high"
expect_stderr_line "LOW 0.08 must be below HIGH 0.02" "low above high"
run sweep --vary backset=0.02
expect_status 2 "one bound"
run sweep --design lhs --vary backset=0.02:0.08:3
expect_status 2 "levels outside a grid"
run sweep --design cube --vary backset
expect_status 2 "unknown design"
run sweep --vary backset --shard 3/3
expect_status 2 "shard K >= N"
run sweep --vary backset -j 0
expect_status 2 "-j 0"
run sweep --merge nonexistent.csv
expect_status 66 "merge of a missing file"
run sweep
expect_status 2 "nothing varied"
expect_stderr_line "nothing varied" "nothing varied"
# run 940 of doc/impact-comparison.md's calibration study: the fast settle
# (30 ms steps, the Newton walk keeping its Jacobian) stalls on it, the slow
# one it falls back to settles it (impact_settle.c), as before the speed-up
run sweep --ranges --torso both --design saltelli --base random -n 345 --seed 12 \
	--shard 940/10005 -j 1
expect_status 0 "one row of the calibration study"
checks=$((checks + 1))
grep -v '^#' "$TMPD/out" | awk -F, 'NR == 2 { exit !($1 == 940 && $NF == "ok") }' ||
	fail "run 940 settles: $(grep -v '^#' "$TMPD/out" | sed -n 2p | awk -F, '{print $1, $NF}')"

# a settling whose 50th Newton iteration is the one that converges is a rest
# point, not a failure (impact_settle.c; run 9 of this study failed with
# "did not converge in 50 iterations (largest generalised force 1.59e-12)"),
# and no run of the study fails with a force below the tolerance (1e-8)
run sweep --design lhs -n 200 --ranges --seed 1 --torso flexible -j 2
expect_status 0 "200-run Latin hypercube"
grep -v '^#' "$TMPD/out" >lhs200.csv
checks=$((checks + 1))
awk -F, '$1 == 9 { exit !($NF == "ok") }' lhs200.csv ||
	fail "run 9 settles: $(awk -F, '$1 == 9 { print $NF }' lhs200.csv)"
checks=$((checks + 1))
bad=$(sed -n 's/.*did not converge.*largest generalised force \([^)]*\)).*/\1/p' lhs200.csv |
	awk '$1 < 1e-8')
[ -z "$bad" ] || fail "settlings refused below the tolerance: $bad"

finish
