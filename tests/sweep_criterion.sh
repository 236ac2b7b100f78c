#!/bin/sh
# sweep_criterion.sh - torsolab sweep --analyse FILE --criterion: the share of
# a study's runs that meet a stated criterion and the runs that do, against
# the same count made here with awk from the file's own columns (a bound on
# a metric, on a varied value, a text column's pattern, all at once); the
# conditions' errors give one line and exit 2.
. "${top_srcdir:-..}/tests/lib.sh"
cd "$TMPD" || exit 1

run sweep --torso both --vary backset=0.02:0.08:3 --vary friction=0.3:0.5:2 -j 2 -o both.csv
expect_status 0 "the study"
cols=$(grep '^run,' both.csv)
column() { echo "$cols" | tr ',' '\n' | grep -n "^$1\$" | cut -d: -f1; }
nic=$(column flexible.nic_max)
pat=$(column flexible.head_torso_rotation_pattern)
nf=$(echo "$cols" | tr ',' '\n' | wc -l)
# the median flexible NIC of the ok runs: a bound some runs meet and some do not
bound=$(awk -F, -v c="$nic" -v nf="$nf" '!/^#/ && !/^run,/ && $nf == "ok" { print $c }' both.csv |
	sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
want=$(awk -F, -v c="$nic" -v b="$bound" -v nf="$nf" \
	'!/^#/ && !/^run,/ && $nf == "ok" && $c != "" && $c + 0 <= b + 0 { print $1 }' both.csv)
nok=$(awk -F, -v nf="$nf" '!/^#/ && !/^run,/ && $nf == "ok"' both.csv | wc -l)
nwant=$(echo "$want" | grep -c .)

run sweep --analyse both.csv --criterion "flexible.nic_max<=$bound"
expect_status 0 "a bound on a metric"
expect_stdout "# met by $nwant of the $nok runs that ended ok" "the count"
checks=$((checks + 1))
[ "$(grep -v '^#' "$TMPD/out" | tail -n +2 | cut -d, -f1)" = "$want" ] ||
	fail "the runs listed are not those with flexible.nic_max <= $bound: $(cat "$TMPD/out")"
checks=$((checks + 1))
[ "$nwant" -ge 1 ] && [ "$nwant" -lt "$nok" ] || fail "the median bound should split the runs"

# a varied value and a metric at once, the metric by its short name (ambiguous with both torsos)
run sweep --analyse both.csv --criterion 'nic_max<=100'
expect_status 2 "a short name in a study of both torsos"
expect_stderr_line "torsolab sweep: --criterion 'nic_max<=100': flexible.nic_max or rigid.nic_max? (see 'torsolab help sweep')" "ambiguous"
want2=$(awk -F, -v c="$nic" -v b="$bound" -v nf="$nf" \
	'!/^#/ && !/^run,/ && $nf == "ok" && $2 + 0 <= 0.05 && $c != "" && $c + 0 >= b + 0 { print $1 }' both.csv)
run sweep --analyse both.csv --criterion 'backset <= 0.05' --criterion "flexible.nic_max>=$bound"
expect_status 0 "a value and a metric"
checks=$((checks + 1))
[ "$(grep -v '^#' "$TMPD/out" | tail -n +2 | cut -d, -f1)" = "$want2" ] ||
	fail "backset <= 0.05 and nic >= $bound: not the runs awk finds: $(cat "$TMPD/out")"
expect_stdout "# alone: backset <= 0.05: 4 of $nok" "each condition's own count (2 of 3 levels x 2)"

# a text column: the flexible torso's rotation pattern
p1=$(awk -F, -v c="$pat" -v nf="$nf" '!/^#/ && !/^run,/ && $nf == "ok" { print $c; exit }' both.csv)
want3=$(awk -F, -v c="$pat" -v p="$p1" -v nf="$nf" \
	'!/^#/ && !/^run,/ && $nf == "ok" && $c == p { print $1 }' both.csv)
run sweep --analyse both.csv --criterion "flexible.head_torso_rotation_pattern=$p1"
expect_status 0 "a text column"
checks=$((checks + 1))
[ "$(grep -v '^#' "$TMPD/out" | tail -n +2 | cut -d, -f1)" = "$want3" ] ||
	fail "pattern = $p1: not the runs awk finds"

# errors: one line, exit 2 (usage: torsolab(1) EXIT STATUS)
for spec in 'flexible.nic_max' 'flexible.nic_max<=x' 'nosuch<=1' 'flexible.nic_max=R' \
	'flexible.head_torso_rotation_pattern<=1' '<=3'; do
	run sweep --analyse both.csv --criterion "$spec"
	expect_status 2 "--criterion '$spec'"
	checks=$((checks + 1))
	[ "$(wc -l <"$TMPD/err")" -eq 1 ] || fail "--criterion '$spec': not one line: $(cat "$TMPD/err")"
done
run sweep --vary backset --criterion 'flexible.nic_max<=1'
expect_status 2 "--criterion without --analyse"
finish
