# tmux.sh - helpers for the tests that drive the application in a real
# terminal (sourced after lib.sh).  A private tmux server (its own socket,
# no configuration file) runs a shell in one pane; the tests type into it
# with send-keys and read it with capture-pane, as a person would, and
# skip (77) when tmux is missing.
#
# The application runs on a temporary data directory holding the frozen
# test model (tests/data/tui-model.ini as models/seated-torso.ini) and the
# shipped targets, with HOME and XDG_STATE_HOME in the temporary directory.

# (configure's choice, else the PATH's: a TORSOLAB_TMUX that is no program,
# say a tmux session's socket from an older configure, is not a reason to skip)
TMUX_BIN=${TORSOLAB_TMUX:-}
[ -n "$TMUX_BIN" ] && [ -x "$TMUX_BIN" ] || TMUX_BIN=$(command -v tmux 2>/dev/null)
if [ -z "$TMUX_BIN" ] || [ ! -x "$TMUX_BIN" ]; then
	echo "tmux not found: terminal tests skipped"
	exit 77
fi
unset TMUX TMUX_PANE   # not nested in the tmux this may run under
SOCK="torsolab-test-$$"
trap 'tm kill-server 2>/dev/null; rm -rf "$TMPD"' EXIT

tm() {
	"$TMUX_BIN" -L "$SOCK" -f /dev/null "$@"
}

# the temporary data, home and state directories; MODEL is the test model
DATA="$TMPD/data"
mkdir -p "$DATA/models" "$DATA/targets" "$TMPD/home" "$TMPD/state"
cp "$top_srcdir/tests/data/tui-model.ini" "$DATA/models/seated-torso.ini"
cp "$top_srcdir"/data/targets/*.ini "$DATA/targets/"
for d in seats pulses; do
	[ -d "$top_srcdir/data/$d" ] && cp -r "$top_srcdir/data/$d" "$DATA/"
done
MODEL="$DATA/models/seated-torso.ini"
RECOVERY="$TMPD/state/torsolab/recovery.ini"

# start_pane WIDTH HEIGHT [ENV=VALUE...]: a shell in a WIDTH x HEIGHT pane
# (in a new server: the old one, if any, is stopped first)
start_pane() {
	if tm has-session 2>/dev/null; then
		tm kill-server
		sleep 0.5
	fi
	w=$1
	h=$2
	shift 2
	tm new-session -d -x "$w" -y "$h" \
		"env PS1='$ ' HOME='$TMPD/home' XDG_STATE_HOME='$TMPD/state' \
		TORSOLAB_DATADIR='$DATA' LANG=C.UTF-8 LC_ALL=C.UTF-8 $* sh" || {
		echo "FAIL: cannot start tmux"
		exit 1
	}
	wait_for '$' 5 || { echo "FAIL: no shell prompt in tmux"; exit 1; }
}

keys() {
	tm send-keys "$@"
}

# type the text literally (no key names)
type_text() {
	tm send-keys -l -- "$1"
}

# the pane's text, wrapped lines joined (the shell's messages may wrap)
screen() {
	tm capture-pane -p -J
}

# wait_for TEXT [SECONDS]: until the screen holds TEXT (0), or time out (1)
wait_for() {
	n=$(( ${2:-10} * 20 ))
	while [ "$n" -gt 0 ]; do
		screen >"$TMPD/screen" 2>/dev/null
		grep -qF -- "$1" "$TMPD/screen" && return 0
		sleep 0.05
		n=$((n - 1))
	done
	return 1
}

# wait_gone TEXT [SECONDS]
wait_gone() {
	n=$(( ${2:-10} * 20 ))
	while [ "$n" -gt 0 ]; do
		screen >"$TMPD/screen" 2>/dev/null
		grep -qF -- "$1" "$TMPD/screen" || return 0
		sleep 0.05
		n=$((n - 1))
	done
	return 1
}

# expect_screen TEXT DESCRIPTION: the screen comes to hold TEXT
expect_screen() {
	checks=$((checks + 1))
	wait_for "$1" "${3:-10}" || {
		fail "$2: the screen never showed '$1'; it shows:"
		sed 's/^/    | /' "$TMPD/screen"
	}
}

# expect_no_screen TEXT DESCRIPTION: TEXT leaves (or is not on) the screen
expect_no_screen() {
	checks=$((checks + 1))
	wait_gone "$1" 5 || {
		fail "$2: the screen still shows '$1':"
		sed 's/^/    | /' "$TMPD/screen"
	}
}

# the process id of the program running in the pane (the shell's child)
app_pid() {
	shell=$(tm display-message -p '#{pane_pid}')
	pgrep -P "$shell" | head -n 1
}

# start_app [ARGS]: run torsolab in the pane; its exit status is printed as rc=N
start_app() {
	keys "clear; '$TORSOLAB' $*; echo rc=\$?" Enter
}

# the shell is back and usable: a command runs, the terminal is in canonical
# mode with echo (what stty reports)
expect_usable_shell() {
	checks=$((checks + 1))
	keys "clear; echo ok-\$((6 * 7)); stty -a | tr ' ;' '\\n\\n' | grep -x -e icanon -e echo | tr '\\n' +; echo END" Enter
	wait_for "ok-42" 5 || { fail "$1: the shell does not run commands"; sed 's/^/    | /' "$TMPD/screen"; return; }
	wait_for "icanon+echo+END" 5 || { fail "$1: stty does not show icanon and echo"; sed 's/^/    | /' "$TMPD/screen"; }
}

# wait_file PATH [SECONDS]: until PATH exists and is not empty
wait_file() {
	n=$(( ${2:-10} * 20 ))
	while [ "$n" -gt 0 ]; do
		[ -s "$1" ] && return 0
		sleep 0.05
		n=$((n - 1))
	done
	return 1
}
