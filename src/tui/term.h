/*
 * term.h - the terminal: taking it over, giving it back, signals, colours.
 *
 * This is the one file of the application that knows how the terminal is
 * put into and out of curses mode; every other module draws with plain
 * ncurses calls on stdscr.  The rules it enforces (those of a full-screen
 * program that must never leave the terminal broken; doc/design.md, "The
 * application"):
 *
 *  - one idempotent restore function, tui_term_restore(), registered with
 *    atexit() before the terminal is touched; it ends curses, puts back the
 *    termios state saved before curses started, and gives stderr back;
 *  - while curses owns the screen, file descriptor 2 points at an unlinked
 *    temporary file, so nothing (not even a library's diagnostic) can print
 *    over the screen; what was written there is copied to the real stderr
 *    after the restore;
 *  - the signals that would end the process without cleanup (SIGINT,
 *    SIGTERM, SIGHUP, SIGQUIT from Ctrl-\, SIGUSR1, SIGUSR2, SIGALRM,
 *    SIGVTALRM, SIGPROF, SIGXCPU) only set a flag (tui_term_signal() reads
 *    it); the loop saves the edits and calls tui_term_exit_signal();
 *  - SIGPIPE is ignored: a write to a closed pipe fails with EPIPE instead;
 *  - fatal signals (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) restore the
 *    terminal with async-signal-safe calls only (write of the terminfo
 *    strings captured at start, tcsetattr, dup2) and re-raise, so cores and
 *    sanitizers still work.
 *  - SIGWINCH is left to ncurses, which turns it into KEY_RESIZE.
 *
 * Colour is used when the terminal has it and NO_COLOR is unset or empty
 * (https://no-color.org); without colour every role falls back to bold,
 * reverse, underline or dim so the screen stays readable.
 */
#ifndef TL_TUI_TERM_H
#define TL_TUI_TERM_H

#include <curses.h>
#include <stdio.h>
#include "../core/status.h"

/* What a piece of text is: mapped to a colour pair or a monochrome attribute. */
typedef enum tui_role {
	TUI_R_PLAIN,
	TUI_R_TITLE,       /* the title bar */
	TUI_R_HEADER,      /* table headers */
	TUI_R_SELECT,      /* the selected cell / row */
	TUI_R_CURSOR_ROW,  /* the rest of the selected row */
	TUI_R_ERROR,       /* error messages, unstable modes */
	TUI_R_WARN,        /* warnings, stale results, unsaved */
	TUI_R_GOOD,        /* small errors against the target */
	TUI_R_DIM,         /* secondary text */
	TUI_R_KEY,         /* key names in the status line and help */
	TUI_R_STATUS,      /* the status line background */
	TUI_R_INPUT,       /* a field being typed */
	TUI_R_AXIS,        /* plot axes, tick labels */
	TUI_R_MARKER,      /* plot marker lines (targets) */
	TUI_R_SERIES,      /* + colour index 0..TL_FIG_NCOLORS (the last: muted) */
	TUI_R_COUNT = TUI_R_SERIES + 9
} tui_role;

/*
 * Register the restore with atexit (once), save the termios state, redirect
 * stderr, install the signal handlers, and start curses (newterm on
 * stdin/stdout: cbreak, noecho, keypad, no cursor).  A terminal curses
 * cannot use (an unknown TERM) or one without cursor addressing (terminfo
 * cup: TERM=dumb, where only the last line would show) is refused.  On
 * failure the terminal is left as it was and err says why.
 */
tl_status tui_term_start(tl_error *err);

/* The same on other streams (the benchmark draws into /dev/null). */
tl_status tui_term_start_on(FILE *out, FILE *in, tl_error *err);

/* Give the terminal back (safe to call any number of times, and before start). */
void tui_term_restore(void);

/* The attribute for a role (colour pair or monochrome fallback). */
attr_t tui_attr(tui_role role);

/*
 * Colours of the plot series: rgb[0..n-2] the figure palette, rgb[n-1] the
 * muted colour, each matched to the nearest ANSI colour.  After start.
 */
void tui_term_series_colours(const unsigned *rgb, int n);

/* 1 when colours are in use. */
int tui_term_has_colour(void);

/* 1 when the locale's character set is UTF-8 (braille plots, symbols). */
int tui_term_utf8(void);

/* The pending termination signal (SIGINT, SIGTERM, SIGQUIT, ...: see above) or 0. */
int tui_term_signal(void);

/*
 * After tui_term_restore: end the process with the default action of sig
 * (so the parent sees "killed by SIGTERM"), exit(128 + sig) if that returns.
 */
void tui_term_exit_signal(int sig) __attribute__((noreturn));

/* Name of a signal for messages ("SIGTERM"). */
const char *tui_signal_name(int sig);

#endif
