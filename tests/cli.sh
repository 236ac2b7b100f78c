#!/bin/sh
# cli.sh - the command line: help, version, usage errors, CSV format of
# modes and frf, --lock/--unlock/--gravity.
. "${top_srcdir:-.}/tests/lib.sh"

run --help
expect_status 0 "--help"
expect_stdout "Usage: torsolab" "--help text"
test -s "$TMPD/err" && fail "--help wrote to stderr"
run --version
expect_status 0 "--version"
expect_stdout "torsolab " "--version text"
run help modes
expect_status 0 "help modes"
expect_stdout "Usage: torsolab modes" "help modes text"
run modes --help
expect_status 0 "modes --help"
expect_stdout "--lock" "modes --help lists --lock"
run frf -h
expect_status 0 "frf -h"

run nosuchcommand
expect_status 2 "unknown subcommand"
expect_stderr_line "no subcommand 'nosuchcommand'" "unknown subcommand message"
run --bogus
expect_status 2 "unknown global option"
run modes --bogus
expect_status 2 "unknown option"
run modes -m
expect_status 2 "missing option value"
run modes --gravity sideways
expect_status 2 "bad --gravity"
run modes --lock NOPE
expect_status 2 "unknown joint for --lock"
grep -q "no joint 'NOPE'" "$TMPD/err" || fail "--lock message: $(cat "$TMPD/err")"
run frf --from -3
expect_status 2 "negative --from"
run frf --from 10 --to 5
expect_status 2 "--to below --from"
run modes extra
expect_status 2 "stray argument"
run help nosuch
expect_status 2 "help for an unknown subcommand"
run modes -m "$TMPD/does-not-exist.ini"
expect_status 66 "missing model file"
expect_stderr_line "does-not-exist.ini: cannot open" "missing file message"

# modes --csv: header, one row per oscillatory mode, ascending frequency
run modes --csv
expect_status 0 "modes --csv"
head -n 1 "$TMPD/out" | grep -q '^mode,frequency_hz,damping_ratio,damped_frequency_hz,undamped_frequency_hz' ||
	fail "modes --csv header: $(head -n 1 "$TMPD/out")"
rows=$(tail -n +2 "$TMPD/out" | wc -l)
ncol=$(head -n 1 "$TMPD/out" | awk -F, '{print NF}')
checks=$((checks + 1))
[ "$rows" -ge 3 ] || fail "modes --csv has $rows rows"
awk -F, -v n="$ncol" 'NR > 1 && NF != n { bad = 1 } END { exit bad }' "$TMPD/out" ||
	fail "modes --csv rows with a different number of fields than the header"
awk -F, 'NR > 2 && $2 + 0 < prev { bad = 1 } NR > 1 { prev = $2 + 0 } END { exit bad }' "$TMPD/out" ||
	fail "modes --csv not in ascending frequency"
awk -F, 'NR > 1 && ($1 != NR - 1) { bad = 1 } END { exit bad }' "$TMPD/out" ||
	fail "modes --csv mode numbers not 1, 2, ..."
awk -F, 'NR > 1 && ($3 <= 0 || $3 >= 1) { bad = 1 } END { exit bad }' "$TMPD/out" ||
	fail "modes --csv damping ratios outside (0, 1)"

# locking: unlocking C0 adds a degree of freedom (a shape column pair)
run modes --csv --unlock C0
expect_status 0 "--unlock C0"
n2=$(head -n 1 "$TMPD/out" | awk -F, '{print NF}')
checks=$((checks + 1))
[ "$n2" -eq $((ncol + 2)) ] || fail "--unlock C0: $n2 columns, expected $((ncol + 2))"
run modes --csv --lock T1,T6
expect_status 0 "--lock T1,T6"
n3=$(head -n 1 "$TMPD/out" | awk -F, '{print NF}')
checks=$((checks + 1))
[ "$n3" -eq $((ncol - 4)) ] || fail "--lock T1,T6: $n3 columns, expected $((ncol - 4))"

# gravity stiffness softens the upright chain: with it off (the paper's
# eq. 1) every frequency is higher.  On a model that holds its posture either
# way (the lesson's trunk), so the two tables have the same modes.
TRUNK=${top_srcdir:-.}/lessons/models/two-link-trunk.ini
run modes --csv --gravity-stiffness on -m "$TRUNK"
cp "$TMPD/out" "$TMPD/on.csv"
run modes --csv --gravity-stiffness off -m "$TRUNK"
expect_status 0 "--gravity-stiffness off"
[ "$(wc -l <"$TMPD/on.csv")" -eq "$(wc -l <"$TMPD/out")" ] && [ "$(wc -l <"$TMPD/out")" -gt 1 ] ||
	fail "--gravity-stiffness on/off: different numbers of modes"
tcol=$(head -n 1 "$TMPD/out" | tr ',' '\n' | wc -l)
paste -d, "$TMPD/on.csv" "$TMPD/out" | awk -F, -v n="$tcol" 'NR > 1 && $(n + 5) <= $5 { bad = 1 } END { exit bad }' ||
	fail "--gravity-stiffness off did not raise every undamped frequency"
cp "$TMPD/out" "$TMPD/off.csv"
run modes --csv --gravity off -m "$TRUNK"
cmp -s "$TMPD/out" "$TMPD/off.csv" || fail "--gravity off (the older spelling) is not --gravity-stiffness off"
checks=$((checks + 1))
# the CSVs say which linear model made each row (the last column)
run modes --csv
checks=$((checks + 1))
awk -F, 'NR == 1 && $NF != "linearisation" { exit 1 } NR > 1 && $NF != "paper" { exit 1 }' \
	"$TMPD/out" || fail "modes --csv: the last column is not linearisation = paper"
run modes --csv --gravity-stiffness on -m "$TRUNK"
checks=$((checks + 1))
awk -F, 'NR > 1 && $NF != "full" { exit 1 }' "$TMPD/out" ||
	fail "modes --csv --gravity-stiffness on: the last column is not full"
run frf --csv --to 2
checks=$((checks + 1))
awk -F, 'NR == 1 && $NF != "linearisation" { exit 1 } NR > 1 && $NF != "paper" { exit 1 }' \
	"$TMPD/out" || fail "frf --csv: the last column is not linearisation = paper"
# the shipped model takes the paper's reading: its header says so, and
# gravity stiffness on makes its soft joints buckle
run modes
expect_stdout "Linearisation: gravity stiffness off (the paper's eq. 1" "modes names the linearisation"
run modes --gravity-stiffness on
expect_stdout "unstable: divergence (buckling) mode" "the paper's joints buckle with gravity stiffness"
# ... and a buckled posture has no steady-state response: frf (table and CSV)
# and plot frf refuse it with one line naming the growing root, exit 1 (a
# figure undefined for a result); the rate is the unstable root's Re lambda
RATE=$(sed -n 's/.*(Re lambda = \([0-9.]*\) 1\/s > 0.*/\1/p' "$TMPD/out")
MODE=$(awk '/^Undamped modes/ { u = 1 } u && /unstable: divergence/ { print $1; exit }' "$TMPD/out")
for args in "frf" "frf --csv" "plot frf --text" "plot frf -o $TMPD/buckled.png"; do
	run $args --gravity-stiffness on
	expect_status 1 "$args of a buckled posture"
	expect_stderr_line "no steady-state response: the posture buckles (undamped mode $MODE grows at $RATE 1/s)" \
		"$args of a buckled posture names the root"
	checks=$((checks + 1))
	test -s "$TMPD/out" && fail "$args of a buckled posture wrote to stdout: $(head -c 200 "$TMPD/out")"
done
checks=$((checks + 1))
test -e "$TMPD/buckled.png" && fail "plot frf -o wrote a figure of a buckled posture"
run modes --gravity-stiffness on
expect_stdout "(half-power estimates skipped: no steady-state response" "modes skips half-power for a buckled posture"

# human output carries the targets and the paper beside the model
run modes
expect_status 0 "modes"
expect_stdout "Kitazaki" "modes shows the experiment"
expect_stdout "Table 3" "modes shows the paper's model"
expect_stdout "Half-power" "modes shows half-power estimates"
# the damped table numbers the oscillatory modes as modes --csv (and plot --mode,
# the application) do; roots that are not oscillatory carry no number
awk '$2 == "oscillatory" { printf "%s %.4f\n", $1, $3 } $2 == "overdamped" && $1 != "-" { print "numbered " $0 }' \
	"$TMPD/out" >"$TMPD/table_modes"
"$TORSOLAB" modes --csv | awk -F, 'NR > 1 { printf "%s %.4f\n", $1, $2 }' >"$TMPD/csv_modes"
checks=$((checks + 1))
cmp -s "$TMPD/table_modes" "$TMPD/csv_modes" ||
	fail "modes table numbers differ from modes --csv: $(tr '\n' ';' <"$TMPD/table_modes") vs $(tr '\n' ';' <"$TMPD/csv_modes")"
run modes --sens --shapes
expect_status 0 "modes --sens --shapes"
expect_stdout "d f_n / d stiffness" "sensitivity table"
expect_stdout "  lower_lumbar (S2)   " "sensitivity rows name the whole segment and joint"
expect_stdout "  lower_torso (T11)   " "sensitivity rows name the whole segment and joint"
run modes --sens --csv
expect_status 0 "modes --sens --csv"
head -n 1 "$TMPD/out" | grep -q '^mode,frequency_hz,parameter,segment,joint,dfn_dp' ||
	fail "sensitivity csv header"

# frf --csv: header and grid
run frf --csv --from 1 --to 2 --step 0.25
expect_status 0 "frf --csv"
head -n 1 "$TMPD/out" | grep -q '^frequency_hz,mass_x_mag_kg,mass_x_phase_deg,mass_z_mag_kg' ||
	fail "frf csv header: $(head -n 1 "$TMPD/out")"
checks=$((checks + 1))
[ "$(tail -n +2 "$TMPD/out" | wc -l)" -eq 5 ] || fail "frf grid 1..2 by 0.25 should have 5 rows"
grep -q '^frequency_hz.*T1_x_mag.*head_x_mag' "$TMPD/out" || fail "frf default points T1 and head"
run frf --csv --points T1,head --excitation x --from 0.001 --to 0.001
expect_status 0 "frf points"
awk -F, 'NR == 2 { if ($2 < 35.5 || $2 > 35.7) exit 1 }' "$TMPD/out" ||
	fail "fore-aft apparent mass at 0.001 Hz is not the total mass 35.6 kg: $(tail -n 1 "$TMPD/out" | cut -d, -f1-3)"
run frf --points nowhere
expect_status 2 "unknown point"
# the half-power table follows the excitation: under fore-aft motion its first
# channel is |M_x|, whose first peak is the local maximum of the CSV's column
run frf --excitation x
expect_status 0 "frf --excitation x"
expect_stdout "Half-power (-3 dB) damping from FRF peaks, fore-aft platform motion" \
	"half-power under fore-aft motion"
hp=$(awk '/^ apparent mass, fore-aft/ { print $4 }' "$TMPD/out")
run frf --excitation x --csv --step 0.01
checks=$((checks + 1))
awk -F, -v hp="$hp" 'NR > 1 { f[NR] = $1; m[NR] = $2 }
	END { for (i = 3; i < NR; i++) if (m[i] > m[i - 1] && m[i] >= m[i + 1]) { pk = f[i]; break }
	      d = pk - hp; exit !(hp != "" && d < 0.0051 && d > -0.0051) }' "$TMPD/out" ||
	fail "the fore-aft half-power peak $hp Hz is not |M_x|'s first maximum"

# a model's relative targets path is taken from the model's directory alone:
# t/k.ini in the current directory, not beside the model, is not read
mkdir -p "$TMPD/tg/sub" "$TMPD/tg/t"
sed 's|^targets = .*|targets = t/k.ini|' "$top_srcdir/data/models/seated-torso.ini" >"$TMPD/tg/sub/m.ini"
cp "$top_srcdir/data/targets/kitazaki-griffin-1998.ini" "$TMPD/tg/t/k.ini"
(cd "$TMPD/tg" && "$TORSOLAB" modes -m sub/m.ini) >"$TMPD/out" 2>"$TMPD/err"
status=$?
expect_status 0 "modes with its targets not found (a warning)"
expect_stderr_line "t/k.ini: no such file (a relative path is taken from the directory" \
	"the model's targets: where a relative path is taken from"
checks=$((checks + 1))
grep -q "experiment: Kitazaki" "$TMPD/out" && fail "t/k.ini read from the current directory"
mkdir -p "$TMPD/tg/sub/t"
cp "$TMPD/tg/t/k.ini" "$TMPD/tg/sub/t/k.ini"
(cd "$TMPD/tg" && "$TORSOLAB" modes -m sub/m.ini) >"$TMPD/out" 2>"$TMPD/err"
status=$?
expect_status 0 "the model's targets beside it"
expect_stdout "experiment: Kitazaki" "the targets beside the model are read"

# a copy of the program outside its build tree (as an installed one is) never
# reads the source tree's data/ or lessons/: it finds only what is installed
mkdir -p "$TMPD/inst/bin" "$TMPD/inst/data"
cp "$TORSOLAB" "$TMPD/inst/bin/torsolab"
srcabs=$(cd "$top_srcdir" && pwd -P)
(cd "$TMPD" && TORSOLAB_DATADIR="$TMPD/inst/data" "$TMPD/inst/bin/torsolab" modes) \
	>"$TMPD/out" 2>"$TMPD/err"
checks=$((checks + 1))
grep -q "$srcabs/data\|$srcabs/lessons\|$top_srcdir/data\|$top_srcdir/lessons" "$TMPD/out" "$TMPD/err" &&
	fail "a copy outside the build tree read or searched the source tree: $(cat "$TMPD/err" | head -c 300)"
(cd "$TMPD" && TORSOLAB_DATADIR="$TMPD/inst/data" "$TMPD/inst/bin/torsolab" lesson) \
	>"$TMPD/out" 2>"$TMPD/err"
checks=$((checks + 1))
grep -q "$srcabs/lessons\|$top_srcdir/lessons" "$TMPD/out" "$TMPD/err" &&
	fail "a copy outside the build tree lists the source tree's lessons: $(head -c 300 "$TMPD/out")"
# and where each looks for a name that is nowhere: the build tree's program
# lists the source tree's data/models, the copy does not
(unset TORSOLAB_DATADIR; "$TORSOLAB" modes -m no-such-model) >"$TMPD/out" 2>"$TMPD/err"
status=$?
expect_status 66 "modes -m no-such-model"
# (the path as configure wrote it: in distcheck's VPATH build _build/sub/../..)
expect_stderr_line "$top_srcdir/data/models" "the uninstalled program searches the source tree's data"
(unset TORSOLAB_DATADIR; cd "$TMPD" && "$TMPD/inst/bin/torsolab" modes -m no-such-model) \
	>"$TMPD/out" 2>"$TMPD/err"
checks=$((checks + 1))
grep -q "looked in" "$TMPD/err" && ! grep -q "$srcabs/data\|$top_srcdir/data" "$TMPD/err" ||
	fail "the copy outside the build tree: $(head -c 300 "$TMPD/err")"

# not a terminal: torsolab alone prints the modes and a hint
"$TORSOLAB" </dev/null >"$TMPD/out" 2>"$TMPD/err"
status=$?
expect_status 0 "torsolab with no terminal"
expect_stdout "Damped modes" "no-terminal fallback prints the modes"
expect_stdout "not a terminal" "no-terminal hint"

# an unsupported chain (k = c = g = 0) is a mechanism: said in words, no
# NaN residuals, no noise "peaks" in the half-power table of its flat FRF
cat >"$TMPD/mechanism.ini" <<'EOF'
[model]
name = nothing holds it
gravity = 0

[segment a]
joint = A
stiffness = 0
damping = 0
locked = no
mass = 5
inertia = 0.05
length = 0.3
angle = 0
cg_axial = 0.15
cg_anterior = 0

[segment b]
joint = B
stiffness = 0
damping = 0
locked = no
mass = 4
inertia = 0.04
length = 0.3
angle = 10
cg_axial = 0.15
cg_anterior = 0.01
EOF
run modes -m "$TMPD/mechanism.ini"
expect_status 0 "a mechanism's modes"
expect_stdout "(K = 0: no joint stiffness and no gravity stiffness hold the chain, a mechanism;" "a mechanism is named"
expect_stdout "every root is a rigid-body mode at 0 Hz, nothing vibrates)" "a mechanism's 0 Hz roots"
expect_stdout "    1     0.0000               0   0.0e+00  rigid-body mode (a mechanism)" "a mechanism's undamped row"
checks=$((checks + 1))
grep -qiw "nan" "$TMPD/out" && fail "a mechanism's modes print NaN: $(grep -iw nan "$TMPD/out" | head -n 3)"
checks=$((checks + 1))
[ "$(grep -c "no peak in the band" "$TMPD/out")" -eq 3 ] ||
	fail "a mechanism's flat FRF has peaks: $(sed -n '/^Half-power/,$p' "$TMPD/out" | head -n 8)"
# one joint held: the other is named
sed '/^\[segment b\]/,$s/^stiffness = 0/stiffness = 300/' "$TMPD/mechanism.ini" >"$TMPD/half.ini"
run modes -m "$TMPD/half.ini"
expect_status 0 "a half-held chain's modes"
expect_stdout "nothing holds joint A)" "the unheld joint is named"

finish
