#!/bin/sh
# tui_tasks.sh - each task of a lesson starts from its own state: going back
# a task ([) puts back the values that task began with, not a later task's
# answer (lesson 8: after task 2 locks every joint below T1, task 1 asked to
# lock one more joint, "ndof 0" wanted, and its reference solution left it
# open).  Gravity's value typed with E in lesson 1 (undo, save, recovery).
# A preformatted line too wide for the text panel is cut with the ellipsis.
# And the title bar shows the gravity-stiffness switch inside a
# lesson, at 80, 100 and 160 columns.  Driven in tmux as tui.sh is.
. "${top_srcdir:-.}/tests/lib.sh"
. "${top_srcdir:-.}/tests/tmux.sh"

start_pane 100 32

start_app lesson 8
expect_screen "Task 1 of 2" "lesson 8 opens in task 1"
# the goal's wanted value waits for the task's prediction (it would answer it)
expect_screen "no: ndof is 5, wanted: hidden" "task 1's goal held back before the prediction"
expect_no_screen "wanted 4" "no wanted value before the prediction"
keys p
type_text "lowest"
keys Enter
expect_screen "prediction recorded" "the prediction is recorded"
expect_screen "wanted 4" "task 1 wants one joint locked (ndof 5 -> 4)"
keys A
expect_screen "task 1 met" "A solves task 1"
keys ]
expect_screen "Task 2 of 2" "] goes on to task 2"
keys A
expect_screen "task 2 met" "A solves task 2 (every joint below T1 locked)"
keys [
expect_screen "Task 1 of 2" "[ goes back to task 1"
expect_screen "from the values it began with" "going back says the task's own values are back"
keys p
type_text "lowest"
keys Enter
expect_screen "wanted 4" "task 1 again wants ndof 4, as when it began"
expect_no_screen "wanted 0" "task 1 is not begun from task 2's answer (ndof 0)"
keys A
expect_screen "task 1 met" "A solves task 1 again"
keys u
expect_screen "task 1: the reference solution" "u undoes the solution"
keys u
expect_screen "task 1: its starting values" "u undoes going back to the task's values"
keys X
expect_screen "Leave the lesson and lose the edits" "leaving asks"
keys y q
expect_screen "rc=0" "quit"

# gravity's value typed (E): lesson 1's task 3 ("change only gravity") met
# by typing 0; the edit undone and redone, saved with the model, kept in the
# recovery file on SIGTERM; a value out of the key's bounds refused
start_app lesson 1
expect_screen "Task 1 of 3" "lesson 1 opens"
keys ']' ']'
expect_screen "task 3/3: open" "task 3: switch gravity off"
keys p
type_text "faster"
keys Enter
expect_screen "prediction recorded" "task 3's prediction"
keys E
expect_screen "gravity [m/s^2]: 9.80665" "E asks for gravity, showing its value"
keys C-u
type_text "200"
keys Enter
expect_screen "gravity must be" "a gravity out of its bounds is refused"
keys C-u
type_text "0"
keys Enter
expect_screen "gravity 9.807 -> 0 m/s^2 (off)" "E 0 switches gravity off"
expect_screen "task 3/3: met" "typing gravity 0 meets task 3"
keys u
expect_screen "undone: gravity 9.807 -> 0 m/s^2" "u undoes it"
expect_screen "task 3/3: open" "task 3 open again"
keys U
expect_screen "task 3/3: met" "redo: met again"
keys s
expect_screen "Save to:" "saving asks for a path"
keys C-u
type_text "$TMPD/gravity0.ini"
keys Enter
expect_screen "saved $TMPD/gravity0.ini" "saved"
checks=$((checks + 1))
grep -Eq '^gravity = 0([[:space:]]|$)' "$TMPD/gravity0.ini" || fail "the saved model lacks gravity = 0: $(grep gravity "$TMPD/gravity0.ini")"
keys E C-u
type_text "0.5"
keys Enter
expect_screen "gravity 0 -> 0.5 m/s^2" "E 0.5"
kill -TERM "$(app_pid)"
expect_screen "rc=143" "SIGTERM ends it"
checks=$((checks + 1))
grep -Eq '^gravity = 0.5([[:space:]]|$)' "$RECOVERY" || fail "the recovery file lacks gravity = 0.5: $(grep gravity "$RECOVERY")"
rm -f "$RECOVERY"

# a preformatted line wider than the text panel is cut with the ellipsis,
# not silently (a formula cut short reads as a wrong one); a paragraph wraps
cat >"$TMPD/cut.txt" <<'EOT'
@lesson Cut lines
@model seated-torso

    zeta = -Re(lambda) / |lambda|   and a long tail that cannot fit in the panel of this lesson at all TAILEND

A paragraph line that is much longer than the panel is wide, so that it must be wrapped at a blank and shown whole WRAPEND.

@task T
Lock T6.
@goal ndof < start(ndof)
@solution
@lock T6
EOT
start_app lesson "$TMPD/cut.txt"
expect_screen "Task 1 of 1" "the test lesson opens"
expect_screen "zeta = -Re(lambda) / |lambda|" "the formula line's start"
checks=$((checks + 1))
screen | grep -F "zeta = -Re(lambda)" | grep -q "…" ||
	fail "the cut formula line has no ellipsis: $(screen | grep -F 'zeta = -Re(lambda)')"
expect_no_screen "TAILEND" "the cut part is not shown"
expect_screen "WRAPEND." "a long paragraph is wrapped and shown whole"
keys q
expect_screen "rc=0" "quit the test lesson"

# the title bar shows the gravity-stiffness switch inside a lesson as it
# does outside (lesson 10's texts send the student there to read it)
title_shows() {
	checks=$((checks + 1))
	n=0
	until screen | head -n 1 | grep -qF -- "$1" || [ $n -ge 100 ]; do
		sleep 0.05
		n=$((n + 1))
	done
	screen | head -n 1 | grep -qF -- "$1" ||
		fail "$2: the title bar is not showing '$1': $(screen | head -n 1)"
}
# (lesson 10 on the shipped model, which takes the paper's linearisation)
cp "$top_srcdir/data/models/seated-torso.ini" "$DATA/models/seated-torso.ini"
for size in "80 24" "100 32" "160 50"; do
	start_pane $size
	start_app lesson 10
	title_shows "Kg off │ task 1/3: open" "lesson 10 at $size: the paper's linearisation"
	keys g
	title_shows "Kg on │ task 1/3: met" "lesson 10 at $size: g puts Kg in, the task is met"
	keys u
	title_shows "Kg off │ task 1/3: open" "lesson 10 at $size: undone"
	keys q
	expect_screen "rc=0" "quit lesson 10 at $size"
done

finish
