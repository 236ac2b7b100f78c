/*
 * modal.c - undamped (dsygv) and damped (dgeev on the 2n first-order form)
 * modes, MAC, and eigenvalue sensitivities.  Equations in modal.h.
 * Matrices are column-major; LAPACKE's *_work entry points are used with
 * the caller's workspace so nothing is allocated per recompute.
 */
#include "config.h"
#include "modal.h"

#include <lapacke.h>
#include <math.h>
#include <string.h>

#define IDX(i, j, n) ((size_t)(j) * (size_t)(n) + (size_t)(i))

/* Roots with |lambda| below this fraction of the largest are "zero" (mechanisms). */
#define TL_ZERO_ROOT_REL 1e-9
/* Re(lambda) above this fraction of |lambda| counts as unstable (roundoff guard). */
#define TL_UNSTABLE_REL 1e-12

const char *
tl_root_kind_name(tl_root_kind kind)
{
	switch (kind) {
	case TL_ROOT_OSCILLATORY: return "oscillatory";
	case TL_ROOT_OVERDAMPED:  return "overdamped";
	case TL_ROOT_ZERO:        return "zero";
	case TL_ROOT_UNSTABLE:    return "unstable";
	}
	return "?";
}

tl_status
tl_modal_undamped(const tl_linear *lin, tl_modal_work *w, tl_undamped *out, tl_error *err)
{
	int n = lin->n;
	lapack_int info;

	out->n = n;
	memcpy(out->phi, lin->K, sizeof(double) * (size_t)(n * n));
	memcpy(w->Ma, lin->M, sizeof(double) * (size_t)(n * n));
	/* K phi = w2 M phi; on exit phi holds M-orthonormal eigenvectors, Ma its Cholesky factor */
	info = LAPACKE_dsygv_work(LAPACK_COL_MAJOR, 1, 'V', 'U', n, out->phi, n, w->Ma, n,
				  out->omega2, w->work, (lapack_int)(sizeof w->work / sizeof w->work[0]));
	if (info > n)
		return tl_error_set(err, TL_ERR_NOT_PD,
				    "mass matrix not positive definite (leading minor %d)",
				    (int)(info - n));
	if (info != 0)
		return tl_error_set(err, TL_ERR_LAPACK, "dsygv failed (info %d)", (int)info);
	for (int r = 0; r < n; r++) {
		double w2 = out->omega2[r];
		out->f[r] = w2 >= 0 ? sqrt(w2) / (2 * M_PI) : -sqrt(-w2) / (2 * M_PI);
		/* sign convention: largest component of each mode positive */
		int big = 0;
		for (int i = 1; i < n; i++)
			if (fabs(out->phi[IDX(i, r, n)]) > fabs(out->phi[IDX(big, r, n)]))
				big = i;
		if (out->phi[IDX(big, r, n)] < 0)
			for (int i = 0; i < n; i++)
				out->phi[IDX(i, r, n)] = -out->phi[IDX(i, r, n)];
	}
	return TL_OK;
}

/* Scale x so its largest component is real and 1. */
static void
normalise_shape(double complex *x, int n)
{
	int big = 0;
	double complex s;

	for (int i = 1; i < n; i++)
		if (cabs(x[i]) > cabs(x[big]))
			big = i;
	if (cabs(x[big]) == 0.0)
		return;
	s = 1.0 / x[big];
	for (int i = 0; i < n; i++)
		x[i] *= s;
	x[big] = 1.0;
}

static int
cmp_modes(const tl_damped_mode *a, const tl_damped_mode *b)
{
	double fa = cabs(a->lambda), fb = cabs(b->lambda);
	if (fa != fb)
		return fa < fb ? -1 : 1;
	return creal(a->lambda) > creal(b->lambda) ? -1 : creal(a->lambda) < creal(b->lambda);
}

tl_status
tl_modal_damped(const tl_linear *lin, tl_modal_work *w, tl_damped *out, tl_error *err)
{
	int n = lin->n, N = 2 * n;
	lapack_int info;
	double biggest = 0.0;

	out->n = n;
	out->nmodes = 0;
	/* L = chol(M); B = M^-1 [K C] */
	memcpy(w->L, lin->M, sizeof(double) * (size_t)(n * n));
	info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', n, w->L, n);
	if (info > 0)
		return tl_error_set(err, TL_ERR_NOT_PD,
				    "mass matrix not positive definite (leading minor %d)", (int)info);
	if (info < 0)
		return tl_error_set(err, TL_ERR_LAPACK, "dpotrf failed (info %d)", (int)info);
	memcpy(w->B, lin->K, sizeof(double) * (size_t)(n * n));
	memcpy(w->B + n * n, lin->C, sizeof(double) * (size_t)(n * n));
	info = LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'L', n, 2 * n, w->L, n, w->B, n);
	if (info != 0)
		return tl_error_set(err, TL_ERR_LAPACK, "dpotrs failed (info %d)", (int)info);
	/* A = [0 I; -M^-1 K  -M^-1 C] (2n x 2n) */
	memset(w->A, 0, sizeof(double) * (size_t)(N * N));
	for (int j = 0; j < n; j++) {
		w->A[IDX(j, n + j, N)] = 1.0;
		for (int i = 0; i < n; i++) {
			w->A[IDX(n + i, j, N)] = -w->B[IDX(i, j, n)];
			w->A[IDX(n + i, n + j, N)] = -w->B[n * n + IDX(i, j, n)];
		}
	}
	info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'V', N, w->A, N, w->wr, w->wi, NULL, 1,
				  w->VR, N, w->work, (lapack_int)(sizeof w->work / sizeof w->work[0]));
	if (info != 0)
		return tl_error_set(err, TL_ERR_LAPACK, "dgeev failed to converge (info %d)",
				    (int)info);
	for (int k = 0; k < N; k++) {
		double a = hypot(w->wr[k], w->wi[k]);
		if (a > biggest)
			biggest = a;
	}
	for (int k = 0; k < N; k++) {
		tl_damped_mode *md;
		double complex lam = w->wr[k] + I * w->wi[k];
		double a = cabs(lam);

		if (w->wi[k] < 0)
			continue;	/* the conjugate of the previous root */
		md = &out->mode[out->nmodes++];
		md->lambda = lam;
		md->complex_pair = w->wi[k] > 0;
		for (int i = 0; i < n; i++) {
			double re = w->VR[IDX(i, k, N)];
			double im = md->complex_pair ? w->VR[IDX(i, k + 1, N)] : 0.0;
			md->x[i] = re + I * im;
		}
		normalise_shape(md->x, n);
		md->fn = a / (2 * M_PI);
		md->fd = fabs(w->wi[k]) / (2 * M_PI);
		md->zeta = a > 0 ? -w->wr[k] / a : 0.0;
		if (a <= TL_ZERO_ROOT_REL * biggest)
			md->kind = TL_ROOT_ZERO;
		else if (w->wr[k] > TL_UNSTABLE_REL * a)
			md->kind = TL_ROOT_UNSTABLE;
		else if (md->complex_pair)
			md->kind = TL_ROOT_OSCILLATORY;
		else
			md->kind = TL_ROOT_OVERDAMPED;
		if (md->complex_pair)
			k++;
	}
	/* insertion sort by |lambda| (at most 32 entries) */
	for (int i = 1; i < out->nmodes; i++) {
		tl_damped_mode tmp = out->mode[i];
		int j = i - 1;
		while (j >= 0 && cmp_modes(&out->mode[j], &tmp) > 0) {
			out->mode[j + 1] = out->mode[j];
			j--;
		}
		out->mode[j + 1] = tmp;
	}
	return TL_OK;
}

int
tl_damped_count_oscillatory(const tl_damped *d)
{
	int c = 0;

	for (int i = 0; i < d->nmodes; i++)
		c += d->mode[i].kind == TL_ROOT_OSCILLATORY;
	return c;
}

int
tl_damped_partner(const tl_damped *d, int i)
{
	int best = -1;
	double best_mac = TL_PARTNER_MAC;

	if (i < 0 || i >= d->nmodes || d->mode[i].kind != TL_ROOT_OVERDAMPED)
		return -1;
	for (int j = 0; j < d->nmodes; j++) {
		double mac;
		if (d->mode[j].kind != TL_ROOT_UNSTABLE || d->mode[j].complex_pair)
			continue;
		mac = tl_mac(d->mode[i].x, d->mode[j].x, d->n);
		if (mac >= best_mac) {
			best_mac = mac;
			best = j;
		}
	}
	return best;
}

int
tl_damped_oscillatory_number(const tl_damped *d, int i)
{
	int k = 0;

	if (i < 0 || i >= d->nmodes || d->mode[i].kind != TL_ROOT_OSCILLATORY)
		return 0;
	for (int j = 0; j <= i; j++)
		k += d->mode[j].kind == TL_ROOT_OSCILLATORY;
	return k;
}

double
tl_mac(const double complex *a, const double complex *b, int n)
{
	double complex ab = 0;
	double aa = 0, bb = 0;

	for (int i = 0; i < n; i++) {
		ab += conj(a[i]) * b[i];
		aa += creal(conj(a[i]) * a[i]);
		bb += creal(conj(b[i]) * b[i]);
	}
	if (aa == 0 || bb == 0)
		return 0.0;
	return creal(ab * conj(ab)) / (aa * bb);
}

double
tl_mac_real(const double complex *a, const double *b, int n)
{
	double complex bc[TL_MAX_ROOTS];

	for (int i = 0; i < n; i++)
		bc[i] = b[i];
	return tl_mac(a, bc, n);
}

void
tl_modal_match(const tl_damped *d, const tl_undamped *u, int *match, double *mac)
{
	double table[TL_MAX_ROOTS][TL_MAX_DOF];
	int used_d[TL_MAX_ROOTS] = { 0 }, used_u[TL_MAX_DOF] = { 0 };
	int n = u->n;

	for (int i = 0; i < d->nmodes; i++) {
		match[i] = -1;
		if (mac)
			mac[i] = 0.0;
		for (int r = 0; r < n; r++)
			table[i][r] = tl_mac_real(d->mode[i].x, &u->phi[IDX(0, r, n)], n);
	}
	for (;;) {
		int bi = -1, br = -1;
		double best = -1.0;
		for (int i = 0; i < d->nmodes; i++) {
			if (used_d[i] || d->mode[i].kind == TL_ROOT_OVERDAMPED ||
			    d->mode[i].kind == TL_ROOT_ZERO)
				continue;
			for (int r = 0; r < n; r++)
				if (!used_u[r] && table[i][r] > best) {
					best = table[i][r];
					bi = i;
					br = r;
				}
		}
		if (bi < 0)
			break;
		used_d[bi] = used_u[br] = 1;
		match[bi] = br;
		if (mac)
			mac[bi] = best;
	}
}

void
tl_shape_point(const tl_linear *lin, const double complex *x, int p, double complex *dx,
	       double complex *dz, double complex *dth)
{
	const tl_point *pt = &lin->point[p];
	double complex sx = 0, sz = 0, st = 0;

	for (int d = 0; d < lin->n; d++) {
		sx += pt->Gx[d] * x[d];
		sz += pt->Gz[d] * x[d];
		st += pt->Gth[d] * x[d];
	}
	if (dx)
		*dx = sx;
	if (dz)
		*dz = sz;
	if (dth)
		*dth = st;
}

/* Derivative matrices of M, C, K with respect to one parameter (n x n). */
static void
param_derivatives(const tl_linear *lin, tl_sens_param what, int s, double *dM, double *dC,
		  double *dK)
{
	int n = lin->n;
	int d = (s >= 0 && s < lin->nseg) ? lin->dof_of_joint[s] : -1;

	memset(dM, 0, sizeof(double) * (size_t)(n * n));
	memset(dC, 0, sizeof(double) * (size_t)(n * n));
	memset(dK, 0, sizeof(double) * (size_t)(n * n));
	if (s < 0 || s >= lin->nseg)
		return;
	switch (what) {
	case TL_SENS_STIFFNESS:
		if (d >= 0)
			dK[IDX(d, d, n)] = 1.0;
		break;
	case TL_SENS_DAMPING:
		if (d >= 0)
			dC[IDX(d, d, n)] = 1.0;
		break;
	case TL_SENS_MASS:
		tl_linear_dmass(lin, s, dM, dK);
		break;
	case TL_SENS_INERTIA:
		tl_linear_dinertia(lin, s, dM);
		break;
	}
}

void
tl_sens_undamped(const tl_linear *lin, const tl_undamped *u, tl_sens_param what, int s,
		 double *dfdp)
{
	double dM[TL_MAX_DOF * TL_MAX_DOF], dC[TL_MAX_DOF * TL_MAX_DOF],
		dK[TL_MAX_DOF * TL_MAX_DOF];
	int n = lin->n;

	param_derivatives(lin, what, s, dM, dC, dK);
	for (int r = 0; r < n; r++) {
		const double *phi = &u->phi[IDX(0, r, n)];
		double dw2 = 0.0;
		for (int j = 0; j < n; j++)
			for (int i = 0; i < n; i++)
				dw2 += phi[i] * (dK[IDX(i, j, n)] - u->omega2[r] * dM[IDX(i, j, n)]) *
				       phi[j];
		/*
		 * f = sqrt(w2)/2pi  =>  df = dw2 / (8 pi^2 f); a buckling mode's
		 * f = -sqrt(-w2)/2pi  =>  df = dw2 / (8 pi^2 |f|): both dw2/(8 pi^2 |f|)
		 */
		dfdp[r] = u->f[r] != 0.0 ? dw2 / (8 * M_PI * M_PI * fabs(u->f[r])) : 0.0;
	}
}

void
tl_sens_damped(const tl_linear *lin, const tl_damped *d, tl_sens_param what, int s,
	       double complex *dlambda, double *dfn, double *dzeta)
{
	double dM[TL_MAX_DOF * TL_MAX_DOF], dC[TL_MAX_DOF * TL_MAX_DOF],
		dK[TL_MAX_DOF * TL_MAX_DOF];
	int n = lin->n;

	param_derivatives(lin, what, s, dM, dC, dK);
	for (int r = 0; r < d->nmodes; r++) {
		const double complex *x = d->mode[r].x;
		double complex l = d->mode[r].lambda, num = 0, den = 0, dl;
		double a = cabs(l), da;
		for (int j = 0; j < n; j++)
			for (int i = 0; i < n; i++) {
				num += x[i] * (l * l * dM[IDX(i, j, n)] + l * dC[IDX(i, j, n)] +
					       dK[IDX(i, j, n)]) * x[j];
				den += x[i] * (2 * l * lin->M[IDX(i, j, n)] + lin->C[IDX(i, j, n)]) *
				       x[j];
			}
		dl = den != 0 ? -num / den : 0;
		da = a > 0 ? creal(conj(l) * dl) / a : 0;
		if (dlambda)
			dlambda[r] = dl;
		if (dfn)
			dfn[r] = da / (2 * M_PI);
		if (dzeta)
			/* zeta = -Re l / |l|  =>  dzeta = -(Re dl |l| - Re l d|l|) / |l|^2 */
			dzeta[r] = a > 0 ? -(creal(dl) * a - creal(l) * da) / (a * a) : 0;
	}
}

static double
frob(const double *A, int n)
{
	double s = 0;

	for (int k = 0; k < n * n; k++)
		s += A[k] * A[k];
	return sqrt(s);
}

double
tl_undamped_residual(const tl_linear *lin, const tl_undamped *u, int r)
{
	int n = lin->n;
	const double *phi = &u->phi[IDX(0, r, n)];
	double w2 = u->omega2[r], res = 0, nphi = 0;

	for (int i = 0; i < n; i++) {
		double v = 0;
		for (int j = 0; j < n; j++)
			v += (lin->K[IDX(i, j, n)] - w2 * lin->M[IDX(i, j, n)]) * phi[j];
		res += v * v;
		nphi += phi[i] * phi[i];
	}
	/* an exact pair (a mechanism: K = 0, w2 = 0, so the scale is 0 too) */
	if (res == 0.0)
		return 0.0;
	return sqrt(res) / ((frob(lin->K, n) + fabs(w2) * frob(lin->M, n)) * sqrt(nphi));
}

double
tl_damped_residual(const tl_linear *lin, const tl_damped_mode *mode)
{
	int n = lin->n;
	double complex l = mode->lambda;
	double res = 0, nx = 0, a = cabs(l);

	for (int i = 0; i < n; i++) {
		double complex v = 0;
		for (int j = 0; j < n; j++)
			v += (l * l * lin->M[IDX(i, j, n)] + l * lin->C[IDX(i, j, n)] +
			      lin->K[IDX(i, j, n)]) * mode->x[j];
		res += creal(conj(v) * v);
		nx += creal(conj(mode->x[i]) * mode->x[i]);
	}
	if (res == 0.0)	/* exact, as a mechanism's zero root on K = C = 0 */
		return 0.0;
	return sqrt(res) /
	       ((a * a * frob(lin->M, n) + a * frob(lin->C, n) + frob(lin->K, n)) * sqrt(nx));
}
