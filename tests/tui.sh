#!/bin/sh
# tui.sh - the interactive application in a real terminal (tmux): start,
# read the screen, edit a stiffness and see the frequency change, a refused
# value, nudge and undo, resize and the too-small message, the help screen,
# save (and the question before replacing a file), quit with and without
# unsaved edits, SIGTERM and the recovery file, loading it at the next
# start; after each exit the shell is usable.  Expected numbers come from
# `torsolab modes --csv` on the same model, never from this file.
. "${top_srcdir:-.}/tests/lib.sh"

# not a terminal: the modes and a hint, no curses (before the tmux skip)
"$TORSOLAB" </dev/null >"$TMPD/out" 2>"$TMPD/err"
status=$?
expect_status 0 "torsolab with stdin redirected"
expect_stdout "not a terminal" "the hint when not on a terminal"
expect_stdout "Damped modes" "the modes when not on a terminal"
checks=$((checks + 1))
grep -q "$(printf '\033')" "$TMPD/out" && fail "escape sequences written when not on a terminal"

. "${top_srcdir:-.}/tests/tmux.sh"

# f_n of oscillatory mode N in `modes --csv` of model FILE, as the table prints it
freq() {
	"$TORSOLAB" modes --csv -m "$1" | awk -F, -v n="$2" 'NR > 1 && $1 == n { printf "%.3f", $2 }'
}

F2=$(freq "$MODEL" 2)
sed 's/^stiffness = 700 /stiffness = 1400 /' "$MODEL" >"$TMPD/k1400.ini"
F2_EDITED=$(freq "$TMPD/k1400.ini" 2)
checks=$((checks + 1))
[ -n "$F2" ] && [ -n "$F2_EDITED" ] && [ "$F2" != "$F2_EDITED" ] ||
	fail "setup: mode 2 at '$F2' Hz and, with k(T11) = 1400, '$F2_EDITED' Hz"

start_pane 100 30
start_app
expect_screen "jnt segment" "start: the parameter table"
expect_screen "f_n Hz" "start: the mode table"
expect_screen " $F2 " "start: mode 2 at $F2 Hz (modes --csv)"
expect_screen "FRF: apparent mass" "start: the FRF"
expect_screen "? help" "start: the status line"

# edit the stiffness of T11 (third row): type it
keys Down Down Enter
expect_screen "T11.stiffness [N m/rad] =" "Enter opens the value"
type_text "1400"
keys Enter
expect_screen "T11.stiffness 700 -> 1400 N m/rad" "the edit is reported"
expect_screen " $F2_EDITED " "T11.stiffness = 1400 moves mode 2 to $F2_EDITED Hz"
expect_screen "[modified]" "the title says modified"

# a value the parameter table refuses, shown in place, nothing changed
keys Enter
type_text "-5"
keys Enter
expect_screen "stiffness must be >= 0" "a negative stiffness is refused with the reason"
keys Escape
expect_no_screen "stiffness must be" "Esc cancels the typing"
expect_screen " $F2_EDITED " "the refused value changed nothing"

# +1 % and undo
keys +
expect_screen "T11.stiffness 1400 -> 1414 N m/rad" "+ nudges by 1 %"
keys u
expect_screen "undone: T11.stiffness 1400 -> 1414" "u undoes"
expect_screen " $F2_EDITED " "undo brings mode 2 back"

# the steps are inverse: PgUp then PgDn, + then -, come back to 1400
keys PPage
expect_screen "T11.stiffness 1400 -> 1540 N m/rad" "PgUp nudges by 10 %"
keys NPage
expect_screen "T11.stiffness 1540 -> 1400 N m/rad" "PgDn after PgUp comes back (x 1.1 / 1.1)"
keys +
expect_screen "T11.stiffness 1400 -> 1414 N m/rad" "+ again"
keys -
expect_screen "T11.stiffness 1414 -> 1400 N m/rad" "- after + comes back (x 1.01 / 1.01)"
expect_screen " $F2_EDITED " "back at 1400: mode 2 as before"
keys u u u u
expect_screen "undone: T11.stiffness 1400 -> 1540" "the four steps undone"

# gravity off, a lock, reset to the file: each against `torsolab modes`
F2_NOGRAV=$("$TORSOLAB" modes --csv --gravity off -m "$TMPD/k1400.ini" |
	awk -F, 'NR == 3 { printf "%.3f", $2 }')
F2_LOCKED=$("$TORSOLAB" modes --csv --lock T11 -m "$TMPD/k1400.ini" |
	awk -F, 'NR == 3 { printf "%.3f", $2 }')
keys g
expect_screen "gravity stiffness off" "g switches gravity stiffness off"
expect_screen " $F2_NOGRAV " "without gravity mode 2 is at $F2_NOGRAV Hz (modes --gravity off)"
keys g
expect_screen "gravity stiffness on" "g switches it on again"
expect_screen " $F2_EDITED " "with gravity mode 2 is back"
keys Space
expect_screen "T11.locked = yes" "Space locks T11"
expect_screen " $F2_LOCKED " "T11 locked: mode 2 at $F2_LOCKED Hz (modes --lock T11)"
keys Space
expect_screen "T11.locked = no" "Space unlocks it"
keys R
expect_screen "reset to the file" "R resets"
expect_screen " $F2 " "after the reset mode 2 is at the file's $F2 Hz"
expect_no_screen "[modified]" "after the reset nothing is modified"
keys u
expect_screen "undone: reset to the file" "the reset is undone"
expect_screen " $F2_EDITED " "undoing the reset brings T11.stiffness = 1400 back"

# resize: a wider layout shows more columns; too small; back
tm resize-window -x 120 -y 40
expect_screen "$(printf '\342\210\202\316\266/\342\210\202k')" "a wider terminal adds the dzeta/dk column"
checks=$((checks + 1))
n=$(tm capture-pane -p | wc -l)
[ "$n" -eq 40 ] || fail "after resizing to 120x40 the pane has $n lines"
tm resize-window -x 70 -y 20
expect_screen "terminal too small: 70x20" "a small terminal says so"
expect_no_screen "jnt segment" "nothing else is drawn when too small"
tm resize-window -x 100 -y 30
expect_screen "jnt segment" "enlarged again: the screen is back"

# help, from the key table
keys '?'
expect_screen "Undo the last edit." "the help screen lists the keys"
expect_screen "bounds); on a lock cell, toggle it." "a long description wraps, not cut at the edge"
keys q
expect_screen "jnt segment" "q leaves the help"

# save as a new file, then the question before replacing it
keys s
expect_screen "Save to:" "s asks where"
keys C-u
type_text "$TMPD/saved.ini"
keys Enter
expect_screen "saved $TMPD/saved.ini" "saved"
checks=$((checks + 1))
grep -q '^stiffness = 1400 ' "$TMPD/saved.ini" || fail "the saved file lacks k(T11) = 1400"
checks=$((checks + 1))
[ "$(freq "$TMPD/saved.ini" 2)" = "$F2_EDITED" ] || fail "the saved file does not give mode 2 at $F2_EDITED Hz"
expect_no_screen "[modified]" "saved: no longer modified"
keys +
keys s
expect_screen "Save to: $TMPD/saved.ini" "the next save offers the same file"
keys Enter
# the file last saved to is the model's own: replaced without a question
# (another existing file still asks: tui_save.sh, tui_text.sh)
expect_screen "saved $TMPD/saved.ini" "saving again over the file saved to"
expect_no_screen "Replace it?" "saving over the model's own file does not ask"
checks=$((checks + 1))
grep -q '^stiffness = 1414 ' "$TMPD/saved.ini" || fail "the replaced file lacks k(T11) = 1414"

# quit with unsaved edits: asks; n stays; y quits without saving
keys +
keys q
expect_screen "Quit and lose them?" "quitting with unsaved edits asks"
keys n
expect_no_screen "Quit and lose them?" "n stays"
keys q
expect_screen "Quit and lose them?" "asked again"
keys y
expect_screen "rc=0" "y quits with status 0"
checks=$((checks + 1))
grep -q '^stiffness = 1414 ' "$TMPD/saved.ini" || fail "quitting without saving changed the file"
checks=$((checks + 1))
[ ! -e "$RECOVERY" ] || fail "a normal quit left a recovery file"
expect_usable_shell "after quitting"

# open another model: with unsaved edits it asks first
start_app
expect_screen "jnt segment" "start before opening another model"
keys +
keys o
expect_screen "Open model:" "o asks which model"
type_text "$TMPD/k1400.ini"
keys Enter
expect_screen "y: open" "opening over unsaved edits asks"
keys y
expect_screen "opened $TMPD/k1400.ini" "the model is opened"
expect_screen "k1400.ini" "its name in the title"
expect_screen " $F2_EDITED " "its modes"
expect_no_screen "[modified]" "a freshly opened model is not modified"
keys o
type_text "$TMPD/no-such-model.ini"
keys Enter
expect_screen "not opened:" "a missing model is refused with a message"
expect_screen " $F2_EDITED " "and the open model stays"
keys q
expect_screen "rc=0" "quit after opening"

# quit without edits: no question
start_app
expect_screen "jnt segment" "second start"
keys q
expect_screen "rc=0" "q quits at once when nothing is unsaved"
expect_usable_shell "after a plain quit"

# SIGTERM with unsaved edits: the terminal is restored, the edits kept
start_app
expect_screen "jnt segment" "third start"
keys +
expect_screen "S2.stiffness 2000 -> 2020" "an edit before the signal"
pid=$(app_pid)
checks=$((checks + 1))
if [ -n "$pid" ]; then
	kill -TERM "$pid"
else
	fail "no torsolab process in the pane"
fi
expect_screen "rc=143" "SIGTERM ends it with the signal's status"
expect_screen "unsaved edits kept in $RECOVERY" "it says where the edits are"
checks=$((checks + 1))
[ -f "$RECOVERY" ] || fail "no recovery file at $RECOVERY"
checks=$((checks + 1))
grep -q "^; origin = $MODEL\$" "$RECOVERY" || fail "the recovery file does not name its origin"
checks=$((checks + 1))
grep -q '^stiffness = 2020 ' "$RECOVERY" || fail "the recovery file lacks the edit k(S2) = 2020"
checks=$((checks + 1))
"$TORSOLAB" modes -m "$RECOVERY" >/dev/null 2>&1 || fail "the recovery file is not a model file"
expect_usable_shell "after SIGTERM"

# Ctrl-C (SIGINT from the terminal) keeps the edits the same way; the
# recovery file is replaced by the newer edits
start_app
expect_screen "Load them?" "the recovery question before Ctrl-C"
keys Escape
expect_no_screen "Load them?" "Esc puts the question off"
keys j +
expect_screen "L3.stiffness 1500 -> 1515" "an edit before Ctrl-C"
keys C-c
# the shell abandons the rest of the command line when its job dies of
# SIGINT (so no rc= line): ask it for the status
expect_screen "SIGINT: unsaved edits kept in $RECOVERY" "Ctrl-C says where the edits are"
keys "echo rc=\$?" Enter
expect_screen "rc=130" "Ctrl-C ends it with SIGINT's status"
checks=$((checks + 1))
grep -q '^stiffness = 1515 ' "$RECOVERY" || fail "Ctrl-C did not keep the edit k(L3) = 1515"
expect_usable_shell "after Ctrl-C"
# a fatal signal: the terminal is restored and the signal raised again
keys "ulimit -c 0" Enter
start_app
expect_screen "Load them?" "the recovery question before SIGSEGV"
kill -SEGV "$(app_pid)"
# raised again after the restore: the default action (128 + 11), or under
# AddressSanitizer its own handler, which the program chains to
checks=$((checks + 1))
wait_for "rc=" 10
grep -q "rc=139" "$TMPD/screen" || grep -q "AddressSanitizer:DEADLYSIGNAL" "$TMPD/screen" ||
	fail "SIGSEGV was not raised again after the restore: $(grep rc= "$TMPD/screen")"
expect_usable_shell "after SIGSEGV"
checks=$((checks + 1))
grep -q '^stiffness = 1515 ' "$RECOVERY" || fail "SIGSEGV touched the recovery file"

# the next start offers the recovered edits
start_app
expect_screen "Load them?" "the next start offers the recovery file"
keys y
expect_screen "[modified]" "the recovered edits are unsaved edits"
expect_screen "1515" "the recovered value is in the table"
checks=$((checks + 1))
[ ! -e "$RECOVERY" ] || fail "the recovery file is still there after loading it"
keys q
expect_screen "Quit and lose them?" "quitting recovered edits asks"
keys y
expect_screen "rc=0" "quit"

# SIGHUP (the terminal goes away) also keeps the edits
start_app
expect_screen "jnt segment" "fourth start"
keys Down +
expect_screen "L3.stiffness 1500 -> 1515" "an edit before SIGHUP"
kill -HUP "$(app_pid)"
expect_screen "rc=129" "SIGHUP ends it"
checks=$((checks + 1))
grep -q '^stiffness = 1515 ' "$RECOVERY" 2>/dev/null || fail "SIGHUP did not keep the edit"
rm -f "$RECOVERY"

# identification: the fit runs, shows its answer, and accepting it is one
# undoable edit; the answer is the one `torsolab identify` gives
cp "$top_srcdir/tests/data/tui-ident.ini" "$TMPD/ident.ini"
K_FIT=$("$TORSOLAB" identify -m "$TMPD/ident.ini" 2>/dev/null |
	awk '/^Identified parameters/ { on = 1 } on && $1 == "T11" { printf "%.4g", $2; exit }')
checks=$((checks + 1))
[ -n "$K_FIT" ] && [ "$K_FIT" != 1400 ] || fail "setup: torsolab identify gives k(T11) = '$K_FIT'"
N_CONV=$("$TORSOLAB" identify -m "$TMPD/ident.ini" 2>/dev/null | grep -c '  converged: ')
N_STOP=$("$TORSOLAB" identify -m "$TMPD/ident.ini" 2>/dev/null | grep -c '  stopped: ')
start_pane 100 30
start_app "-m '$TMPD/ident.ini'"
expect_screen "jnt segment" "start on the identification model"
keys I
expect_screen "Identification of k and c: S2 L3 T11 T6" "I opens the identification"
expect_screen "starts in" "the fit ends" 30
expect_screen ": $N_CONV converged, $N_STOP stopped" "the starts counted as torsolab identify lists them"
expect_screen "k fit" "the answer's parameters"
keys y
expect_screen "identified k and c of 4 joints accepted" "y accepts"
checks=$((checks + 1))
wait_for "lower_torso" 5
grep "T11 *lower_torso" "$TMPD/screen" | grep -q " $K_FIT " ||
	fail "after accepting, k(T11) is not torsolab identify's $K_FIT: $(grep lower_torso "$TMPD/screen")"
keys u
expect_screen "undone: identified k and c" "the accepted fit is one undo step"
checks=$((checks + 1))
wait_for "lower_torso" 5
grep "T11 *lower_torso" "$TMPD/screen" | grep -q " 1400 " || fail "undo did not bring k(T11) back to 1400"
keys I
expect_screen "starts in" "a second fit" 30
keys n
expect_screen "identification rejected; nothing changed" "n rejects"
checks=$((checks + 1))
wait_for "lower_torso" 5
grep "T11 *lower_torso" "$TMPD/screen" | grep -q " 1400 " || fail "rejecting changed k(T11)"
keys q
expect_screen "rc=0" "q quits at once: after the undo nothing is unsaved"

# the rear impact: both torsos, the plot of T1's acceleration, the metrics
# as `torsolab compare` gives them; refreshed after an edit; the figure to
# gnuplot.  On the shipped model (the frozen test model has no occupant data).
cp "$top_srcdir/data/models/seated-torso.ini" "$TMPD/impact.ini"
# compare_value FILE METRIC COLUMN SCALE DIGITS: as the screen prints it
compare_value() {
	"$TORSOLAB" compare --csv -m "$1" | awk -F, -v m="$2" -v c="$3" -v s="$4" -v d="$5" \
		'$1 == m { printf "%.*g", d, $c * s }'
}
C1F=$(compare_value "$TMPD/impact.ini" c1_t1_dx_sled_max 3 1 3)
C1R=$(compare_value "$TMPD/impact.ini" c1_t1_dx_sled_max 4 1 3)
PEAKR=$(compare_value "$TMPD/impact.ini" t1_ax_sled_peak 4 0.1019716213 3)
checks=$((checks + 1))
[ -n "$C1F" ] && [ -n "$C1R" ] && [ -n "$PEAKR" ] || fail "setup: torsolab compare gives no C1-T1 or T1 figures"
# G's gnuplot: a stand-in that keeps the figure's data, for the check that
# the application plots what `torsolab plot impact` plots under Fig. 14a
cat >"$TMPD/gnuplot-keep" <<EOF
#!/bin/sh
cp figure.dat '$TMPD/g-figure.dat'
printf '\211PNG' >figure.png
EOF
chmod +x "$TMPD/gnuplot-keep"
start_pane 100 30 DISPLAY= "TORSOLAB_GNUPLOT='$TMPD/gnuplot-keep'"
keys "cd '$TMPD'" Enter
start_app "-m '$TMPD/impact.ini'"
expect_screen "jnt segment" "start on the impact model"
keys r
expect_screen "flexible and rigid torso, run in" "r runs the impact" 30
expect_screen "Fig. 14a: T1 x-acceleration" "the plot of T1's acceleration"
expect_screen "flexible torso" "the flexible curve's legend"
expect_screen "rigid torso" "the rigid curve's legend"
expect_screen "rigid/flex" "the metrics table"
checks=$((checks + 1))
grep "C1-T1 displ. max" "$TMPD/screen" | grep -q " $C1F  *$C1R " ||
	fail "C1-T1 displacement is not torsolab compare's $C1F / $C1R mm: $(grep 'C1-T1 displ' "$TMPD/screen")"
checks=$((checks + 1))
grep "T1 peak, sled x" "$TMPD/screen" | grep -q " $PEAKR " ||
	fail "the rigid T1 peak is not torsolab compare's $PEAKR g"
# the one rule for rigid against flexible (metrics.h): the screen's per cent
# is compare's, row for row
for pair in "T1 peak, sled x:t1_ax_sled_peak" "T1 slope, sled x:t1_ax_sled_rise_slope" \
	"C1-T1 displ. max:c1_t1_dx_sled_max" "NIC max:nic_max"; do
	label=${pair%%:*} metric=${pair#*:}
	want=$("$TORSOLAB" compare --csv -m "$TMPD/impact.ini" |
		awk -F, -v m="$metric" '$1 == m { printf "%+.1f %%", $5 }')
	checks=$((checks + 1))
	grep "^ $label" "$TMPD/screen" | grep -q -- " $want\( \|$\)" ||
		fail "$label: the screen's rigid/flex is not compare's $want: $(grep "^ $label" "$TMPD/screen")"
done
expect_screen "rigid +34.5 %" "the paper's figure beside the T1 peak"
expect_screen "flexible 77, rigid 93" "the paper's C1-T1 figures"
keys G
checks=$((checks + 1))
wait_file "$TMPD/torsolab-impact.png" 20 && head -c 4 "$TMPD/torsolab-impact.png" | grep -q PNG ||
	fail "G on the impact screen did not write $TMPD/torsolab-impact.png"
# one quantity per title: G's Fig. 14a holds the very curves of plot impact's
# (T1's acceleration along sled x, both torsos, and the pulse under them)
"$TORSOLAB" plot impact -m "$TMPD/impact.ini" --panels 14a --script "$TMPD/cli-fig" >/dev/null
checks=$((checks + 1))
cmp -s "$TMPD/g-figure.dat" "$TMPD/cli-fig/torsolab-impact.dat" ||
	fail "G's impact figure is not plot impact's Fig. 14a: $(diff "$TMPD/g-figure.dat" \
		"$TMPD/cli-fig/torsolab-impact.dat" 2>&1 | head -3)"
# an edit, then r again: refreshed for the edited model
keys Escape
expect_screen "jnt segment" "Esc goes back to the main screen"
keys PPage
expect_screen "S2.stiffness " "an edit of S2.stiffness (+10 %)"
keys r
expect_screen "flexible and rigid torso, run in" "r refreshes after the edit" 30
keys Escape s C-u
type_text "$TMPD/impact-edited.ini"
keys Enter
expect_screen "saved $TMPD/impact-edited.ini" "the edited model saved"
C1F2=$(compare_value "$TMPD/impact-edited.ini" c1_t1_dx_sled_max 3 1 3)
keys r
expect_screen "rigid/flex" "the impact screen again (no rerun: nothing changed)"
# the table may still be drawing when its header shows: wait for the row itself
wait_for "C1-T1 displ. max" 10
wait_for " $C1F2 " 10
checks=$((checks + 1))
grep "C1-T1 displ. max" "$TMPD/screen" | grep -q " $C1F2 " ||
	fail "after the edit C1-T1 is not torsolab compare's $C1F2 mm for the edited model: $(grep 'C1-T1 displ' "$TMPD/screen")"
keys Escape q
expect_screen "rc=0" "quit after the impact"

# a model without occupant data: the impact says why, the screen stays
start_app
expect_screen "jnt segment" "start on the test model"
keys r
expect_screen "needs occupant data" "an impact on a model without occupant data says why"
keys Escape q
expect_screen "rc=0" "quit after the failed impact"

# figures to gnuplot: without a display, PNG files in the current directory;
# a missing gnuplot is a message, and the screen stays
start_pane 100 30 DISPLAY= TORSOLAB_GNUPLOT=/nonexistent/gnuplot
keys "cd '$TMPD'" Enter
start_app
expect_screen "jnt segment" "start without gnuplot"
keys G
expect_screen "gnuplot not found" "G without gnuplot says so"
expect_screen "jnt segment" "the screen stays after a missing gnuplot"
keys q
expect_screen "rc=0" "quit"
expect_usable_shell "after the missing gnuplot"
if command -v gnuplot >/dev/null 2>&1; then
	start_pane 100 30 DISPLAY=
	keys "cd '$TMPD'" Enter
	start_app
	expect_screen "jnt segment" "start with gnuplot"
	keys G
	for f in frf modes; do
		checks=$((checks + 1))
		wait_file "$TMPD/torsolab-$f.png" 20 && head -c 4 "$TMPD/torsolab-$f.png" | grep -q PNG ||
			fail "G did not write $TMPD/torsolab-$f.png"
	done
	expect_screen "written: " "the status line names the files written" 20
	expect_screen "$TMPD/torsolab-" "with their paths"
	# G draws at the sizes `torsolab plot` lays its figures out for (the
	# figure carries them): 900x600 crammed the FRF's ticks and cut the modes'
	png_size() {  # WIDTHxHEIGHT from the IHDR chunk
		od -An -tu1 -j16 -N8 "$1" |
			awk '{ printf "%dx%d", (($1 * 256 + $2) * 256 + $3) * 256 + $4, (($5 * 256 + $6) * 256 + $7) * 256 + $8 }'
	}
	for f in frf modes; do
		"$TORSOLAB" plot $f -m "$MODEL" -o "$TMPD/cli-$f.png"
		checks=$((checks + 1))
		[ "$(png_size "$TMPD/torsolab-$f.png")" = "$(png_size "$TMPD/cli-$f.png")" ] ||
			fail "G's $f figure is $(png_size "$TMPD/torsolab-$f.png"), plot $f's $(png_size "$TMPD/cli-$f.png")"
	done
	# 900x900 for the three stacked FRF panels, 300 px a mode shape side by side
	NOSC=$("$TORSOLAB" modes --csv -m "$MODEL" | awk 'END { print NR - 1 }')
	checks=$((checks + 1))
	[ "$(png_size "$TMPD/cli-frf.png")" = 900x900 ] &&
		[ "$(png_size "$TMPD/cli-modes.png" | cut -dx -f1)" = $((NOSC * 300)) ] ||
		fail "plot frf and modes are $(png_size "$TMPD/cli-frf.png") and $(png_size "$TMPD/cli-modes.png"), not 900x900 and $((NOSC * 300)) wide"
	keys G
	checks=$((checks + 1))
	wait_file "$TMPD/torsolab-modes-2.png" 20 || fail "a second G did not write torsolab-modes-2.png"
	wait_file "$TMPD/torsolab-frf-2.png" 20 || fail "a second G did not write torsolab-frf-2.png"
	# two G in a row: the second's files are not the ones the first is still writing
	keys G G
	for f in frf-3 frf-4 modes-3 modes-4; do
		checks=$((checks + 1))
		wait_file "$TMPD/torsolab-$f.png" 20 || fail "G G did not write torsolab-$f.png"
	done
	keys q
	expect_screen "rc=0" "quit"
fi

# a mode crossing the band's edge re-pairs the targets: the status line says
# so (the test model's mode 1 sits at 0.985 Hz, under the 1 Hz edge; +10 %
# on k(T1) lifts it over)
start_pane 160 32
start_app -m "'$MODEL'"
expect_screen "jnt segment" "start for the pairing change"
keys j j j j PPage
expect_screen "re-paired: a mode crossed the band edge 1.00 Hz; targets on modes 1 2 3 -, were 2 3 - -" \
	"a mode over the band's edge: the re-pairing is said"
keys u
expect_screen "targets on modes 2 3 - -, were 1 2 3 -" "undo re-pairs back, and says so"
keys l PPage
expect_no_screen "re-paired" "an edit that keeps the pairing says nothing of it"
keys q y
expect_screen "rc=0" "quit after the pairing change"

# the shipped model takes the paper's linearisation; g adds gravity
# stiffness, and its soft T11 cannot hold the posture: a buckling row that
# names the joint (as `modes --gravity-stiffness on` does), a still shape
start_pane 100 32
SHIPPED=$top_srcdir/data/models/seated-torso.ini
start_app -m "'$SHIPPED'"
expect_screen "Kg off" "the title bar shows the paper's linearisation"
WEAK=$("$TORSOLAB" modes --gravity-stiffness on -m "$SHIPPED" |
	sed -n 's/^ *k(\([A-Z0-9]*\)) = .* is below its gravity term.*/\1/p')
checks=$((checks + 1))
[ -n "$WEAK" ] || fail "setup: modes --gravity-stiffness on names no joint below its gravity term"
keys g
expect_screen "gravity stiffness on" "g: gravity stiffness on"
expect_screen "Kg on" "the title bar follows"
expect_screen "! buckles       $WEAK k<mgh" "a buckling row naming $WEAK, not a mode"
keys N
expect_screen "buckling: grows as e^" "its shape panel says it grows, not vibrates"
expect_screen "not a vibration" "and does not animate it as a cycle"
# a buckled posture has no steady state: the FRF panel says so in place of a
# curve, with the growth rate `frf` refuses with (both from tl_analysis_steady)
BUCKLE=$("$TORSOLAB" frf --gravity-stiffness on -m "$SHIPPED" 2>&1 | sed 's/^torsolab: //')
checks=$((checks + 1))
case $BUCKLE in
"no steady-state response: the posture buckles (undamped mode "*" grows at "*" 1/s)") ;;
*) fail "setup: frf --gravity-stiffness on gave '$BUCKLE'" ;;
esac
expect_screen "no steady-state response: the posture buckles" "the FRF panel refuses a buckled posture"
checks=$((checks + 1))
screen | tr -s ' \n' '  ' | grep -qF "$BUCKLE" ||
	fail "the FRF panel does not give frf's reason '$BUCKLE'"
keys u
expect_no_screen "no steady-state response" "gravity stiffness undone: the FRF is back"
keys q
expect_screen "rc=0" "quit after the buckling view"
# G on a buckled posture: the mode shapes go to gnuplot, no FRF figure, and
# the status line says why when the file is written
mkdir -p "$TMPD/gbuck"
start_pane 160 30 DISPLAY= "TORSOLAB_GNUPLOT='$TMPD/gnuplot-keep'"
keys "cd '$TMPD/gbuck'" Enter
start_app -m "'$SHIPPED'"
expect_screen "gravity stiffness off" "start for G on a buckled posture"
keys g
expect_screen "no steady-state response: the posture buckles" "g: the posture buckles"
keys G
expect_screen "no FRF figure: no steady-state response" "G says why there is no FRF figure"
checks=$((checks + 1))
[ -s "$TMPD/gbuck/torsolab-modes.png" ] && [ ! -e "$TMPD/gbuck/torsolab-frf.png" ] ||
	fail "G on a buckled posture: $(ls "$TMPD/gbuck" | tr '\n' ' '), not the mode shapes alone"
keys u q
expect_screen "rc=0" "quit after G on a buckled posture"

# a pauses the mode shape's animation and says so; a again resumes it
start_pane 100 32
start_app "-m '$MODEL'"
expect_screen "jnt segment" "start for the animation key"
keys a
expect_screen "animation paused (a resumes it)" "a says the animation is paused"
keys a
expect_screen "animation resumed (a pauses it)" "a again says it resumed"
keys q
expect_screen "rc=0" "quit after the animation key"

# no colour with NO_COLOR, ASCII plots without a UTF-8 locale
start_pane 80 24 NO_COLOR=1 LANG=C LC_ALL=C
start_app
expect_screen "jnt segment" "start in the C locale"
checks=$((checks + 1))
tm capture-pane -p -e | grep -q "$(printf '\033')\\[3[0-7]m" && fail "NO_COLOR set, yet colours"
checks=$((checks + 1))
screen | LC_ALL=C grep -q "$(printf '\342[\240-\243]')" && fail "braille in the C locale"
expect_screen "df/dk" "ASCII symbols in the C locale" 2
keys q
expect_screen "rc=0" "quit from the C locale"

# a chain nothing holds (k = 0, no gravity): its roots are named a
# mechanism in the mode table, as modes says it (issue 14 item 15)
printf '[model]\nname = mech\ngravity = 0\n[segment a]\njoint = S2\nstiffness = 0\ndamping = 0\nlocked = no\nmass = 1\ninertia = 0.01\nlength = 0.3\nangle = 0\ncg_axial = 0.15\ncg_anterior = 0\n' >"$TMPD/mech.ini"
start_pane 100 32
start_app -m "$TMPD/mech.ini"
expect_screen "mechanism" "a zero root is named a mechanism"
keys q
expect_screen "rc=0" "quit from the mechanism"

# small screens: labels end in the ellipsis or a short form, never cut
# mid-word ("2.0 s pe", "back_dept", "rotational stiffnes"); bounds as
# torsolab-model(5) gives them
start_pane 80 24
start_app "-m '$MODEL'"
expect_screen "jnt segment" "start at 80x24"
expect_screen "x fwd, z up [m]; 2.0 s/cycle" "80x24: the shape panel's footer in its short form"
expect_screen "S2.stiffness = " "80x24: the edit line"
checks=$((checks + 1))
grep "S2.stiffness = " "$TMPD/screen" | grep -q "0 to 1e9: rot" ||
	fail "80x24: the edit line's bounds are not '0 to 1e9': $(grep 'S2.stiffness = ' "$TMPD/screen")"
checks=$((checks + 1))
grep "S2.stiffness = " "$TMPD/screen" | grep -q "…" ||
	fail "80x24: the edit line's help does not end in the ellipsis: $(grep 'S2.stiffness = ' "$TMPD/screen")"
keys q
expect_screen "rc=0" "quit at 80x24"
start_pane 160 50
start_app "-m '$top_srcdir/data/models/seated-torso-estimate.ini'"
expect_screen "jnt segment" "start at 160x50"
expect_screen " back_dep… " "160x50: the long column header ends in the ellipsis"
expect_no_screen "back_dept " "160x50: and is not cut bare"
keys q
expect_screen "rc=0" "quit at 160x50"

# no damping and a buckled posture: the growing root's mirror image is the
# buckling pair's decaying root, not an overdamped vibration (modes says so too)
sed 's/^\(damping *= *\)[0-9.e+-]*/\10/' "$top_srcdir/data/models/seated-torso.ini" >"$TMPD/c0.ini"
MIRROR=$("$TORSOLAB" modes --gravity-stiffness on -m "$TMPD/c0.ini" | awk '$2 == "decaying" { printf "%.3g", $3 }')
checks=$((checks + 1))
[ -n "$MIRROR" ] || fail "setup: modes names no decaying root of the undamped buckled model"
start_pane 100 30
start_app "-m '$TMPD/c0.ini'"
expect_screen "jnt segment" "start on the undamped model"
keys g
expect_screen "the buckling pair's decaying root: $MIRROR Hz" "the mirror root named as the pair's decaying root"
expect_no_screen "overdamped: $MIRROR" "and not as overdamped"
keys u q
expect_screen "rc=0" "quit from the undamped model"

finish
