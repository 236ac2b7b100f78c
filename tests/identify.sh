#!/bin/sh
# identify.sh - `torsolab identify` from the outside: exit statuses, what is
# written and what is refused, the messages of failed fits.
# Environment (set by make check): TORSOLAB, TORSOLAB_DATADIR, top_srcdir.
set -u

T=${TORSOLAB:-src/torsolab}
DATA=${top_srcdir:-.}/data
tmp=$(mktemp -d "${TMPDIR:-/tmp}/identify.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT INT TERM
fail=0
n=0

check() {	# check DESCRIPTION COMMAND...: the command must succeed
	n=$((n + 1))
	what=$1
	shift
	if ! "$@"; then
		echo "FAIL: $what"
		fail=$((fail + 1))
	fi
}

status() {	# status WANT DESCRIPTION ARGS...: torsolab ARGS must exit WANT
	want=$1
	what=$2
	shift 2
	n=$((n + 1))
	"$T" "$@" >"$tmp/out" 2>"$tmp/err"
	got=$?
	if [ "$got" -ne "$want" ]; then
		echo "FAIL: $what: exit $got, expected $want"
		sed 's/^/  | /' "$tmp/err"
		fail=$((fail + 1))
	fi
}

# the estimate-geometry model: the default is made from it (--geometry below)
cp "$DATA/models/seated-torso-estimate.ini" "$tmp/model.ini"
# the model names its targets by bare name: they are found in the data dir
cp "$tmp/model.ini" "$tmp/orig.ini"

# --- T1 from the head-neck mode: reachable, exit 0, nothing written without -o
status 0 "head-neck identification" identify -m "$tmp/model.ini" -t willinger-bourdet-head-neck
check "head-neck fit reaches its target" grep -q "Fit reached every target" "$tmp/out"
check "k_T1 = I w^2 = 12.387 N m/rad on the paper's linearisation" grep -q "^ T1 *12\.387" "$tmp/out"
status 0 "head-neck identification with gravity stiffness" identify -m "$tmp/model.ini" \
	-t willinger-bourdet-head-neck --gravity-stiffness on
check "k_T1 = I w^2 + m g h = 20.697 N m/rad with gravity stiffness" grep -q "^ T1 *20\.697" "$tmp/out"
check "nothing written without -o" grep -q "no -o: nothing written" "$tmp/out"
check "input unchanged" cmp -s "$tmp/model.ini" "$tmp/orig.ini"

# --- writing: a new file is written, keeps comments, reads back
status 0 "head-neck -o new file" identify -m "$tmp/model.ini" -t willinger-bourdet-head-neck \
	-o "$tmp/new.ini"
check "the new file exists" test -f "$tmp/new.ini"
check "comments kept" grep -q "^; Plausible ranges (stiffness_min" "$tmp/new.ini"
check "no temporary file left" sh -c "! ls '$tmp' | grep -q '\\.tmp\\.'"
status 0 "the written model reads back" modes -m "$tmp/new.ini"

# --- refusals: the input, an existing file
status 73 "-o the input is refused" identify -m "$tmp/model.ini" -t willinger-bourdet-head-neck \
	-o "$tmp/model.ini"
check "refusal names --force" grep -q "force" "$tmp/err"
check "input unchanged after the refusal" cmp -s "$tmp/model.ini" "$tmp/orig.ini"
status 73 "-o an existing file is refused" identify -m "$tmp/model.ini" \
	-t willinger-bourdet-head-neck -o "$tmp/new.ini"
status 0 "--force replaces it" identify -m "$tmp/model.ini" -t willinger-bourdet-head-neck \
	-o "$tmp/new.ini" --force

# --- Kitazaki's targets on the paper's linearisation: reached, two roots,
# the rule's answer is the shipped model
status 0 "Table 1 is reached" identify -m "$tmp/model.ini" -o "$tmp/fit.ini"
check "Table 3 printed" grep -q "^Table 3 beside this fit" "$tmp/out"
check "the paper's column is there" grep -q "paper's model misses by up to 4.4 %" "$tmp/out"
check "condition number reported" grep -q "^Condition number" "$tmp/out"
check "the mode under the band is shown" grep -q "^Model modes not paired" "$tmp/out"
check "both roots listed" grep -q "^2 distinct answers reach the targets" "$tmp/out"
check "the rule is stated" grep -q "deepest inside the plausible ranges" "$tmp/out"
check "the shipped model is the rule's answer" sh -c \
	"grep '^stiffness =\\|^damping =' '$tmp/fit.ini' | sed 's/ *;.*//' > '$tmp/a' &&
	 grep '^stiffness =\\|^damping =' '$tmp/orig.ini' | sed 's/ *;.*//' > '$tmp/b' &&
	 cmp -s '$tmp/a' '$tmp/b'"

# --- unreachable: T11 held at a passive ligamentous 100 N m/rad; exit 1, not
# written unless --keep-best
awk '/^\[segment lower_torso\]/ { s = 1 } /^\[segment upper_torso\]/ { s = 0 }
     s && /^stiffness = / { $0 = "stiffness = 100" } { print }' "$tmp/model.ini" > "$tmp/stiff.ini"
status 1 "Table 1 with a stiff T11 is unreachable" identify -m "$tmp/stiff.ini" --fix T11 \
	-o "$tmp/best.ini"
check "the failure says why" grep -q "cannot be reached within the plausible ranges" "$tmp/err"
check "the failed fit is not written" test ! -e "$tmp/best.ini"
status 1 "--keep-best writes the best fit, still exit 1" identify -m "$tmp/stiff.ini" --fix T11 \
	-o "$tmp/best.ini" --keep-best
check "--keep-best wrote it" test -f "$tmp/best.ini"
status 0 "the best fit reads back" modes -m "$tmp/best.ini"

# --- the Pareto front: every point non-dominated (to 0.1 % of the
# tolerances), the shipped model's two roots both on it
status 0 "--front on the stiff-T11 model" identify -m "$tmp/stiff.ini" --fix T11 --front \
	--front-csv "$tmp/front.csv"
check "the front's table is printed" grep -q "^Pareto front of the two errors" "$tmp/out"
check "the front CSV has a header and points" sh -c \
	"head -n 1 '$tmp/front.csv' | grep -q '^point,max_err_f,max_err_zeta,weight_f,start,reached,k_S2' &&
	 [ \$(wc -l < '$tmp/front.csv') -ge 3 ]"
check "no point of the front dominates another" awk -F, '
	NR > 1 { n++; f[n] = $2; z[n] = $3 }
	END {
		for (a = 1; a <= n; a++) for (b = 1; b <= n; b++)
			if (a != b && f[a] <= f[b] + 5e-6 && z[a] <= z[b] + 5e-6 &&
			    (f[a] < f[b] - 5e-6 || z[a] < z[b] - 5e-6)) exit 1
	}' "$tmp/front.csv"
check "the front trades one error for the other" awk -F, '
	NR > 2 && !($2 >= pf && $3 <= pz) { exit 1 } NR > 1 { pf = $2; pz = $3 }' "$tmp/front.csv"
status 0 "--front on the shipped model" identify -m "$tmp/model.ini" --front --front-csv -
check "both roots are on the front, both meeting the targets" sh -c \
	"[ \$(grep -c '^[0-9]*,[0-9.e-]*,[0-9.e-]*,[0-9.e-]*,[0-9]*,1,' '$tmp/out') -eq 2 ]"
status 2 "--front-csv without --front" identify -m "$tmp/model.ini" --front-csv "$tmp/x.csv"
status 2 "--front with -o" identify -m "$tmp/model.ini" --front -o "$tmp/x.ini"
status 2 "--front=1 is too few weights" identify -m "$tmp/model.ini" --front=1
status 73 "--front-csv does not replace a file without --force" identify -m "$tmp/stiff.ini" \
	--fix T11 --front --front-csv "$tmp/front.csv"

# --- the geometry free: without a fifth target Table 1 does not move it
# (every posterior sd its prior's); with the paper's slow mode it moves,
# within one prior sd, and the shipped calibrated model is that answer
status 0 "--geometry on the shipped model" identify -m "$tmp/model.ini" --geometry
check "Table 1 alone leaves the geometry at its estimates" \
	grep -q "^Largest move of a geometric value: 0.00 prior standard deviations" "$tmp/out"
check "every geometric value's posterior sd is its prior's" awk '
	/^Geometry:/ { g = 1; next } /^Joints:/ { g = 0 }
	g && $2 ~ /^(angle|length|cg_anterior)$/ { n++; if ($4 != $7) bad = 1 }
	END { exit bad || n != 12 }' "$tmp/out"
status 0 "--geometry with the slow mode" identify -m "$tmp/model.ini" --geometry \
	--slow-mode 0.38:0.05 -o "$tmp/geom.ini"
check "the slow mode lands between 0.30 and 0.50 Hz" awk '
	/the mode under the band:/ { f = $6 + 0 } END { exit !(f >= 0.30 && f <= 0.50) }' "$tmp/out"
check "every geometric value within one prior sd" awk '
	/^Geometry:/ { g = 1; next } /^Joints:/ { g = 0 }
	g && $2 ~ /^(angle|length|cg_anterior)$/ { m = $6 < 0 ? -$6 : $6; if (m > 1) bad = 1 }
	END { exit bad }' "$tmp/out"
check "the fit reaches Table 1" grep -q "^Fit reached every target within tolerance" "$tmp/out"
status 0 "the geometry model reads back" modes -m "$tmp/geom.ini"
check "the shipped default seated-torso.ini is that answer (6 digits)" awk '
	FNR == 1 { file++ }
	/^\[/ { sec = $0 }
	/^(stiffness|damping|length|angle|cg_axial|cg_anterior) = / {
		v = $3 + 0; k = sec SUBSEP $1
		if (file == 1) want[k] = v
		else if (k in want) { d = v - want[k]; if (d < 0) d = -d
			s = want[k] < 0 ? -want[k] : want[k]; if (d > 1e-5 * s + 1e-12) bad = 1; n++ } }
	END { exit bad || n < 30 }' "$tmp/geom.ini" "$DATA/models/seated-torso.ini"
status 2 "--slow-mode without --geometry" identify -m "$tmp/model.ini" --slow-mode 0.38
status 2 "--slow-mode 0" identify -m "$tmp/model.ini" --geometry --slow-mode 0
printf '[segment nowhere]\nangle_sd = 5\n' >"$tmp/badpriors.ini"
status 65 "priors naming an unknown segment" identify -m "$tmp/model.ini" \
	--geometry="$tmp/badpriors.ini"
check "the segment is named at its line" \
	grep -q "^torsolab: $tmp/badpriors.ini:1: \[segment nowhere\]: the model has no such segment" "$tmp/err"

# --- the spinal reading has no consistent answer for this geometry
status 1 "spinal reading: no consistent answer" identify -m "$tmp/model.ini" \
	-t kitazaki-griffin-1998-spinal
check "it says so" grep -q "no start converged to a consistently paired answer" "$tmp/err"

# --- singular: ten parameters, eight residuals
status 1 "ten parameters for eight residuals" identify -m "$tmp/model.ini" \
	--free S2,L3,T11,T6,T1
check "singular message" grep -q "do not determine every parameter" "$tmp/err"

# --- a target set no plausible joint reaches
sed -e 's/^frequency = 1.82 .*/frequency = 0.35/' -e 's/^frequency = 3.31/frequency = 0.6/' \
	-e 's/^frequency = 6.16/frequency = 1.2/' -e 's/^frequency = 17.58/frequency = 3.5/' \
	-e 's/^min_frequency = 1.0 .*/min_frequency = 0/' \
	"$DATA/targets/kitazaki-griffin-1998.ini" > "$tmp/low.ini"
status 1 "frequencies far below the plausible chain" identify -m "$tmp/model.ini" -t "$tmp/low.ini"
check "not reported as converged" sh -c "! grep -q 'Fit reached every target' '$tmp/out'"

# --- usage errors
status 2 "--free with an unknown joint" identify -m "$tmp/model.ini" --free S2,X9
status 2 "--free with a locked joint" identify -m "$tmp/model.ini" --free C0
status 2 "--starts out of range" identify -m "$tmp/model.ini" --starts 0
status 2 "--tol-f not a number" identify -m "$tmp/model.ini" --tol-f abc
status 2 "unexpected argument" identify -m "$tmp/model.ini" extra
status 66 "missing targets file" identify -m "$tmp/model.ini" -t "$tmp/none.ini"
printf '[targets]\nname = x\nidentifies = S2, Q7\n[mode 1]\nfrequency = 2\ndamping_ratio = 0.1\n' \
	> "$tmp/badjoint.ini"
status 65 "targets naming an unknown joint" identify -m "$tmp/model.ini" -t "$tmp/badjoint.ini"
check "the unknown joint is named at its line of the targets file" \
	grep -q "^torsolab: $tmp/badjoint.ini:3: \\[targets\\] identifies: model '.*' has no joint 'Q7'" \
	"$tmp/err"
printf '[targets]\nname = x\n[mode 1]\nfrequency = 2\ndamping_ratio = 0.1\ndominant = T6, T99\n' \
	> "$tmp/baddom.ini"
status 65 "a dominant hint naming an unknown joint" identify -m "$tmp/model.ini" -t "$tmp/baddom.ini"
check "the hint is named at its line" \
	grep -q "^torsolab: $tmp/baddom.ini:6: \\[mode 1\\] dominant: model '.*' has no joint 'T99'" "$tmp/err"
status 0 "help identify" help identify
check "help lists --keep-best" grep -q -- "--keep-best" "$tmp/out"

echo "identify.sh: $n checks, $fail failed"
[ "$fail" -eq 0 ]
