#!/bin/sh
# plot_impact.sh - `torsolab plot impact` without --data runs the flexible and
# the rigid torso itself: the text figure shows both curves, its T1 peaks land
# where `torsolab compare --csv` puts them (time and value within a cell), it
# is the figure of the CSV files `torsolab impact --csv` writes, the stick
# figure of one run, the options of impact, and the usage errors.  (The PNG
# and GIF files: plot_render.sh, which needs gnuplot.)
. "$(dirname "$0")/lib.sh"
LC_ALL=C
export LC_ALL
unset DISPLAY TORSOLAB_GNUPLOT

run plot impact --ascii
expect_status 0 "plot impact --ascii runs the impact itself"
checks=$((checks + 1))
[ "$(wc -l <"$TMPD/out")" -eq 22 ] || fail "plot impact --ascii: $(wc -l <"$TMPD/out") lines, expected 22"
checks=$((checks + 1))
awk 'length($0) > 78 { exit 1 }' "$TMPD/out" || fail "plot impact --ascii: a line over 78 columns"
expect_stdout "Rear impact: flexible vs rigid torso; Euro NCAP medium" "the title names both runs and the pulse"
# at 78 columns the panel titles drop "Fig. " rather than cut a word, a
# title still too long ends in "~" at a blank, and the legend, too wide for
# a panel's header, takes the figure's bottom row whole (issue 14 item 21)
for p in 14a 14b 14c 15a 15b 15c; do
	expect_stdout "$p: " "panel $p"
done
expect_stdout "14a: T1 x-acceleration" "a title that fits without 'Fig. ' is whole"
expect_stdout "15a: C1-T1 relative~" "a title too long is cut at a blank, marked"
expect_stdout "... sled" "the legend names the sled"
expect_stdout "flexible torso" "the legend names the flexible torso"
expect_stdout "rigid torso" "the legend names the rigid torso"
# both curves: the first run's glyph '*' and the second's 'o' in the plot
# areas (below the header rows)
checks=$((checks + 1))
tail -n +4 "$TMPD/out" | grep -q '\*' && tail -n +4 "$TMPD/out" | grep -q 'o.*o' ||
	fail "plot impact --ascii: not both curves ('*' and 'o')"

# one wide panel: the legend names the two runs; the peaks where compare says
W=150 H=60
run plot impact --ascii --panels 14a --width $W --height $H
expect_status 0 "plot impact --panels 14a"
cp "$TMPD/out" "$TMPD/14a.txt"
expect_stdout "*** flexible torso  ooo rigid torso" "legend of the two runs"
run compare --csv
expect_status 0 "compare --csv"
cp "$TMPD/out" "$TMPD/compare.csv"
# peak_check GLYPH COLUMN NAME: the topmost row holding GLYPH is within a row
# of compare's t1_ax_sled_peak (in g) and one of its cells within a column of
# t1_ax_sled_peak_time; the axes' values come from their tick labels (a
# straight line through them gives the cell sizes; canvas.h: a tick sits on
# its cell)
peak_check() {
	checks=$((checks + 1))
	peak=$(awk -F, -v c="$2" '$1 == "t1_ax_sled_peak" { print $c / 9.80665 }' "$TMPD/compare.csv")
	tpeak=$(awk -F, -v c="$2" '$1 == "t1_ax_sled_peak_time" { print $c }' "$TMPD/compare.csv")
	awk -v g="$1" -v peak="$peak" -v tpeak="$tpeak" -v name="$3" '
	{ line[NR] = $0 }
	# the x axis: "  +----+----" with its tick labels on the next line
	/^ *\+[-+]+$/ { xaxis = NR }
	END {
		if (!xaxis) { print name ": no x axis"; exit 1 }
		ax = index(line[xaxis], "+")            # the y axis column
		# x ticks: every "+" right of the corner, labels in order below
		nt = 0
		for (c = ax + 1; c <= length(line[xaxis]); c++)
			if (substr(line[xaxis], c, 1) == "+") tick[++nt] = c
		nl = split(line[xaxis + 1], lab, " ")
		if (nt != nl || nt < 2) { print name ": " nt " x ticks, " nl " labels"; exit 1 }
		# value = x0 + dx column, fitted to every tick (least squares: the
		# ticks are rounded to their cells)
		sx = sy = sxx = sxy = 0
		for (i = 1; i <= nt; i++) {
			sx += tick[i]; sy += lab[i]; sxx += tick[i] * tick[i]; sxy += tick[i] * lab[i] }
		dx = (nt * sxy - sx * sy) / (nt * sxx - sx * sx)         # ms per column
		x0 = (sy - dx * sx) / nt
		# y ticks: rows "  12+" with the "+" on the axis column
		ny = 0
		for (r = 1; r < xaxis; r++)
			if (substr(line[r], ax, 1) == "+" && substr(line[r], 1, ax - 1) ~ /^ *-?[0-9.]+$/) {
				yr[++ny] = r; yv[ny] = substr(line[r], 1, ax - 1) + 0 }
		if (ny < 2) { print name ": " ny " y ticks"; exit 1 }
		sx = sy = sxx = sxy = 0
		for (i = 1; i <= ny; i++) {
			sx += yr[i]; sy += yv[i]; sxx += yr[i] * yr[i]; sxy += yr[i] * yv[i] }
		b = (ny * sxy - sx * sy) / (ny * sxx - sx * sx)           # g per row (< 0)
		y0 = (sy - b * sx) / ny
		dy = -b
		# the plot area: rows with the axis line at ax, above the x axis
		for (r = 1; r < xaxis; r++) {
			ch = substr(line[r], ax, 1)
			if (ch != "|" && ch != "+") continue
			if (index(substr(line[r], ax + 1), g)) { top = r; break }
		}
		if (!top) { print name ": no " g " in the plot"; exit 1 }
		a = y0 + b * top
		best = -1
		for (c = ax + 1; c <= length(line[top]); c++)
			if (substr(line[top], c, 1) == g) {
				t = x0 + c * dx
				e = t - tpeak; if (e < 0) e = -e
				if (best < 0 || e < best) { best = e; tbest = t }
			}
		ea = a - peak; if (ea < 0) ea = -ea
		if (ea > dy || best > dx) {
			printf "%s: plotted peak %.3g g at %.4g ms (cells %.3g g x %.3g ms), " \
			       "compare %.4g g at %.4g ms\n", name, a, tbest, dy, dx, peak, tpeak
			exit 1
		}
	}' "$TMPD/14a.txt" > "$TMPD/peak" || fail "$(cat "$TMPD/peak")"
}
peak_check '*' 3 "flexible T1 peak"
peak_check 'o' 4 "rigid T1 peak"

# the same figure as from the CSV files torsolab impact --csv writes (the
# channels the CSV gives, read back at its 9 digits), but for the title row
run impact --csv "$TMPD/flexible.csv"
run impact --torso rigid --csv "$TMPD/rigid.csv"
run plot impact --ascii --width 120 --height 40 --data "$TMPD/flexible.csv" \
	--data "$TMPD/rigid.csv" --labels "flexible torso,rigid torso"
tail -n +2 "$TMPD/out" > "$TMPD/from-csv.txt"
run plot impact --ascii --width 120 --height 40
tail -n +2 "$TMPD/out" > "$TMPD/direct.txt"
checks=$((checks + 1))
cmp -s "$TMPD/from-csv.txt" "$TMPD/direct.txt" ||
	fail "plot impact differs from the figure of impact --csv: $(diff "$TMPD/from-csv.txt" "$TMPD/direct.txt" | head -5)"

# impact's options: the duration sets the time axis; another seat or pulse runs
run plot impact --ascii --panels 15a --width 100 --height 24 --duration 120
expect_status 0 "plot impact --duration 120"
checks=$((checks + 1))
last=$(awk '/^ *\+[-+]+$/ { getline; n = split($0, l, " "); print l[n] }' "$TMPD/out")
[ -n "$last" ] && [ "$last" -le 120 ] && [ "$last" -ge 100 ] ||
	fail "--duration 120: the last time tick is '$last'"
run plot impact --ascii -p euroncap-low -s paper-seat --panels 14a
expect_status 0 "plot impact -p -s"
expect_stdout "Euro NCAP low" "the pulse -p names is run"

# the stick figure of one run (flexible by default, --torso rigid): the
# script's frames and title, no gnuplot needed
run plot impact --animate --script "$TMPD/anim" --frame-step 20
expect_status 0 "plot impact --animate --script"
checks=$((checks + 1))
grep -q "title 'Rear impact: flexible torso;" "$TMPD/anim/torsolab-impact-anim.gp" ||
	fail "the animation is not the flexible torso's"
checks=$((checks + 1))
# 300 ms every 20 ms: frames at 0, 20, ..., 300
grep -q 't = 300 ms' "$TMPD/anim/torsolab-impact-anim.gp" && ! grep -q 't = 310 ms' "$TMPD/anim/torsolab-impact-anim.gp" ||
	fail "stick-figure frames: $(grep -o "t = [0-9]* ms" "$TMPD/anim/torsolab-impact-anim.gp" | tail -2)"
run plot impact --animate --torso rigid --script "$TMPD/anim" --force
expect_status 0 "plot impact --animate --torso rigid"
checks=$((checks + 1))
grep -q "title 'Rear impact: rigid torso;" "$TMPD/anim/torsolab-impact-anim.gp" ||
	fail "--torso rigid: the animation is not the rigid torso's"

# errors: usage 2; a model without occupant data 65 at FILE:LINE
run plot impact --torso rigid --ascii
expect_status 2 "--torso without --animate"
run plot impact --data "$TMPD/flexible.csv" -s paper-seat --ascii
expect_status 2 "-s with --data"
run plot impact --data "$TMPD/flexible.csv" -m seated-torso --ascii
expect_status 2 "-m with --data"
run plot impact --labels a,b --ascii
expect_status 2 "--labels without --data"
run plot impact --gravity off --ascii
expect_status 2 "--gravity for impact"
run plot impact --duration 0 --ascii
expect_status 2 "--duration 0"
run plot impact --torso bendy --animate --script "$TMPD/x"
expect_status 2 "unknown --torso"
run plot modes -p euroncap-low --ascii
expect_status 2 "-p for modes"
trunk="$top_srcdir/lessons/models/two-link-trunk.ini"
line=$(grep -n '^\[model\]' "$trunk" | cut -d: -f1)
run plot impact -m "$trunk" --ascii
expect_status 65 "plot impact on a model without [pelvis]"
expect_stderr_line "two-link-trunk.ini:$line:" "no [pelvis]: FILE:LINE"
run plot impact -p "$TMPD/no-such-pulse.ini" --ascii
expect_status 66 "plot impact with a missing pulse"

finish
