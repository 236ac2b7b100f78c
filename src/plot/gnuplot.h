/*
 * gnuplot.h - figures (figure.h) as a gnuplot script plus a data file, and
 * running gnuplot on them for PNG (pngcairo), SVG, PDF (pdfcairo), animated
 * GIF, or a window.
 *
 * Safety.  gnuplot is a programming language with `system()`, backquote
 * substitution and `@` macros, and figure text comes from user files.  So:
 *   - every text in the script is a gnuplot string expression written by
 *     tl_gp_quote: single-quoted literals with each ' of the text joined
 *     between them as "'" ('it' . "'" . 's'; gnuplot 5.4 misreads a doubled
 *     '' after the opening quote or after another '', so "2'' foam" cannot
 *     be one literal), line breaks and other control characters become
 *     spaces, invalid UTF-8 becomes '?', and as a second wall backquotes
 *     become ' and @ becomes "(at)" (gnuplot 5 performs neither
 *     substitution inside single quotes, and "'" holds neither; the tests
 *     check it), so no text can end a string or reach the command line;
 *   - the script names its files by fixed bare names (FIGURE.dat, the output
 *     FIGURE.png) and gnuplot runs with its working directory there; the
 *     user's output path never enters the script: the finished file is moved
 *     (core/fileio.h tl_file_move: rename or link, or an atomic copy across
 *     file systems) to it;
 *   - gnuplot is started with fork and execv of the program found in PATH
 *     (or $TORSOLAB_GNUPLOT), never through a shell; its stdin is /dev/null
 *     and its stderr goes to a file whose first lines are reported when it
 *     fails;
 *   - temporary files live in a mkdtemp directory ($TMPDIR or /tmp,
 *     "torsolab-plot-XXXXXX") that is emptied and removed afterwards, on
 *     success and on every error.
 * The terminal is set noenhanced, so ^ _ { } @ in labels are literal.
 *
 * Sizes are in pixels; PDF converts them at TL_GP_PDF_PX_PER_INCH.
 * Nothing here prints: errors come back in tl_error, and TL_ERR_UNAVAILABLE
 * means gnuplot (or a display, or a window terminal) is missing or gnuplot
 * failed.  The TUI can start a job and poll it without blocking.
 */
#ifndef TL_GNUPLOT_H
#define TL_GNUPLOT_H

#include <stddef.h>
#include <sys/types.h>
#include "figure.h"
#include "../core/status.h"

typedef enum tl_gp_format {
	TL_GP_PNG,     /* pngcairo */
	TL_GP_SVG,     /* svg (fixed size: width/height attributes) */
	TL_GP_PDF,     /* pdfcairo */
	TL_GP_GIF,     /* gif animate (every frame of the figure) */
	TL_GP_WINDOW   /* qt, wxt or x11, whichever this gnuplot has; needs DISPLAY */
} tl_gp_format;

#define TL_GP_DEFAULT_WIDTH 900       /* pixels */
#define TL_GP_DEFAULT_HEIGHT 600
#define TL_GP_MIN_SIZE 100
#define TL_GP_MAX_SIZE 10000
#define TL_GP_PDF_PX_PER_INCH 96.0    /* CSS reference pixel */
#define TL_GP_EXIT_NO_WINDOW 3        /* the script's exit status when no window terminal */
#define TL_GP_ERR_LINES 3             /* lines of gnuplot's stderr reported on failure */
#define TL_GP_PATH_MAX 4096

typedef struct tl_gp_opts {
	tl_gp_format format;
	int width, height;   /* pixels */
	int overwrite;       /* 1: the output file may replace an existing one */
} tl_gp_opts;

/* The environment variable naming the gnuplot program to run. */
#define TL_GP_ENV "TORSOLAB_GNUPLOT"

/* Format of a file name from its extension (.png .svg .pdf .gif, any case); 0 or -1. */
int tl_gp_format_from_path(const char *path, tl_gp_format *fmt);

/* The extension of a format ("png"; "" for the window). */
const char *tl_gp_extension(tl_gp_format fmt);

/*
 * text as a gnuplot string expression, into dst (always NUL-terminated when
 * size > 0): one single-quoted literal, or several joined by . with "'"
 * for each ' of the text ("it's" -> 'it' . "'" . 's').  Usable wherever
 * gnuplot takes a string (titles, labels, plot titles, assignments).
 * Returns the length the whole expression needs, like snprintf; when it
 * does not fit, dst holds the empty literal ''.
 */
size_t tl_gp_quote(char *dst, size_t size, const char *text);


/*
 * The height (pixels) for a figure `width` pixels wide whose panels are all
 * equal-aspect (shapes): gnuplot keeps such a panel's aspect and centres it
 * in its cell, so a cell taller than the shape leaves empty bands above and
 * below.  Returns the height the panels' aspect needs (titles, the note and
 * a legend below included), at most `height`; `height` itself when a panel
 * is not equal-aspect.
 */
int tl_gp_fit_height(const tl_figure *fig, int width, int height);

/*
 * The pixel size to render fig at when the user names none: the one its
 * builder laid it out for (tl_figure.px_width, px_height), else
 * TL_GP_DEFAULT_WIDTH x TL_GP_DEFAULT_HEIGHT.
 */
void tl_gp_size(const tl_figure *fig, int *width, int *height);

/*
 * Write the script DIR/NAME.gp and the data DIR/NAME.dat for fig; the script
 * reads NAME.dat and writes NAME.EXT (format o->format) in its working
 * directory.  NAME must be a plain file name ([A-Za-z0-9._-]).  When
 * overwrite is 0, existing files are not replaced (TL_ERR_IO, "exists").
 * The paths written go to script_path and data_path (size bytes each; either
 * may be NULL).
 */
tl_status tl_gp_write(const tl_figure *fig, const tl_gp_opts *o, const char *dir,
		      const char *name, int overwrite, char *script_path, char *data_path,
		      size_t size, tl_error *err);

/*
 * Find the gnuplot program: $TORSOLAB_GNUPLOT (a path, or a name looked up
 * in PATH) or "gnuplot" in PATH.  Errors: TL_ERR_UNAVAILABLE, "gnuplot not
 * found (install the Debian package gnuplot-nox, or set TORSOLAB_GNUPLOT)".
 */
tl_status tl_gp_find(char *path, size_t size, tl_error *err);

/* A running gnuplot (opaque). */
typedef struct tl_gp_job tl_gp_job;

/*
 * Start gnuplot on fig: check the figure, find gnuplot, check the display
 * for a window, create the temporary directory and files, fork and exec.
 * out_path is where the finished file goes (ignored for the window), by
 * tl_file_move's rules: unless o->overwrite a taken name is refused, here
 * before gnuplot runs and again when the file is moved; a symlink is
 * replaced, never written through.  On failure returns NULL with err set, and nothing is left behind.
 */
tl_gp_job *tl_gp_start(const tl_figure *fig, const tl_gp_opts *o, const char *out_path,
		       tl_error *err);

/* 1 when the job's gnuplot has exited (never blocks), else 0. */
int tl_gp_poll(tl_gp_job *job);

/* Its process id (for a caller that wants to stop it: kill, then finish). */
pid_t tl_gp_pid(const tl_gp_job *job);

/*
 * Wait for gnuplot, check its exit status, move the output to out_path,
 * remove the temporary files and free the job.  Errors: TL_ERR_UNAVAILABLE
 * (gnuplot failed: "gnuplot failed (exit N): <its first error lines>", or no
 * window terminal), TL_ERR_IO (the output cannot be written to out_path).
 * NULL is a no-op returning TL_OK.
 */
tl_status tl_gp_finish(tl_gp_job *job, tl_error *err);

/* tl_gp_start then tl_gp_finish. */
tl_status tl_gp_render(const tl_figure *fig, const tl_gp_opts *o, const char *out_path,
		       tl_error *err);

#endif
