/*
 * cmd_sweep.c - `torsolab sweep`: a study of the rear impact over named
 * seat, model and pulse values (core/study.h gives the designs and
 * estimators), run on worker processes and written as one CSV row per run;
 * `sweep --merge` joins shards, `sweep --analyse` estimates sensitivities.
 *
 * Processes.  The parent builds the design, forks -j workers and gives
 * worker w the runs w, w + J, w + 2J, ... of the runs to do (interleaved, so
 * the rows arrive nearly in order); a worker runs each point through
 * tl_study_apply and tl_study_impact (the core calls `compare --csv` and
 * `impact --metrics` make) and writes its formatted row, one line, to its
 * pipe.  The parent reads the pipes with poll, keeps rows that arrive early
 * in a reorder buffer indexed by run and writes them in run order as soon as
 * the next one is there.  A row depends only on its run's values, never on
 * the worker that made it, so the file is the same byte for byte for any -j.
 *
 * Signals.  SIGINT and SIGTERM only set a flag; the loop then stops the
 * workers (SIGTERM to each by its pid), keeps every complete row already
 * read, writes all finished rows in run order (gaps left out) and a last
 * line "# incomplete: D of N runs ...", and exits 130.  --resume FILE reads
 * such a file and runs only the missing runs.  A shard (--shard K/N) holds
 * the runs whose number is K modulo N (round robin, so every shard gets a
 * like share of each part of the design).
 */
#include "config.h"
#include "cli.h"
#include "sweep.h"
#include "core/optimise.h"
#include "../core/csv.h"
#include "../core/datapath.h"
#include "../core/fileio.h"
#include "../core/impact.h"
#include "../core/metrics.h"
#include "../core/paper.h"
#include "../core/pulse.h"
#include "../core/ranges.h"
#include "../core/seat.h"
#include "../core/study.h"

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <inttypes.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

enum {
	OPT_SEAT = 's', OPT_PULSE = 'p', OPT_JOBS = 'j', OPT_OUT = 'o', OPT_N = 'n',
	OPT_TORSO = 0x3001, OPT_DESIGN, OPT_VARY, OPT_RANGES, OPT_LEVELS, OPT_SEED, OPT_BASE,
	OPT_SHARD, OPT_FORCE, OPT_RESUME, OPT_MERGE, OPT_ANALYSE, OPT_BOOT, OPT_CONF,
	OPT_RATE, OPT_DURATION, OPT_TOL, OPT_ACCEPT, OPT_ABC_POINTS, OPT_ABC_MM, OPT_BINS,
	OPT_OPTIMISE, OPT_CONSTRAINT, OPT_BUDGET, OPT_STEP, OPT_XTOL, OPT_NEAR, OPT_STARTS
};

/* ---- signals ------------------------------------------------------------- */

static volatile sig_atomic_t stop_signal;

static void
on_stop(int sig)
{
	stop_signal = sig;
}

static void
catch_stop(void)
{
	struct sigaction sa;

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_stop;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
}

/* ---- formatting ----------------------------------------------------------- */

/* The shortest %.Ng (15 to 17 digits) that reads back as v: a row's values
 * are exactly the run's, and 0.04 stays "0.04". */
void
sweep_fmt_exact(double v, char *buf, size_t size)
{
	tl_csv_real_exact(v, buf, size);
}

static const char *
torso_name(int t)
{
	return t == TL_TORSO_RIGID ? "rigid" : "flexible";
}


char *
sweep_format_row(long run, const tl_study *s, const double *x, const sweep_args *a,
		 const tl_impact_metrics *m, int ok, const char *why)
{
	char *text = NULL, v[40];
	size_t size = 0;
	FILE *fp = open_memstream(&text, &size);

	if (fp == NULL)
		return NULL;
	fprintf(fp, "%ld", run);
	for (int i = 0; i < s->nvars; i++) {
		sweep_fmt_exact(x[i], v, sizeof v);
		fprintf(fp, ",%s", v);
	}
	for (int t = 0; t < a->ntorso; t++) {
		for (size_t r = 0; r < tl_metric_ndefs; r++) {
			double y = ok ? tl_metric_defs[r].get(&m[t]) : NAN;
			fputc(',', fp);
			if (!isnan(y))
				fprintf(fp, "%.10g", y);
		}
		fputc(',', fp);
		if (ok)
			cli_csv_string(fp, tl_rot_pattern_name(m[t].rot_pattern));
		fprintf(fp, ",%s", ok && m[t].nkm.max > 0 ? tl_nkm_case_names[m[t].nkm.which] : "");
	}
	if (a->ntorso == 2) {   /* both torsos: the distance to the paper (paper.h) */
		tl_paper_distance d;
		int f = a->torso[0] == TL_TORSO_FLEXIBLE ? 0 : 1;
		if (ok) {
			double q[5];
			tl_paper_distance_of(&m[f], &m[1 - f], NULL, &d);
			q[0] = d.peak;
			q[1] = d.slope;
			q[2] = d.c1f;
			q[3] = d.c1r;
			q[4] = d.distance;
			for (int i = 0; i < 4; i++) {
				fputc(',', fp);
				if (!isnan(q[i]))
					fprintf(fp, "%.10g", q[i]);
			}
			fprintf(fp, ",%d,", d.patterns);
			if (!isnan(q[4]))
				fprintf(fp, "%.10g", q[4]);
			fprintf(fp, ",%d", d.accept);
		} else {
			fputs(",,,,,,,", fp);
		}
	}
	fputc(',', fp);
	if (ok) {
		fputs("ok", fp);
	} else {
		/* one line whatever the message: the file is read line by line */
		char one[TL_ERROR_MAX + 32];
		snprintf(one, sizeof one, "%s", why);
		for (char *c = one; *c; c++)
			if (*c == '\n' || *c == '\r')
				*c = ' ';
		cli_csv_string(fp, one);
	}
	fputc('\n', fp);
	if (fclose(fp) != 0) {
		free(text);
		return NULL;
	}
	return text;
}

/* ---- the inputs and one run ------------------------------------------------ */

void
sweep_run_point(const tl_study *s, const sweep_args *a, const sweep_inputs *in, long run,
		const double *x, tl_model *m, tl_seat *seat, tl_pulse *p, tl_impact **ws,
		char **row)
{
	tl_impact_metrics mt[2];
	tl_error err;
	char why[TL_ERROR_MAX + 16] = "";
	int ok = 1;

	*m = in->model;
	*seat = in->seat;
	tl_pulse_init(p);
	if (tl_pulse_copy(p, &in->pulse, &err) != TL_OK ||
	    tl_study_apply_values(s, x, seat, m, p, &err) != TL_OK) {
		ok = 0;
		snprintf(why, sizeof why, "%s", err.text);
	}
	for (int t = 0; ok && t < a->ntorso; t++) {
		tl_impact_opts o;
		tl_impact_opts_default(&o);
		o.torso = a->torso[t];
		o.rate = a->rate;
		o.duration = a->duration / 1e3;
		o.tol = a->tol;
		if (tl_study_impact(m, seat, p, &o, &ws[t], &mt[t], &err) != TL_OK) {
			ok = 0;
			snprintf(why, sizeof why, "%s%s%s", a->ntorso > 1 ? torso_name(a->torso[t]) : "",
				 a->ntorso > 1 ? ": " : "", err.text);
		}
	}
	tl_pulse_done(p);
	*row = sweep_format_row(run, s, x, a, mt, ok, why);
}

/* ---- the header -------------------------------------------------------------- */

static int
file_line(FILE *fp, const char *what, const char *path)
{
	uint64_t h;
	tl_error err;

	if (tl_file_fnv1a64(path, &h, &err) != TL_OK)
		return cli_fail(&err);
	fprintf(fp, "# %s: %s fnv1a64=%016" PRIx64 "\n", what, path, h);
	return 0;
}

/*
 * The header: everything that decides the rows (the command as parsed,
 * the files and their checksums, the design, the values), the shard when
 * there is one, then the column line.  Written into a memory buffer so
 * that --resume can compare it with the file's.
 */
int
sweep_format_header(const tl_study *s, const sweep_args *a, const sweep_inputs *in, char **text)
{
	size_t size = 0;
	FILE *fp = open_memstream(text, &size);
	char d[256], lo[40], hi[40];
	int rc = 0;

	if (fp == NULL)
		return TL_EXIT_SOFTWARE;
	fprintf(fp, "# torsolab %s sweep: one row per run (torsolab(1), SWEEP FILES)\n",
		PACKAGE_VERSION);
	if (s->design == TL_DESIGN_OPTIMISE) {
		fprintf(fp, "# command: torsolab sweep --optimise=%s", a->optimise);
		for (int j = 0; j < a->nconstraint; j++)
			fprintf(fp, " --constraint '%s'", a->constraint[j]);
		fprintf(fp, " --budget %ld --step %.10g --xtol %.10g --near %.10g", a->budget,
			a->step, a->xtol, a->near);
		if (a->starts > 1)
			fprintf(fp, " --starts %d", a->starts);
	} else {
		fprintf(fp, "# command: torsolab sweep --design %s", tl_design_name(s->design));
	}
	if (s->design != TL_DESIGN_GRID && s->design != TL_DESIGN_OPTIMISE)
		fprintf(fp, " -n %ld", s->n);
	if (s->design == TL_DESIGN_LHS || (s->design == TL_DESIGN_SALTELLI && s->base_random))
		fprintf(fp, " --seed %" PRIu64, s->seed);
	if (s->design == TL_DESIGN_SALTELLI)
		fprintf(fp, " --base %s", s->base_random ? "random" : "sobol");
	fprintf(fp, " --torso %s", a->ntorso == 2 ? "both" : torso_name(a->torso[0]));
	for (int i = 0; i < s->nvars; i++) {
		sweep_fmt_exact(s->var[i].range.low, lo, sizeof lo);
		sweep_fmt_exact(s->var[i].range.high, hi, sizeof hi);
		fprintf(fp, " --vary '%s=%s:%s", s->var[i].range.name, lo, hi);
		if (s->design == TL_DESIGN_GRID)
			fprintf(fp, ":%d", s->var[i].levels);
		fputc('\'', fp);
	}
	fprintf(fp, " --rate %.10g --duration %.10g --tol %.10g\n", a->rate, a->duration, a->tol);
	if ((rc = file_line(fp, "model", in->model.path)) == 0 &&
	    (rc = file_line(fp, "seat", in->seat.path)) == 0 &&
	    (rc = file_line(fp, "pulse", in->pulse.path)) == 0 && in->have_ranges)
		rc = file_line(fp, "ranges", in->ranges_path);
	if (rc != 0) {
		fclose(fp);
		free(*text);
		*text = NULL;
		return rc;
	}
	tl_study_format_design(s, d, sizeof d);
	fprintf(fp, "# design: %s\n", d);
	for (int i = 0; i < s->nvars; i++) {
		const tl_range *r = &s->var[i].range;
		const char *unit = tl_range_unit(r);
		sweep_fmt_exact(r->low, lo, sizeof lo);
		sweep_fmt_exact(r->high, hi, sizeof hi);
		fprintf(fp, "# value %s: %s [%s]", r->name, tl_range_file_name(r->file),
			r->section[0]);
		for (int k = 1; k < r->nsections; k++)
			fprintf(fp, ", [%s]", r->section[k]);
		fprintf(fp, " %s from %s to %s%s%s\n", r->key[0], lo, hi, unit[0] ? " " : "", unit);
	}
	fprintf(fp, "# metric units:");
	for (size_t r = 0; r < tl_metric_ndefs; r++)
		fprintf(fp, " %s %s;", tl_metric_defs[r].name,
			tl_metric_defs[r].unit[0] ? tl_metric_defs[r].unit : "1");
	fprintf(fp, " failed runs have no metrics, status says why\n");
	if (a->ntorso == 2)
		fprintf(fp, "# paper: the goal's distance (rigid vs flexible T1 peak and 10-90 %% slope "
			"along sled x minus +%g / +%g %%, points; C1-T1 max minus %g / %g mm; "
			"patterns 1 when both are the paper's; distance = max(|points| / %g, "
			"|mm| / %g); accept = distance <= 1 and patterns)\n",
			tl_paper_figures[TL_PAPER_T1_PEAK].value,
			tl_paper_figures[TL_PAPER_T1_SLOPE].value,
			tl_paper_figures[TL_PAPER_C1T1_FLEXIBLE].value,
			tl_paper_figures[TL_PAPER_C1T1_RIGID].value, TL_PAPER_GOAL_POINTS,
			TL_PAPER_GOAL_C1T1_MM);
	if (a->shard_n > 1)
		fprintf(fp, "# shard: %d/%d\n", a->shard_k, a->shard_n);
	fprintf(fp, "run");
	for (int i = 0; i < s->nvars; i++) {
		fputc(',', fp);
		cli_csv_string(fp, s->var[i].range.name);
	}
	for (int t = 0; t < a->ntorso; t++) {
		const char *tn = torso_name(a->torso[t]);
		for (size_t r = 0; r < tl_metric_ndefs; r++)
			fprintf(fp, ",%s.%s", tn, tl_metric_defs[r].name);
		fprintf(fp, ",%s.head_torso_rotation_pattern,%s.nkm_case", tn, tn);
	}
	if (a->ntorso == 2)
		fprintf(fp, ",%s", PAPER_COLUMNS);
	fprintf(fp, ",status\n");
	if (fclose(fp) != 0)
		return TL_EXIT_SOFTWARE;
	return 0;
}

/* ---- options ------------------------------------------------------------------ */

static int
parse_real(const char *opt, const char *arg, double lo, double hi, double *out)
{
	if (tl_parse_real(arg, out) != 0 || !(*out >= lo && *out <= hi))
		return cli_usage(CMD, "%s takes a number from %g to %g, not '%s'", opt, lo, hi, arg);
	return 0;
}

static int
parse_long(const char *opt, const char *arg, long lo, long hi, long *out)
{
	char *end;

	errno = 0;
	*out = strtol(arg, &end, 10);
	if (end == arg || *end || errno || *out < lo || *out > hi)
		return cli_usage(CMD, "%s takes a whole number from %ld to %ld, not '%s'", opt, lo,
				 hi, arg);
	return 0;
}

static int
parse_args(int argc, char **argv, sweep_args *a)
{
	static const struct option longopts[] = {
		{ "model", required_argument, NULL, 'm' },
		{ "seat", required_argument, NULL, OPT_SEAT },
		{ "pulse", required_argument, NULL, OPT_PULSE },
		{ "torso", required_argument, NULL, OPT_TORSO },
		{ "design", required_argument, NULL, OPT_DESIGN },
		{ "vary", required_argument, NULL, OPT_VARY },
		{ "ranges", optional_argument, NULL, OPT_RANGES },
		{ "levels", required_argument, NULL, OPT_LEVELS },
		{ "runs", required_argument, NULL, OPT_N },
		{ "seed", required_argument, NULL, OPT_SEED },
		{ "base", required_argument, NULL, OPT_BASE },
		{ "jobs", required_argument, NULL, OPT_JOBS },
		{ "shard", required_argument, NULL, OPT_SHARD },
		{ "output", required_argument, NULL, OPT_OUT },
		{ "force", no_argument, NULL, OPT_FORCE },
		{ "resume", required_argument, NULL, OPT_RESUME },
		{ "merge", no_argument, NULL, OPT_MERGE },
		{ "analyse", required_argument, NULL, OPT_ANALYSE },
		{ "analyze", required_argument, NULL, OPT_ANALYSE },
		{ "bootstrap", required_argument, NULL, OPT_BOOT },
		{ "level", required_argument, NULL, OPT_CONF },
		{ "rate", required_argument, NULL, OPT_RATE },
		{ "duration", required_argument, NULL, OPT_DURATION },
		{ "tol", required_argument, NULL, OPT_TOL },
		{ "accept", required_argument, NULL, OPT_ACCEPT },
		{ "abc-points", required_argument, NULL, OPT_ABC_POINTS },
		{ "abc-mm", required_argument, NULL, OPT_ABC_MM },
		{ "bins", required_argument, NULL, OPT_BINS },
		{ "optimise", optional_argument, NULL, OPT_OPTIMISE },
		{ "optimize", optional_argument, NULL, OPT_OPTIMISE },
		{ "constraint", required_argument, NULL, OPT_CONSTRAINT },
		{ "budget", required_argument, NULL, OPT_BUDGET },
		{ "step", required_argument, NULL, OPT_STEP },
		{ "xtol", required_argument, NULL, OPT_XTOL },
		{ "near", required_argument, NULL, OPT_NEAR },
		{ "starts", required_argument, NULL, OPT_STARTS },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 }
	};
	long v;
	int c;
	long cores = sysconf(_SC_NPROCESSORS_ONLN);

	memset(a, 0, sizeof *a);
	a->mo = (cli_model_opts)CLI_MODEL_OPTS_INIT;
	a->torso[0] = TL_TORSO_FLEXIBLE;
	a->ntorso = 1;
	a->design = TL_DESIGN_GRID;
	a->n = SWEEP_DEFAULT_N;
	a->seed = 1;
	a->levels = SWEEP_DEFAULT_LEVELS;
	a->jobs = cores >= 1 ? (int)(cores < SWEEP_MAX_JOBS ? cores : SWEEP_MAX_JOBS) : 1;
	a->shard_n = 1;
	a->nboot = SWEEP_DEFAULT_BOOT;
	a->level = SWEEP_DEFAULT_LEVEL;
	a->rate = 10000.0;
	a->duration = CLI_DURATION_DEFAULT;
	a->tol = 1e-5;
	a->abc_tol = tl_paper_goal;
	a->bins = SWEEP_DEFAULT_BINS;
	a->budget = 200;
	a->step = 0.1;
	a->xtol = 1e-3;
	a->near = 0.02;
	a->starts = 1;
	optind = 1;
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":m:s:p:j:o:n:h", longopts, NULL)) != -1) {
		switch (c) {
		case 'm': a->mo.model = optarg; break;
		case OPT_SEAT: a->seat = optarg; break;
		case OPT_PULSE: a->pulse = optarg; break;
		case OPT_TORSO:
			if (strcmp(optarg, "both") == 0) {
				a->torso[0] = TL_TORSO_FLEXIBLE;
				a->torso[1] = TL_TORSO_RIGID;
				a->ntorso = 2;
			} else if ((a->torso[0] = cli_parse_torso(optarg)) >= 0) {
				a->ntorso = 1;
			} else {
				return cli_usage(CMD, "--torso takes flexible, rigid or both, not '%s'",
						 optarg);
			}
			break;
		case OPT_DESIGN:
			a->design_given = 1;
			if (tl_design_parse(optarg, &a->design) != 0 || a->design == TL_DESIGN_OPTIMISE)
				return cli_usage(CMD, "--design takes grid, lhs, sobol or saltelli, not "
						 "'%s'", optarg);
			break;
		case OPT_VARY:
			if (a->nvary == MAX_VARY)
				return cli_usage(CMD, "at most %d --vary", MAX_VARY);
			a->vary[a->nvary++] = optarg;
			break;
		case OPT_RANGES:
			a->use_ranges = 1;
			a->ranges = optarg;
			break;
		case OPT_LEVELS:
			if (parse_long("--levels", optarg, 2, 100000, &v))
				return TL_EXIT_USAGE;
			a->levels_given = 1;
			a->levels = (int)v;
			break;
		case OPT_N:
			if (parse_long("-n", optarg, 1, TL_STUDY_MAX_RUNS, &a->n))
				return TL_EXIT_USAGE;
			a->n_given = 1;
			break;
		case OPT_SEED: {
			char *end;
			errno = 0;
			a->seed = strtoull(optarg, &end, 10);
			if (end == optarg || *end || errno || optarg[0] == '-')
				return cli_usage(CMD, "--seed takes a whole number from 0 to 2^64-1, "
						 "not '%s'", optarg);
			a->seed_given = 1;
			break;
		}
		case OPT_BASE:
			a->base_given = 1;
			if (strcmp(optarg, "sobol") == 0)
				a->base_random = 0;
			else if (strcmp(optarg, "random") == 0)
				a->base_random = 1;
			else
				return cli_usage(CMD, "--base takes sobol or random, not '%s'", optarg);
			break;
		case OPT_JOBS:
			if (parse_long("-j", optarg, 1, SWEEP_MAX_JOBS, &v))
				return TL_EXIT_USAGE;
			a->jobs_given = 1;
			a->jobs = (int)v;
			break;
		case OPT_SHARD: {
			int k, n, used = 0;
			if (sscanf(optarg, "%d/%d%n", &k, &n, &used) != 2 || optarg[used] != '\0' ||
			    n < 1 || k < 0 || k >= n)
				return cli_usage(CMD, "--shard takes K/N with 0 <= K < N, not '%s'",
						 optarg);
			a->shard_k = k;
			a->shard_n = n;
			break;
		}
		case OPT_OUT: a->out = optarg; break;
		case OPT_FORCE: a->force = 1; break;
		case OPT_RESUME: a->resume = optarg; break;
		case OPT_MERGE: a->merge = 1; break;
		case OPT_ANALYSE: a->analyse = optarg; break;
		case OPT_ACCEPT: a->accept = optarg; break;
		case OPT_ABC_POINTS:
			if (parse_real("--abc-points", optarg, 1e-6, 1e6, &a->abc_tol.points))
				return TL_EXIT_USAGE;
			break;
		case OPT_ABC_MM:
			if (parse_real("--abc-mm", optarg, 1e-6, 1e6, &a->abc_tol.c1t1_mm))
				return TL_EXIT_USAGE;
			break;
		case OPT_BINS:
			if (parse_long("--bins", optarg, 0, 1000, &v))
				return TL_EXIT_USAGE;
			a->bins = (int)v;
			break;
		case OPT_BOOT:
			if (parse_long("--bootstrap", optarg, 0, 100000, &v))
				return TL_EXIT_USAGE;
			a->nboot = (int)v;
			break;
		case OPT_CONF:
			if (parse_real("--level", optarg, 0.5, 0.999, &a->level))
				return TL_EXIT_USAGE;
			break;
		case OPT_RATE:
			if (parse_real("--rate", optarg, 100, 1e6, &a->rate))
				return TL_EXIT_USAGE;
			break;
		case OPT_DURATION:
			if (parse_real("--duration", optarg, CLI_DURATION_MIN, CLI_DURATION_MAX,
				       &a->duration))
				return TL_EXIT_USAGE;
			break;
		case OPT_TOL:
			if (parse_real("--tol", optarg, 1e-12, 1e-3, &a->tol))
				return TL_EXIT_USAGE;
			break;
		case OPT_OPTIMISE:
			a->optimise = optarg && optarg[0] ? optarg : SWEEP_OPT_METRIC;
			break;
		case OPT_CONSTRAINT:
			if (a->nconstraint == SWEEP_MAX_CONSTRAINTS)
				return cli_usage(CMD, "at most %d --constraint", SWEEP_MAX_CONSTRAINTS);
			a->constraint[a->nconstraint++] = optarg;
			a->opt_given = 1;
			break;
		case OPT_BUDGET:
			if (parse_long("--budget", optarg, 2, 1000000, &a->budget))
				return TL_EXIT_USAGE;
			a->opt_given = 1;
			break;
		case OPT_STEP:
			if (parse_real("--step", optarg, 1e-6, 1, &a->step))
				return TL_EXIT_USAGE;
			a->opt_given = 1;
			break;
		case OPT_XTOL:
			if (parse_real("--xtol", optarg, 1e-12, 0.5, &a->xtol))
				return TL_EXIT_USAGE;
			a->opt_given = 1;
			break;
		case OPT_NEAR:
			if (parse_real("--near", optarg, 0, 1, &a->near))
				return TL_EXIT_USAGE;
			a->opt_given = 1;
			break;
		case OPT_STARTS:
			if (parse_long("--starts", optarg, 1, TL_OPT_MAX_STARTS, &v))
				return TL_EXIT_USAGE;
			a->starts = (int)v;
			a->opt_given = 1;
			break;
		default:
			return cli_bad_option(CMD, c, argv);
		}
	}
	if (a->optimise) {
		if (a->merge || a->analyse || a->resume || a->accept)
			return cli_usage(CMD, "--optimise goes without --merge, --analyse, --accept and "
					 "--resume");
		if (a->design_given || a->n_given || a->seed_given || a->base_given ||
		    a->levels_given || a->shard_n > 1 || a->jobs_given)
			return cli_usage(CMD, "--optimise runs its own search, one run after another: "
					 "--design, -n, --seed, --base, --levels, --shard and -j do "
					 "not apply");
		a->design = TL_DESIGN_OPTIMISE;
	} else if (a->opt_given) {
		return cli_usage(CMD, "--constraint, --budget, --step, --xtol, --near and --starts belong to "
				 "--optimise");
	}
	if (a->merge + (a->analyse != NULL) + (a->resume != NULL) + (a->accept != NULL) > 1)
		return cli_usage(CMD, "--merge, --analyse, --accept and --resume go alone");
	if (!a->merge && optind < argc)
		return cli_usage(CMD, "unexpected argument '%s'%s", argv[optind],
				 a->optimise ? " (a metric goes --optimise=METRIC)" : "");
	if (a->merge && optind == argc)
		return cli_usage(CMD, "--merge needs the shard files");
	if (a->resume && a->out)
		return cli_usage(CMD, "--resume writes its own file (no -o)");
	return 0;
}

/* ---- the design from the options ------------------------------------------ */

static const tl_range *
find_range(const sweep_inputs *in, const char *name)
{
	if (!in->have_ranges)
		return NULL;
	for (int i = 0; i < in->ranges.n; i++)
		if (strcmp(in->ranges.r[i].name, name) == 0)
			return &in->ranges.r[i];
	return NULL;
}

/* A ranges file's range with the same place as r (one section, same key), or NULL. */
static const tl_range *
range_at(const sweep_inputs *in, const tl_range *r)
{
	for (int i = 0; in->have_ranges && i < in->ranges.n; i++) {
		const tl_range *g = &in->ranges.r[i];
		if (g->file == r->file && g->nsections == 1 &&
		    strcmp(g->section[0], r->section[0]) == 0 && strcmp(g->key[0], r->key[0]) == 0)
			return g;
	}
	return NULL;
}

/* --vary NAME[=LOW:HIGH[:N]] into the study. */
static int
add_vary(const char *spec, const sweep_args *a, const sweep_inputs *in, tl_study *s)
{
	char name[TL_NAME_MAX], rest[128];
	const char *eq = strchr(spec, '=');
	size_t len = eq ? (size_t)(eq - spec) : strlen(spec);
	const tl_range *known;
	tl_range r;
	tl_error err;
	double low, high;
	int levels = a->levels;

	if (len == 0 || len >= sizeof name)
		return cli_usage(CMD, "--vary '%s': NAME[=LOW:HIGH[:N]]", spec);
	memcpy(name, spec, len);
	name[len] = '\0';
	known = find_range(in, name);
	if (known) {
		r = *known;
	} else if (tl_range_parse_name(name, &in->model, &in->seat,
				       in->have_ranges ? &in->ranges : NULL, &r, &err) != TL_OK) {
		/* any name of a parameter (paramref.h): T6.stiffness, seat:backrest.mass, ... */
		cli_error("--vary: %s%s", err.text,
			  in->have_ranges ? "" : " (range names need a ranges file: --ranges)");
		return TL_EXIT_USAGE;
	} else if ((known = range_at(in, &r)) != NULL) {
		r.low = known->low;
		r.high = known->high;
	}
	low = r.low;
	high = r.high;
	if (eq) {
		char *p, *q;
		int nf;
		if (strlen(eq + 1) >= sizeof rest)
			return cli_usage(CMD, "--vary '%s': too long", spec);
		snprintf(rest, sizeof rest, "%s", eq + 1);
		p = strchr(rest, ':');
		q = p ? strchr(p + 1, ':') : NULL;
		if (p)
			*p++ = '\0';
		if (q)
			*q++ = '\0';
		nf = 1 + (p != NULL) + (q != NULL);
		if (nf < 2 || tl_parse_real(rest, &low) != 0 || tl_parse_real(p, &high) != 0)
			return cli_usage(CMD, "--vary '%s': NAME=LOW:HIGH[:N]", spec);
		if (q) {
			long n;
			if (parse_long("--vary's N", q, 2, 100000, &n))
				return TL_EXIT_USAGE;
			if (a->design != TL_DESIGN_GRID)
				return cli_usage(CMD, "--vary '%s': levels belong to a grid design",
						 spec);
			levels = (int)n;
		}
	} else if (!(low < high)) {
		cli_error("--vary %s: no range of it in %s; give NAME=LOW:HIGH", name,
			  in->have_ranges ? in->ranges_path : "any ranges file (--ranges)");
		return TL_EXIT_USAGE;
	}
	/* the value must exist in the files read */
	{
		double now;
		if (tl_range_get_in(&r, &in->seat, &in->model, &in->pulse, &now, &err) != TL_OK) {
			cli_error("--vary %s: %s", name, err.text);
			return TL_EXIT_DATAERR;
		}
	}
	if (tl_study_add(s, &r, low, high, levels, &err) != TL_OK) {
		cli_error("--vary %s: %s", name, err.text);
		return TL_EXIT_USAGE;
	}
	return 0;
}

int
sweep_load_inputs(const sweep_args *a, sweep_inputs *in)
{
	tl_gravity_mode grav;
	tl_error err;
	int rc;

	tl_pulse_init(&in->pulse);
	if ((rc = cli_load_model(CMD, &a->mo, &in->model, &grav)) != 0 ||
	    (rc = cli_load_seat(a->seat, &in->seat)) != 0 ||
	    (rc = cli_load_pulse(a->pulse, &in->pulse)) != 0)
		return rc;
	/* range names are looked up in the ranges file: the one named, else the shipped one */
	if (a->use_ranges || a->ranges || a->nvary > 0) {
		const char *name = a->ranges ? a->ranges : TL_DEFAULT_RANGES;
		if (a->ranges && strchr(a->ranges, '/'))
			snprintf(in->ranges_path, sizeof in->ranges_path, "%s", a->ranges);
		else if (a->ranges && tl_file_exists(a->ranges))
			snprintf(in->ranges_path, sizeof in->ranges_path, "%s", a->ranges);
		else if (tl_data_find("ranges", name, NULL, in->ranges_path,
				      sizeof in->ranges_path, &err) != TL_OK)
			return cli_fail(&err);
		if (tl_ranges_read(in->ranges_path, &in->ranges, &err) != TL_OK)
			return cli_fail(&err);
		in->have_ranges = 1;
	}
	return 0;
}

int
sweep_build_study(const sweep_args *a, sweep_inputs *in, tl_study *s)
{
	tl_error err;
	int rc;

	tl_study_init(s, a->design);
	s->n = a->n;
	s->seed = a->seed;
	s->base_random = a->base_random;
	if (a->use_ranges)
		for (int i = 0; i < in->ranges.n; i++) {
			const tl_range *r = &in->ranges.r[i];
			double now;
			/* --vary of the same name below replaces it */
			int again = 0;
			for (int k = 0; k < a->nvary; k++) {
				size_t len = strcspn(a->vary[k], "=");
				again |= strlen(r->name) == len && strncmp(a->vary[k], r->name, len) == 0;
			}
			if (again)
				continue;
			if (tl_range_get_in(r, &in->seat, &in->model, &in->pulse, &now, &err) != TL_OK) {
				cli_error("%s:%d: %s", in->ranges_path, r->line, err.text);
				return TL_EXIT_DATAERR;
			}
			if (tl_study_add(s, r, r->low, r->high, a->levels, &err) != TL_OK) {
				cli_error("%s: %s", in->ranges_path, err.text);
				return TL_EXIT_DATAERR;
			}
		}
	for (int k = 0; k < a->nvary; k++)
		if ((rc = add_vary(a->vary[k], a, in, s)) != 0)
			return rc;
	if (a->optimise)
		return 0;       /* the search makes the runs */
	if (tl_study_build(s, &err) != TL_OK) {
		cli_error("%s", err.text);
		return err.status == TL_ERR_NOMEM ? TL_EXIT_SOFTWARE : TL_EXIT_USAGE;
	}
	return 0;
}

/* ---- workers and the reorder buffer ---------------------------------------- */

typedef struct worker {
	pid_t pid;
	int fd;                 /* read end; -1 when closed */
	char *buf;              /* a partial line */
	size_t len, cap;
} worker;

static void
worker_main(const tl_study *s, const sweep_args *a, const sweep_inputs *in, const long *pending,
	    long npending, int w, int nw, int fd)
{
	tl_model *m = malloc(sizeof *m);
	tl_seat *seat = malloc(sizeof *seat);
	tl_impact *ws[2] = { NULL, NULL };  /* one workspace a torso, reused run to run */
	tl_pulse p;

	signal(SIGINT, SIG_DFL);
	signal(SIGTERM, SIG_DFL);
	if (m == NULL || seat == NULL)
		_exit(TL_EXIT_SOFTWARE);
	for (long i = w; i < npending; i += nw) {
		char *row = NULL;
		size_t n, done = 0;
		sweep_run_point(s, a, in, pending[i], tl_study_point(s, pending[i]), m, seat, &p, ws,
				&row);
		if (row == NULL)
			_exit(TL_EXIT_SOFTWARE);
		n = strlen(row);
		while (done < n) {
			ssize_t k = write(fd, row + done, n - done);
			if (k < 0 && errno == EINTR)
				continue;
			if (k <= 0)
				_exit(TL_EXIT_SOFTWARE);
			done += (size_t)k;
		}
		free(row);
	}
	tl_impact_free(ws[0]);
	tl_impact_free(ws[1]);
	_exit(0);
}

static double
now_s(void)
{
	struct timespec t;

	clock_gettime(CLOCK_MONOTONIC, &t);
	return t.tv_sec + t.tv_nsec * 1e-9;
}

static void
progress(long done, long total, double t0, int final)
{
	double el = now_s() - t0, rate = el > 0 ? done / el : 0;
	double eta = rate > 0 ? (total - done) / rate : 0;

	fprintf(stderr, "\rtorsolab sweep: %ld/%ld runs, %.1f runs/s, ETA %ld:%02ld   %s", done,
		total, rate, (long)eta / 60, (long)eta % 60, final ? "\n" : "");
}

/* Take the complete lines of w's buffer into rows[] (by their run numbers). */
static int
take_lines(worker *w, char **rows, long nruns, long *got)
{
	char *start = w->buf, *nl;

	while ((nl = memchr(start, '\n', w->len - (size_t)(start - w->buf))) != NULL) {
		size_t n = (size_t)(nl - start) + 1;
		long run = strtol(start, NULL, 10);
		if (run < 0 || run >= nruns || rows[run] != NULL)
			return -1;
		rows[run] = malloc(n + 1);
		if (rows[run] == NULL)
			return -1;
		memcpy(rows[run], start, n);
		rows[run][n] = '\0';
		(*got)++;
		start = nl + 1;
	}
	w->len -= (size_t)(start - w->buf);
	memmove(w->buf, start, w->len);
	return 0;
}

/*
 * Run the runs pending[0..npending-1] on nw workers; write the shard's rows
 * (order[0..norder-1], some already in rows[] from --resume) to fp in order.
 * Returns 0, TL_EXIT_INTERRUPTED, or an exit status after a message.
 */
static int
run_all(const tl_study *s, const sweep_args *a, const sweep_inputs *in, const long *pending,
	long npending, const long *order, long norder, char **rows, FILE *fp)
{
	int nw = a->jobs < npending ? a->jobs : (int)(npending > 0 ? npending : 1);
	worker *wk = calloc((size_t)nw, sizeof *wk);
	struct pollfd *pfd = calloc((size_t)nw, sizeof *pfd);
	long got = 0, next = 0, written = 0;
	int open_fds = 0, rc = 0, tty = isatty(STDERR_FILENO);
	double t0 = now_s(), shown = 0;

	if (wk == NULL || pfd == NULL) {
		free(wk);
		free(pfd);
		cli_error("out of memory");
		return TL_EXIT_SOFTWARE;
	}
	fflush(fp);
	fflush(stdout);
	fflush(stderr);
	for (int w = 0; w < nw && npending > 0; w++) {
		int p[2];
		if (pipe(p) != 0) {
			cli_error("cannot make a pipe: %s", strerror(errno));
			rc = TL_EXIT_SOFTWARE;
			break;
		}
		wk[w].pid = fork();
		if (wk[w].pid < 0) {
			cli_error("cannot start a worker: %s", strerror(errno));
			close(p[0]);
			close(p[1]);
			rc = TL_EXIT_SOFTWARE;
			break;
		}
		if (wk[w].pid == 0) {
			close(p[0]);
			for (int k = 0; k < w; k++)
				if (wk[k].fd >= 0)
					close(wk[k].fd);
			worker_main(s, a, in, pending, npending, w, nw, p[1]);
		}
		close(p[1]);
		wk[w].fd = p[0];
		open_fds++;
	}
	while (rc == 0 && open_fds > 0) {
		int n = 0;
		if (stop_signal)
			break;
		for (int w = 0; w < nw; w++)
			if (wk[w].fd >= 0) {
				pfd[n].fd = wk[w].fd;
				pfd[n].events = POLLIN;
				n++;
			}
		if (poll(pfd, (nfds_t)n, 200) < 0) {
			if (errno == EINTR)
				continue;
			cli_error("poll: %s", strerror(errno));
			rc = TL_EXIT_SOFTWARE;
			break;
		}
		for (int w = 0, i = 0; w < nw; w++) {
			ssize_t k;
			if (wk[w].fd < 0)
				continue;
			if (!(pfd[i++].revents & (POLLIN | POLLHUP | POLLERR)))
				continue;
			if (wk[w].cap - wk[w].len < 4096) {
				size_t cap = wk[w].cap ? 2 * wk[w].cap : 16384;
				char *b = realloc(wk[w].buf, cap);
				if (b == NULL) {
					rc = TL_EXIT_SOFTWARE;
					break;
				}
				wk[w].buf = b;
				wk[w].cap = cap;
			}
			k = read(wk[w].fd, wk[w].buf + wk[w].len, wk[w].cap - wk[w].len - 1);
			if (k < 0 && errno == EINTR)
				continue;
			if (k <= 0) {
				close(wk[w].fd);
				wk[w].fd = -1;
				open_fds--;
				continue;
			}
			wk[w].len += (size_t)k;
			if (take_lines(&wk[w], rows, s->nruns, &got) != 0) {
				cli_error("internal error: a worker sent a bad row");
				rc = TL_EXIT_SOFTWARE;
			}
		}
		while (next < norder && rows[order[next]] != NULL) {
			fputs(rows[order[next]], fp);
			next++;
			written++;
		}
		if (tty && now_s() - shown > PROGRESS_PERIOD) {
			progress(got, npending, t0, 0);
			shown = now_s();
		}
	}
	if (stop_signal || rc != 0) {
		for (int w = 0; w < nw; w++)
			if (wk[w].pid > 0)
				kill(wk[w].pid, SIGTERM);
	}
	/* reap every worker; one that failed is an internal error unless we stopped it */
	for (int w = 0; w < nw; w++) {
		int status;
		if (wk[w].pid <= 0)
			continue;
		while (waitpid(wk[w].pid, &status, 0) < 0 && errno == EINTR)
			;
		if (!stop_signal && rc == 0 && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
			cli_error("a worker failed (%s %d)",
				  WIFSIGNALED(status) ? "signal" : "status",
				  WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
			rc = TL_EXIT_SOFTWARE;
		}
		if (wk[w].fd >= 0)
			close(wk[w].fd);
		free(wk[w].buf);
	}
	if (tty && npending > 0)
		progress(got, npending, t0, 1);
	free(wk);
	free(pfd);
	if (rc == 0 && stop_signal)
		rc = TL_EXIT_INTERRUPTED;
	/* whatever happened, the finished rows go out in order, gaps left out */
	for (; next < norder; next++)
		if (rows[order[next]] != NULL) {
			fputs(rows[order[next]], fp);
			written++;
		}
	if (written < norder)
		fprintf(fp, "# incomplete: %ld of %ld runs (torsolab sweep --resume FILE "
			"completes it)\n", written, norder);
	if (rc == 0 && written < norder) {
		cli_error("%ld of %ld runs missing", norder - written, norder);
		rc = TL_EXIT_SOFTWARE;
	}
	return rc;
}

/* ---- sweep ---------------------------------------------------------------------- */

char *
sweep_header_text(const tl_study_file *f, int drop_shard)
{
	size_t size = 0;
	char *text = NULL;
	FILE *fp = open_memstream(&text, &size);

	if (fp == NULL)
		return NULL;
	for (int i = 0; i < f->nheader; i++) {
		if (strncmp(f->header[i], "# incomplete:", 13) == 0)
			continue;
		if (drop_shard && strncmp(f->header[i], "# shard:", 8) == 0)
			continue;
		fprintf(fp, "%s\n", f->header[i]);
	}
	fprintf(fp, "%s\n", f->columns);
	fclose(fp);
	return text;
}

int
sweep_first_difference(const char *a, const char *b, const char **la)
{
	int line = 1;
	const char *start = a;

	for (; *a && *a == *b; a++, b++)
		if (*a == '\n') {
			line++;
			start = a + 1;
		}
	*la = start;
	return line;
}

static int
do_sweep(const sweep_args *a)
{
	sweep_inputs *in = calloc(1, sizeof *in);
	tl_study s;
	tl_study_file old;
	char *header = NULL, **rows = NULL;
	long *order = NULL, *pending = NULL, norder = 0, npending = 0;
	tl_atomic_file af;
	FILE *fp = stdout;
	tl_error err;
	int rc, have_old = 0, atomic = 0;

	memset(&af, 0, sizeof af);
	tl_study_init(&s, a->design);
	if (in == NULL) {
		cli_error("out of memory");
		return TL_EXIT_SOFTWARE;
	}
	if ((rc = sweep_load_inputs(a, in)) != 0 || (rc = sweep_build_study(a, in, &s)) != 0 ||
	    (rc = sweep_format_header(&s, a, in, &header)) != 0)
		goto done;
	rows = calloc((size_t)s.nruns, sizeof *rows);
	order = malloc((size_t)s.nruns * sizeof *order);
	pending = malloc((size_t)s.nruns * sizeof *pending);
	if (rows == NULL || order == NULL || pending == NULL) {
		cli_error("out of memory (%ld runs)", s.nruns);
		rc = TL_EXIT_SOFTWARE;
		goto done;
	}
	for (long r = a->shard_k; r < s.nruns; r += a->shard_n)
		order[norder++] = r;
	if (a->resume) {
		char *oh;
		const char *la;
		if (tl_study_file_read(a->resume, &old, &err) != TL_OK) {
			rc = cli_fail(&err);
			goto done;
		}
		have_old = 1;
		oh = sweep_header_text(&old, 0);
		if (oh == NULL || strcmp(oh, header) != 0) {
			int line = oh ? sweep_first_difference(oh, header, &la) : 1;
			cli_error("%s: its header differs from this command's at header line %d (%.*s): "
				  "not this study", a->resume, line, oh ? (int)strcspn(la, "\n") : 0,
				  oh ? la : "");
			free(oh);
			rc = TL_EXIT_DATAERR;
			goto done;
		}
		free(oh);
		for (long i = 0; i < old.nrows; i++) {
			long run = old.row[i].run;
			if (run >= s.nruns || run % a->shard_n != a->shard_k || rows[run] != NULL) {
				cli_error("%s:%d: run %ld %s", a->resume, old.row[i].line, run,
					  rows[run < s.nruns ? run : 0] && run < s.nruns
						  ? "is there twice"
						  : "is not a run of this study");
				rc = TL_EXIT_DATAERR;
				goto done;
			}
			if (asprintf(&rows[run], "%s\n", old.row[i].text) < 0) {
				rows[run] = NULL;
				rc = TL_EXIT_SOFTWARE;
				goto done;
			}
		}
	}
	for (long i = 0; i < norder; i++)
		if (rows[order[i]] == NULL)
			pending[npending++] = order[i];
	if (a->out || a->resume) {
		if (tl_file_atomic_begin(&af, a->resume ? a->resume : a->out, a->force || a->resume,
					 &err) != TL_OK) {
			rc = cli_fail(&err);
			if (rc == TL_EXIT_NOINPUT || rc == TL_EXIT_DATAERR)
				rc = TL_EXIT_CANTCREAT;
			goto done;
		}
		atomic = 1;
		fp = af.fp;
	}
	fputs(header, fp);
	catch_stop();
	rc = run_all(&s, a, in, pending, npending, order, norder, rows, fp);
	if (rc == TL_EXIT_INTERRUPTED)
		cli_error("stopped by signal %d: wrote the finished runs%s%s", (int)stop_signal,
			  atomic ? " to " : "", atomic ? af.path : "");
	if (atomic) {
		tl_error e2;
		int keep = rc == 0 || rc == TL_EXIT_INTERRUPTED;
		if (keep && tl_file_atomic_commit(&af, &e2) != TL_OK) {
			cli_error("%s", e2.text);
			rc = TL_EXIT_CANTCREAT;
		} else if (!keep) {
			tl_file_atomic_abort(&af);
		}
		atomic = 0;
	} else if (fflush(stdout) != 0) {
		rc = TL_EXIT_CANTCREAT;
	}
done:
	if (atomic)
		tl_file_atomic_abort(&af);
	if (have_old)
		tl_study_file_done(&old);
	if (rows)
		for (long r = 0; r < s.nruns; r++)
			free(rows[r]);
	free(rows);
	free(order);
	free(pending);
	free(header);
	tl_study_done(&s);
	tl_pulse_done(&in->pulse);
	free(in);
	return rc;
}

int
cmd_sweep(int argc, char **argv)
{
	sweep_args a;
	int rc = parse_args(argc, argv, &a);

	if (rc != 0)
		return rc;
	if (a.merge)
		return sweep_merge(&a, argc - optind, argv + optind);
	if (a.analyse)
		return sweep_analyse(&a);
	if (a.accept)
		return sweep_accept(&a);
	if (a.optimise)
		return sweep_optimise(&a);
	return do_sweep(&a);
}
