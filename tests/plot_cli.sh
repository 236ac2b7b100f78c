#!/bin/sh
# plot_cli.sh - `torsolab plot` without a real gnuplot: text plots, usage
# errors, the missing-gnuplot message and status, --script files, a failing
# stand-in gnuplot, and the temporary directory left empty.
set -u
: "${TORSOLAB:?}" "${top_srcdir:?}"

fails=0
checks=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
ok() { checks=$((checks + 1)); }
# expect STATUS DESCRIPTION -- COMMAND...: run, compare the exit status
expect() {
	want=$1; what=$2; shift 3
	"$@" > out.txt 2> err.txt
	got=$?
	ok
	[ "$got" = "$want" ] || fail "$what: exit $got, expected $want; stderr: $(cat err.txt)"
}

work=$(mktemp -d "${TMPDIR:-/tmp}/torsolab-plot-cli.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
mkdir tmp
TMPDIR=$work/tmp
export TMPDIR
unset DISPLAY TORSOLAB_GNUPLOT
LC_ALL=C
export LC_ALL

# ---- text plots ----
expect 0 "modes --ascii" -- "$TORSOLAB" plot modes --ascii
ok; [ "$(wc -l < out.txt)" -eq 22 ] || fail "modes --ascii: $(wc -l < out.txt) lines, expected 22"
ok; awk 'length($0) > 78 { exit 1 }' out.txt || fail "modes --ascii: a line over 78 columns"
ok; LC_ALL=C grep -q '[^ -~]' out.txt && fail "modes --ascii: a byte outside printable ASCII"
ok; grep -q 'mode 1: \|^ *1: [0-9.]* Hz ' out.txt || fail "modes --ascii: no 'mode 1:' panel title"
ok; grep -q 'x forward \[m\]\|x fwd \[m\]' out.txt || fail "modes --ascii: no x-axis title"
ok; grep -q 'Mode shapes: Seated torso' out.txt || fail "modes --ascii: no figure title"

expect 0 "frf --ascii 100x40" -- "$TORSOLAB" plot frf --ascii --width 100 --height 40
ok; [ "$(wc -l < out.txt)" -eq 40 ] || fail "frf: $(wc -l < out.txt) lines, expected 40"
ok; awk 'length($0) > 100 { exit 1 }' out.txt || fail "frf: a line over 100 columns"
ok; grep -q 'apparent mass' out.txt || fail "frf: no apparent-mass panel"
ok; grep -q '1\.82' out.txt || fail "frf: the 1.82 Hz target is not labelled"
ok; grep -q 'frequency \[Hz\]' out.txt || fail "frf: no frequency axis title"

# Unicode when the locale is UTF-8 (braille U+2800-U+28FF: bytes e2 a0-a3)
if LC_ALL=C.UTF-8 locale charmap 2>/dev/null | grep -q UTF-8; then
	expect 0 "modes in a UTF-8 locale" -- env LC_ALL=C.UTF-8 "$TORSOLAB" plot modes
	ok; LC_ALL=C grep -q "$(printf '\342\240')" out.txt ||
		LC_ALL=C grep -q "$(printf '\342\241')" out.txt ||
		LC_ALL=C grep -q "$(printf '\342\242')" out.txt ||
		LC_ALL=C grep -q "$(printf '\342\243')" out.txt ||
		fail "UTF-8 locale: no braille characters"
fi
expect 0 "--chars block" -- "$TORSOLAB" plot frf --chars block
ok; LC_ALL=C grep -q "$(printf '\342\226')" out.txt || fail "--chars block: no block characters"

# ---- usage errors (exit 2) ----
expect 2 "no figure" -- "$TORSOLAB" plot
expect 2 "unknown figure" -- "$TORSOLAB" plot bogus
expect 2 "-o with an unknown extension" -- "$TORSOLAB" plot modes -o out.jpg
expect 2 ".gif without --animate" -- "$TORSOLAB" plot modes -o out.gif
expect 2 "--animate to text" -- "$TORSOLAB" plot modes --animate
expect 2 "--animate to png" -- "$TORSOLAB" plot modes --animate -o out.png
expect 2 "--ascii with -o" -- "$TORSOLAB" plot modes --ascii -o out.png
expect 2 "--width with -o" -- "$TORSOLAB" plot modes --width 90 -o out.png
expect 2 "bad --width" -- "$TORSOLAB" plot modes --width 5
expect 2 "bad --size" -- "$TORSOLAB" plot modes --size 10x10 -o out.png
expect 2 "--mode out of range" -- "$TORSOLAB" plot modes --mode 99
expect 2 "impact with -m and --data" -- "$TORSOLAB" plot impact -m seated-torso --data x.csv
expect 2 "--data for modes" -- "$TORSOLAB" plot modes --data x.csv
expect 2 "unknown --panels" -- "$TORSOLAB" plot impact --data x.csv --panels 16a
expect 2 "--points unknown" -- "$TORSOLAB" plot frf --points nowhere
ok; grep -q "^torsolab plot: .*(see 'torsolab help plot')$" err.txt || fail "usage error without the help hint: $(cat err.txt)"
expect 0 "plot --help" -- "$TORSOLAB" plot --help
ok; grep -q 'Usage: torsolab plot' out.txt || fail "plot --help: no usage line"

# ---- gnuplot missing: one line, exit 69 ----
expect 69 "TORSOLAB_GNUPLOT to a missing program" -- \
	env TORSOLAB_GNUPLOT=/nonexistent/gnuplot "$TORSOLAB" plot modes -o out.png
ok; [ "$(wc -l < err.txt)" -eq 1 ] || fail "missing gnuplot: $(wc -l < err.txt) lines of message"
ok; grep -q '^torsolab: gnuplot not found (.*gnuplot-nox' err.txt ||
	fail "missing gnuplot message: $(cat err.txt)"
expect 69 "no gnuplot in PATH" -- env PATH=/nonexistent "$TORSOLAB" plot frf -o out.svg
ok; [ "$(cat err.txt)" = "torsolab: gnuplot not found (install the Debian package gnuplot-nox, or set TORSOLAB_GNUPLOT)" ] ||
	fail "missing gnuplot in PATH: $(cat err.txt)"
ok; [ -e out.png ] || [ -e out.svg ] && fail "an output file appeared without gnuplot"
expect 69 "--window without DISPLAY" -- "$TORSOLAB" plot modes --window
ok; grep -q 'DISPLAY is not set' err.txt || fail "--window: $(cat err.txt)"

# ---- --script: files written, paths printed, never silently replaced ----
mkdir scripts
expect 0 "--script" -- env PATH=/nonexistent "$TORSOLAB" plot modes --script scripts
ok; [ "$(cat out.txt)" = "scripts/torsolab-modes.gp
scripts/torsolab-modes.dat" ] || fail "--script printed: $(cat out.txt)"
ok; [ -s scripts/torsolab-modes.gp ] && [ -s scripts/torsolab-modes.dat ] ||
	fail "--script: files missing"
ok; grep -q "set output 'torsolab-modes.png'" scripts/torsolab-modes.gp ||
	fail "--script: the script does not write torsolab-modes.png"
expect 73 "--script twice" -- "$TORSOLAB" plot modes --script scripts
ok; grep -q 'exists (not overwritten); --force replaces it' err.txt || fail "--script twice: $(cat err.txt)"
expect 0 "--script --force" -- "$TORSOLAB" plot modes --script scripts --force
expect 0 "--script makes its directory" -- "$TORSOLAB" plot modes --script newdir
ok; [ -s newdir/torsolab-modes.gp ] || fail "--script newdir: no script"
expect 73 "--script where no directory can be made" -- "$TORSOLAB" plot modes --script nowhere/dir

# ---- a stand-in gnuplot that fails, writes nothing, or writes a figure ----
cat > fake-fail <<'EOF'
#!/bin/sh
echo '"figure.gp" line 3: unknown or ambiguous terminal type' >&2
exit 1
EOF
cat > fake-ok <<'EOF'
#!/bin/sh
printf 'PNG?' > figure.png
EOF
chmod +x fake-fail fake-ok
expect 69 "gnuplot fails" -- env TORSOLAB_GNUPLOT="$work/fake-fail" "$TORSOLAB" plot modes -o out.png
ok; [ "$(cat err.txt)" = 'torsolab: gnuplot failed (exit 1): "figure.gp" line 3: unknown or ambiguous terminal type' ] ||
	fail "gnuplot failure message: $(cat err.txt)"
expect 0 "stand-in gnuplot" -- env TORSOLAB_GNUPLOT="$work/fake-ok" "$TORSOLAB" plot frf -o out.png
ok; [ "$(cat out.png 2>/dev/null)" = 'PNG?' ] || fail "the stand-in's figure was not moved to out.png"
expect 73 "unwritable output" -- env TORSOLAB_GNUPLOT="$work/fake-ok" \
	"$TORSOLAB" plot modes -o "$work/no/such/dir/out.png"
ok; [ -z "$(ls -A tmp)" ] || fail "temporary files left: $(ls -A tmp)"

# ---- impact from CSV time histories ----
awk -v k=1 -v name=flexible -f "$top_srcdir/tests/plot_gen.awk" > flexible.csv
awk -v k=1.345 -v name=rigid -f "$top_srcdir/tests/plot_gen.awk" > rigid.csv
expect 0 "impact --ascii" -- "$TORSOLAB" plot impact --data flexible.csv --data rigid.csv \
	--ascii --width 120 --height 40
for p in 14a 14b 14c 15a 15b 15c; do
	ok; grep -q "Fig. $p" out.txt || fail "impact: no panel $p"
done
ok; grep -q 'Rear impact: flexible vs rigid' out.txt || fail "impact: title from the file names"
expect 0 "impact --labels --panels" -- "$TORSOLAB" plot impact --data flexible.csv \
	--data rigid.csv --labels "flexible torso,rigid torso" --panels 14a,15b --ascii
ok; grep -q 'flexible torso' out.txt || fail "impact: --labels not in the legend"
ok; grep -q 'Fig. 14b' out.txt && fail "impact --panels 14a,15b drew 14b"
expect 2 "--labels count" -- "$TORSOLAB" plot impact --data flexible.csv --data rigid.csv --labels one
printf 'time_ms,t1_ax_g\n0,1\n1,oops\n' > bad.csv
expect 65 "bad CSV" -- "$TORSOLAB" plot impact --data bad.csv
ok; [ "$(cat err.txt)" = "torsolab: bad.csv:3: column 2: 'oops' is not a number" ] ||
	fail "bad CSV message: $(cat err.txt)"
expect 66 "missing CSV" -- "$TORSOLAB" plot impact --data missing.csv
printf 'time_ms,t1_ax_g\n0,1\n1,2\n' > nostick.csv
expect 65 "--animate without body columns" -- "$TORSOLAB" plot impact --data nostick.csv \
	--animate --script scripts
expect 0 "impact --animate --script" -- "$TORSOLAB" plot impact --data flexible.csv \
	--data rigid.csv --animate --script scripts --frame-step 10
ok; grep -q "set terminal gif animate" scripts/torsolab-impact-anim.gp ||
	fail "impact animation script is not an animated gif"
ok; grep -q "do for \[tl_frame = 0:30\]" scripts/torsolab-impact-anim.gp ||
	fail "impact animation: 31 frames every 10 ms over 300 ms expected"

# ---- plot sweep: a study file's metric against a value, and the tornado ----
expect 0 "sweep of backset, both torsos" -- "$TORSOLAB" sweep --vary backset --levels 4 \
	--torso both -j 1 -o study.csv
expect 0 "plot sweep --ascii" -- "$TORSOLAB" plot sweep study.csv --ascii
ok; grep -q 'backset \[m\]' out.txt || fail "plot sweep: no x-axis title 'backset [m]'"
ok; grep -q 't1_ax_sled_peak \[m/s^2\]' out.txt ||
	fail "plot sweep: no y-axis title 't1_ax_sled_peak [m/s^2]'"
ok; grep -q 'flexible torso (4 runs)' out.txt && grep -q 'rigid torso (4 runs)' out.txt ||
	fail "plot sweep: not 4 points per torso in the legend: $(cat out.txt)"
ok; grep -q 'paper.t1_peak_points' out.txt ||
	fail "plot sweep: the note does not name the paper's column for the T1 peak"
# the points drawn are the file's numbers: the script's data against the CSV's columns
expect 0 "plot sweep --script" -- "$TORSOLAB" plot sweep study.csv --metric c1_t1_dx_sled_max \
	--script sweepscr
ok; grep -q "^set arrow from graph 0, first 77 to graph 1, first 77 nohead" \
	sweepscr/torsolab-sweep.gp || fail "plot sweep: no horizontal line at the paper's 77 mm"
ok; grep -q "^set arrow from graph 0, first 93 to graph 1, first 93 nohead" \
	sweepscr/torsolab-sweep.gp || fail "plot sweep: no horizontal line at the paper's 93 mm"
ok; awk -F, '
	FNR == NR { if ($0 !~ /^#/ && $1 == "run") { for (i = 1; i <= NF; i++) c[$i] = i; next }
		    if ($0 !~ /^#/) { n++; x[n] = $c["backset"]; f[n] = $c["flexible.c1_t1_dx_sled_max"];
				      r[n] = $c["rigid.c1_t1_dx_sled_max"] } next }
	/^# block/ { b = $0; sub(/.*series /, "", b); sub(/,.*/, "", b); k = 0; next }
	NF == 1 && $0 != "" { split($0, v, " "); k++; want = b == 1 ? f[k] : r[k]
		if (v[1] - x[k] > 1e-9 || x[k] - v[1] > 1e-9 || v[2] - want > 1e-6 * (want < 0 ? -want : want) ||
		    want - v[2] > 1e-6 * (want < 0 ? -want : want)) { print "point " b "," k ": " $0; bad = 1 }
		cnt[b]++ }
	END { if (cnt[1] != 4 || cnt[2] != 4) { print "points " cnt[1] " " cnt[2]; bad = 1 } exit bad }
	' study.csv sweepscr/torsolab-sweep.dat > cmp.txt || fail "plot sweep data: $(cat cmp.txt)"
expect 65 "plot sweep --metric unknown" -- "$TORSOLAB" plot sweep study.csv --metric nope
expect 65 "plot sweep --value unknown" -- "$TORSOLAB" plot sweep study.csv --value nope
expect 65 "plot sweep --tornado of a grid" -- "$TORSOLAB" plot sweep study.csv --tornado
expect 2 "plot sweep without a file" -- "$TORSOLAB" plot sweep
expect 2 "--metric without sweep" -- "$TORSOLAB" plot modes --metric nic_max
expect 0 "saltelli sweep" -- "$TORSOLAB" sweep --design saltelli -n 4 --vary backset \
	--vary friction -j 1 -o sal.csv
expect 0 "plot sweep --tornado --ascii" -- "$TORSOLAB" plot sweep sal.csv --tornado --ascii
ok; grep -q 'total Sobol index ST' out.txt || fail "tornado: no x-axis title"
# the values' names label the y axis (each at its bar: a tick '+' after the name)
for v in backset friction; do
	ok; grep -q "^ *$v+" out.txt || fail "tornado: '$v' does not label the y axis"
done
"$TORSOLAB" sweep --analyse sal.csv > analyse.txt 2>&1
for v in backset friction; do
	ok
	st=$(awk -F, -v v="$v" '$1 == "flexible.t1_ax_sled_peak" && $2 == v { printf "%.2f", $6 }' \
		analyse.txt)
	grep -q "$v ST=$st " out.txt ||
		fail "tornado: $v's ST is not sweep --analyse's $st: $(grep "$v ST" out.txt)"
done
expect 0 "plot sweep --tornado --script" -- "$TORSOLAB" plot sweep sal.csv --tornado --script tor
ok; grep -q "^set ytics ('backset' 1, 'friction' 2)\|^set ytics ('friction' 1, 'backset' 2)" tor/*.gp ||
	fail "tornado script: no ytics with the names: $(grep ytics tor/*.gp | head -3)"

# ---- plot sweep --map: a metric over two values of a grid ----
expect 0 "grid sweep of two values" -- "$TORSOLAB" sweep --vary backset --vary friction \
	--levels 3 -j 1 -o map.csv
expect 0 "plot sweep --map --ascii" -- "$TORSOLAB" plot sweep map.csv --map --ascii --width 80 \
	--height 24
ok; grep -q 'digit = flexible.t1_ax_sled_peak \[m/s^2\] from:  0 ' out.txt ||
	fail "map: no key row: $(cat out.txt)"
ok; grep -q 'backset \[m\]' out.txt && grep -q '^friction' out.txt || fail "map: axis titles"
ok; [ "$(awk 'length($0) > 80' out.txt | wc -l)" -eq 0 ] || fail "map: a row beyond 80 columns"
ok; grep -q 'grid 3 x 3' out.txt || fail "map: the note names the grid"
# 3 x 3 nodes over about 74 x 14 cells: every row of the plot is digits
ok; [ "$(grep -c '^ *[0-9.]*[|+][0-9]\{20,\}' out.txt)" -ge 10 ] || fail "map: rows of digits: $(cat out.txt)"
# the script: an image over the grid, its numbers the file's; the contour at the paper's 77 mm
expect 0 "plot sweep --map --script" -- "$TORSOLAB" plot sweep map.csv --map \
	--metric c1_t1_dx_sled_max --level 25 --script mapscr
ok; grep -q "index [0-9]* using 1:2:3 with image notitle" mapscr/torsolab-sweep-map.gp ||
	fail "map script: no image"
ok; grep -q "^set cblabel 'flexible.c1_t1_dx_sled_max \[mm\]'" mapscr/torsolab-sweep-map.gp ||
	fail "map script: the colour box label"
ok; grep -q "title 'level 25 mm'" mapscr/torsolab-sweep-map.gp || fail "map script: the level's contour"
ok; awk -F, '
	FNR == NR { if ($0 !~ /^#/ && $1 == "run") { for (i = 1; i <= NF; i++) c[$i] = i; next }
		    if ($0 !~ /^#/) z[sprintf("%.10g %.10g", $c["backset"], $c["friction"])] = \
				$c["flexible.c1_t1_dx_sled_max"]
		    next }
	/^# block .*map/ { on = 1; next }
	/^# block/ { on = 0 }
	on && NF == 1 && $0 != "" { split($0, v, " "); k = sprintf("%.10g %.10g", v[1], v[2]); n++
		if (!(k in z) || v[3] - z[k] > 1e-6 || z[k] - v[3] > 1e-6) { print "node " $0; bad = 1 } }
	END { if (n != 9) { print n " nodes"; bad = 1 } exit bad }
	' map.csv mapscr/torsolab-sweep-map.dat > cmp.txt || fail "map data: $(cat cmp.txt)"
expect 65 "a map of a one-value study" -- "$TORSOLAB" plot sweep study.csv --map
ok; grep -q "two or more values" err.txt || fail "one-value map: $(cat err.txt)"
expect 2 "--map with --tornado" -- "$TORSOLAB" plot sweep map.csv --map --tornado
expect 2 "--level without --map" -- "$TORSOLAB" plot sweep map.csv --level 3
expect 2 "two --value without --map" -- "$TORSOLAB" plot sweep map.csv --value backset \
	--value friction
expect 2 "three --value" -- "$TORSOLAB" plot sweep map.csv --map --value backset \
	--value friction --value backset
expect 2 "--level not a number" -- "$TORSOLAB" plot sweep map.csv --map --level x

echo "plot_cli.sh: $checks checks, $fails failed"
[ "$fails" -eq 0 ]
