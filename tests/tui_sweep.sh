#!/bin/sh
# tui_sweep.sh - the sweep of the application (w) in a real terminal
# (tmux): the plot appears (its panels' titles on the screen); the points
# written with E are the rows of `torsolab sweep --torso both --vary
# NAME=LOW:HIGH:N` for the same values, byte for byte (the values and the
# command from the file's own header, the numbers from the command, never
# from this file); while a sweep runs the keys act (a page turns, the
# progress line still there) and c stops it before its end; leaving the
# screen stops it too (the program then uses no processor time); the
# modes page; a seat value; SIGTERM during a sweep gives the terminal back;
# 80 x 24; a model whose runs all fail shows why.
. "${top_srcdir:-.}/tests/lib.sh"
. "${top_srcdir:-.}/tests/tmux.sh"

# the shipped model (the frozen test model has no occupant data for the
# impact) and the shipped ranges, so that k(T1) sweeps the documented k_T1
cp "$top_srcdir/data/models/seated-torso.ini" "$MODEL"
mkdir -p "$DATA/ranges"
cp "$top_srcdir/data/ranges/paper-seat.ini" "$DATA/ranges/"

# processor time of the program so far, clock ticks (utime + stime of /proc/PID/stat)
cpu_ticks() {
	sed 's/^.*) //' "/proc/$1/stat" | awk '{ print $12 + $13 }'
}

start_pane 100 32
start_app
expect_screen "jnt segment" "start: the parameter table"

# k of the T1 joint (the fifth row): w sweeps it over the ranges file's k_T1
keys Down Down Down Down
keys w
expect_screen "Sweep of k(T1) [N m/rad]: 9.11 to 16.85" "w sweeps k(T1) over its documented range"
expect_screen "k_T1 of paper-seat.ini" "the range's origin is named"
expect_screen "11 points (flexible, rigid) in" "the sweep of 11 points ends" 60
expect_screen "T1 peak, sled x" "the plot: the T1 peak panel"
expect_screen "rigid vs flexible: T1 peak, slope" "the plot: the paper's per cents"
expect_screen "C1-T1 displacement max, sled x" "the plot: the C1-T1 panel"
expect_screen "NIC max" "the plot: the NIC panel"
expect_screen "flexible" "the plot's legend"

# E writes the points; the command's rows for the same values are the same
keys E
expect_screen "Write the points to:" "E asks where"
keys C-u
type_text "$TMPD/app.csv"
keys Enter
expect_screen "wrote 11 points to" "E wrote the points"
checks=$((checks + 1))
vary=$(sed -n "s/^# command: torsolab sweep --design grid --torso both --vary '\(.*\)'$/\1/p" \
	"$TMPD/app.csv")
if [ -z "$vary" ]; then
	fail "the CSV's header names no command:"
	head -5 "$TMPD/app.csv"
else
	TORSOLAB_DATADIR="$DATA" "$TORSOLAB" sweep --design grid --torso both --vary "$vary" \
		-m "$MODEL" -j 1 -o "$TMPD/cli.csv" 2>"$TMPD/cli.err" ||
		fail "torsolab sweep --vary '$vary' failed: $(cat "$TMPD/cli.err")"
	grep -v '^#' "$TMPD/app.csv" >"$TMPD/app.rows"
	grep -v '^#' "$TMPD/cli.csv" >"$TMPD/cli.rows"
	checks=$((checks + 1))
	if ! cmp -s "$TMPD/app.rows" "$TMPD/cli.rows"; then
		fail "the application's points differ from torsolab sweep --vary '$vary':"
		diff "$TMPD/cli.rows" "$TMPD/app.rows" | cut -c1-200 | head -10
	fi
	checks=$((checks + 1))
	[ "$(wc -l <"$TMPD/app.rows")" -eq 12 ] || fail "the CSV has not 11 rows and a header"
	checks=$((checks + 1))
	[ "$(grep -c ',ok$' "$TMPD/app.rows")" -ge 5 ] ||
		fail "fewer than 5 of the 11 points ran (status column):" \
			"$(cut -d, -f1,2 "$TMPD/app.rows" | head -3)"
fi

# the modes over the same range
keys m
expect_screen "modes, exact at 101 values" "m: the modal sweep"
expect_screen "natural frequency f_n" "the modal sweep's frequency panel"
expect_screen "damping ratio" "the modal sweep's damping panel"
# every mode's legend sample differs from the others' and from the targets' line
# (NO_COLOR or not, the curves must tell apart by their style alone)
expect_screen " mode 1 " "the modal sweep's legend"
checks=$((checks + 1))
legend=$(grep " mode 1 " "$TMPD/screen" | tail -n 1)
samples=$(printf '%s\n' "$legend" | sed 's/  */ /g' | tr ' ' '\n' |
	awk '/^mode$/ { getline n; print prev } { prev = $0 }')
n_all=$(printf '%s\n' "$samples" | grep -c .)
n_distinct=$(printf '%s\n' "$samples" | sort -u | grep -c .)
[ "$n_all" -ge 2 ] && [ "$n_all" -eq "$n_distinct" ] ||
	fail "the modal sweep's legend repeats a sample: $legend"
checks=$((checks + 1))
# the light triple and quadruple dashes (U+2504-U+250B) all read as the targets' line
printf '%s\n' "$samples" | LC_ALL=C grep -q "$(printf '\342\224')[$(printf '\204-\213')]" &&
	fail "a mode's legend sample looks like the targets' line: $legend"
keys m
expect_screen "page 1/10" "m again: the impact"

# a long sweep (+ doubles the intervals: 11 21 41 81 161 321 points); the keys act while it runs
keys + + + + +
expect_screen "of 321, " "five + make 321 points" 10
expect_screen "running point" "the long sweep runs"
keys Tab
expect_screen "page 2/10: metrics 1-4 of " "Tab turns the page while the sweep runs"
expect_screen "running point" "the sweep still runs after the key"
keys Tab
expect_screen "page 3/10" "a second page turn while it runs"
keys c
expect_screen "stopped at" "c stops the sweep"
expect_screen "of 321 points (w: again)" "c stops it before its end"
expect_no_screen "running point" "nothing runs after c"

# leaving the screen stops it: the program then uses (almost) no processor time
keys w
expect_screen "running point" "w sweeps again"
keys Escape
expect_screen "jnt segment" "Esc: back to the main screen"
expect_screen "sweep stopped at" "leaving the screen stops the sweep"
pid=$(app_pid)
checks=$((checks + 1))
if [ -n "$pid" ] && [ -r "/proc/$pid/stat" ]; then
	t0=$(cpu_ticks "$pid")
	sleep 1
	t1=$(cpu_ticks "$pid")
	[ $((t1 - t0)) -le 20 ] ||
		fail "after leaving the sweep the program used $((t1 - t0)) ticks in 1 s (still computing?)"
fi

# a seat value: no modes; the sweep runs in the seat
keys S
expect_screen "Seat" "S: the seat screen"
keys w
expect_screen "Sweep of seat." "w on the seat screen sweeps a seat value"
keys m
expect_screen "no modes: a seat value does not change the linear model" "no modal sweep of a seat value"
keys Escape
expect_screen "Seat" "Esc goes back to the seat screen"
keys Escape
expect_screen "jnt segment" "and Esc to the main screen"

# SIGTERM in the middle of a sweep: the terminal comes back
keys w
expect_screen "running point" "a sweep runs"
pid=$(app_pid)
kill -TERM "$pid"
expect_screen "rc=" "SIGTERM ends the program"
expect_usable_shell "after SIGTERM during a sweep"

# 80 x 24: the four panels and the header
start_pane 80 24
start_app
expect_screen "jnt segment" "80x24: start"
keys Down Down Down Down w
expect_screen "11 points (flexible, rigid) in" "80x24: the sweep ends" 60
expect_screen "T1 peak, sled x" "80x24: the T1 peak panel"
expect_screen "NIC max" "80x24: the NIC panel"
expect_screen "Tab page" "80x24: the status line"
keys Escape q
expect_screen "rc=0" "q quits"
expect_usable_shell "after quitting"

# a model without occupant data: every run fails, and the screen says why
start_app -m "'$top_srcdir/tests/data/tui-model.ini'"
expect_screen "jnt segment" "the frozen test model"
keys w
expect_screen "11 failed" "every point of a model without a pelvis fails"
expect_screen "every run so far failed; the first: flexible:" "the reason in place of the plot"
expect_screen "no [pelvis] section" "the reason is the run's own"
keys Escape q
expect_screen "rc=0" "q quits"
finish
