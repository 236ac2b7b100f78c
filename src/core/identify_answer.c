/*
 * identify_answer.c - the end of each start and the answer of the
 * identification: the options' defaults, how a start ended, the starts
 * compared, the answer rule (which start is the answer, whether it is
 * unique, how well each parameter is determined), and the many-start driver
 * (tl_identify_run).  The iteration itself: identify.c; shared:
 * identify_int.h.
 */
#include "config.h"
#include "identify.h"
#include "identify_int.h"
#include "splitmix.h"

#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Two starts found the same answer when every ln p agrees to this (0.01 %). */
#define TL_ID_SAME 1e-4

void
tl_id_options_default(tl_id_options *o)
{
	o->tol_f = TL_ID_DEFAULT_TOL_F;
	o->tol_zeta = TL_ID_DEFAULT_TOL_ZETA;
	o->nstarts = TL_ID_DEFAULT_STARTS;
	o->seed = TL_ID_DEFAULT_SEED;
	o->max_iter = TL_ID_DEFAULT_MAX_ITER;
	o->gravity = TL_GRAVITY_MODEL;
}

const char *
tl_id_state_text(tl_id_state s)
{
	switch (s) {
	case TL_ID_RUNNING:    return "running";
	case TL_ID_EXACT:      return "converged: targets met to round-off";
	case TL_ID_GRADIENT:   return "converged: gradient zero";
	case TL_ID_SMALL_STEP: return "converged: step below tolerance";
	case TL_ID_STALLED:    return "stopped: no step lowers the cost";
	case TL_ID_MAXITER:    return "not converged: iteration limit";
	case TL_ID_BAD_START:  return "bad start: cannot be evaluated";
	}
	return "?";
}

int
tl_id_state_converged(tl_id_state s)
{
	return s == TL_ID_EXACT || s == TL_ID_GRADIENT || s == TL_ID_SMALL_STEP ||
	       s == TL_ID_STALLED;
}

void
tl_identify_finish_start(tl_identify *w)
{
	tl_id_result *res = &w->result[w->start];
	int nt = w->targets.nmodes;

	res->state = w->state;
	if (w->state == TL_ID_STALLED && w->last_reject.text[0])
		snprintf(res->why, sizeof res->why, "every trial step was refused: %.400s",
			 w->last_reject.text);
	res->iter = w->iter;
	res->iter_prefit = w->phase == 0 ? w->iter : w->iter_prefit;
	res->nevals = w->nevals;
	res->same_as_best = 0;
	if (w->start >= w->nresults)
		w->nresults = w->start + 1;
	if (w->state == TL_ID_BAD_START) {
		res->cost = HUGE_VAL;
		res->reached = res->consistent = 0;
		memcpy(res->theta, res->theta0, sizeof res->theta);
		return;
	}
	memcpy(res->theta, w->cur.theta, sizeof res->theta);
	res->cost = w->cur.cost;
	res->reached = 1;
	for (int k = 0; k < nt; k++) {
		const tl_target_mode *tm = &w->targets.mode[k];
		res->err_f[k] = (w->cur.f[k] - tm->f) / tm->f;
		res->err_zeta[k] = w->cur.zeta[k] - tm->zeta;
		if ((tm->weight_f > 0 && fabs(res->err_f[k]) > w->opt.tol_f) ||
		    (tm->weight_zeta > 0 && fabs(res->err_zeta[k]) > w->opt.tol_zeta))
			res->reached = 0;
	}
	/* the rule's pairing at the end point must be the tracked one */
	{
		const tl_analysis *a = &w->ana[w->icur];
		tl_pairing p;
		int np;
		res->consistent =
			tl_pair_modes(&w->sub, &a->lin, &a->dmp, &w->targets, &p, &np, NULL) ==
				TL_OK &&
			np == nt;
		for (int k = 0; k < nt && res->consistent; k++)
			res->consistent = p.pair[k] == w->cur.pair[k];
		for (int k = 0; k < w->cur.nown && res->consistent; k++)
			res->consistent = p.reason[w->cur.pair[nt + k]] == TL_PAIR_UNREPORTED;
	}
}

/* The fit's weakest direction as text: "+0.71 ln k_S2 -0.70 ln c_L3". */
static void
describe_vector(const tl_identify *w, const double *v, char *out, size_t size)
{
	size_t used = 0;

	out[0] = '\0';
	for (int i = 0; i < w->np && used < size; i++) {
		char name[TL_NAME_MAX + 4];
		if (fabs(v[i]) < 0.1)
			continue;
		identify_param_name(w, i, name, sizeof name);
		used += (size_t)snprintf(out + used, size - used, "%s%+.2f ln %s", used ? " " : "",
					 v[i], name);
	}
}

double
tl_identify_depth(const tl_identify *w, const double *theta)
{
	double d = 0.0;
	for (int i = 0; i < w->np; i++) {
		double mid = 0.5 * (w->lo[i] + w->hi[i]), half = 0.5 * (w->hi[i] - w->lo[i]);
		double u = half > 0.0 ? (theta[i] - mid) / half : 0.0;
		d += u * u;
	}
	return d;
}

/*
 * The answer rule (identify.h): a start that reaches every target beats one
 * that does not; among those that do, the one deepest inside the plausible
 * box (their costs differ only by round-off); among those that do not, the
 * least cost.
 */
static int
better_answer(const tl_id_result *a, const tl_id_result *b)
{
	if (a->reached != b->reached)
		return a->reached;
	if (a->reached)
		return a->depth < b->depth;
	return a->cost < b->cost;
}

/*
 * The distinct answers that reach the targets (b, the best, first): more
 * than one means the data do not single one out.
 */
static void
find_answers(tl_identify *w, const tl_id_result *b)
{
	int np = w->np;

	w->nanswers = 0;
	if (b->reached)
		w->answer_start[w->nanswers++] = w->best;
	for (int s = 0; s < w->nresults; s++) {
		const tl_id_result *r = &w->result[s];
		int known = 0;
		if (!tl_id_state_converged(r->state) || !r->consistent || !r->reached)
			continue;
		for (int a = 0; a < w->nanswers && !known; a++) {
			double dmax = 0.0;
			for (int i = 0; i < np; i++)
				if (fabs(r->theta[i] - w->result[w->answer_start[a]].theta[i]) > dmax)
					dmax = fabs(r->theta[i] - w->result[w->answer_start[a]].theta[i]);
			known = dmax <= TL_ID_SAME;
		}
		if (!known)
			w->answer_start[w->nanswers++] = s;
	}
}

/* From the SVD of J: the singular values, V, the rank, the condition and the sd of ln p. */
static void
diagnose(tl_identify *w)
{
	int np = w->np, nr = w->nr;

	for (int j = 0; j < np; j++) {
		w->sv[j] = j < (np < nr ? np : nr) ? w->svd_s[j] : 0.0;
		for (int i = 0; i < np; i++)
			w->V[IDX(i, j, np)] = w->svd_vt[IDX(j, i, np)];
	}
	w->rank = 0;
	for (int j = 0; j < np; j++)
		w->rank += w->sv[j] > TL_ID_RCOND * w->sv[0] && w->sv[j] > 0;
	w->cond = w->rank == np ? w->sv[0] / w->sv[np - 1] : HUGE_VAL;
	for (int i = 0; i < np; i++) {
		double var = 0.0;
		int undetermined = 0;
		for (int j = 0; j < np; j++) {
			double v = w->V[IDX(i, j, np)];
			if (j < w->rank)
				var += v * v / (w->sv[j] * w->sv[j]);
			else if (fabs(v) > 1e-6)
				undetermined = 1;
		}
		w->sd[i] = undetermined ? HUGE_VAL : sqrt(var);
	}
}

/* The error of an answer b that misses the targets: its worst miss, the parameters on a bound. */
static tl_status
unreachable(const tl_identify *w, const tl_id_result *b, tl_error *err)
{
	int np = w->np, nt = w->targets.nmodes;
	int wk = 0, wz = 0;
	double worst = -1.0;
	char bounds[TL_ERROR_MAX / 2] = "";
	size_t used = 0;

	/* the worst miss in units of its tolerance */
	for (int k = 0; k < nt; k++) {
		const tl_target_mode *tm = &w->targets.mode[k];
		double ef = tm->weight_f > 0 ? fabs(b->err_f[k]) / w->opt.tol_f : 0;
		double ez = tm->weight_zeta > 0 ? fabs(b->err_zeta[k]) / w->opt.tol_zeta : 0;
		if (ef > worst) {
			worst = ef;
			wk = k;
			wz = 0;
		}
		if (ez > worst) {
			worst = ez;
			wk = k;
			wz = 1;
		}
	}
	for (int i = 0; i < np && used < sizeof bounds; i++) {
		char name[TL_NAME_MAX + 4];
		if (!w->at_bound[i])
			continue;
		identify_param_name(w, i, name, sizeof name);
		used += (size_t)snprintf(bounds + used, sizeof bounds - used, "%s%s at its %s "
					 "bound %.4g", used ? ", " : "", name,
					 w->at_bound[i] < 0 ? "lower" : "upper",
					 exp(b->theta[i]));
	}
	if (wz)
		return tl_error_set(err, TL_ERR_UNREACHABLE,
				    "the targets cannot be reached within the plausible "
				    "ranges: the best fit misses mode %d's damping ratio by "
				    "%+.4f (tolerance %.4f)%s%s", w->targets.mode[wk].number,
				    b->err_zeta[wk], w->opt.tol_zeta, used ? "; " : "",
				    bounds);
	return tl_error_set(err, TL_ERR_UNREACHABLE,
			    "the targets cannot be reached within the plausible ranges: the "
			    "best fit misses mode %d's frequency by %+.2f %% (tolerance "
			    "%.2f %%)%s%s", w->targets.mode[wk].number, 100 * b->err_f[wk],
			    100 * w->opt.tol_f, used ? "; " : "", bounds);
}

tl_status
tl_identify_conclude(tl_identify *w, tl_error *err)
{
	int np = w->np, nr = w->nr, counts[TL_ID_BAD_START + 1] = { 0 };
	const tl_id_result *b;
	tl_status st;
	tl_error why;

	w->best = -1;
	for (int s = 0; s < w->nresults; s++) {
		tl_id_result *r = &w->result[s];
		counts[r->state]++;
		r->depth = tl_identify_depth(w, r->theta);
		if (!tl_id_state_converged(r->state) || !r->consistent)
			continue;
		if (w->best < 0 || better_answer(r, &w->result[w->best]))
			w->best = s;
	}
	if (w->best < 0)
		return tl_error_set(err, TL_ERR_NOCONV,
				    "no start converged to a consistently paired answer "
				    "(%d starts: %d bad, %d at the iteration limit, %d converged but "
				    "paired inconsistently)", w->nresults, counts[TL_ID_BAD_START],
				    counts[TL_ID_MAXITER],
				    w->nresults - counts[TL_ID_BAD_START] - counts[TL_ID_MAXITER]);
	b = &w->result[w->best];
	w->nsame = 0;
	for (int s = 0; s < w->nresults; s++) {
		tl_id_result *r = &w->result[s];
		double dmax = 0.0;
		if (!tl_id_state_converged(r->state) || !r->consistent)
			continue;
		for (int i = 0; i < np; i++)
			if (fabs(r->theta[i] - b->theta[i]) > dmax)
				dmax = fabs(r->theta[i] - b->theta[i]);
		r->same_as_best = dmax <= TL_ID_SAME;
		w->nsame += r->same_as_best;
	}

	/* distinct answers that reach the targets: more than one means the data do not single one out */
	find_answers(w, b);

	/* the answer into the full model, its analysis, pairing and Jacobian */
	for (int i = 0; i < np; i++) {
		tl_segment *sg = &w->model.seg[w->pseg[i]];
		if (w->pkind[i] == TL_ID_STIFFNESS)
			sg->k = exp(b->theta[i]);
		else
			sg->c = exp(b->theta[i]);
		w->at_bound[i] = b->theta[i] <= w->lo[i] + TL_ID_ON_BOUND   ? -1
				 : b->theta[i] >= w->hi[i] - TL_ID_ON_BOUND ? 1
									    : 0;
	}
	w->icur = 0;
	w->phase = 1;
	if (identify_evaluate(w, b->theta, &w->ana[0], &w->cur, NULL, &why) != 0) {
		if (err)
			*err = why;
		return TL_ERR_NOCONV;
	}
	identify_jacobian(w, &w->ana[0], &w->cur, w->J, w->jf, w->jz);
	identify_apply_theta(&w->sub, w, b->theta);
	st = tl_analysis_run(&w->sub, w->opt.gravity, &w->answer, err);
	if (st != TL_OK)
		return st;
	{
		int npaired;
		st = tl_pair_modes(&w->sub, &w->answer.lin, &w->answer.dmp, &w->targets,
				   &w->pairing, &npaired, err);
		if (st != TL_OK)
			return st;
	}

	/* diagnostics: SVD of J, rank, condition, standard deviations of ln p */
	st = identify_svd(w, w->J, err);
	if (st != TL_OK)
		return st;
	diagnose(w);

	if (w->rank < np) {
		char vec[TL_ERROR_MAX / 2];
		describe_vector(w, &w->V[IDX(0, np - 1, np)], vec, sizeof vec);
		return tl_error_set(err, TL_ERR_SINGULAR,
				    "the targets do not determine every parameter: the Jacobian "
				    "has rank %d for %d parameters (%d residuals); undetermined: %s",
				    w->rank, np, nr, vec);
	}
	if (!b->reached)
		return unreachable(w, b, err);
	return TL_OK;
}

tl_status
tl_identify_eval(tl_identify *w, const double *theta, double *r, tl_error *err)
{
	tl_error why;

	if (identify_evaluate(w, theta, &w->ana[1 - w->icur], &w->trial, &w->cur, &why) != 0) {
		if (err)
			*err = why;
		return TL_ERR_INVALID;
	}
	memcpy(r, w->trial.r, sizeof(double) * (size_t)w->nr);
	return TL_OK;
}

tl_status
tl_identify_run(tl_identify *w, tl_error *err)
{
	tl_status st;
	tl_error why;

	w->nresults = 0;
	for (int s = 0; s < w->opt.nstarts; s++) {
		st = tl_identify_start(w, s, &why);
		if (st != TL_OK) {
			if (err)
				*err = why;
			return st;
		}
		while (tl_identify_test(w) == TL_ID_RUNNING) {
			st = tl_identify_iterate(w, err);
			if (st != TL_OK)
				return st;
		}
		tl_identify_finish_start(w);
	}
	return tl_identify_conclude(w, err);
}

tl_status
tl_identify_one_dof(const tl_linear *lin, double f, double zeta, double *k, double *c,
		    tl_error *err)
{
	double omega = 2 * M_PI * f;

	if (lin->n != 1)
		return tl_error_set(err, TL_ERR_RANGE,
				    "the one-degree-of-freedom formula needs exactly one free joint "
				    "(the system has %d)", lin->n);
	/* lambda^2 M + lambda c + (k + Kg) = 0 has |lambda| = sqrt((k + Kg)/M) */
	*k = lin->M[0] * omega * omega - lin->Kg[0];
	*c = 2 * zeta * omega * lin->M[0];
	return TL_OK;
}

void
tl_id_format_sd(double sd, char *out, size_t size)
{
	if (!isfinite(sd))
		snprintf(out, size, "undetermined");
	else if (sd > TL_ID_SD_UNDETERMINED)
		snprintf(out, size, "x/ >%.0f", exp(TL_ID_SD_UNDETERMINED));
	else if (sd < 1.0)
		snprintf(out, size, "%.3g %%", 100 * sd);
	else
		snprintf(out, size, "x/ %.3g", exp(sd));
}

const char *
tl_id_bound_mark(const tl_identify *w, const double *theta, int i, int on_bound)
{
	if (on_bound && w->at_bound[i])
		return "*";
	return theta[i] - w->lo[i] < TL_ID_NEAR_BOUND || w->hi[i] - theta[i] < TL_ID_NEAR_BOUND
		       ? "~"
		       : " ";
}
