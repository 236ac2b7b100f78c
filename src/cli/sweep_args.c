/*
 * sweep_args.c - `torsolab sweep`'s options into a sweep_args (sweep.h), and the
 * study they describe: the files read, each --vary and --ranges value, the
 * design's runs (the runs themselves: cmd_sweep.c).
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
	OPT_OPTIMISE, OPT_CONSTRAINT, OPT_CRITERION, OPT_BUDGET, OPT_STEP, OPT_XTOL, OPT_NEAR, OPT_STARTS
};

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

/* "--NAME" of an option's code (its first long name), for messages. */
static const char *
option_name(const struct option *lo, int code, char *buf, size_t size)
{
	for (int i = 0; lo[i].name; i++)
		if (lo[i].val == code) {
			snprintf(buf, size, "--%s", lo[i].name);
			return buf;
		}
	snprintf(buf, size, "-%c", code);
	return buf;
}

/*
 * Options that do nothing in the mode given are refused, not ignored (an
 * --analyse with --levels, a study with --bootstrap): a mode on a finished
 * file takes only its own options and -o/--force; a study and --optimise
 * take none of the file modes'.  0, or TL_EXIT_USAGE after the message.
 */
static int
options_of_mode(const sweep_args *a, const struct option *lo, const int *given, int ngiven)
{
	static const int merge_opts[] = { OPT_MERGE, OPT_OUT, OPT_FORCE, 0 };
	static const int analyse_opts[] = { OPT_ANALYSE, OPT_BOOT, OPT_CONF, OPT_SEED,
					    OPT_CRITERION, OPT_OUT, OPT_FORCE, 0 };
	static const int accept_opts[] = { OPT_ACCEPT, OPT_ABC_POINTS, OPT_ABC_MM, OPT_BINS,
					   OPT_OUT, OPT_FORCE, 0 };
	static const int file_only[] = { OPT_BOOT, OPT_CONF, OPT_ABC_POINTS, OPT_ABC_MM, OPT_BINS,
					 OPT_CRITERION, 0 };
	const int *allowed = a->merge ? merge_opts : a->analyse ? analyse_opts
					: a->accept ? accept_opts : NULL;
	const char *mode = a->merge ? "--merge" : a->analyse ? "--analyse" : a->accept ? "--accept"
			 : a->optimise ? "--optimise" : "a study";
	char name[64];

	for (int g = 0; g < ngiven; g++) {
		int ok = allowed == NULL;
		const int *list = allowed ? allowed : file_only;
		for (int i = 0; list[i]; i++)
			if (list[i] == given[g])
				ok = allowed != NULL;
		if (!ok)
			return cli_usage(CMD, "%s does not apply to %s%s", option_name(lo, given[g], name,
									 sizeof name),
					 mode, allowed ? " (it reads a finished study file)" : "");
	}
	return 0;
}

/*
 * Long on purpose: one getopt case per option of sweep (a table in code), then
 * the checks across options.
 */
int
sweep_parse_args(int argc, char **argv, sweep_args *a)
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
		{ "criterion", required_argument, NULL, OPT_CRITERION },
		{ "budget", required_argument, NULL, OPT_BUDGET },
		{ "step", required_argument, NULL, OPT_STEP },
		{ "xtol", required_argument, NULL, OPT_XTOL },
		{ "near", required_argument, NULL, OPT_NEAR },
		{ "starts", required_argument, NULL, OPT_STARTS },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 }
	};
	long v;
	int c, given[256], ngiven = 0;
	long cores = sysconf(_SC_NPROCESSORS_ONLN);
	tl_impact_opts lib;

	tl_impact_opts_default(&lib);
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
	a->rate = lib.rate;   /* the library's defaults (impact.h) */
	a->duration = CLI_DURATION_DEFAULT;
	a->tol = lib.tol;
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
		if (ngiven < (int)(sizeof given / sizeof given[0]))
			given[ngiven++] = c;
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
		case OPT_OUT: a->out = strcmp(optarg, "-") == 0 ? NULL : optarg; break;   /* - : stdout */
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
		case OPT_CRITERION:
			if (a->ncriterion == SWEEP_MAX_CONSTRAINTS)
				return cli_usage(CMD, "at most %d --criterion", SWEEP_MAX_CONSTRAINTS);
			a->criterion[a->ncriterion++] = optarg;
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
	if (a->ncriterion > 0 && a->analyse == NULL)
		return cli_usage(CMD, "--criterion belongs to --analyse FILE");
	if (a->merge + (a->analyse != NULL) + (a->resume != NULL) + (a->accept != NULL) > 1)
		return cli_usage(CMD, "--merge, --analyse, --accept and --resume go alone");
	if ((c = options_of_mode(a, longopts, given, ngiven)) != 0)
		return c;
	if (!a->merge && optind < argc)
		return cli_usage(CMD, "unexpected argument '%s'%s", argv[optind],
				 a->optimise ? " (a metric goes --optimise=METRIC)" : "");
	if (a->merge && optind == argc)
		return cli_usage(CMD, "--merge needs the shard files");
	if (a->resume && a->out)
		return cli_usage(CMD, "--resume writes its own file (no -o)");
	return 0;
}

/* ---- conditions on columns (--constraint, --criterion) -------------------------- */

int
sweep_text_column(const char *name)
{
	static const char *const text[] = { "head_torso_rotation_pattern", "nkm_case" };
	size_t n = strlen(name);

	for (size_t i = 0; i < sizeof text / sizeof text[0]; i++) {
		size_t t = strlen(text[i]);
		if (n >= t && strcmp(name + n - t, text[i]) == 0 &&
		    (n == t || name[n - t - 1] == '.'))
			return 1;
	}
	return 0;
}

int
sweep_parse_condition(const char *opt, const char *spec, int allow_text, sweep_condition *c)
{
	const char *le = strstr(spec, "<="), *ge = strstr(spec, ">="), *op, *v;
	size_t len;

	memset(c, 0, sizeof *c);
	if (le && ge)
		op = NULL;
	else if (le || ge)
		op = le ? le : ge;
	else
		op = allow_text ? strchr(spec, '=') : NULL;
	if (op == NULL)
		return cli_usage(CMD, "%s '%s': NAME<=VALUE or NAME>=VALUE%s", opt, spec,
				 allow_text ? " (NAME=TEXT on a text column)" : "");
	c->op = le ? '<' : ge ? '>' : '=';
	v = op + (c->op == '=' ? 1 : 2);
	len = (size_t)(op - spec);
	while (len > 0 && spec[len - 1] == ' ')
		len--;
	while (len > 0 && *spec == ' ') {
		spec++;
		len--;
	}
	if (len == 0 || len >= sizeof c->name)
		return cli_usage(CMD, "%s '%s': no column name before the operator", opt, spec);
	memcpy(c->name, spec, len);
	c->name[len] = '\0';
	while (*v == ' ')
		v++;
	if (c->op == '=') {
		if (!sweep_text_column(c->name))
			return cli_usage(CMD, "%s '%s': '=' compares a text column (a rotation "
					 "pattern, an Nkm case); a number takes <= or >=", opt, spec);
		if (*v == '\0')
			return cli_usage(CMD, "%s '%s': no text after '='", opt, spec);
		c->text = v;
		return 0;
	}
	if (sweep_text_column(c->name))
		return cli_usage(CMD, "%s '%s': '%s' is a text column: %s", opt, spec, c->name,
				 allow_text ? "NAME=TEXT" : "no bound applies");
	if (tl_parse_real(v, &c->bound) != 0 || !isfinite(c->bound))
		return cli_usage(CMD, "%s '%s': the bound is not a number", opt, spec);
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

/* --vary NAME[=LOW:HIGH[:N]][:log|:linear] (or NAME=log) into the study. */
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
	int levels = a->levels, bounds_given = 0;

	if (len == 0 || len >= sizeof name)
		return cli_usage(CMD, "--vary '%s': NAME[=LOW:HIGH[:N]][:log]", spec);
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
		r.scale = known->scale;
	}
	low = r.low;
	high = r.high;
	if (eq) {
		char *last;
		if (strlen(eq + 1) >= sizeof rest)
			return cli_usage(CMD, "--vary '%s': too long", spec);
		snprintf(rest, sizeof rest, "%s", eq + 1);
		/* a last field log or linear: the scale (NAME=log keeps the range's bounds) */
		last = strrchr(rest, ':');
		last = last ? last + 1 : rest;
		if (tl_scale_parse(last, &r.scale) == 0) {
			if (last == rest)
				rest[0] = '\0';
			else
				last[-1] = '\0';
		}
		bounds_given = rest[0] != '\0';
	}
	if (bounds_given) {
		char *p, *q;
		int nf;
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
		if ((rc = cli_find_file("ranges", a->ranges, TL_DEFAULT_RANGES, NULL,
					in->ranges_path, sizeof in->ranges_path)) != 0)
			return rc;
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
