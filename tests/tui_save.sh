#!/bin/sh
# tui_save.sh - "s: save first" in the questions saves and then does what
# was asked (quit, leave a lesson); Esc at the file name gives it up; the
# seat's edits count as unsaved edits (the title says [modified], quitting
# asks) and the seat is saved to a seat file of its own, over the seat's
# file, the edited value's source marked.  Driven in tmux as tui.sh is.
. "${top_srcdir:-.}/tests/lib.sh"
. "${top_srcdir:-.}/tests/tmux.sh"

start_pane 100 32

# quit with an edit, s: the model is saved, then the program quits
start_app
expect_screen "jnt segment" "start"
keys +
expect_screen "S2.stiffness 2000 -> 2020" "an edit"
keys q
expect_screen "Quit and lose them?" "q with an edit asks"
keys s
expect_screen "Save to:" "s: where to save"
keys C-u
type_text "$TMPD/quit-saved.ini"
keys Enter
expect_screen "rc=0" "saved, then it quits (not stays)"
checks=$((checks + 1))
grep -q '^stiffness = 2020 ' "$TMPD/quit-saved.ini" 2>/dev/null ||
	fail "the model saved before quitting lacks k(S2) = 2020"
expect_usable_shell "after save-then-quit"

# the same, Esc at the file name: nothing saved, nothing else done
start_app
expect_screen "jnt segment" "start again"
keys +
expect_screen "S2.stiffness 2000 -> 2020" "an edit again"
keys q s
expect_screen "Save to:" "s: where to save, again"
keys Escape
expect_screen "not saved: nothing else done" "Esc at the name: it says nothing was done"
expect_screen "[modified]" "Esc at the name: the edits are still there"
keys q
expect_screen "Quit and lose them?" "q asks again"
keys y
expect_screen "rc=0" "y quits"

# a seat edit: [modified]; quitting asks; s saves the seat, then quits
start_app
expect_screen "jnt segment" "start for the seat"
keys S
expect_screen "Seat paper-seat.ini: " "S opens the seat screen"
keys Down PPage
expect_screen "pivot_z -0.03 -> -0.033 m" "a seat edit"
expect_screen "[modified]" "a seat edit: the title says modified"
keys Escape q
expect_screen "Quit and lose them?" "q with a seat edit asks"
keys s
expect_screen "Save the seat to:" "s: where to save the seat"
keys C-u
type_text "$TMPD/seat-saved.ini"
keys Enter
expect_screen "rc=0" "the seat saved, then it quits"
checks=$((checks + 1))
grep -q '^pivot_z = -0.033 .*edited (the file had -0.03)' "$TMPD/seat-saved.ini" 2>/dev/null ||
	fail "the saved seat lacks 'pivot_z = -0.033 ... edited (the file had -0.03)'"
checks=$((checks + 1))
diff "$DATA/seats/paper-seat.ini" "$TMPD/seat-saved.ini" | grep -c '^>' | grep -qx 1 ||
	fail "the saved seat differs from its file elsewhere than the edited line"

# s on the seat screen saves it; then nothing is unsaved: q quits at once
start_app
expect_screen "jnt segment" "start for the seat screen's s"
keys S
expect_screen "Seat paper-seat.ini: " "S again"
keys PPage
expect_screen "pivot_x -0.1 -> -0.11 m" "a seat edit again"
keys s
expect_screen "Save the seat to:" "the seat screen's s asks where"
keys C-u
type_text "$TMPD/seat-saved2.ini"
keys Enter
expect_screen "saved the seat to $TMPD/seat-saved2.ini" "the seat saved"
expect_no_screen "[modified]" "after the seat's save nothing is unsaved"
keys Escape q
expect_screen "rc=0" "q quits without a question"
checks=$((checks + 1))
grep -q '^pivot_x = -0.11 ' "$TMPD/seat-saved2.ini" 2>/dev/null ||
	fail "the seat screen's save lacks pivot_x = -0.11"

# in a lesson: leave with an edit, s: saved, then the lesson is left
start_app lesson 1
expect_screen "Task 1 of 3" "lesson 1"
keys +
expect_screen "[modified]" "an edit in the lesson"
keys X
expect_screen "Leave the lesson and lose the edits" "leaving asks"
keys s
expect_screen "Save to:" "s: where to save the lesson's model"
keys C-u
type_text "$TMPD/lesson-saved.ini"
keys Enter
expect_screen "left lesson 01-pendulum" "saved, then the lesson is left"
keys q
expect_screen "rc=0" "quit after leaving"
checks=$((checks + 1))
[ -s "$TMPD/lesson-saved.ini" ] || fail "the lesson's model was not saved"

# saving over the file the model was opened from: no "Replace it?" (it came
# from there), the edited value's old source comment replaced by a mark; a
# different existing file still asks
cp "$MODEL" "$TMPD/own.ini"
start_app -m "$TMPD/own.ini"
expect_screen "own.ini" "the model opened from own.ini"
keys +
expect_screen "S2.stiffness 2000 -> 2020" "an edit of own.ini"
keys s
expect_screen "Save to: $TMPD/own.ini" "s offers the open file"
keys Enter
expect_screen "saved $TMPD/own.ini" "saved over the open file without a question"
expect_no_screen "Replace it?" "no 'Replace it?' for the file the model came from"
checks=$((checks + 1))
grep -q '^stiffness = 2020 *; N m/rad  edited (the file had 2000)$' "$TMPD/own.ini" ||
	fail "the saved k(S2) line does not say it was edited: $(grep -m1 '^stiffness' "$TMPD/own.ini")"
checks=$((checks + 1))
grep -q '^stiffness = 2020.*initial guess' "$TMPD/own.ini" &&
	fail "the edited k(S2) still says it is the initial guess"
cp "$MODEL" "$TMPD/other.ini"
keys +
expect_screen "S2.stiffness 2020 -> 2040" "another edit"
keys s C-u
type_text "$TMPD/other.ini"
keys Enter
expect_screen "other.ini exists.  Replace it?" "a different existing file still asks"
keys n
expect_no_screen "Replace it?" "n answers"
checks=$((checks + 1))
cmp -s "$MODEL" "$TMPD/other.ini" || fail "n to 'Replace it?' changed the other file"
keys q y
expect_screen "rc=0" "quit"

# the shipped model (in the data directory, every user's default) is not
# saved over by s and Enter: s offers its name in the current directory, and
# typing the shipped file's own path asks first; ~/ is the home directory
mkdir -p "$TMPD/work"
keys "cd '$TMPD/work'" Enter
cp "$MODEL" "$TMPD/shipped-before.ini"
start_app
expect_screen "jnt segment" "start on the shipped model"
keys +
expect_screen "S2.stiffness 2000 -> 2020" "an edit of the shipped model"
keys s
expect_screen "Save to: seated-torso.ini" "s offers the shipped model's name here, not its path"
keys Enter
expect_screen "saved seated-torso.ini" "saved in the current directory"
checks=$((checks + 1))
grep -q '^stiffness = 2020 ' "$TMPD/work/seated-torso.ini" 2>/dev/null ||
	fail "the copy in the current directory lacks k(S2) = 2020"
checks=$((checks + 1))
cmp -s "$MODEL" "$TMPD/shipped-before.ini" || fail "s and Enter changed the shipped model"
keys +
expect_screen "S2.stiffness 2020 -> 2040" "a second edit"
keys s C-u
type_text "$MODEL"
keys Enter
expect_screen "every user's default.  Replace it?" "the shipped file's own path asks first"
keys n
checks=$((checks + 1))
cmp -s "$MODEL" "$TMPD/shipped-before.ini" || fail "n kept the shipped model, yet it changed"
keys s C-u
type_text "~/home-copy.ini"
keys Enter
expect_screen "saved $TMPD/home/home-copy.ini" "~/ is the home directory"
checks=$((checks + 1))
grep -q '^stiffness = 2040.2 ' "$TMPD/home/home-copy.ini" 2>/dev/null ||
	fail "~/home-copy.ini lacks k(S2) = 2040.2"
keys q
expect_screen "rc=0" "quit after saving"

# SIGTERM with only a seat edit: the recovery file keeps the seat's edits
# too (its file and the values changed); the next start puts them back
rm -f "$RECOVERY"
start_app
expect_screen "jnt segment" "start for the seat's recovery"
keys S
expect_screen "Seat paper-seat.ini: " "S for the seat's recovery"
keys Down PPage
expect_screen "pivot_z -0.03 -> -0.033 m" "a seat edit before the signal"
kill -TERM "$(app_pid)"
expect_screen "rc=143" "SIGTERM ends it"
expect_screen "unsaved edits kept in $RECOVERY" "the seat's edits are kept"
expect_no_screen "the seat's unsaved edits are lost" "nothing is said to be lost"
checks=$((checks + 1))
grep -q '^; working_seat = seat.*pivot_z -0.033' "$RECOVERY" 2>/dev/null ||
	fail "the recovery file lacks the seat's pivot_z = -0.033"
start_app
expect_screen "Load them?" "the recovery question"
keys y
expect_screen "recovered the unsaved edits of the seat and of" "y: the seat's edits are recovered too"
expect_screen "[modified]" "the recovered seat edit is an unsaved edit"
keys S
expect_screen "Seat paper-seat.ini: " "S after the recovery"
checks=$((checks + 1))
wait_for "pivot_z" 5
grep -q 'pivot_z *-0.033' "$TMPD/screen" ||
	fail "the seat screen does not show the recovered pivot_z -0.033: $(grep pivot_z "$TMPD/screen")"
keys R
expect_screen "the seat reset to its file" "R on the seat screen goes back to the seat's file"
expect_no_screen "[modified]" "after the reset nothing is unsaved"
keys Escape q
expect_screen "rc=0" "nothing unsaved after the reset: q quits"

finish
