/*
 * sweep.h - what the parts of `torsolab sweep` share: its options and
 * defaults (sweep_args.c parses them and builds the study; cmd_sweep.c runs
 * it; sweep_files.c reads finished study files: --merge, --analyse,
 * --accept).  Private to src/cli.
 */
#ifndef TL_CLI_SWEEP_H
#define TL_CLI_SWEEP_H

#include "cli.h"
#include "../core/paper.h"
#include "../core/study.h"

#include <stdint.h>

#define CMD "sweep"

/* Defaults (man torsolab(1), sweep). */
#define SWEEP_DEFAULT_N 64          /* points (lhs, sobol) or base rows (saltelli) */
#define SWEEP_DEFAULT_LEVELS 5      /* grid levels of a --vary without :N */
#define SWEEP_DEFAULT_BOOT 1000     /* bootstrap resamples of --analyse */
#define SWEEP_DEFAULT_LEVEL 0.95    /* confidence level of its intervals */
#define SWEEP_MAX_JOBS 256
/* the progress line is redrawn at most this often, s */
#define PROGRESS_PERIOD 0.25
/* missing runs named in --merge's message before "and N more" */
#define MERGE_NAMED 5

/* --accept's default bins per value */
#define SWEEP_DEFAULT_BINS 10
/* --accept: the closest runs listed */
#define ACCEPT_CLOSEST 10

#define MAX_VARY TL_STUDY_MAX_VARS

/* --optimise: its default metric and most --constraint options (and --criterion ones) */
#define SWEEP_OPT_METRIC "nic_max"
#define SWEEP_MAX_CONSTRAINTS 16

typedef struct sweep_args {
	cli_model_opts mo;
	const char *seat, *pulse, *ranges, *out, *resume, *analyse, *accept;
	tl_paper_tolerance abc_tol;   /* --accept's tolerances (default: the goal) */
	int bins;
	const char *vary[MAX_VARY];
	int nvary, use_ranges, levels, jobs, shard_k, shard_n, force, merge;
	int torso[2], ntorso;       /* the torsos, in column order */
	tl_design design;
	long n;
	uint64_t seed;
	int seed_given, base_random, nboot;
	double rate, duration, tol, level;
	/* --optimise[=METRIC] (sweep_optimise.c) */
	const char *optimise;
	const char *constraint[SWEEP_MAX_CONSTRAINTS];
	int nconstraint;
	/* --criterion with --analyse (sweep_criteria.c) */
	const char *criterion[SWEEP_MAX_CONSTRAINTS];
	int ncriterion;
	long budget;
	double step, xtol, near;
	int starts;                /* --starts: the start, then Sobol points of the box */
	int design_given, n_given, jobs_given, base_given, levels_given, opt_given;
} sweep_args;

/*
 * A condition on a study column, as --constraint and --criterion spell it:
 * NAME<=VALUE or NAME>=VALUE on a number, NAME=TEXT on a text column
 * (allow_text; the rotation pattern, the Nkm case).  Blanks around NAME and
 * the operator are allowed.  0, or TL_EXIT_USAGE after a message naming opt.
 */
typedef struct sweep_condition {
	char name[TL_NAME_MAX + 64];
	char op;                   /* '<' (<=), '>' (>=) or '=' (text) */
	double bound;
	const char *text;          /* after '=': the spec's own characters */
} sweep_condition;
int sweep_parse_condition(const char *opt, const char *spec, int allow_text,
			  sweep_condition *c);

/* 1 when a study column holds text, not numbers (..._rotation_pattern, ...nkm_case). */
int sweep_text_column(const char *name);

/* The options of argv into *a (defaults first): 0, or an exit status after its message. */
int sweep_parse_args(int argc, char **argv, sweep_args *a);

/* The files a study reads (sweep_args.c loads them). */
typedef struct sweep_inputs {
	tl_model model;
	tl_seat seat;
	tl_pulse pulse;
	tl_ranges ranges;
	char ranges_path[TL_PATH_MAX];
	int have_ranges;
} sweep_inputs;

/* Read the model, seat, pulse and ranges file of the options: 0 or an exit status. */
int sweep_load_inputs(const sweep_args *a, sweep_inputs *in);
/* The values (--ranges, --vary) into s, and its runs unless it optimises. */
int sweep_build_study(const sweep_args *a, sweep_inputs *in, tl_study *s);
/* The header (comment lines and the column line) of s; *text malloc'ed. */
int sweep_format_header(const tl_study *s, const sweep_args *a, const sweep_inputs *in,
			char **text);
/* One run's row (values x, the metrics of each torso, status), '\n' ended, malloc'ed. */
char *sweep_format_row(long run, const tl_study *s, const double *x, const sweep_args *a,
		       const tl_impact_metrics *m, int ok, const char *why);
/* Run the point x as row `run` on copies m, seat, p of the inputs, in the workspaces
 * ws[torso] (NULL: made here, kept for the next run; tl_impact_free them after);
 * *row as above (NULL: out of memory). */
void sweep_run_point(const tl_study *s, const sweep_args *a, const sweep_inputs *in, long run,
		     const double *x, tl_model *m, tl_seat *seat, tl_pulse *p, tl_impact **ws,
		     char **row);

/* sweep --optimise (sweep_optimise.c): an exit status. */
int sweep_optimise(const sweep_args *a);

/*
 * With both torsos, the distance to the paper after the metrics (paper.h,
 * the goal's rule): signed summaries minus the paper's, the patterns flag,
 * D = max |summary| / tolerance, and the verdict (D <= 1 and patterns).
 */
#define PAPER_COLUMNS                                                                  \
	"paper.t1_peak_points,paper.t1_slope_points,paper.c1_t1_flexible_mm,"            \
	"paper.c1_t1_rigid_mm,paper.patterns,paper.distance,paper.accept"
#define PAPER_NCOLUMNS 7

/* The header of f without its "# incomplete" (and, drop_shard, "# shard") lines, as one text. */
char *sweep_header_text(const tl_study_file *f, int drop_shard);

/* The first line where two texts differ (1-based); *la gets its start in a. */
int sweep_first_difference(const char *a, const char *b, const char **la);

/*
 * A finished study file opened for reading (sweep_files.c): the file, its
 * design line and design, the column names, and one row's fields at a time.
 */
typedef struct sweep_study_in {
	tl_study_file f;
	tl_design_info di;
	const char *design_line;   /* "# design: ..." */
	char **names;              /* ncols column names */
	char **fld;                /* the fields of the row last split */
	int nc, k;                 /* columns, varied values */
	unsigned char log_value[TL_STUDY_MAX_VARS];  /* value i sampled log-uniform */
	double lo[TL_STUDY_MAX_VARS], hi[TL_STUDY_MAX_VARS];  /* its range, from the
	                                     "# value NAME: ... from LOW to HIGH" line */
	unsigned char have_range[TL_STUDY_MAX_VARS];
	char *cbuf, *rbuf;
} sweep_study_in;
/* Open path: 0, or an exit status after its message (nothing to close then). */
int sweep_study_open(const char *path, sweep_study_in *s);
/* Row i's nc fields (s->fld), or NULL after a message: *rc the exit status. */
char **sweep_study_row(sweep_study_in *s, long i, int *rc);
void sweep_study_close(sweep_study_in *s);

/* sweep --merge, --analyse, --accept (sweep_files.c): exit statuses. */
int sweep_merge(const sweep_args *a, int nfiles, char **files);
int sweep_analyse(const sweep_args *a);
int sweep_accept(const sweep_args *a);
/* sweep --analyse FILE --criterion C... (sweep_criteria.c): an exit status. */
int sweep_criteria(const sweep_args *a);

#endif
