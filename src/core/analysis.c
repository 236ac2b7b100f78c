/*
 * analysis.c - the full linear recompute, strain-energy shares of the modes
 * and the pairing of model modes with targets (analysis.h).
 */
#include "config.h"
#include "analysis.h"

#include <complex.h>
#include <stdio.h>
#include <string.h>

tl_status
tl_analysis_run(const tl_model *m, tl_gravity_mode gravity, tl_analysis *a, tl_error *err)
{
	tl_status st;

	st = tl_linear_build(m, gravity, &a->lin, err);
	/* what the chain lacks ("every joint is locked") is the model file's fault: name it */
	if (st != TL_OK && err != NULL && m->path[0])
		return tl_error_at(err, st, m->path, m->line, "%s", err->text);
	if (st != TL_OK)
		return st;
	st = tl_modal_undamped(&a->lin, &a->work, &a->und, err);
	if (st != TL_OK)
		return st;
	st = tl_modal_damped(&a->lin, &a->work, &a->dmp, err);
	if (st != TL_OK)
		return st;
	tl_modal_match(&a->dmp, &a->und, a->match, a->mac);
	return TL_OK;
}

tl_status
tl_analysis_steady(const tl_analysis *a, int *root, tl_error *err)
{
	int worst = -1;
	char which[48];

	for (int i = 0; i < a->dmp.nmodes; i++) {
		double g = creal(a->dmp.mode[i].lambda);
		if (a->dmp.mode[i].kind == TL_ROOT_UNSTABLE && g > 0 &&
		    (worst < 0 || g > creal(a->dmp.mode[worst].lambda)))
			worst = i;
	}
	if (root != NULL)
		*root = worst;
	if (worst < 0)
		return TL_OK;
	if (a->match[worst] >= 0)
		snprintf(which, sizeof which, "undamped mode %d", a->match[worst] + 1);
	else
		snprintf(which, sizeof which, "a root");
	return tl_error_set(err, TL_ERR_UNDEFINED,
			    "no steady-state response: %s (%s grows at %.4g 1/s)",
			    a->dmp.mode[worst].complex_pair ? "the chain flutters"
							    : "the posture buckles",
			    which, creal(a->dmp.mode[worst].lambda));
}

int
tl_pair_in_order(const tl_damped *d, const tl_targets *t, int *pair)
{
	int k = 0;

	for (int i = 0; i < t->nmodes; i++)
		pair[i] = -1;
	for (int i = 0; i < d->nmodes && k < t->nmodes; i++) {
		const tl_damped_mode *md = &d->mode[i];
		if (md->kind != TL_ROOT_OSCILLATORY || md->fn < t->min_frequency)
			continue;
		pair[k++] = i;
	}
	return k;
}

int
tl_mode_energy_shares(const tl_linear *lin, const tl_damped_mode *md, double *share)
{
	int n = lin->n, big = 0, use_k = 0;
	double sum = 0.0;

	for (int d = 0; d < n; d++)
		use_k |= lin->Ks[(size_t)d * (size_t)n + (size_t)d] > 0.0;
	for (int d = 0; d < n; d++) {
		double a2 = creal(md->x[d] * conj(md->x[d]));
		share[d] = use_k ? lin->Ks[(size_t)d * (size_t)n + (size_t)d] * a2 : a2;
		sum += share[d];
	}
	for (int d = 0; d < n; d++) {
		share[d] = sum > 0.0 ? share[d] / sum : 0.0;
		if (share[d] > share[big])
			big = d;
	}
	return big;
}

const char *
tl_pair_reason_text(tl_pair_reason r)
{
	switch (r) {
	case TL_PAIR_PAIRED:     return "paired";
	case TL_PAIR_NOT_OSC:    return "not oscillatory (no resonance to measure)";
	case TL_PAIR_BELOW_BAND: return "below the experiment's band";
	case TL_PAIR_UNREPORTED: return "the own mode of a joint the experiment did not report";
	case TL_PAIR_SPARE:      return "no target left for it";
	}
	return "?";
}

/* Every joint of a list must exist in the model. */
static tl_status
check_joints(const tl_model *m, const char *list, const char *what, tl_error *err)
{
	char names[TL_MAX_SEGMENTS][TL_NAME_MAX];
	int n = tl_list_split(list, names, TL_MAX_SEGMENTS);

	for (int i = 0; i < n; i++)
		if (tl_model_find_joint(m, names[i]) < 0)
			return tl_error_set(err, TL_ERR_INVALID,
					    "%s names joint '%s', which model '%s' does not have", what,
					    names[i], m->name);
	return TL_OK;
}

tl_status
tl_pair_modes(const tl_model *m, const tl_linear *lin, const tl_damped *d, const tl_targets *t,
	      tl_pairing *p, int *npaired, tl_error *err)
{
	static const double none = -1.0;
	double share[TL_MAX_ROOTS][TL_MAX_DOF];
	char names[TL_MAX_SEGMENTS][TL_NAME_MAX];
	int cand[TL_MAX_ROOTS], nc = 0, k = 0, nun;
	tl_status st;

	*npaired = 0;
	st = check_joints(m, t->unreported, "unreported", err);
	for (int i = 0; i < t->nmodes && st == TL_OK; i++)
		st = check_joints(m, t->mode[i].dominant, "a target's dominant hint", err);
	if (st != TL_OK)
		return st;
	p->ntargets = t->nmodes;
	for (int i = 0; i < t->nmodes; i++)
		p->pair[i] = -1;
	for (int i = 0; i < d->nmodes; i++) {
		const tl_damped_mode *md = &d->mode[i];
		int big = tl_mode_energy_shares(lin, md, share[i]);

		p->target[i] = -1;
		p->dominant[i] = lin->joint_of_dof[big];
		p->share[i] = share[i][big];
		if (md->kind != TL_ROOT_OSCILLATORY)
			p->reason[i] = TL_PAIR_NOT_OSC;
		else if (md->fn < t->min_frequency)
			p->reason[i] = TL_PAIR_BELOW_BAND;
		else
			p->reason[i] = TL_PAIR_SPARE;
	}
	/* each unreported joint's own mode: its largest strain-energy share */
	nun = tl_list_split(t->unreported, names, TL_MAX_SEGMENTS);
	for (int j = 0; j < nun; j++) {
		int s = tl_model_find_joint(m, names[j]);
		int dof = s >= 0 ? lin->dof_of_joint[s] : -1;
		int own = -1;
		double best = none;
		if (dof < 0)
			continue;	/* locked: it has no mode */
		for (int i = 0; i < d->nmodes; i++)
			if (d->mode[i].kind == TL_ROOT_OSCILLATORY && share[i][dof] > best) {
				best = share[i][dof];
				own = i;
			}
		if (own >= 0)
			p->reason[own] = TL_PAIR_UNREPORTED;
	}
	/* modes are sorted by |lambda| = 2 pi f_n: candidates come out ascending */
	for (int i = 0; i < d->nmodes; i++)
		if (p->reason[i] == TL_PAIR_SPARE)
			cand[nc++] = i;
	for (int j = 0, from = 0; j < t->nmodes; j++) {
		const char *hint = t->mode[j].dominant;
		for (int c = from; c < nc; c++) {
			int i = cand[c];
			if (hint[0] && !tl_list_has(hint, m->seg[p->dominant[i]].joint))
				continue;
			from = c + 1;
			p->pair[j] = i;
			p->target[i] = j;
			p->reason[i] = TL_PAIR_PAIRED;
			k++;
			break;
		}
	}
	*npaired = k;
	return TL_OK;
}
