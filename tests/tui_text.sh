#!/bin/sh
# tui_text.sh - text the application shows whole: a question's text wraps
# inside its box and its answers ("y: quit  n: stay  s: save first") sit on
# a line of their own, none split; the status line lists what this question
# offers (s save first only where it applies, Esc for the recovery
# question), and s where it is not offered answers nothing; a status message
# wider than the screen is wrapped over the rows above it; the lessons
# menu's footer and a lesson's hint are not cut.  At 80x24 and 100x32.
. "${top_srcdir:-.}/tests/lib.sh"
. "${top_srcdir:-.}/tests/tmux.sh"

# the answers of a question: one line of the box holds them all
answers_line() {
	screen >"$TMPD/screen"
	grep -qE "$1" "$TMPD/screen"
}

for size in "80 24" "100 32"; do
	set -- $size
	start_pane "$1" "$2"
	start_app
	expect_screen "jnt segment" "$1x$2: start"
	keys +
	expect_screen "S2.stiffness 2000 -> 2020" "$1x$2: an edit"
	keys q
	expect_screen "Quit and lose them?" "$1x$2: q asks"
	checks=$((checks + 1))
	answers_line "y: quit   n: stay   s: save first" ||
		fail "$1x$2: the quit question's answers are not on one line: $(grep -n 'y: \|save first' "$TMPD/screen")"
	checks=$((checks + 1))
	grep -q "Quit and lose them?  *y:" "$TMPD/screen" &&
		fail "$1x$2: the answers run on after the question's text"
	expect_screen "n/Esc no  s save first" "$1x$2: the status line lists s and Esc for the quit question"
	keys n
	expect_no_screen "Quit and lose them?" "$1x$2: n answers"

	# "Replace it?" offers no save first: s there is not an answer
	: >"$TMPD/exists.ini"
	keys s C-u
	type_text "$TMPD/exists.ini"
	keys Enter
	expect_screen "exists.  Replace it?" "$1x$2: an existing file asks"
	expect_screen "y yes  n/Esc no" "$1x$2: the status line of 'Replace it?'"
	expect_no_screen "save first" "$1x$2: 'Replace it?' does not list s"
	keys s
	expect_screen "no such key here" "$1x$2: s to 'Replace it?' is not taken as an answer"
	expect_screen "Replace it?" "$1x$2: the question is still asked after s"
	checks=$((checks + 1))
	[ -s "$TMPD/exists.ini" ] && fail "$1x$2: s to 'Replace it?' wrote the file"
	keys n

	# the lessons menu's footer, whole
	keys L
	expect_screen "Lessons in" "$1x$2: the lessons menu"
	expect_screen "solution." "$1x$2: the menu's footer is not cut (its last word is there)"
	keys Escape q y
	expect_screen "rc=0" "$1x$2: quit"

	# a status message wider than the screen: wrapped over the rows above, whole
	start_app
	expect_screen "jnt segment" "$1x$2: start for a long message"
	keys o
	expect_screen "Open model:" "$1x$2: o asks for a model"
	type_text "$TMPD/a-directory-name-long-enough-to-make-the-message-wider-than-the-screen/model-file-named-at-length.ini"
	keys Enter
	expect_screen "not opened:" "$1x$2: the model is not found"
	expect_screen "named-at-length.ini" "$1x$2: the long message is shown to its end"
	keys q
	expect_screen "rc=0" "$1x$2: quit after the long message"

	# a lesson's hint, whole (its last words on screen)
	start_app lesson 1
	expect_screen "Task 1 of 3" "$1x$2: lesson 1"
	keys c
	expect_screen "Hint 1:" "$1x$2: c shows the first hint"
	expect_screen "enough." "$1x$2: the first hint is shown to its end"
	keys c
	expect_screen "Hint 2:" "$1x$2: c again shows the second hint"
	expect_screen "N m/rad." "$1x$2: the second hint is shown to its end"
	keys X y q
	expect_screen "rc=0" "$1x$2: quit after lesson 1"
done

# the recovery question lists n delete and Esc later (not save first)
start_pane 100 32
start_app
expect_screen "jnt segment" "start for the recovery question"
keys +
expect_screen "S2.stiffness 2000 -> 2020" "an edit to keep"
kill -TERM "$(app_pid)"
expect_screen "rc=143" "SIGTERM"
start_app
expect_screen "Load them?" "the recovery question"
expect_screen "y yes  n delete  Esc later" "the recovery question's status line"
expect_no_screen "save first" "the recovery question does not offer save first"
keys s
expect_screen "no such key here" "s to the recovery question is not taken as an answer"
checks=$((checks + 1))
[ -f "$RECOVERY" ] || fail "s to the recovery question deleted the recovery file"
keys Escape
expect_screen "recovery file kept" "Esc keeps the recovery file"
keys q
expect_screen "rc=0" "quit"

finish
