/*
 * lesson.h - lessons: a short text, then tasks that the tool checks live
 * against the model state, each with hints and a reference solution.
 *
 * A lesson is a plain-text file (man torsolab-lessons(7) is the reference):
 * paragraphs of text, and lines starting with '@' that give its model, its
 * named quantities, its tasks, their goals, hints and solutions:
 *
 *     @lesson One joint, one mode
 *     @model models/head-on-t1.ini
 *     @let a = head_neck.cg_axial
 *     The head rocks on T1 at {f(1):.3f} Hz; the formula gives {f_formula:.3f} Hz.
 *     @task Tune the joint
 *     Make the head rock at 1.3 Hz by changing only the T1 stiffness.
 *     @goal f(1) = 1.3 within 0.01
 *     @change T1.stiffness
 *     @hint f grows as the square root of the net stiffness k - m g a.
 *     @solution
 *     @solve T1.stiffness so that f(1) = 1.3
 *
 * Text is filled from the live model: "{EXPR}" or "{EXPR:FMT}" (expr.h) with
 * FMT one of [W].Nf [W].Ng [W].Ne [W]d (W a field width; default .4g);
 * "{{" and "}}" are literal braces.
 *
 * Use (the TUI calls these on every edit; the CLI's `lesson --check` calls
 * tl_lesson_verify):
 *     tl_lesson_dir(dir, ...); tl_lesson_list(dir, entries, max, &err);   the menu
 *     tl_lesson_read(path, &l, &err);             parse, load the model, check names
 *     tl_lesson_run_alloc(l, &run, &err);
 *     tl_lesson_start_model(l, &model);           the lesson's model, edits applied
 *                                                 (and tl_lesson_seat(run), with @seat)
 *     tl_lesson_begin_task(run, 0, &model, TL_GRAVITY_MODEL, &err);
 *     on every edit of model (or of the seat: tl_lesson_set_seat first):
 *         tl_lesson_update(run, &model, gravity);
 *         tl_lesson_render(run, TL_PART_TASK, t, width, &text, &err);   (free(text))
 *         tl_lesson_check(run, &res);           live: met, open or rule broken
 *     tl_lesson_task_change / tl_lesson_task_allows(_seat): what the task lets
 *         the student change (to mark the editable cells, or refuse others);
 *     when the student asks ("check"): tl_lesson_attempt(run, &res) counts a
 *         wrong try and gives the hint to show (res.hint, tl_lesson_render_hint);
 *     "show me": tl_lesson_apply_solution(run, t, &model, gravity, &err);
 *     once res.state == TL_TASK_MET: show TL_PART_DONE, then begin task t+1
 *         from the model as it stands;
 *     tl_lesson_run_free(run); tl_lesson_free(l);
 * Cost per edit (bench/bench_lesson): 0.03 to 0.7 ms for the linear lessons;
 * a lesson whose text uses impact(...) adds one impact run per torso shown.
 *
 * No terminal code, no printing, no global state.  Nothing is allocated by
 * update, check or attempt; render allocates its output string.
 */
#ifndef TL_LESSON_H
#define TL_LESSON_H

#include <stddef.h>
#include "../core/analysis.h"
#include "expr.h"
#include "../core/frf.h"
#include "../core/model.h"
#include "../core/pulse.h"
#include "../core/targets.h"
#include "../core/status.h"

#define TL_LESSON_MAX_TASKS 32
#define TL_LESSON_MAX_PROBLEMS 64
/* @objective: at most this many per lesson, each at most TL_OBJECTIVE_MAX - 1 bytes */
#define TL_LESSON_MAX_OBJECTIVES 8
#define TL_OBJECTIVE_MAX 160
/* Largest lesson file (bytes) */
#define TL_LESSON_MAX_BYTES (1u << 20)

/* Standard gravity, m/s^2 (CGPM 1901), for "@gravity on". */
#include "../core/units.h"

typedef struct tl_lesson tl_lesson;
typedef struct tl_lesson_run tl_lesson_run;

/* ------------------------------------------------------------------ */
/* Reading                                                             */
/* ------------------------------------------------------------------ */

/*
 * Read and check a lesson: syntax, directives, every expression's names
 * against its model (loaded now), the lesson's own model edits.  Errors
 * "FILE:LINE: what"; a model file's own errors come as
 * "LESSON:LINE: MODEL:LINE: what".
 */
tl_status tl_lesson_read(const char *path, tl_lesson **out, tl_error *err);

/* The same from text in memory; dir is where relative model names are looked up. */
tl_status tl_lesson_parse(const char *text, size_t len, const char *filename, const char *dir,
			  tl_lesson **out, tl_error *err);

void tl_lesson_free(tl_lesson *l);

const char *tl_lesson_title(const tl_lesson *l);
const char *tl_lesson_path(const tl_lesson *l);
const char *tl_lesson_model_path(const tl_lesson *l);  /* the model file it uses */
int tl_lesson_ntasks(const tl_lesson *l);
/* The learning objectives (@objective), 0-based; NULL past the last. */
int tl_lesson_nobjectives(const tl_lesson *l);
const char *tl_lesson_objective(const tl_lesson *l, int i);
int tl_lesson_task_nhints(const tl_lesson *l, int task);

/* "T11.stiffness, T11.damping" (as written), or "" when anything may change. */
const char *tl_lesson_task_change(const tl_lesson *l, int task);

/*
 * 1 if the parameter (seg -1 with the model's "gravity" entry) may change
 * in this task, as @change allows (always 1 without @change).  The TUI may
 * use it to mark or refuse edits.
 */
int tl_lesson_task_allows(const tl_lesson *l, int task, int seg, const tl_param *p);

/* The lesson's model: the model file with the lesson's own edits applied. */
void tl_lesson_start_model(const tl_lesson *l, tl_model *m);

/*
 * What the lesson's quantities are computed against, for the application to
 * show the same: its modal targets (@targets, else the model's own; NULL
 * when none), its FRF excitation and band (@excitation, @frequencies) and
 * its sled pulse (@pulse; NULL when none).  Owned by the lesson.
 */
const tl_targets *tl_lesson_targets(const tl_lesson *l);
tl_excitation tl_lesson_excitation(const tl_lesson *l);
void tl_lesson_grid(const tl_lesson *l, tl_frf_grid *grid);
const tl_pulse *tl_lesson_pulse(const tl_lesson *l);

/*
 * The same for the seat parameters (seat.SECTION.KEY) of a lesson with a
 * @seat: 1 if the task lets them change (always without @change).  zone is
 * the zone index, -1 for the other sections (expr.h).
 */
int tl_lesson_task_allows_seat(const tl_lesson *l, int task, int zone, const tl_param *p);

/* ------------------------------------------------------------------ */
/* Running                                                             */
/* ------------------------------------------------------------------ */

tl_status tl_lesson_run_alloc(const tl_lesson *l, tl_lesson_run **out, tl_error *err);
void tl_lesson_run_free(tl_lesson_run *run);

/*
 * Enter task `task` (0-based) with the model as it stands: apply the
 * task's own setup edits to *m (if it has any), and take the result as the
 * task's starting state (start(...), the @change rule).  Resets its tries.
 */
tl_status tl_lesson_begin_task(tl_lesson_run *run, int task, tl_model *m, tl_gravity_mode g,
			       tl_error *err);

/* The task entered last (-1 before any). */
int tl_lesson_current_task(const tl_lesson_run *run);

/*
 * The live state: copy *m and run its linear analysis.  Returns the
 * analysis status (a failed analysis is not fatal: text shows "n/a" where a
 * quantity needs it, and the task is open with the reason).
 */
tl_status tl_lesson_update(tl_lesson_run *run, const tl_model *m, tl_gravity_mode g);

/*
 * A lesson with a @seat keeps a working seat in its run: the seat file with
 * the lesson's edits, then changed by task setups and solutions.  The
 * application reads it (NULL when the lesson has no seat) and, when the
 * student edits the seat, passes the new one; it counts from the next
 * tl_lesson_update.
 */
const tl_seat *tl_lesson_seat(const tl_lesson_run *run);
void tl_lesson_set_seat(tl_lesson_run *run, const tl_seat *seat);

/* ------------------------------------------------------------------ */
/* Text                                                                */
/* ------------------------------------------------------------------ */

typedef enum tl_lesson_part {
	TL_PART_INTRO,   /* the lesson's text before its first task */
	TL_PART_TITLE,   /* a task's title (one line) */
	TL_PART_TASK,    /* a task's text */
	TL_PART_DONE,    /* what a task's @done says once it is met */
	TL_PART_HINT     /* hint number `index` of a task (use tl_lesson_render_hint) */
} tl_lesson_part;

/*
 * Fill a part's fill-ins from the live state and lay it out in lines
 * of at most `width` columns (0: one line per paragraph, no wrapping).
 * Paragraphs are wrapped and separated by a blank line; list items ("- ")
 * get a hanging indent; indented (preformatted) lines are kept as written.
 * *out is malloc'ed.  A fill-in that cannot be evaluated shows "n/a";
 * the status is then TL_ERR_RANGE (or the failure's) with the first such
 * error, "FILE:LINE: {EXPR}: why", but *out is still set.
 */
tl_status tl_lesson_render(tl_lesson_run *run, tl_lesson_part part, int task, int width,
			   char **out, tl_error *err);

/* Hint number `index` (0-based) of a task, filled and wrapped the same way. */
tl_status tl_lesson_render_hint(tl_lesson_run *run, int task, int index, int width, char **out,
				tl_error *err);

/* Lay out text in lines of `width` (the wrapping of tl_lesson_render); malloc'ed. */
char *tl_lesson_wrap(const char *text, int width);

/* ------------------------------------------------------------------ */
/* Checking                                                            */
/* ------------------------------------------------------------------ */

typedef enum tl_task_state {
	TL_TASK_OPEN,       /* a goal does not hold yet */
	TL_TASK_MET,        /* every goal holds and nothing forbidden changed */
	TL_TASK_BROKEN,     /* a parameter outside @change was changed */
	TL_TASK_UNDEFINED   /* a goal cannot be evaluated (e.g. no such mode) */
} tl_task_state;

typedef struct tl_task_result {
	tl_task_state state;
	int nconds, nheld;                 /* conditions of the goals, and how many hold */
	char changed[2 * TL_NAME_MAX];     /* BROKEN: the parameter ("head.mass") */
	double changed_from, changed_to;   /* its starting and present value, SI */
	char feedback[TL_ERROR_MAX];       /* one line per condition ("f(2) = 3.21, goal = 3.5 ± 0.05") */
	int tries;                         /* wrong tries so far (tl_lesson_attempt) */
	int edits, budget;                 /* edits since the task's start; its @budget (0: none) */
	int over_budget;                   /* the goals hold, but past the budget: state OPEN */
	int hint;                          /* hint to show (0-based), -1 none */
	/*
	 * The task's @predict ("" without one): "predict first: QUESTION"
	 * before the student commits, "you predicted X (judged when the task
	 * is met)" until it is met, then "you predicted X; the model: Y
	 * (why): right" or "... wrong".
	 */
	char prediction[TL_ERROR_MAX];
	int predicted;                     /* the student has committed */
	int prediction_right;              /* 1 right, 0 wrong, -1 not judged (yet) */
} tl_task_result;

/* Check the current task against the live state (counts nothing). */
void tl_lesson_check(tl_lesson_run *run, tl_task_result *res);

/*
 * The student asks "is it right?": check, and when the task is not met
 * count a wrong try; res->hint is then the hint to show (hints in turn,
 * the last one repeated), -1 when the task has none or is met.
 */
void tl_lesson_attempt(tl_lesson_run *run, tl_task_result *res);

/* ------------------------------------------------------------------ */
/* Predictions (@predict)                                              */
/* ------------------------------------------------------------------ */

typedef enum tl_lesson_predict_kind {
	TL_PREDICT_NONE,
	TL_PREDICT_CHOICE,   /* one of two words ("up" or "down") */
	TL_PREDICT_NUMBER    /* a number, judged within the author's tolerance */
} tl_lesson_predict_kind;

/* What a task's @predict asks (kind TL_PREDICT_NONE: nothing); owned by the lesson. */
typedef struct tl_lesson_prediction {
	tl_lesson_predict_kind kind;
	const char *question;
	const char *choice[2];           /* CHOICE: the two answers */
	int answer;                      /* CHOICE: the reference answer, 0 or 1 */
} tl_lesson_prediction;

void tl_lesson_task_prediction(const tl_lesson *l, int task, tl_lesson_prediction *out);

/*
 * The model's own answer to the current task's prediction on the live
 * state: one of the two words, or the number ("%.4g").
 */
tl_status tl_lesson_model_answer(tl_lesson_run *run, char *buf, size_t size, tl_error *err);

/*
 * The student commits to a prediction for the current task: one of the two
 * answers (or 1, 2; any case), or a number.  Refused (TL_ERR_INVALID, err
 * says why) when the task asks none, when one is given already, or when the
 * model has been edited since the task began: a prediction comes before
 * the edit.  tl_lesson_check judges it (res->prediction) once the task is met.
 */
tl_status tl_lesson_predict(tl_lesson_run *run, const char *answer, tl_error *err);

/*
 * Apply the reference solution of task `task` to *m (sets, locks, solves),
 * evaluated from *m as it stands.  Errors "FILE:LINE: ..." (e.g. a @solve
 * with no root in the parameter's range).
 */
tl_status tl_lesson_apply_solution(tl_lesson_run *run, int task, tl_model *m, tl_gravity_mode g,
				   tl_error *err);

/*
 * Evaluate an expression written now (a calculator line, `lesson --eval`)
 * in the live state, with the lesson's quantities; start(...) refers to the
 * current task's start.  The expression's nodes are added to the lesson.
 */
tl_status tl_lesson_eval_string(tl_lesson *l, tl_lesson_run *run, const char *expr,
				double *out, tl_error *err);

/* ------------------------------------------------------------------ */
/* Verifying a lesson (torsolab lesson --check)                        */
/* ------------------------------------------------------------------ */

typedef struct tl_lesson_report {
	int ntasks;                        /* tasks checked */
	int nproblems;
	struct tl_lesson_problem {
		int task;                      /* 0-based, -1 for the lesson itself */
		char text[TL_ERROR_MAX];       /* "FILE:LINE: task 2 'TITLE': what" */
	} problem[TL_LESSON_MAX_PROBLEMS];
	int truncated;                     /* more problems than fit */
} tl_lesson_report;

/*
 * Walk the lesson as a student who follows the reference solutions, from
 * its model: for each task in turn (after its setup edits)
 *   - its goal must NOT hold before the solution (a task that cannot fail
 *     teaches nothing), and the goal must be evaluable there;
 *   - the solution must apply, and then the goal must hold, with nothing
 *     changed outside @change;
 *   - with @change, changing some other parameter of the solved model must
 *     make the task BROKEN (the rule is enforced);
 *   - every fill-in of the lesson's text, the task's title, text, hints
 *     and @done text must evaluate.
 * Problems are recorded in rep (one line each).  Returns TL_OK when it
 * could walk the lesson (check rep->nproblems), or an allocation failure.
 */
tl_status tl_lesson_verify(const tl_lesson *l, tl_lesson_report *rep, tl_error *err);

/* ------------------------------------------------------------------ */
/* Finding lessons                                                     */
/* ------------------------------------------------------------------ */

typedef struct tl_lesson_entry {
	int number;                        /* leading digits of the file name, -1 if none */
	char name[TL_NAME_MAX];            /* file name without .txt ("01-pendulum") */
	char title[TL_TITLE_MAX];          /* its @lesson line ("" if unreadable) */
	/* its @objective lines, each ending in '\n' ("" when none), read as the title is */
	char objectives[TL_LESSON_MAX_OBJECTIVES * TL_OBJECTIVE_MAX];
	char path[TL_PATH_MAX];
} tl_lesson_entry;

/*
 * The lessons directory in use: the first of $TORSOLAB_DATADIR/lessons,
 * the installed pkgdatadir/lessons and the source tree's lessons/ that
 * exists (datapath.h).  TL_ERR_NOTFOUND when none does.
 */
tl_status tl_lesson_dir(char *out, size_t size, tl_error *err);

/*
 * The lessons (*.txt) of directory dir, sorted by file name, at most max;
 * returns the count (more may exist), or -1 with err set.
 */
int tl_lesson_list(const char *dir, tl_lesson_entry *out, int max, tl_error *err);

/*
 * Resolve a lesson named on the command line: a path (with '/'), a file
 * of that name in the current directory (unless the name is a number), a
 * number (3 -> the lesson whose file name starts with 03- or 3-), or a
 * name of the course ("pendulum" or "01-pendulum", with or without .txt).
 */
tl_status tl_lesson_find(const char *spec, char *path, size_t size, tl_error *err);

#endif
