/*
 * figjob.c - figures sent to gnuplot from the screen (figjob.h).
 */
#include "config.h"
#include "figjob.h"
#include "app.h"
#include "../core/fileio.h"
#include "../plot/gnuplot.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Numbered names tried before giving up on a directory. */
#define MAX_NUMBERED 999

struct tui_figjobs {
	struct {
		tl_gp_job *job;
		tl_figure *fig;
		int window;
		char stem[64];
		char dest[TL_PATH_MAX];
		char note[TL_ERROR_MAX];   /* said with its end ("" for none) */
	} j[TUI_MAX_FIGJOBS];
};

static struct tui_figjobs *
jobs_of(tui_app *app)
{
	if (app->figjobs == NULL)
		app->figjobs = calloc(1, sizeof *app->figjobs);
	return app->figjobs;
}

/* 1 when a job of J that has not finished writes to path (its file may not exist yet). */
static int
in_flight(const struct tui_figjobs *J, const char *path)
{
	char cwd[TL_PATH_MAX], abs[TL_PATH_MAX];
	int len;

	if (strncmp(path, "./", 2) == 0 && getcwd(cwd, sizeof cwd) != NULL &&
	    (len = snprintf(abs, sizeof abs, "%s/%s", cwd, path + 2)) > 0 &&
	    (size_t)len < sizeof abs)
		path = abs;
	for (int k = 0; k < TUI_MAX_FIGJOBS; k++)
		if (J->j[k].job != NULL && !J->j[k].window && strcmp(J->j[k].dest, path) == 0)
			return 1;
	return 0;
}

/*
 * The first torsolab-STEM[-N].png that does not exist and that no running
 * job is about to write, in the current directory or $TMPDIR.
 */
static int
png_path(const struct tui_figjobs *J, const char *stem, char *out, size_t size)
{
	const char *tmp = getenv("TMPDIR");
	const char *dirs[2] = { ".", tmp && tmp[0] == '/' ? tmp : "/tmp" };

	for (int d = 0; d < 2; d++) {
		if (access(dirs[d], W_OK) != 0)
			continue;
		for (int n = 1; n <= MAX_NUMBERED; n++) {
			char name[TL_PATH_MAX];
			if (n == 1)
				snprintf(name, sizeof name, "%s/torsolab-%s.png", dirs[d], stem);
			else
				snprintf(name, sizeof name, "%s/torsolab-%s-%d.png", dirs[d], stem, n);
			if (!tl_file_exists(name) && !in_flight(J, name)) {
				if (d == 0) {
					char cwd[TL_PATH_MAX];
					int len;
					if (getcwd(cwd, sizeof cwd) != NULL &&
					    (len = snprintf(out, size, "%s/%s", cwd, name + 2)) > 0 &&
					    (size_t)len < size)
						return 0;   /* the absolute path, for the message */
				}
				snprintf(out, size, "%s", name);
				return 0;
			}
		}
	}
	return -1;
}

/* Start job slot k on its figure, as a window or a PNG. */
static tl_status
start(tui_app *app, int k, int window, tl_error *err)
{
	struct tui_figjobs *J = app->figjobs;
	tl_gp_opts o = { window ? TL_GP_WINDOW : TL_GP_PNG, 0, 0, 0 };

	/* the size its builder laid it out for: the picture `torsolab plot` draws */
	tl_gp_size(J->j[k].fig, &o.width, &o.height);

	J->j[k].window = window;
	J->j[k].dest[0] = '\0';
	if (!window && png_path(J, J->j[k].stem, J->j[k].dest, sizeof J->j[k].dest) != 0)
		return tl_error_set(err, TL_ERR_IO, "no writable directory for the PNG");
	J->j[k].job = tl_gp_start(J->j[k].fig, &o, window ? NULL : J->j[k].dest, err);
	return J->j[k].job ? TL_OK : err->status;
}

static void
release(struct tui_figjobs *J, int k)
{
	tl_figure_free(J->j[k].fig);
	J->j[k].fig = NULL;
	J->j[k].job = NULL;
}

void
tui_figjob_send(tui_app *app, tl_figure *fig, const char *stem)
{
	tui_figjob_send_note(app, fig, stem, NULL);
}

void
tui_figjob_send_note(tui_app *app, tl_figure *fig, const char *stem, const char *note)
{
	struct tui_figjobs *J = jobs_of(app);
	const char *disp = getenv("DISPLAY");
	int window = disp && disp[0], k;
	tl_error err;

	if (J == NULL) {
		tl_figure_free(fig);
		tui_app_message(app, TUI_R_ERROR, "out of memory");
		return;
	}
	for (k = 0; k < TUI_MAX_FIGJOBS && J->j[k].fig; k++)
		;
	if (k == TUI_MAX_FIGJOBS) {
		tl_figure_free(fig);
		tui_app_message(app, TUI_R_WARN, "%d figures are still with gnuplot: close one first",
				TUI_MAX_FIGJOBS);
		return;
	}
	J->j[k].fig = fig;
	snprintf(J->j[k].stem, sizeof J->j[k].stem, "%s", stem);
	snprintf(J->j[k].note, sizeof J->j[k].note, "%s", note ? note : "");
	if (start(app, k, window, &err) != TL_OK && window) {
		/* no display after all: a file */
		window = 0;
		start(app, k, 0, &err);
	}
	if (J->j[k].job == NULL) {
		tui_app_message(app, TUI_R_ERROR, "gnuplot: %s", err.text);
		release(J, k);
		return;
	}
	if (window)
		tui_app_message(app, TUI_R_PLAIN, "gnuplot window opened (close it when done)");
	else
		tui_app_message(app, TUI_R_PLAIN, "gnuplot is writing %s ...", J->j[k].dest);
}

unsigned
tui_figjob_poll(tui_app *app)
{
	struct tui_figjobs *J = app->figjobs;
	char written[TL_ERROR_MAX] = "";
	unsigned r = 0;

	if (J == NULL)
		return 0;
	for (int k = 0; k < TUI_MAX_FIGJOBS; k++) {
		tl_error err;
		if (J->j[k].job == NULL || !tl_gp_poll(J->j[k].job))
			continue;
		r = TUI_REDRAW;
		if (tl_gp_finish(J->j[k].job, &err) == TL_OK) {
			J->j[k].job = NULL;
			if (J->j[k].window) {
				tui_app_message(app, TUI_R_PLAIN, "gnuplot window closed%s%s",
						J->j[k].note[0] ? "; " : "", J->j[k].note);
			} else {
				/* several finished in this turn: name them all */
				size_t n = strlen(written);
				snprintf(written + n, sizeof written - n, "%s%s", n ? ", " : "",
					 J->j[k].dest);
				tui_app_message(app, J->j[k].note[0] ? TUI_R_WARN : TUI_R_GOOD,
						"figure%s written: %s%s%s",
						strchr(written, ',') ? "s" : "", written,
						J->j[k].note[0] ? "; " : "", J->j[k].note);
			}
			release(J, k);
			continue;
		}
		J->j[k].job = NULL;
		if (J->j[k].window && start(app, k, 0, &err) == TL_OK) {
			/* gnuplot has no window terminal here: the PNG instead */
			tui_app_message(app, TUI_R_PLAIN, "no gnuplot window; writing %s ...",
					J->j[k].dest);
			continue;
		}
		tui_app_message(app, TUI_R_ERROR, "gnuplot: %s", err.text);
		release(J, k);
	}
	return r;
}

void
tui_figjob_end_all(tui_app *app)
{
	struct tui_figjobs *J = app->figjobs;

	if (J == NULL)
		return;
	for (int k = 0; k < TUI_MAX_FIGJOBS; k++) {
		tl_error err;
		if (J->j[k].job == NULL) {
			release(J, k);
			continue;
		}
		if (J->j[k].window)
			kill(tl_gp_pid(J->j[k].job), SIGTERM);   /* close it: we are leaving */
		tl_gp_finish(J->j[k].job, &err);
		release(J, k);
	}
	free(J);
	app->figjobs = NULL;
}
