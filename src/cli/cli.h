/*
 * cli.h - shared pieces of the `torsolab SUBCOMMAND` face: exit statuses,
 * messages, model loading with --lock/--unlock/--gravity, the command table.
 *
 * Exit statuses (sysexits.h values where one fits; man torsolab(1)):
 *   0 success, 1 a computation failed (no convergence, divergence, singular),
 *   2 usage error, 65 bad input data, 66 input file missing or unreadable,
 *   69 a run-time tool is unavailable (gnuplot), 70 internal error,
 *   73 an output file cannot be created or written, or standard output cannot
 *   be written (checked once, in main.c, after every command), 130 interrupted.
 */
#ifndef TL_CLI_H
#define TL_CLI_H

#include <stdio.h>
#include "../core/frf.h"
#include "../core/linear.h"
#include "../core/model.h"
#include "../core/status.h"
#include "../core/targets.h"

enum {
	TL_EXIT_OK = 0,
	TL_EXIT_FAILURE = 1,
	TL_EXIT_USAGE = 2,
	TL_EXIT_DATAERR = 65,
	TL_EXIT_NOINPUT = 66,
	TL_EXIT_UNAVAILABLE = 69,
	TL_EXIT_SOFTWARE = 70,
	TL_EXIT_CANTCREAT = 73,
	TL_EXIT_INTERRUPTED = 130
};

typedef struct cli_command {
	const char *name;
	int (*run)(int argc, char **argv);   /* argv[0] is the subcommand name */
	const char *synopsis;                /* "modes [-m FILE] [--csv] ..." */
	const char *summary;                 /* one line */
	const char *help;                    /* option list, multi-line */
} cli_command;

extern const cli_command cli_commands[];
extern const size_t cli_ncommands;

const cli_command *cli_find_command(const char *name);

/*
 * Text from a user's file (a name, a title, a path) as the terminal may
 * show it, into dst (size bytes, always NUL-terminated, cut at a whole
 * character): printable ASCII and valid UTF-8 kept; tab, carriage return
 * and line feed a blank (lines: line feed and tab kept); every other
 * control byte - ESC, BEL, DEL, a C1 control - and every byte that is not
 * valid UTF-8 becomes '?', so a name cannot clear the screen or set the
 * window title.  Returns dst.  Only for the human reports; CSV keeps the
 * text as it is (quoted, tl_csv_put_text of core/csv.h).
 */
char *cli_term_text(char *dst, size_t size, const char *s, int lines);

/* "torsolab: TEXT" on stderr (its control bytes cleaned, cli_term_text). */
void cli_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/*
 * One line "torsolab CMD: TEXT (see 'torsolab help CMD')" on stderr (cleaned as
 * cli_error's); returns TL_EXIT_USAGE.
 */
int cli_usage(const char *cmd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Print an error report and return the exit status that fits its code. */
int cli_fail(const tl_error *err);

/*
 * Report a failed write of an output file (core/fileio.h): a taken name as
 * "torsolab: PATH: exists (not overwritten); --force replaces it", any
 * other I/O error as it is, both TL_EXIT_CANTCREAT; other codes as cli_fail.
 */
int cli_fail_write(const tl_error *err);

/* Exit status for a status code. */
int cli_exit_status(tl_status st);

/*
 * The file a command-line name means, into path: a name with a '/' is that
 * path; a bare name that is a file in the current directory is that file;
 * else the shipped file of that name in data/KIND (datapath.h; first beside
 * base when base is not NULL: a model's own targets and priors).  NULL name:
 * the shipped default_name.  0, or an exit status after the message.
 */
int cli_find_file(const char *kind, const char *name, const char *default_name,
		  const char *base, char *path, size_t size);

/* Options every model-based subcommand takes. */
typedef struct cli_model_opts {
	const char *model;      /* -m FILE; NULL: the default model */
	int gravity;            /* --gravity-stiffness: -1 as in the model, 0 off, 1 on */
	const char *lock;       /* --lock J,K (may be NULL) */
	const char *unlock;     /* --unlock J,K */
} cli_model_opts;

#define CLI_MODEL_OPTS_INIT { NULL, -1, NULL, NULL }

/*
 * Handle one of -m/--model, --gravity, --lock, --unlock for getopt_long.
 * Returns 1 if c was one of them (and was valid), 0 if not, or -1 after
 * printing a usage error.
 */
int cli_model_option(const char *cmd, int c, const char *arg, cli_model_opts *o);

/* The getopt_long entries for those options (terminate your own list). */
#define CLI_OPT_GRAVITY 0x1001
#define CLI_OPT_LOCK 0x1002
#define CLI_OPT_UNLOCK 0x1003
/* --gravity is the older spelling of --gravity-stiffness, kept for scripts */
#define CLI_MODEL_LONGOPTS                                             \
	{ "model", required_argument, NULL, 'm' },                         \
	{ "gravity-stiffness", required_argument, NULL, CLI_OPT_GRAVITY }, \
	{ "gravity", required_argument, NULL, CLI_OPT_GRAVITY },           \
	{ "lock", required_argument, NULL, CLI_OPT_LOCK },                 \
	{ "unlock", required_argument, NULL, CLI_OPT_UNLOCK }

/*
 * The frequency grid, excitation and points of an FRF, taken by frf and by
 * plot frf: --from F, --to F, --step DF (Hz), --excitation z|x, --points P,...
 */
typedef struct cli_frf_opts {
	tl_frf_grid grid;
	tl_excitation exc;
	const char *points;     /* --points P,... (NULL: the default points) */
} cli_frf_opts;

#define CLI_FRF_OPTS_INIT                                                              \
	{ { TL_FRF_DEFAULT_F0, TL_FRF_DEFAULT_F1, TL_FRF_DEFAULT_DF }, TL_EXCITE_Z, NULL }

#define CLI_OPT_FROM 0x1011
#define CLI_OPT_TO 0x1012
#define CLI_OPT_STEP 0x1013
#define CLI_OPT_EXCITATION 0x1014
#define CLI_OPT_POINTS 0x1015
#define CLI_FRF_LONGOPTS                                                   \
	{ "from", required_argument, NULL, CLI_OPT_FROM },                 \
	{ "to", required_argument, NULL, CLI_OPT_TO },                     \
	{ "step", required_argument, NULL, CLI_OPT_STEP },                 \
	{ "excitation", required_argument, NULL, CLI_OPT_EXCITATION },     \
	{ "points", required_argument, NULL, CLI_OPT_POINTS }

/* As cli_model_option, for the FRF options: 1 taken, 0 not one, -1 usage error printed. */
int cli_frf_option(const char *cmd, int c, const char *arg, cli_frf_opts *o);

/*
 * Usage error (returns TL_EXIT_USAGE) when --to is below --from, or, with
 * need_points, when the grid has no valid count (step too small); else 0.
 */
int cli_frf_check_grid(const char *cmd, const cli_frf_opts *o, int need_points);

/*
 * The points of --points (joint names, segment names for their CG), or by
 * default every joint above the base and the top segment's CG, into
 * pts[0..*np-1] (room for TL_MAX_POINTS).  Returns 0, or TL_EXIT_USAGE
 * after printing the usage error.
 */
int cli_frf_points(const char *cmd, const cli_frf_opts *o, const tl_model *m,
		   const tl_linear *lin, int *pts, int *np);

/*
 * After getopt_long returned c that no option took: the usage error for a
 * missing value (c == ':') or an unknown option.  Returns TL_EXIT_USAGE.
 */
int cli_bad_option(const char *cmd, int c, char **argv);

/*
 * Load the model named by o (or the default), apply --lock/--unlock and
 * return the gravity mode to use.  On failure prints the message and
 * returns the exit status (else 0).
 */
int cli_load_model(const char *cmd, const cli_model_opts *o, tl_model *m,
		   tl_gravity_mode *gravity);

/*
 * Load the targets and reference files a model names (either may be absent:
 * *have_* = 0).  Missing or bad files print a warning and are skipped.
 */
void cli_load_comparisons(const tl_model *m, tl_targets *targets, int *have_targets,
			  tl_targets *reference, int *have_reference);

/* Parse the whole of s as a decimal integer in [lo, hi] into *out; 0, or -1 (out untouched). */
int cli_parse_int(const char *s, int lo, int hi, int *out);

/* Split "A,B,C" into at most max names of TL_NAME_MAX; returns count or -1. */
int cli_split_list(const char *s, char names[][TL_NAME_MAX], int max);

/* Write a CSV field: quoted when it holds , " or a line break. */

/* Subcommands. */
int cmd_modes(int argc, char **argv);
int cmd_frf(int argc, char **argv);
int cmd_lesson(int argc, char **argv);
int cmd_plot(int argc, char **argv);
int cmd_identify(int argc, char **argv);
int cmd_help(int argc, char **argv);
int cmd_keys(int argc, char **argv);
int cmd_impact(int argc, char **argv);
int cmd_compare(int argc, char **argv);
int cmd_sweep(int argc, char **argv);

/*
 * Resolve -s SEAT like cli_load_pulse (default: the shipped paper seat) and
 * read it.  Prints the message and returns the exit status on failure.
 */
struct tl_seat;
int cli_load_seat(const char *name, struct tl_seat *s);
int cmd_pulse(int argc, char **argv);

/*
 * Resolve -p PULSE (NULL: the default pulse; a bare name: a file in the
 * current directory, else a shipped pulse under pulses/; a name with '/':
 * a path) and read it into p.  On failure prints the message and returns
 * the exit status (p then holds nothing to free), else 0; release p with
 * tl_pulse_done.
 */
struct tl_pulse;
int cli_load_pulse(const char *name, struct tl_pulse *p);

/* --duration MS of the rear impact (impact, compare, plot impact): default, bounds */
#define CLI_DURATION_DEFAULT 300.0
#define CLI_DURATION_MIN 1.0
#define CLI_DURATION_MAX 10000.0

/* --torso: TL_TORSO_FLEXIBLE for "flexible", TL_TORSO_RIGID for "rigid", else -1. */
int cli_parse_torso(const char *s);

/*
 * The rear impact for `plot impact` (cmd_impact.c): -m MODEL, -s SEAT and
 * -p PULSE (NULL: the defaults) read as `torsolab impact` reads them, then
 * one run per torso[k] (tl_torso) of duration ms at impact's default rate
 * and tolerance into w[k]; the pulse's name into pulse_name.  Returns 0, or
 * the exit status after printing the message (every w[k] NULL then).  Free
 * each run with tl_impact_free.
 */
struct tl_impact;
int cli_impact_runs(const char *cmd, const char *model, const char *seat, const char *pulse,
		    double duration, const int *torso, int n, struct tl_impact **w,
		    char *pulse_name, size_t size);

#endif
