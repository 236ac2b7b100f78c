#!/bin/sh
# sweep_log.sh - log-uniform values (a ranges file's scale = log, --vary
# NAME=...:log): the shipped recliner range is sampled a decade a level on a
# grid; the header says so in the command and the value line, so --resume
# refuses the same study on a linear scale; --analyse fits its log10;
# --accept bins it in log10; plot sweep draws it on a log axis and maps it in
# log10; a log range through 0 is refused.
. "${top_srcdir:-..}/tests/lib.sh"
cd "$TMPD" || exit 1

run sweep --vary recliner_stiffness --levels 4 -o log.csv
expect_status 0 "a grid of the shipped (log) recliner range"
checks=$((checks + 1))
[ "$(grep -v '^#' log.csv | tail -n +2 | cut -d, -f2 | tr '\n' ' ')" = "3300 33000 330000 3300000 " ] ||
	fail "log grid levels: $(grep -v '^#' log.csv | cut -d, -f2 | tr '\n' ' ')"
checks=$((checks + 1))
grep -q "^# command: .*--vary 'recliner_stiffness=3300:3300000:4:log'" log.csv ||
	fail "the command line does not say :log"
checks=$((checks + 1))
grep -q '^# value recliner_stiffness: seat \[backrest\] recliner_stiffness from 3300 to 3300000 N m/rad, log-uniform$' log.csv ||
	fail "the value line does not say log-uniform: $(grep '^# value' log.csv)"
run sweep --vary recliner_stiffness --levels 4 --resume log.csv
expect_status 0 "resume a complete log study"
run sweep --vary recliner_stiffness=linear --levels 4 --resume log.csv
expect_status 65 "resume on a linear scale"
run sweep --vary recliner_stiffness=linear --levels 4 -o lin.csv
expect_status 0 "the same range on a linear scale"
checks=$((checks + 1))
[ "$(grep -v '^#' lin.csv | tail -n +2 | cut -d, -f2 | tr '\n' ' ')" = "3300 1102200 2201100 3300000 " ] ||
	fail "linear grid levels: $(grep -v '^#' lin.csv | cut -d, -f2 | tr '\n' ' ')"
checks=$((checks + 1))
grep -q 'log-uniform' lin.csv && fail "a linear study marked log-uniform"

# the regression on log10 of a log value
run sweep --design lhs -n 12 --vary recliner_stiffness --vary backset -j 2 -o lhs.csv
expect_status 0 "lhs"
run sweep --analyse lhs.csv
expect_status 0 "analyse"
expect_stdout "# recliner_stiffness is log-uniform: its x_i is log10 of the value" "SRC on log10"
# Latin hypercube in log10: each twelfth of the three decades holds one point
checks=$((checks + 1))
[ "$(grep -v '^#' lhs.csv | tail -n +2 | cut -d, -f2 |
	awk '{ print int(12 * log($1 / 3300) / log(1000)) }' | sort -n | uniq | wc -l)" -eq 12 ] ||
	fail "the log hypercube is not stratified in log10"

# --accept: bins equal in log10
run sweep --torso both --vary recliner_stiffness --levels 3 -o both.csv
expect_status 0 "both torsos"
run sweep --accept both.csv --bins 3
expect_status 0 "accept"
expect_stdout "# recliner_stiffness is log-uniform" "accept says the scale"
expect_stdout "recliner_stiffness,0,3300,33000," "first bin a decade"
expect_stdout "recliner_stiffness,2,330000,3.3e+06," "last bin a decade"

# plot sweep: a log x axis
run plot sweep log.csv --script .
expect_status 0 "plot sweep --script"
checks=$((checks + 1))
grep -q '^set logscale x' torsolab-sweep.gp || fail "plot sweep of a log value: no log x axis"

# plot sweep --map: a log value mapped in log10 (equal cells for its decades)
run sweep --vary recliner_stiffness --vary backset --levels 3 -o map.csv
expect_status 0 "a grid of a log and a linear value"
run plot sweep map.csv --map --script .
expect_status 0 "plot sweep --map --script"
checks=$((checks + 1))
grep -q "^set xlabel 'log10 recliner_stiffness \[N m/rad\]'" torsolab-sweep-map.gp ||
	fail "the map's x axis does not say log10: $(grep xlabel torsolab-sweep-map.gp)"
checks=$((checks + 1))
[ "$(awk '/map x y z/ { m = 1; next } m && NF == 3 { print $1 } m && NF == 0 { exit }' \
	torsolab-sweep-map.dat | tr '\n' ' ')" = "3.51851394 5.01851394 6.51851394 " ] ||
	fail "the map's x nodes are not log10 of 3300, 1.04e5, 3.3e6: $(grep -A3 'map x y z' torsolab-sweep-map.dat)"

# refusals
run sweep --vary pivot_x=log
expect_status 2 "a log range through 0"
expect_stderr_line "a log scale needs LOW > 0" "log through 0"
run sweep --vary backset=0.02:0.08:3:logarithmic
expect_status 2 "an unknown scale"
finish
