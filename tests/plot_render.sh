#!/bin/sh
# plot_render.sh - `torsolab plot` through the real gnuplot (skipped, exit 77,
# without one): PNG, SVG, PDF and GIF files valid and of the size asked, a
# model whose name and targets are hostile gnuplot text gives a figure and
# runs nothing, --script output runs in gnuplot, temporary files go away.
set -u
: "${TORSOLAB:?}" "${top_srcdir:?}" "${TORSOLAB_DATADIR:?}"

unset TORSOLAB_GNUPLOT DISPLAY
command -v gnuplot > /dev/null 2>&1 || { echo "plot_render.sh: no gnuplot, skipped"; exit 77; }

fails=0
checks=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
ok() { checks=$((checks + 1)); }
run() {  # run DESCRIPTION COMMAND...: must exit 0
	what=$1; shift
	"$@" > out.txt 2> err.txt
	got=$?
	ok
	[ "$got" = 0 ] || fail "$what: exit $got; stderr: $(cat err.txt)"
}
# bytes N..N+3 of a file as a big-endian number
be32() { od -An -tu1 -j "$2" -N4 "$1" | awk '{ print (($1 * 256 + $2) * 256 + $3) * 256 + $4 }'; }
# bytes N..N+1 as a little-endian number
le16() { od -An -tu1 -j "$2" -N2 "$1" | awk '{ print $1 + 256 * $2 }'; }
png_is() {  # png_is FILE W H
	ok; [ "$(od -An -tx1 -N8 "$1" | tr -d ' \n')" = 89504e470d0a1a0a ] || { fail "$1: not a PNG"; return; }
	ok; [ "$(od -An -c -j12 -N4 "$1" | tr -d ' \n')" = IHDR ] || fail "$1: no IHDR"
	ok; [ "$(be32 "$1" 16)x$(be32 "$1" 20)" = "$2x$3" ] ||
		fail "$1: PNG $(be32 "$1" 16)x$(be32 "$1" 20), expected $2x$3"
}
svg_is() {  # svg_is FILE W H
	ok; head -1 "$1" | grep -q '^<?xml version="1.0"' || fail "$1: no XML declaration"
	tag=$(tr '\n' ' ' < "$1" | sed -n 's/.*\(<svg [^>]*>\).*/\1/p')
	ok; echo "$tag" | grep -q " width=\"$2\"" || fail "$1: svg width is not $2: $tag"
	ok; echo "$tag" | grep -q " height=\"$3\"" || fail "$1: svg height is not $3: $tag"
	ok; tail -c 200 "$1" | grep -q '</svg>' || fail "$1: svg not closed"
}

work=$(mktemp -d "${TMPDIR:-/tmp}/torsolab-plot-render.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
mkdir tmp
TMPDIR=$work/tmp
export TMPDIR

run "modes png" "$TORSOLAB" plot modes -o modes.png --size 900x640
png_is modes.png 900 640
run "modes default size" "$TORSOLAB" plot modes -o modes2.png
# default height: from the shapes' aspect, under 640 (no empty band under the title)
h=$(be32 modes2.png 20)
ok; [ "$h" -ge 400 ] && [ "$h" -lt 640 ] || fail "modes: default height $h, expected 400..639"
run "frf svg" "$TORSOLAB" plot frf -o frf.svg --size 800x700 --phase
svg_is frf.svg 800 700
run "frf pdf" "$TORSOLAB" plot frf -o frf.pdf --size 960x720 --log x
ok; [ "$(head -c 5 frf.pdf)" = "%PDF-" ] || fail "frf.pdf: no %PDF header"
ok; grep -aq '/MediaBox \[ 0 0 720 540 \]' frf.pdf || fail "frf.pdf: page not 720 x 540 pt (960 x 720 px at 96/in)"
ok; tail -c 16 frf.pdf | grep -aq '%%EOF' || fail "frf.pdf: no %%EOF"
run "modes animation" "$TORSOLAB" plot modes --animate --frames 12 -o modes.gif --size 600x400
ok; [ "$(head -c 6 modes.gif)" = GIF89a ] || fail "modes.gif: not a GIF89a"
ok; [ "$(le16 modes.gif 6)x$(le16 modes.gif 8)" = 600x400 ] ||
	fail "modes.gif: $(le16 modes.gif 6)x$(le16 modes.gif 8), expected 600x400"

awk -v k=1 -v name=flexible -f "$top_srcdir/tests/plot_gen.awk" > flexible.csv
awk -v k=1.345 -v name=rigid -f "$top_srcdir/tests/plot_gen.awk" > rigid.csv
run "impact png" "$TORSOLAB" plot impact --data flexible.csv --data rigid.csv -o impact.png \
	--size 1200x700
png_is impact.png 1200 700
run "impact stick figure" "$TORSOLAB" plot impact --data flexible.csv --data rigid.csv \
	--animate -o stick.gif --frame-step 20
ok; [ "$(head -c 6 stick.gif)" = GIF89a ] || fail "stick.gif: not a GIF89a"
# without --data: the runs of the flexible and the rigid torso themselves
run "impact runs, png" "$TORSOLAB" plot impact -o runs.png
png_is runs.png 1300 760
run "impact runs, png --size" "$TORSOLAB" plot impact -o runs2.png --size 1000x620 --duration 200
png_is runs2.png 1000 620
run "impact runs, one panel" "$TORSOLAB" plot impact -o runs3.png --panels 14a
png_is runs3.png 900 340
run "impact run, stick figure" "$TORSOLAB" plot impact --animate --torso rigid -o run.gif \
	--frame-step 25 --size 500x560
ok; [ "$(head -c 6 run.gif)" = GIF89a ] || fail "run.gif: not a GIF89a"
ok; [ "$(le16 run.gif 6)x$(le16 run.gif 8)" = 500x560 ] ||
	fail "run.gif: $(le16 run.gif 6)x$(le16 run.gif 8), expected 500x560"

# --script output runs as it is, in its directory
mkdir scripts
run "--script with -o" "$TORSOLAB" plot frf --script scripts -o frf2.png --size 640x480
png_is frf2.png 640 480
ok; (cd scripts && gnuplot torsolab-frf.gp 2> ../gp.err) || fail "gnuplot on the written script: $(cat gp.err)"
png_is scripts/torsolab-frf.png 640 480

# a hostile model: name and targets are gnuplot code (INI escapes: \" \\ \n)
cat > evil-names.txt <<'EOF'
name = "Model 'x' `touch %%WORK%%/PWNED4` system(\"touch %%WORK%%/PWNED5\") \n\"; system(\"touch %%WORK%%/PWNED6\"); \" @m back\\slash\\"
name = "Evil 'q' \"dq\" `touch %%WORK%%/PWNED1` system(\"touch %%WORK%%/PWNED2\") '.system('touch %%WORK%%/PWNED3').' @mac \\"
EOF
sed "s|%%WORK%%|$work|g" evil-names.txt > names.txt
awk 'NR == FNR { line[NR] = $0; next } /^name = / && !done { print line[1]; done = 1; next } { print }' \
	names.txt "$TORSOLAB_DATADIR/models/seated-torso.ini" > evil.ini
awk 'NR == FNR { line[NR] = $0; next } /^name = / && !done { print line[2]; done = 1; next } { print }' \
	names.txt "$TORSOLAB_DATADIR/targets/kitazaki-griffin-1998.ini" > kitazaki-griffin-1998.ini
ok; grep -q 'PWNED4' evil.ini && grep -q 'PWNED1' kitazaki-griffin-1998.ini || fail "hostile files not made"
run "hostile modes text" "$TORSOLAB" plot modes -m ./evil.ini --ascii
ok; grep -q "Model 'x'" out.txt || fail "hostile name not in the text title"
run "hostile modes png" "$TORSOLAB" plot modes -m ./evil.ini -o evil-modes.png
# default width: 300 px per mode panel (one per oscillatory mode), at least 600
npanels=$("$TORSOLAB" modes --csv -m ./evil.ini | tail -n +2 | wc -l)
width=$((npanels * 300 > 600 ? npanels * 300 : 600))
ok; [ "$(be32 evil-modes.png 16)" = "$width" ] && [ "$(be32 evil-modes.png 20)" -le 640 ] ||
	fail "evil-modes.png: PNG $(be32 evil-modes.png 16)x$(be32 evil-modes.png 20), expected ${width}x640 at most"
run "hostile frf svg" "$TORSOLAB" plot frf -m ./evil.ini -o evil-frf.svg
svg_is evil-frf.svg 900 900
ok; grep -q 'PWNED4' evil-frf.svg || fail "the hostile name is not shown in the svg"
run "hostile pdf" "$TORSOLAB" plot frf -m ./evil.ini -o evil.pdf
run "hostile animation" "$TORSOLAB" plot modes -m ./evil.ini --animate --frames 4 -o evil.gif
run "hostile --script" "$TORSOLAB" plot frf -m ./evil.ini --script scripts --force
ok; (cd scripts && gnuplot torsolab-frf.gp 2> ../gp.err) || fail "gnuplot on the hostile script: $(cat gp.err)"
for k in 1 2 3 4 5 6; do
	ok; [ -e "$work/PWNED$k" ] && fail "hostile text ran: PWNED$k was created"
done

# plot sweep --map: a grid's image and a scattered design's points, each with a colour box
"$TORSOLAB" sweep --vary backset --vary friction --levels 3 -j 1 -o map.csv 2> /dev/null
run "sweep map png" "$TORSOLAB" plot sweep map.csv --map --level 90 -o map.png
png_is map.png 900 720
"$TORSOLAB" sweep --design lhs -n 6 --vary backset --vary friction -j 1 -o lhs.csv 2> /dev/null
run "sweep scattered map svg" "$TORSOLAB" plot sweep lhs.csv --map -o lhs.svg --size 700x500
svg_is lhs.svg 700 500

ok; [ -z "$(ls -A tmp)" ] || fail "temporary files left: $(ls -A tmp)"
echo "plot_render.sh: $checks checks, $fails failed"
[ "$fails" -eq 0 ]
