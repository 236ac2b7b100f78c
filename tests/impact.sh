#!/bin/sh
# impact.sh - `torsolab impact` and `torsolab compare`: the report, the CSV
# time histories (header channel_unit, row count, rate), --metrics, the
# compare CSV columns, and the exit statuses and messages of usage errors
# (2), bad seat files (65, FILE:LINE) and missing files (66).
. "$(dirname "$0")/lib.sh"

# expect_line FILE N TEXT DESCRIPTION: line N of FILE is exactly TEXT
expect_line() {
	checks=$((checks + 1))
	got=$(sed -n "$2p" "$1")
	[ "$got" = "$3" ] || fail "$4: line $2 is '$got', expected '$3'"
}

run impact
expect_status 0 "impact with the defaults"
expect_stdout "Pulse: Euro NCAP medium" "default pulse is the 16 km/h medium one"
expect_stdout "Torso: flexible" "default torso is the flexible one"
expect_stdout "T1 x-acceleration peak" "report has the T1 peak"
expect_stdout "energy closure" "report has the energy account"

run impact --torso rigid --metrics
expect_status 0 "impact --metrics"
expect_line "$TMPD/out" 1 "metric,unit,value,at_run_end" "metrics CSV header"
checks=$((checks + 1))
awk -F, 'NR > 1 && $4 != 0 { bad = 1 } NF != 4 { bad = 1 } END { exit bad }' "$TMPD/out" ||
	fail "a full run's metrics CSV: not four columns, or a time at the run's end"
expect_stdout "t1_ax_rise_slope,m/s^3," "metrics has the rise slope"
expect_stdout "nic_max,m^2/s^2," "metrics has NIC"
expect_stdout "t1_ax_sled_slope_to_peak,m/s^3," "metrics has the slope to the peak"
expect_stdout "t1_ax_sled_steepest_10ms,m/s^3," "metrics has the steepest 10 ms"
# a run that stops during the head-restraint contact (80.5 to 172 ms): T-HRC
# end is the last sample, marked in the CSV and the report, not a contact end
run impact --duration 100 --metrics
expect_status 0 "impact --duration 100 --metrics"
expect_stdout "thrc_end,ms,100,1" "T-HRC end at the run's end marked"
checks=$((checks + 1))
grep -q '^thrc_start,ms,80\.5[0-9]*,0$' "$TMPD/out" || fail "T-HRC start inside the run: $(grep thrc_start "$TMPD/out")"
run impact --duration 100
expect_status 0 "impact --duration 100"
checks=$((checks + 1))
grep -q '^  T-HRC end  *100 ms (end)$' "$TMPD/out" ||
	fail "the report does not mark T-HRC end at the run's end: $(grep 'T-HRC end' "$TMPD/out")"
expect_stdout "during the head-restraint contact" "the report's note says why"

# the steepest 10 ms recomputed from the written trace (the same CFC 60
# channel): the largest (x[i+100] - x[i]) / 10 ms with i + 100 <= the peak
run impact --torso rigid --metrics --csv "$TMPD/steep.csv"
expect_status 0 "impact --metrics --csv"
checks=$((checks + 1))
m=$(awk -F, '$1 == "t1_ax_sled_steepest_10ms" { print $3 }' "$TMPD/out")
c=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "t1_ax_sled_m_s2") c = i; next }
	{ x[NR - 2] = $c; if (NR == 2 || $c > pk) { pk = $c; ip = NR - 2 } }
	END { b = -1e300; for (i = 0; i + 100 <= ip; i++) { s = (x[i + 100] - x[i]) / 0.01;
	      if (s > b) b = s }; printf "%.10g", b }' "$TMPD/steep.csv")
if ! awk -v m="$m" -v c="$c" 'BEGIN { d = m - c; if (d < 0) d = -d; exit !(m != "" && d <= 1e-6 * c) }'; then
	echo "FAIL: steepest 10 ms $m, recomputed from the trace $c"
	failed=$((failed + 1))
fi

run impact --duration 50 --rate 10000 --csv "$TMPD/h.csv"
expect_status 0 "impact --csv FILE"
checks=$((checks + 1))
head -1 "$TMPD/h.csv" | grep -q '^time_s,sled_ax_m_s2,t1_ax_m_s2,' ||
	fail "CSV header names channel and unit: $(head -c 200 "$TMPD/h.csv")"
checks=$((checks + 1))
head -1 "$TMPD/h.csv" | grep -q 'c1_t1_dx_m,.*neck_fx_N,neck_fz_N,neck_my_N_m' ||
	fail "CSV header has C1-T1 and the upper-neck loads"
checks=$((checks + 1))
n=$(wc -l <"$TMPD/h.csv")
[ "$n" -eq 502 ] || fail "50 ms at 10 kHz is 501 samples + header, got $n lines"
checks=$((checks + 1))
sed -n 502p "$TMPD/h.csv" | grep -q '^0.05,' || fail "last sample at 0.05 s: $(sed -n 502p "$TMPD/h.csv" | cut -c1-40)"

run impact --duration 20 --csv -
expect_status 0 "impact --csv - (stdout)"
expect_line "$TMPD/out" 1 "$(head -1 "$TMPD/h.csv")" "stdout CSV has the same header"
run impact --duration 20 --csv - --metrics
expect_status 2 "impact --csv - --metrics: both to stdout"
expect_stderr_line "both write to standard output" "--csv - --metrics: its message"

# the memory cap (issue 14 item 10): refused at once, in one line, before
# anything is allocated or integrated (about 14 GB otherwise)
run impact --rate 1e6 --duration 10000
expect_status 2 "impact over the memory cap"
expect_stderr_line "torsolab: a run of 10000001 samples x 91 channels would need 14.6 GB, over the cap of 32 Mi values" \
	"the cap's message"
run compare --rate 1e6 --duration 10000
expect_status 2 "compare over the memory cap"

run compare --csv --duration 200
expect_status 0 "compare --csv"
expect_line "$TMPD/out" 1 \
	"metric,unit,flexible,rigid,rigid_vs_flexible_percent,paper,flexible_at_run_end,rigid_at_run_end" \
	"compare CSV columns"
checks=$((checks + 1))
grep -q ',1,[01]$\|,[01],1$' "$TMPD/out" && fail "a 200 ms compare has a time at its end: $(grep ',1,[01]$\|,[01],1$' "$TMPD/out")"
run compare --csv --duration 100
expect_status 0 "compare --csv --duration 100"
expect_stdout "thrc_end,ms,100,100,,,1,1" "compare marks T-HRC end at the run's end in both torsos"
expect_stdout 't1_ax_peak,m/s^2,' "compare has the T1 peak"
expect_stdout 'rigid +34.5 %' "compare quotes the paper's T1 figure"
expect_stdout 'head_torso_rotation_pattern,,' "compare has the rotation patterns"

run compare --duration 200
expect_status 0 "compare (table)"
expect_stdout "Against the paper" "compare states the goal"
expect_stdout "mean slope between 10 % and 90 % of the peak on the rising edge" \
	"compare defines the slope"

# a ranges file by a bare name in the current directory, as -s, -p and
# sweep --ranges= take theirs (it was looked for among the shipped ones only)
mkdir "$TMPD/here"
awk '/^\[range backset\]/ { on = 1 } /^\[range / && !/backset/ { on = 0 } on' \
	"$top_srcdir/data/ranges/paper-seat.ini" >"$TMPD/here/one.ini"
(cd "$TMPD/here" && "$TORSOLAB" compare --sensitivity=one.ini --csv --duration 150) \
	>"$TMPD/out" 2>"$TMPD/err"
status=$?
expect_status 0 "compare --sensitivity=FILE in the current directory"
expect_stdout 'backset,0.02,m,' "its one range at its low end"

# one-at-a-time sensitivity over the shipped ranges
run compare --sensitivity --csv --duration 150
expect_status 0 "compare --sensitivity --csv"
expect_line "$TMPD/out" 1 \
	"parameter,value,unit,t1_peak_percent,t1_slope_percent,c1_t1_flexible_mm,c1_t1_rigid_mm,c1_t1_velocity_percent,pattern_flexible,pattern_rigid,failure,source" \
	"sensitivity CSV columns"
expect_stdout 'as_given,,,' "the files' own comparison first"
expect_stdout 'frame_stiffness,5000,N m/rad,' "frame stiffness at its low end"
expect_stdout 'frame_stiffness,20000,N m/rad,' "... and at its high end"
checks=$((checks + 1))
nr=$(grep -c '^\[range ' "$top_srcdir/data/ranges/paper-seat.ini")
n=$(wc -l <"$TMPD/out")
[ "$n" -eq $((2 * nr + 2)) ] || fail "header, as given, two rows per range: $n lines for $nr ranges"
run compare --sensitivity --duration 150
expect_status 0 "compare --sensitivity (table)"
expect_stdout "documented range" "the table says what it varies"
cat >"$TMPD/bad-ranges.ini" <<'EOF'
[range x]
file = seat
section = backrest
key = frame_stiffness
low = 2e4
high = 5e3
source = [E] reversed
EOF
run compare --sensitivity="$TMPD/bad-ranges.ini"
expect_status 65 "bad ranges file"
expect_stderr_line "bad-ranges.ini:6:" "ranges error names FILE:LINE"
run compare --sensitivity="$TMPD/no-such-ranges.ini"
expect_status 66 "missing ranges file"
run impact --sensitivity
expect_status 2 "impact takes no --sensitivity"

# usage errors: exit 2
run impact --torso bendy
expect_status 2 "unknown torso"
checks=$((checks + 1))
[ ! -s "$TMPD/out" ] || fail "usage error prints nothing on stdout"
run compare --torso rigid
expect_status 2 "compare takes no --torso"
run impact --rate 5
expect_status 2 "rate out of range"
run impact --csv
expect_status 2 "--csv needs a file"
run impact --rate 1000
expect_status 2 "rate too low for CFC 600"
expect_stderr_line "CFC 600" "message names the filter class"
expect_stderr_line "(--raw reports the figures of the unfiltered channels only)" \
	"... and the way without filters"
run compare --raw
expect_status 2 "compare takes no --raw"

# data errors: 65 with FILE:LINE; missing files: 66
cat >"$TMPD/bad-seat.ini" <<'EOF'
[seat]
name = broken
[backrest]
recliner_stiffness = -5
EOF
run impact -s "$TMPD/bad-seat.ini"
expect_status 65 "bad seat file"
expect_stderr_line "bad-seat.ini:4:" "seat error names FILE:LINE"
run impact -s "$TMPD/no-such-seat.ini"
expect_status 66 "missing seat file"
run impact -p "$TMPD/no-such-pulse.ini"
expect_status 66 "missing pulse file"

# an absurd pulse diverges: exit 1 and the time in the message
printf 'time_s,accel_g\n0,0\n0.001,400\n0.05,400\n0.051,0\n0.3,0\n' >"$TMPD/huge.csv"
run impact -p "$TMPD/huge.csv"
expect_status 1 "a 400 g pulse diverges"
expect_stderr_line "integration diverged at t = " "divergence message"

# --raw: no filter runs, so any rate will do; only the figures of unfiltered
# channels are given, and they are the filtered run's (those channels carry
# no class)
run impact --raw --rate 1000 --duration 150
expect_status 0 "impact --raw --rate 1000 (no filter needs 6 kHz)"
expect_stdout "Metrics of the unfiltered channels (--raw)" "raw report says so"
checks=$((checks + 1))
grep -q '^  T1 x-acceleration peak (T1 frame, CFC 60) *-$' "$TMPD/out" ||
	fail "raw report gives a T1 peak: $(grep 'T1 x-acceleration peak' "$TMPD/out")"
run impact --raw --rate 1000 --duration 150 --metrics
expect_status 0 "impact --raw --metrics"
cp "$TMPD/out" "$TMPD/raw1k.csv"
run impact --duration 150 --metrics
cp "$TMPD/out" "$TMPD/filtered.csv"
checks=$((checks + 1))
awk -F, 'NR == FNR { v[$1] = $3; next }
	$1 == "t1_ax_peak" || $1 == "nic_max" || $1 == "nkm_max" || $1 == "neck_fz_max" ||
	$1 == "thrc_start" { if ($3 != "") { print $1 " given raw: " $3; bad = 1 } }
	$1 == "c1_t1_dx_sled_max" || $1 == "t1_x_min" || $1 == "head_torso_rotation_max" {
		d = $3 - v[$1]; if (d < 0) d = -d
		if ($3 == "" || d > 1e-3 * (v[$1] < 0 ? -v[$1] : v[$1])) {
			print $1 ": raw 1 kHz " $3 ", filtered 10 kHz " v[$1]; bad = 1 } }
	END { exit bad }' "$TMPD/filtered.csv" "$TMPD/raw1k.csv" > "$TMPD/cmp" ||
	fail "raw 1 kHz metrics against the filtered 10 kHz ones: $(cat "$TMPD/cmp")"

# a run whose T1 acceleration has no rising edge to a positive peak: a
# computed result, so exit 1 (not 65, bad data) and the reason
printf 'time_s,accel_g\n0,0\n0.01,-1\n0.05,-1\n0.06,0\n0.3,0\n' >"$TMPD/backward.csv"
run impact -p "$TMPD/backward.csv" --duration 100
expect_status 1 "a pulse pushing the seat rearward: no T1 peak"
expect_stderr_line "T1 x-acceleration (T1 frame, CFC 60) never rises above zero in this run" \
	"no-peak message"
# the shipped table pulse reversed: the torso leaves the backrest and its
# T1 channel shows the filter's ringing (about 4e-3 m/s^2 against a 98 m/s^2
# pulse), which is no peak either (metrics.h TL_METRICS_RISE_SHARE), in
# impact and in a study's row alike
awk -F, '/^[0-9]/ { printf "%s,%.3f\n", $1, -$2; next } { print }' \
	"$top_srcdir/data/pulses/example-table.csv" >"$TMPD/reversed.csv"
run impact -p "$TMPD/reversed.csv"
expect_status 1 "the table pulse reversed: no T1 peak"
expect_stderr_line "never rises to a peak in this run" "reversed-pulse message"
run sweep -p "$TMPD/reversed.csv" --vary backset=0.03:0.05:2 -o "$TMPD/rev.csv"
expect_status 0 "a study of the reversed pulse"
checks=$((checks + 1))
[ "$(grep '^0,' "$TMPD/rev.csv" | cut -d, -f3-7)" = ",,,," ] ||
	fail "a study row gives the reversed pulse a T1 peak: $(grep '^0,' "$TMPD/rev.csv" | cut -c1-80)"
printf 'time_s,accel_g\n0,0\n0.3,0\n' >"$TMPD/nothing.csv"
run impact -p "$TMPD/nothing.csv" --duration 100
expect_status 1 "no pulse: no rise"
expect_stderr_line "no rise slope" "no-rise message"
run impact -p "$TMPD/backward.csv" --duration 100 --raw
expect_status 0 "--raw needs no rise slope"

# a model without occupant data: FILE:LINE of its [model] section, 65
trunk="$top_srcdir/lessons/models/two-link-trunk.ini"
line=$(grep -n '^\[model\]' "$trunk" | cut -d: -f1)
run impact -m "$trunk"
expect_status 65 "a model without [pelvis]"
expect_stderr_line "two-link-trunk.ini:$line: model '" "no [pelvis]: FILE:LINE of [model]"
expect_stderr_line "has no [pelvis] section" "no [pelvis]: says what is missing"

# the human reports keep to 80 columns, without trailing blanks.  A file path
# is one word that cannot be wrapped, and its length is where the checkout
# lives, not the report's: the data and source directories count as one
# column each ("compare --sensitivity" prints its ranges file's path).
# expect_width FILE DESCRIPTION
expect_width() {
	checks=$((checks + 1))
	DIR1=$TORSOLAB_DATADIR DIR2=$top_srcdir awk '
		function squeeze(s, dir,   i) {
			if (dir == "")
				return s
			while ((i = index(s, dir)) > 0)
				s = substr(s, 1, i - 1) "@" substr(s, i + length(dir))
			return s
		}
		{ line = squeeze(squeeze($0, ENVIRON["DIR1"]), ENVIRON["DIR2"]) }
		length(line) > 80 { print FILENAME ":" NR ": " length(line) " columns: " $0; bad = 1 }
		/ $/ { print FILENAME ":" NR ": trailing blank: " $0; bad = 1 }
		END { exit bad }' "$1" > "$TMPD/width" || fail "$2: $(head -3 "$TMPD/width")"
}
run impact --duration 200
expect_width "$TMPD/out" "impact report"
expect_stdout "  T1 x displacement, sled frame, min (- rearward)" "T1 x label says the sign"
checks=$((checks + 1))
grep -q '^  Nkm max  *[0-9.e+-]*$' "$TMPD/out" || fail "Nkm row: $(grep 'Nkm max' "$TMPD/out")"
# figures rounded to what the integration resolves (default tol 1e-5: 0.01 mm,
# 1e-4 deg, 0.001 m/s): no noise such as 2.9e-06 mm, -5.3e-10 deg or -0 m/s
checks=$((checks + 1))
grep -E ' (mm|deg|m/s)$' "$TMPD/out" | grep -E ' -?[0-9.]+e-[0-9]+ | -0 ' >"$TMPD/noise" &&
	fail "noise printed: $(head -3 "$TMPD/noise")"
expect_stdout "  C1-T1 displacement in the T1 frame, max (+ rearward)           0 mm" \
	"C1-T1 in the T1 frame (2.9e-06 mm computed) is 0"
expect_stdout "  head-torso rotation, min (- extension)                         0 deg" \
	"head-torso rotation min (-5.3e-10 deg computed) is 0"
checks=$((checks + 1))
grep -q '(end)' "$TMPD/out" && fail "a 200 ms run has a peak at its end: $(grep '(end)' "$TMPD/out")"
# a run shorter than the rise: its peaks are its last sample, and it says so
run impact --duration 20
expect_status 0 "impact --duration 20"
checks=$((checks + 1))
# (the sled-axis peak at least: the soft torso's T1-frame trace may turn
# over inside 20 ms)
[ "$(grep -c '^    its time  *20 ms (end)$' "$TMPD/out")" -ge 1 ] ||
	fail "the T1 peaks' times at the end of a 20 ms run: $(grep 'its time' "$TMPD/out")"
expect_stdout "(the time is the last sample, 20 ms)" \
	"a 20 ms run says its peaks are at its end"
expect_width "$TMPD/out" "impact report of a 20 ms run"
checks=$((checks + 1))
grep -E ' (mm|deg|m/s)$' "$TMPD/out" | grep -E ' -?[0-9.]+e-[0-9]+ | -0 ' >"$TMPD/noise" &&
	fail "noise printed (20 ms): $(head -3 "$TMPD/noise")"
run impact --duration 20 --metrics
checks=$((checks + 1))
grep -q ',-0,[01]$' "$TMPD/out" && fail "impact --metrics prints -0: $(grep ',-0,[01]$' "$TMPD/out")"
run compare --duration 20
expect_stdout "c1_t1_dx_max_time: the run ended before the peak" \
	"compare of a 20 ms run says which peaks are at its end"
expect_width "$TMPD/out" "compare report of a 20 ms run"
run compare --duration 200
cp "$TMPD/out" "$TMPD/compare.txt"
expect_width "$TMPD/compare.txt" "compare report"
# the table's columns: name, unit, flexible, rigid (right-aligned at fixed ends)
checks=$((checks + 1))
awk '/^  metric  *unit  *flexible  *rigid rigid\/flex  paper$/ { h = $0; on = 1; next }
	on && /^  [a-z0-9_]+ / && $1 != "head_torso_rotation_pattern" {
		if (substr($0, 48, 1) == " " || substr($0, 59, 1) == " " || substr($0, 49, 1) != " ") {
			print "misaligned: " $0; bad = 1 } n++ }
	on && /^$/ { on = 0 }
	END { if (!h || n < 30) { print "header " h ", " n " rows"; bad = 1 } exit bad }' \
	"$TMPD/compare.txt" > "$TMPD/cols" || fail "compare table: $(head -3 "$TMPD/cols")"
# the rotation-pattern row has both patterns and the paper's
checks=$((checks + 1))
grep -Eq '^  head_torso_rotation_pattern +(R|E|R-E|E-R|-) +(R|E|R-E|E-R|-) +R / E-R$' \
	"$TMPD/compare.txt" ||
	fail "rotation-pattern row: $(grep 'head_torso_rotation_pattern' "$TMPD/compare.txt")"
expect_stdout "  C1-T1 max, rigid" "against the paper: C1-T1 rigid"
run compare --sensitivity --duration 150
expect_width "$TMPD/out" "compare --sensitivity report"
# ... wherever the data live: here under a 100-character directory
long=$TMPD/$(printf '%0100d' 0 | tr 0 d)
mkdir "$long"
ln -s "$TORSOLAB_DATADIR" "$long/data"
TORSOLAB_DATADIR=$long/data run compare --sensitivity --duration 150
expect_status 0 "compare --sensitivity, data in a long directory"
expect_stdout "$long/data/ranges/" "the report names the ranges file in the long directory"
TORSOLAB_DATADIR=$long/data expect_width "$TMPD/out" \
	"compare --sensitivity report, data in a long directory"

# rigid vs flexible in per cent: of two values of one sign, the change of
# their size (a minimum more negative is a larger one); none for opposite signs
run compare --csv --duration 200
checks=$((checks + 1))
awk -F, 'NR > 1 && $5 != "" {
		f = $3 + 0; r = $4 + 0; p = $5 + 0
		if (f * r < 0) { print $1 ": opposite signs, yet " p " %"; bad = 1 }
		want = (r - f) / f * 100
		if (p - want > 1e-3 * (want < 0 ? -want : want) + 1e-6 ||
		    want - p > 1e-3 * (want < 0 ? -want : want) + 1e-6) {
			print $1 ": " p " %, expected " want; bad = 1 }
		if ((r < 0 ? -r : r) > (f < 0 ? -f : f) && p < 0) { print $1 ": larger, yet " p; bad = 1 } }
	END { exit bad }' "$TMPD/out" > "$TMPD/pc" || fail "compare percentages: $(head -3 "$TMPD/pc")"
expect_stdout 'c1_t1_dx_sled_max,mm,' "compare has C1-T1 along sled x"
checks=$((checks + 1))
grep -q '^c1_t1_dx_sled_max,mm,.*,flexible 77 mm; rigid 93 mm; rigid +20 %,0,0$' "$TMPD/out" ||
	fail "C1-T1 paper text: $(grep '^c1_t1_dx_sled_max,' "$TMPD/out")"

# The neck-stop torso beside the paper's: seated-torso.ini's every line but
# the header note, the name and the stop keys (comments after ';' aside)
DATA=${top_srcdir:-.}/data
checks=$((checks + 1))
strip() { sed -e 's/[[:space:]]*;.*$//' -e '/^$/d' "$1" | grep -v -e '^name = ' -e '^rom_' -e '^stop_'; }
strip "$DATA/models/seated-torso.ini" > "$TMPD/paper-model"
strip "$DATA/models/seated-torso-endstops.ini" > "$TMPD/stop-model"
cmp -s "$TMPD/paper-model" "$TMPD/stop-model" ||
	fail "seated-torso-endstops.ini is seated-torso.ini plus stops: $(diff "$TMPD/paper-model" "$TMPD/stop-model" | head -5)"
checks=$((checks + 1))
[ "$(grep -c '^rom_' "$DATA/models/seated-torso-endstops.ini")" -eq 4 ] ||
	fail "seated-torso-endstops.ini: two ranges at T1 and two at C0"

# the stops act beyond the neck's range, mostly in the rebound: the T1
# peaks stay within 0.1 % of the paper model's, the rotation is smaller
run compare -m "$DATA/models/seated-torso-endstops.ini" --csv
expect_status 0 "compare -m seated-torso-endstops.ini"
cp "$TMPD/out" "$TMPD/stops.csv"
run compare --csv
cp "$TMPD/out" "$TMPD/paper.csv"
checks=$((checks + 1))
awk -F, 'FNR == 1 { f++ } $1 == "t1_ax_sled_peak" { fl[f] = $3; ri[f] = $4 }
	function near(a, b) { d = a - b; if (d < 0) d = -d; return d <= 1e-3 * b }
	END { exit !(near(fl[2], fl[1]) && near(ri[2], ri[1])) }' "$TMPD/paper.csv" "$TMPD/stops.csv" ||
	fail "end stops change the T1 peaks: $(grep -h '^t1_ax_sled_peak,' "$TMPD/paper.csv" "$TMPD/stops.csv")"
checks=$((checks + 1))
awk -F, '$1 == "head_torso_rotation_max" { f = $3 } END { exit !(f > 50 && f < 85) }' \
	"$TMPD/stops.csv" || fail "end stops: $(grep '^head_torso_rotation_max,' "$TMPD/stops.csv")"

finish
