/*
 * lesson_int.h - the lesson layer's private header: what a parsed lesson and
 * a run hold, and the functions its parts share (lesson.h is the API).
 *
 * The parts:
 *   lesson_parse.c       the file: lines, text blocks, the directive dispatch,
 *                        the header's files (@model, @targets, @seat, @pulse);
 *                        the lesson object's life cycle and accessors
 *   lesson_directives.c  the directives with arguments: edits (@set, @lock,
 *                        @unlock, @gravity, @solve, @identify), @goal, @change
 *   lesson_text.c        fill-ins: their parsing, filling, formatting; wrapping
 *   lesson_run.c         a run: a task's states, its edits applied, the change
 *                        rule and the live check of its goals
 *   lesson_solve.c       the edits that search: @solve (bracket, Illinois) and
 *                        @identify
 *   lesson_check.c       `lesson --check`: the self-check of every task
 *   lesson_list.c        the lessons directory: the menu's list, NUMBER or NAME
 */
#ifndef TL_LESSON_INT_H
#define TL_LESSON_INT_H

#include "lesson.h"
#include "../core/strbuf.h"

/* Longest source text of a goal's left side kept for feedback */
#define TL_SRC_MAX 64

typedef struct fill_in {
	size_t start, end;      /* "{...}" in the line: [start, end) */
	int root;
	char fmt[8];
} fill_in;

typedef struct tline {
	char *src;
	int line;
	int nph;
	fill_in *ph;
} tline;

typedef enum bkind { B_PARA, B_ITEM, B_PRE } bkind;

typedef struct block {
	bkind kind;
	int gap;                /* a blank line before it in the source */
	int nlines, cap;
	tline *lines;
} block;

typedef struct text {
	int nblocks, cap;
	block *b;
	int open;               /* the last block still takes lines */
} text;

/* A parameter an edit or a rule names: of the model (seg; -1: gravity) or of the seat (zone). */
typedef struct ptarget {
	int seat;               /* 1: a seat parameter */
	int seg;                /* model: segment (-1 gravity); seat: zone (-1 other sections) */
	const tl_param *p;
} ptarget;

typedef enum ekind { E_SET, E_LOCK, E_UNLOCK, E_GRAVITY, E_GRAVITY_STIFFNESS, E_SOLVE, E_IDENTIFY } ekind;

typedef struct edit {
	ekind kind;
	int line;
	int seg;                /* LOCK, UNLOCK: the joint's segment */
	ptarget t;              /* SET, SOLVE: the parameter */
	int root, rhs;          /* SET: value; SOLVE: lhs = rhs */
	double value;           /* GRAVITY; GRAVITY_STIFFNESS: 1 on, 0 off */
	int nfree;              /* IDENTIFY: the joints to fit */
	char free[TL_MAX_SEGMENTS][TL_NAME_MAX];
} edit;

typedef struct edits {
	int n, cap;
	edit *e;
} edits;

enum { OP_EQ, OP_LT, OP_GT, OP_LE, OP_GE };

typedef struct cond {
	int lhs, rhs, tol;      /* tol -1 unless OP_EQ */
	int op;
	int relative;           /* tol in % of |rhs| */
	char src[TL_SRC_MAX];   /* the left side as written */
	int line;
} cond;

typedef struct pattern {
	int seat;               /* 1: a seat parameter pattern (name: section or zone, "" for [seat]) */
	char name[TL_NAME_MAX]; /* segment, joint, "*" or "gravity"; seat: section, zone or "*" */
	char key[TL_NAME_MAX];  /* key, "*" or "" for gravity */
} pattern;

#define TL_MAX_PATTERNS 32
#define TL_MAX_CONDS 16

/* @claim: conditions the text states, checked by `lesson --check` only. */
typedef struct claims {
	int n, cap;
	cond *c;
} claims;

/* @predict: what a task asks the student to commit to before editing. */
typedef enum pkind { P_NONE, P_CHOICE, P_NUMBER } pkind;

#define TL_QUESTION_MAX 200
#define TL_CHOICE_MAX 24

typedef struct predict {
	pkind kind;
	int line;
	char question[TL_QUESTION_MAX];
	char choice[2][TL_CHOICE_MAX];  /* CHOICE: the two answers */
	int answer;                     /* CHOICE: the reference answer (0 or 1) */
	cond when;                      /* CHOICE: holds when the model's answer is `answer` */
	int value, tol, relative;       /* NUMBER: the model's value, the tolerance (% of |value|) */
} predict;

typedef struct ltask {
	int line;
	tline title;
	text body, done;
	int nconds;
	cond conds[TL_MAX_CONDS];
	int nhints, hintcap;
	text *hints;
	int has_change;
	char change_src[256];
	int npat;
	pattern pat[TL_MAX_PATTERNS];
	edits setup, sol;
	int solution_line;
	claims body_claims;     /* @claim in the task's text: hold when it begins */
	claims done_claims;     /* @claim in its @done text: hold after the solution */
	predict pred;
	int budget, budget_line;   /* @budget: edits the task allows (0: no budget) */
} ltask;

struct tl_lesson {
	char path[TL_PATH_MAX];
	char dir[TL_PATH_MAX];
	char title[TL_TITLE_MAX];
	int nobjectives;        /* @objective lines, in the order written */
	char objective[TL_LESSON_MAX_OBJECTIVES][TL_OBJECTIVE_MAX];
	char model_path[TL_PATH_MAX];
	int model_line;
	tl_model model_file;
	tl_model model0;
	tl_targets targets;
	int have_targets;
	tl_pulse pulse;
	int have_pulse;
	tl_seat seat;           /* as read (@seat) */
	tl_seat seat0;          /* with the lesson's edits */
	int have_seat;
	double *pulse_a;        /* TL_EXPR_PULSE_SAMPLES samples of the pulse */
	struct tl_expr_spectrum pulse_spec;  /* its spectrum, when frf_pulse asks (expr.h) */
	tl_expr_pulse xpulse;
	tl_excitation exc;
	tl_frf_grid grid;
	tl_expr_pool pool;
	text intro;
	claims intro_claims;    /* @claim in the introduction: hold on the lesson's model */
	edits prep;
	int ntasks;
	ltask task[TL_LESSON_MAX_TASKS];
};

struct tl_lesson_run {
	const tl_lesson *l;
	tl_expr_state *cur, *base, *scratch, *alt, *origin;
	tl_seat seat;           /* the working seat (edits and the application change it) */
	int task;
	int tries[TL_LESSON_MAX_TASKS];
	int edits[TL_LESSON_MAX_TASKS];         /* edits since the task's start (@budget) */
	int predicted[TL_LESSON_MAX_TASKS];     /* the student committed to a prediction */
	int pchoice[TL_LESSON_MAX_TASKS];       /* CHOICE: the one given */
	double pvalue[TL_LESSON_MAX_TASKS];     /* NUMBER: the number given */
};

/* ------------------------------------------------------------------ */
/* Parsing (lesson_parse.c, lesson_directives.c, lesson_text.c)       */
/* ------------------------------------------------------------------ */

typedef enum where { W_HEADER, W_INTRO, W_TASK, W_DONE, W_SOLUTION } where;

typedef struct lparser {
	tl_lesson *l;
	const char *file;
	int line;
	where at;
	int have_model;
	text *hint_open;        /* a hint taking continuation lines */
	int file_failed;        /* the error is of a file the lesson names (its status kept) */
	tl_error *err;
} lparser;

/* An error at the parser's FILE:LINE. */
tl_status lesson_parse_error(lparser *p, tl_status st, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
/* Room for element n of a growing array (*p, *cap elements of size): 0, or -1 when out of memory. */
int lesson_grow(void **p, int *cap, int n, size_t size);

/* Parse the fill-ins of one line of text into tl (lesson_text.c). */
tl_status lesson_parse_fill_ins(lparser *p, const char *src, tline *tl);
/* Add a line of text to t: a new paragraph, item or preformatted block, or the open one. */
tl_status lesson_text_add(lparser *p, text *t, const char *line);
void lesson_text_done(text *t);

/* Only blanks left at s, or an error "unexpected ... after WHAT" (lesson_directives.c). */
tl_status lesson_expect_end(lparser *p, const char *s, const char *what);
/* @set, @lock, @unlock, @gravity, @gravity-stiffness, @solve, @identify */
tl_status lesson_parse_edit(lparser *p, const char *word, const char *rest);
tl_status lesson_parse_goal(lparser *p, ltask *t, const char *rest);
tl_status lesson_parse_change(lparser *p, ltask *t, const char *rest);
/* @claim COND [and COND]... into cs */
tl_status lesson_parse_claim(lparser *p, claims *cs, const char *rest);
/* @predict "QUESTION" A|B: A if COND, or @predict "QUESTION" number: EXPR within TOL[%] */
tl_status lesson_parse_predict(lparser *p, ltask *t, const char *rest);
/* @budget N */
tl_status lesson_parse_budget(lparser *p, ltask *t, const char *rest);

/* ------------------------------------------------------------------ */
/* Running (lesson_run.c, lesson_solve.c)                             */
/* ------------------------------------------------------------------ */

/* The evaluation context of a run on state cur (with_base: start(...) has a value). */
tl_expr_ctx lesson_expr_ctx(const tl_lesson_run *run, tl_expr_state *cur, int with_base);
/* State st becomes model m with the run's working seat. */
tl_status lesson_set_state(tl_lesson_run *run, tl_expr_state *st, const tl_model *m,
			   tl_gravity_mode g);
/* Apply edits es to m (and the run's working seat), in order. */
tl_status lesson_apply_edits(tl_lesson_run *run, const edits *es, tl_model *m, tl_gravity_mode g,
			     tl_error *err);
/* Does task t allow model parameter (seg, p) to change (seg -1: gravity)? */
int lesson_task_allows(const ltask *t, const tl_model *m, int seg, const tl_param *p);
/*
 * The live check of task ti on the run's current state.  student: the
 * check a student sees (tl_lesson_check), whose goal lines hold back the
 * wanted values while the task's @predict is unanswered and the task not
 * met; 0: every value (lesson --check's diagnostics).
 */
void lesson_check_task(tl_lesson_run *run, int ti, tl_task_result *res, int student);
/*
 * Evaluate condition cd in context c: 1 holds, 0 does not, -1 cannot be
 * evaluated.  line gets "SRC is A, wanted OP B" (or the reason it failed),
 * with enough digits that the printed numbers give the same verdict.
 */
int lesson_eval_cond(tl_expr_ctx *c, const cond *cd, char *line, size_t size);
/* 1 when something in the run's current state differs from the task's start. */
int lesson_edited(const tl_lesson_run *run);

/* A parameter's value, new value and name, of the model or of the seat. */
double lesson_param_get(const ptarget *t, const tl_model *m, const tl_seat *seat);
void lesson_param_set(const ptarget *t, tl_model *m, tl_seat *seat, double v);
void lesson_param_name(const ptarget *t, const tl_model *m, const tl_seat *seat, char *buf,
		       size_t size);

/* @solve: the value of e's parameter that makes its equation hold, set in m (lesson_solve.c). */
tl_status lesson_solve(tl_lesson_run *run, const edit *e, tl_model *m, tl_gravity_mode g,
		       tl_error *err);
/* @identify: the listed joints' k and c fitted to the lesson's targets, set in m. */
tl_status lesson_identify(tl_lesson_run *run, const edit *e, tl_model *m, tl_gravity_mode g,
			  tl_error *err);

#endif
