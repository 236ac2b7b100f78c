#!/bin/sh
# output_files.sh - the files a command writes (impact --csv FILE, plot -o
# FILE) follow one rule (core/fileio.h): an existing file - a symlink too,
# even a dangling one - is refused (73) unless --force; the text goes to a
# temporary file beside the target and is renamed over it, so a symlink is
# replaced by a file, never written through, and a failed write leaves the
# old file whole and no temporary file behind.
. "${top_srcdir:-.}/tests/lib.sh"

# expect_same FILE TEXT DESCRIPTION: FILE holds exactly TEXT
expect_same() {
	checks=$((checks + 1))
	[ "$(cat "$1" 2>/dev/null)" = "$2" ] || fail "$3: $1 holds '$(head -c 80 "$1" 2>/dev/null)'"
}

# expect_no_temporary DIR DESCRIPTION
expect_no_temporary() {
	checks=$((checks + 1))
	left=$(ls -A "$1" | grep '\.tmp\.')
	[ -z "$left" ] || fail "$2: temporary files left: $left"
}

d=$TMPD/files
mkdir "$d"

# ---- impact --csv FILE ----
run impact --duration 20 --csv "$d/new.csv"
expect_status 0 "impact --csv to a new file"
checks=$((checks + 1))
head -1 "$d/new.csv" | grep -q '^time_s,sled_ax_m_s2,' || fail "the new CSV has no header"
checks=$((checks + 1))
[ "$(wc -l <"$d/new.csv")" -eq 202 ] || fail "20 ms at 10 kHz: 201 rows and the header"
expect_no_temporary "$d" "impact --csv to a new file"

echo precious >"$d/old.csv"
run impact --duration 20 --csv "$d/old.csv"
expect_status 73 "impact --csv onto an existing file without --force"
expect_stderr_line "exists (not overwritten); --force replaces it" "the refusal names --force"
expect_same "$d/old.csv" precious "an existing file without --force is kept"
checks=$((checks + 1))
grep -q 'Rear impact' "$TMPD/out" && fail "the refused run still printed its report"

run impact --duration 20 --csv "$d/old.csv" --force
expect_status 0 "impact --csv --force onto an existing file"
checks=$((checks + 1))
head -1 "$d/old.csv" | grep -q '^time_s,' || fail "--force did not replace the file"
expect_no_temporary "$d" "impact --csv --force"

# a full disk (here: a file size limit, RLIMIT_FSIZE, with SIGXFSZ ignored so
# that writes fail with EFBIG as they would with ENOSPC): 73, the old file
# whole, no temporary file
echo precious >"$d/full.csv"
(trap '' XFSZ; ulimit -f 1 && exec "$TORSOLAB" impact --duration 20 --csv "$d/full.csv" \
	--force) >"$TMPD/out" 2>"$TMPD/err"
status=$?
expect_status 73 "impact --csv --force on a full disk"
expect_stderr_line "full.csv" "a failed write names the file"
expect_same "$d/full.csv" precious "a failed write leaves the old file"
expect_no_temporary "$d" "impact --csv on a full disk"

# --force without a file to replace is a usage error
run impact --duration 20 --force
expect_status 2 "impact --force without --csv FILE"

# a symlink to a file: refused without --force; with it, the link is
# replaced by a file and its target is left as it was
echo target >"$d/target.csv"
ln -s target.csv "$d/link.csv"
run impact --duration 20 --csv "$d/link.csv"
expect_status 73 "impact --csv onto a symlink without --force"
expect_same "$d/target.csv" target "a refused write leaves the symlink's target"
run impact --duration 20 --csv "$d/link.csv" --force
expect_status 0 "impact --csv --force onto a symlink"
checks=$((checks + 1))
[ -L "$d/link.csv" ] && fail "the symlink is still there (written through?)"
checks=$((checks + 1))
[ -f "$d/link.csv" ] && head -1 "$d/link.csv" | grep -q '^time_s,' ||
	fail "the symlink was not replaced by the CSV"
expect_same "$d/target.csv" target "--force onto a symlink leaves its target"

# a dangling symlink is an existing name too
ln -s nowhere.csv "$d/dangling.csv"
run impact --duration 20 --csv "$d/dangling.csv"
expect_status 73 "impact --csv onto a dangling symlink without --force"
checks=$((checks + 1))
[ -e "$d/nowhere.csv" ] && fail "a dangling symlink was written through"

# a directory that cannot take the file: 73, nothing left
run impact --duration 20 --csv "$d/no/such/dir/h.csv"
expect_status 73 "impact --csv into a missing directory"
expect_stderr_line "h.csv" "the message names the file"

# standard output is no file: --csv - needs no --force
run impact --duration 20 --csv -
expect_status 0 "impact --csv - (stdout)"

# ---- plot -o FILE: the same rule (a stand-in gnuplot writes the figure) ----
cat >"$TMPD/fake-gnuplot" <<'EOF'
#!/bin/sh
printf 'PNG?' > figure.png
EOF
chmod +x "$TMPD/fake-gnuplot"
echo old-figure >"$d/fig.png"
TORSOLAB_GNUPLOT=$TMPD/fake-gnuplot run plot modes -o "$d/fig.png"
expect_status 73 "plot -o onto an existing file without --force"
expect_stderr_line "exists (not overwritten); --force replaces it" "plot -o: the refusal"
expect_same "$d/fig.png" old-figure "plot -o: an existing file without --force is kept"
TORSOLAB_GNUPLOT=$TMPD/fake-gnuplot run plot modes -o "$d/fig.png" --force
expect_status 0 "plot -o --force onto an existing file"
expect_same "$d/fig.png" 'PNG?' "plot -o --force replaces the file"
echo target >"$d/fig-target.png"
ln -s fig-target.png "$d/fig-link.png"
TORSOLAB_GNUPLOT=$TMPD/fake-gnuplot run plot modes -o "$d/fig-link.png" --force
expect_status 0 "plot -o --force onto a symlink"
checks=$((checks + 1))
[ -L "$d/fig-link.png" ] && fail "plot -o: the symlink is still there"
expect_same "$d/fig-target.png" target "plot -o --force onto a symlink leaves its target"
expect_no_temporary "$d" "plot -o"

# ---- devices and FIFOs: written in place, never replaced, no --force ----
# (as root a rename over /dev/full replaced the device by a regular file)
run impact --duration 20 --csv /dev/null
expect_status 0 "impact --csv /dev/null without --force"
checks=$((checks + 1))
[ -c /dev/null ] || fail "/dev/null is no longer a character device"
run impact --duration 20 --csv /dev/full
expect_status 73 "impact --csv /dev/full: the write fails"
expect_stderr_line "/dev/full: write failed" "the full device's message"
checks=$((checks + 1))
[ -c /dev/full ] || fail "/dev/full is no longer a character device"
mkfifo "$d/pipe"
cat "$d/pipe" >"$d/from-pipe.csv" &
reader=$!
run impact --duration 20 --csv "$d/pipe"
expect_status 0 "impact --csv to a FIFO"
wait "$reader"
checks=$((checks + 1))
[ -p "$d/pipe" ] || fail "the FIFO was replaced"
checks=$((checks + 1))
head -1 "$d/from-pipe.csv" | grep -q '^time_s,' || fail "the FIFO's reader got no CSV"
rm -f "$d/pipe"

# ---- sweep --analyse / --accept -o FILE: the same rules ----
run sweep --vary backset=0.03:0.05:2 --torso both -o "$d/study.csv"
expect_status 0 "a small study"
run sweep --analyse "$d/study.csv" -o "$d/an.csv"
expect_status 0 "--analyse -o"
checks=$((checks + 1))
head -1 "$d/an.csv" | grep -q '^# torsolab sweep --analyse' || fail "--analyse -o wrote no report"
checks=$((checks + 1))
[ -s "$TMPD/out" ] && fail "--analyse -o also printed to standard output"
run sweep --analyse "$d/study.csv" -o "$d/an.csv"
expect_status 73 "--analyse -o onto an existing file"
run sweep --accept "$d/study.csv" -o "$d/acc.csv"
expect_status 0 "--accept -o"
checks=$((checks + 1))
grep -q '^# accepted: ' "$d/acc.csv" || fail "--accept -o wrote no report"
run sweep --analyse "$d/study.csv" -o /dev/full
expect_status 73 "--analyse -o /dev/full"
expect_stderr_line "/dev/full: write failed" "--analyse -o /dev/full: its message"
expect_no_temporary "$d" "sweep reports"

finish
