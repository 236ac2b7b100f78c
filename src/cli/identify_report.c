/*
 * identify_report.c - what `torsolab identify` prints: the header, the pairing
 * rule, the starts, the answer as the paper's Table 3 beside the experiment
 * and the paper's model, the parameters and what the data determine (the
 * Jacobian's singular values), the modes of each branch, the reference's
 * errors (the command itself: cmd_identify.c).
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

#define RULE "------------------------------------------------------------------------------"

void
identify_print_header(const tl_identify *w, const char *tpath, const tl_targets *ref)
{
	const tl_model *m = &w->model;
	const tl_linear *lin = &w->answer.lin;
	int held = 0;

	printf("Identification of joint stiffness and damping: Levenberg-Marquardt on the\n"
	       "damped modes (f_n = |lambda|/2pi, zeta = -Re lambda/|lambda|)\n");
	char t1[TL_PATH_MAX], t2[TL_PATH_MAX];   /* the user's text, cli_term_text */
#define TT(buf, s) cli_term_text(buf, sizeof buf, s, 0)
	printf("Model:    %s\n          %s\n", TT(t1, m->name), TT(t2, m->path));
	printf("Targets:  %s\n          %s\n", TT(t1, w->targets.name), TT(t2, tpath));
	if (w->targets.source[0])
		printf("          source: %s\n", TT(t1, w->targets.source));
	if (ref)
		printf("Paper:    %s\n          %s\n", TT(t1, ref->name), TT(t2, ref->path));
#undef TT
	printf("Tested system: %d segments from joint %s (on the platform) up; gravity ",
	       w->sub.nseg, m->seg[w->base].joint);
	if (lin->gravity > 0)
		printf("%.4g m/s^2", lin->gravity);
	else
		printf("off");
	printf("; %d degree%s of freedom\n", lin->n, lin->n == 1 ? "" : "s");
	printf("Free:     ");
	for (int i = 0; i < w->np; i += 2)
		printf("%s ", m->seg[w->pseg[i]].joint);
	printf("(k and c: %d parameters, %d residuals)\n", w->np, w->nr);
	printf("Held:     ");
	for (int s = w->base; s < m->nseg; s++) {
		int is_free = 0;
		for (int i = 0; i < w->np; i++)
			is_free |= w->pseg[i] == s;
		if (is_free)
			continue;
		if (m->seg[s].locked)
			printf("%s%s locked", held++ ? "; " : "", m->seg[s].joint);
		else
			printf("%s%s k = %.4g N m/rad, c = %.4g N m s/rad", held++ ? "; " : "",
			       m->seg[s].joint, m->seg[s].k, m->seg[s].c);
	}
	printf("%s\n", held ? "" : "none");
	printf("Tolerance: frequency %.2f %%, damping ratio %.4f (|residual| <= 1 means met)\n",
	       100 * w->opt.tol_f, w->opt.tol_zeta);
}

void
identify_print_pairing_rule(const tl_identify *w)
{
	const tl_targets *t = &w->targets;

	printf("\nPairing rule: model modes that are oscillatory, have f_n >= %.2f Hz",
	       t->min_frequency);
	if (t->unreported[0])
		printf(" and are\nnot the own mode of %s (the mode with the largest share of its strain\n"
		       "energy: not reported by the experiment)", t->unreported);
	printf(" are the\ncandidates; the targets take them in ascending order");
	for (int k = 0; k < t->nmodes; k++)
		if (t->mode[k].dominant[0]) {
			printf(", subject to their\nshape hints (dominant joint)");
			break;
		}
	printf(".  Dominant joint: the one whose\nspring stores the largest share of the "
	       "mode's strain energy.  During the fit each\ntarget follows its mode by shape "
	       "(MAC >= %.2f to the previous iterate).\n", TL_ID_TRACK_MAC);
}

void
identify_print_starts(const tl_identify *w, int verbose)
{
	int nt = w->targets.nmodes;

	printf("\nStarts (%d; start 0 = the model's values, others drawn in the plausible box "
	       "with seed %llu)\n", w->nresults, (unsigned long long)w->opt.seed);
	printf(" start  outcome                                iter  evals        cost  "
	       "max err f  max err z\n");
	for (int s = 0; s < w->nresults; s++) {
		const tl_id_result *r = &w->result[s];
		double ef = 0, ez = 0;
		printf(" %5d  %-37s %5d  %5d", s, tl_id_state_text(r->state), r->iter, r->nevals);
		if (r->state == TL_ID_BAD_START) {
			printf("\n        (%s)\n", r->why);
			continue;
		}

		for (int k = 0; k < nt; k++) {
			if (fabs(r->err_f[k]) > ef)
				ef = fabs(r->err_f[k]);
			if (fabs(r->err_zeta[k]) > ez)
				ez = fabs(r->err_zeta[k]);
		}
		printf("  %10.3g  %7.3f %%  %9.4f%s%s\n", r->cost, 100 * ef, ez,
		       r->consistent ? "" : "  inconsistent pairing",
		       s == w->best ? "  <- answer" : r->same_as_best ? "  same" : "");
		if (r->state == TL_ID_STALLED && r->why[0] && (verbose || s == w->best))
			printf("        (%s)\n", r->why);
		if (verbose) {
			printf("        from");
			for (int i = 0; i < w->np; i++)
				printf(" %s_%s %.4g", w->pkind[i] == TL_ID_STIFFNESS ? "k" : "c",
				       w->model.seg[w->pseg[i]].joint, exp(r->theta0[i]));
			printf("\n        to  ");
			for (int i = 0; i < w->np; i++)
				printf(" %s_%s %.4g", w->pkind[i] == TL_ID_STIFFNESS ? "k" : "c",
				       w->model.seg[w->pseg[i]].joint, exp(r->theta[i]));
			printf("\n        f  ");
			for (int k = 0; k < nt; k++)
				printf(" %+.2f%%", 100 * r->err_f[k]);
			printf("  zeta");
			for (int k = 0; k < nt; k++)
				printf(" %+.4f", r->err_zeta[k]);
			printf("\n");
		}
	}
}

void
identify_print_table3(const tl_identify *w, const tl_targets *ref)
{
	const tl_targets *t = &w->targets;
	const tl_damped *d = &w->answer.dmp;
	const tl_pairing *p = &w->pairing;

	printf("\nTable 3 beside this fit (experiment, paper, this fit, error of this fit)\n");
	printf(" mode   exp f  paper f    fit f    err f  |  exp z  paper z   fit z   err z"
	       "  | model mode, dominant\n");
	for (int k = 0; k < t->nmodes; k++) {
		int i = p->pair[k];
		const tl_target_mode *tm = &t->mode[k];
		printf(" %4d  %6.2f", tm->number, tm->f);
		if (ref && k < ref->nmodes)
			printf("  %7.2f", ref->mode[k].f);
		else
			printf("  %7s", "-");
		if (i < 0) {
			printf("  (no model mode paired)\n");
			continue;
		}
		printf("  %7.3f  %+6.2f%%  |  %5.3f", d->mode[i].fn,
		       100 * (d->mode[i].fn - tm->f) / tm->f, tm->zeta);
		if (ref && k < ref->nmodes)
			printf("  %7.3f", ref->mode[k].zeta);
		else
			printf("  %7s", "-");
		printf("  %6.4f  %+.4f  | %d, %s %.0f%%\n", d->mode[i].zeta,
		       d->mode[i].zeta - tm->zeta, tl_damped_oscillatory_number(d, i),
		       w->model.seg[w->base + p->dominant[i]].joint,
		       100 * p->share[i]);
	}
	if (ref) {
		double ef = 0, ez = 0;
		for (int k = 0; k < t->nmodes && k < ref->nmodes; k++) {
			if (fabs(ref->mode[k].f - t->mode[k].f) / t->mode[k].f > ef)
				ef = fabs(ref->mode[k].f - t->mode[k].f) / t->mode[k].f;
			if (fabs(ref->mode[k].zeta - t->mode[k].zeta) > ez)
				ez = fabs(ref->mode[k].zeta - t->mode[k].zeta);
		}
		printf(" (the paper's model misses by up to %.1f %% in frequency and %.3f in damping "
		       "ratio)\n", 100 * ef, ez);
	}
	printf("Model modes not paired (shown, not hidden):\n");
	{
		int none = 1;
		for (int i = 0; i < d->nmodes; i++) {
			const tl_damped_mode *md = &d->mode[i];
			int k = tl_damped_oscillatory_number(d, i);
			if (p->reason[i] == TL_PAIR_PAIRED)
				continue;
			none = 0;
			if (k > 0)
				printf("  mode %d: %s", k, tl_root_kind_name(md->kind));
			else
				printf("  %s root", tl_root_kind_name(md->kind));
			printf(", f_n %.3f Hz, zeta %.3f, dominant %s %.0f%%: %s\n", md->fn, md->zeta,
			       w->model.seg[w->base + p->dominant[i]].joint, 100 * p->share[i],
			       tl_pair_reason_text(p->reason[i]));
		}
		if (none)
			printf("  none\n");
	}
}

void
identify_print_parameters(const tl_identify *w)
{
	const tl_model *m = &w->model;

	printf("\nIdentified parameters, plausible ranges (model file) and standard deviations\n"
	       "(from (J^T J)^-1, reading each tolerance as one standard deviation of its "
	       "target)\n");
	printf(" joint  k [N m/rad]  range            m g h    sd(k)     | c [N m s/rad]  "
	       "range          sd(c)\n");
	for (int i = 0; i < w->np; i += 2) {
		const tl_segment *sg = &m->seg[w->pseg[i]];
		const double *theta = w->result[w->best].theta;
		char sk[32], sc[32];
		tl_id_format_sd(w->sd[i], sk, sizeof sk);
		double mgh = w->kgrav[w->pseg[i]];
		tl_id_format_sd(w->sd[i + 1], sc, sizeof sc);
		if (mgh == 0)
			mgh = 0.0;   /* without gravity stiffness: 0, not -0 */
		printf(" %-5s  %11.5g%s %6.4g-%-7.4g %7.4g  %-9s | %13.5g%s %5.3g-%-7.4g %s\n",
		       sg->joint, sg->k, tl_id_bound_mark(w, theta, i, 1), sg->k_min, sg->k_max,
		       mgh, sk, sg->c, tl_id_bound_mark(w, theta, i + 1, 1),
		       sg->c_min, sg->c_max, sc);
	}
	printf(" (* on a bound, ~ within 1 %% of one; m g h: the gravity term -Kg of the joint,\n"
	       "  which k must exceed for the chain above it to stand; sd: one standard\n"
	       "  deviation, '2.1 %%' relative, 'x/ 2.88' a factor: from the value divided\n"
	       "  by 2.88 to the value times 2.88)\n");
}

void
identify_print_jacobian(const tl_identify *w)
{
	const tl_model *m = &w->model;
	const tl_targets *t = &w->targets;
	int np = w->np;

	printf("\nJacobian at the answer: elasticity d ln f / d ln p, and d zeta / d ln p\n");
	printf(" %-8s", "");
	for (int i = 0; i < np; i++)
		printf(" %s_%-5s", w->pkind[i] == TL_ID_STIFFNESS ? "k" : "c",
		       m->seg[w->pseg[i]].joint);
	printf("\n");
	for (int k = 0; k < t->nmodes; k++) {
		double f = w->answer.dmp.mode[w->pairing.pair[k] >= 0 ? w->pairing.pair[k] : 0].fn;
		printf(" f%-7d", t->mode[k].number);
		for (int i = 0; i < np; i++)
			printf(" %+7.3f", w->jf[k][i] / f);
		printf("\n z%-7d", t->mode[k].number);
		for (int i = 0; i < np; i++)
			printf(" %+7.3f", w->jz[k][i]);
		printf("\n");
	}
	printf("Singular values of the scaled Jacobian (residuals in tolerances per unit ln p):\n");
	for (int j = 0; j < np; j++)
		printf(" %.4g", w->sv[j]);
	printf("\nCondition number %.4g; rank %d of %d\n", w->cond, w->rank, np);
	for (int j = np - 1; j >= 0 && j >= np - 2; j--) {
		printf(" weakest direction %d (s = %.3g):", np - j, w->sv[j]);
		for (int i = 0; i < np; i++)
			if (fabs(w->V[(size_t)j * (size_t)np + (size_t)i]) >= 0.1)
				printf(" %+.2f ln %s_%s", w->V[(size_t)j * (size_t)np + (size_t)i],
				       w->pkind[i] == TL_ID_STIFFNESS ? "k" : "c",
				       m->seg[w->pseg[i]].joint);
		printf("\n");
	}
	{
		int worst = 0;
		char s[32];
		for (int i = 1; i < np; i++)
			if (w->sd[i] > w->sd[worst])
				worst = i;
		tl_id_format_sd(w->sd[worst], s, sizeof s);
		printf(" least determined parameter: %s_%s (sd %s%s)\n",
		       w->pkind[worst] == TL_ID_STIFFNESS ? "k" : "c", m->seg[w->pseg[worst]].joint,
		       s, strncmp(s, "x/", 2) == 0 ? ", a factor" : "");
	}
}

/*
 * A root's modes, for telling the roots apart: each target's partner by the
 * pairing rule with its dominant joint (share of the strain energy), and the
 * modes under the band -- from a fresh analysis of the tested system with
 * the root's values.
 */
void
identify_print_branch_modes(const tl_identify *w, const tl_id_result *r)
{
	static tl_analysis an;
	tl_model sub = w->sub;
	tl_pairing pr;
	tl_error err;
	int npaired = 0;

	for (int i = 0; i < w->np; i++) {
		tl_segment *sg = &sub.seg[w->pseg[i] - w->base];
		if (w->pkind[i] == TL_ID_STIFFNESS)
			sg->k = exp(r->theta[i]);
		else
			sg->c = exp(r->theta[i]);
	}
	if (tl_analysis_run(&sub, w->opt.gravity, &an, &err) != TL_OK ||
	    tl_pair_modes(&sub, &an.lin, &an.dmp, &w->targets, &pr, &npaired, &err) != TL_OK)
		return;
	printf("    modes:");
	for (int k = 0; k < w->targets.nmodes; k++)
		if (pr.pair[k] >= 0)
			printf(" %.2f Hz %s %.0f%%%s", an.dmp.mode[pr.pair[k]].fn,
			       sub.seg[pr.dominant[pr.pair[k]]].joint, 100 * pr.share[pr.pair[k]],
			       k + 1 < w->targets.nmodes ? ";" : "");
	for (int i = 0; i < an.dmp.nmodes; i++)
		if (pr.reason[i] == TL_PAIR_BELOW_BAND)
			printf("; under the band %.3f Hz %s %.0f%%", an.dmp.mode[i].fn,
			       sub.seg[pr.dominant[i]].joint, 100 * pr.share[i]);
	printf("\n");
}

/* The reference model's errors against the targets: max |e_f| and max |e_zeta| (NaN: none). */
void
identify_reference_errors(const tl_targets *t, const tl_targets *ref, double *ef, double *ez)
{
	*ef = *ez = NAN;
	if (ref == NULL || ref->nmodes != t->nmodes)
		return;
	*ef = *ez = 0.0;
	for (int k = 0; k < t->nmodes; k++) {
		*ef = fmax(*ef, fabs(ref->mode[k].f - t->mode[k].f) / t->mode[k].f);
		*ez = fmax(*ez, fabs(ref->mode[k].zeta - t->mode[k].zeta));
	}
}

/*
 * The whole report of a fit that ran: the header, the pairing rule, the
 * starts, the answer and its residual, Table 3, the parameters, the
 * Jacobian, and the distinct answers with their branches' modes.
 */
void
identify_print_answer(const tl_identify *w, const char *tpath, const tl_targets *ref,
		      int verbose)
{
	identify_print_header(w, tpath, ref);
	identify_print_pairing_rule(w);
	identify_print_starts(w, verbose);
	printf("Answer: start %d after %d iterations (%d evaluations); %d of %d starts reached "
	       "the same answer (every ln p within 1e-4)\n", w->best, w->result[w->best].iter,
	       w->result[w->best].nevals, w->nsame, w->nresults);
	printf("Residual: cost 1/2|r|^2 = %.4g (|r| = %.4g tolerances)\n",
	       w->result[w->best].cost, sqrt(2 * w->result[w->best].cost));
	identify_print_table3(w, ref);
	identify_print_parameters(w);
	identify_print_jacobian(w);
	printf("%s\n", RULE);
	if (w->nanswers > 1) {
		printf("%d distinct answers reach the targets (the data do not single one out);\n"
		       "the answer is the one deepest inside the plausible ranges (least depth:\n"
		       "sum of ((ln p - centre) / half width)^2 over the ranges, in ln p):\n",
		       w->nanswers);
		for (int a = 0; a < w->nanswers; a++) {
			const tl_id_result *r = &w->result[w->answer_start[a]];
			double ef = 0.0, ez = 0.0;
			for (int q = 0; q < w->targets.nmodes; q++) {
				ef = fmax(ef, fabs(r->err_f[q]));
				ez = fmax(ez, fabs(r->err_zeta[q]));
			}
			printf("  start %2d: depth %.3f, max err f %.3f %%, zeta %.4f%s\n   ",
			       w->answer_start[a], r->depth, 100 * ef, ez,
			       w->answer_start[a] == w->best ? "  <- answer" : "");
			for (int i = 0; i < w->np; i++)
				printf(" %s_%s %.7g", w->pkind[i] == TL_ID_STIFFNESS ? "k" : "c",
				       w->model.seg[w->pseg[i]].joint, exp(r->theta[i]));
			printf("\n");
			identify_print_branch_modes(w, r);
		}
	}
}
