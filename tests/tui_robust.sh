#!/bin/sh
# tui_robust.sh - the application against what the world does to a
# full-screen program: a terminal without cursor addressing, the signals a
# person or a script sends (Ctrl-\, SIGUSR1, SIGALRM, SIGPIPE), a FIFO where
# the recovery file should be, temporaries left by a killed save, and a
# burst of resizes.  Driven in tmux as tui.sh is; each exit is followed by a
# check that the shell is usable again.
. "${top_srcdir:-.}/tests/lib.sh"
. "${top_srcdir:-.}/tests/tmux.sh"

start_pane 100 30

# TERM=dumb: no cursor addressing; refused in one line with 69, as an
# unknown TERM is, and the terminal left as it was
for t in dumb nosuchterm; do
	keys "clear; TERM=$t '$TORSOLAB' 2>'$TMPD/$t.err'; echo rc=\$?" Enter
	expect_screen "rc=69" "TERM=$t: refused with status 69"
	checks=$((checks + 1))
	n=$(wc -l <"$TMPD/$t.err")
	[ "$n" -eq 1 ] && grep -q "cannot use the terminal (TERM=$t" "$TMPD/$t.err" ||
		fail "TERM=$t: not one line saying so: $(cat "$TMPD/$t.err")"
	expect_no_screen "hjkl move" "TERM=$t: no status line drawn"
	expect_usable_shell "after TERM=$t"
done
checks=$((checks + 1))
grep -q "no cursor addressing" "$TMPD/dumb.err" || fail "TERM=dumb: the reason is not given: $(cat "$TMPD/dumb.err")"

# Signals whose default action would end the program with the screen up
# and the edits lost: each is handled as SIGTERM is (tui.sh), the edits
# kept in the recovery file, the terminal restored, the status the signal's.
# sig_case NAME STATUS: an edit, the signal (Ctrl-\ typed for SIGQUIT, else
# kill), then what is left
keys "ulimit -c 0" Enter   # Ctrl-\'s default action dumps a core
sig_case() {
	rm -f "$RECOVERY"
	start_app
	expect_screen "jnt segment" "start before $1"
	keys +
	expect_screen "S2.stiffness 2000 -> 2020" "an edit before $1"
	if [ "$1" = SIGQUIT ]; then
		keys 'C-\'
	else
		pid=$(app_pid)
		checks=$((checks + 1))
		[ -n "$pid" ] && kill -s "${1#SIG}" "$pid" || fail "$1: no torsolab process to signal"
	fi
	expect_screen "rc=$2" "$1 ends it with the signal's status $2"
	expect_screen "$1: unsaved edits kept in $RECOVERY" "$1: it says where the edits are"
	checks=$((checks + 1))
	grep -q '^stiffness = 2020 ' "$RECOVERY" 2>/dev/null ||
		fail "$1: the recovery file lacks the edit k(S2) = 2020"
	expect_usable_shell "after $1"
	[ -n "$(app_pid)" ] && keys y q y   # not handled: leave the program
}
sig_case SIGQUIT 131
sig_case SIGUSR1 138
sig_case SIGALRM 142
rm -f "$RECOVERY"

# SIGPIPE is ignored: the program goes on, keys act, q quits normally
start_app
expect_screen "jnt segment" "start before SIGPIPE"
pid=$(app_pid)
checks=$((checks + 1))
[ -n "$pid" ] && kill -s PIPE "$pid" || fail "SIGPIPE: no torsolab process to signal"
keys +
expect_screen "S2.stiffness 2000 -> 2020" "after SIGPIPE the keys still act"
keys q
expect_screen "Quit and lose them?" "after SIGPIPE q still asks"
keys y
expect_screen "rc=0" "after SIGPIPE the program quits normally"
expect_usable_shell "after SIGPIPE"

# A FIFO where the recovery file should be: the start does not wait on it
# (no writer would ever come); it says so and goes on
mkdir -p "${RECOVERY%/*}"
rm -f "$RECOVERY"
mkfifo "$RECOVERY"
start_app
expect_screen "jnt segment" "a FIFO at the recovery path: the program starts"
# (the message is wider than the screen: it wraps, possibly inside "regular file")
expect_screen "not a regular" "a FIFO at the recovery path: it says why it is not offered"
keys q
expect_screen "rc=0" "a FIFO at the recovery path: q quits"
expect_usable_shell "after a FIFO at the recovery path"
rm -f "$RECOVERY"

# Temporaries a killed save left (tl_file_write_atomic's PATH.tmp.XXXXXX)
# beside the recovery file and the model: the stale ones of our naming go;
# a fresh one (a save in progress elsewhere) and other names stay
old="$RECOVERY.tmp.Ab12Cd $MODEL.tmp.xY34zW"
keep="$MODEL.tmp.fresh1 $MODEL.tmp.Ab12Cd7 $MODEL.tmp.ab12 $MODEL.bak"
for f in $old $keep; do echo "[model]" >"$f"; done
touch -d "2 hours ago" $old "$MODEL.tmp.Ab12Cd7" "$MODEL.tmp.ab12" "$MODEL.bak"
start_app
expect_screen "jnt segment" "stale temporaries: the program starts"
expect_screen "removed the temporary files a killed save left" "stale temporaries: it says it removed them"
keys q
expect_screen "rc=0" "stale temporaries: q quits"
for f in $old; do
	checks=$((checks + 1))
	[ ! -e "$f" ] || fail "stale temporary ${f##*/} not removed"
done
for f in $keep; do
	checks=$((checks + 1))
	[ -e "$f" ] || fail "${f##*/} removed: it is not a stale temporary of ours"
done
rm -f $keep

# A burst of resizes (the sizes of issue 14): after each the FRF panel is
# drawn at the new size, never left blank (a new canvas was once told from
# the old one by its address, which malloc may hand back).
# frf_drawn W: the FRF panel's x axis (the line with its corner '└') is
# drawn across a pane W wide (W-1 characters, as the canvas), not what the
# pane showed before the program redrew it
frf_drawn() {
	n=100
	while [ "$n" -gt 0 ]; do
		screen >"$TMPD/screen" 2>/dev/null
		# characters: the bytes less UTF-8's continuation bytes
		got=$(sed -n '/FRF:/,$p' "$TMPD/screen" | grep '└' |
			LC_ALL=C awk '{ sub(/ +$/, ""); gsub(/[\200-\277]/, ""); print length($0) }')
		[ "$got" = $(($1 - 1)) ] && return 0
		sleep 0.05
		n=$((n - 1))
	done
	return 1
}
start_app
expect_screen "jnt segment" "start before the resizes"
for round in 1 2 3; do
	for size in 200x60 150x45 100x32 120x40; do
		tm resize-window -x "${size%x*}" -y "${size#*x}"
		checks=$((checks + 1))
		frf_drawn "${size%x*}" || {
			fail "resize to $size (round $round): the FRF panel is blank:"
			sed 's/^/    | /' "$TMPD/screen"
			break 2
		}
	done
done
keys C-l
checks=$((checks + 1))
frf_drawn 120 || fail "Ctrl-L after the resizes: the FRF panel is blank"
keys q
expect_screen "rc=0" "after the resizes q quits"
tm resize-window -x 100 -y 30

finish
