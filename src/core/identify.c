/*
 * identify.c - Levenberg-Marquardt identification of joint stiffness and
 * damping from modal targets: setup, mode tracking, bounds, a start and its
 * iterations (the starts compared, the answer and its diagnostics, the
 * driver: identify_answer.c).  Equations, conventions and references:
 * identify.h.  Matrices are column-major.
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

/* Initial damping mu = TAU * max diag(J^T J) (Madsen et al. 2004, sect. 3.2: 1e-6 to 1). */
#define TL_ID_TAU 1e-3
/* Cost (1/2 sum r^2, r in tolerance units) counted as an exact fit. */
#define TL_ID_COST_EXACT 1e-20
/* Stationary when max |projected gradient| <= GTOL * max(1, cost). */
#define TL_ID_GTOL 1e-9
/* Steps smaller than XTOL * (|theta| + XTOL) do not move theta. */
#define TL_ID_XTOL 1e-10
/* Trial steps per iteration before giving up (mu grows by nu = 2, 4, 8 ...). */
#define TL_ID_MAX_TRIALS 40
/* Halvings of the start damping tried when it leaves modes overdamped. */
#define TL_ID_DAMPING_BACKOFF 10
/* Draws a random start may take to find stiffnesses whose modes can be paired. */
#define TL_ID_MAX_DRAWS 64

tl_identify *
tl_identify_alloc(void)
{
	return calloc(1, sizeof(tl_identify));
}

void
tl_identify_free(tl_identify *w)
{
	free(w);
}

/* Uniform in [0, 1) with 53 random bits of splitmix64 (splitmix.h). */
static double
uniform01(uint64_t *x)
{
	return (double)(tl_splitmix64(x) >> 11) * (1.0 / 9007199254740992.0);
}

static double
clampd(double v, double lo, double hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

/* "k_S2" / "c_T6": the name of parameter i. */
void
identify_param_name(const tl_identify *w, int i, char *out, size_t size)
{
	snprintf(out, size, "%s_%s", w->pkind[i] == TL_ID_STIFFNESS ? "k" : "c",
		 w->model.seg[w->pseg[i]].joint);
}

tl_status
tl_identify_setup(tl_identify *w, const tl_model *m, const tl_targets *t,
		  char free_joints[][TL_NAME_MAX], int nfree, const tl_id_options *opt,
		  tl_error *err)
{
	tl_status st;

	memset(w, 0, sizeof *w);
	w->best = -1;
	if (!(opt->tol_f > 0) || !(opt->tol_zeta > 0))
		return tl_error_set(err, TL_ERR_INVALID, "tolerances must be > 0");
	if (opt->nstarts < 1 || opt->nstarts > TL_ID_MAX_STARTS)
		return tl_error_set(err, TL_ERR_INVALID, "the number of starts must be 1 to %d",
				    TL_ID_MAX_STARTS);
	if (opt->max_iter < 1)
		return tl_error_set(err, TL_ERR_INVALID, "the iteration limit must be >= 1");
	if (t->nmodes < 1 || t->nmodes > TL_MAX_TARGETS)
		return tl_error_set(err, TL_ERR_INVALID, "targets '%s' hold no modes", t->name);
	st = tl_model_validate(m, err);
	if (st != TL_OK)
		return st;
	w->model = *m;
	w->targets = *t;
	w->opt = *opt;

	/* the tested system: from the base joint up */
	w->base = 0;
	if (t->base[0]) {
		w->base = tl_model_find_joint(m, t->base);
		if (w->base < 0)
			return tl_error_set(err, TL_ERR_INVALID,
					    "targets '%s' sit on joint '%s', which the model lacks",
					    t->name, t->base);
	}
	w->sub = *m;
	w->sub.nseg = m->nseg - w->base;
	memmove(w->sub.seg, m->seg + w->base, sizeof(tl_segment) * (size_t)w->sub.nseg);
	w->sub.path[0] = '\0';

	if (nfree < 1)
		return tl_error_set(err, TL_ERR_INVALID, "no joint to identify");
	if (2 * nfree > TL_ID_MAX_PARAMS)
		return tl_error_set(err, TL_ERR_INVALID, "at most %d free joints",
				    TL_ID_MAX_PARAMS / 2);
	for (int j = 0; j < nfree; j++) {
		int s = tl_model_find_joint(m, free_joints[j]);
		const tl_segment *sg;

		if (s < 0)
			return tl_error_set(err, TL_ERR_INVALID, "no joint '%s' in the model",
					    free_joints[j]);
		sg = &m->seg[s];
		for (int i = 0; i < w->np; i++)
			if (w->pseg[i] == s)
				return tl_error_set(err, TL_ERR_INVALID, "joint %s given twice",
						    sg->joint);
		if (s < w->base)
			return tl_error_set(err, TL_ERR_INVALID,
					    "joint %s lies below %s, the base of the tested system: "
					    "these targets cannot identify it", sg->joint,
					    m->seg[w->base].joint);
		if (sg->locked)
			return tl_error_set(err, TL_ERR_INVALID,
					    "joint %s is locked: it has no stiffness to identify "
					    "(unlock it first)", sg->joint);
		if (!(sg->k_min > 0) || !(sg->k_max > 0) || !(sg->c_min > 0) || !(sg->c_max > 0))
			return tl_error_set(err, TL_ERR_INVALID,
					    "joint %s has no plausible range: segment '%s' needs "
					    "stiffness_min, stiffness_max, damping_min and damping_max "
					    "(all > 0) before it can be identified", sg->joint, sg->name);
		w->pseg[w->np] = s;
		w->pkind[w->np] = TL_ID_STIFFNESS;
		w->lo[w->np] = log(sg->k_min);
		w->hi[w->np] = log(sg->k_max);
		w->np++;
		w->pseg[w->np] = s;
		w->pkind[w->np] = TL_ID_DAMPING;
		w->lo[w->np] = log(sg->c_min);
		w->hi[w->np] = log(sg->c_max);
		w->np++;
	}
	w->nr = 2 * t->nmodes;

	/* gravity terms of the free joints, and a check that the targets' joints exist */
	{
		tl_linear *lin = &w->ana[0].lin;
		tl_pairing p;
		int np;

		st = tl_linear_build(&w->sub, opt->gravity, lin, err);
		if (st != TL_OK)
			return st;
		for (int i = 0; i < w->np; i++) {
			int d = lin->dof_of_joint[w->pseg[i] - w->base];
			w->kgrav[w->pseg[i]] = -lin->Kg[IDX(d, d, lin->n)];
			w->mdd[w->pseg[i]] = lin->M[IDX(d, d, lin->n)];
		}
		st = tl_modal_damped(lin, &w->ana[0].work, &w->ana[0].dmp, err);
		if (st != TL_OK)
			return st;
		st = tl_pair_modes(&w->sub, lin, &w->ana[0].dmp, t, &p, &np, err);
		if (st != TL_OK)
			return st;
	}
	return TL_OK;
}

/* Put theta into the tested system's joints. */
void
identify_apply_theta(tl_model *sub, const tl_identify *w, const double *theta)
{
	for (int i = 0; i < w->np; i++) {
		tl_segment *sg = &sub->seg[w->pseg[i] - w->base];
		if (w->pkind[i] == TL_ID_STIFFNESS)
			sg->k = exp(theta[i]);
		else
			sg->c = exp(theta[i]);
	}
}

/*
 * Pair by shape.  The modes ref followed -- the targets' and the
 * unreported joints' own modes -- are each given the mode of d whose shape
 * matches best (greatest MAC first).  An own mode may be any oscillatory
 * mode; a target's must be a candidate of the rule in the band (step 1 of
 * tl_pair_modes, with the own modes being those followed here rather than
 * recomputed, so a mixed head-neck/trunk mode cannot flip between the two
 * roles from one iterate to the next).  Returns 0, or -1 when a best MAC
 * is below TL_ID_TRACK_MAC (the mode was lost, left the band, or became
 * overdamped).
 */
static int
track_modes(const tl_identify *w, const tl_damped *d, const tl_id_point *ref, tl_id_point *pt,
	    tl_error *why)
{
	double mac[TL_ID_MAX_TRACKED][TL_MAX_ROOTS];
	int used_t[TL_ID_MAX_TRACKED] = { 0 }, used_m[TL_MAX_ROOTS] = { 0 };
	int nt = w->targets.nmodes, ntr = nt + ref->nown;

	for (int i = 0; i < d->nmodes; i++) {
		const tl_damped_mode *md = &d->mode[i];
		int osc = md->kind == TL_ROOT_OSCILLATORY;
		int in_band = osc && md->fn >= w->targets.min_frequency;
		for (int k = 0; k < ntr; k++)
			mac[k][i] = (k < nt ? in_band : osc) ? tl_mac(ref->shape[k], md->x, d->n)
							     : -1.0;
	}
	for (int round = 0; round < ntr; round++) {
		int bk = -1, bi = -1;
		double best = -1.0;
		for (int k = 0; k < ntr; k++) {
			if (used_t[k])
				continue;
			for (int i = 0; i < d->nmodes; i++)
				if (!used_m[i] && mac[k][i] > best) {
					best = mac[k][i];
					bk = k;
					bi = i;
				}
		}
		if (bk < 0 || best < TL_ID_TRACK_MAC) {
			/* say which followed mode went where: its best match among all modes */
			for (int k = 0; k < ntr; k++) {
				int bm = -1;
				double bmac = -1.0;
				if (used_t[k])
					continue;
				for (int i = 0; i < d->nmodes; i++) {
					double v = tl_mac(ref->shape[k], d->mode[i].x, d->n);
					if (v > bmac) {
						bmac = v;
						bm = i;
					}
				}
				if (bm < 0)
					continue;
				if (k < nt)
					tl_error_set(why, TL_ERR_INVALID,
						     "target mode %d would lose its model mode (now %s, "
						     "f_n %.3f Hz%s, MAC %.2f)", w->targets.mode[k].number,
						     tl_root_kind_name(d->mode[bm].kind), d->mode[bm].fn,
						     d->mode[bm].fn < w->targets.min_frequency
							     ? ", below the band" : "", bmac);
				else
					tl_error_set(why, TL_ERR_INVALID,
						     "the unreported joint's own mode would be lost "
						     "(MAC %.2f)", bmac);
				break;
			}
			return -1;
		}
		used_t[bk] = used_m[bi] = 1;
		pt->pair[bk] = bi;
		pt->mac[bk] = best;
	}
	pt->nown = ref->nown;
	return 0;
}

/*
 * The undamped modes of a (a->und) dressed as damped ones in a->dmp
 * (lambda = i omega, zeta = 0, x = phi), so the pairing rule and the mode
 * tracking can treat both phases alike.  A negative omega^2 becomes an
 * unstable root.
 */
static void
dress_undamped(tl_analysis *a)
{
	const tl_undamped *u = &a->und;
	tl_damped *d = &a->dmp;
	int n = u->n;

	d->n = n;
	d->nmodes = n;
	for (int r = 0; r < n; r++) {
		tl_damped_mode *md = &d->mode[r];
		double om = 2 * M_PI * fabs(u->f[r]);
		md->kind = u->omega2[r] > 0 ? TL_ROOT_OSCILLATORY : TL_ROOT_UNSTABLE;
		md->lambda = u->omega2[r] > 0 ? I * om : om;
		md->fn = md->fd = fabs(u->f[r]);
		md->zeta = 0.0;
		md->complex_pair = u->omega2[r] > 0;
		for (int i = 0; i < n; i++)
			md->x[i] = u->phi[IDX(i, r, n)];
	}
}

/*
 * Evaluate theta into analysis a and point pt, pairing by the rule
 * (ref == NULL) or by tracking ref's shapes.  In phase 0 the modes are the
 * undamped ones and only the frequency residuals count.  Returns 0, or -1
 * with the reason in why (the point is not acceptable).
 */
int
identify_evaluate(tl_identify *w, const double *theta, tl_analysis *a, tl_id_point *pt,
	 const tl_id_point *ref, tl_error *why)
{
	tl_model *sub = &w->sub;
	tl_damped *d = &a->dmp;
	int nt = w->targets.nmodes;

	w->nevals++;
	memcpy(pt->theta, theta, sizeof(double) * (size_t)w->np);
	identify_apply_theta(sub, w, theta);
	if (tl_linear_build(sub, w->opt.gravity, &a->lin, why) != TL_OK)
		return -1;
	if (w->phase == 0) {
		if (tl_modal_undamped(&a->lin, &a->work, &a->und, why) != TL_OK)
			return -1;
		dress_undamped(a);
	} else if (tl_modal_damped(&a->lin, &a->work, d, why) != TL_OK) {
		return -1;
	}
	for (int i = 0; i < d->nmodes; i++) {
		if (d->mode[i].kind == TL_ROOT_UNSTABLE) {
			tl_error_set(why, TL_ERR_INVALID,
				     "the posture is unstable (a root with Re lambda = %.3g 1/s > 0): "
				     "gravity beats the joint springs", creal(d->mode[i].lambda));
			return -1;
		}
		if (d->mode[i].kind == TL_ROOT_ZERO) {
			tl_error_set(why, TL_ERR_INVALID,
				     "the posture is at its buckling limit (a zero root): gravity "
				     "balances the joint springs");
			return -1;
		}
	}
	if (ref == NULL) {
		tl_pairing p;
		int np;
		if (tl_pair_modes(sub, &a->lin, d, &w->targets, &p, &np, why) != TL_OK)
			return -1;
		if (np < nt) {
			tl_error_set(why, TL_ERR_INVALID,
				     "only %d of the %d targets find a%s model mode to pair with "
				     "(too few oscillatory modes above %.3g Hz)", np, nt,
				     w->phase == 0 ? "n undamped" : " damped",
				     w->targets.min_frequency);
			return -1;
		}
		for (int k = 0; k < nt; k++) {
			pt->pair[k] = p.pair[k];
			pt->mac[k] = 1.0;
		}
		pt->nown = 0;
		for (int i = 0; i < d->nmodes; i++)
			if (p.reason[i] == TL_PAIR_UNREPORTED) {
				pt->pair[nt + pt->nown] = i;
				pt->mac[nt + pt->nown++] = 1.0;
			}
	} else if (track_modes(w, d, ref, pt, why) != 0) {
		return -1;
	}
	for (int k = 0; k < nt + pt->nown; k++)
		memcpy(pt->shape[k], d->mode[pt->pair[k]].x, sizeof(double complex) * (size_t)d->n);
	pt->cost = 0.0;
	for (int k = 0; k < nt; k++) {
		const tl_damped_mode *md = &d->mode[pt->pair[k]];
		const tl_target_mode *tm = &w->targets.mode[k];
		pt->f[k] = md->fn;
		pt->zeta[k] = md->zeta;

		pt->r[2 * k] = tm->weight_f * log(md->fn / tm->f) / w->opt.tol_f;
		pt->r[2 * k + 1] = w->phase == 0 ? 0.0
				   : tm->weight_zeta * (md->zeta - tm->zeta) / w->opt.tol_zeta;
		pt->cost += 0.5 * (pt->r[2 * k] * pt->r[2 * k] + pt->r[2 * k + 1] * pt->r[2 * k + 1]);
	}
	return 0;
}

/*
 * J = dr/dtheta at pt (analysis a): dr/d ln p = p dr/dp with dfn/dp and
 * dzeta/dp from tl_sens_damped (phase 1), or d f/d k from tl_sens_undamped
 * with the damping columns and rows zero (phase 0).  Also the unscaled
 * d f/d ln p and d zeta/d ln p when jf, jz are given.
 */
void
identify_jacobian(const tl_identify *w, const tl_analysis *a, const tl_id_point *pt, double *J,
	 double jf[][TL_ID_MAX_PARAMS], double jz[][TL_ID_MAX_PARAMS])
{
	double dfn[TL_MAX_ROOTS], dz[TL_MAX_ROOTS];
	int nt = w->targets.nmodes;

	for (int i = 0; i < w->np; i++) {
		double p = exp(pt->theta[i]);
		int s = w->pseg[i] - w->base;
		tl_sens_param what =
			w->pkind[i] == TL_ID_STIFFNESS ? TL_SENS_STIFFNESS : TL_SENS_DAMPING;
		if (w->phase == 0) {
			for (int r = 0; r < a->und.n; r++)
				dfn[r] = dz[r] = 0.0;
			if (what == TL_SENS_STIFFNESS)
				tl_sens_undamped(&a->lin, &a->und, what, s, dfn);
		} else {
			tl_sens_damped(&a->lin, &a->dmp, what, s, NULL, dfn, dz);
		}
		for (int k = 0; k < nt; k++) {
			const tl_target_mode *tm = &w->targets.mode[k];
			int md = pt->pair[k];
			J[IDX(2 * k, i, w->nr)] = tm->weight_f * p * dfn[md] / (pt->f[k] * w->opt.tol_f);
			J[IDX(2 * k + 1, i, w->nr)] = tm->weight_zeta * p * dz[md] / w->opt.tol_zeta;
			if (jf)
				jf[k][i] = p * dfn[md];
			if (jz)
				jz[k][i] = p * dz[md];
		}
	}
}

/* g = J^T r */
static void
gradient(const tl_identify *w, const double *J, const double *r, double *g)
{
	for (int i = 0; i < w->np; i++) {
		g[i] = 0.0;
		for (int k = 0; k < w->nr; k++)
			g[i] += J[IDX(k, i, w->nr)] * r[k];
	}
}

/* The gradient with the components that push out through an active bound removed. */
static double
projected_gradient_norm(const tl_identify *w, const double *g, const double *theta)
{
	double big = 0.0;

	for (int i = 0; i < w->np; i++) {
		int at_lo = theta[i] <= w->lo[i] + TL_ID_ON_BOUND;
		int at_hi = theta[i] >= w->hi[i] - TL_ID_ON_BOUND;
		if ((at_lo && g[i] > 0) || (at_hi && g[i] < 0))
			continue;
		if (fabs(g[i]) > big)
			big = fabs(g[i]);
	}
	return big;
}

/* SVD of the nr x np matrix A: w->svd_s, w->svd_u (nr x nr), w->svd_vt (np x np). */
tl_status
identify_svd(tl_identify *w, const double *A, tl_error *err)
{
	lapack_int info;

	memcpy(w->svd_a, A, sizeof(double) * (size_t)(w->nr * w->np));
	memset(w->svd_s, 0, sizeof w->svd_s);
	info = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'A', 'A', w->nr, w->np, w->svd_a, w->nr,
				   w->svd_s, w->svd_u, w->nr, w->svd_vt, w->np, w->svd_work,
				   (lapack_int)(sizeof w->svd_work / sizeof w->svd_work[0]));
	if (info != 0)
		return tl_error_set(err, TL_ERR_LAPACK, "dgesvd failed (info %d)", (int)info);
	return TL_OK;
}

static double
initial_mu(const tl_identify *w)
{
	double big = 0.0;

	for (int i = 0; i < w->np; i++) {
		double d = 0.0;
		for (int k = 0; k < w->nr; k++)
			d += w->J[IDX(k, i, w->nr)] * w->J[IDX(k, i, w->nr)];
		if (d > big)
			big = d;
	}
	return TL_ID_TAU * (big > 0 ? big : 1.0);
}

/*
 * Damping for the damped phase (identify.h, "Starts"): from the undamped
 * modes a->und of the frequency pre-fit and their pairing pair[],
 *     zeta_k = sum_j c_j phi_rj^2 / (2 omega_r)       (r = pair[k])
 * solved for the free c by least squares (dgels); a joint whose c comes out
 * below its lower bound is held there and the rest solved again.  Where the
 * solve is impossible, c = 2 zeta0 sqrt((k - m g h) M_dd).  Writes the
 * damping entries of theta.
 */
static void
start_damping(tl_identify *w, const tl_analysis *a, const int *pair, double *theta)
{
	const tl_linear *lin = &a->lin;
	const tl_undamped *u = &a->und;
	int nt = w->targets.nmodes, nc = w->np / 2, n = lin->n;
	int held[TL_MAX_DOF] = { 0 }, col_of_dof[TL_MAX_DOF];

	/* the fallback first */
	for (int j = 0; j < nc; j++) {
		int i = 2 * j + 1, sg = w->pseg[i];
		double keff = exp(theta[i - 1]) - w->kgrav[sg];
		double cs = keff > 0 ? 2 * TL_ID_START_ZETA * sqrt(keff * w->mdd[sg]) : 0.0;
		theta[i] = cs > 0 ? clampd(log(cs), w->lo[i], w->hi[i]) : w->lo[i];
	}
	for (int dd = 0; dd < n; dd++) {
		col_of_dof[dd] = -1;
		for (int j = 0; j < nc; j++)
			if (w->pseg[2 * j] - w->base == lin->joint_of_dof[dd])
				col_of_dof[dd] = j;
	}
	for (int round = 0; round < nc; round++) {
		double A[TL_MAX_TARGETS * TL_MAX_DOF], b[TL_MAX_TARGETS + TL_MAX_DOF];
		int cols[TL_MAX_DOF], ncols = 0, rows, worst = -1;
		double cmin = 0.0;

		for (int j = 0; j < nc; j++)
			if (!held[j])
				cols[ncols++] = j;
		if (ncols == 0)
			return;
		rows = nt > ncols ? nt : ncols;
		memset(A, 0, sizeof A);
		memset(b, 0, sizeof b);
		/* A c = b, A_kj = phi_rj^2 / (2 omega_r), b_k = zeta_k - fixed joints' share */
		for (int k = 0; k < nt; k++) {
			int r = pair[k];
			double om = 2 * M_PI * u->f[r];
			b[k] = w->targets.mode[k].zeta;
			for (int dd = 0; dd < n; dd++) {
				double q = u->phi[IDX(dd, r, n)], e = q * q / (2 * om);
				int j = col_of_dof[dd];
				if (j < 0)
					b[k] -= w->sub.seg[lin->joint_of_dof[dd]].c * e;
				else if (held[j])
					b[k] -= exp(w->lo[2 * j + 1]) * e;
				else
					for (int c = 0; c < ncols; c++)
						if (cols[c] == j)
							A[IDX(k, c, rows)] = e;
			}
		}
		if (LAPACKE_dgels_work(LAPACK_COL_MAJOR, 'N', nt, ncols, 1, A, rows, b, rows,
				       w->svd_work,
				       (lapack_int)(sizeof w->svd_work / sizeof w->svd_work[0])) != 0)
			return;
		for (int c = 0; c < ncols; c++) {
			double lo = exp(w->lo[2 * cols[c] + 1]);
			if (b[c] < lo && (worst < 0 || b[c] - lo < cmin)) {
				worst = c;
				cmin = b[c] - lo;
			}
		}
		if (worst < 0) {
			for (int c = 0; c < ncols; c++) {
				int i = 2 * cols[c] + 1;
				theta[i] = clampd(log(b[c]), w->lo[i], w->hi[i]);
			}
			for (int j = 0; j < nc; j++)
				if (held[j])
					theta[2 * j + 1] = w->lo[2 * j + 1];
			return;
		}
		held[cols[worst]] = 1;
	}
}

/* Begin the damped phase at cur: damping from the pre-fit, fresh pairing, J, mu. */
static int
begin_damped(tl_identify *w, int from_prefit, tl_error *why)
{
	double theta[TL_ID_MAX_PARAMS];

	memcpy(theta, w->cur.theta, sizeof theta);
	if (from_prefit) {
		start_damping(w, &w->ana[w->icur], w->cur.pair, theta);
		w->prefit_end = w->cur;
	}
	w->phase = 1;
	/*
	 * After the pre-fit the damped modes follow the undamped ones by shape
	 * (light damping barely changes them), so the pairing carries over;
	 * too much damping leaves modes overdamped: halve every free c, retry.
	 */
	for (int tries = 0;
	     identify_evaluate(w, theta, &w->ana[w->icur], &w->cur, from_prefit ? &w->prefit_end : NULL,
		      why) != 0;
	     tries++) {
		if (!from_prefit || tries == TL_ID_DAMPING_BACKOFF)
			return -1;
		for (int i = 0; i < w->np; i++)
			if (w->pkind[i] == TL_ID_DAMPING)
				theta[i] = clampd(theta[i] - M_LN2, w->lo[i], w->hi[i]);
	}
	identify_jacobian(w, &w->ana[w->icur], &w->cur, w->J, NULL, NULL);
	w->mu = initial_mu(w);
	w->nu = 2.0;
	w->state = TL_ID_RUNNING;
	return 0;
}

/* Begin the frequency pre-fit (phase 0) at theta. */
static int
begin_prefit(tl_identify *w, const double *theta, tl_error *why)
{
	w->phase = 0;
	if (identify_evaluate(w, theta, &w->ana[w->icur], &w->cur, NULL, why) != 0)
		return -1;
	identify_jacobian(w, &w->ana[w->icur], &w->cur, w->J, NULL, NULL);
	w->mu = initial_mu(w);
	w->nu = 2.0;
	w->state = TL_ID_RUNNING;
	return 0;
}

tl_status
tl_identify_start(tl_identify *w, int s, tl_error *err)
{
	double theta[TL_ID_MAX_PARAMS];
	tl_error why;
	int bad;

	if (s < 0 || s >= w->opt.nstarts)
		return tl_error_set(err, TL_ERR_RANGE, "start %d outside 0..%d", s,
				    w->opt.nstarts - 1);
	w->start = s;
	w->iter = 0;
	w->iter_prefit = 0;
	w->nevals = 0;
	w->nrejected = 0;
	w->last_step = 0.0;
	tl_error_clear(&w->last_reject);
	w->icur = 0;
	if (s == 0) {
		for (int i = 0; i < w->np; i++) {
			const tl_segment *sg = &w->model.seg[w->pseg[i]];
			double v = w->pkind[i] == TL_ID_STIFFNESS ? sg->k : sg->c;
			theta[i] = v > 0 ? clampd(log(v), w->lo[i], w->hi[i])
					 : 0.5 * (w->lo[i] + w->hi[i]);
		}
		memcpy(w->result[s].theta0, theta, sizeof theta);
		memcpy(w->cur.theta, theta, sizeof theta);
		/* straight to the damped fit when the model's own values can be paired */
		bad = begin_damped(w, 0, &why) != 0 && begin_prefit(w, theta, &why) != 0;
	} else {
		uint64_t x = w->opt.seed ^ ((uint64_t)s * 0xd1b54a32d192ed03ULL);
		bad = 1;
		for (int draw = 0; draw < TL_ID_MAX_DRAWS && bad; draw++) {
			for (int i = 0; i < w->np; i++) {
				double u = uniform01(&x);
				theta[i] = w->pkind[i] == TL_ID_STIFFNESS
						   ? w->lo[i] + u * (w->hi[i] - w->lo[i])
						   : 0.5 * (w->lo[i] + w->hi[i]);
			}
			memcpy(w->result[s].theta0, theta, sizeof theta);
			bad = begin_prefit(w, theta, &why) != 0;
		}
	}
	w->result[s].why[0] = '\0';
	if (bad) {
		w->state = TL_ID_BAD_START;
		snprintf(w->result[s].why, sizeof w->result[s].why, "%s%.400s",
			 s ? "no draw could be paired; the last: " : "", why.text);
		if (err)
			*err = why;
	}
	return TL_OK;
}

tl_status
tl_identify_iterate(tl_identify *w, tl_error *err)
{
	double g[TL_ID_MAX_PARAMS], A[TL_ID_MAX_RESID * TL_ID_MAX_PARAMS];
	double utr[TL_ID_MAX_PARAMS];
	int np = w->np, nr = w->nr, nsv = np < nr ? np : nr;
	tl_status st;
	tl_error why;

	if (w->state != TL_ID_RUNNING)
		return TL_OK;
	gradient(w, w->J, w->cur.r, g);
	/* hold the parameters that sit on a bound and are pushed outward */
	memcpy(A, w->J, sizeof(double) * (size_t)(nr * np));
	for (int i = 0; i < np; i++) {
		int at_lo = w->cur.theta[i] <= w->lo[i] + TL_ID_ON_BOUND;
		int at_hi = w->cur.theta[i] >= w->hi[i] - TL_ID_ON_BOUND;
		w->active[i] = (at_lo && g[i] > 0) || (at_hi && g[i] < 0) ||
			       (w->phase == 0 && w->pkind[i] == TL_ID_DAMPING);
		if (w->active[i])
			for (int k = 0; k < nr; k++)
				A[IDX(k, i, nr)] = 0.0;
	}
	st = identify_svd(w, A, err);
	if (st != TL_OK)
		return st;
	for (int j = 0; j < nsv; j++) {
		utr[j] = 0.0;
		for (int k = 0; k < nr; k++)
			utr[j] += w->svd_u[IDX(k, j, nr)] * w->cur.r[k];
	}
	for (int trial = 0; trial < TL_ID_MAX_TRIALS; trial++) {
		double theta[TL_ID_MAX_PARAMS], d[TL_ID_MAX_PARAMS];
		double dmax = 0.0, tmax = 0.0, pred = 0.0, jd2 = 0.0;
		int other = 1 - w->icur;

		/* delta = -sum_j s_j/(s_j^2+mu) (u_j^T r) v_j, clipped into the box */
		for (int i = 0; i < np; i++) {
			double delta = 0.0;
			for (int j = 0; j < nsv; j++) {
				double sj = w->svd_s[j];
				delta -= sj / (sj * sj + w->mu) * utr[j] * w->svd_vt[IDX(j, i, np)];
			}
			theta[i] = clampd(w->cur.theta[i] + delta, w->lo[i], w->hi[i]);
			d[i] = theta[i] - w->cur.theta[i];
			if (fabs(d[i]) > dmax)
				dmax = fabs(d[i]);
			if (fabs(w->cur.theta[i]) > tmax)
				tmax = fabs(w->cur.theta[i]);
		}
		if (dmax <= TL_ID_XTOL * (tmax + TL_ID_XTOL)) {
			/* a first step this small: converged; after rejections: stuck */
			w->state = trial == 0 ? TL_ID_SMALL_STEP : TL_ID_STALLED;
			return TL_OK;
		}
		/* a tiny trial that is rejected says why the fit cannot go on (a boundary) */
		w->trial.cost = HUGE_VAL;
		tl_error_clear(&why);
		/* predicted reduction of the cost: -(g^T d + 1/2 |J d|^2) */
		for (int k = 0; k < nr; k++) {
			double jd = 0.0;
			for (int i = 0; i < np; i++)
				jd += w->J[IDX(k, i, nr)] * d[i];
			jd2 += jd * jd;
		}
		for (int i = 0; i < np; i++)
			pred -= g[i] * d[i];
		pred -= 0.5 * jd2;
		if (identify_evaluate(w, theta, &w->ana[other], &w->trial, &w->cur, &why) == 0 &&
		    w->trial.cost < w->cur.cost) {
			double rho = pred > 0 ? (w->cur.cost - w->trial.cost) / pred : 0.0;
			double t = 2.0 * rho - 1.0;
			double f = 1.0 - t * t * t;
			w->cur = w->trial;
			w->icur = other;
			w->mu *= f > 1.0 / 3.0 ? f : 1.0 / 3.0;
			w->nu = 2.0;
			w->iter++;
			w->last_step = dmax;
			identify_jacobian(w, &w->ana[w->icur], &w->cur, w->J, NULL, NULL);
			return TL_OK;
		}
		if (why.text[0] == '\0')
			tl_error_set(&why, TL_ERR_INVALID, "the cost does not fall along the step");
		w->nrejected++;
		w->mu *= w->nu;
		w->nu *= 2.0;
		if (trial + 1 == TL_ID_MAX_TRIALS || dmax <= 1e3 * TL_ID_XTOL * (tmax + TL_ID_XTOL))
			w->last_reject = why;
	}
	w->state = TL_ID_STALLED;
	return TL_OK;
}

/* The convergence tests of one phase (no transition). */
static tl_id_state
phase_test(tl_identify *w)
{
	double g[TL_ID_MAX_PARAMS];

	if (w->state != TL_ID_RUNNING)
		return w->state;
	if (w->cur.cost <= TL_ID_COST_EXACT)
		return w->state = TL_ID_EXACT;
	gradient(w, w->J, w->cur.r, g);
	if (projected_gradient_norm(w, g, w->cur.theta) <=
	    TL_ID_GTOL * (w->cur.cost > 1.0 ? w->cur.cost : 1.0))
		return w->state = TL_ID_GRADIENT;
	if (w->iter >= w->opt.max_iter)
		return w->state = TL_ID_MAXITER;
	return TL_ID_RUNNING;
}

tl_id_state
tl_identify_test(tl_identify *w)
{
	tl_id_state st = phase_test(w);
	tl_error why;

	if (w->phase == 0 && st != TL_ID_RUNNING && st != TL_ID_BAD_START) {
		/* the frequency pre-fit is done, however it ended: on to the damped fit */
		w->iter_prefit = w->iter;
		if (begin_damped(w, 1, &why) != 0) {
			w->state = TL_ID_BAD_START;
			snprintf(w->result[w->start].why, sizeof w->result[w->start].why,
				 "after the frequency pre-fit: %.400s", why.text);
			return w->state;
		}
		return phase_test(w);
	}
	return st;
}
