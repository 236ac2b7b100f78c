/*
 * idgeom.c - the identification with free geometry (idgeom.h): a priors
 * file, the residual function, and GSL's trust-region Levenberg-Marquardt
 * (gsl_multifit_nlinear) around them.
 *
 * Why GSL here when identify.c has its own Levenberg-Marquardt: that one
 * steps on analytic eigenvalue sensitivities of k and c and follows modes by
 * shape; geometry has no analytic sensitivity here, and a forward-difference
 * Jacobian with a kept trust-region solver (and its covariance) is what GSL
 * already does well.
 */
#include "config.h"
#include "idgeom.h"
#include "ini.h"
#include "params.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RAD_PER_DEG (M_PI / 180.0)
/* GSL's convergence tests (gsl_multifit_nlinear_driver): step, gradient, cost */
#define GEOM_XTOL 1e-10
#define GEOM_GTOL 1e-12
#define GEOM_FTOL 1e-14

static const char *const sd_keys[] = { "angle_sd", "length_sd", "cg_axial_sd",
				       "cg_anterior_sd" };
static const char *const value_keys[] = { "angle", "length", "cg_axial", "cg_anterior" };

const char *
tl_geom_value_key(tl_geom_kind k)
{
	return value_keys[k];
}

static double *
geom_field(tl_segment *s, tl_geom_kind k)
{
	switch (k) {
	case TL_GEOM_ANGLE: return &s->angle;
	case TL_GEOM_LENGTH: return &s->L;
	case TL_GEOM_CG_AXIAL: return &s->cg_axial;
	default: return &s->cg_anterior;
	}
}

tl_status
tl_geom_priors_read(const char *path, const tl_model *m, tl_geom_priors *pr, tl_error *err)
{
	tl_ini *doc;
	tl_status st = tl_ini_parse_file(path, &doc, err);

	if (st != TL_OK)
		return st;
	pr->n = 0;
	for (size_t i = 0; i < doc->nsections; i++) {
		const tl_ini_section *sec = &doc->sections[i];
		int s;
		if (strcmp(sec->type, "priors") == 0)
			continue;   /* name and source of the whole file */
		if (strcmp(sec->type, "segment") != 0) {
			st = tl_error_at(err, TL_ERR_SYNTAX, path, sec->line,
					 "[%s]: expected [priors] or [segment NAME]", sec->type);
			goto out;
		}
		if ((s = tl_model_find_segment(m, sec->label)) < 0) {
			st = tl_error_at(err, TL_ERR_INVALID, path, sec->line,
					 "[segment %s]: the model has no such segment", sec->label);
			goto out;
		}
		for (size_t e = 0; e < sec->nentries; e++) {
			const tl_ini_entry *en = &sec->entries[e];
			int k = -1;
			double v;
			for (int q = 0; q < 4; q++)
				if (strcmp(en->key, sd_keys[q]) == 0)
					k = q;
			if (strcmp(en->key, "source") == 0)
				continue;
			if (k < 0) {
				st = tl_error_at(err, TL_ERR_SYNTAX, path, en->line,
						 "[segment %s] %s: not a prior (angle_sd, length_sd, "
						 "cg_axial_sd, cg_anterior_sd or source)",
						 sec->label, en->key);
				goto out;
			}
			if (tl_parse_real(en->value, &v) != 0 || !isfinite(v) || !(v > 0)) {
				st = tl_error_at(err, TL_ERR_RANGE, path, en->line,
						 "[segment %s] %s: a standard deviation > 0, not '%s'",
						 sec->label, en->key, en->value);
				goto out;
			}
			if (pr->n == TL_GEOM_MAX_PRIORS) {
				st = tl_error_at(err, TL_ERR_RANGE, path, en->line,
						 "more than %d priors", TL_GEOM_MAX_PRIORS);
				goto out;
			}
			pr->p[pr->n].seg = s;
			pr->p[pr->n].kind = (tl_geom_kind)k;
			pr->p[pr->n].sd = k == TL_GEOM_ANGLE ? v * RAD_PER_DEG : v;
			pr->p[pr->n].mean = *geom_field((tl_segment *)&m->seg[s], (tl_geom_kind)k);
			pr->n++;
		}
	}
	if (pr->n == 0)
		st = tl_error_set(err, TL_ERR_INVALID, "%s: no prior frees a geometric value", path);
out:
	tl_ini_free(doc);
	return st;
}

void
tl_geom_opts_default(tl_geom_opts *o)
{
	o->tol_f = TL_ID_DEFAULT_TOL_F;
	o->tol_zeta = TL_ID_DEFAULT_TOL_ZETA;
	o->slow_f = 0.0;
	o->slow_tol = 0.0;
	o->max_iter = TL_GEOM_DEFAULT_MAX_ITER;
	o->gravity = TL_GRAVITY_MODEL;
}

/* What the residual function needs. */
struct geom_ctx {
	const tl_model *m0;
	const tl_targets *t;
	const tl_geom_priors *pr;
	const tl_geom_opts *o;
	tl_geom_fit *fit;
	tl_model trial;
	int nr;
	int nevals;
};

/*
 * ln p of joint parameter i from the fit's variable y: inside the plausible
 * range [lo, hi] (in ln p) by ln p = mid + half tanh(y), so that the
 * unconstrained minimiser cannot leave it; without a range, ln p = x0 + y.
 */
static double
joint_lnp(const tl_geom_fit *fit, int i, double y)
{
	return fit->half[i] > 0 ? fit->mid[i] + fit->half[i] * tanh(y) : fit->x0[i] + y;
}

/* d ln p / d y at y (for the standard deviations). */
static double
joint_dlnp(const tl_geom_fit *fit, int i, double y)
{
	double th = tanh(y);
	return fit->half[i] > 0 ? fit->half[i] * (1 - th * th) : 1.0;
}

/* The model at x: joints from y, geometry from u (cg_axial follows a length). */
static void
model_at(const struct geom_ctx *c, const double *x, tl_model *m)
{
	const tl_geom_fit *fit = c->fit;

	*m = *c->m0;
	for (int i = 0; i < fit->njoint; i++) {
		tl_segment *s = &m->seg[fit->pseg[i]];
		if (fit->pkind[i] == TL_ID_STIFFNESS)
			s->k = exp(joint_lnp(fit, i, x[i]));
		else
			s->c = exp(joint_lnp(fit, i, x[i]));
	}
	for (int i = 0; i < c->pr->n; i++) {
		const tl_geom_prior *p = &c->pr->p[i];
		tl_segment *s = &m->seg[p->seg];
		double v = p->mean + p->sd * x[fit->njoint + i];
		if (p->kind == TL_GEOM_LENGTH && p->mean > 0)
			s->cg_axial *= v / p->mean;
		*geom_field(s, p->kind) = v;
	}
}

/*
 * Residuals at x into r (c->nr values): targets, the slow mode, the priors.
 * Fills fit->f, zeta, err_*, slow_fn for the point.  Returns the number of
 * targets paired (all of them, or the point gets TL_GEOM_UNPAIRED).
 */
static int
residuals(struct geom_ctx *c, const double *x, double *r)
{
	tl_geom_fit *fit = c->fit;
	const tl_targets *t = c->t;
	tl_pairing pp;
	tl_error e2;
	int npaired = 0, nr = 0;

	c->nevals++;
	model_at(c, x, &c->trial);
	fit->slow_fn = NAN;
	if (tl_analysis_run(&c->trial, c->o->gravity, &fit->an, &e2) != TL_OK ||
	    tl_pair_modes(&c->trial, &fit->an.lin, &fit->an.dmp, t, &pp, &npaired, &e2) != TL_OK)
		npaired = 0;
	for (int k = 0; k < t->nmodes; k++) {
		if (npaired == t->nmodes) {
			const tl_damped_mode *md = &fit->an.dmp.mode[pp.pair[k]];
			fit->f[k] = md->fn;
			fit->zeta[k] = md->zeta;
			fit->err_f[k] = (md->fn - t->mode[k].f) / t->mode[k].f;
			fit->err_zeta[k] = md->zeta - t->mode[k].zeta;
			r[nr++] = t->mode[k].weight_f > 0 ? fit->err_f[k] / c->o->tol_f : 0.0;
			r[nr++] = t->mode[k].weight_zeta > 0 ? fit->err_zeta[k] / c->o->tol_zeta : 0.0;
		} else {
			fit->f[k] = fit->zeta[k] = fit->err_f[k] = fit->err_zeta[k] = NAN;
			r[nr++] = TL_GEOM_UNPAIRED;
			r[nr++] = TL_GEOM_UNPAIRED;
		}
	}
	if (npaired == t->nmodes)
		for (int i = 0; i < fit->an.dmp.nmodes; i++) {
			const tl_damped_mode *md = &fit->an.dmp.mode[i];
			if (md->kind == TL_ROOT_OSCILLATORY && md->fn < t->min_frequency &&
			    !(md->fn >= fit->slow_fn))
				fit->slow_fn = md->fn;
		}
	if (c->o->slow_f > 0)
		r[nr++] = isfinite(fit->slow_fn) ? (fit->slow_fn - c->o->slow_f) / c->o->slow_tol
						 : TL_GEOM_UNPAIRED;
	for (int i = 0; i < c->pr->n; i++)
		r[nr++] = x[fit->njoint + i];
	return npaired;
}

/*
 * GSL's residual function.  x and f may be strided views (the finite-
 * difference Jacobian evaluates into a column of J): go through get/set.
 */
static int
gsl_f(const gsl_vector *x, void *params, gsl_vector *f)
{
	struct geom_ctx *c = params;
	double xv[TL_GEOM_MAX_PARAMS], r[TL_ID_MAX_RESID + 1 + TL_GEOM_MAX_PRIORS];

	for (size_t i = 0; i < x->size; i++)
		xv[i] = gsl_vector_get(x, i);
	residuals(c, xv, r);
	for (size_t i = 0; i < f->size; i++)
		gsl_vector_set(f, i, r[i]);
	return GSL_SUCCESS;
}

/*
 * Long on purpose: the GSL fit in its steps: the start mapped into the ranges,
 * the solver's iterations, back to ln p with the sd, the answer's analysis.
 */
tl_status
tl_geom_identify(const tl_model *m, const tl_targets *t, char free_joints[][TL_NAME_MAX],
		 int nfree, const tl_geom_priors *pr, const tl_geom_opts *o, tl_geom_fit *fit,
		 tl_error *err)
{
	const gsl_multifit_nlinear_type *type = gsl_multifit_nlinear_trust;
	gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
	gsl_multifit_nlinear_workspace *ws = NULL;
	gsl_multifit_nlinear_fdf fdf;
	gsl_matrix *covar = NULL;
	gsl_vector *x0 = NULL;
	gsl_error_handler_t *old_handler;
	struct geom_ctx c;
	tl_status st = TL_OK;
	int np, info = 0, gs;
	double r[TL_ID_MAX_RESID + 1 + TL_GEOM_MAX_PRIORS];

	if (t->base[0])
		return tl_error_set(err, TL_ERR_INVALID,
				    "--geometry fits the whole chain: targets '%s' test it from %s",
				    t->name, t->base);
	if (!(o->tol_f > 0) || !(o->tol_zeta > 0) || (o->slow_f > 0 && !(o->slow_tol > 0)))
		return tl_error_set(err, TL_ERR_INVALID, "tolerances must be > 0");
	if (nfree < 0 || 2 * nfree > TL_ID_MAX_PARAMS)
		return tl_error_set(err, TL_ERR_INVALID, "at most %d free joints",
				    TL_ID_MAX_PARAMS / 2);
	memset(fit, 0, sizeof *fit);
	fit->njoint = 2 * nfree;
	fit->ngeom = pr->n;
	fit->ntargets = t->nmodes;
	for (int j = 0; j < nfree; j++) {
		int s = tl_model_find_joint(m, free_joints[j]);
		if (s < 0 || m->seg[s].locked)
			return tl_error_set(err, TL_ERR_INVALID, "no free joint '%s' in the model",
					    free_joints[j]);
		fit->pseg[2 * j] = fit->pseg[2 * j + 1] = s;
		fit->pkind[2 * j] = TL_ID_STIFFNESS;
		fit->pkind[2 * j + 1] = TL_ID_DAMPING;
		if (!(m->seg[s].k > 0) || !(m->seg[s].c > 0))
			return tl_error_set(err, TL_ERR_INVALID,
					    "joint %s needs k > 0 and c > 0 to start from",
					    free_joints[j]);
		fit->x0[2 * j] = log(m->seg[s].k);
		fit->x0[2 * j + 1] = log(m->seg[s].c);
		for (int q = 2 * j; q <= 2 * j + 1; q++) {
			double lo = q == 2 * j ? m->seg[s].k_min : m->seg[s].c_min;
			double hi = q == 2 * j ? m->seg[s].k_max : m->seg[s].c_max;
			fit->half[q] = 0.0;
			if (lo > 0 && hi > lo) {
				double z;
				fit->mid[q] = 0.5 * (log(lo) + log(hi));
				fit->half[q] = 0.5 * (log(hi) - log(lo));
				/* the start inside the range, off its very edge */
				z = (fit->x0[q] - fit->mid[q]) / fit->half[q];
				z = fmax(-1 + 1e-9, fmin(1 - 1e-9, z));
				fit->x[q] = atanh(z);
			}
		}
	}
	np = fit->njoint + fit->ngeom;
	c.m0 = m;
	c.t = t;
	c.pr = pr;
	c.o = o;
	c.fit = fit;
	c.nevals = 0;
	c.nr = 2 * t->nmodes + (o->slow_f > 0) + pr->n;
	if (np == 0 || c.nr < np)
		return tl_error_set(err, TL_ERR_INVALID,
				    "%d parameters for %d residuals: nothing to fit", np, c.nr);
	if (residuals(&c, fit->x, r) != t->nmodes)
		return tl_error_set(err, TL_ERR_NOCONV,
				    "the model's own values cannot be paired with every target: "
				    "identify the joints first");

	/* GSL reports through its handler by default (abort): errors come back as codes */
	old_handler = gsl_set_error_handler_off();
	memset(&fdf, 0, sizeof fdf);
	fdf.f = gsl_f;
	fdf.df = NULL;          /* forward differences */
	fdf.fvv = NULL;
	fdf.n = (size_t)c.nr;
	fdf.p = (size_t)np;
	fdf.params = &c;
	fp.trs = gsl_multifit_nlinear_trs_lm;
	ws = gsl_multifit_nlinear_alloc(type, &fp, (size_t)c.nr, (size_t)np);
	x0 = gsl_vector_alloc((size_t)np);
	covar = gsl_matrix_alloc((size_t)np, (size_t)np);
	if (ws == NULL || x0 == NULL || covar == NULL) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto out;
	}
	for (int i = 0; i < np; i++)
		gsl_vector_set(x0, (size_t)i, fit->x[i]);
	gsl_multifit_nlinear_init(x0, &fdf, ws);
	gs = gsl_multifit_nlinear_driver((size_t)o->max_iter, GEOM_XTOL, GEOM_GTOL, GEOM_FTOL, NULL,
					 NULL, &info, ws);
	snprintf(fit->why, sizeof fit->why, "%s",
		 gs != GSL_SUCCESS ? gsl_strerror(gs)
		 : info == 1	   ? "converged: small step"
		 : info == 2	   ? "converged: small gradient"
				   : "converged");
	if (gs != GSL_SUCCESS && gs != GSL_EMAXITER && gs != GSL_ENOPROG) {
		st = tl_error_set(err, TL_ERR_NOCONV, "the geometry fit failed: %s", fit->why);
		goto out;
	}
	fit->iter = (int)gsl_multifit_nlinear_niter(ws);
	for (int i = 0; i < np; i++)
		fit->x[i] = gsl_vector_get(ws->x, (size_t)i);
	gsl_multifit_nlinear_covar(ws->J, 0.0, covar);
	for (int i = 0; i < np; i++)
		fit->sd[i] = sqrt(gsl_matrix_get(covar, (size_t)i, (size_t)i));
	for (int i = 0; i < fit->njoint; i++) {
		/* back to ln p, and its sd to first order */
		fit->sd[i] *= joint_dlnp(fit, i, fit->x[i]);
		fit->x[i] = joint_lnp(fit, i, fit->x[i]);
	}
	/* the answer's residuals, errors and analysis */
	for (int i = 0; i < np; i++)
		x0->data[i] = gsl_vector_get(ws->x, (size_t)i);   /* contiguous copy */
	if (residuals(&c, x0->data, r) != t->nmodes) {
		st = tl_error_set(err, TL_ERR_NOCONV,
				  "the geometry fit ended where the targets cannot be paired");
		goto out;
	}
	fit->cost = 0.0;
	for (int i = 0; i < c.nr; i++)
		fit->cost += 0.5 * r[i] * r[i];
	model_at(&c, x0->data, &fit->model);
	fit->nevals = c.nevals;
	fit->reached = 1;
	for (int k = 0; k < t->nmodes; k++)
		if ((t->mode[k].weight_f > 0 && fabs(fit->err_f[k]) > o->tol_f) ||
		    (t->mode[k].weight_zeta > 0 && fabs(fit->err_zeta[k]) > o->tol_zeta))
			fit->reached = 0;
	for (int i = 0; i < fit->njoint; i++) {
		const tl_segment *s = &m->seg[fit->pseg[i]];
		double lo = fit->pkind[i] == TL_ID_STIFFNESS ? s->k_min : s->c_min;
		double hi = fit->pkind[i] == TL_ID_STIFFNESS ? s->k_max : s->c_max;
		/* within 1 % of a bound (as identify's "~"): the tanh map holds it there */
		fit->outside[i] = lo > 0 && fit->x[i] - log(lo) < 0.01   ? -1
				  : hi > 0 && log(hi) - fit->x[i] < 0.01 ? 1
									 : 0;
	}
	if (!fit->reached)
		st = tl_error_set(err, TL_ERR_UNREACHABLE,
				  "with the geometry free the targets are still missed "
				  "(cost %.4g)", fit->cost);
out:
	gsl_set_error_handler(old_handler);
	gsl_multifit_nlinear_free(ws);
	gsl_vector_free(x0);
	gsl_matrix_free(covar);
	return st;
}
