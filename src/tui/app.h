/*
 * app.h - the application state and the helpers the views and the key
 * handlers share.
 *
 * One tui_app holds everything the screen shows: the model being edited and
 * the file it came from, the targets, the undo history, the selection, the
 * results of the last recompute, the dialog in progress (a line being typed
 * or a yes/no question), the status message and the layout.  It is
 * allocated once; nothing on the keystroke path allocates.
 *
 * The views read it, the handlers (actions.h) change it and return what
 * must happen (keys.h); the loop (loop.h) does it.  Nothing included here
 * calls the loop.
 */
#ifndef TL_TUI_APP_H
#define TL_TUI_APP_H

#include "../core/model.h"
#include "../core/targets.h"
#include "course.h"
#include "edit.h"
#include "ident.h"
#include "rear.h"
#include "keys.h"
#include "layout.h"
#include "results.h"
#include "sweep.h"
#include "term.h"

typedef enum tui_screen_id {
	TUI_SCREEN_MAIN,
	TUI_SCREEN_HELP,
	TUI_SCREEN_IMPACT,
	TUI_SCREEN_IDENT,
	TUI_SCREEN_LESSONS,   /* the lessons menu */
	TUI_SCREEN_SEAT,      /* the working seat's parameters */
	TUI_SCREEN_SWEEP      /* a sweep of the selected value (sweep.h) */
} tui_screen_id;

/* What a line being typed is for. */
typedef enum tui_input_purpose {
	TUI_IN_VALUE,    /* an exact value for the selected cell */
	TUI_IN_GRAVITY,  /* the model's gravitational acceleration */
	TUI_IN_OPEN,     /* a model to open */
	TUI_IN_SAVE,     /* where to save */
	TUI_IN_SEAT,     /* an exact value for the selected seat parameter */
	TUI_IN_SAVE_SEAT, /* where to save the seat */
	TUI_IN_SWEEP_CSV  /* where to write the sweep's points */
} tui_input_purpose;

#define TUI_INPUT_MAX TL_PATH_MAX

typedef struct tui_input {
	int active;
	tui_input_purpose purpose;
	char prompt[128];
	char buf[TUI_INPUT_MAX];
	int len, cur;                /* bytes; the cursor is a byte offset */
	char error[TL_ERROR_MAX];    /* the last rejected entry's reason, shown in place */
} tui_input;

/* What a yes/no question decides. */
typedef enum tui_ask_purpose {
	TUI_ASK_QUIT,        /* quit with unsaved edits? */
	TUI_ASK_OVERWRITE,   /* replace an existing file? (arg: the path) */
	TUI_ASK_OPEN,        /* open another model, dropping unsaved edits? (arg) */
	TUI_ASK_RECOVER,     /* load the recovery file found at start? */
	TUI_ASK_LESSON,      /* open a lesson, dropping unsaved edits? (arg: its path) */
	TUI_ASK_LEAVE,       /* leave the lesson, dropping its edits? */
	TUI_ASK_OVERWRITE_SEAT,  /* replace an existing file with the seat? (arg: the path) */
	TUI_ASK_OVERWRITE_SWEEP  /* replace an existing file with the sweep's CSV? (arg) */
} tui_ask_purpose;

typedef struct tui_ask {
	int active;
	tui_ask_purpose purpose;
	char question[TL_ERROR_MAX];
	char arg[TL_PATH_MAX];
} tui_ask;

struct tui_plots;   /* figures and canvases of the plot views (view_plot.c) */
struct tui_figjobs; /* figures with gnuplot (figjob.c) */

typedef struct tui_app {
	tl_model model;              /* what is on screen, edited */
	tl_model file;               /* as read from or last saved to disk */
	tl_targets targets;
	int have_targets;
	tl_targets reference;        /* a published model's modes, paired as the targets */
	int have_reference;
	tui_history hist;
	tui_column cols[TUI_MAX_COLUMNS];
	int ncols;
	int ncols_shown;             /* the first ncols_shown fit the table's width */
	int ncols_required;          /* the first ncols_required are shown at every width */

	int row, col;                /* selected segment and column of the table */
	int mode_row;                /* selected row of the mode table */
	int params_top, modes_top;   /* first row shown when a table scrolls */

	tui_results res;

	tui_screen_id screen;
	tui_screen_id help_from;     /* where the help screen returns */
	int help_top;                /* first line of the help shown */
	tui_input in;
	tui_ask ask;
	/*
	 * "s: save first" answered to a question (quit, open a model or a
	 * lesson, leave a lesson): the saves it takes (the model, then the
	 * seat), then what was asked.  A save cancelled or failed ends it there.
	 */
	struct {
		int active;
		tui_ask_purpose purpose;
		char arg[TL_PATH_MAX];
	} after_save;
	char msg[TL_ERROR_MAX];      /* the status message (replaces the key list) */
	tui_role msg_role;

	unsigned pending;            /* TUI_REDRAW | TUI_RECOMPUTE | TUI_RESIZE */
	int quit;

	int animate;                 /* the mode shape moves */
	int frame;                   /* animation frame shown */
	double next_frame;           /* monotonic time it is due, s */
	int text_mode;               /* tl_text_mode of the plots */
	int utf8;                    /* the terminal takes UTF-8 */

	tui_layout lay;
	struct tui_plots *plots;
	struct tui_figjobs *figjobs;
	tui_ident ident;             /* the identification screen's fit */
	tui_rear rear;               /* the rear-impact screen's runs */

	/*
	 * The working seat: what the rear impact runs in and the seat screen
	 * edits.  Outside a lesson the default seat, read when first needed;
	 * in a lesson with a @seat, the lesson's working seat.  Its edits are
	 * in the undo history (hist.seat points here once it is loaded).
	 */
	tl_seat seat;
	int have_seat;
	tl_seat seat_file;           /* as read (or as the lesson began): what reset goes back to */
	int seat_row, seat_top;      /* the seat screen's selection and first row shown */
	tui_screen_id seat_from;     /* where the seat screen returns */

	tui_course course;           /* the lessons menu and the lesson open (course.h) */

	/*
	 * The sweep screen (w): the sweep (sweep.h), its page, the modes or
	 * the impact, the points of the next sweep, where it returns, and its
	 * figure, rebuilt when a point more is done or the page changes.
	 */
	tui_sweep sweep;
	tui_screen_id sweep_from;
	int sweep_page, sweep_modal, sweep_points;
	struct tl_figure *sweep_fig;
	int sweep_fig_done, sweep_fig_page, sweep_fig_modal;   /* what sweep_fig shows */
	char sweep_fig_title[128];

	double recompute_s, draw_s;  /* duration of the last recompute and draw */
} tui_app;

/* A new application (everything zeroed), or NULL. */
tui_app *tui_app_alloc(void);
void tui_app_free(tui_app *app);

/*
 * Open a model (a name or path, NULL: the default) and its targets; resets
 * the selection and the history.  On failure the application is unchanged.
 */
tl_status tui_app_open(tui_app *app, const char *name, tl_error *err);

/* Take a model already read (the recovery file) as the edited one; file is its origin. */
void tui_app_take(tui_app *app, const tl_model *edited, const tl_model *file);

/*
 * Unsaved edits: tui_app_model_modified, the model (in a lesson with a
 * seat, with the lesson's seat: a model save keeps both); tui_app_seat_modified,
 * the working seat otherwise (saved to a seat file of its own);
 * tui_app_modified, either.
 */
int tui_app_modified(const tui_app *app);
int tui_app_model_modified(const tui_app *app);
int tui_app_seat_modified(const tui_app *app);

/* Set the status message. */
void tui_app_message(tui_app *app, tui_role role, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

/* The context (TUI_CTX_*) keys are looked up in now. */
unsigned tui_app_context(const tui_app *app);

/* Monotonic clock, s. */
double tui_now(void);

#endif
