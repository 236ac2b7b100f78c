/*
 * tui.c - starting the application (tui.h): the locale, the model, the
 * recovery file left by an interrupted session, the terminal, the loop.
 */
#include "config.h"
#include "tui.h"
#include "actions.h"
#include "app.h"
#include "files.h"
#include "loop.h"
#include "../core/fileio.h"
#include "../plot/canvas.h"
#include "../plot/figure.h"

#include <locale.h>
#include <stdio.h>
#include <string.h>

void
tui_print_keys(FILE *fp, int man)
{
	tui_keys_print(fp, man);
}

/* A recovery file from an interrupted session: ask whether to load it. */
static void
offer_recovery(tui_app *app)
{
	char path[TL_PATH_MAX], origin[TL_PATH_MAX], when[64];
	static tl_model m;
	tl_error err;

	char lesson[TL_PATH_MAX];
	int task;

	if (tui_recovery_path(path, sizeof path) != 0 || !tl_file_exists(path))
		return;
	if (tui_recovery_read(path, &m, origin, sizeof origin, when, sizeof when, &err) != TL_OK) {
		tui_app_message(app, TUI_R_ERROR, "recovery file unreadable: %s", err.text);
		return;
	}
	if (tui_course_recovery_lesson(path, lesson, sizeof lesson, &task)) {
		tui_ask_question(app, TUI_ASK_RECOVER, path,
			"Your work in lesson %.200s (task %d) was kept when torsolab was interrupted "
			"(%s).  Go back to it?  y: load it  n: delete it  Esc: decide at the next start",
			tl_file_base_name(lesson), task, when[0] ? when : "an earlier session");
		return;
	}
	tui_ask_question(app, TUI_ASK_RECOVER, path,
		"Unsaved edits of %.200s were kept when torsolab was interrupted (%s). "
		"Load them?  y: load  n: delete them  Esc: decide at the next start",
		origin[0] ? origin : path, when[0] ? when : "an earlier session");
}

/* The application on a model (name) or a lesson (lesson, or the menu when menu is 1). */
static tl_status
run(const char *name, const char *lesson, int menu, tl_error *err)
{
	tui_app *app;
	tl_status st;

	setlocale(LC_ALL, "");
	setlocale(LC_NUMERIC, "C");   /* numbers are read and written with a '.' */
	app = tui_app_alloc();
	if (app == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	st = lesson ? tui_course_open(app, lesson, err) : tui_app_open(app, name, err);
	if (st != TL_OK) {
		tui_app_free(app);
		return st;
	}
	if (menu)
		tui_act_lessons(app, 0);
	if (tui_files_clean(app->model.path) > 0)
		tui_app_message(app, TUI_R_WARN, "removed the temporary files a killed save left");
	offer_recovery(app);
	if (tui_term_start(err) != TL_OK) {
		char why[TL_ERROR_MAX];
		snprintf(why, sizeof why, "%s", err->text);
		tui_app_free(app);
		return tl_error_set(err, TL_ERR_UNAVAILABLE, "%s; %s", why,
				    lesson || menu ? "'torsolab lesson N --print' prints a lesson without it"
						   : "'torsolab modes' prints the modes without it");
	}
	app->utf8 = tui_term_utf8();
	app->text_mode = app->utf8 ? TL_TEXT_BRAILLE : TL_TEXT_ASCII;
	tui_term_series_colours(tl_fig_palette, TL_FIG_NCOLORS + 1);
	tui_loop_run(app);
	tui_term_restore();
	tui_app_free(app);
	return TL_OK;
}

tl_status
tui_main(const char *name, tl_error *err)
{
	return run(name, NULL, 0, err);
}

tl_status
tui_main_lesson(const char *path, tl_error *err)
{
	return path ? run(NULL, path, 0, err) : run(NULL, NULL, 1, err);
}
