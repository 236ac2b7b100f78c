/*
 * test_modal.c - modes against closed forms (one degree of freedom: damped,
 * overdamped, unstable), mass-orthonormality, damped -> undamped as c -> 0,
 * eigen-residuals, MAC, and the analytic sensitivities against central
 * finite differences.
 */
#include "config.h"
#include "check.h"
#include "testmodel.h"
#include "core/analysis.h"

#include <complex.h>

static tl_modal_work w;

static void
test_sdof(void)
{
	tl_model m;
	tl_linear lin;
	tl_undamped u;
	tl_damped d;
	tl_error err;
	double M, K, C, wn, zeta;

	/* underdamped: an upright segment, gravity on */
	tm_init(&m, 9.81);
	tm_add(&m, 800, 6.3, 10, 0.1, 0.4, 10, 0.2, 0.03);
	CHECK(tl_linear_build(&m, TL_GRAVITY_MODEL, &lin, &err) == TL_OK, "%s", err.text);
	M = lin.M[0];
	K = lin.K[0];
	C = lin.C[0];
	wn = sqrt(K / M);
	zeta = C / (2 * sqrt(K * M));
	CHECK(tl_modal_undamped(&lin, &w, &u, &err) == TL_OK, "%s", err.text);
	CHECK_REL("undamped f = sqrt(K/M)/2pi", u.f[0], wn / (2 * M_PI), 1e-13);
	CHECK_REL("mass-normalised phi^2 M = 1", u.phi[0] * u.phi[0] * M, 1, 1e-13);
	CHECK(tl_modal_damped(&lin, &w, &d, &err) == TL_OK, "%s", err.text);
	CHECK(d.nmodes == 1, "nmodes %d", d.nmodes);
	CHECK(d.mode[0].kind == TL_ROOT_OSCILLATORY, "kind %d", d.mode[0].kind);
	CHECK_REL("damped fn = |lambda|/2pi = sqrt(K/M)/2pi", d.mode[0].fn, wn / (2 * M_PI), 1e-12);
	CHECK_REL("zeta = C/(2 sqrt(KM))", d.mode[0].zeta, zeta, 1e-12);
	CHECK_REL("fd = fn sqrt(1 - zeta^2)", d.mode[0].fd,
		  wn * sqrt(1 - zeta * zeta) / (2 * M_PI), 1e-12);
	CHECK(cabs(d.mode[0].x[0] - 1.0) < 1e-15, "shape normalised to 1");

	/* overdamped: zeta = 2 gives two real roots -wn (zeta +- sqrt(zeta^2 - 1)) */
	m.seg[0].c = 2 * 2.0 * sqrt(K * M);
	CHECK(tl_linear_build(&m, TL_GRAVITY_MODEL, &lin, &err) == TL_OK, "%s", err.text);
	CHECK(tl_modal_damped(&lin, &w, &d, &err) == TL_OK, "%s", err.text);
	CHECK(d.nmodes == 2, "overdamped roots %d", d.nmodes);
	CHECK(d.mode[0].kind == TL_ROOT_OVERDAMPED && d.mode[1].kind == TL_ROOT_OVERDAMPED,
	      "kinds %d %d", d.mode[0].kind, d.mode[1].kind);
	CHECK_REL("slow real root", creal(d.mode[0].lambda), -wn * (2 - sqrt(3.0)), 1e-10);
	CHECK_REL("fast real root", creal(d.mode[1].lambda), -wn * (2 + sqrt(3.0)), 1e-10);
	CHECK(tl_damped_count_oscillatory(&d) == 0, "oscillatory count");

	/* unstable: stiffness below the gravity term m g zG */
	m.seg[0].c = 6.3;
	m.seg[0].k = 5;
	CHECK(tl_linear_build(&m, TL_GRAVITY_MODEL, &lin, &err) == TL_OK, "%s", err.text);
	CHECK(lin.K[0] < 0, "K should be negative: %g", lin.K[0]);
	CHECK(tl_modal_undamped(&lin, &w, &u, &err) == TL_OK, "%s", err.text);
	CHECK(u.omega2[0] < 0 && u.f[0] < 0, "divergence mode omega2 %g f %g", u.omega2[0], u.f[0]);
	CHECK(tl_modal_damped(&lin, &w, &d, &err) == TL_OK, "%s", err.text);
	{
		int unstable = 0;
		double lam = (-lin.C[0] + sqrt(lin.C[0] * lin.C[0] - 4 * lin.M[0] * lin.K[0])) /
			     (2 * lin.M[0]);
		for (int i = 0; i < d.nmodes; i++)
			if (d.mode[i].kind == TL_ROOT_UNSTABLE) {
				unstable++;
				CHECK_REL("unstable root", creal(d.mode[i].lambda), lam, 1e-10);
			}
		CHECK(unstable == 1, "unstable roots reported: %d", unstable);
	}
	/* the other real root, (-C - sqrt(C^2 - 4 M K)) / 2M < 0, is the buckling
	 * pair's decaying root (tl_damped_partner), with damping and without
	 * (then the mirror image -sqrt(-K/M) of the growing root) */
	for (int undamped = 0; undamped <= 1; undamped++) {
		int partners = 0, growing = -1;
		double c = undamped ? 0.0 : lin.C[0];
		double neg = (-c - sqrt(c * c - 4 * lin.M[0] * lin.K[0])) / (2 * lin.M[0]);
		m.seg[0].c = undamped ? 0.0 : 6.3;
		CHECK(tl_linear_build(&m, TL_GRAVITY_MODEL, &lin, &err) == TL_OK, "%s", err.text);
		CHECK(tl_modal_damped(&lin, &w, &d, &err) == TL_OK, "%s", err.text);
		for (int i = 0; i < d.nmodes; i++)
			if (d.mode[i].kind == TL_ROOT_UNSTABLE)
				growing = i;
		for (int i = 0; i < d.nmodes; i++) {
			int j = tl_damped_partner(&d, i);
			if (d.mode[i].kind != TL_ROOT_OVERDAMPED) {
				CHECK(j == -1, "c = %g: root %d (kind %d) has a partner", c, i, d.mode[i].kind);
				continue;
			}
			partners++;
			CHECK(j == growing, "c = %g: the decaying root's partner is %d, not the growing %d",
			      c, j, growing);
			CHECK_REL("decaying root of the buckling pair", creal(d.mode[i].lambda), neg, 1e-10);
			if (undamped)
				CHECK_REL("c = 0: the mirror image of the growing root",
					  creal(d.mode[i].lambda), -creal(d.mode[growing].lambda), 1e-10);
		}
		CHECK(partners == 1, "c = %g: %d decaying roots", c, partners);
	}
	/* a stable overdamped pair has no partner: nothing grows */
	m.seg[0].k = 800;
	m.seg[0].c = 2 * 2.0 * sqrt(K * M);
	CHECK(tl_linear_build(&m, TL_GRAVITY_MODEL, &lin, &err) == TL_OK, "%s", err.text);
	CHECK(tl_modal_damped(&lin, &w, &d, &err) == TL_OK, "%s", err.text);
	for (int i = 0; i < d.nmodes; i++)
		CHECK(tl_damped_partner(&d, i) == -1, "overdamped root %d given a partner", i);
}

/* A four-segment torso-like chain with gravity and non-proportional damping. */
static void
chain4(tl_model *m, double cscale)
{
	tm_init(m, 9.80665);
	tm_add(m, 2500, 8 * cscale, 3.6, 0.01, 0.115, -12, 0.06, 0.03);
	tm_add(m, 1400, 5 * cscale, 7.3, 0.028, 0.13, 2, 0.065, 0.03);
	tm_add(m, 600, 2 * cscale, 8.0, 0.035, 0.13, 8, 0.065, 0.05);
	tm_add(m, 250, 1 * cscale, 10.5, 0.06, 0.12, -10, 0.06, 0.045);
}

static void
test_chain_invariants(void)
{
	tl_model m;
	static tl_analysis a;
	tl_error err;
	int n;

	chain4(&m, 1.0);
	CHECK(tl_analysis_run(&m, TL_GRAVITY_MODEL, &a, &err) == TL_OK, "%s", err.text);
	n = a.lin.n;
	/* phi^T M phi = I */
	for (int r = 0; r < n; r++)
		for (int s = 0; s < n; s++) {
			double v = 0;
			for (int i = 0; i < n; i++)
				for (int j = 0; j < n; j++)
					v += a.und.phi[TM_IDX(i, r, n)] * a.lin.M[TM_IDX(i, j, n)] *
					     a.und.phi[TM_IDX(j, s, n)];
			CHECK_ABS("phi^T M phi", v, r == s ? 1.0 : 0.0, 1e-12);
		}
	for (int r = 0; r < n; r++)
		CHECK(tl_undamped_residual(&a.lin, &a.und, r) < 100 * 2.2e-16,
		      "undamped residual %g", tl_undamped_residual(&a.lin, &a.und, r));
	for (int i = 0; i < a.dmp.nmodes; i++)
		CHECK(tl_damped_residual(&a.lin, &a.dmp.mode[i]) < 1e3 * 2.2e-16,
		      "damped residual %g", tl_damped_residual(&a.lin, &a.dmp.mode[i]));
	CHECK(tl_damped_count_oscillatory(&a.dmp) == 4, "oscillatory %d",
	      tl_damped_count_oscillatory(&a.dmp));
	/* MAC of a shape with itself and with a scaled copy */
	{
		double complex s[TL_MAX_DOF];
		for (int i = 0; i < n; i++)
			s[i] = (2.0 - 3.0 * I) * a.dmp.mode[1].x[i];
		CHECK_REL("MAC(x, x)", tl_mac(a.dmp.mode[1].x, a.dmp.mode[1].x, n), 1, 1e-14);
		CHECK_REL("MAC(x, c x)", tl_mac(a.dmp.mode[1].x, s, n), 1, 1e-14);
	}
	/* undamped modes are M-orthogonal, not orthogonal: MAC(phi1, phi2) < 1 */
	{
		double complex p0[TL_MAX_DOF];
		for (int i = 0; i < n; i++)
			p0[i] = a.und.phi[TM_IDX(i, 0, n)];
		CHECK(tl_mac_real(p0, &a.und.phi[TM_IDX(0, 1, n)], n) < 0.9, "MAC distinct");
	}
	/* every damped mode matched to its undamped mode with a high MAC */
	for (int i = 0; i < a.dmp.nmodes; i++)
		CHECK(a.match[i] == i && a.mac[i] > 0.9, "match %d -> %d MAC %g", i, a.match[i],
		      a.mac[i]);
}

static void
test_damped_to_undamped(void)
{
	tl_model m;
	static tl_analysis a;
	tl_error err;

	chain4(&m, 1e-7);
	CHECK(tl_analysis_run(&m, TL_GRAVITY_MODEL, &a, &err) == TL_OK, "%s", err.text);
	for (int i = 0; i < a.dmp.nmodes; i++) {
		CHECK_REL("c -> 0: damped fn -> undamped f", a.dmp.mode[i].fn, a.und.f[i], 1e-9);
		CHECK(a.dmp.mode[i].zeta < 1e-6, "zeta %g", a.dmp.mode[i].zeta);
		CHECK(a.mac[i] > 1 - 1e-9, "c -> 0 MAC %g", a.mac[i]);
	}
}

static void
model_param(tl_model *m, tl_sens_param what, int s, double v)
{
	switch (what) {
	case TL_SENS_STIFFNESS: m->seg[s].k = v; break;
	case TL_SENS_DAMPING: m->seg[s].c = v; break;
	case TL_SENS_MASS: m->seg[s].m = v; break;
	case TL_SENS_INERTIA: m->seg[s].J = v; break;
	}
}

static double
model_get(const tl_model *m, tl_sens_param what, int s)
{
	switch (what) {
	case TL_SENS_STIFFNESS: return m->seg[s].k;
	case TL_SENS_DAMPING: return m->seg[s].c;
	case TL_SENS_MASS: return m->seg[s].m;
	case TL_SENS_INERTIA: return m->seg[s].J;
	}
	return 0;
}

static void
test_sensitivities(void)
{
	static tl_analysis a, ap, am;
	tl_model m, mp, mm;
	tl_error err;
	const tl_sens_param kinds[] = { TL_SENS_STIFFNESS, TL_SENS_DAMPING, TL_SENS_MASS,
					TL_SENS_INERTIA };
	const char *names[] = { "k", "c", "m", "J" };

	chain4(&m, 1.0);
	CHECK(tl_analysis_run(&m, TL_GRAVITY_MODEL, &a, &err) == TL_OK, "%s", err.text);
	for (size_t kk = 0; kk < 4; kk++)
		for (int s = 0; s < m.nseg; s++) {
			double dfn[TL_MAX_ROOTS], dz[TL_MAX_ROOTS], dfu[TL_MAX_DOF];
			double p = model_get(&m, kinds[kk], s), h = 1e-5 * p;
			char what[64];

			tl_sens_damped(&a.lin, &a.dmp, kinds[kk], s, NULL, dfn, dz);
			tl_sens_undamped(&a.lin, &a.und, kinds[kk], s, dfu);
			mp = m;
			mm = m;
			model_param(&mp, kinds[kk], s, p + h);
			model_param(&mm, kinds[kk], s, p - h);
			tl_analysis_run(&mp, TL_GRAVITY_MODEL, &ap, &err);
			tl_analysis_run(&mm, TL_GRAVITY_MODEL, &am, &err);
			for (int i = 0; i < a.dmp.nmodes; i++) {
				double fd_fn = (ap.dmp.mode[i].fn - am.dmp.mode[i].fn) / (2 * h);
				double fd_z = (ap.dmp.mode[i].zeta - am.dmp.mode[i].zeta) / (2 * h);
				double fd_fu = (ap.und.f[i] - am.und.f[i]) / (2 * h);
				double scale_f = a.dmp.mode[i].fn / p, scale_z = 1.0 / p;
				snprintf(what, sizeof what, "dfn/d%s seg %d mode %d", names[kk], s, i);
				CHECK_ABS(what, dfn[i], fd_fn, 1e-6 * scale_f);
				snprintf(what, sizeof what, "dzeta/d%s seg %d mode %d", names[kk], s, i);
				CHECK_ABS(what, dz[i], fd_z, 1e-6 * scale_z);
				snprintf(what, sizeof what, "dfu/d%s seg %d mode %d", names[kk], s, i);
				CHECK_ABS(what, dfu[i], fd_fu, 1e-6 * scale_f);
			}
		}
}

/*
 * A buckling mode (omega^2 < 0, reported as f = -sqrt(-omega^2)/2pi): one
 * upright segment whose spring is softer than its gravity term m g h, so
 * omega^2 = (k - m g h)/J_pivot; d f/d k by the closed form
 * f = -sqrt((m g h - k)/J_pivot)/(2 pi)  =>  df/dk = 1/(4 pi J_pivot sqrt(-omega^2)) > 0
 * (a stiffer spring brings the divergence rate towards zero).
 */
static void
test_buckling_sensitivity(void)
{
	tl_model m;
	tl_linear lin;
	tl_undamped u;
	tl_error err;
	const double mass = 6.5, J = 0.09, h = 0.35, k = 12.0, g = 9.81;
	double Jp = J + mass * h * h, w2 = (k - mass * g * h) / Jp, dfdk, want;

	tm_init(&m, g);
	tm_add(&m, k, 0.8, mass, J, 0.7, 0, h, 0);
	CHECK(tl_linear_build(&m, TL_GRAVITY_MODEL, &lin, &err) == TL_OK, "%s", err.text);
	CHECK(tl_modal_undamped(&lin, &w, &u, &err) == TL_OK, "%s", err.text);
	CHECK_REL("buckling omega^2", u.omega2[0], w2, 1e-12);
	CHECK_REL("buckling f", u.f[0], -sqrt(-w2) / (2 * M_PI), 1e-12);
	tl_sens_undamped(&lin, &u, TL_SENS_STIFFNESS, 0, &dfdk);
	want = 1.0 / (4 * M_PI * Jp * sqrt(-w2));
	CHECK_REL("buckling df/dk", dfdk, want, 1e-10);
}

int
main(void)
{
	test_sdof();
	test_chain_invariants();
	test_damped_to_undamped();
	test_sensitivities();
	test_buckling_sensitivity();
	return check_done("test_modal");
}
