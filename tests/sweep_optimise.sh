#!/bin/sh
# sweep_optimise.sh - torsolab sweep --optimise on the rear impact with a
# small budget: the optimum is no worse than the start, meets its
# constraint, stays in the ranges, is the row the file of every run holds,
# and equals a separate `impact --metrics` run of the reported values (the
# re-run check); bad input gives one line and the documented status.  The
# optimiser itself against known minima: tests/test_optimise.c.
. "${top_srcdir:-..}/tests/lib.sh"
cd "$TMPD" || exit 1

SEAT=$top_srcdir/data/seats/paper-seat.ini
BOUND=3.3

run sweep --optimise --vary backset --vary friction --constraint "rebound_velocity<=$BOUND" \
	--budget 30 -o runs.csv
expect_status 0 "optimise NIC over backset and friction"
cp "$TMPD/out" report.txt
best=$(sed -n 's/^optimum: run \([0-9]*\)$/\1/p' report.txt)
checks=$((checks + 1))
[ -n "$best" ] || fail "the report names the optimum's run: $(cat report.txt)"
checks=$((checks + 1))
grep -q "^# optimum: run $best\$" runs.csv || fail "the file names the same run"
cols=$(grep '^run,' runs.csv)
col() { echo "$cols" | tr ',' '\n' | grep -n "^$1\$" | cut -d: -f1; }
cnic=$(col flexible.nic_max)
creb=$(col flexible.rebound_velocity)
cstat=$(echo "$cols" | tr ',' '\n' | wc -l)
row=$(grep "^$best," runs.csv)
row0=$(grep '^0,' runs.csv)
nic=$(echo "$row" | cut -d, -f"$cnic")
nic0=$(echo "$row0" | cut -d, -f"$cnic")
reb=$(echo "$row" | cut -d, -f"$creb")
bs=$(echo "$row" | cut -d, -f2)
fr=$(echo "$row" | cut -d, -f3)

# -- the start is the files' values, the optimum no worse and feasible -----
checks=$((checks + 1))
[ "$(echo "$row0" | cut -d, -f2-3)" = "0.063,0.4" ] || fail "run 0 is the seat file's values: $row0"
checks=$((checks + 1))
awk -v a="$nic" -v b="$nic0" 'BEGIN { exit !(a <= b) }' ||
	fail "optimum NIC $nic is worse than the start's $nic0"
checks=$((checks + 1))
awk -v a="$nic" -v b="$nic0" 'BEGIN { exit !(a < 0.97 * b) }' ||
	fail "30 runs lower NIC by at least 3 % ($nic0 -> $nic)"
checks=$((checks + 1))
awk -v r="$reb" -v b="$BOUND" 'BEGIN { exit !(r <= b) }' ||
	fail "the optimum's rebound velocity $reb breaks <= $BOUND"
checks=$((checks + 1))
echo "$row" | grep -q ',ok$' || fail "the optimum is a run that ended: $row"
# the report prints the row's numbers
checks=$((checks + 1))
grep -q "^flexible.nic_max \[m^2/s^2\]  *$nic0  *$nic *\$" report.txt ||
	fail "the report's NIC line is the rows' (start $nic0, optimum $nic): $(grep nic_max report.txt | head -1)"
checks=$((checks + 1))
grep -q "^flexible.rebound_velocity \[m/s\]  .* $reb  *<= $BOUND: met\$" report.txt ||
	fail "the report's constraint line: $(grep rebound report.txt | head -1)"

# -- every run in the ranges, counted as reported ----------------------------
checks=$((checks + 1))
awk -F, '!/^#/ && $1 != "run" && ($2 < 0.02 || $2 > 0.085 || $3 < 0.3 || $3 > 0.5) { bad++ }
	END { exit bad > 0 }' runs.csv || fail "a run outside backset 0.02-0.085, friction 0.3-0.5"
nrows=$(grep -c '^[0-9]' runs.csv)
checks=$((checks + 1))
grep -q "^runs: $nrows (search [0-9]* of a budget of 30, " report.txt ||
	fail "the report counts the file's $nrows runs: $(grep '^runs:' report.txt)"
search=$(sed -n 's/^runs: [0-9]* (search \([0-9]*\) .*/\1/p' report.txt)
checks=$((checks + 1))
[ "$search" -le 30 ] || fail "the search ran $search runs for a budget of 30"
checks=$((checks + 1))
[ "$(awk -F, -v n="$cstat" '!/^#/ && $1 != "run" && NF != n' runs.csv | wc -l)" -eq 0 ] ||
	fail "every row has the sweep's $cstat columns"
grep -q '^# design: optimise n='"$nrows"' values=2 runs='"$nrows"' ' runs.csv ||
	fail "the design line: optimise, $nrows runs"
checks=$((checks + 1))

# -- the re-run check: impact --metrics at the reported values ---------------
sed -e "s/^backset = 0.063 /backset = $bs /" -e "s/^friction = 0.4 /friction = $fr /" "$SEAT" >best.ini
checks=$((checks + 1))
grep -q "^backset = $bs " best.ini && grep -q "^friction = $fr " best.ini ||
	fail "the optimum's values written into a seat file"
run impact --metrics -s best.ini
expect_status 0 "impact at the optimum"
checks=$((checks + 1))
[ "$(grep '^nic_max,' "$TMPD/out" | cut -d, -f3)" = "$nic" ] ||
	fail "impact --metrics NIC $(grep '^nic_max,' "$TMPD/out") differs from the optimum's $nic"
checks=$((checks + 1))
[ "$(grep '^rebound_velocity,' "$TMPD/out" | cut -d, -f3)" = "$reb" ] ||
	fail "impact --metrics rebound $(grep '^rebound_velocity,' "$TMPD/out") differs from $reb"

# -- the same command gives the same file ------------------------------------
run sweep --optimise --vary backset --vary friction --constraint "rebound_velocity<=$BOUND" \
	--budget 30 -o again.csv
expect_status 0 "again"
checks=$((checks + 1))
cmp -s runs.csv again.csv || fail "the search is deterministic: $(diff runs.csv again.csv | head -3)"

# -- a metric by its column, a >= constraint, no constraint met ---------------
run sweep --optimise=flexible.t1_ax_sled_peak --vary backset --constraint 'nic_max>=100' \
	--budget 8 --near 0
expect_status 1 "a constraint no run meets"
expect_stderr_line "no run met every constraint" "says so"
expect_stdout "(no run met every constraint: the least violating one)" "reports the least violating"

# -- failed runs on the way: a range half of which the seat refuses ---------------
# (the rebound falls with friction, so the search runs into friction < 0)
run sweep --optimise=rebound_velocity --vary seat:contact.friction=-0.3:0.5 --budget 15 \
	--step 0.3 -o fail.csv
expect_status 0 "a search through failing runs"
nf=$(grep -v '^#' fail.csv | tail -n +2 | grep -vc ',ok$')
checks=$((checks + 1))
[ "$(grep -c "friction must be >= 0" fail.csv)" -ge 1 ] || fail "some runs failed on the way"
checks=$((checks + 1))
grep -q "; $nf failed; " "$TMPD/out" || fail "the report counts the file's $nf failed runs: $(grep '^runs:' "$TMPD/out")"
best=$(sed -n 's/^optimum: run \([0-9]*\)$/\1/p' "$TMPD/out")
row=$(grep "^$best," fail.csv)
checks=$((checks + 1))
echo "$row" | grep -q ',ok$' || fail "the optimum is a run that ended: $row"
checks=$((checks + 1))
awk -v f="$(echo "$row" | cut -d, -f2)" 'BEGIN { exit !(f >= 0 && f < 0.1) }' ||
	fail "the optimum lies next to the failures, at friction >= 0: $row"

# -- a start outside the range given is clamped into it ----------------------------
run sweep --optimise --vary backset=0.02:0.05 --budget 6 --near 0
expect_status 0 "a range that leaves out the file's value"
expect_stdout "0.02 .. 0.05; start clamped from the file's 0.063" "the clamp is reported"
checks=$((checks + 1))
grep -q '^backset \[m\]  *0.05  ' "$TMPD/out" || fail "the start is the range's end: $(grep '^backset' "$TMPD/out")"

# -- bad input -------------------------------------------------------------------
run sweep --optimise --vary backset --constraint 'rebound_velocity<4'
expect_status 2 "a constraint without <= or >="
expect_stderr_line "--constraint 'rebound_velocity<4': NAME<=VALUE or NAME>=VALUE" "syntax named"
run sweep --optimise --vary backset --constraint 'rebound<=4'
expect_status 2 "a constraint on no metric"
expect_stderr_line "no metric 'rebound'" "the unknown name"
run sweep --optimise=nic --vary backset
expect_status 2 "an unknown metric"
expect_stderr_line "--optimise=nic: no such metric" "named"
run sweep --optimise nic_max --vary backset
expect_status 2 "the metric as a separate word"
expect_stderr_line "unexpected argument 'nic_max' (a metric goes --optimise=METRIC)" "the hint"
# two basins of NIC over the backset (30 and 85 mm on the default torso):
# one start from 63 mm finds the upper; Sobol starts find the lower too, and
# the answer is the best of all starts, each start's best listed
run sweep --optimise --vary backset --starts 3 --budget 300
expect_status 0 "three starts"
expect_stdout "starts: 3 of 3 searched" "the starts are reported"
checks=$((checks + 1))
awk '/^  start  0: best run/ { s0 = $(NF - 1) + 0 }
	/^flexible.nic_max/ { opt = $4 + 0 }
	/^  start  [12]: best run/ { v = $(NF - 1) + 0; if (min == "" || v < min) min = v }
	END { exit !(opt <= s0 && opt <= min + 1e-9 && min < s0 - 0.5) }' "$TMPD/out" ||
	fail "the optimum is the best start's, and a Sobol start beats the first by 0.5: $(grep -E '^  start|^flexible.nic' "$TMPD/out")"
run sweep --optimise --vary backset --starts 65
expect_status 2 "more starts than the limit"
run sweep --optimise=flexible.nkm_case --vary backset
expect_status 2 "a text column is no metric"
run sweep --optimise --vary backset -j 2
expect_status 2 "-j with --optimise"
expect_stderr_line "-j do not apply" "why"
run sweep --optimise --vary backset=0.02:0.08:4
expect_status 2 "grid levels with --optimise"
run sweep --vary backset --budget 10
expect_status 2 "--budget without --optimise"
expect_stderr_line "belong to --optimise" "why"
run sweep --optimise --vary backset --budget 1
expect_status 2 "a budget below a simplex"
run sweep --optimise --vary backset --budget 10 -o runs.csv
expect_status 73 "-o over an existing file"
expect_stderr_line "runs.csv: exists (not overwritten)" "refused before any run"
run sweep --optimise --vary seat:contact.friction=-0.5:-0.1 --budget 5
expect_status 65 "a start that fails"
expect_stderr_line "the start point failed (run 0: range 'seat:contact.friction': [contact] friction must be >= 0 (got -0.1))" "why, from its row"

finish
