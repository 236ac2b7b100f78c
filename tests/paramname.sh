#!/bin/sh
# paramname.sh - one name, one parameter (core/paramref.h) across the faces:
# sweep --vary with the canonical name and with each alias (the ranges'
# address, SEGMENT.KEY, the application's label k(T6)) gives the same rows
# and the same section and key on the header's value line; a lesson
# expression reads the same value under both of its spellings; a misspelt
# name is one line with "did you mean" and the usage status.
. "${top_srcdir:-..}/tests/lib.sh"
cd "$TMPD" || exit 1

# rows: every line but the header comments and the column line
rows() { grep -v '^#' "$1" | tail -n +2; }

# -- a joint's stiffness under five spellings -------------------------------
i=0
for name in T6.stiffness model:segment/upper_torso.stiffness \
	"model:segment upper_torso.stiffness" upper_torso.stiffness 'k(T6)'; do
	i=$((i + 1))
	out=k$i.csv
	run sweep --vary "$name=400:2400:3" -j 2 -o "$out"
	expect_status 0 "sweep --vary $name"
	checks=$((checks + 1))
	grep -v '^#' "$out" | head -n 1 | grep -qF "run,$name,flexible." ||
		fail "$name: the column is the name as written"
done
rows k1.csv >want.txt
checks=$((checks + 1))
[ "$(wc -l <want.txt)" -eq 3 ] || fail "three rows: $(wc -l <want.txt)"
checks=$((checks + 1))
[ "$(cut -d, -f2 want.txt | tr '\n' ' ')" = "400 1400 2400 " ] ||
	fail "the stiffness column: $(cut -d, -f2 want.txt | tr '\n' ' ')"
for f in k2.csv k3.csv k4.csv k5.csv; do
	rows "$f" >got.txt
	checks=$((checks + 1))
	cmp -s want.txt got.txt || fail "$f: rows differ from T6.stiffness's"
done
# the rows moved with the stiffness (not all alike): the test can fail
checks=$((checks + 1))
[ "$(cut -d, -f3 want.txt | sort -u | wc -l)" -eq 3 ] || fail "T1 peaks differ by stiffness"
# the value line says the file's section and key, whatever the spelling (the file
# format is unchanged: --resume and --merge compare header lines byte for byte)
checks=$((checks + 1))
grep -qxF '# value T6.stiffness: model [segment upper_torso] stiffness from 400 to 2400 N m/rad' \
	k1.csv || fail "canonical: $(grep '^# value' k1.csv)"
checks=$((checks + 1))
grep -qxF '# value model:segment/upper_torso.stiffness: model [segment upper_torso] stiffness from 400 to 2400 N m/rad' \
	k2.csv || fail "alias: $(grep '^# value' k2.csv)"

# -- a seat value: the range's name, the address, the canonical name --------
run sweep --vary seat.head_restraint.backset=0.03:0.06:2 -j 2 -o canon.csv
expect_status 0 "seat.head_restraint.backset"
run sweep --vary seat:head_restraint.backset=0.03:0.06:2 -j 2 -o addr.csv
expect_status 0 "seat:head_restraint.backset"
run sweep --vary backset=0.03:0.06:2 -j 2 -o range.csv
expect_status 0 "backset"
rows canon.csv >want.txt
for f in addr.csv range.csv; do
	rows "$f" >got.txt
	checks=$((checks + 1))
	cmp -s want.txt got.txt || fail "$f: rows differ from seat.head_restraint.backset's"
done

# -- the pulse ---------------------------------------------------------------
run sweep --vary pulse.delta_v=12:20:2 -j 2 -o p1.csv
expect_status 0 "pulse.delta_v"
run sweep --vary pulse:delta_v=12:20:2 -j 2 -o p2.csv
expect_status 0 "pulse:delta_v"
rows p1.csv >want.txt
rows p2.csv >got.txt
checks=$((checks + 1))
cmp -s want.txt got.txt || fail "pulse.delta_v and pulse:delta_v differ"

# -- a lesson reads one value under both spellings ---------------------------
run lesson kitazaki --eval 'T6.stiffness - upper_torso.stiffness'
expect_status 0 "lesson --eval of both spellings"
checks=$((checks + 1))
[ "$(cat "$TMPD/out")" = 0 ] || fail "T6.stiffness - upper_torso.stiffness: $(cat "$TMPD/out")"
run lesson kitazaki --eval 'T6.stiffness'
expect_status 0 "lesson --eval T6.stiffness"
checks=$((checks + 1))
awk '{ exit !($1 > 0) }' "$TMPD/out" || fail "T6.stiffness is a stiffness: $(cat "$TMPD/out")"

# -- misspelt names -----------------------------------------------------------
run lesson kitazaki --eval 'T6.stifness'
expect_status 2 "lesson: misspelt key"
expect_stderr_line "did you mean 'T6.stiffness'?" "lesson: misspelt key"
run lesson 7 --eval 'seat.backrest.mas'
expect_status 2 "lesson: misspelt seat key"
expect_stderr_line "did you mean 'seat.backrest.mass'?" "lesson: misspelt seat key"
run sweep --vary T6.stifness=1:2
expect_status 2 "misspelt key"
expect_stderr_line "did you mean 'T6.stiffness'?" "misspelt key"
run sweep --vary bakset
expect_status 2 "misspelt range"
expect_stderr_line "did you mean 'backset'?" "misspelt range"
run sweep --vary gravty=1:2
expect_status 2 "misspelt model key"
expect_stderr_line "did you mean 'gravity'?" "misspelt model key"
run sweep --vary seat.uper.support=1:2
expect_status 2 "misspelt zone"
expect_stderr_line "did you mean 'seat.upper.support'?" "misspelt zone"
run sweep --vary 'k(T6'
expect_status 2 "half a label"
expect_stderr_line "'k(T6'" "half a label"
run sweep --vary T6.locked=0:1
expect_status 2 "a yes/no"
expect_stderr_line "a yes/no, not a number to vary" "a yes/no"

finish
