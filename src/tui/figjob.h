/*
 * figjob.h - figures sent from the screen to gnuplot, without waiting.
 *
 * A figure (figure.h) goes to a gnuplot window when a display exists
 * (DISPLAY set), else to a PNG file in the current directory,
 * torsolab-STEM.png (or -2, -3, ...: an existing file is never replaced;
 * $TMPDIR or /tmp when the current directory cannot be written), whose path
 * the status line shows.  A window that cannot open (gnuplot without a
 * window terminal) falls back to the PNG.  gnuplot runs as a child process
 * (gnuplot.h: fork and exec, its output to /dev/null and a file, never to
 * the terminal); the loop polls the jobs every turn and reports when one
 * ends.  Windows still open when the application quits are closed.
 * A missing gnuplot is a message in the status line, nothing more.
 */
#ifndef TL_TUI_FIGJOB_H
#define TL_TUI_FIGJOB_H

#include "../core/status.h"
#include "../plot/figure.h"

struct tui_app;

#define TUI_MAX_FIGJOBS 4

/* Send fig (taken over: freed when the job ends) under the file stem `stem`. */
void tui_figjob_send(struct tui_app *app, tl_figure *fig, const char *stem);

/* The same, with a note said beside the file's path when the job ends (NULL: none). */
void tui_figjob_send_note(struct tui_app *app, tl_figure *fig, const char *stem,
			  const char *note);

/* Poll the running jobs; returns TUI_REDRAW when one ended (its message set). */
unsigned tui_figjob_poll(struct tui_app *app);

/* End every job (close windows, finish files); at quit. */
void tui_figjob_end_all(struct tui_app *app);

#endif
