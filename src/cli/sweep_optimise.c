/*
 * sweep_optimise.c - `torsolab sweep --optimise[=METRIC]`: minimise one
 * metric of the rear impact over the --vary / --ranges values inside their
 * ranges, with --constraint 'NAME<=VALUE' (or >=) on others, by the core's
 * Nelder-Mead search (core/optimise.h: bounds by clamp and penalty,
 * constraints by a sequential exterior penalty, failed runs as the worst
 * value).  Each run is the sweep's run (sweep_run_point: the row a sweep
 * writes), and the metric and constraints are read back from that row, so
 * the optimum reported is the number a sweep row or `impact --metrics`
 * prints for those values.  The runs go one after another (the simplex
 * needs each result before its next point): -j does not apply.
 */
#include "config.h"
#include "cli.h"
#include "sweep.h"
#include "../core/csv.h"
#include "../core/fileio.h"
#include "../core/metrics.h"
#include "../core/optimise.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct opt_ctx {
	const sweep_args *a;
	const sweep_inputs *in;
	const tl_study *s;
	tl_model *m;
	tl_seat *seat;
	int ncols;
	char *colbuf, **col;        /* the column names */
	int metric;                 /* its column */
	int cons[SWEEP_MAX_CONSTRAINTS];
	char **rows;                /* every run's row, in run order */
	long nrows, cap;
	tl_impact *ws[2];           /* one workspace a torso, reused run to run */
} opt_ctx;

/* The column of a metric name: the whole column name, or the first torso's NAME. */
static int
metric_column(const opt_ctx *c, const char *name)
{
	char want[TL_NAME_MAX + 64];
	const int first = c->s->nvars + 1, last = c->ncols - 2;   /* not run, values, status */

	for (int pass = 0; pass < 2; pass++) {
		if (pass == 0)
			snprintf(want, sizeof want, "%s", name);
		else
			snprintf(want, sizeof want, "%s.%s",
				 c->a->torso[0] == TL_TORSO_RIGID ? "rigid" : "flexible", name);
		for (int k = first; k <= last; k++) {
			if (strcmp(c->col[k], want) != 0)
				continue;
			/* the text columns are no numbers to minimise */
			return sweep_text_column(c->col[k]) ? -1 : k;
		}
	}
	return -1;
}

/* The unit of a metric column ("" for none). */
static const char *
column_unit(const char *col)
{
	const char *dot = strrchr(col, '.');
	const char *base = dot ? dot + 1 : col;

	if (strncmp(col, "paper.", 6) == 0)
		return strstr(col, "_points") ? "points" : strstr(col, "_mm") ? "mm" : "";
	for (size_t r = 0; r < tl_metric_ndefs; r++)
		if (strcmp(tl_metric_defs[r].name, base) == 0)
			return tl_metric_defs[r].unit;
	return "";
}

static tl_status
run_fn(void *vc, const double *x, double *f, double *cv, int *ok, tl_error *err)
{
	opt_ctx *c = vc;
	tl_pulse p;
	char *row = NULL, *copy, **fld;
	int nf;

	if (c->nrows == c->cap) {
		long cap = c->cap ? 2 * c->cap : 64;
		char **nr = realloc(c->rows, (size_t)cap * sizeof *nr);
		if (nr == NULL)
			return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		c->rows = nr;
		c->cap = cap;
	}
	sweep_run_point(c->s, c->a, c->in, c->nrows, x, c->m, c->seat, &p, c->ws, &row);
	if (row == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	c->rows[c->nrows++] = row;
	/* the numbers are the row's: split a copy without its line break */
	copy = strdup(row);
	fld = malloc((size_t)c->ncols * sizeof *fld);
	if (copy == NULL || fld == NULL) {
		free(copy);
		free(fld);
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	}
	copy[strcspn(copy, "\n")] = '\0';
	nf = tl_csv_split(copy, fld, c->ncols, TL_CSV_QUOTES);
	if (nf != c->ncols) {
		free(copy);
		free(fld);
		return tl_error_set(err, TL_ERR_INVALID, "internal error: a row of %d fields, not %d",
				    nf, c->ncols);
	}
	*ok = strcmp(fld[c->ncols - 1], "ok") == 0;
	/* an empty field (a figure the run does not have) is NaN: a failed run to the search */
	if (!(fld[c->metric][0] && tl_parse_real(fld[c->metric], f) == 0))
		*f = NAN;
	for (int j = 0; j < c->a->nconstraint; j++)
		if (!(fld[c->cons[j]][0] && tl_parse_real(fld[c->cons[j]], &cv[j]) == 0))
			cv[j] = NAN;
	free(copy);
	free(fld);
	return TL_OK;
}

/* --constraint 'NAME<=VALUE' or 'NAME>=VALUE' into column, bound, sense. */
static int
parse_constraint(const opt_ctx *c, const char *spec, int *col, double *bound, int *ge)
{
	sweep_condition cond;
	int rc = sweep_parse_condition("--constraint", spec, 0, &cond);

	if (rc != 0)
		return rc;
	*ge = cond.op == '>';
	*bound = cond.bound;
	if ((*col = metric_column(c, cond.name)) < 0)
		return cli_usage(CMD, "--constraint '%s': no metric '%s' (a metric of compare --csv "
				 "such as rebound_velocity, or a column such as flexible.thrc_end)",
				 spec, cond.name);
	return 0;
}

static void
print_cell(double v, const char *unit)
{
	char b[40];

	if (isnan(v))
		snprintf(b, sizeof b, "-");
	else
		snprintf(b, sizeof b, "%.10g", v);
	printf("  %-22s", b);
	(void)unit;
}

static void
print_report(const opt_ctx *c, const tl_opt_problem *p, const tl_opt_result *r)
{
	const tl_opt_run *b = &r->run[r->best], *s0 = &r->run[0];
	const tl_study *s = c->s;
	char lo[40], hi[40], v[40];

	printf("optimise: minimise %s over %d value%s", c->col[c->metric], s->nvars,
	       s->nvars == 1 ? "" : "s");
	for (int j = 0; j < p->ncons; j++)
		printf("%s %s %s %.10g", j ? "," : "; subject to", c->col[c->cons[j]],
		       p->ge[j] ? ">=" : "<=", p->bound[j]);
	printf("\n");
	printf("runs: %ld (search %ld of a budget of %ld, neighbourhood %ld more); %ld failed; %ld "
	       "revisited points not run again; %d round%s; %s\n", r->nruns, r->nsearch,
	       p->budget, r->nruns - r->nsearch, r->nfailed, r->nrevisits, r->rounds,
	       r->rounds == 1 ? "" : "s",
	       r->converged ? "converged (simplex smaller than --xtol)"
	       : r->stalled ? "stalled (the simplex cycled over runs already made: the metric "
			      "is flat along some value)"
	       : "not converged (budget spent)");
	if (r->nstarts > 1 || p->nstarts > 1) {
		/* every start's own best: the basins the search found */
		printf("starts: %d of %d searched (the first the given start, then Sobol points of "
		       "the ranges)\n", r->nstarts, p->nstarts);
		for (int a = 0; a < r->nstarts; a++) {
			long k = r->start_best[a];
			if (k < 0 || !r->run[k].ok) {
				printf("  start %2d: its point failed\n", a);
				continue;
			}
			printf("  start %2d: best run %ld, %s %.10g%s, %s\n", a, k, c->col[c->metric],
			       r->run[k].f, r->run[k].feasible ? "" : " (breaks a constraint)",
			       r->start_end[a] == 1 ? "converged" : r->start_end[a] == -1 ? "stalled"
			       : "stopped (budget)");
		}
	}
	printf("optimum: run %ld%s\n", r->best,
	       r->feasible ? "" : " (no run met every constraint: the least violating one)");
	printf("%-36s  %-22s  %-22s  %s\n", "", "start (run 0)", "optimum", "range");
	for (int i = 0; i < s->nvars; i++) {
		const tl_range *g = &s->var[i].range;
		const char *u = tl_range_unit(g);
		char name[TL_NAME_MAX + 80];
		snprintf(name, sizeof name, "%s%s%s%s", g->name, u[0] ? " [" : "", u, u[0] ? "]" : "");
		tl_csv_real_exact(p->lo[i], lo, sizeof lo);
		tl_csv_real_exact(p->hi[i], hi, sizeof hi);
		printf("%-36s", name);
		tl_csv_real_exact(s0->x[i], v, sizeof v);
		printf("  %-22s", v);
		tl_csv_real_exact(b->x[i], v, sizeof v);
		printf("  %-22s  %s .. %s%s", v, lo, hi,
		       b->x[i] == p->lo[i] || b->x[i] == p->hi[i] ? " (on its bound)" : "");
		if (p->x0[i] != s0->x[i]) {
			tl_csv_real_exact(p->x0[i], v, sizeof v);
			printf("; start clamped from the file's %s", v);
		}
		printf("\n");
	}
	for (int j = -1; j < p->ncons; j++) {
		int col = j < 0 ? c->metric : c->cons[j];
		const char *u = column_unit(c->col[col]);
		char name[TL_NAME_MAX + 80];
		snprintf(name, sizeof name, "%s%s%s%s", c->col[col], u[0] ? " [" : "", u,
			 u[0] ? "]" : "");
		printf("%-36s", name);
		print_cell(j < 0 ? s0->f : s0->c[j], u);
		print_cell(j < 0 ? b->f : b->c[j], u);
		if (j >= 0) {
			int met = p->ge[j] ? b->c[j] >= p->bound[j] : b->c[j] <= p->bound[j];
			printf("  %s %.10g: %s", p->ge[j] ? ">=" : "<=", p->bound[j],
			       met ? "met" : "VIOLATED");
		}
		printf("\n");
	}
	if (p->near > 0) {
		printf("neighbourhood: each value moved by %g %% of its range (* breaks a "
		       "constraint, ! failed)\n", p->near * 100);
		for (int i = 0; i < s->nvars; i++)
			for (int side = 0; side < 2; side++) {
				long k = side ? r->near_hi[i] : r->near_lo[i];
				const tl_opt_run *q;
				if (k < 0) {
					printf("  %s %s: on its bound\n", s->var[i].range.name,
					       side ? "up" : "down");
					continue;
				}
				q = &r->run[k];
				tl_csv_real_exact(q->x[i], v, sizeof v);
				printf("  %s = %s (run %ld): %s ", s->var[i].range.name, v, k,
				       c->col[c->metric]);
				if (q->ok)
					printf("%.10g (%+.3g)", q->f, q->f - b->f);
				else
					printf("-");
				for (int j = 0; j < p->ncons && q->ok; j++)
					printf(", %s %.10g", c->col[c->cons[j]], q->c[j]);
				printf("%s\n", !q->ok ? " !" : q->feasible ? "" : " *");
			}
		if (r->near_better)
			printf("a neighbour does better: the search stopped short of a local minimum "
			       "(a smaller --xtol or a larger --budget)\n");
	}
}

/*
 * Long on purpose: the search's problem set up from the options, run, and its
 * file written (header, every run's row, the answer's line) in one pass.
 */
int
sweep_optimise(const sweep_args *a)
{
	sweep_inputs *in = calloc(1, sizeof *in);
	tl_study s;
	tl_opt_problem p;
	tl_opt_result r;
	opt_ctx c;
	char *header = NULL;
	tl_error err;
	int rc = 0, have_r = 0;

	memset(&c, 0, sizeof c);
	memset(&r, 0, sizeof r);
	tl_study_init(&s, TL_DESIGN_OPTIMISE);
	if (in == NULL) {
		cli_error("out of memory");
		return TL_EXIT_SOFTWARE;
	}
	if (a->out && !a->force && tl_file_exists(a->out)) {
		cli_error("%s: exists (not overwritten)", a->out);
		rc = TL_EXIT_CANTCREAT;
		goto done;
	}
	if ((rc = sweep_load_inputs(a, in)) != 0 || (rc = sweep_build_study(a, in, &s)) != 0)
		goto done;
	if (s.nvars == 0) {
		rc = cli_usage(CMD, "--optimise: nothing to vary (--vary NAME or --ranges)");
		goto done;
	}
	/* the column names, from the header a sweep of these values writes */
	if ((rc = sweep_format_header(&s, a, in, &header)) != 0)
		goto done;
	{
		char *line = header, *nl;
		while ((nl = strchr(line, '\n')) != NULL && nl[1] != '\0')
			line = nl + 1;
		c.colbuf = strdup(line);
		if (c.colbuf == NULL) {
			rc = TL_EXIT_SOFTWARE;
			goto done;
		}
		c.colbuf[strcspn(c.colbuf, "\n")] = '\0';
		c.ncols = tl_csv_split(c.colbuf, NULL, 0, TL_CSV_QUOTES);
		c.col = malloc((size_t)c.ncols * sizeof *c.col);
		if (c.col == NULL) {
			rc = TL_EXIT_SOFTWARE;
			goto done;
		}
		tl_csv_split(c.colbuf, c.col, c.ncols, TL_CSV_QUOTES);
	}
	free(header);
	header = NULL;
	c.a = a;
	c.in = in;
	c.s = &s;
	c.m = malloc(sizeof *c.m);
	c.seat = malloc(sizeof *c.seat);
	if (c.m == NULL || c.seat == NULL) {
		cli_error("out of memory");
		rc = TL_EXIT_SOFTWARE;
		goto done;
	}
	if ((c.metric = metric_column(&c, a->optimise)) < 0) {
		rc = cli_usage(CMD, "--optimise=%s: no such metric (a metric of compare --csv such as "
			       "nic_max, or a column such as flexible.nic_max%s)", a->optimise,
			       a->ntorso == 2 ? " or paper.distance" : "");
		goto done;
	}
	tl_opt_problem_init(&p);
	p.n = s.nvars;
	p.ncons = a->nconstraint;
	p.budget = a->budget;
	p.step = a->step;
	p.xtol = a->xtol;
	p.near = a->near;
	p.nstarts = a->starts;
	p.fn = run_fn;
	p.ctx = &c;
	for (int i = 0; i < s.nvars; i++) {
		p.lo[i] = s.var[i].range.low;
		p.hi[i] = s.var[i].range.high;
		p.scale[i] = s.var[i].range.scale;
		/* the start: the files' value (the core clamps it into the range) */
		if (tl_range_get_in(&s.var[i].range, &in->seat, &in->model, &in->pulse, &p.x0[i],
				    &err) != TL_OK) {
			rc = cli_fail(&err);
			goto done;
		}
	}
	for (int j = 0; j < a->nconstraint; j++)
		if ((rc = parse_constraint(&c, a->constraint[j], &c.cons[j], &p.bound[j],
					   &p.ge[j])) != 0)
			goto done;
	if (tl_optimise(&p, &r, &err) != TL_OK) {
		if (err.status == TL_ERR_INVALID && c.nrows == 1) {
			/* the start failed: say why, from its row's status */
			const char *st = strrchr(c.rows[0], ',');
			cli_error("--optimise: the start point failed (run 0: %.*s)",
				  st ? (int)strcspn(st + 1, "\n") : 0, st ? st + 1 : "");
			rc = TL_EXIT_DATAERR;
		} else {
			rc = err.status == TL_ERR_INVALID ? TL_EXIT_USAGE : cli_fail(&err);
			if (err.status == TL_ERR_INVALID)
				cli_error("%s", err.text);
		}
		goto done;
	}
	have_r = 1;
	print_report(&c, &p, &r);
	if (a->out) {
		/* the file of every run: the sweep's header (design optimise), then the rows */
		char *text = NULL, line[96];
		size_t size = 0;
		FILE *fp;
		s.nruns = s.n = c.nrows;
		if ((rc = sweep_format_header(&s, a, in, &header)) != 0)
			goto done;
		fp = open_memstream(&text, &size);
		if (fp == NULL) {
			rc = TL_EXIT_SOFTWARE;
			goto done;
		}
		/* before the column line: which run is the answer */
		{
			char *cl = header + strlen(header) - 1;
			while (cl > header && cl[-1] != '\n')
				cl--;
			fwrite(header, 1, (size_t)(cl - header), fp);
			snprintf(line, sizeof line, "# optimum: run %ld%s\n", r.best,
				 r.feasible ? "" : " (no run met every constraint)");
			fputs(line, fp);
			fputs(cl, fp);
		}
		for (long k = 0; k < c.nrows; k++)
			fputs(c.rows[k], fp);
		if (fclose(fp) != 0) {
			free(text);
			rc = TL_EXIT_SOFTWARE;
			goto done;
		}
		if (tl_file_write_atomic(a->out, text, size, a->force, &err) != TL_OK) {
			free(text);
			rc = cli_fail_write(&err);
			goto done;
		}
		free(text);
	}
	if (fflush(stdout) != 0)
		rc = TL_EXIT_CANTCREAT;
	else if (!r.feasible) {
		cli_error("--optimise: no run met every constraint");
		rc = TL_EXIT_FAILURE;
	}
done:
	if (have_r)
		tl_opt_result_done(&r);
	for (long k = 0; k < c.nrows; k++)
		free(c.rows[k]);
	free(c.rows);
	free(c.col);
	free(c.colbuf);
	free(c.m);
	tl_impact_free(c.ws[0]);
	tl_impact_free(c.ws[1]);
	free(c.seat);
	free(header);
	tl_study_done(&s);
	tl_pulse_done(&in->pulse);
	free(in);
	return rc;
}
