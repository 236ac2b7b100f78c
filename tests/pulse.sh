#!/bin/sh
# pulse.sh - `torsolab pulse`: the default pulse's characteristics, the CSV
# header and samples, --list, and the exit statuses and FILE:LINE messages
# of bad pulse files (65), missing files (66) and usage errors (2).
set -u
: "${TORSOLAB:?TORSOLAB must name the torsolab binary}"

fails=0
checks=0
tmp=$(mktemp -d "${TMPDIR:-/tmp}/torsolab-pulse-sh.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT

fail() {
	echo "FAIL: $*"
	fails=$((fails + 1))
}

# expect STATUS DESCRIPTION -- COMMAND...: run, keep stdout/stderr in $tmp/out, $tmp/err
expect() {
	want=$1
	what=$2
	shift 3
	checks=$((checks + 1))
	"$@" >"$tmp/out" 2>"$tmp/err"
	got=$?
	[ "$got" -eq "$want" ] || fail "$what: exit $got, expected $want ($(head -c 300 "$tmp/err"))"
}

# has FILE TEXT DESCRIPTION: FILE contains TEXT (fixed string)
has() {
	checks=$((checks + 1))
	grep -qF -- "$2" "$1" || fail "$3: '$2' not in $(basename "$1"): $(head -c 400 "$1")"
}

# the default pulse: Euro NCAP medium, 16 km/h, 10 g, T = 2 dv/peak = 90.64 ms
expect 0 "default pulse" -- "$TORSOLAB" pulse
has "$tmp/out" "16.000 km/h" "default delta-V"
has "$tmp/out" "10.000 g" "default peak"
has "$tmp/out" "90.64 ms" "default duration"
has "$tmp/out" "mean slope between 10 % and 90 % of the peak on the rising edge" \
	"rise slope definition printed"
has "$tmp/out" "0.2990 g/ms" "haversine 10-90 slope: 8 g / 26.754 ms"

expect 0 "high pulse" -- "$TORSOLAB" pulse -p euroncap-high
has "$tmp/out" "24.000 km/h" "high delta-V"
has "$tmp/out" "113.30 ms" "high duration"

# CSV: header, one row per ms from 0 to 91 ms (the end, 90.64 ms, rounded up), last
# velocity = delta-V
expect 0 "CSV" -- "$TORSOLAB" pulse --csv
checks=$((checks + 1))
[ "$(head -n 1 "$tmp/out")" = "time_s,accel_m_s2,accel_g,velocity_m_s" ] ||
	fail "CSV header: $(head -n 1 "$tmp/out")"
checks=$((checks + 1))
[ "$(wc -l <"$tmp/out")" -eq 93 ] || fail "CSV rows: $(wc -l <"$tmp/out") lines, expected 93"
checks=$((checks + 1))
tail -n 1 "$tmp/out" | awk -F, '{ d = $4 - 16 / 3.6; if (d < -1e-9 || d > 1e-9 || $2 != 0) exit 1 }' ||
	fail "CSV last row $(tail -n 1 "$tmp/out"): velocity should be 4.4444 m/s, accel 0"
checks=$((checks + 1))
awk -F, 'NR > 1 && $2 > m { m = $2 } END { if (m < 98.0 || m > 98.0665) exit 1 }' "$tmp/out" ||
	fail "CSV peak should be just under 98.0665 m/s^2"
expect 0 "CSV at 10 kHz" -- "$TORSOLAB" pulse --csv --rate 10000 -p iiwpg
checks=$((checks + 1))
[ "$(wc -l <"$tmp/out")" -eq 909 ] || fail "10 kHz rows: $(wc -l <"$tmp/out"), expected 909"

expect 0 "list" -- "$TORSOLAB" pulse --list
has "$tmp/out" "euroncap-medium.ini" "list shows the default"
has "$tmp/out" "haversine" "list shows the shapes"
expect 0 "help pulse" -- "$TORSOLAB" help pulse
has "$tmp/out" "--rate HZ" "help text"

# a measured CSV read directly and through an INI
printf '# test\ntime_s,accel_g\n0,0\n0.05,10\n0.1,0\n' >"$tmp/ok.csv"
expect 0 "CSV pulse" -- "$TORSOLAB" pulse -p "$tmp/ok.csv"
has "$tmp/out" "17.652 km/h" "CSV delta-V: 0.5 x 10 g x 0.1 s = 4.903 m/s"
printf '[pulse]\nname = rec\nfile = ok.csv\n' >"$tmp/rec.ini"
expect 0 "INI with file" -- "$TORSOLAB" pulse -p "$tmp/rec.ini"
has "$tmp/out" "samples:    3" "INI table samples"

# bad data: exit 65, "torsolab: FILE:LINE: ..."
printf 'time_s,accel_g\n0,0\n0.01,1\n0.01,2\n' >"$tmp/mono.csv"
expect 65 "non-monotonic time" -- "$TORSOLAB" pulse -p "$tmp/mono.csv"
has "$tmp/err" "torsolab: $tmp/mono.csv:4: time 0.01 s does not increase" "non-monotonic message"
printf 'time_s,accel_g\n0,0\n0.01,nan\n' >"$tmp/nan.csv"
expect 65 "non-finite value" -- "$TORSOLAB" pulse -p "$tmp/nan.csv"
has "$tmp/err" "torsolab: $tmp/nan.csv:3: non-finite value" "non-finite message"
# values a pulse cannot have: named at their line, before anything is printed
printf 'time_s,accel_g\n0,0\n0.05,-1e308\n0.1,0\n' >"$tmp/huge.csv"
expect 65 "acceleration beyond 100 g" -- "$TORSOLAB" pulse -p "$tmp/huge.csv"
has "$tmp/err" "torsolab: $tmp/huge.csv:3: acceleration '-1e308'" "huge acceleration message"
checks=$((checks + 1))
[ -s "$tmp/out" ] && fail "huge acceleration: something was printed"
printf 'time_s,accel_m_s2\n0,0\n1e6,1\n' >"$tmp/long.csv"
expect 65 "a pulse lasting 1e6 s" -- "$TORSOLAB" pulse -p "$tmp/long.csv"
has "$tmp/err" "torsolab: $tmp/long.csv:3: time 1e+06 s is past the 10 s" "long CSV message"
printf '[pulse]\nname = slow\nshape = haversine\ndelta_v = 16\npeak = 1e-9\n' >"$tmp/slow.ini"
expect 65 "a parametric pulse lasting 9e8 s" -- "$TORSOLAB" pulse -p "$tmp/slow.ini"
has "$tmp/err" "torsolab: $tmp/slow.ini:1: pulse 'slow': lasts 9.064e+08 s" "long INI message"
printf 'time_s,accel_g\n0,0\n' >"$tmp/few.csv"
expect 65 "too few samples" -- "$TORSOLAB" pulse -p "$tmp/few.csv"
has "$tmp/err" "torsolab: $tmp/few.csv:2: too few samples" "too few message"
printf 'time,accel\n0,0\n1,1\n' >"$tmp/unit.csv"
expect 65 "header without units" -- "$TORSOLAB" pulse -p "$tmp/unit.csv"
has "$tmp/err" "torsolab: $tmp/unit.csv:1: " "header message"
printf 'time_s,accel_g\n0,0\n0.01,1\n0.005,0\n' >"$tmp/bad.csv"
printf '[pulse]\nname = b\nshape = table\nfile = bad.csv\n' >"$tmp/bad.ini"
expect 65 "bad CSV through an INI" -- "$TORSOLAB" pulse -p "$tmp/bad.ini"
has "$tmp/err" "torsolab: $tmp/bad.csv:4: " "CSV line through the INI"
printf '[pulse]\nname = x\nshape = haversine\ndelta_v = 16\npeak = 10\nrise = 5\n' >"$tmp/key.ini"
expect 65 "key the shape does not use" -- "$TORSOLAB" pulse -p "$tmp/key.ini"
has "$tmp/err" "torsolab: $tmp/key.ini:6: [pulse]: shape haversine does not use 'rise'" \
	"unused key message"
printf '[pulse]\nname = x\nshape = haversine\ndelta_v = 16\n' >"$tmp/miss.ini"
expect 65 "missing peak" -- "$TORSOLAB" pulse -p "$tmp/miss.ini"
has "$tmp/err" "torsolab: $tmp/miss.ini:1: [pulse]: missing key 'peak'" "missing key message"

# missing input: exit 66
expect 66 "missing file" -- "$TORSOLAB" pulse -p "$tmp/absent.ini"
expect 66 "unknown shipped name" -- "$TORSOLAB" pulse -p no-such-pulse
has "$tmp/err" "no-such-pulse" "unknown name message"
printf '[pulse]\nname = x\nfile = absent.csv\n' >"$tmp/nocsv.ini"
expect 66 "INI naming a missing CSV" -- "$TORSOLAB" pulse -p "$tmp/nocsv.ini"

# usage: exit 2
expect 2 "bad rate" -- "$TORSOLAB" pulse --rate 0
expect 2 "unknown option" -- "$TORSOLAB" pulse --frobnicate
expect 2 "extra argument" -- "$TORSOLAB" pulse extra
# quoted fields, as a spreadsheet exports them: the same pulse as unquoted
sed 's/^time_s,accel_g$/"time_s","accel_g"/; s/^\(0\.0[0-9]*\),\(.*\)$/"\1","\2"/' \
	"$top_srcdir/data/pulses/example-table.csv" >"$tmp/quoted.csv"
expect 0 "a pulse with quoted fields" -- "$TORSOLAB" pulse -p "$tmp/quoted.csv" --csv
cp "$tmp/out" "$tmp/quoted.out"
expect 0 "the same pulse unquoted" -- "$TORSOLAB" pulse -p "$top_srcdir/data/pulses/example-table.csv" --csv
checks=$((checks + 1))
cmp -s "$tmp/out" "$tmp/quoted.out" || fail "quoted fields give another pulse"
checks=$((checks + 1))
grep -q '^"0.010","1.154"$' "$tmp/quoted.csv" || fail "the quoted test file has no quoted sample"
# a table's duration is its record's; the report says where the pulse is
# (the medium haversine, 10 g over 90.64 ms: above 0.1 g from T asin(0.1)/pi
# = 2.89 ms to 87.75 ms, the 2 ms samples' linear interpolation a little wider)
expect 0 "a table pulse's report" -- "$TORSOLAB" pulse -p example-table
has "$tmp/out" "duration:   100.00 ms (the record's; the acceleration is above 1 % of its peak from 2.73 to 87.81 ms)" "the table's span"
has "$tmp/out" "(delta-V / the record's duration)" "the table's mean says over what"
printf 'time_s,accel_g\n"0,0\n' >"$tmp/openquote.csv"
expect 65 "an unclosed quote" -- "$TORSOLAB" pulse -p "$tmp/openquote.csv"
has "$tmp/err" "openquote.csv:2: a quoted field is not closed" "the unclosed quote's message"
expect 2 "missing value" -- "$TORSOLAB" pulse -p
expect 2 "list with other options" -- "$TORSOLAB" pulse --list --csv

echo "pulse.sh: $checks checks, $fails failed"
[ "$fails" -eq 0 ]
