/*
 * test_identify.c - the identification (identify.h) and the pairing rule
 * (analysis.h): analytic Jacobian against central differences, recovery of
 * known parameters from targets the model itself produced (seeded random
 * models), bounds, unreachable and singular problems, the head-neck joint
 * against its closed form, and the shipped estimate-geometry model
 * (seated-torso-estimate.ini) against its own fit (the default model, its
 * geometry fitted too, is checked against its command in tests/identify.sh).
 */
#include "config.h"
#include "check.h"
#include "core/identify.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char model_path[4096], kitazaki_path[4096], headneck_path[4096];

/* A small deterministic generator for the test's own draws (splitmix64). */
static uint64_t rng_state = 20240611u;

static double
urand(void)
{
	uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	z ^= z >> 31;
	return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

static const char *trunk[4] = { "S2", "L3", "T11", "T6" };

static void
free_list(char names[][TL_NAME_MAX], const char *const *from, int n)
{
	for (int i = 0; i < n; i++)
		snprintf(names[i], TL_NAME_MAX, "%s", from[i]);
}

/*
 * Targets from the model itself: the modes the rule pairs with `like`'s
 * targets (same min_frequency and hints), their f_n and zeta exactly.
 * Returns the number paired.
 */
static int
targets_from_model(const tl_model *m, const tl_targets *like, tl_targets *t)
{
	static tl_analysis a;
	tl_pairing p;
	tl_error err;
	int np;

	*t = *like;
	if (tl_analysis_run(m, TL_GRAVITY_MODEL, &a, &err) != TL_OK)
		return 0;
	for (int i = 0; i < a.dmp.nmodes; i++)
		if (a.dmp.mode[i].kind == TL_ROOT_UNSTABLE)
			return 0;
	if (tl_pair_modes(m, &a.lin, &a.dmp, like, &p, &np, &err) != TL_OK || np < like->nmodes)
		return 0;
	for (int k = 0; k < like->nmodes; k++) {
		t->mode[k].f = a.dmp.mode[p.pair[k]].fn;
		t->mode[k].zeta = a.dmp.mode[p.pair[k]].zeta;
	}
	/* the rule needs ascending targets; pairing in order gives them */
	return np;
}

static void
test_jacobian(const tl_model *m0, const tl_targets *kg)
{
	tl_identify *w = tl_identify_alloc();
	char names[4][TL_NAME_MAX];
	tl_id_options o;
	tl_error err;
	tl_model m = *m0;
	tl_targets t;
	double r1[TL_ID_MAX_RESID], r2[TL_ID_MAX_RESID];
	const double h = 1e-6;
	int checked = 0;

	tl_id_options_default(&o);
	free_list(names, trunk, 4);
	/* three points where every target has a damped mode to follow */
	for (int trial = 0; trial < 40 && checked < 3; trial++) {
		for (int j = 0; j < 4; j++) {
			tl_segment *s = &m.seg[j];
			s->k = s->k_min * pow(s->k_max / s->k_min, urand());
			s->c = s->c_min * pow(s->c_max / s->c_min, 0.3 * urand());
		}
		if (targets_from_model(&m, kg, &t) != kg->nmodes)
			continue;
		/* move the targets so the residuals are not zero */
		for (int k = 0; k < t.nmodes; k++) {
			t.mode[k].f *= 1.0 + 0.05 * (k + 1);
			t.mode[k].zeta += 0.01;
		}
		if (tl_identify_setup(w, &m, &t, names, 4, &o, &err) != TL_OK ||
		    tl_identify_start(w, 0, &err) != TL_OK || w->state != TL_ID_RUNNING ||
		    w->phase != 1)
			continue;
		checked++;
		for (int i = 0; i < w->np; i++) {
			double th[TL_ID_MAX_PARAMS];
			int ok;
			memcpy(th, w->cur.theta, sizeof th);
			th[i] += h;
			ok = tl_identify_eval(w, th, r1, &err) == TL_OK;
			th[i] -= 2 * h;
			ok = ok && tl_identify_eval(w, th, r2, &err) == TL_OK;
			CHECK(ok, "finite-difference points evaluate (%s)", err.text);
			if (!ok)
				continue;
			for (int k = 0; k < w->nr; k++) {
				double fd = (r1[k] - r2[k]) / (2 * h);
				double an = w->J[(size_t)i * (size_t)w->nr + (size_t)k];
				/* central differences: error O(h^2) plus round-off/h */
				double tol = 1e-5 * (fabs(an) + 1.0);
				CHECK(fabs(fd - an) <= tol,
				      "dr%d/dtheta%d: analytic %.10g, central difference %.10g", k, i, an,
				      fd);
			}
		}
	}
	CHECK(checked == 3, "Jacobian checked at %d points (wanted 3)", checked);
	tl_identify_free(w);
}

/*
 * Known parameters back from the model's own modes, several random models
 * (seeded): masses and inertias +-20 %, joints drawn inside their ranges,
 * start 0 the truth moved by up to a factor `spread` each way.  The fit
 * must reach the targets every time (to `tol`); with want_truth the truth
 * itself (every ln p to 1e-6) must come back in at least 8 of 10 models.
 */
static void
test_recovery(const tl_model *m0, const tl_targets *kg, double spread, int nmodels, double tol,
	      int want_truth)
{
	tl_identify *w = tl_identify_alloc();
	char names[4][TL_NAME_MAX];
	tl_id_options o;
	int done = 0, other_root = 0, truth_found = 0;

	tl_id_options_default(&o);
	o.tol_f = tol;
	o.tol_zeta = tol;
	free_list(names, trunk, 4);
	for (int trial = 0; trial < 50 * nmodels && done < nmodels; trial++) {
		tl_model truth = *m0, start;
		tl_targets t;
		tl_error err;
		tl_status st;
		double worst = 0.0;
		int found;

		for (int j = 0; j < truth.nseg; j++) {
			truth.seg[j].m *= 0.8 + 0.4 * urand();
			truth.seg[j].J *= 0.8 + 0.4 * urand();
		}
		for (int j = 0; j < 4; j++) {
			tl_segment *s = &truth.seg[j];
			s->k = s->k_min * pow(s->k_max / s->k_min, 0.1 + 0.8 * urand());
			s->c = s->c_min * pow(s->c_max / s->c_min, 0.05 + 0.3 * urand());
		}
		if (targets_from_model(&truth, kg, &t) != kg->nmodes)
			continue;
		start = truth;
		for (int j = 0; j < 4; j++) {
			start.seg[j].k *= exp(log(spread) * (2 * urand() - 1));
			start.seg[j].c *= exp(log(spread) * (2 * urand() - 1));
		}
		st = tl_identify_setup(w, &start, &t, names, 4, &o, &err);
		if (st == TL_OK)
			st = tl_identify_run(w, &err);
		done++;
		CHECK(st == TL_OK, "random model %d (spread %g): identify status %d (%s)", done,
		      spread, st, err.text);
		if (st != TL_OK)
			continue;
		for (int k = 0; k < t.nmodes; k++) {
			const tl_id_result *b = &w->result[w->best];
			CHECK(fabs(b->err_f[k]) <= tol && fabs(b->err_zeta[k]) <= tol,
			      "random model %d mode %d: errors %.3g, %.3g", done, k + 1, b->err_f[k],
			      b->err_zeta[k]);
		}
		for (int i = 0; i < w->np; i++) {
			const tl_segment *ts = &truth.seg[w->pseg[i]];
			double want = w->pkind[i] == TL_ID_STIFFNESS ? ts->k : ts->c;
			double e = fabs(w->result[w->best].theta[i] - log(want));
			if (e > worst)
				worst = e;
			CHECK(w->result[w->best].theta[i] >= w->lo[i] &&
			      w->result[w->best].theta[i] <= w->hi[i],
			      "random model %d: parameter %d inside its bounds", done, i);
		}
		/*
		 * the truth: the answer, or -- when the equations have another
		 * exact root -- one of the distinct answers the fit lists
		 */
		found = worst < 1e-6;
		for (int a = 1; a < w->nanswers && !found; a++) {
			double e = 0.0;
			const tl_id_result *r = &w->result[w->answer_start[a]];
			for (int i = 0; i < w->np; i++) {
				const tl_segment *ts = &truth.seg[w->pseg[i]];
				double want = w->pkind[i] == TL_ID_STIFFNESS ? ts->k : ts->c;
				if (fabs(r->theta[i] - log(want)) > e)
					e = fabs(r->theta[i] - log(want));
			}
			found = e < 1e-6;
		}
		truth_found += found;
		other_root += worst >= 1e-6;
	}
	CHECK(done == nmodels, "recovered %d random models (wanted %d)", done, nmodels);
	/*
	 * Exact data can have other exact roots -- other parameters, or the
	 * same modes paired differently from a start where the rule orders them
	 * otherwise -- that the cost cannot tell from the truth: the truth must
	 * be found in at least 8 of 10 models.
	 */
	if (want_truth)
		CHECK(10 * truth_found >= 8 * done, "truth found in %d of %d models", truth_found,
		      done);
	printf("recovery, starts up to x/%g from the truth: %d models, answer another exact "
	       "root in %d, truth among the answers in %d\n", spread, done, other_root,
	       truth_found);
	tl_identify_free(w);
}

/*
 * T1 from the head-neck mode: on a fixed T1 with C0 locked the head and
 * neck turn as one body, so k = I_T1 w^2 - g sum m z and c = 2 zeta w I_T1
 * with I_T1 = sum (J + m r^2) and r, z the CGs from T1 -- computed here from
 * the segment geometry, independently of linear.c.
 */
static void
test_head_neck(const tl_model *m, const char *path)
{
	tl_identify *w = tl_identify_alloc();
	tl_targets t;
	tl_id_options o;
	tl_error err;
	char names[1][TL_NAME_MAX] = { "T1" };
	int s = tl_model_find_joint(m, "T1");
	double Ihn = 0.0, mz = 0.0, px = 0.0, pz = 0.0, om, k, c;
	tl_status st;

	CHECK(s >= 0 && s + 2 == m->nseg, "T1 carries the last two segments");
	if (tl_targets_read(path, &t, &err) != TL_OK || s < 0) {
		CHECK(0, "head-neck targets: %s", err.text);
		tl_identify_free(w);
		return;
	}
	for (int j = s; j < m->nseg; j++) {
		const tl_segment *g = &m->seg[j];
		double ex = -sin(g->angle), ez = cos(g->angle), nx = cos(g->angle), nz = sin(g->angle);
		double x = px + g->cg_axial * ex + g->cg_anterior * nx;
		double z = pz + g->cg_axial * ez + g->cg_anterior * nz;
		Ihn += g->J + g->m * (x * x + z * z);
		mz += g->m * z;
		px += g->L * ex;
		pz += g->L * ez;
	}
	om = 2 * M_PI * t.mode[0].f;
	/* the gravity term m g h only when the model's linearisation has it */
	k = Ihn * om * om + tl_linear_gravity(m, TL_GRAVITY_MODEL) * mz;
	c = 2 * t.mode[0].zeta * om * Ihn;
	tl_id_options_default(&o);
	o.tol_f = o.tol_zeta = 1e-9;
	st = tl_identify_setup(w, m, &t, names, 1, &o, &err);
	if (st == TL_OK)
		st = tl_identify_run(w, &err);
	CHECK(st == TL_OK, "head-neck identification: %s", err.text);
	CHECK_REL("k_T1 from the 1.3 Hz head-neck mode", w->model.seg[s].k, k, 1e-8);
	CHECK_REL("c_T1 from its damping ratio", w->model.seg[s].c, c, 1e-7);
	/* the closed form of identify.h agrees, and so does the shipped model */
	{
		double k1, c1;
		CHECK(tl_identify_one_dof(&w->answer.lin, t.mode[0].f, t.mode[0].zeta, &k1, &c1,
					  &err) == TL_OK, "one-DOF formula applies");
		CHECK_REL("tl_identify_one_dof k", k1, k, 1e-10);
		CHECK_REL("tl_identify_one_dof c", c1, c, 1e-10);
		CHECK_REL("shipped k_T1", m->seg[s].k, k, 1e-8);
		CHECK_REL("shipped c_T1", m->seg[s].c, c, 1e-7);
	}
	tl_identify_free(w);
}

/* Ten parameters for eight residuals: the fit must say singular, not converged. */
static void
test_singular(const tl_model *m, const tl_targets *kg)
{
	static const char *const five[] = { "S2", "L3", "T11", "T6", "T1" };
	tl_identify *w = tl_identify_alloc();
	char names[5][TL_NAME_MAX];
	tl_id_options o;
	tl_error err;
	tl_status st;

	tl_id_options_default(&o);
	free_list(names, five, 5);
	st = tl_identify_setup(w, m, kg, names, 5, &o, &err);
	if (st == TL_OK)
		st = tl_identify_run(w, &err);
	CHECK(st == TL_ERR_SINGULAR, "10 parameters, 8 residuals: status %d (%s)", st, err.text);
	CHECK(w->rank <= 8, "rank %d <= 8", w->rank);
	CHECK(!isfinite(w->cond), "condition number infinite (%g)", w->cond);
	tl_identify_free(w);
}

/*
 * Targets no plausible joint can reach -- every frequency a fifth of what
 * the model gives at its softest -- and a stiffness range that excludes the
 * truth: failure, the bounds kept by every start, the answer on its bound.
 */
static void
test_unreachable_and_bounds(const tl_model *m0, const tl_targets *kg)
{
	tl_identify *w = tl_identify_alloc();
	char names[4][TL_NAME_MAX];
	tl_id_options o;
	tl_model m = *m0;
	tl_targets t;
	tl_error err;
	tl_status st;
	int got = 0;

	tl_id_options_default(&o);
	free_list(names, trunk, 4);
	for (int trial = 0; trial < 100 && !got; trial++) {
		for (int j = 0; j < 4; j++) {
			tl_segment *s = &m.seg[j];
			s->k = s->k_min * pow(s->k_max / s->k_min, 0.2 + 0.6 * urand());
			s->c = s->c_min * pow(s->c_max / s->c_min, 0.05 + 0.2 * urand());
		}
		got = targets_from_model(&m, kg, &t) == kg->nmodes;
	}
	CHECK(got, "a pairable random model for the bounds test");
	if (!got) {
		tl_identify_free(w);
		return;
	}
	/* (a) reachable targets, but k_S2's range moved to below half the truth */
	{
		tl_model nb = m;
		nb.seg[0].k_max = 0.5 * m.seg[0].k;
		nb.seg[0].k_min = nb.seg[0].k_max / 4;
		nb.seg[0].k = nb.seg[0].k_max;
		st = tl_identify_setup(w, &nb, &t, names, 4, &o, &err);
		if (st == TL_OK)
			st = tl_identify_run(w, &err);
		CHECK(st == TL_ERR_UNREACHABLE || st == TL_OK, "narrow S2 range: status %d (%s)",
		      st, err.text);
		for (int s = 0; s < w->nresults; s++)
			for (int i = 0; i < w->np; i++)
				CHECK(w->result[s].theta[i] >= w->lo[i] - 1e-12 &&
				      w->result[s].theta[i] <= w->hi[i] + 1e-12,
				      "start %d parameter %d inside [%g, %g]: %g", s, i, w->lo[i],
				      w->hi[i], w->result[s].theta[i]);
		CHECK(w->model.seg[0].k <= nb.seg[0].k_max * (1 + 1e-12) &&
		      w->model.seg[0].k >= nb.seg[0].k_min * (1 - 1e-12),
		      "answer k_S2 %g inside its range", w->model.seg[0].k);
	}
	/* (b) every frequency divided by five */
	for (int k = 0; k < t.nmodes; k++)
		t.mode[k].f /= 5;
	st = tl_identify_setup(w, &m, &t, names, 4, &o, &err);
	if (st == TL_OK)
		st = tl_identify_run(w, &err);
	CHECK(st == TL_ERR_UNREACHABLE || st == TL_ERR_NOCONV,
	      "frequencies / 5: failure, not success (status %d: %s)", st, err.text);
	CHECK(st != TL_OK, "frequencies / 5 not reported as converged");
	if (st == TL_ERR_UNREACHABLE) {
		int on = 0;
		for (int i = 0; i < w->np; i++)
			on += w->at_bound[i] != 0;
		CHECK(on > 0 || w->result[w->best].state == TL_ID_STALLED,
		      "the unreachable answer presses on a bound (%d parameters) or on a "
		      "boundary of the pairing (state: %s)", on,
		      tl_id_state_text(w->result[w->best].state));
		CHECK(!w->result[w->best].reached, "the answer is not marked reached");
	}
	tl_identify_free(w);
}

/*
 * The pairing rule: strain-energy shares sum to 1; with a stiff T1 its
 * head-neck mode rises into the band, where order alone pairs it with
 * target 1 and `unreported = T1` sets it aside; a `dominant` hint skips a
 * mode that does not fit it.
 */
static void
test_pairing(const tl_model *m0, const tl_targets *kg)
{
	static tl_analysis a;
	tl_model m = *m0;
	tl_targets t = *kg;
	tl_pairing p, q;
	tl_error err;
	int s1 = tl_model_find_joint(&m, "T1"), np, own = -1, first = -1;
	double best = -1.0;

	m.seg[s1].k = 120.0;	/* head-neck mode near 3 Hz on a fixed T1 */
	CHECK(tl_analysis_run(&m, TL_GRAVITY_MODEL, &a, &err) == TL_OK, "analysis: %s", err.text);
	for (int i = 0; i < a.dmp.nmodes; i++) {
		double share[TL_MAX_DOF], sum = 0.0;
		int d1 = a.lin.dof_of_joint[s1];
		tl_mode_energy_shares(&a.lin, &a.dmp.mode[i], share);
		for (int d = 0; d < a.lin.n; d++)
			sum += share[d];
		CHECK_REL("strain-energy shares sum to 1", sum, 1.0, 1e-12);
		if (a.dmp.mode[i].kind == TL_ROOT_OSCILLATORY && share[d1] > best) {
			best = share[d1];
			own = i;
		}
		if (first < 0 && a.dmp.mode[i].kind == TL_ROOT_OSCILLATORY &&
		    a.dmp.mode[i].fn >= t.min_frequency)
			first = i;
	}
	CHECK(own >= 0 && a.dmp.mode[own].fn >= t.min_frequency,
	      "the stiff-T1 head-neck mode lies in the band (%.3f Hz)",
	      own >= 0 ? a.dmp.mode[own].fn : 0.0);
	t.unreported[0] = '\0';
	tl_pair_modes(&m, &a.lin, &a.dmp, &t, &p, &np, &err);
	CHECK(p.pair[0] == first, "order alone pairs target 1 with the first mode in the band");
	snprintf(t.unreported, sizeof t.unreported, "T1");
	tl_pair_modes(&m, &a.lin, &a.dmp, &t, &q, &np, &err);
	CHECK(q.reason[own] == TL_PAIR_UNREPORTED, "unreported = T1 sets the head-neck mode aside");
	for (int k = 0; k < t.nmodes; k++)
		CHECK(q.pair[k] != own, "target %d not paired with the head-neck mode", k + 1);
	for (int k = 1; k < t.nmodes; k++)
		CHECK(q.pair[k] < 0 || q.pair[k] > q.pair[k - 1], "pairing keeps the order (%d)", k);
	/* a hint no mode fits leaves its target unpaired, and the others in order */
	snprintf(t.mode[0].dominant, sizeof t.mode[0].dominant, "C0");
	CHECK(tl_pair_modes(&m, &a.lin, &a.dmp, &t, &q, &np, &err) == TL_OK,
	      "a hint naming a locked joint is accepted");
	CHECK(q.pair[0] < 0, "no mode is dominated by locked C0");
	snprintf(t.mode[0].dominant, sizeof t.mode[0].dominant, "X9");
	CHECK(tl_pair_modes(&m, &a.lin, &a.dmp, &t, &q, &np, &err) == TL_ERR_INVALID,
	      "a hint naming an unknown joint is an error");
}

/*
 * The shipped model carries its command's answer: identify on it ends where
 * it starts (every ln p within 1e-6), and on the paper's linearisation
 * (gravity_stiffness = no) it reaches Table 1 within 0.5 % / 0.005, with a
 * second root beside it (see the model file).
 */
static void
test_shipped(const tl_model *m, const tl_targets *kg)
{
	tl_identify *w = tl_identify_alloc();
	char names[4][TL_NAME_MAX];
	tl_id_options o;
	tl_error err;
	tl_status st;

	tl_id_options_default(&o);
	free_list(names, trunk, 4);
	st = tl_identify_setup(w, m, kg, names, 4, &o, &err);
	if (st == TL_OK)
		st = tl_identify_run(w, &err);
	CHECK(!m->gravity_stiffness, "the shipped model takes the paper's linearisation");
	CHECK(st == TL_OK, "shipped model against Table 1: status %d (%s)", st, err.text);
	CHECK(w->nanswers >= 2, "the shipped model's second root is found (%d answers)",
	      w->nanswers);
	for (int a = 0; a < w->nanswers; a++) {
		/* each root, put into the model and analysed afresh (not through the
		 * fit's own residuals), meets Table 1 by the pairing rule */
		static tl_analysis an;
		tl_model mm = *m;
		tl_pairing pr;
		int npaired = 0;
		const tl_id_result *r = &w->result[w->answer_start[a]];
		CHECK(r->depth >= w->result[w->best].depth,
		      "the answer is the deepest inside the ranges (answer %d)", a);
		for (int i = 0; i < w->np; i++) {
			if (w->pkind[i] == TL_ID_STIFFNESS)
				mm.seg[w->pseg[i]].k = exp(r->theta[i]);
			else
				mm.seg[w->pseg[i]].c = exp(r->theta[i]);
		}
		CHECK(tl_analysis_run(&mm, TL_GRAVITY_MODEL, &an, &err) == TL_OK &&
		      tl_pair_modes(&mm, &an.lin, &an.dmp, kg, &pr, &npaired, &err) == TL_OK &&
		      npaired == kg->nmodes, "root %d analysed and paired: %s", a, err.text);
		for (int k = 0; k < kg->nmodes && npaired == kg->nmodes; k++) {
			const tl_damped_mode *md = &an.dmp.mode[pr.pair[k]];
			CHECK(fabs(md->fn / kg->mode[k].f - 1) < 1e-6 &&
			      fabs(md->zeta - kg->mode[k].zeta) < 1e-6,
			      "root %d mode %d: %.6f Hz, zeta %.6f against %.2f, %.3f", a, k + 1,
			      md->fn, md->zeta, kg->mode[k].f, kg->mode[k].zeta);
		}
	}
	for (int i = 0; i < w->np && w->best >= 0; i++) {
		const tl_segment *g = &m->seg[w->pseg[i]];
		double v = w->pkind[i] == TL_ID_STIFFNESS ? g->k : g->c;
		CHECK(fabs(w->result[w->best].theta[i] - log(v)) < 1e-6,
		      "shipped parameter %d is the command's answer (%g vs %g)", i, v,
		      exp(w->result[w->best].theta[i]));
	}
	for (int i = 0; i < w->np; i++) {
		const tl_segment *g = &m->seg[w->pseg[i]];
		double v = w->pkind[i] == TL_ID_STIFFNESS ? g->k : g->c;
		double lo = w->pkind[i] == TL_ID_STIFFNESS ? g->k_min : g->c_min;
		double hi = w->pkind[i] == TL_ID_STIFFNESS ? g->k_max : g->c_max;
		CHECK(v >= lo && v <= hi, "shipped parameter %d (%g) inside its range [%g, %g]", i,
		      v, lo, hi);
	}
	tl_identify_free(w);
}

int
main(void)
{
	const char *top = getenv("top_srcdir");
	tl_model m;
	tl_targets kg;
	tl_error err;

	if (top == NULL)
		top = ".";
	snprintf(model_path, sizeof model_path, "%s/data/models/seated-torso-estimate.ini", top);
	snprintf(kitazaki_path, sizeof kitazaki_path, "%s/data/targets/kitazaki-griffin-1998.ini",
		 top);
	snprintf(headneck_path, sizeof headneck_path,
		 "%s/data/targets/willinger-bourdet-head-neck.ini", top);
	if (tl_model_read(model_path, &m, &err) != TL_OK ||
	    tl_targets_read(kitazaki_path, &kg, &err) != TL_OK) {
		printf("skip: %s\n", err.text);
		return 77;
	}
	test_jacobian(&m, &kg);
	test_head_neck(&m, headneck_path);
	test_pairing(&m, &kg);
	test_singular(&m, &kg);
	test_unreachable_and_bounds(&m, &kg);
	test_recovery(&m, &kg, 1.5, 10, 1e-7, 1);
	test_recovery(&m, &kg, 20, 10, TL_ID_DEFAULT_TOL_F, 0);
	test_shipped(&m, &kg);
	return check_done("test_identify");
}
