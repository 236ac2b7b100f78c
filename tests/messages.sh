#!/bin/sh
# messages.sh - the small defects of issue 14 (item 25): messages that name
# their file, suggest the name meant, explain their notation, and exit with
# the status torsolab(1) and torsolab-lessons(7) document (65 bad content
# of a file, 66 a file missing, 2 a usage error).
. "${top_srcdir:?}/tests/lib.sh"

# expect_stderr TEXT DESCRIPTION: stderr contains TEXT
expect_stderr() {
	checks=$((checks + 1))
	grep -qF -- "$1" "$TMPD/err" || fail "$2: stderr lacks '$1': $(cat "$TMPD/err")"
}

# --- help describes itself ---
run help --help
expect_status 0 "help --help"
expect_stdout "Usage: torsolab help [SUBCOMMAND]" "help --help text"
checks=$((checks + 1))
test -s "$TMPD/err" && fail "help --help wrote to stderr: $(cat "$TMPD/err")"
run help -h
expect_status 0 "help -h"
run help --bogus
expect_status 2 "help --bogus"
expect_stderr_line "unknown option '--bogus'" "help --bogus message"

# --- did you mean ---
run mode
expect_status 2 "torsolab mode"
expect_stderr_line "no subcommand 'mode'; did you mean 'modes'?" "mode: the nearest subcommand"
run help impcat
expect_status 2 "help impcat"
expect_stderr_line "did you mean 'impact'?" "help impcat: a swap of two letters"
run xyz
expect_stderr_line "no subcommand 'xyz' (see 'torsolab help')" "nothing near xyz: no guess"
cp "$top_srcdir/lessons/models/head-on-t1.ini" "$TMPD/head.ini"
sed 's/^stiffness *=/stifness =/' "$TMPD/head.ini" >"$TMPD/misspelt.ini"
run modes -m "$TMPD/misspelt.ini"
expect_status 65 "a misspelt key"
expect_stderr_line "misspelt.ini:26: segment 'head_neck': unknown key 'stifness'; did you mean 'stiffness'?" \
	"a misspelt key: its line and the key meant"
printf '@lesson E\n@model head.ini\n' >"$TMPD/empty.txt"
run lesson "$TMPD/empty.txt" --eval 'sqr(2)'
expect_status 2 "--eval of a misspelt function"
expect_stderr_line "no function 'sqr'; did you mean 'sqrt'?" "a misspelt function"

# --- lesson content errors are 65 (torsolab-lessons(7)) ---
printf '@lesson B\n@model head.ini\nText {bogus(1)}.\n' >"$TMPD/bogus.txt"
run lesson "$TMPD/bogus.txt"
expect_status 65 "a fill-in with an unknown function"
expect_stderr_line "bogus.txt:3: no function 'bogus'" "unknown function: FILE:LINE"
printf '@lesson B\n@model head.ini\n@task T\n@goal f(1) > 0\n@change T9.stiffness\n@solution\n@set T1.stiffness = 30\n' \
	>"$TMPD/nojoint.txt"
run lesson "$TMPD/nojoint.txt"
expect_status 65 "@change of a joint the model lacks"
printf '@lesson B\n@model absent.ini\n' >"$TMPD/nomodel.txt"
run lesson "$TMPD/nomodel.txt"
expect_status 66 "a lesson whose @model is missing (a missing file, as for -m)"
run lesson "$TMPD/absent-lesson.txt"
expect_status 66 "a lesson file that is missing"

# --- a tolerance is a size ---
printf '@lesson W\n@model head.ini\n@task T\n@goal f(1) = 1.3 within -1\n@solution\n@set T1.stiffness = 19.87\n' \
	>"$TMPD/within.txt"
run lesson "$TMPD/within.txt"
expect_status 65 "@goal within -1"
expect_stderr_line "within.txt:4: @goal: 'within -1': a tolerance is a size, 0 or more" \
	"@goal within -1: FILE:LINE"
printf '@lesson W\n@model head.ini\n@task T\n@goal f(1) = 1.3 within 0 - 0.01\n@solution\n@set T1.stiffness = 19.87\n' \
	>"$TMPD/within2.txt"
run lesson "$TMPD/within2.txt" --solutions
expect_stdout "?? f(1): the tolerance is -0.01, below 0" "a computed negative tolerance: undecided"

# --- errors name the file they come from ---
sed 's/^locked *= *no/locked = yes/' "$TMPD/head.ini" >"$TMPD/locked.ini"
run modes -m "$TMPD/locked.ini"
expect_status 65 "every joint locked"
expect_stderr_line "locked.ini:20: every joint is locked" "every joint locked: FILE:LINE"
# the lines of the head restraint's height and backset in the shipped seat
hline=$(grep -n '^height = 0.80 ' "$top_srcdir/data/seats/paper-seat.ini" | cut -d: -f1)
bline=$(grep -n '^backset = 0.063 ' "$top_srcdir/data/seats/paper-seat.ini" | cut -d: -f1)
sed 's/^height = 0.80 /height = 0.30 /' "$top_srcdir/data/seats/paper-seat.ini" >"$TMPD/lowhr.ini"
run impact --seat "$TMPD/lowhr.ini"
expect_status 65 "a head restraint below the head"
expect_stderr_line "lowhr.ini:$hline: [head_restraint]: its top (height 0.3 m) is below the back of the head" \
	"head-restraint geometry: FILE:LINE"
# far back, the tilted face's top falls below the head too: the message names the backset's line
sed 's/^backset = 0.063 /backset = 0.3 /' "$top_srcdir/data/seats/paper-seat.ini" >"$TMPD/farhr.ini"
run impact --seat "$TMPD/farhr.ini"
expect_status 65 "a head restraint far behind the head"
expect_stderr_line "farhr.ini:$hline: [head_restraint]: its top (height 0.8 m) is below the back of the head with the pad at backset 0.3 m, line $bline" \
	"head-restraint geometry: the backset named"

# --- an unknown pulse shape is bad data in the file, not a missing file ---
printf '[pulse]\nname = x\nshape = bogus\ndelta_v = 16\npeak = 10\n' >"$TMPD/shape.ini"
run pulse -p "$TMPD/shape.ini"
expect_status 65 "a pulse file with an unknown shape"
expect_stderr_line "shape.ini:3: [pulse]: no shape 'bogus'" "unknown shape: FILE:LINE"
# a NUL byte in a pulse CSV: an error at its line, not the end of the samples
printf 'time_s,accel_g\n0,0\n0.01,1\n0.02,2\n0.03,0\n0.04,0\0\n0.05,7\n' >"$TMPD/nul.csv"
run pulse -p "$TMPD/nul.csv"
expect_status 65 "a pulse CSV with a NUL byte"
expect_stderr_line "nul.csv:6: NUL byte in a text file" "NUL byte: FILE:LINE"

# --- identify says what 'x/' means ---
run identify
expect_stdout "'x/ 2.88' a factor: from the value divided" "identify explains x/"

finish
