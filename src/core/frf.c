/*
 * frf.c - apparent mass and transmissibility of the linear chain (frf.h),
 * and half-power damping estimates at FRF peaks.
 */
#include "config.h"
#include "frf.h"

#include <lapacke.h>
#include <math.h>
#include <string.h>

const char *
tl_excitation_name(tl_excitation exc)
{
	return exc == TL_EXCITE_X ? "fore-aft" : "vertical";
}

#define IDX(i, j, n) ((size_t)(j) * (size_t)(n) + (size_t)(i))

/*
 * Below this reciprocal condition number of the eigenvector matrix V the
 * modal form is not used (rounding would be amplified by 1/rcond).
 */
#define TL_FRF_MODAL_MIN_RCOND 1e-6

/*
 * re + i im, exactly (an infinite or NaN part stays in its place, which
 * re + I * im does not promise).  C11's CMPLX; glibc's <complex.h> defines
 * it only for gcc 4.7 and later, so clang (which says it is gcc 4.2) has
 * none and the call would link against nothing.  C11 6.2.5p13: a double
 * complex is laid out as double[2], real part first.
 */
static inline double complex
frf_cmplx(double re, double im)
{
	union {
		double complex z;
		double part[2];
	} u;

	u.part[0] = re;
	u.part[1] = im;
	return u.z;
}

static void fill_value(const tl_linear *lin, tl_excitation exc, const double complex *qdd,
		       double f_hz, tl_frf_value *out);

int
tl_frf_grid_count(const tl_frf_grid *g)
{
	double span;

	if (!(g->f0 > 0) || !(g->df > 0) || !(g->f1 >= g->f0) || !isfinite(g->f1))
		return 0;
	span = (g->f1 - g->f0) / g->df;
	if (span > 1e7)
		return 0;
	return (int)floor(span + 1e-3) + 1;
}

double
tl_frf_grid_at(const tl_frf_grid *g, int i)
{
	return g->f0 + i * g->df;
}

tl_status
tl_frf_eval(const tl_linear *lin, tl_excitation exc, double f_hz, tl_frf_work *w,
	    tl_frf_value *out, tl_error *err)
{
	int n = lin->n;
	double om = 2 * M_PI * f_hz, om2 = om * om;
	const double *b = exc == TL_EXCITE_X ? lin->bx : lin->bz;
	lapack_int info;

	for (int j = 0; j < n; j++)
		for (int i = 0; i < n; i++)
			w->D[IDX(i, j, n)] = lin->K[IDX(i, j, n)] - om2 * lin->M[IDX(i, j, n)] +
					     I * om * lin->C[IDX(i, j, n)];
	/* q''/a = w^2 D^-1 b */
	for (int i = 0; i < n; i++)
		w->q[i] = om2 * b[i];
	info = LAPACKE_zgesv_work(LAPACK_COL_MAJOR, n, 1, (lapack_complex_double *)w->D, n,
				  w->ipiv, (lapack_complex_double *)w->q, n);
	if (info > 0)
		return tl_error_set(err, TL_ERR_SINGULAR,
				    "dynamic stiffness singular at %g Hz (undamped resonance)", f_hz);
	if (info < 0)
		return tl_error_set(err, TL_ERR_LAPACK, "zgesv failed (info %d)", (int)info);
	fill_value(lin, exc, w->q, f_hz, out);
	return TL_OK;
}

tl_status
tl_frf_modal_prepare(const tl_linear *lin, const tl_damped *d, tl_excitation exc,
		     tl_frf_modal *fm, tl_error *err)
{
	int n = lin->n, N = 2 * n, k = 0;
	double complex V[4 * TL_MAX_DOF * TL_MAX_DOF], g[2 * TL_MAX_DOF];
	double Lc[TL_MAX_DOF * TL_MAX_DOF], Minvb[TL_MAX_DOF];
	const double *b = exc == TL_EXCITE_X ? lin->bx : lin->bz;
	lapack_int ipiv[2 * TL_MAX_DOF], info;
	double vnorm = 0, rcond = 0, rwork[4 * TL_MAX_DOF];
	double complex cwork[4 * TL_MAX_DOF];

	fm->n = n;
	fm->nroots = N;
	fm->exc = exc;
	fm->valid = 0;
	/* every root: pairs contribute lambda and its conjugate */
	for (int i = 0; i < d->nmodes && k < N; i++) {
		const tl_damped_mode *md = &d->mode[i];
		for (int c = 0; c < (md->complex_pair ? 2 : 1) && k < N; c++, k++) {
			double complex l = c ? conj(md->lambda) : md->lambda;
			fm->lambda[k] = l;
			for (int r = 0; r < n; r++) {
				double complex x = c ? conj(md->x[r]) : md->x[r];
				V[IDX(r, k, N)] = x;
				V[IDX(n + r, k, N)] = l * x;
			}
		}
	}
	if (k != N)
		return tl_error_set(err, TL_ERR_INVALID, "modal FRF: %d roots for %d states", k, N);
	/* 1-norm of V, for its condition number */
	for (int j = 0; j < N; j++) {
		double col = 0;
		for (int r = 0; r < N; r++)
			col += cabs(V[IDX(r, j, N)]);
		if (col > vnorm)
			vnorm = col;
	}
	/* B = [0; -M^-1 b] */
	memcpy(Lc, lin->M, sizeof(double) * (size_t)(n * n));
	memcpy(Minvb, b, sizeof(double) * (size_t)n);
	info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', n, Lc, n);
	if (info == 0)
		info = LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'L', n, 1, Lc, n, Minvb, n);
	if (info != 0)
		return tl_error_set(err, TL_ERR_NOT_PD, "mass matrix not positive definite");
	for (int r = 0; r < n; r++) {
		g[r] = 0;
		g[n + r] = -Minvb[r];
	}
	info = LAPACKE_zgetrf_work(LAPACK_COL_MAJOR, N, N, (lapack_complex_double *)V, N, ipiv);
	if (info != 0)
		return TL_OK;	/* singular V (defective root): valid stays 0 */
	info = LAPACKE_zgecon_work(LAPACK_COL_MAJOR, '1', N, (lapack_complex_double *)V, N, vnorm,
				   &rcond, (lapack_complex_double *)cwork, rwork);
	if (info != 0 || !(rcond > TL_FRF_MODAL_MIN_RCOND))
		return TL_OK;	/* nearly defective: the direct solve is safer */
	LAPACKE_zgetrs_work(LAPACK_COL_MAJOR, 'N', N, 1, (const lapack_complex_double *)V, N, ipiv,
			    (lapack_complex_double *)g, N);
	/* V now holds its LU factors: take x_k from the modes again */
	k = 0;
	for (int i = 0; i < d->nmodes && k < N; i++) {
		const tl_damped_mode *md = &d->mode[i];
		for (int c = 0; c < (md->complex_pair ? 2 : 1) && k < N; c++, k++)
			for (int r = 0; r < n; r++) {
				double complex xg = (c ? conj(md->x[r]) : md->x[r]) * g[k];
				fm->xgre[r][k] = creal(xg);
				fm->xgim[r][k] = cimag(xg);
			}
	}
	for (k = 0; k < N; k++) {
		fm->lre[k] = creal(fm->lambda[k]);
		fm->lim[k] = cimag(fm->lambda[k]);
	}
	fm->valid = 1;
	return TL_OK;
}

void
tl_frf_modal_qdd(const tl_frf_modal *fm, double f_hz, double complex *qdd)
{
	double om = 2 * M_PI * f_hz;
	int n = fm->n;
	double re[TL_MAX_DOF], im[TL_MAX_DOF];

	/*
	 * Written in real arithmetic: C99 complex multiply and divide guard
	 * against overflow and NaN (calls to __muldc3/__divdc3) at a cost that
	 * dominated this loop; the values here are finite and well scaled.
	 */
	double hr[2 * TL_MAX_DOF], hi[2 * TL_MAX_DOF];
	int N = fm->nroots;

	/* h_k = -w^2 / (i w - lambda_k), all roots first (independent divisions) */
	for (int k = 0; k < N; k++) {
		double dr = -fm->lre[k], di = om - fm->lim[k];
		double s = -om * om / (dr * dr + di * di);
		hr[k] = s * dr;
		hi[k] = -s * di;
	}
	for (int r = 0; r < n; r++) {
		const double *xr = fm->xgre[r], *xi = fm->xgim[r];
		double sr = 0, si = 0;
		for (int k = 0; k < N; k++) {
			sr += xr[k] * hr[k] - xi[k] * hi[k];
			si += xr[k] * hi[k] + xi[k] * hr[k];
		}
		re[r] = sr;
		im[r] = si;
	}
	for (int r = 0; r < n; r++)
		qdd[r] = frf_cmplx(re[r], im[r]);
}

double complex
tl_frf_channel_from_qdd(const tl_linear *lin, tl_excitation exc, const double complex *qdd,
			tl_frf_channel ch)
{
	double complex s = 0;
	const tl_point *pt = &lin->point[ch.point];

	switch (ch.kind) {
	case TL_CH_MASS_X:
		for (int i = 0; i < lin->n; i++)
			s += lin->bx[i] * qdd[i];
		return s + (exc == TL_EXCITE_X ? lin->mass : 0.0);
	case TL_CH_MASS_Z:
		for (int i = 0; i < lin->n; i++)
			s += lin->bz[i] * qdd[i];
		return s + (exc == TL_EXCITE_Z ? lin->mass : 0.0);
	case TL_CH_POINT_X:
		for (int i = 0; i < lin->n; i++)
			s += pt->Gx[i] * qdd[i];
		return s + (exc == TL_EXCITE_X ? 1.0 : 0.0);
	case TL_CH_POINT_Z:
		for (int i = 0; i < lin->n; i++)
			s += pt->Gz[i] * qdd[i];
		return s + (exc == TL_EXCITE_Z ? 1.0 : 0.0);
	case TL_CH_PITCH:
		for (int i = 0; i < lin->n; i++)
			s += pt->Gth[i] * qdd[i];
		return s;
	}
	return 0;
}

double complex
tl_frf_channel_value(const tl_frf_value *v, tl_frf_channel ch)
{
	switch (ch.kind) {
	case TL_CH_MASS_X: return v->mass_x;
	case TL_CH_MASS_Z: return v->mass_z;
	case TL_CH_POINT_X: return v->tx[ch.point];
	case TL_CH_POINT_Z: return v->tz[ch.point];
	case TL_CH_PITCH: return v->tth[ch.point];
	}
	return 0;
}

/* Fill every channel of out from q''/a. */
static void
fill_value(const tl_linear *lin, tl_excitation exc, const double complex *qdd, double f_hz,
	   tl_frf_value *out)
{
	tl_frf_channel ch = { TL_CH_MASS_X, 0 };

	out->f = f_hz;
	out->mass_x = tl_frf_channel_from_qdd(lin, exc, qdd, ch);
	ch.kind = TL_CH_MASS_Z;
	out->mass_z = tl_frf_channel_from_qdd(lin, exc, qdd, ch);
	for (int p = 0; p < lin->npoints; p++) {
		ch.point = p;
		ch.kind = TL_CH_POINT_X;
		out->tx[p] = tl_frf_channel_from_qdd(lin, exc, qdd, ch);
		ch.kind = TL_CH_POINT_Z;
		out->tz[p] = tl_frf_channel_from_qdd(lin, exc, qdd, ch);
		ch.kind = TL_CH_PITCH;
		out->tth[p] = tl_frf_channel_from_qdd(lin, exc, qdd, ch);
	}
}

void
tl_frf_modal_eval(const tl_frf_modal *fm, const tl_linear *lin, double f_hz, tl_frf_value *out)
{
	double complex qdd[TL_MAX_DOF];

	tl_frf_modal_qdd(fm, f_hz, qdd);
	fill_value(lin, fm->exc, qdd, f_hz, out);
}

/* Row vector of a channel in q''/a, and its direct (rigid-body) term. */
static double
channel_row(const tl_linear *lin, tl_excitation exc, tl_frf_channel ch, const double **row)
{
	const tl_point *pt = &lin->point[ch.point];

	switch (ch.kind) {
	case TL_CH_MASS_X: *row = lin->bx; return exc == TL_EXCITE_X ? lin->mass : 0.0;
	case TL_CH_MASS_Z: *row = lin->bz; return exc == TL_EXCITE_Z ? lin->mass : 0.0;
	case TL_CH_POINT_X: *row = pt->Gx; return exc == TL_EXCITE_X ? 1.0 : 0.0;
	case TL_CH_POINT_Z: *row = pt->Gz; return exc == TL_EXCITE_Z ? 1.0 : 0.0;
	case TL_CH_PITCH: *row = pt->Gth; return 0.0;
	}
	*row = lin->bx;
	return 0.0;
}

tl_status
tl_frf_sweep(const tl_linear *lin, const tl_damped *d, tl_excitation exc,
	     const tl_frf_grid *grid, const tl_frf_channel *ch, int nch, double complex *out,
	     tl_error *err)
{
	enum { MAXCH = 3 * TL_MAX_POINTS + 2, BLOCK = 16 };
	int npts = tl_frf_grid_count(grid);
	tl_frf_modal fm;
	tl_status st;
	/*
	 * Residues of BLOCK channels at a time: all MAXCH at once would be
	 * 2 MAXCH 2n doubles (800 kB at 64 segments) on the stack; the plotted
	 * few channels fit in one block and the pole terms cost O(roots) per
	 * frequency and block.
	 */
	double rre[BLOCK][2 * TL_MAX_DOF], rim[BLOCK][2 * TL_MAX_DOF], direct[BLOCK];

	if (npts == 0)
		return tl_error_set(err, TL_ERR_RANGE, "invalid frequency grid");
	if (nch < 1 || nch > MAXCH)
		return tl_error_set(err, TL_ERR_RANGE, "%d channels (1 to %d allowed)", nch, MAXCH);
	st = tl_frf_modal_prepare(lin, d, exc, &fm, err);
	if (st != TL_OK)
		return st;
	if (!fm.valid) {
		tl_frf_work w;
		tl_frf_value v;
		for (int i = 0; i < npts; i++) {
			st = tl_frf_eval(lin, exc, tl_frf_grid_at(grid, i), &w, &v, err);
			if (st != TL_OK)
				return st;
			for (int c = 0; c < nch; c++)
				out[c * npts + i] = tl_frf_channel_value(&v, ch[c]);
		}
		return TL_OK;
	}
	for (int c0 = 0; c0 < nch; c0 += BLOCK) {
		int nb = nch - c0 < BLOCK ? nch - c0 : BLOCK;
		/* residues R_ck = sum_r G_c[r] x_k[r] g_k */
		for (int b = 0; b < nb; b++) {
			const double *row;
			direct[b] = channel_row(lin, exc, ch[c0 + b], &row);
			for (int k = 0; k < fm.nroots; k++) {
				double sr = 0, si = 0;
				for (int r = 0; r < fm.n; r++) {
					sr += row[r] * fm.xgre[r][k];
					si += row[r] * fm.xgim[r][k];
				}
				rre[b][k] = sr;
				rim[b][k] = si;
			}
		}
		for (int i = 0; i < npts; i++) {
			double om = 2 * M_PI * tl_frf_grid_at(grid, i);
			double hr[2 * TL_MAX_DOF], hi[2 * TL_MAX_DOF];
			for (int k = 0; k < fm.nroots; k++) {
				double dr = -fm.lre[k], di = om - fm.lim[k];
				double s = -om * om / (dr * dr + di * di);
				hr[k] = s * dr;
				hi[k] = -s * di;
			}
			for (int b = 0; b < nb; b++) {
				double sr = direct[b], si = 0;
				for (int k = 0; k < fm.nroots; k++) {
					sr += rre[b][k] * hr[k] - rim[b][k] * hi[k];
					si += rre[b][k] * hi[k] + rim[b][k] * hr[k];
				}
				out[(c0 + b) * npts + i] = frf_cmplx(sr, si);
			}
		}
	}
	return TL_OK;
}

/* Frequency where the segment (f[i], m[i])-(f[j], m[j]) crosses level. */
static double
cross(const double *f, const double *m, int i, int j, double level)
{
	if (m[j] == m[i])
		return f[i];
	return f[i] + (level - m[i]) * (f[j] - f[i]) / (m[j] - m[i]);
}

/*
 * 1 when mag[i] falls by at least drop on side dir (-1, +1) before a higher
 * sample or the end of the band: one side of the prominence test.
 */
static int
falls_by(const double *mag, int npts, int i, int dir, double drop)
{
	for (int j = i + dir; j >= 0 && j < npts; j += dir) {
		if (mag[j] > mag[i])
			return 0;
		if (mag[j] <= mag[i] - drop)
			return 1;
	}
	return 0;
}

int
tl_frf_peaks(const double *f, const double *mag, int npts, tl_peak *peaks, int maxpeaks)
{
	int count = 0;
	double lo = INFINITY, hi = -INFINITY, drop;

	for (int i = 0; i < npts; i++) {
		lo = fmin(lo, mag[i]);
		hi = fmax(hi, mag[i]);
	}
	if (npts < 3 || !(hi - lo > TL_FRF_FLAT_REL * fabs(hi)))
		return 0;	/* flat: what varies is rounding */
	drop = TL_FRF_PEAK_PROMINENCE * (hi - lo);
	for (int i = 1; i + 1 < npts; i++) {
		tl_peak pk;
		double level;
		int j;

		if (!(mag[i] > mag[i - 1] && mag[i] >= mag[i + 1]))
			continue;
		if (!falls_by(mag, npts, i, -1, drop) || !falls_by(mag, npts, i, +1, drop))
			continue;	/* a ripple, not a peak */
		/* parabola through the three samples (uniform or not, use local spacing) */
		{
			double y0 = mag[i - 1], y1 = mag[i], y2 = mag[i + 1];
			double h = 0.5 * (f[i + 1] - f[i - 1]);
			double den = y0 - 2 * y1 + y2;
			double off = den != 0 ? 0.5 * (y0 - y2) / den : 0.0;
			if (off > 0.5 || off < -0.5)
				off = 0;
			pk.f = f[i] + off * h;
			pk.mag = y1 - 0.25 * (y0 - y2) * off;
		}
		level = pk.mag / sqrt(2.0);
		pk.f1 = pk.f2 = NAN;
		for (j = i; j > 0; j--) {
			if (mag[j - 1] <= level) {
				pk.f1 = cross(f, mag, j - 1, j, level);
				break;
			}
			if (mag[j - 1] > mag[j])
				break;	/* rises again: another peak first */
		}
		for (j = i; j + 1 < npts; j++) {
			if (mag[j + 1] <= level) {
				pk.f2 = cross(f, mag, j, j + 1, level);
				break;
			}
			if (mag[j + 1] > mag[j])
				break;
		}
		pk.zeta = (isnan(pk.f1) || isnan(pk.f2)) ? NAN : (pk.f2 - pk.f1) / (2 * pk.f);
		if (count < maxpeaks) {
			peaks[count++] = pk;
		} else {
			/* keep the largest maxpeaks: replace the smallest */
			int small = 0;
			for (int k = 1; k < count; k++)
				if (peaks[k].mag < peaks[small].mag)
					small = k;
			if (pk.mag > peaks[small].mag) {
				for (int k = small; k + 1 < count; k++)
					peaks[k] = peaks[k + 1];
				peaks[count - 1] = pk;
			}
		}
	}
	return count;
}
