/*
 * optimise.c - Nelder-Mead (GSL nmsimplex2) over values in their ranges,
 * bounds by clamp and penalty, constraints by a sequential exterior
 * penalty, failed runs as the worst value, every run recorded
 * (optimise.h gives the method and why).
 */
#include "config.h"
#include "optimise.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multimin.h>
#include <gsl/gsl_qrng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void
tl_opt_problem_init(tl_opt_problem *p)
{
	memset(p, 0, sizeof *p);
	p->budget = 200;
	p->step = 0.1;
	p->xtol = 1e-3;
	p->near = 0.02;
	p->nstarts = 1;
}

double
tl_opt_violation(const tl_opt_problem *p, const double *c)
{
	double v = 0;

	for (int j = 0; j < p->ncons; j++) {
		double s = p->bound[j] != 0 ? fabs(p->bound[j]) : 1.0;
		double d = p->ge[j] ? p->bound[j] - c[j] : c[j] - p->bound[j];
		if (d > 0)
			v += d / s;
	}
	return v;
}

/* The search's state, the params of the GSL function. */
typedef struct opt_state {
	const tl_opt_problem *p;
	tl_opt_result *r;
	long cap;
	double fs;              /* |f(x0)|, the metric's scale */
	double mu;              /* this round's penalty weight */
	int round;
	int start;              /* the start being searched */
	long sbest;             /* its best run so far, run or revisited by it (-1: none) */
	double worst;           /* the largest penalised value of an ok run so far */
	int stop;               /* 1: budget spent or an error: leave the loop */
	tl_status st;           /* an error of fn or of memory */
	tl_error *err;
} opt_state;


/* Value i at unit coordinate u (0..1) and back, on its scale (ranges.h). */
static double
unit_value(const tl_opt_problem *p, int i, double u)
{
	return tl_scale_at(p->scale[i], p->lo[i], p->hi[i], u);
}

static double
value_unit(const tl_opt_problem *p, int i, double x)
{
	return tl_scale_unit(p->scale[i], p->lo[i], p->hi[i], x);
}

static void
to_x(const tl_opt_problem *p, const double *u, double *x, double *outside)
{
	double o = 0;

	for (int i = 0; i < p->n; i++) {
		double v = u[i];
		if (v < 0) {
			o += v * v;
			v = 0;
		} else if (v > 1) {
			o += (v - 1) * (v - 1);
			v = 1;
		}
		x[i] = unit_value(p, i, v);
	}
	*outside = o;
}

static double
penalised(const opt_state *s, const tl_opt_run *run)
{
	double v = 0;

	for (int j = 0; j < s->p->ncons; j++) {
		double sc = s->p->bound[j] != 0 ? fabs(s->p->bound[j]) : 1.0;
		double d = s->p->ge[j] ? s->p->bound[j] - run->c[j] : run->c[j] - s->p->bound[j];
		if (d > 0)
			v += (d / sc) * (d / sc);
	}
	return run->f / s->fs + s->mu * v;
}

/*
 * The record's run at x, or -1.  Points within TL_OPT_SAME of each range
 * are the same point: the start, given in file units, comes back from unit
 * coordinates a rounding away (0.063 as 0.06299999999999999), and running
 * it again would spend a run on nothing.
 */
static long
find_run(const opt_state *s, const double *x)
{
	for (long k = 0; k < s->r->nruns; k++) {
		int same = 1;
		for (int i = 0; i < s->p->n && same; i++)
			same = fabs(value_unit(s->p, i, s->r->run[k].x[i]) - value_unit(s->p, i, x[i])) <=
			       TL_OPT_SAME;
		if (same)
			return k;
	}
	return -1;
}

/* Run x (or find it in the record): its index, or -1 (budget spent, s->stop; error, s->st). */
static long
evaluate(opt_state *s, const double *x, int round, long budget)
{
	const tl_opt_problem *p = s->p;
	tl_opt_result *r = s->r;
	tl_opt_run *run;
	long k = find_run(s, x);

	if (k >= 0) {
		r->nrevisits++;
		return k;
	}
	if (budget >= 0 && r->nsearch >= budget) {
		s->stop = 1;
		return -1;
	}
	if (r->nruns == s->cap) {
		long cap = s->cap ? 2 * s->cap : 64;
		tl_opt_run *nr = realloc(r->run, (size_t)cap * sizeof *nr);
		if (nr == NULL) {
			s->st = tl_error_set(s->err, TL_ERR_NOMEM, "out of memory");
			s->stop = 1;
			return -1;
		}
		r->run = nr;
		s->cap = cap;
	}
	run = &r->run[r->nruns];
	memset(run, 0, sizeof *run);
	run->x = malloc((size_t)p->n * sizeof *run->x);
	run->c = malloc(((size_t)p->ncons + 1) * sizeof *run->c);
	if (run->x == NULL || run->c == NULL) {
		free(run->x);
		free(run->c);
		s->st = tl_error_set(s->err, TL_ERR_NOMEM, "out of memory");
		s->stop = 1;
		return -1;
	}
	memcpy(run->x, x, (size_t)p->n * sizeof *x);
	run->round = round;
	run->start = s->start;
	r->nruns++;
	if (round >= 0)
		r->nsearch++;
	s->st = p->fn(p->ctx, x, &run->f, run->c, &run->ok, s->err);
	if (s->st != TL_OK) {
		s->stop = 1;
		return -1;
	}
	/* a run whose numbers are not finite has failed, whatever fn said */
	if (run->ok && !isfinite(run->f))
		run->ok = 0;
	for (int j = 0; run->ok && j < p->ncons; j++)
		if (!isfinite(run->c[j]))
			run->ok = 0;
	if (!run->ok)
		r->nfailed++;
	run->feasible = run->ok && tl_opt_violation(p, run->c) == 0;
	return r->nruns - 1;
}

static int better(const tl_opt_problem *p, const tl_opt_run *a, const tl_opt_run *b);

/* The function the simplex minimises (optimise.h: P). */
static double
objective(const gsl_vector *u, void *params)
{
	opt_state *s = params;
	double x[TL_OPT_MAX_VARS], uu[TL_OPT_MAX_VARS], outside, v;
	long k;

	for (int i = 0; i < s->p->n; i++)
		uu[i] = gsl_vector_get(u, (size_t)i);
	to_x(s->p, uu, x, &outside);
	if (s->stop)
		return s->worst + 1 + outside;
	k = evaluate(s, x, s->round, s->p->budget);
	if (k < 0 || !s->r->run[k].ok)
		return s->worst + 1 + outside;
	/* a point another start ran counts for this one too: the basin is the same */
	if (s->sbest < 0 || better(s->p, &s->r->run[k], &s->r->run[s->sbest]))
		s->sbest = k;
	v = penalised(s, &s->r->run[k]);
	if (v > s->worst)
		s->worst = v;
	return v + outside;
}

/* a better than b as an answer: feasible first, then smaller f; else less violation */
static int
better(const tl_opt_problem *p, const tl_opt_run *a, const tl_opt_run *b)
{
	if (!a->ok)
		return 0;
	if (!b->ok)
		return 1;
	if (a->feasible != b->feasible)
		return a->feasible;
	if (a->feasible)
		return a->f < b->f;
	return tl_opt_violation(p, a->c) < tl_opt_violation(p, b->c);
}

void
tl_opt_result_done(tl_opt_result *r)
{
	if (r == NULL)
		return;
	for (long k = 0; k < r->nruns; k++) {
		free(r->run[k].x);
		free(r->run[k].c);
	}
	free(r->run);
	memset(r, 0, sizeof *r);
}

static tl_status
check_problem(const tl_opt_problem *p, tl_error *err)
{
	if (p->n < 1 || p->n > TL_OPT_MAX_VARS)
		return tl_error_set(err, TL_ERR_INVALID, "optimise: %d values (1 to %d)", p->n,
				    TL_OPT_MAX_VARS);
	if (p->ncons < 0 || p->ncons > TL_OPT_MAX_CONS)
		return tl_error_set(err, TL_ERR_INVALID, "optimise: %d constraints (at most %d)",
				    p->ncons, TL_OPT_MAX_CONS);
	for (int i = 0; i < p->n; i++)
		if (!(isfinite(p->lo[i]) && isfinite(p->hi[i]) && p->lo[i] < p->hi[i]) ||
		    !isfinite(p->x0[i]))
			return tl_error_set(err, TL_ERR_INVALID,
					    "optimise: value %d: range [%g, %g], start %g", i + 1,
					    p->lo[i], p->hi[i], p->x0[i]);
	for (int i = 0; i < p->n; i++)
		if (p->scale[i] == TL_SCALE_LOG && !(p->lo[i] > 0))
			return tl_error_set(err, TL_ERR_INVALID,
					    "optimise: value %d: a log scale needs a range above 0",
					    i + 1);
	for (int j = 0; j < p->ncons; j++)
		if (!isfinite(p->bound[j]))
			return tl_error_set(err, TL_ERR_INVALID, "optimise: constraint %d: bound %g",
					    j + 1, p->bound[j]);
	if (p->budget < p->n + 1)
		return tl_error_set(err, TL_ERR_INVALID,
				    "optimise: a budget of %ld runs is less than a simplex of %d "
				    "values (%d)", p->budget, p->n, p->n + 1);
	if (!(p->step > 0 && p->step <= 1) || !(p->xtol > 0 && p->xtol < 1) ||
	    !(p->near >= 0 && p->near <= 1))
		return tl_error_set(err, TL_ERR_INVALID,
				    "optimise: step %g (0, 1], xtol %g (0, 1), near %g [0, 1]",
				    p->step, p->xtol, p->near);
	if (p->nstarts < 1 || p->nstarts > TL_OPT_MAX_STARTS)
		return tl_error_set(err, TL_ERR_INVALID, "optimise: %d starts (1 to %d)",
				    p->nstarts, TL_OPT_MAX_STARTS);
	if (p->fn == NULL)
		return tl_error_set(err, TL_ERR_INVALID, "optimise: no function");
	return TL_OK;
}

/*
 * One round of the simplex from the unit point u0 with step: 1 when it
 * shrank below xtol, 0 when it stopped otherwise (budget, error), -1 when it
 * stalled: TL_OPT_STALL (n + 1) iterations in a row that ran nothing new.
 * Nelder-Mead can cycle on a plateau (a value the metric does not depend
 * on, over part of its range: reflections back and forth among the same
 * points); the record makes each cycle free, so without this the loop
 * would never end.
 */
static int
simplex_round(opt_state *s, const double *u0, double step)
{
	const tl_opt_problem *p = s->p;
	gsl_multimin_function fn = { objective, (size_t)p->n, s };
	gsl_multimin_fminimizer *m;
	gsl_vector *x = gsl_vector_alloc((size_t)p->n), *ss = gsl_vector_alloc((size_t)p->n);
	int converged = 0, stall = 0;

	m = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, (size_t)p->n);
	if (x == NULL || ss == NULL || m == NULL) {
		s->st = tl_error_set(s->err, TL_ERR_NOMEM, "out of memory");
		s->stop = 1;
		goto done;
	}
	for (int i = 0; i < p->n; i++) {
		gsl_vector_set(x, (size_t)i, u0[i]);
		/* step inward from a start on the upper bound, so the first simplex is run inside */
		gsl_vector_set(ss, (size_t)i, u0[i] + step > 1 ? -step : step);
	}
	if (gsl_multimin_fminimizer_set(m, &fn, x, ss) != GSL_SUCCESS) {
		if (s->st == TL_OK)
			s->st = tl_error_set(s->err, TL_ERR_INVALID,
					     "optimise: the simplex could not be set up");
		s->stop = 1;
		goto done;
	}
	while (!s->stop) {
		long before = s->r->nruns;
		int status = gsl_multimin_fminimizer_iterate(m);
		if (s->stop)
			break;
		stall = s->r->nruns == before ? stall + 1 : 0;
		if (stall >= TL_OPT_STALL * (p->n + 1)) {
			converged = -1;
			break;
		}
		if (status != GSL_SUCCESS) {
			/* GSL_ENOPROG: the simplex cannot move (it has shrunk to rounding) */
			converged = status == GSL_ENOPROG;
			break;
		}
		if (gsl_multimin_fminimizer_size(m) < p->xtol) {
			converged = 1;
			break;
		}
	}
done:
	if (m)
		gsl_multimin_fminimizer_free(m);
	if (x)
		gsl_vector_free(x);
	if (ss)
		gsl_vector_free(ss);
	return converged;
}

/*
 * Long on purpose: the starts and their Nelder-Mead rounds under one budget,
 * then the answer's neighbourhood; the loop state is shared throughout.
 */
tl_status
tl_optimise(const tl_opt_problem *p, tl_opt_result *r, tl_error *err)
{
	opt_state s;
	gsl_error_handler_t *old;
	double u[TL_OPT_MAX_VARS], x[TL_OPT_MAX_VARS], step;
	long k0;
	int nrounds;
	gsl_qrng *qrng = NULL;

	memset(r, 0, sizeof *r);
	if (check_problem(p, err) != TL_OK)
		return err->status;
	r->n = p->n;
	r->ncons = p->ncons;
	memset(&s, 0, sizeof s);
	s.p = p;
	s.r = r;
	s.err = err;
	s.fs = 1;
	s.mu = TL_OPT_MU0;
	for (int i = 0; i < p->n; i++) {
		double x0 = p->x0[i] < p->lo[i] ? p->lo[i] : p->x0[i] > p->hi[i] ? p->hi[i] : p->x0[i];
		u[i] = value_unit(p, i, x0);   /* in [0, 1]: lo and hi map to 0 and 1 exactly */
	}
	/* the start first, as given (clamped): its metric is the scale, and a start that
	 * fails is an error */
	for (int i = 0; i < p->n; i++)
		x[i] = p->x0[i] < p->lo[i] ? p->lo[i] : p->x0[i] > p->hi[i] ? p->hi[i] : p->x0[i];
	k0 = evaluate(&s, x, 0, p->budget);
	if (s.st != TL_OK)
		goto fail;
	if (!r->run[k0].ok) {
		s.st = tl_error_set(err, TL_ERR_INVALID, "optimise: the start point failed");
		goto fail;
	}
	if (r->run[k0].f != 0)
		s.fs = fabs(r->run[k0].f);
	s.worst = penalised(&s, &r->run[k0]);
	old = gsl_set_error_handler_off();
	if (p->nstarts > 1) {
		qrng = gsl_qrng_alloc(gsl_qrng_sobol, (unsigned)p->n);
		if (qrng == NULL) {
			gsl_set_error_handler(old);
			s.st = tl_error_set(err, TL_ERR_NOMEM, "out of memory (Sobol starts)");
			goto fail;
		}
	}
	nrounds = p->ncons > 0 ? TL_OPT_ROUNDS : 1;
	for (int a = 0; a < p->nstarts && !s.stop; a++) {
		long first = k0;
		s.start = a;
		if (a > 0) {
			/* the next Sobol point of the box, run as this start's first point */
			gsl_qrng_get(qrng, u);
			for (int i = 0; i < p->n; i++)
				x[i] = unit_value(p, i, u[i]);
			first = evaluate(&s, x, 0, p->budget);
			if (s.st != TL_OK || s.stop)
				break;
			r->start_best[a] = -1;
			r->nstarts = a + 1;
			if (!r->run[first].ok)
				continue;
		}
		r->nstarts = a + 1;
		s.sbest = first;
		step = p->step;
		for (int k = 0; k < nrounds && !s.stop; k++) {
			long b = -1;
			s.round = k;
			s.mu = TL_OPT_MU0 * pow(TL_OPT_MU_GROWTH, k);
			/* this round's penalised values of the runs so far: the worst for
			 * failures; the round starts from this start's best point (the
			 * first round: the start itself) */
			s.worst = -HUGE_VAL;
			for (long q = 0; q < r->nruns; q++)
				if (r->run[q].ok) {
					double v = penalised(&s, &r->run[q]);
					if (v > s.worst)
						s.worst = v;
				}
			b = k == 0 ? first : s.sbest;
			for (int i = 0; i < p->n; i++)
				u[i] = value_unit(p, i, r->run[b].x[i]);
			int end = simplex_round(&s, u, step);
			r->start_end[a] = end;
			r->start_best[a] = s.sbest;
			r->rounds = k + 1;
			step *= TL_OPT_STEP_SHRINK;
			if (step < 10 * p->xtol)
				step = 10 * p->xtol;
		}
	}
	if (qrng)
		gsl_qrng_free(qrng);
	gsl_set_error_handler(old);
	if (s.st != TL_OK)
		goto fail;
	r->best = 0;
	for (long q = 1; q < r->nruns; q++)
		if (better(p, &r->run[q], &r->run[r->best]))
			r->best = q;
	/* the answer's start: the first whose best it is */
	{
		int a = 0;
		while (a < r->nstarts - 1 && r->start_best[a] != r->best)
			a++;
		if (r->start_best[a] != r->best)
			a = r->run[r->best].start;
		r->converged = r->start_end[a] == 1;
		r->stalled = r->start_end[a] == -1;
	}
	r->feasible = r->run[r->best].feasible;
	/* the neighbourhood: +-near of each range around the answer, not counted in the budget */
	s.stop = 0;
	for (int i = 0; i < p->n; i++) {
		r->near_lo[i] = r->near_hi[i] = -1;
		if (p->near <= 0)
			continue;
		for (int side = 0; side < 2; side++) {
			long best = r->best, k;
			memcpy(x, r->run[best].x, (size_t)p->n * sizeof *x);
			/* +-near of the range in its unit coordinate (in log10 for a log value),
			 * held inside the range */
			{
				double v = value_unit(p, i, x[i]) + (side ? 1 : -1) * p->near;
				x[i] = v <= 0 ? p->lo[i] : v >= 1 ? p->hi[i] : unit_value(p, i, v);
			}
			if (x[i] == r->run[best].x[i])
				continue;
			k = evaluate(&s, x, -1, -1);
			if (s.st != TL_OK)
				goto fail;
			if (side)
				r->near_hi[i] = k;
			else
				r->near_lo[i] = k;
			if (r->run[k].feasible && r->feasible && r->run[k].f < r->run[r->best].f)
				r->near_better = 1;
		}
	}
	return TL_OK;
fail:
	tl_opt_result_done(r);
	return err->status;
}
