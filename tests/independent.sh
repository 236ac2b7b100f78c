#!/bin/sh
# independent.sh - `torsolab modes --csv` against an independent Python/numpy
# implementation of the same physics, on the shipped model and 40 random
# valid models, and on three vertebra-by-vertebra chains of 64 segments
# (the most a model may have), and lesson 13's damping numbers
# (independent_damping.py; skipped, status 77, when numpy is not installed).
: "${TORSOLAB:?}"
PY=${PYTHON3:-python3}
if ! "$PY" -c 'import numpy' 2>/dev/null; then
	echo "numpy not available for $PY: skipped (install python3-numpy)"
	exit 77
fi
"$PY" "${top_srcdir:-.}/tests/independent_modes.py" "$TORSOLAB" 40 20261214 || exit 1
"$PY" "${top_srcdir:-.}/tests/independent_modes.py" "$TORSOLAB" --chain 64 3 64 || exit 1
# lesson 13's modal damping matrix, complex modes and Rayleigh fit
exec "$PY" "${top_srcdir:-.}/tests/independent_damping.py" "$TORSOLAB" \
	"${top_srcdir:-.}/lessons/13-classical-damping.txt"
