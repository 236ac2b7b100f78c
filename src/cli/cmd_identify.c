/*
 * cmd_identify.c - `torsolab identify`: fit joint stiffness and damping to
 * modal targets (core: identify.h) and print the answer the way the paper's
 * Table 3 does, beside the experiment and the paper's own model, with what
 * the data do and do not determine (the printing: identify_report.c).
 * Writes the identified model with -o.
 */
#include "config.h"
#include "cli.h"
#include "identify_report.h"
#include "../core/datapath.h"
#include "../core/fileio.h"
#include "../core/identify.h"
#include "../core/idfront.h"
#include "../core/idgeom.h"
#include "../plot/canvas.h"
#include "../plot/frontfig.h"
#include "../plot/gnuplot.h"

#include <complex.h>
#include <getopt.h>
#include <libgen.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
	OPT_FREE = 0x2001,
	OPT_FIX,
	OPT_FORCE,
	OPT_STARTS,
	OPT_SEED,
	OPT_TOL_F,
	OPT_TOL_ZETA,
	OPT_MAX_ITER,
	OPT_REFERENCE,
	OPT_KEEP_BEST,
	OPT_FRONT,
	OPT_FRONT_CSV,
	OPT_FRONT_PLOT,
	OPT_GEOMETRY,
	OPT_SLOW_MODE
};

/* The priors file --geometry reads when it names none (data/priors). */
#define DEFAULT_GEOMETRY_PRIORS "seated-torso-priors"

/* The text figure of the front: columns and rows. */
#define FRONT_FIG_W 72
#define FRONT_FIG_H 18

/* Resolve a targets name or path, relative names first beside the model. */
static int
find_targets(const tl_model *m, const char *name, char *path, size_t size)
{
	char dir[TL_PATH_MAX];

	snprintf(dir, sizeof dir, "%s", m->path);
	return cli_find_file("targets", name, name, dirname(dir), path, size);
}

/* The free joints: --free, else the targets' `identifies`, else every unlocked joint above the base; minus --fix. */
static int
choose_free(const tl_model *m, const tl_targets *t, const char *free_opt, const char *fix_opt,
	    char names[][TL_NAME_MAX], int *nfree)
{
	char fix[TL_MAX_SEGMENTS][TL_NAME_MAX];
	int n = 0, nfix = 0;

	if (free_opt) {
		n = tl_list_split(free_opt, names, TL_MAX_SEGMENTS);
		if (n <= 0)
			return cli_usage("identify", "--free takes a comma-separated list of joints, "
				       "not '%s'", free_opt);
		for (int i = 0; i < n; i++) {
			int s = tl_model_find_joint(m, names[i]);
			if (s < 0)
				return cli_usage("identify", "--free: no joint '%s' in this model",
						 names[i]);
			if (m->seg[s].locked)
				return cli_usage("identify", "--free: joint %s is locked (add "
						 "--unlock %s to free it)", names[i], names[i]);
		}
	} else if (t->identifies[0]) {
		n = tl_list_split(t->identifies, names, TL_MAX_SEGMENTS);
	} else {
		int base = t->base[0] ? tl_model_find_joint(m, t->base) : 0;
		for (int s = base < 0 ? 0 : base; s < m->nseg; s++)
			if (!m->seg[s].locked)
				snprintf(names[n++], TL_NAME_MAX, "%s", m->seg[s].joint);
	}
	if (fix_opt) {
		nfix = tl_list_split(fix_opt, fix, TL_MAX_SEGMENTS);
		if (nfix <= 0)
			return cli_usage("identify", "--fix takes a comma-separated list of joints, "
				       "not '%s'", fix_opt);
		for (int j = 0; j < nfix; j++)
			if (tl_model_find_joint(m, fix[j]) < 0)
				return cli_usage("identify", "--fix: no joint '%s' in this model",
						 fix[j]);
	}
	*nfree = 0;
	for (int i = 0; i < n; i++) {
		int fixed = 0;
		for (int j = 0; j < nfix; j++)
			fixed |= strcmp(names[i], fix[j]) == 0;
		if (!fixed)
			memmove(names[(*nfree)++], names[i], TL_NAME_MAX);
	}
	if (*nfree == 0)
		return cli_usage("identify", "no joint left to identify");
	return 0;
}

/* The front as CSV: one row per point, by increasing E_f. */
static void
front_csv(FILE *fp, const tl_identify *w, const tl_id_front *fr)
{
	fprintf(fp, "point,max_err_f,max_err_zeta,weight_f,start,reached");
	for (int i = 0; i < w->np; i++)
		fprintf(fp, ",%s_%s", w->pkind[i] == TL_ID_STIFFNESS ? "k" : "c",
			w->model.seg[w->pseg[i]].joint);
	fputc('\n', fp);
	for (int j = 0; j < fr->npoints; j++) {
		const tl_id_front_point *p = &fr->pt[j];
		fprintf(fp, "%d,%.6g,%.6g,%.6g,%d,%d", j + 1, p->err_f, p->err_zeta, p->weight,
			p->start, p->reached);
		for (int i = 0; i < w->np; i++)
			fprintf(fp, ",%.10g", exp(p->theta[i]));
		fputc('\n', fp);
	}
}

static tl_status
write_front_csv(const char *path, const tl_identify *w, const tl_id_front *fr, int force,
		tl_error *err)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *mem = open_memstream(&buf, &len);
	tl_status st;

	if (mem == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	front_csv(mem, w, fr);
	if (fclose(mem) != 0) {
		free(buf);
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	}
	st = tl_file_write_atomic(path, buf, len, force, err);
	free(buf);
	return st;
}

/*
 * identify --front: the trade-off of the two errors (idfront.h), as a table
 * (or CSV), a text figure, and a gnuplot file on request.
 */
static int
run_front(tl_identify *w, const tl_model *m, const tl_targets *t, const tl_targets *ref,
	  char names[][TL_NAME_MAX], int nfree, const tl_id_options *opt, int nweights,
	  const char *csv_path, const char *plot_path, int force)
{
	tl_id_front *fr = malloc(sizeof *fr);
	tl_figure *fig = NULL;
	tl_error err;
	tl_status st;
	double ref_f, ref_z;
	int rc = TL_EXIT_OK;

	if (fr == NULL) {
		cli_error("out of memory");
		return TL_EXIT_SOFTWARE;
	}
	st = tl_identify_front(w, m, t, names, nfree, opt, nweights, fr, &err);
	if (st != TL_OK) {
		free(fr);
		cli_error("identify: %s", err.text);
		return cli_exit_status(st);
	}
	identify_reference_errors(t, ref, &ref_f, &ref_z);
	printf("Pareto front of the two errors: %d weights of frequency against damping ratio\n"
	       "(w from %.4f to %.4f: tol_f / sqrt(w), tol_zeta / sqrt(1 - w)), %d starts each;\n"
	       "%d stationary points, %d not dominated (no other point is as good on both\n"
	       "errors and better on one):\n", fr->nweights, 1 / (1 + exp(TL_ID_FRONT_SPAN)),
	       1 / (1 + exp(-TL_ID_FRONT_SPAN)), opt->nstarts, fr->ncandidates, fr->npoints);
	printf(" point  max err f  max err zeta  weight_f  reached |");
	for (int i = 0; i < w->np; i++)
		printf(" %s_%s", w->pkind[i] == TL_ID_STIFFNESS ? "k" : "c",
		       w->model.seg[w->pseg[i]].joint);
	printf("\n");
	for (int j = 0; j < fr->npoints; j++) {
		const tl_id_front_point *p = &fr->pt[j];
		printf(" %5d  %8.3f %%  %12.4f  %8.4f  %-7s |", j + 1, 100 * p->err_f, p->err_zeta,
		       p->weight, p->reached ? "yes" : "no");
		for (int i = 0; i < w->np; i++)
			printf(" %.4g", exp(p->theta[i]));
		printf("\n");
	}
	if (isfinite(ref_f))
		printf(" the reference model (%s): %.3f %%, %.4f\n", ref->name, 100 * ref_f, ref_z);
	fig = tl_fig_front(fr, "Identification: frequency against damping-ratio error", ref_f,
			   ref_z, "reference model", &err);
	if (fig == NULL) {
		rc = cli_fail(&err);
		goto done;
	}
	{
		tl_canvas *c = tl_canvas_alloc(FRONT_FIG_W, FRONT_FIG_H);
		char buf[4 * FRONT_FIG_W + 1];
		if (c == NULL) {
			cli_error("out of memory");
			rc = TL_EXIT_SOFTWARE;
			goto done;
		}
		if (tl_canvas_draw(c, fig, 0, TL_TEXT_ASCII, &err) == TL_OK) {
			printf("\n");
			for (int r = 0; r < FRONT_FIG_H; r++) {
				tl_canvas_row(c, r, buf, sizeof buf);
				printf("%s\n", buf);
			}
		}
		tl_canvas_free(c);
	}
	if (csv_path && strcmp(csv_path, "-") == 0) {
		front_csv(stdout, w, fr);
	} else if (csv_path) {
		if (write_front_csv(csv_path, w, fr, force, &err) != TL_OK) {
			cli_fail(&err);
			rc = TL_EXIT_CANTCREAT;   /* an output file, as -o's */
			goto done;
		}
		printf("Wrote %s\n", csv_path);
	}
	if (plot_path) {
		tl_gp_opts go = { TL_GP_PNG, TL_GP_DEFAULT_WIDTH, TL_GP_DEFAULT_HEIGHT, force };
		if (tl_gp_format_from_path(plot_path, &go.format) != 0) {
			rc = cli_usage("identify", "--front-plot: '%s' is not .png, .svg, .pdf or .gif",
				       plot_path);
			goto done;
		}
		if (!force && tl_file_exists(plot_path)) {
			cli_error("identify: %s exists; refusing to replace it (add --force to do so)",
				  plot_path);
			rc = TL_EXIT_CANTCREAT;
			goto done;
		}
		if (tl_gp_render(fig, &go, plot_path, &err) != TL_OK) {
			rc = cli_fail(&err);
			goto done;
		}
		printf("Wrote %s\n", plot_path);
	}
done:
	tl_figure_free(fig);
	free(fr);
	return rc;
}

/* A geometric value in file units (deg for angles). */
static double
geom_file_units(tl_geom_kind k, double v)
{
	return k == TL_GEOM_ANGLE ? v * 180.0 / M_PI : v;
}

/*
 * identify --geometry: joints and geometry together (idgeom.h), reported
 * beside the estimates and the targets; -o writes the fitted model.
 */
static int
run_geometry(const tl_model *m, const tl_targets *t, const char *priors_name,
	     char names[][TL_NAME_MAX], int nfree, const tl_id_options *io, double slow_f,
	     double slow_tol, const char *out, int force, int keep_best)
{
	char dir[TL_PATH_MAX], path[TL_PATH_MAX];
	tl_geom_priors pr;
	tl_geom_opts o;
	tl_geom_fit *fit;
	tl_error err;
	tl_status st;
	int rc;

	snprintf(dir, sizeof dir, "%s", m->path);
	if ((rc = cli_find_file("priors", priors_name, priors_name, dirname(dir), path,
				sizeof path)) != 0)
		return rc;
	if ((st = tl_geom_priors_read(path, m, &pr, &err)) != TL_OK)
		return cli_fail(&err);
	tl_geom_opts_default(&o);
	o.tol_f = io->tol_f;
	o.tol_zeta = io->tol_zeta;
	o.max_iter = io->max_iter;
	o.gravity = io->gravity;
	o.slow_f = slow_f;
	o.slow_tol = slow_tol;
	if ((fit = malloc(sizeof *fit)) == NULL) {
		cli_error("out of memory");
		return TL_EXIT_SOFTWARE;
	}
	st = tl_geom_identify(m, t, names, nfree, &pr, &o, fit, &err);
	if (st != TL_OK && st != TL_ERR_UNREACHABLE) {
		free(fit);
		cli_error("identify: %s", err.text);
		return cli_exit_status(st);
	}
	printf("Identification with the geometry free: %s\n", m->name);
	printf("Targets: %s; priors: %s\n", t->name, path);
	printf("Method: maximum a posteriori, Gaussian priors on %d geometric values (mean:\n"
	       "the model's estimate), GSL trust-region Levenberg-Marquardt, forward-difference\n"
	       "Jacobian; %s after %d iterations, %d evaluations; cost %.4g\n",
	       fit->ngeom, fit->why, fit->iter, fit->nevals, fit->cost);
	printf("\nTargets (experiment) and the fit\n mode   exp f    fit f    err f  |  exp z   fit z    err z\n");
	for (int k = 0; k < t->nmodes; k++)
		printf("  %3d  %6.2f  %7.3f  %+6.2f%%  |  %.3f  %6.4f  %+7.4f\n", k + 1, t->mode[k].f,
		       fit->f[k], 100 * fit->err_f[k], t->mode[k].zeta, fit->zeta[k],
		       fit->err_zeta[k]);
	if (isfinite(fit->slow_fn))
		printf(" the mode under the band: %.3f Hz%s\n", fit->slow_fn,
		       slow_f > 0 ? "" : " (not a target)");
	else
		printf(" no mode under the band\n");
	if (slow_f > 0)
		printf(" (fifth, looser target: %.3g +- %.3g Hz)\n", slow_f, slow_tol);
	printf("\nGeometry: estimate, prior sd, fit, moved (in prior sds), posterior sd\n");
	printf(" segment        value          estimate      sd         fit     moved   post. sd\n");
	for (int i = 0; i < pr.n; i++) {
		const tl_geom_prior *p = &pr.p[i];
		double u = fit->x[fit->njoint + i];
		printf(" %-14s %-12s %9.4g  %8.3g  %10.4g  %+6.2f  %9.3g %s\n", m->seg[p->seg].name,
		       tl_geom_value_key(p->kind), geom_file_units(p->kind, p->mean),
		       geom_file_units(p->kind, p->sd),
		       geom_file_units(p->kind, p->mean + p->sd * u), u,
		       geom_file_units(p->kind, p->sd * fit->sd[fit->njoint + i]),
		       p->kind == TL_GEOM_ANGLE ? "deg" : "m");
	}
	printf("\nJoints: the model's values and the fit (posterior sd of ln p)\n");
	for (int i = 0; i < fit->njoint; i++) {
		const tl_segment *sg = &m->seg[fit->pseg[i]];
		int k = fit->pkind[i] == TL_ID_STIFFNESS;
		printf(" %-4s %s  %10.4g -> %10.4g  %s  sd %.3g%s\n", sg->joint, k ? "k" : "c",
		       k ? sg->k : sg->c, exp(fit->x[i]), k ? "N m/rad  " : "N m s/rad",
		       fit->sd[i],
		       fit->outside[i] < 0	 ? "  at its lower bound (within 1 %)"
		       : fit->outside[i] > 0 ? "  at its upper bound (within 1 %)"
					     : "");
	}
	{
		double umax = 0.0;
		for (int i = 0; i < pr.n; i++)
			umax = fmax(umax, fabs(fit->x[fit->njoint + i]));
		printf("\nLargest move of a geometric value: %.2f prior standard deviations%s\n", umax,
		       umax <= 1 ? " (within one documented uncertainty)" : "");
	}
	rc = TL_EXIT_OK;
	if (st != TL_OK) {
		fflush(stdout);
		cli_error("identify: %s", err.text);
		rc = cli_exit_status(st);
	} else {
		printf("Fit reached every target within tolerance.\n");
	}
	if (out && (st == TL_OK || keep_best)) {
		if (tl_model_save(&fit->model, out, force, &err) != TL_OK) {
			free(fit);
			cli_fail(&err);
			return TL_EXIT_CANTCREAT;
		}
		printf("Wrote %s (joints and geometry; the input's comments and layout kept)\n", out);
	} else if (out) {
		cli_error("identify: %s not written", out);
	}
	free(fit);
	return rc;
}

/* 1 when a and b name the same existing file. */
static int
same_file(const char *a, const char *b)
{
	char ra[PATH_MAX], rb[PATH_MAX];

	if (realpath(a, ra) == NULL || realpath(b, rb) == NULL)
		return 0;
	return strcmp(ra, rb) == 0;
}

/*
 * Long on purpose: one getopt case per option, then the checks across options
 * and the command's steps (fit, --front, --geometry, report, -o) in the order
 * they run.
 */
int
cmd_identify(int argc, char **argv)
{
	static const struct option longopts[] = {
		CLI_MODEL_LONGOPTS,
		{ "targets", required_argument, NULL, 't' },
		{ "free", required_argument, NULL, OPT_FREE },
		{ "fix", required_argument, NULL, OPT_FIX },
		{ "output", required_argument, NULL, 'o' },
		{ "force", no_argument, NULL, OPT_FORCE },
		{ "starts", required_argument, NULL, OPT_STARTS },
		{ "seed", required_argument, NULL, OPT_SEED },
		{ "tol-f", required_argument, NULL, OPT_TOL_F },
		{ "tol-zeta", required_argument, NULL, OPT_TOL_ZETA },
		{ "max-iter", required_argument, NULL, OPT_MAX_ITER },
		{ "reference", required_argument, NULL, OPT_REFERENCE },
		{ "verbose", no_argument, NULL, 'v' },
		{ "keep-best", no_argument, NULL, OPT_KEEP_BEST },
		{ "front", optional_argument, NULL, OPT_FRONT },
		{ "front-csv", required_argument, NULL, OPT_FRONT_CSV },
		{ "front-plot", required_argument, NULL, OPT_FRONT_PLOT },
		{ "geometry", optional_argument, NULL, OPT_GEOMETRY },
		{ "slow-mode", required_argument, NULL, OPT_SLOW_MODE },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 }
	};
	cli_model_opts mo = CLI_MODEL_OPTS_INIT;
	const char *tname = NULL, *free_opt = NULL, *fix_opt = NULL, *out = NULL, *refname = NULL;
	const char *front_csv_path = NULL, *front_plot = NULL, *geometry = NULL;
	double slow_f = 0.0, slow_tol = 0.0;
	int force = 0, verbose = 0, keep_best = 0, c, rc, nfree, have_ref = 0, front = 0;
	int starts_given = 0;
	char names[TL_MAX_SEGMENTS][TL_NAME_MAX], tpath[TL_PATH_MAX];
	tl_id_options opt;
	tl_model m;
	tl_targets t, ref;
	tl_gravity_mode grav;
	tl_identify *w;
	tl_error err;
	tl_status st;
	double v;

	tl_id_options_default(&opt);
	optind = 1;
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":m:t:o:vh", longopts, NULL)) != -1) {
		int r = cli_model_option("identify", c, optarg, &mo);
		if (r < 0)
			return TL_EXIT_USAGE;
		if (r > 0)
			continue;
		switch (c) {
		case 't': tname = optarg; break;
		case 'o': out = optarg; break;
		case 'v': verbose = 1; break;
		case OPT_KEEP_BEST: keep_best = 1; break;
		case OPT_FREE: free_opt = optarg; break;
		case OPT_FIX: fix_opt = optarg; break;
		case OPT_FORCE: force = 1; break;
		case OPT_REFERENCE: refname = optarg; break;
		case OPT_FRONT:
			front = TL_ID_FRONT_DEFAULT_WEIGHTS;
			if (optarg && cli_parse_int(optarg, 2, TL_ID_FRONT_MAX_WEIGHTS, &front) != 0)
				return cli_usage("identify", "--front takes 2 to %d weights, not '%s'",
						 TL_ID_FRONT_MAX_WEIGHTS, optarg);
			break;
		case OPT_FRONT_CSV: front_csv_path = optarg; break;
		case OPT_GEOMETRY: geometry = optarg ? optarg : DEFAULT_GEOMETRY_PRIORS; break;
		case OPT_SLOW_MODE: {
			char *colon = strchr(optarg, ':');
			if (colon)
				*colon = '\0';
			if (tl_parse_real(optarg, &slow_f) != 0 || !(slow_f > 0) ||
			    (colon && (tl_parse_real(colon + 1, &slow_tol) != 0 || !(slow_tol > 0))))
				return cli_usage("identify", "--slow-mode takes F or F:TOL in Hz, "
						 "both > 0");
			if (!colon)
				slow_tol = 0.25 * slow_f;   /* a looser target: a quarter of it */
			break;
		}
		case OPT_FRONT_PLOT: front_plot = optarg; break;
		case OPT_STARTS:
			if (cli_parse_int(optarg, 1, TL_ID_MAX_STARTS, &opt.nstarts) != 0)
				return cli_usage("identify", "--starts takes 1 to %d, not '%s'",
						 TL_ID_MAX_STARTS, optarg);
			starts_given = 1;
			break;
		case OPT_MAX_ITER:
			if (cli_parse_int(optarg, 1, 100000, &opt.max_iter) != 0)
				return cli_usage("identify", "--max-iter takes 1 to 100000, not '%s'",
						 optarg);
			break;
		case OPT_SEED: {
			char *end;
			unsigned long long s = strtoull(optarg, &end, 10);
			if (optarg[0] == '\0' || optarg[0] == '-' || *end != '\0')
				return cli_usage("identify", "--seed takes a non-negative integer, "
						 "not '%s'", optarg);
			opt.seed = (uint64_t)s;
			break;
		}
		case OPT_TOL_F:
			if (tl_parse_real(optarg, &v) != 0 || !(v > 0) || v > 100)
				return cli_usage("identify", "--tol-f takes a percentage in (0, 100], "
						 "not '%s'", optarg);
			opt.tol_f = v / 100;
			break;
		case OPT_TOL_ZETA:
			if (tl_parse_real(optarg, &v) != 0 || !(v > 0) || v > 1)
				return cli_usage("identify", "--tol-zeta takes a number in (0, 1], "
						 "not '%s'", optarg);
			opt.tol_zeta = v;
			break;
		default: return cli_bad_option("identify", c, argv);
		}
	}
	if (optind < argc)
		return cli_usage("identify", "unexpected argument '%s'", argv[optind]);
	rc = cli_load_model("identify", &mo, &m, &grav);
	if (rc != 0)
		return rc;
	opt.gravity = grav;
	if (tname == NULL) {
		if (m.targets[0] == '\0')
			return cli_usage("identify", "the model names no targets file: give -t FILE");
		tname = m.targets;
	}
	if ((rc = find_targets(&m, tname, tpath, sizeof tpath)) != 0)
		return rc;
	if ((st = tl_targets_read(tpath, &t, &err)) != TL_OK ||
	    (st = tl_targets_check_joints(&t, &m, &err)) != TL_OK)
		return cli_fail(&err);
	/* the paper's model beside: --reference, or the model's when fitting its own targets */
	if (refname == NULL && m.reference[0] && m.targets[0]) {
		char own[TL_PATH_MAX];
		if (find_targets(&m, m.targets, own, sizeof own) == 0 && same_file(own, tpath))
			refname = m.reference;
	}
	if (refname) {
		char rpath[TL_PATH_MAX];
		if ((rc = find_targets(&m, refname, rpath, sizeof rpath)) != 0)
			return rc;
		if ((st = tl_targets_read(rpath, &ref, &err)) != TL_OK)
			return cli_fail(&err);
		have_ref = 1;
	}
	if ((rc = choose_free(&m, &t, free_opt, fix_opt, names, &nfree)) != 0)
		return rc;
	if ((front_csv_path || front_plot) && !front)
		return cli_usage("identify", "--front-csv and --front-plot need --front");
	if (front && out)
		return cli_usage("identify", "--front writes no model: drop -o");
	if (slow_f > 0 && !geometry)
		return cli_usage("identify", "--slow-mode needs --geometry");
	if (front && geometry)
		return cli_usage("identify", "--front and --geometry are separate runs");
	if (geometry)
		return run_geometry(&m, &t, geometry, names, nfree, &opt, slow_f, slow_tol, out, force,
				    keep_best);
	if (front) {
		if (!starts_given)
			opt.nstarts = TL_ID_FRONT_DEFAULT_STARTS;
		w = tl_identify_alloc();
		if (w == NULL) {
			cli_error("out of memory");
			return TL_EXIT_SOFTWARE;
		}
		rc = run_front(w, &m, &t, have_ref ? &ref : NULL, names, nfree, &opt, front,
			       front_csv_path, front_plot, force);
		tl_identify_free(w);
		return rc;
	}
	if (out && !force && same_file(out, m.path)) {
		cli_error("identify: -o %s is the input model; refusing to replace it "
			  "(add --force to do so)", out);
		return TL_EXIT_CANTCREAT;
	}
	if (out && !force && tl_file_present(out) && !tl_file_stream(out)) {
		cli_error("identify: %s exists; refusing to replace it (add --force to do so)", out);
		return TL_EXIT_CANTCREAT;
	}

	w = tl_identify_alloc();
	if (w == NULL) {
		cli_error("out of memory");
		return TL_EXIT_SOFTWARE;
	}
	st = tl_identify_setup(w, &m, &t, names, nfree, &opt, &err);
	if (st != TL_OK) {
		tl_identify_free(w);
		return cli_fail(&err);
	}
	st = tl_identify_run(w, &err);
	if (st == TL_ERR_NOCONV || st == TL_ERR_LAPACK || st == TL_ERR_NOT_PD ||
	    st == TL_ERR_INVALID) {
		identify_print_starts(w, verbose);
		fflush(stdout);
		cli_error("identify: %s", err.text);
		tl_identify_free(w);
		return cli_exit_status(st);
	}
	identify_print_answer(w, tpath, have_ref ? &ref : NULL, verbose);
	if (st != TL_OK) {
		fflush(stdout);
		cli_error("identify: %s", err.text);
		if (out && !(keep_best && st == TL_ERR_UNREACHABLE)) {
			cli_error("identify: %s not written", out);
			tl_identify_free(w);
			return cli_exit_status(st);
		}
	} else {
		printf("Fit reached every target within tolerance.\n");
	}
	if (out) {
		tl_status wst = tl_model_save(&w->model, out, force, &err);
		if (wst != TL_OK) {
			tl_identify_free(w);
			cli_fail(&err);
			return TL_EXIT_CANTCREAT;
		}
		printf("Wrote %s (the input's comments and layout kept; only values changed)%s.\n",
		       out, st == TL_OK ? "" : ": the best fit, which misses the targets");
	} else if (st == TL_OK) {
		printf("(no -o: nothing written)\n");
	}
	tl_identify_free(w);
	return cli_exit_status(st);
}
