#!/bin/sh
# capture.sh OUT [ARGS...] - the application's screen as text, for the README:
# starts `torsolab ARGS` in a detached 100x32 tmux session, waits for the
# status line, captures the pane into OUT and quits.  Run by `make figures`.
# With CAPTURE_KEYS (tmux key names, blank-separated) those keys are sent
# first, and with CAPTURE_WAIT the capture waits (up to 60 s) for that text.
: "${TORSOLAB:?TORSOLAB must point to the torsolab binary}"
out=$1
shift
command -v tmux >/dev/null 2>&1 || { echo "capture.sh: tmux not found: $out not made" >&2; exit 0; }
home=$(mktemp -d "${TMPDIR:-/tmp}/torsolab-capture.XXXXXX")
sock="$home/tmux.sock"
trap 'tmux -S "$sock" kill-server 2>/dev/null; rm -rf "$home"' EXIT
tmux -S "$sock" new-session -d -x 100 -y 32 \
	"env HOME='$home' XDG_STATE_HOME='$home/state' TERM=xterm-256color LANG=C.UTF-8 '$TORSOLAB' $*"
i=0
while [ $i -lt 50 ]; do
	tmux -S "$sock" capture-pane -p >"$home/screen" 2>/dev/null
	grep -q 'q quit' "$home/screen" && break
	sleep 0.1
	i=$((i + 1))
done
if [ -n "${CAPTURE_KEYS:-}" ]; then
	# shellcheck disable=SC2086 # one key name a word
	tmux -S "$sock" send-keys $CAPTURE_KEYS
	i=0
	while [ -n "${CAPTURE_WAIT:-}" ] && [ $i -lt 600 ]; do
		tmux -S "$sock" capture-pane -p >"$home/screen" 2>/dev/null
		grep -qF -- "$CAPTURE_WAIT" "$home/screen" && break
		sleep 0.1
		i=$((i + 1))
	done
fi
sleep 0.3
tmux -S "$sock" capture-pane -p >"$out"
[ -n "${CAPTURE_KEYS:-}" ] && tmux -S "$sock" send-keys Escape
tmux -S "$sock" send-keys q
