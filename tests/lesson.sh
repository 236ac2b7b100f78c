#!/bin/sh
# lesson.sh - `torsolab lesson`: the listing, finding lessons by number and
# name, printing, --eval, --check on every shipped lesson (each task fails
# before its solution, holds after it, enforces its @change rule), --check's
# verdict on broken lessons, the manual's list of quantities, exit statuses.
. "${top_srcdir:?}/tests/lib.sh"

# A data directory whose lessons/ is the source tree's, so an installed copy
# elsewhere can never be what is tested.
mkdir -p "$TMPD/data"
ln -s "$top_srcdir/lessons" "$TMPD/data/lessons"
ln -s "$top_srcdir/data/models" "$TMPD/data/models"
ln -s "$top_srcdir/data/targets" "$TMPD/data/targets"
TORSOLAB_DATADIR="$TMPD/data"
export TORSOLAB_DATADIR

# --- every shipped lesson works (the heart of this test) ---
run lesson --check
expect_status 0 "lesson --check on the shipped lessons"
checks=$((checks + 1))
grep -q '^FAIL' "$TMPD/out" && fail "lesson --check: $(grep '^FAIL' "$TMPD/out")"
[ -s "$TMPD/err" ] && fail "lesson --check wrote to stderr: $(head -5 "$TMPD/err")"
nlessons=$(ls "$top_srcdir"/lessons/*.txt | wc -l)
expect_stdout "$nlessons lessons," "lesson --check counts every lesson"
checks=$((checks + 1))
[ "$nlessons" -ge 8 ] || fail "only $nlessons lessons (at least 8 wanted)"

# --- listing and finding ---
run lesson
expect_status 0 "lesson (list)"
expect_stdout "Lessons in $TMPD/data/lessons:" "the list names its directory"
expect_stdout " 1  01-pendulum" "lesson 1 is listed by number and name"
checks=$((checks + 1))
n=$(grep -c '^ *[0-9][0-9]*  [0-9][0-9]-' "$TMPD/out")
[ "$n" -eq "$nlessons" ] || fail "list shows $n of $nlessons lessons"

for spec in 1 01 pendulum 01-pendulum 01-pendulum.txt "$top_srcdir/lessons/01-pendulum.txt"; do
	run lesson "$spec"
	expect_status 0 "lesson $spec"
	expect_stdout "One joint, one mode" "lesson $spec prints lesson 1"
done
run lesson 99
expect_status 66 "lesson 99"
expect_stderr_line "no lesson '99'" "lesson 99 message"

# --- learning objectives (@objective): shown, listed, required of the course ---
run lesson 1
expect_stdout "Learning objectives:" "lesson 1 states its objectives"
expect_stdout "- compute the spring stiffness that puts the mode at a measured frequency" \
	"an objective is a list item at the top of the text"
checks=$((checks + 1))
sed -n '/^Learning objectives:/,/^$/p' "$TMPD/out" | grep -q '^One joint' &&
	fail "the objectives are not before the lesson's text"
run lesson
expect_stdout "      - compute a joint's critical stiffness from det K = 0" \
	"the list shows each lesson's objectives under its title"
# every shipped lesson states two to five
for f in "$top_srcdir"/lessons/*.txt; do
	checks=$((checks + 1))
	n=$(grep -c '^@objective ' "$f")
	[ "$n" -ge 2 ] && [ "$n" -le 5 ] || fail "$f states $n objectives, not 2 to 5"
done
# a lesson of the course without them fails --check; the same file
# outside the lessons directory (a draft) passes
mkdir -p "$TMPD/noobj/lessons"
ln -s "$top_srcdir/lessons/models" "$TMPD/noobj/lessons/models"
ln -s "$top_srcdir/data/models" "$TMPD/noobj/models"
ln -s "$top_srcdir/data/targets" "$TMPD/noobj/targets"
grep -v '^@objective ' "$top_srcdir/lessons/01-pendulum.txt" >"$TMPD/noobj/lessons/01-pendulum.txt"
TORSOLAB_DATADIR="$TMPD/noobj"
run lesson --check
expect_status 1 "lesson --check on a course lesson without @objective"
expect_stderr_line "$TMPD/noobj/lessons/01-pendulum.txt:1: a lesson of the course states its learning objectives" \
	"the missing objectives are named with the file"
expect_stdout "FAIL $TMPD/noobj/lessons/01-pendulum.txt: 3 tasks" "the lesson is marked FAIL"
run lesson --check 1
expect_status 1 "lesson --check 1 without @objective"
TORSOLAB_DATADIR="$TMPD/data"
mkdir -p "$TMPD/draft"
ln -s "$top_srcdir/lessons/models" "$TMPD/draft/models"
cp "$TMPD/noobj/lessons/01-pendulum.txt" "$TMPD/draft/pendulum.txt"
run lesson --check "$TMPD/draft/pendulum.txt"
expect_status 0 "lesson --check on a draft outside the lessons directory without @objective"
# an objective is plain text in the header
printf '@lesson O\n@objective compute {f(1)}\n@model models/head-on-t1.ini\n' >"$TMPD/obj-bad.txt"
run lesson --check "$TMPD/obj-bad.txt"
expect_status 1 "lesson --check on an @objective with a fill-in"
expect_stderr_line "obj-bad.txt:2: @objective is plain text, without fill-ins" "a fill-in in @objective"
printf '@lesson O\n@model models/head-on-t1.ini\n@let x = 1\n@objective late\n' >"$TMPD/draft/obj-bad.txt"
run lesson "$TMPD/draft/obj-bad.txt"
expect_status 65 "@objective after the header"
expect_stderr_line "obj-bad.txt:4: @objective belongs to the lesson's header" "@objective after the header"

# --- printing fills every number from the model ---
run lesson 1
expect_stdout "f = 1.3622 Hz from the formula; the eigensolver: f(1) = 1.3622 Hz" \
	"lesson 1 shows formula and eigensolver side by side"
expect_stdout "Task 1: Tune the neck to the in-vivo mode" "task title"
expect_stdout "no: f(1) is 1.362, wanted: hidden until you predict" \
	"task state at the start, the goal held back until the prediction"
expect_stdout "You may change: T1.stiffness" "the change rule is shown"
checks=$((checks + 1))
grep -q '[{}]' "$TMPD/out" && fail "unfilled fill-in: $(grep '[{}]' "$TMPD/out" | head -3)"
checks=$((checks + 1))
grep -q 'n/a' "$TMPD/out" && fail "n/a in lesson 1: $(grep 'n/a' "$TMPD/out" | head -3)"

# negative fill-ins keep their sign: gravity's stiffness of an upright chain
# is negative (it destabilises), and mode 2 turns the two joints apart
run lesson 2 --print
checks=$((checks + 1))
grep -q 'the tool:  Kg(S2,S2) = -[0-9]' "$TMPD/out" ||
	fail "lesson 2: Kg(S2,S2) is not negative: $(grep 'the tool:' "$TMPD/out")"
run lesson 3 --print
checks=$((checks + 1))
tr '\n' ' ' <"$TMPD/out" | grep -q 'against each other (-[0-9]' ||
	fail "lesson 3: mode 2's ratio is not negative: $(grep -A1 'against each' "$TMPD/out")"

run lesson 1 --solutions
expect_status 0 "lesson 1 --solutions"
expect_stdout "ok: f(1) is 1.3, wanted 1.3 (1.29 to 1.31)" "solution meets task 1"
expect_stdout "k = 19.87 N m/rad." "the done text shows the solved stiffness"

# --- --eval: the solved stiffness is the inverted formula ---
run lesson 1 --eval 'T1.stiffness' --after 1
expect_status 0 "lesson 1 --eval --after 1"
checks=$((checks + 1))
want=$(awk 'BEGIN { pi = atan2(0, -1); M = 0.0566 + 6.2 * 0.137^2;
	printf "%.6f", (2 * pi * 1.3)^2 * M + 6.2 * 9.80665 * 0.137 }')
got=$(awk '{ printf "%.6f", $1 }' "$TMPD/out")
[ "$got" = "$want" ] || fail "solved T1 stiffness $got, closed form $want"
run lesson 1 --eval 'f(3)'
expect_status 1 "lesson 1 --eval f(3)"
expect_stderr_line "f(3): mode numbers run from 1 to 1" "--eval error message"
run lesson 1 --eval 'f(1) +'
expect_status 2 "lesson 1 --eval syntax error"
expect_stderr_line "torsolab: --eval: expression: expected a number" "--eval syntax message"

# --- with(P, V, EXPR): a what-if on the present state ---
run lesson 1 --eval 'with(T1.stiffness, 2*T1.stiffness, K(T1,T1)) - K(T1,T1) - T1.stiffness'
expect_status 0 "lesson 1 --eval with(...)"
expect_stdout "0" "with() sets the parameter for its expression only"
run lesson 1 --eval 'with(f(1), 2, f(1))'
expect_status 1 "with() of a quantity that is not a parameter"
expect_stderr_line "P must be a parameter" "with()'s first argument is a parameter"

# --- a buckled state has no frequency response: an error with its growth rate ---
# lesson 1's pendulum with k = 1 < m g h: J l^2 + c l + (k - m g h) = 0 has the
# root l = (-c + sqrt(c^2 - 4 J (k - m g h))) / 2J > 0 (J about the pivot)
want=$(awk 'BEGIN { J = 0.0566 + 6.2 * 0.137^2; c = 0.6; d = 1 - 6.2 * 9.80665 * 0.137;
	printf "%.4g", (-c + sqrt(c * c - 4 * J * d)) / (2 * J) }')
for e in 'frf(mass, 2)' 'frf_phase(T1.x, 2)' 'frf_avg(mass, 1, 5)' 'peak_mag(mass, 1)'; do
	run lesson 1 --eval "with(T1.stiffness, 1, $e)"
	expect_status 1 "lesson 1 --eval $e of a buckled pendulum"
	expect_stderr_line "no steady-state response: the posture buckles (undamped mode 1 grows at $want 1/s)" \
		"$e of a buckled pendulum: the reason and the closed-form growth rate $want"
done

# --- sobol_first/sobol_total against a closed form ---
# Y = X1 X2, X1 = k_T1 uniform on [10, 30], X2 = c_T1 uniform on [1, 2],
# independent: V1 = Var X1 (E X2)^2, V2 = (E X1)^2 Var X2, V12 = Var X1
# Var X2 (the product's variance split, Sobol 1993), S_i = V_i/V, ST_i =
# (V_i + V12)/V: 0.675, 0.3, 0.7, 0.325.  Saltelli's design of 4096 base
# rows estimates them to about 3e-3 here; 0.01 is the tolerance.
mkdir -p "$TMPD/sob/models"
cp "$top_srcdir/lessons/models/head-on-t1.ini" "$TMPD/sob/models/"
cat >"$TMPD/sob/sobol.txt" <<EOT
@lesson Sobol closed form
@model models/head-on-t1.ini
@vary T1.stiffness from 10 to 30
@vary T1.damping from 1 to 2
@let y = T1.stiffness*T1.damping
EOT
for spec in "first T1.stiffness V1" "first T1.damping V2" "total T1.stiffness T1" "total T1.damping T2"; do
	set -- $spec
	run lesson "$TMPD/sob/sobol.txt" --eval "sobol_$1(y, $2, 4096)"
	expect_status 0 "sobol_$1(y, $2, 4096)"
	checks=$((checks + 1))
	awk -v got="$(cat "$TMPD/out")" -v which="$3" 'BEGIN {
		e1 = 20; v1 = 400 / 12; e2 = 1.5; v2 = 1 / 12
		V1 = v1 * e2^2; V2 = e1^2 * v2; V12 = v1 * v2; V = V1 + V2 + V12
		want = which == "V1" ? V1 / V : which == "V2" ? V2 / V : which == "T1" ? (V1 + V12) / V : (V2 + V12) / V
		d = got - want; if (d < 0) d = -d
		if (d > 0.01) { printf "%s: %s, closed form %.4f\n", which, got, want; exit 1 } }' \
		>"$TMPD/sob/msg" || fail "sobol_$1(y, $2): $(cat "$TMPD/sob/msg")"
done
run lesson "$TMPD/sob/sobol.txt" --eval 'sobol_first(y, T1.mass, 64)'
expect_status 1 "sobol_first of a value the lesson does not vary"
expect_stderr_line "P is not one of the lesson's @vary values" "sobol_first names the rule"
run lesson "$TMPD/sob/sobol.txt" --eval 'sobol_first(y, T1.stiffness, 1)'
expect_status 1 "sobol_first with one base row"
expect_stderr_line "N must be a whole number from 2 to 4096, not 1" "sobol_first's N"
# an output that fails in one run of the design: an error naming the run
printf '@lesson Fails\n@model models/head-on-t1.ini\n@vary T1.stiffness from 1 to 30\n@let y = sqrt(T1.stiffness - 10)\n' \
	>"$TMPD/sob/fails.txt"
run lesson "$TMPD/sob/fails.txt" --eval 'sobol_first(y, T1.stiffness, 8)'
expect_status 1 "sobol_first of an output that fails in a run"
expect_stderr_line "sobol_first: run 2 of 24 of its design (@vary value 1 = 8.25): sqrt(-1.75)" \
	"the failed run is named with its value"
printf '@lesson Bad vary\n@model models/head-on-t1.ini\n@vary T1.stiffness 10 to 30\n' >"$TMPD/sob/bad.txt"
run lesson "$TMPD/sob/bad.txt"
expect_status 65 "@vary without from"
expect_stderr_line "bad.txt:3: @vary PARAM from LOW to HIGH" "@vary's syntax error names file and line"

# --- the same indices as torsolab sweep --analyse ---
# The lesson's sobol_first/sobol_total are the studies engine's design and
# estimators: for the same values, ranges and base rows they must give what
# `sweep --design saltelli` then `sweep --analyse` give, to the analysis
# file's 4 decimals (here of the rear impact's T1 peak and NIC over the
# frame's stiffness and damping; 4 base rows, 16 impacts: the numbers are
# estimates far from converged, which is not what is compared).
for d in seats pulses ranges; do ln -s "$top_srcdir/data/$d" "$TMPD/data/$d"; done
cat >"$TMPD/sob/impact.txt" <<EOT
@lesson Sobol indices as the sweep's
@model seated-torso
@seat paper-seat
@pulse euroncap-medium
@vary seat.backrest.frame_stiffness from 5e3 to 2e4
@vary seat.backrest.frame_damping from 16.6 to 100
@let t1 = impact(t1_ax_peak)
@let nic = impact(nic_max)
EOT
run sweep --design saltelli -n 4 --vary frame_stiffness=5e3:2e4 --vary frame_damping=16.6:100 \
	-j 1 -o "$TMPD/sob/study.csv"
expect_status 0 "sweep --design saltelli -n 4 over the frame"
run sweep --analyse "$TMPD/sob/study.csv" --bootstrap 10
expect_status 0 "sweep --analyse"
cp "$TMPD/out" "$TMPD/sob/analysis.csv"
for spec in "t1 t1_ax_peak frame_stiffness" "t1 t1_ax_peak frame_damping" \
	    "nic nic_max frame_stiffness" "nic nic_max frame_damping"; do
	set -- $spec
	for idx in first total; do
		run lesson "$TMPD/sob/impact.txt" --eval "sobol_$idx($1, seat.backrest.$3, 4)"
		expect_status 0 "sobol_$idx($1, seat.backrest.$3, 4)"
		got=$(awk '{ printf "%.4f", $1 }' "$TMPD/out")
		col=3; [ "$idx" = total ] && col=6
		want=$(awk -F, -v m="flexible.$2" -v v="$3" -v c="$col" \
			'$1 == m && $2 == v { print $c }' "$TMPD/sob/analysis.csv")
		checks=$((checks + 1))
		[ -n "$want" ] && [ "$got" = "$want" ] ||
			fail "sobol_$idx($1, $3): lesson $got, sweep --analyse '$want'"
	done
done

# --- --check rejects lessons that do not work, one line per failure ---
cat >"$TMPD/trivial.txt" <<EOT
@lesson Broken on purpose
@model models/head-on-t1.ini
@task Cannot fail
@goal f(1) > 0
@solution
@set T1.stiffness = 30
@task Wrong solution
@goal f(1) = 5 within 0.01
@change T1.stiffness
@solution
@set T1.stiffness = 30
EOT
cp "$top_srcdir/lessons/models/head-on-t1.ini" "$TMPD/head-on-t1.ini"
mkdir -p "$TMPD/models" && cp "$TMPD/head-on-t1.ini" "$TMPD/models/"
run lesson --check "$TMPD/trivial.txt"
expect_status 1 "lesson --check on a broken lesson"
checks=$((checks + 1))
[ "$(wc -l <"$TMPD/err")" -eq 2 ] || fail "two failures expected: $(cat "$TMPD/err")"
checks=$((checks + 1))
grep -q "trivial.txt:3: task 1 'Cannot fail': the goal already holds before the solution" \
	"$TMPD/err" || fail "the task that cannot fail is not reported: $(cat "$TMPD/err")"
checks=$((checks + 1))
grep -q "trivial.txt:7: task 2 'Wrong solution': the goal does not hold after the solution" \
	"$TMPD/err" || fail "the wrong solution is not reported: $(cat "$TMPD/err")"
expect_stdout "FAIL $TMPD/trivial.txt: 2 tasks" "FAIL line on stdout"

# --- @claim: what the text states is checked where it stands ---
# A lesson whose claims hold passes; the same lesson with one claim made
# false (as a model change would) fails --check with the claim's line and
# its values: in the introduction, in a task's text, in its @done text.
cat >"$TMPD/claims.txt" <<EOT
@lesson Claims
@model models/head-on-t1.ini
@let Kq = T1.stiffness - head_neck.mass*g*head_neck.cg_axial
Gravity takes some of the spring away,
@claim Kq < T1.stiffness and Kq > 0
but not all of it.
@task Soften
Lower the T1 stiffness until the head rocks at 1.2 Hz.
@claim f(1) > 1.2
@goal f(1) = 1.2 within 0.01
@change T1.stiffness
@predict "Does the net stiffness fall more than k, in per cent?" yes|no: yes if 1 - Kq/start(Kq) > 1 - T1.stiffness/start(T1.stiffness)
@done
The net stiffness fell more than k, in proportion.
@claim 1 - Kq/start(Kq) > 1 - T1.stiffness/start(T1.stiffness)
@claim f(1)/start(f(1)) = sqrt(Kq/start(Kq)) within 0.01%
@solution
@solve T1.stiffness so that f(1) = 1.2
EOT
run lesson --check "$TMPD/claims.txt"
expect_status 0 "lesson --check on claims that hold"
expect_stdout "ok   $TMPD/claims.txt: 1 task" "claims that hold pass"
sed -e 's/^@claim Kq < T1.stiffness and Kq > 0/@claim Kq < T1.stiffness and Kq > T1.stiffness/' \
    -e 's/^@claim f(1) > 1.2/@claim f(1) < 1.2/' \
    -e 's/^@claim 1 - Kq\/start(Kq) > /@claim 1 - Kq\/start(Kq) < /' \
	"$TMPD/claims.txt" >"$TMPD/false-claims.txt"
# expect_stderr TEXT DESCRIPTION: stderr has TEXT on one of its lines
expect_stderr() {
	checks=$((checks + 1))
	grep -qF -- "$1" "$TMPD/err" || fail "$2: stderr lacks '$1': $(cat "$TMPD/err")"
}
run lesson --check "$TMPD/false-claims.txt"
expect_status 1 "lesson --check on false claims"
expect_stderr "false-claims.txt:5: claim does not hold on the lesson's model: Kq is" \
	"a false claim in the introduction names its line"
checks=$((checks + 1))
grep -q "false-claims.txt:5: claim does not hold on the lesson's model: Kq is [0-9.]*, wanted > [0-9.]*\$" \
	"$TMPD/err" || fail "the introduction's claim lacks its values: $(cat "$TMPD/err")"
expect_stderr "false-claims.txt:9: task 1 'Soften': claim does not hold as the task begins: f(1) is 1.362, wanted < 1.2" \
	"a false claim in a task's text, checked as the task begins"
expect_stderr "false-claims.txt:15: task 1 'Soften': claim does not hold after the solution: 1 - Kq/start(Kq) is" \
	"a false claim in the @done text, checked after the solution"
checks=$((checks + 1))
[ "$(wc -l <"$TMPD/err")" -eq 3 ] || fail "three false claims expected: $(cat "$TMPD/err")"
# the claims are the author's: the student does not see them
run lesson "$TMPD/claims.txt" --solutions
expect_status 0 "lesson with claims --solutions"
checks=$((checks + 1))
grep -q '@claim\|Kq' "$TMPD/out" && fail "a claim is shown: $(grep '@claim\|Kq' "$TMPD/out")"
expect_stdout "Gravity takes some of the spring away, but not all of it." \
	"a claim inside a paragraph does not break it"
# @predict: shown with the task; --check verifies its reference answer
expect_stdout "  Predict before editing: Does the net stiffness fall more than k, in per" \
	"the prediction is shown with the task"
expect_stdout "  The model's answer: yes (the reference answer: yes)" \
	"--solutions shows the model's answer after the solution"
sed '/^@predict/s/ > 1 - T1/ < 1 - T1/' "$TMPD/claims.txt" >"$TMPD/false-predict.txt"
run lesson --check "$TMPD/false-predict.txt"
expect_status 1 "lesson --check on a wrong reference answer"
expect_stderr_line "false-predict.txt:12: @predict: the reference answer is 'yes' but after the solution the model says 'no'" \
	"a wrong reference answer names the @predict line"
printf '@lesson P\n@model models/head-on-t1.ini\n@task T\n@predict "Up?" up|up: up if f(1) > 0\n' >"$TMPD/bad-predict.txt"
run lesson --check "$TMPD/bad-predict.txt"
expect_status 1 "lesson --check on a bad @predict"
expect_stderr_line "bad-predict.txt:4: @predict: the two answers are the same" "a bad @predict"
printf '@lesson P\n@model models/head-on-t1.ini\n@task T\n@predict "How far?" number: f(1)\n' >"$TMPD/bad-predict.txt"
run lesson --check "$TMPD/bad-predict.txt"
expect_stderr_line "bad-predict.txt:4: @predict number: EXPR needs 'within TOL'" "a number needs a tolerance"

# a lesson with a syntax error: its FILE:LINE, and the others still checked
printf '@lesson Bad\n@model models/head-on-t1.ini\n@goal f(1) > 0\n' >"$TMPD/bad.txt"
run lesson --check "$TMPD/bad.txt" 1
expect_status 1 "lesson --check on a bad file"
expect_stderr_line "bad.txt:3: @goal belongs inside a task" "syntax error line"
expect_stdout "ok   $TMPD/data/lessons/01-pendulum.txt: 3 tasks" "the good lesson is still checked"
run lesson "$TMPD/bad.txt"
expect_status 65 "lesson with a syntax error"
expect_stderr_line "bad.txt:3: @goal belongs inside a task" "syntax error when printing"

# --- impact(...) is the very run of torsolab impact, flexible and rigid ---
printf '@lesson I\n@model seated-torso\n@seat paper-seat\n@pulse euroncap-medium\n' >"$TMPD/imp.txt"
"$TORSOLAB" impact --metrics >"$TMPD/flex.csv" 2>/dev/null
"$TORSOLAB" impact --torso rigid --metrics >"$TMPD/rigid.csv" 2>/dev/null
for pair in "nic_max:impact(nic_max):flex" "t1_ax_peak:impact(t1_ax_peak):flex" \
	"t1_ax_peak_time:1000*impact(t1_ax_peak_time):flex" \
	"c1_t1_dx_max:1000*impact(c1_t1_dx_max):flex" \
	"nic_max:rigid(impact(nic_max)):rigid" "t1_ax_rise_slope:rigid(impact(t1_ax_rise_slope)):rigid"; do
	metric=${pair%%:*}; rest=${pair#*:}; expr=${rest%:*}; which=${rest##*:}
	run lesson "$TMPD/imp.txt" --eval "$expr"
	expect_status 0 "lesson --eval $expr"
	checks=$((checks + 1))
	want=$(awk -F, -v m="$metric" '$1 == m { printf "%.6g", $3 }' "$TMPD/$which.csv")
	got=$(awk '{ printf "%.6g", $1 }' "$TMPD/out")
	[ -n "$want" ] && [ "$got" = "$want" ] ||
		fail "$expr = $got, torsolab impact ($which) says $metric = $want"
done
run lesson "$TMPD/imp.txt" --eval 'seat.head_restraint.backset'
expect_stdout "0.063" "a seat parameter in SI"
run lesson "$TMPD/imp.txt" --eval 'seat.upper.modulus/1000'
expect_stdout "80" "a zone's parameter"
run lesson "$TMPD/imp.txt" --eval 'impact(nosuch)'
expect_status 2 "an unknown metric"
expect_stderr_line "impact: no metric 'nosuch'" "unknown metric message"

# --- @gravity-stiffness: the linearisation, and switching it is a change of gravity ---
cat >"$TMPD/gs.txt" <<EOT
@lesson Gravity stiffness
@model seated-torso
@gravity-stiffness on
@task Stand by the paper's reading
@goal nunstable = 0 within 0.5
@change gravity
@solution
@gravity-stiffness off
@task Back on, outside the rule
@gravity-stiffness on
@goal nunstable = 0 within 0.5
@change T1.stiffness
@solution
@gravity-stiffness off
EOT
run lesson "$TMPD/gs.txt" --eval g
expect_stdout "9.80665" "@gravity-stiffness on: g is gravity in the linear model"
run lesson "$TMPD/gs.txt" --eval g --after 1
expect_stdout "0" "@gravity-stiffness off: g is 0 (the paper's eq. 1)"
checks=$((checks + 1))
[ "$(cat "$TMPD/out")" = 0 ] || fail "g after @gravity-stiffness off: $(cat "$TMPD/out")"
run lesson "$TMPD/gs.txt" --eval 'nunstable'
expect_stdout "1" "the shipped torso buckles with gravity stiffness"
run lesson "$TMPD/gs.txt" --eval '-Kg(T11,T11)/T11.stiffness'
checks=$((checks + 1))
awk '{ exit !($1 > 1) }' "$TMPD/out" ||
	fail "T11's gravity term over its spring is $(cat "$TMPD/out"), not above 1"
run lesson --check "$TMPD/gs.txt"
expect_status 1 "lesson --check with a forbidden @gravity-stiffness"
checks=$((checks + 1))
[ "$(wc -l <"$TMPD/err")" -eq 1 ] || fail "one failure expected: $(cat "$TMPD/err")"
checks=$((checks + 1))
grep -q "gs.txt:9: task 2 'Back on, outside the rule': the goal does not hold after the solution (gravity was changed" \
	"$TMPD/err" || fail "switching gravity stiffness is not a change of gravity: $(cat "$TMPD/err")"
printf '@lesson G\n@model seated-torso\n@gravity-stiffness maybe\n' >"$TMPD/gsbad.txt"
run lesson "$TMPD/gsbad.txt"
expect_status 65 "@gravity-stiffness with a bad argument"
expect_stderr_line "gsbad.txt:3: @gravity-stiffness takes on or off, not 'maybe'" "its message"

# --- usage ---
run lesson --nosuch
expect_status 2 "unknown option"
run lesson 1 2
expect_status 2 "two lessons"
run lesson --solutions
expect_status 2 "--solutions without a lesson"
run lesson 1 --after 1
expect_status 2 "--after without --eval"
run lesson 1 --eval 'f(1)' --after 9
expect_status 2 "--after beyond the last task"

# --- the manual lists every quantity the language knows ---
run lesson --functions
expect_status 0 "lesson --functions"
for name in $(awk 'NF && !/^METRIC/ { sub(/\(.*/, "", $1); print $1 }' "$TMPD/out"); do
	checks=$((checks + 1))
	grep -q -- "$name" "$top_srcdir/man/torsolab-lessons.7.in" ||
		fail "quantity '$name' is not in torsolab-lessons(7)"
done

# --- where a lesson's model is found: a relative path from the lesson's
# directory alone (the same lesson reads the same model wherever it is run;
# it fell back on the current directory), a bare name also among the
# course's own models; and torsolab-lessons(7)'s EXAMPLE works as copied ---
mkdir -p "$TMPD/where/course" "$TMPD/where/models"
cp "$top_srcdir/lessons/models/head-on-t1.ini" "$TMPD/where/models/"
printf '@lesson Where\n@model models/head-on-t1.ini\nf = {f(1):.4f} Hz\n' >"$TMPD/where/course/l.txt"
(cd "$TMPD/where" && "$TORSOLAB" lesson course/l.txt --print) >"$TMPD/out" 2>"$TMPD/err"
status=$?
expect_status 66 "a relative @model path not beside the lesson, but in the current directory"
expect_stderr_line "relative path is taken from the directory of the file that names it" \
	"the message says where a relative path is taken from"
mkdir -p "$TMPD/where/course/models"
cp "$top_srcdir/lessons/models/head-on-t1.ini" "$TMPD/where/course/models/"
(cd "$TMPD/where" && "$TORSOLAB" lesson course/l.txt --print) >"$TMPD/out" 2>"$TMPD/err"
status=$?
expect_status 0 "the same lesson with its model beside it"
printf '@lesson Bare\n@model head-on-t1\nf = {f(1):.4f} Hz\n' >"$TMPD/where/bare.txt"
run lesson "$TMPD/where/bare.txt" --eval 'f(1)'
expect_status 0 "@model head-on-t1: a course model by name"
bare=$(cat "$TMPD/out")
run lesson 1 --eval 'f(1)'
checks=$((checks + 1))
[ -n "$bare" ] && [ "$bare" = "$(cat "$TMPD/out")" ] ||
	fail "@model head-on-t1 gives f(1) $bare, lesson 1 (models/head-on-t1.ini) $(cat "$TMPD/out")"
awk '/^\.SH EXAMPLE/ { on = 1; next } on && /^\.EX/ { ex = 1; next } ex && /^\.EE/ { exit }
	ex { gsub(/\\-/, "-"); print }' "$top_srcdir/man/torsolab-lessons.7.in" >"$TMPD/example.txt"
checks=$((checks + 1))
grep -q '^@lesson' "$TMPD/example.txt" || fail "no EXAMPLE lesson cut from torsolab-lessons(7)"
run lesson --check "$TMPD/example.txt"
expect_status 0 "torsolab-lessons(7)'s EXAMPLE, copied anywhere, passes --check"
# a bare name that is a file in the current directory is that file (as for -m)
(cd "$TMPD" && "$TORSOLAB" lesson --check example.txt) >"$TMPD/out" 2>"$TMPD/err"
status=$?
expect_status 0 "lesson --check example.txt in its directory, without ./"

# --- every shipped lesson fits 80 columns: the printed lines (its text, the
# preformatted formulas and tables, the rule, the hints) are at most 78
# characters, so the application's text panel (78 cells wide at 80 columns
# and in the 80-column panel beside the model) never has to cut one ---
for f in "$top_srcdir"/lessons/[0-9]*.txt; do
	run lesson "$f" --solutions
	checks=$((checks + 1))
	# (not the File: and Model: lines: they print a path, as long as the checkout's)
	long=$(awk '!/^(File|Model): / && length($0) > 78 { print length($0) ": " $0 }' \
		"$TMPD/out" | head -3)
	[ -z "$long" ] || fail "$(basename "$f"): lines over 78 characters: $long"
done

finish
