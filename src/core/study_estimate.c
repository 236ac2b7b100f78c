/*
 * study_estimate.c - what a finished study estimates (study.h gives the
 * equations and references): first and total Sobol indices with bootstrap
 * intervals, standardised regression coefficients (GSL least squares), and
 * rejection ABC's summary of the accepted runs (the designs, the runs and
 * the study file: study.c).
 */
#include "config.h"
#include "study.h"
#include "splitmix.h"
#include "csv.h"
#include "fileio.h"

#include <errno.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_multifit.h>
#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- estimators ---------------------------------------------------------- */

int
tl_compare_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

double
tl_quantile_sorted(const double *v, long n, double q)
{
	double h = q * (double)(n - 1);
	long lo = (long)floor(h);

	if (lo >= n - 1)
		return v[n - 1];
	return v[lo] + (h - lo) * (v[lo + 1] - v[lo]);
}

/*
 * The estimates over the rows idx[0..n-1] (the identity, or a bootstrap
 * resample): S1 and ST of every variable into s1[], st[]; returns V.
 */
static double
sobol_once(long n, int k, const double *yA, const double *yB, const double *yAB,
	   const long *idx, double *s1, double *st)
{
	double mean = 0, var = 0;

	/* V from A and B together, two passes (mean first) for accuracy */
	for (long t = 0; t < n; t++)
		mean += yA[idx[t]] + yB[idx[t]];
	mean /= 2.0 * n;
	for (long t = 0; t < n; t++) {
		double a = yA[idx[t]] - mean, b = yB[idx[t]] - mean;
		var += a * a + b * b;
	}
	var /= 2.0 * n - 1;
	for (int i = 0; i < k; i++) {
		double f = 0, tt = 0;
		for (long t = 0; t < n; t++) {
			long j = idx[t];
			double ab = yAB[(size_t)j * k + i];
			/* Saltelli 2010 (b), with f(B) centred on the mean: the
			 * same expectation (E[f(A_B^i) - f(A)] = 0), without the
			 * sampling noise mean * sum(f(A_B^i) - f(A)) / n that
			 * otherwise grows with mean^2 / V (a mode frequency, a
			 * T1 peak: outputs far from zero) */
			f += (yB[j] - mean) * (ab - yA[j]);
			tt += (yA[j] - ab) * (yA[j] - ab);      /* Jansen 1999 */
		}
		s1[i] = var > 0 ? f / n / var : NAN;
		st[i] = var > 0 ? tt / (2.0 * n) / var : NAN;
	}
	return var;
}

tl_status
tl_sobol_estimate(long n, int k, const double *yA, const double *yB, const double *yAB,
		  int nboot, uint64_t seed, double level, tl_sobol_index *out, double *variance,
		  tl_error *err)
{
	long *idx;
	double *s1, *st, *b1 = NULL, *bt = NULL, v;
	tl_status status = TL_OK;
	tl_rng g;

	if (n < 2 || k < 1)
		return tl_error_set(err, TL_ERR_INVALID,
				    "Sobol indices need at least 2 complete base rows (%ld)", n);
	if (!(level > 0 && level < 1) || nboot < 0)
		return tl_error_set(err, TL_ERR_INVALID, "bad bootstrap level or count");
	idx = malloc((size_t)n * sizeof *idx);
	s1 = malloc(2 * (size_t)k * sizeof *s1);
	if (nboot > 0) {
		b1 = malloc((size_t)nboot * (size_t)k * sizeof *b1);
		bt = malloc((size_t)nboot * (size_t)k * sizeof *bt);
	}
	if (idx == NULL || s1 == NULL || (nboot > 0 && (b1 == NULL || bt == NULL))) {
		status = tl_error_set(err, TL_ERR_NOMEM, "out of memory (Sobol indices)");
		goto done;
	}
	st = s1 + k;
	for (long j = 0; j < n; j++)
		idx[j] = j;
	v = sobol_once(n, k, yA, yB, yAB, idx, s1, st);
	if (variance)
		*variance = v;
	if (!(v > 0)) {
		status = tl_error_set(err, TL_ERR_INVALID, "the output does not vary (variance %g)",
				      v);
		goto done;
	}
	for (int i = 0; i < k; i++) {
		out[i].s1 = s1[i];
		out[i].st = st[i];
		out[i].s1_lo = out[i].s1_hi = out[i].st_lo = out[i].st_hi = NAN;
	}
	tl_rng_seed(&g, seed);
	for (int b = 0; b < nboot; b++) {
		for (long j = 0; j < n; j++)
			idx[j] = (long)tl_rng_below(&g, (uint64_t)n);
		sobol_once(n, k, yA, yB, yAB, idx, s1, st);
		for (int i = 0; i < k; i++) {
			b1[(size_t)i * nboot + b] = s1[i];
			bt[(size_t)i * nboot + b] = st[i];
		}
	}
	for (int i = 0; nboot > 0 && i < k; i++) {
		double *c1 = b1 + (size_t)i * nboot, *ct = bt + (size_t)i * nboot;
		qsort(c1, (size_t)nboot, sizeof *c1, tl_compare_double);
		qsort(ct, (size_t)nboot, sizeof *ct, tl_compare_double);
		out[i].s1_lo = tl_quantile_sorted(c1, nboot, (1 - level) / 2);
		out[i].s1_hi = tl_quantile_sorted(c1, nboot, (1 + level) / 2);
		out[i].st_lo = tl_quantile_sorted(ct, nboot, (1 - level) / 2);
		out[i].st_hi = tl_quantile_sorted(ct, nboot, (1 + level) / 2);
	}
done:
	free(idx);
	free(s1);
	free(b1);
	free(bt);
	return status;
}

tl_status
tl_wilson_interval(long k, long n, double level, double *lo, double *hi, tl_error *err)
{
	double p, z, z2, d, c, h;

	if (n < 1 || k < 0 || k > n || !(level > 0.0 && level < 1.0))
		return tl_error_set(err, TL_ERR_INVALID, "Wilson interval of %ld in %ld at level %g",
				    k, n, level);
	p = (double)k / (double)n;
	z = gsl_cdf_ugaussian_Pinv(0.5 * (1.0 + level));
	z2 = z * z;
	d = 1.0 + z2 / (double)n;
	c = (p + z2 / (2.0 * (double)n)) / d;
	h = z / d * sqrt(p * (1.0 - p) / (double)n + z2 / (4.0 * (double)n * (double)n));
	/* at k = 0 (k = n) the lower (upper) end is 0 (1) exactly; rounding may miss it */
	*lo = k == 0 ? 0.0 : fmax(0.0, c - h);
	*hi = k == n ? 1.0 : fmin(1.0, c + h);
	return TL_OK;
}

tl_status
tl_src_estimate(long n, int k, const double *x, const double *y, double *src, double *r2,
		tl_error *err)
{
	gsl_matrix *X = NULL, *cov = NULL;
	gsl_vector *Y = NULL, *c = NULL;
	gsl_multifit_linear_workspace *w = NULL;
	double chisq, ym = 0, yv = 0;
	tl_status st = TL_OK;

	if (n <= k + 1)
		return tl_error_set(err, TL_ERR_INVALID,
				    "regression coefficients of %d values need more than %d runs "
				    "(%ld)", k, k + 1, n);
	for (long r = 0; r < n; r++)
		ym += y[r];
	ym /= n;
	for (long r = 0; r < n; r++)
		yv += (y[r] - ym) * (y[r] - ym);
	if (!(yv > 0))
		return tl_error_set(err, TL_ERR_INVALID, "the output does not vary");
	X = gsl_matrix_alloc((size_t)n, (size_t)k + 1);
	cov = gsl_matrix_alloc((size_t)k + 1, (size_t)k + 1);
	Y = gsl_vector_alloc((size_t)n);
	c = gsl_vector_alloc((size_t)k + 1);
	w = gsl_multifit_linear_alloc((size_t)n, (size_t)k + 1);
	if (X == NULL || cov == NULL || Y == NULL || c == NULL || w == NULL) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory (regression)");
		goto done;
	}
	for (long r = 0; r < n; r++) {
		gsl_matrix_set(X, (size_t)r, 0, 1.0);
		for (int i = 0; i < k; i++)
			gsl_matrix_set(X, (size_t)r, (size_t)i + 1, x[(size_t)r * k + i]);
		gsl_vector_set(Y, (size_t)r, y[r]);
	}
	for (int i = 0; i < k; i++) {
		double m = 0, v = 0;
		for (long r = 0; r < n; r++)
			m += x[(size_t)r * k + i];
		m /= n;
		for (long r = 0; r < n; r++)
			v += (x[(size_t)r * k + i] - m) * (x[(size_t)r * k + i] - m);
		if (!(v > 0)) {
			st = tl_error_set(err, TL_ERR_INVALID, "value %d does not vary", i + 1);
			goto done;
		}
		src[i] = sqrt(v / yv);      /* sd(x_i) / sd(y); times b_i below */
	}
	gsl_set_error_handler_off();
	if (gsl_multifit_linear(X, Y, c, cov, &chisq, w) != 0) {
		st = tl_error_set(err, TL_ERR_SINGULAR, "the regression is singular");
		goto done;
	}
	for (int i = 0; i < k; i++)
		src[i] *= gsl_vector_get(c, (size_t)i + 1);
	*r2 = 1 - chisq / yv;
done:
	if (w)
		gsl_multifit_linear_free(w);
	if (c)
		gsl_vector_free(c);
	if (Y)
		gsl_vector_free(Y);
	if (cov)
		gsl_matrix_free(cov);
	if (X)
		gsl_matrix_free(X);
	return st;
}

/* ---- rejection ABC's summary (study.h) ---------------------------------- */

void
tl_abc_done(tl_abc *a)
{
	if (a->v) {
		for (int i = 0; i < a->k; i++) {
			free(a->v[i].prior_bin);
			free(a->v[i].post_bin);
		}
		free(a->v);
	}
	a->v = NULL;
}

tl_status
tl_abc_summarise(long n, int k, const double *x, const signed char *accept, const double *lo,
		 const double *hi, int nbins, tl_abc *out, tl_error *err)
{
	static const double qp[5] = { 0.05, 0.25, 0.50, 0.75, 0.95 };
	double *col = NULL;
	long ok = 0, na = 0;

	memset(out, 0, sizeof *out);
	if (k < 1 || n < 0 || nbins < 0)
		return tl_error_set(err, TL_ERR_INVALID,
				    "ABC summary: needs k >= 1 values, n >= 0 runs, bins >= 0 "
				    "(got %d, %ld, %d)", k, n, nbins);
	for (int i = 0; i < k; i++)
		if (!(isfinite(lo[i]) && isfinite(hi[i]) && lo[i] < hi[i]))
			return tl_error_set(err, TL_ERR_INVALID,
					    "ABC summary: value %d's range [%g, %g] is empty", i + 1,
					    lo[i], hi[i]);
	for (long r = 0; r < n; r++) {
		ok += accept[r] >= 0;
		na += accept[r] == 1;
	}
	out->nruns = n;
	out->nfailed = n - ok;
	out->naccepted = na;
	out->fraction = ok > 0 ? (double)na / (double)ok : NAN;
	out->k = k;
	out->nbins = nbins;
	out->v = calloc((size_t)k, sizeof *out->v);
	col = malloc((size_t)(na > 0 ? na : 1) * sizeof *col);
	if (out->v == NULL || col == NULL)
		goto nomem;
	for (int i = 0; i < k; i++) {
		tl_abc_value *v = &out->v[i];
		long m = 0;
		double sum = 0.0, ss = 0.0;
		if (nbins > 0) {
			v->prior_bin = calloc((size_t)nbins, sizeof *v->prior_bin);
			v->post_bin = calloc((size_t)nbins, sizeof *v->post_bin);
			if (v->prior_bin == NULL || v->post_bin == NULL)
				goto nomem;
		}
		for (long r = 0; r < n; r++) {
			double xv = x[(size_t)r * (size_t)k + (size_t)i];
			if (accept[r] < 0)
				continue;
			if (nbins > 0) {
				double u = (xv - lo[i]) / (hi[i] - lo[i]) * nbins;
				long b = u < 0.0 ? 0 : u >= nbins ? nbins - 1 : (long)u;
				v->prior_bin[b]++;
				if (accept[r] == 1)
					v->post_bin[b]++;
			}
			if (accept[r] == 1) {
				col[m++] = xv;
				sum += xv;
			}
		}
		if (m == 0) {
			v->mean = v->sd = v->min = v->max = NAN;
			for (int q = 0; q < 5; q++)
				v->q[q] = NAN;
			continue;
		}
		v->mean = sum / (double)m;
		for (long j = 0; j < m; j++)
			ss += (col[j] - v->mean) * (col[j] - v->mean);
		v->sd = m > 1 ? sqrt(ss / (double)(m - 1)) : NAN;
		qsort(col, (size_t)m, sizeof *col, tl_compare_double);
		v->min = col[0];
		v->max = col[m - 1];
		for (int q = 0; q < 5; q++)
			v->q[q] = tl_quantile_sorted(col, m, qp[q]);
	}
	free(col);
	return TL_OK;
nomem:
	free(col);
	tl_abc_done(out);
	return tl_error_set(err, TL_ERR_NOMEM, "out of memory for the ABC summary");
}
