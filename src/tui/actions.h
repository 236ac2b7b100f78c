/*
 * actions.h - the key handlers the key table (keys.c) points to.  Each
 * changes the application state and returns what the loop must do
 * (TUI_REDRAW, TUI_RECOMPUTE, TUI_RESIZE, TUI_QUIT; keys.h); none draws.
 */
#ifndef TL_TUI_ACTIONS_H
#define TL_TUI_ACTIONS_H

#include "app.h"

/* moving */
unsigned tui_act_up(tui_app *app, int key);
unsigned tui_act_down(tui_app *app, int key);
unsigned tui_act_left(tui_app *app, int key);
unsigned tui_act_right(tui_app *app, int key);
unsigned tui_act_mode_next(tui_app *app, int key);
unsigned tui_act_mode_prev(tui_app *app, int key);

/* editing */
unsigned tui_act_nudge(tui_app *app, int key);
unsigned tui_act_value(tui_app *app, int key);
unsigned tui_act_lock(tui_app *app, int key);
unsigned tui_act_gravity(tui_app *app, int key);
unsigned tui_act_gravity_value(tui_app *app, int key);
unsigned tui_act_reset(tui_app *app, int key);
unsigned tui_act_undo(tui_app *app, int key);
unsigned tui_act_redo(tui_app *app, int key);

/* what is shown */
unsigned tui_act_channel(tui_app *app, int key);
unsigned tui_act_excitation(tui_app *app, int key);
unsigned tui_act_animate(tui_app *app, int key);
unsigned tui_act_chars(tui_app *app, int key);
unsigned tui_act_help(tui_app *app, int key);
unsigned tui_act_help_close(tui_app *app, int key);
unsigned tui_act_help_scroll(tui_app *app, int key);
unsigned tui_act_redraw(tui_app *app, int key);
unsigned tui_act_resize(tui_app *app, int key);

/* figures to gnuplot: the FRF and the mode shapes */
unsigned tui_act_gnuplot(tui_app *app, int key);

/* identification */
unsigned tui_act_ident(tui_app *app, int key);
unsigned tui_act_ident_accept(tui_app *app, int key);
unsigned tui_act_ident_reject(tui_app *app, int key);

/* rear impact */
unsigned tui_act_impact(tui_app *app, int key);
unsigned tui_act_impact_rerun(tui_app *app, int key);
unsigned tui_act_impact_gnuplot(tui_app *app, int key);
unsigned tui_act_impact_back(tui_app *app, int key);

/* the sweep screen (actions_sweep.c) */
unsigned tui_act_sweep(tui_app *app, int key);        /* w on the main or the seat screen */
unsigned tui_act_sweep_stop(tui_app *app, int key);
unsigned tui_act_sweep_again(tui_app *app, int key);
unsigned tui_act_sweep_points(tui_app *app, int key);
unsigned tui_act_sweep_page(tui_app *app, int key);
unsigned tui_act_sweep_modal(tui_app *app, int key);
unsigned tui_act_sweep_csv(tui_app *app, int key);
unsigned tui_act_sweep_gnuplot(tui_app *app, int key);
unsigned tui_act_sweep_back(tui_app *app, int key);
/* The typed file name of TUI_IN_SWEEP_CSV; writing it (overwrite: replace a file). */
unsigned tui_sweep_accept_csv(tui_app *app, const char *text);
unsigned tui_sweep_save_csv(tui_app *app, const char *path, int overwrite);

/* Start typing a line for purpose (prompt; text: what the line holds first). */
void tui_input_start(tui_app *app, tui_input_purpose purpose, const char *prompt,
		     const char *text);

/* files and leaving */
unsigned tui_act_open(tui_app *app, int key);
unsigned tui_act_save(tui_app *app, int key);
unsigned tui_act_save_seat(tui_app *app, int key);   /* the seat screen's s */
unsigned tui_act_quit(tui_app *app, int key);

/* a line being typed */
unsigned tui_act_in_accept(tui_app *app, int key);
unsigned tui_act_in_cancel(tui_app *app, int key);
unsigned tui_act_in_edit(tui_app *app, int key);   /* cursor moves and deletions */
unsigned tui_act_in_insert(tui_app *app, int key); /* a printable character */

/* lessons (actions_course.c) */
unsigned tui_act_lessons(tui_app *app, int key);
unsigned tui_act_menu_move(tui_app *app, int key);
unsigned tui_act_menu_open(tui_app *app, int key);
unsigned tui_act_menu_back(tui_app *app, int key);
unsigned tui_act_lesson_check(tui_app *app, int key);
unsigned tui_act_lesson_predict(tui_app *app, int key);
unsigned tui_act_lesson_show(tui_app *app, int key);
unsigned tui_act_lesson_next(tui_app *app, int key);
unsigned tui_act_lesson_prev(tui_app *app, int key);
unsigned tui_act_lesson_scroll(tui_app *app, int key);
unsigned tui_act_lesson_view(tui_app *app, int key);
unsigned tui_act_lesson_leave(tui_app *app, int key);

/* the seat screen (actions_course.c) */
unsigned tui_act_seat(tui_app *app, int key);
unsigned tui_act_seat_move(tui_app *app, int key);
unsigned tui_act_seat_nudge(tui_app *app, int key);
unsigned tui_act_seat_value(tui_app *app, int key);
unsigned tui_act_seat_reset(tui_app *app, int key);
unsigned tui_act_seat_back(tui_app *app, int key);
/* The typed value of TUI_IN_SEAT (from tui_act_in_accept). */
unsigned tui_seat_accept(tui_app *app, const char *text);

/* Open a lesson (asking first over unsaved edits). */
unsigned tui_open_lesson(tui_app *app, const char *path);

/* After an edit of the model or the seat: record it, say it, recompute. */
unsigned tui_edited(tui_app *app, const char *what);

/* a yes / no question */
unsigned tui_act_yes(tui_app *app, int key);
unsigned tui_act_no(tui_app *app, int key);
unsigned tui_act_save_first(tui_app *app, int key);   /* s: save, then what was asked */

/* Ask a question (the answer goes to tui_act_yes / tui_act_no). */
void tui_ask_question(tui_app *app, tui_ask_purpose purpose, const char *arg, const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));

#endif
