/*
 * report.c - the text tables of `modes` and `frf` (report.h).
 */
#include "config.h"
#include "report.h"
#include "cli.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define RAD2DEG (180.0 / M_PI)

const char *
report_linearisation(const tl_model *m, const tl_linear *lin)
{
	if (lin->gravity > 0)
		return "gravity stiffness on (full Hessian: springs + Kg)";
	if (m->gravity > 0)
		return "gravity stiffness off (the paper's eq. 1: cos psi = 1, springs only)";
	return "springs only (no gravity)";
}

const char *
report_linearisation_token(const tl_model *m, const tl_linear *lin)
{
	return lin->gravity > 0 ? "full" : m->gravity > 0 ? "paper" : "no-gravity";
}

void
report_model_header(FILE *fp, const tl_model *m, const tl_linear *lin)
{
	char name[TL_TITLE_MAX], path[TL_PATH_MAX];

	/* the user's text as the terminal may show it (cli_term_text) */
	fprintf(fp, "Model: %s\nFile:  %s\n", cli_term_text(name, sizeof name, m->name, 0),
		cli_term_text(path, sizeof path, m->path, 0));
	fprintf(fp, "%d segment%s, %.2f kg; gravity ", m->nseg, m->nseg == 1 ? "" : "s",
		tl_model_mass(m));
	if (m->gravity > 0)
		fprintf(fp, "%.4g m/s^2", m->gravity);
	else
		fprintf(fp, "off");
	fprintf(fp, "; %d degree%s of freedom\n", lin->n, lin->n == 1 ? "" : "s");
	fprintf(fp, "Linearisation: %s\nJoints free:", report_linearisation(m, lin));
	for (int s = 0; s < m->nseg; s++)
		if (!m->seg[s].locked)
			fprintf(fp, " %s", m->seg[s].joint);
	fprintf(fp, "; locked:");
	int nl = 0;
	for (int s = 0; s < m->nseg; s++)
		if (m->seg[s].locked) {
			fprintf(fp, " %s", m->seg[s].joint);
			nl++;
		}
	fprintf(fp, "%s\n", nl ? "" : " none");
}

/* The dominant joint of a mode: its spring holds the largest share of the strain energy. */
static int
dominant_dof(const tl_linear *lin, const tl_damped_mode *md, double *share)
{
	double s[TL_MAX_DOF];
	int big = tl_mode_energy_shares(lin, md, s);

	*share = s[big];
	return big;
}

/*
 * The mode column: the oscillatory mode's number (as modes --csv, plot
 * --mode and the application count them), "-" for a root that is not
 * oscillatory.
 */
static const char *
mode_number(const tl_damped *d, int i, char buf[16])
{
	int k = tl_damped_oscillatory_number(d, i);

	if (k == 0)
		return "-";
	snprintf(buf, 16, "%d", k);
	return buf;
}

/* "model mode 3" or "an overdamped root" (also unstable, zero): how a root is named in text. */
static const char *
mode_name(const tl_damped *d, int i, char buf[32])
{
	int k = tl_damped_oscillatory_number(d, i);

	if (k > 0)
		snprintf(buf, 32, "model mode %d", k);
	else
		snprintf(buf, 32, "a%s %s root",
			 d->mode[i].kind == TL_ROOT_OVERDAMPED || d->mode[i].kind == TL_ROOT_UNSTABLE
			 ? "n" : "", tl_root_kind_name(d->mode[i].kind));
	return buf;
}

/*
 * Zero roots: say that the chain is a mechanism (a rigid-body mode at 0 Hz)
 * and which joints nothing holds, instead of leaving 0 Hz and 0/0 to read.
 */
static void
report_mechanism(FILE *fp, const tl_model *m, const tl_analysis *a)
{
	int nzero = 0, first = 1;

	for (int i = 0; i < a->dmp.nmodes; i++)
		nzero += a->dmp.mode[i].kind == TL_ROOT_ZERO;
	if (nzero == 0)
		return;
	if (tl_linear_stiffness_zero(&a->lin)) {
		fprintf(fp, "        (K = 0: no joint stiffness and no gravity stiffness hold the "
			    "chain, a mechanism;\n         every root is a rigid-body mode at 0 Hz, "
			    "nothing vibrates)\n");
		return;
	}
	fprintf(fp, "        (zero roots: rigid-body modes at 0 Hz, the chain is a mechanism");
	for (int d = 0; d < a->lin.n; d++)
		if (tl_linear_dof_unheld(&a->lin, d)) {
			fprintf(fp, "%s%s", first ? ":\n         nothing holds joint " : " ",
				m->seg[a->lin.joint_of_dof[d]].joint);
			first = 0;
		}
	fprintf(fp, ")\n");
}

void
report_damped(FILE *fp, const tl_model *m, const tl_analysis *a)
{
	const tl_damped *d = &a->dmp;

	fprintf(fp, "\nDamped modes (state-space eigenvalues lambda; f_n = |lambda|/2pi, "
		    "zeta = -Re lambda/|lambda|)\n");
	fprintf(fp, " mode  kind          f_n [Hz]   zeta    f_d [Hz]  undamped [Hz]  MAC   "
		    "dominant (strain energy)\n");
	for (int i = 0; i < d->nmodes; i++) {
		const tl_damped_mode *md = &d->mode[i];
		double share;
		int big = dominant_dof(&a->lin, md, &share);
		char num[16];
		/* a buckling pair's decaying root is no overdamped vibration (modal.h) */
		fprintf(fp, " %4s  %-12s %9.4f  %6.4f  %9.4f", mode_number(d, i, num),
			tl_damped_partner(d, i) >= 0 ? "decaying" : tl_root_kind_name(md->kind),
			md->fn, md->zeta, md->fd);
		if (a->match[i] >= 0)
			fprintf(fp, "  %12.4f  %5.3f", a->und.f[a->match[i]], a->mac[i]);
		else
			fprintf(fp, "  %12s  %5s", "-", "-");
		fprintf(fp, "  %s %.0f%%\n", m->seg[a->lin.joint_of_dof[big]].joint, 100 * share);
		if (md->kind == TL_ROOT_OVERDAMPED && tl_damped_partner(d, i) >= 0)
			fprintf(fp, "        (real root lambda = %.4g 1/s: the buckling pair's decaying "
				    "root, of the unstable root's\n         shape; time constant %.4g s, "
				    "not an overdamped vibration)\n",
				creal(md->lambda), -1.0 / creal(md->lambda));
		else if (md->kind == TL_ROOT_OVERDAMPED)
			fprintf(fp, "        (real root lambda = %.4g 1/s: decays with time constant "
				    "%.4g s, no oscillation)\n",
				creal(md->lambda), -1.0 / creal(md->lambda));
		else if (md->kind == TL_ROOT_UNSTABLE) {
			double k, kg;
			int w = tl_linear_weakest_joint(&a->lin, &k, &kg);
			fprintf(fp, "        (Re lambda = %.4g 1/s > 0: the posture buckles, it "
				    "does not vibrate;\n", creal(md->lambda));
			if (w >= 0)
				fprintf(fp, "         k(%s) = %.4g N m/rad is below its gravity term "
					    "m g h = %.4g;\n         muscle tone or the backrest must "
					    "supply the difference)\n",
					m->seg[a->lin.joint_of_dof[w]].joint, k, kg);
			else
				fprintf(fp, "         gravity exceeds the chain's stiffness as a whole)\n");
		}
	}
	report_mechanism(fp, m, a);
}

void
report_undamped(FILE *fp, const tl_model *m, const tl_analysis *a)
{
	const tl_undamped *u = &a->und;

	(void)m;
	fprintf(fp, "\nUndamped modes (K phi = omega^2 M phi, phi^T M phi = 1)\n");
	fprintf(fp, " mode  f [Hz]     omega^2 [1/s^2]  residual\n");
	for (int r = 0; r < u->n; r++) {
		fprintf(fp, " %4d  %9.4f  %14.6g  %8.1e%s\n", r + 1, u->f[r], u->omega2[r],
			tl_undamped_residual(&a->lin, u, r),
			u->omega2[r] < 0    ? "  unstable: divergence (buckling) mode"
			: u->omega2[r] == 0 ? "  rigid-body mode (a mechanism)"
					    : "");
	}
}

void
report_comparison(FILE *fp, const tl_model *m, const tl_analysis *a, const tl_targets *t,
		  const tl_targets *ref)
{
	const tl_targets *base = t ? t : ref;
	char tname[TL_TITLE_MAX];
	int pair[TL_MAX_TARGETS];
	int paired[TL_MAX_ROOTS] = { 0 };
	tl_pairing pr;
	tl_error err;
	int npaired, rule;

	rule = tl_pair_modes(m, &a->lin, &a->dmp, base, &pr, &npaired, &err) == TL_OK;
	if (rule)
		memcpy(pair, pr.pair, sizeof pair);
	else
		tl_pair_in_order(&a->dmp, base, pair);
	fprintf(fp, "\nBeside the experiment (oscillatory modes >= %.2f Hz paired in order",
		base->min_frequency);
	if (rule && base->unreported[0])
		fprintf(fp, ",\n the own mode of %s set aside as unreported", base->unreported);
	fprintf(fp, ")\n");
	if (!rule)
		fprintf(fp, "  (the targets' hints do not fit this model: %s; paired in order)\n",
			err.text);
	if (t)
		fprintf(fp, "  experiment: %s\n", cli_term_text(tname, sizeof tname, t->name, 0));
	if (ref)
		fprintf(fp, "  paper:      %s\n", cli_term_text(tname, sizeof tname, ref->name, 0));
	fprintf(fp, " mode  ");
	if (t)
		fprintf(fp, "  exp f [Hz]  zeta ");
	if (ref)
		fprintf(fp, "  paper f  zeta ");
	fprintf(fp, "   model f  zeta  ");
	if (t)
		fprintf(fp, "  err f [%%]  err zeta");
	fprintf(fp, "\n");
	for (int k = 0; k < base->nmodes; k++) {
		int i = pair[k];
		fprintf(fp, " %4d  ", base->mode[k].number);
		if (t && k < t->nmodes)
			fprintf(fp, "  %10.2f  %5.3f", t->mode[k].f, t->mode[k].zeta);
		else if (t)
			fprintf(fp, "  %10s  %5s", "-", "-");
		if (ref && k < ref->nmodes)
			fprintf(fp, "  %7.2f  %5.3f", ref->mode[k].f, ref->mode[k].zeta);
		else if (ref)
			fprintf(fp, "  %7s  %5s", "-", "-");
		if (i >= 0) {
			paired[i] = 1;
			fprintf(fp, "  %8.3f  %5.3f", a->dmp.mode[i].fn, a->dmp.mode[i].zeta);
			if (t && k < t->nmodes)
				fprintf(fp, "  %+9.2f  %+8.3f",
					100 * (a->dmp.mode[i].fn - t->mode[k].f) / t->mode[k].f,
					a->dmp.mode[i].zeta - t->mode[k].zeta);
		} else {
			fprintf(fp, "  %8s  %5s  (no model mode left to pair)", "-", "-");
		}
		fprintf(fp, "\n");
	}
	for (int i = 0; i < a->dmp.nmodes; i++) {
		const tl_damped_mode *md = &a->dmp.mode[i];
		char name[32];
		if (paired[i])
			continue;
		mode_name(&a->dmp, i, name);
		if (rule)
			fprintf(fp, "  not paired: %s, f_n %.3f Hz, zeta %.3f: %s\n", name, md->fn,
				md->zeta, tl_pair_reason_text(pr.reason[i]));
		else
			fprintf(fp, "  not paired: %s, f_n %.3f Hz, zeta %.3f%s\n", name, md->fn,
				md->zeta,
				md->fn < base->min_frequency ? " (below the experiment's band)" : "");
	}
}

void
report_halfpower(FILE *fp, const tl_model *m, const tl_analysis *a, tl_excitation exc)
{
	enum { NCH = 3 };
	tl_frf_grid g = { TL_FRF_DEFAULT_F0, TL_FRF_DEFAULT_F1, 0.01 };
	int npts = tl_frf_grid_count(&g);
	int top_cg = tl_linear_cg_point(&a->lin, m->nseg - 1);
	int t1 = m->nseg >= 2 ? m->nseg - 2 : 0;  /* the joint below the top segment */
	tl_frf_channel ch[NCH] = { { exc == TL_EXCITE_X ? TL_CH_MASS_X : TL_CH_MASS_Z, 0 },
				   { TL_CH_POINT_X, t1 }, { TL_CH_POINT_X, top_cg } };
	char label[NCH][96];
	double *f = malloc(sizeof(double) * (size_t)npts);
	double *mag = malloc(sizeof(double) * NCH * (size_t)npts);
	double complex *h = malloc(sizeof(double complex) * NCH * (size_t)npts);
	tl_error err;

	if (f == NULL || mag == NULL || h == NULL || tl_analysis_steady(a, NULL, &err) != TL_OK) {
		/* a growing root: no steady state, so no peaks to read damping from */
		if (f != NULL && mag != NULL && h != NULL)
			fprintf(fp, "\n(half-power estimates skipped: %s)\n", err.text);
		free(f);
		free(mag);
		free(h);
		return;
	}
	snprintf(label[0], sizeof label[0], "apparent mass, %s", tl_excitation_name(exc));
	snprintf(label[1], sizeof label[1], "%s fore-aft transmissibility", a->lin.point[t1].name);
	snprintf(label[2], sizeof label[2], "%s CG fore-aft transmissibility",
		 a->lin.point[top_cg].name);
	/* the same sweep the application draws (modal residues, direct solve as fallback) */
	if (tl_frf_sweep(&a->lin, &a->dmp, exc, &g, ch, NCH, h, &err) != TL_OK) {
		fprintf(fp, "\n(half-power estimates skipped: %s)\n", err.text);
		free(f);
		free(mag);
		free(h);
		return;
	}
	for (int i = 0; i < npts; i++)
		f[i] = tl_frf_grid_at(&g, i);
	for (int k = 0; k < NCH * npts; k++)
		mag[k] = cabs(h[k]);
	free(h);
	fprintf(fp, "\nHalf-power (-3 dB) damping from FRF peaks, %s platform motion, "
		    "%.2f-%.0f Hz\n", tl_excitation_name(exc), g.f0, g.f1);
	fprintf(fp, " channel                                 peak [Hz]  zeta_hp   "
		    "nearest mode: f_n   zeta\n");
	for (int c = 0; c < NCH; c++) {
		tl_peak pk[TL_MAX_ROOTS];
		int np = tl_frf_peaks(f, mag + c * npts, npts, pk, TL_MAX_ROOTS);
		if (np == 0)
			fprintf(fp, " %-38s  no peak in the band\n", label[c]);
		for (int k = 0; k < np; k++) {
			int best = -1;
			for (int i = 0; i < a->dmp.nmodes; i++) {
				if (a->dmp.mode[i].kind != TL_ROOT_OSCILLATORY)
					continue;
				if (best < 0 || fabs(a->dmp.mode[i].fd - pk[k].f) <
							fabs(a->dmp.mode[best].fd - pk[k].f))
					best = i;
			}
			fprintf(fp, " %-38s  %9.3f  ", k == 0 ? label[c] : "", pk[k].f);
			if (isnan(pk[k].zeta))
				fprintf(fp, "%7s", "n/r");
			else
				fprintf(fp, "%7.3f", pk[k].zeta);
			if (best >= 0)
				fprintf(fp, "   %4d: %7.3f  %5.3f",
					tl_damped_oscillatory_number(&a->dmp, best), a->dmp.mode[best].fn,
					a->dmp.mode[best].zeta);
			fprintf(fp, "\n");
		}
	}
	fprintf(fp, " (n/r: the response does not fall to peak/sqrt(2) on both sides "
		    "before the next peak)\n");
	free(f);
	free(mag);
}

void
report_shapes(FILE *fp, const tl_model *m, const tl_analysis *a)
{
	const tl_linear *lin = &a->lin;

	fprintf(fp, "\nDamped mode shapes: joint rotation (magnitude, phase in degrees), "
		    "largest = 1\n");
	fprintf(fp, " mode  f_n [Hz] ");
	for (int d = 0; d < lin->n; d++)
		fprintf(fp, " %13s", m->seg[lin->joint_of_dof[d]].joint);
	fprintf(fp, "\n");
	for (int i = 0; i < a->dmp.nmodes; i++) {
		const tl_damped_mode *md = &a->dmp.mode[i];
		char num[16];
		fprintf(fp, " %4s  %8.3f ", mode_number(&a->dmp, i, num), md->fn);
		for (int d = 0; d < lin->n; d++)
			fprintf(fp, "  %5.3f %+6.1f", cabs(md->x[d]), carg(md->x[d]) * RAD2DEG);
		fprintf(fp, "\n");
	}
	fprintf(fp, "\nPoint motion per unit shape (m/rad; x fore-aft, z vertical; magnitude)\n");
	fprintf(fp, " mode ");
	for (int p = 1; p < m->nseg; p++)
		fprintf(fp, " %7s x %7s z", lin->point[p].name, "");
	fprintf(fp, "\n");
	for (int i = 0; i < a->dmp.nmodes; i++) {
		char num[16];
		fprintf(fp, " %4s ", mode_number(&a->dmp, i, num));
		for (int p = 1; p < m->nseg; p++) {
			double complex dx, dz;
			tl_shape_point(lin, a->dmp.mode[i].x, p, &dx, &dz, NULL);
			fprintf(fp, " %9.4f %9.4f", cabs(dx), cabs(dz));
		}
		fprintf(fp, "\n");
	}
}

static const struct {
	tl_sens_param what;
	const char *name, *unit;
} sens_kinds[] = {
	{ TL_SENS_STIFFNESS, "stiffness", "Hz per N m/rad" },
	{ TL_SENS_DAMPING, "damping", "Hz per N m s/rad" },
	{ TL_SENS_MASS, "mass", "Hz per kg" },
	{ TL_SENS_INERTIA, "inertia", "Hz per kg m^2" },
};

void
report_sensitivities(FILE *fp, const tl_model *m, const tl_analysis *a)
{
	const tl_damped *d = &a->dmp;
	int lw = 16;   /* label column: "segment (joint)", widened to the longest label */

	for (int s = 0; s < m->nseg; s++) {
		int n = (int)(strlen(m->seg[s].name) + strlen(m->seg[s].joint)) + 3;
		if (n > lw)
			lw = n;
	}
	fprintf(fp, "\nSensitivities of the damped natural frequencies f_n (first-order "
		    "perturbation)\n");
	for (size_t k = 0; k < sizeof sens_kinds / sizeof sens_kinds[0]; k++) {
		fprintf(fp, " d f_n / d %s [%s], per segment (joint)\n", sens_kinds[k].name,
			sens_kinds[k].unit);
		fprintf(fp, "  %-*s", lw, "segment (joint)");
		for (int i = 0; i < d->nmodes; i++)
			if (d->mode[i].kind == TL_ROOT_OSCILLATORY)
				fprintf(fp, " %9.3fHz", d->mode[i].fn);
		fprintf(fp, "\n");
		for (int s = 0; s < m->nseg; s++) {
			double dfn[TL_MAX_ROOTS];
			char label[2 * TL_NAME_MAX + 4];
			if ((sens_kinds[k].what == TL_SENS_STIFFNESS ||
			     sens_kinds[k].what == TL_SENS_DAMPING) && m->seg[s].locked)
				continue;
			tl_sens_damped(&a->lin, d, sens_kinds[k].what, s, NULL, dfn, NULL);
			snprintf(label, sizeof label, "%s (%s)", m->seg[s].name, m->seg[s].joint);
			fprintf(fp, "  %-*s", lw, label);
			for (int i = 0; i < d->nmodes; i++)
				if (d->mode[i].kind == TL_ROOT_OSCILLATORY)
					fprintf(fp, " %11.3e", dfn[i]);
			fprintf(fp, "\n");
		}
	}
}

void
report_sensitivities_csv(FILE *fp, const tl_model *m, const tl_analysis *a)
{
	const tl_damped *d = &a->dmp;
	double dfu[TL_MAX_DOF];

	fprintf(fp, "mode,frequency_hz,parameter,segment,joint,dfn_dp,dzeta_dp,"
		    "undamped_frequency_hz,dfu_dp\n");
	for (size_t k = 0; k < sizeof sens_kinds / sizeof sens_kinds[0]; k++)
		for (int s = 0; s < m->nseg; s++) {
			double dfn[TL_MAX_ROOTS], dz[TL_MAX_ROOTS];
			tl_sens_damped(&a->lin, d, sens_kinds[k].what, s, NULL, dfn, dz);
			tl_sens_undamped(&a->lin, &a->und, sens_kinds[k].what, s, dfu);
			for (int i = 0, mode = 0; i < d->nmodes; i++) {
				if (d->mode[i].kind != TL_ROOT_OSCILLATORY)
					continue;
				fprintf(fp, "%d,%.10g,%s,%s,%s,%.10g,%.10g,", ++mode, d->mode[i].fn,
					sens_kinds[k].name, m->seg[s].name, m->seg[s].joint, dfn[i],
					dz[i]);
				if (a->match[i] >= 0)
					fprintf(fp, "%.10g,%.10g\n", a->und.f[a->match[i]],
						dfu[a->match[i]]);
				else
					fprintf(fp, ",\n");
			}
		}
}
