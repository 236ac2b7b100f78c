/*
 * test_study.c - the study engine (study.h) without the impact: the
 * generator against an independent transcription of xoshiro256** and
 * splitmix64, the designs' structure (grid order and ends, one Latin
 * hypercube point per stratum, Saltelli's A/B/A_B^i), the Sobol estimators
 * on the Ishigami function's known indices, regression coefficients of a
 * linear function, and the CSV splitting of the study file.
 */
#include "config.h"
#include "check.h"
#include "../src/core/csv.h"
#include "../src/core/study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void
test_rng(void)
{
	/* xoshiro256** seeded by splitmix64 from 1998, as computed by a separate
	 * Python transcription of the authors' reference code */
	static const uint64_t want[3] = { 0x1b23ec0f0f0ab5d3u, 0xbb08bbdbe96dfeb0u,
					  0x0d5d292570716474u };
	tl_rng g;

	tl_rng_seed(&g, 1998);
	for (int i = 0; i < 3; i++) {
		uint64_t v = tl_rng_next(&g);
		CHECK(v == want[i], "xoshiro256** output %d: %016llx, expected %016llx", i,
		      (unsigned long long)v, (unsigned long long)want[i]);
	}
	tl_rng_seed(&g, 7);
	for (int i = 0; i < 1000; i++) {
		double u = tl_rng_uniform(&g);
		uint64_t b = tl_rng_below(&g, 7);
		CHECK(u >= 0 && u < 1 && b < 7, "uniform in [0,1) (%g), below 7 (%llu)", u,
		      (unsigned long long)b);
	}
}

static tl_range
unit_range(const char *name)
{
	tl_range r;

	memset(&r, 0, sizeof r);
	snprintf(r.name, sizeof r.name, "%s", name);
	return r;
}

static void
test_designs(void)
{
	tl_study s;
	tl_error err;
	tl_range a = unit_range("a"), b = unit_range("b"), c = unit_range("c");

	/* grid: the last value fastest, both ends exact */
	tl_study_init(&s, TL_DESIGN_GRID);
	CHECK(tl_study_add(&s, &a, 0.02, 0.08, 3, &err) == TL_OK, "%s", err.text);
	CHECK(tl_study_add(&s, &b, -1, 1, 2, &err) == TL_OK, "%s", err.text);
	CHECK(tl_study_add(&s, &a, 0, 1, 2, &err) == TL_ERR_INVALID &&
		      strstr(err.text, "'a' is varied twice"),
	      "a value varied twice: %s", err.text);
	CHECK(tl_study_build(&s, &err) == TL_OK && s.nruns == 6, "grid 3 x 2: %ld runs",
	      s.nruns);
	CHECK(tl_study_point(&s, 0)[0] == 0.02 && tl_study_point(&s, 0)[1] == -1 &&
		      tl_study_point(&s, 1)[1] == 1 && tl_study_point(&s, 5)[0] == 0.08,
	      "grid order and ends");
	CHECK_REL("grid middle level", tl_study_point(&s, 2)[0], 0.05, 1e-15);
	tl_study_done(&s);
	/* levels rounded to 15 digits: 0.72 + 3 x 0.022 is 0.786, not 0.7859999999999999 */
	tl_study_init(&s, TL_DESIGN_GRID);
	tl_study_add(&s, &c, 0.72, 0.83, 6, &err);
	CHECK(tl_study_build(&s, &err) == TL_OK && tl_study_point(&s, 3)[0] == 0.786 &&
		      tl_study_point(&s, 1)[0] == 0.742,
	      "grid levels %.17g %.17g not the decimals 0.742, 0.786", tl_study_point(&s, 1)[0],
	      tl_study_point(&s, 3)[0]);
	tl_study_done(&s);

	/* lhs: one point in each of the n strata of every value; the seed decides */
	tl_study_init(&s, TL_DESIGN_LHS);
	s.n = 50;
	s.seed = 42;
	tl_study_add(&s, &a, 10, 20, 0, &err);
	tl_study_add(&s, &b, 0, 1, 0, &err);
	CHECK(tl_study_build(&s, &err) == TL_OK && s.nruns == 50, "lhs: %s", err.text);
	for (int i = 0; i < 2; i++) {
		int seen[50] = { 0 }, ok = 1;
		for (long r = 0; r < 50; r++) {
			double lo = i ? 0 : 10, w = i ? 1 : 10;
			int k = (int)floor((tl_study_point(&s, r)[i] - lo) / w * 50);
			if (k < 0 || k >= 50 || seen[k]++)
				ok = 0;
		}
		CHECK(ok, "lhs value %d: one point in each stratum", i);
	}
	{
		double first = tl_study_point(&s, 0)[0];
		tl_study again;
		tl_study_init(&again, TL_DESIGN_LHS);
		again.n = 50;
		again.seed = 42;
		tl_study_add(&again, &a, 10, 20, 0, &err);
		tl_study_add(&again, &b, 0, 1, 0, &err);
		tl_study_build(&again, &err);
		CHECK(memcmp(again.x, s.x, 100 * sizeof(double)) == 0, "lhs reproducible");
		again.seed = 43;
		tl_study_build(&again, &err);
		CHECK(tl_study_point(&again, 0)[0] != first, "another seed, another hypercube");
		tl_study_done(&again);
	}
	tl_study_done(&s);

	/* saltelli: k + 2 runs a base row: A, B, then A with column i from B */
	tl_study_init(&s, TL_DESIGN_SALTELLI);
	s.n = 8;
	tl_study_add(&s, &a, 0, 1, 0, &err);
	tl_study_add(&s, &b, 0, 1, 0, &err);
	tl_study_add(&s, &c, 0, 1, 0, &err);
	CHECK(tl_study_build(&s, &err) == TL_OK && s.nruns == 40, "saltelli 8 x 5: %ld",
	      s.nruns);
	for (long j = 0; j < 8; j++) {
		const double *A = tl_study_point(&s, j * 5), *B = tl_study_point(&s, j * 5 + 1);
		for (int i = 0; i < 3; i++) {
			const double *AB = tl_study_point(&s, j * 5 + 2 + i);
			for (int m = 0; m < 3; m++)
				CHECK(AB[m] == (m == i ? B[m] : A[m]),
				      "row %ld: A_B^%d column %d from %s", j, i, m, m == i ? "B" : "A");
		}
		CHECK(A[0] != B[0], "A and B differ (row %ld)", j);
	}
	{
		char line[128];
		tl_design_info di;
		tl_study_format_design(&s, line, sizeof line);
		CHECK(strcmp(line, "saltelli n=8 values=3 runs=40 seed=1 base=sobol") == 0,
		      "design line: %s", line);
		CHECK(tl_study_parse_design(line, &di, &err) == TL_OK &&
			      di.design == TL_DESIGN_SALTELLI && di.n == 8 && di.nvars == 3 &&
			      di.nruns == 40,
		      "design line read back: %s", err.text);
		CHECK(tl_study_parse_design("saltelli n=8 values=3 runs=41 seed=1", &di, &err) ==
			      TL_ERR_INVALID,
		      "a Saltelli line whose run count does not add up");
	}
	tl_study_done(&s);

	/* a grid too large is refused before it is multiplied out */
	tl_study_init(&s, TL_DESIGN_GRID);
	for (int i = 0; i < 10; i++) {
		char name[8];
		tl_range r;
		snprintf(name, sizeof name, "v%d", i);
		r = unit_range(name);
		tl_study_add(&s, &r, 0, 1, 1000, &err);
	}
	CHECK(tl_study_build(&s, &err) == TL_ERR_INVALID && strstr(err.text, "more than"),
	      "a grid of 1000^10 runs: %s", err.text);
	tl_study_done(&s);
}

/* Ishigami & Homma (1990): sin x1 + a sin^2 x2 + b x3^4 sin x1 on [-pi, pi]^3 */
static double
ishigami(const double *x)
{
	const double a = 7, b = 0.1;
	return sin(x[0]) + a * sin(x[1]) * sin(x[1]) + b * pow(x[2], 4) * sin(x[0]);
}

static void
test_ishigami(void)
{
	/* the known indices for a = 7, b = 0.1 (Saltelli et al. 2010, Table 4
	 * inputs; e.g. Sobol & Levitan 1999): V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2 */
	static const double S1[3] = { 0.3139, 0.4424, 0.0 }, ST[3] = { 0.5576, 0.4424, 0.2437 };
	const long n = 8192;
	tl_study s;
	tl_error err;
	tl_sobol_index ix[3];
	double *yA = malloc(n * sizeof *yA), *yB = malloc(n * sizeof *yB),
	       *yAB = malloc(3 * n * sizeof *yAB), v;
	const char *names[3] = { "x1", "x2", "x3" };

	tl_study_init(&s, TL_DESIGN_SALTELLI);
	s.n = n;
	for (int i = 0; i < 3; i++) {
		tl_range r = unit_range(names[i]);
		tl_study_add(&s, &r, -M_PI, M_PI, 0, &err);
	}
	CHECK(tl_study_build(&s, &err) == TL_OK, "Ishigami design: %s", err.text);
	for (long j = 0; j < n; j++) {
		yA[j] = ishigami(tl_study_point(&s, j * 5));
		yB[j] = ishigami(tl_study_point(&s, j * 5 + 1));
		for (int i = 0; i < 3; i++)
			yAB[j * 3 + i] = ishigami(tl_study_point(&s, j * 5 + 2 + i));
	}
	CHECK(tl_sobol_estimate(n, 3, yA, yB, yAB, 500, 2010, 0.95, ix, &v, &err) == TL_OK,
	      "estimate: %s", err.text);
	CHECK_REL("Ishigami variance", v, 49.0 / 8 + 0.1 * pow(M_PI, 4) / 5 +
						  0.01 * pow(M_PI, 8) / 18 + 0.5, 0.01);
	/*
	 * Tolerance: at n = 8192 base rows the bootstrap 95 % intervals of these
	 * estimators are about +-0.03 (S1_1) down to +-0.01 (ST_3) (printed
	 * below), i.e. a random sample of this size errs by up to that much; a
	 * Sobol base does better than its bootstrap says (errors here about
	 * 3e-4), so 0.02 absolute is under the intervals yet far above what a
	 * correct estimator misses by, and a wrong formula (S1 with yA for yB,
	 * Sobol's 1993 total) misses by more than 0.02.  The known value must
	 * also lie inside its interval widened by 0.01.
	 */
	for (int i = 0; i < 3; i++) {
		CHECK_ABS("Ishigami S1", ix[i].s1, S1[i], 0.02);
		CHECK_ABS("Ishigami ST", ix[i].st, ST[i], 0.02);
		CHECK(S1[i] >= ix[i].s1_lo - 0.01 && S1[i] <= ix[i].s1_hi + 0.01,
		      "S1_%d = %.4f inside [%.4f, %.4f]", i + 1, S1[i], ix[i].s1_lo, ix[i].s1_hi);
		CHECK(ST[i] >= ix[i].st_lo - 0.01 && ST[i] <= ix[i].st_hi + 0.01,
		      "ST_%d = %.4f inside [%.4f, %.4f]", i + 1, ST[i], ix[i].st_lo, ix[i].st_hi);
		CHECK(ix[i].s1_lo <= ix[i].s1 && ix[i].s1 <= ix[i].s1_hi,
		      "S1_%d inside its own interval", i + 1);
	}
	printf("Ishigami n=%ld: S1 %.4f %.4f %.4f [%.4f,%.4f] ST %.4f %.4f %.4f [%.4f,%.4f]\n",
	       n, ix[0].s1, ix[1].s1, ix[2].s1, ix[0].s1_lo, ix[0].s1_hi, ix[0].st, ix[1].st,
	       ix[2].st, ix[2].st_lo, ix[2].st_hi);
	/* the same bootstrap seed, the same intervals */
	{
		tl_sobol_index again[3];
		tl_sobol_estimate(n, 3, yA, yB, yAB, 500, 2010, 0.95, again, &v, &err);
		CHECK(memcmp(again, ix, sizeof ix) == 0, "bootstrap reproducible from its seed");
	}
	/* the estimators do not depend on a constant added to the output (the
	 * centred first-order one, Jansen's total): Ishigami + 1000 */
	{
		tl_sobol_index shifted[3];
		double *sA = malloc((size_t)n * sizeof *sA), *sB = malloc((size_t)n * sizeof *sB);
		double *sAB = malloc((size_t)n * 3 * sizeof *sAB), v2 = 0;
		CHECK(sA && sB && sAB, "memory for the shifted outputs");
		for (long j = 0; sA && sB && sAB && j < n; j++) {
			sA[j] = yA[j] + 1000;
			sB[j] = yB[j] + 1000;
			for (int i = 0; i < 3; i++)
				sAB[j * 3 + i] = yAB[j * 3 + i] + 1000;
		}
		if (sA && sB && sAB &&
		    tl_sobol_estimate(n, 3, sA, sB, sAB, 0, 1, 0.95, shifted, &v2, &err) == TL_OK)
			for (int i = 0; i < 3; i++) {
				CHECK_ABS("S1 of Ishigami + 1000", shifted[i].s1, ix[i].s1, 1e-6);
				CHECK_ABS("ST of Ishigami + 1000", shifted[i].st, ix[i].st, 1e-6);
			}
		else
			CHECK(0, "shifted estimate: %s", err.text);
		free(sA);
		free(sB);
		free(sAB);
	}
	for (long j = 0; j < n; j++)
		yA[j] = yB[j] = 1;
	for (long j = 0; j < 3 * n; j++)
		yAB[j] = 1;
	CHECK(tl_sobol_estimate(n, 3, yA, yB, yAB, 10, 1, 0.95, ix, &v, &err) == TL_ERR_INVALID &&
		      strstr(err.text, "does not vary"),
	      "a constant output: %s", err.text);
	tl_study_done(&s);
	free(yA);
	free(yB);
	free(yAB);
}

static void
test_src(void)
{
	/* y = 3 x1 - x2 (+ nothing of x3) on an LHS: SRC_i = b_i sd_i / sd_y, R^2 = 1 */
	tl_study s;
	tl_error err;
	tl_range a = unit_range("a"), b = unit_range("b"), c = unit_range("c");
	double y[200], src[3], r2 = 0;

	tl_study_init(&s, TL_DESIGN_LHS);
	s.n = 200;
	tl_study_add(&s, &a, 0, 1, 0, &err);
	tl_study_add(&s, &b, 0, 2, 0, &err);
	tl_study_add(&s, &c, 5, 6, 0, &err);
	tl_study_build(&s, &err);
	for (long r = 0; r < 200; r++)
		y[r] = 3 * tl_study_point(&s, r)[0] - tl_study_point(&s, r)[1];
	CHECK(tl_src_estimate(200, 3, s.x, y, src, &r2, &err) == TL_OK, "SRC: %s", err.text);
	/* exact fit: SRC_i = b_i sd(x_i) / sd(y) with the sample's own sds
	 * (about 3/sqrt 13 and -2/sqrt 13: the sample's chance correlation moves them) */
	{
		double sd[3], m, v, my = 0, vy = 0;
		for (int i = 0; i < 3; i++) {
			m = v = 0;
			for (long r = 0; r < 200; r++)
				m += tl_study_point(&s, r)[i] / 200;
			for (long r = 0; r < 200; r++)
				v += pow(tl_study_point(&s, r)[i] - m, 2);
			sd[i] = sqrt(v);
		}
		for (long r = 0; r < 200; r++)
			my += y[r] / 200;
		for (long r = 0; r < 200; r++)
			vy += (y[r] - my) * (y[r] - my);
		CHECK_REL("SRC of x1", src[0], 3 * sd[0] / sqrt(vy), 1e-9);
		CHECK_REL("SRC of x2", src[1], -1 * sd[1] / sqrt(vy), 1e-9);
		CHECK_ABS("SRC of x1 near 3/sqrt 13", src[0], 3 / sqrt(13), 0.03);
	}
	CHECK_ABS("SRC of x3", src[2], 0, 1e-9);
	CHECK_ABS("R^2 of an exact linear fit", r2, 1, 1e-12);
	tl_study_done(&s);
}

static void
test_csv(void)
{
	char buf[128], *f[8];
	int n;

	strcpy(buf, "3,0.04,,\"a, \"\"b\"\"\"");
	n = tl_csv_split(buf, f, 8, TL_CSV_QUOTES);

	CHECK(n == 4 && strcmp(f[0], "3") == 0 && f[2][0] == '\0' &&
		      strcmp(f[3], "a, \"b\"") == 0,
	      "CSV fields: %d '%s'", n, n == 4 ? f[3] : "");
	strcpy(buf, "1,\"open");
	CHECK(tl_csv_split(buf, f, 8, TL_CSV_QUOTES) == TL_CSV_EQUOTE, "an unterminated quote");
	CHECK(tl_fnv1a64("a", 1) == 0xaf63dc4c8601ec8cu, "FNV-1a 64 of 'a' (the published vector)");
}

/*
 * Rejection ABC's summary on a synthetic case with a known answer: a Latin
 * hypercube of 10000 points over x1 in [0, 1], x2 in [10, 20]; a run is
 * "accepted" when |x1 - 0.3| <= 0.1 (a known posterior: x1 uniform on
 * [0.2, 0.4], x2 untouched, uniform on [10, 20]); every 10th run "failed".
 * The hypercube puts one point in each 1e-4 stratum of x1, so the accepted
 * share is 0.2 to within two strata, the accepted x1 has mean 0.3, sd
 * 0.2 / sqrt 12, median 0.3, 5 and 95 % quantiles 0.21 and 0.39, and the
 * ten bins of x1 hold 1000 points each (less the failed), two of them
 * accepted.
 */
static void
test_abc(void)
{
	enum { NP = 10000 };
	tl_study s;
	tl_error err;
	tl_abc abc;
	tl_range a = unit_range("x1"), b = unit_range("x2");
	static signed char acc[NP];
	static double x[2 * NP];
	const double lo[2] = { 0, 10 }, hi[2] = { 1, 20 };
	long ok = 0, inside = 0;

	tl_study_init(&s, TL_DESIGN_LHS);
	s.n = NP;
	s.seed = 7;
	tl_study_add(&s, &a, 0, 1, 0, &err);
	tl_study_add(&s, &b, 10, 20, 0, &err);
	CHECK(tl_study_build(&s, &err) == TL_OK, "%s", err.text);
	for (long r = 0; r < NP; r++) {
		const double *p = tl_study_point(&s, r);
		x[2 * r] = p[0];
		x[2 * r + 1] = p[1];
		acc[r] = r % 10 == 9 ? -1 : fabs(p[0] - 0.3) <= 0.1;
		ok += acc[r] >= 0;
		inside += acc[r] == 1;
	}
	CHECK(tl_abc_summarise(NP, 2, x, acc, lo, hi, 10, &abc, &err) == TL_OK, "%s", err.text);
	CHECK(abc.nruns == NP && abc.nfailed == NP / 10 && abc.naccepted == inside,
	      "counts %ld %ld %ld", abc.nruns, abc.nfailed, abc.naccepted);
	CHECK_ABS("ABC: accepted share", abc.fraction, 0.2, 2e-3);
	CHECK_ABS("ABC: accepted x1 mean", abc.v[0].mean, 0.3, 2e-3);
	CHECK_REL("ABC: accepted x1 sd", abc.v[0].sd, 0.2 / sqrt(12.0), 1e-2);
	CHECK_ABS("ABC: accepted x1 median", abc.v[0].q[2], 0.30, 2e-3);
	CHECK_ABS("ABC: accepted x1 5 %", abc.v[0].q[0], 0.21, 2e-3);
	CHECK_ABS("ABC: accepted x1 95 %", abc.v[0].q[4], 0.39, 2e-3);
	CHECK(abc.v[0].min >= 0.2 && abc.v[0].max <= 0.4, "accepted x1 outside [0.2, 0.4]");
	CHECK_ABS("ABC: x2 untouched, mean", abc.v[1].mean, 15.0, 0.1);
	CHECK_REL("ABC: x2 untouched, sd", abc.v[1].sd, 10 / sqrt(12.0), 3e-2);
	{
		long pr = 0, po = 0;
		for (int k = 0; k < 10; k++) {
			pr += abc.v[0].prior_bin[k];
			po += abc.v[0].post_bin[k];
			long want = 0, all = 0;
			for (long q = 0; q < NP; q++) {
				int inb = (long)(x[2 * q] * 10) == k;
				all += inb;
				want += inb && acc[q] >= 0;
			}
			/* 1000 points in each tenth (the hypercube), less its failed */
			CHECK(all == 1000 && abc.v[0].prior_bin[k] == want,
			      "x1 bin %d holds %ld, counted %ld of %ld", k, abc.v[0].prior_bin[k], want,
			      all);
			CHECK((k == 2 || k == 3) ? abc.v[0].post_bin[k] > 850
						 : abc.v[0].post_bin[k] <= 2,
			      "x1 accepted bin %d holds %ld", k, abc.v[0].post_bin[k]);
		}
		CHECK(pr == ok && po == inside, "bins sum to %ld and %ld", pr, po);
	}
	tl_abc_done(&abc);
	tl_abc_done(&abc);   /* twice is safe */
	/* none accepted: NaN statistics, not a failure */
	for (long r = 0; r < NP; r++)
		acc[r] = 0;
	CHECK(tl_abc_summarise(NP, 2, x, acc, lo, hi, 0, &abc, &err) == TL_OK &&
		      abc.naccepted == 0 && abc.fraction == 0.0 && isnan(abc.v[0].mean),
	      "none accepted");
	tl_abc_done(&abc);
	/* bad input */
	CHECK(tl_abc_summarise(NP, 0, x, acc, lo, hi, 0, &abc, &err) == TL_ERR_INVALID, "k = 0");
	CHECK(tl_abc_summarise(NP, 2, x, acc, hi, lo, 0, &abc, &err) == TL_ERR_INVALID &&
		      strstr(err.text, "is empty"), "empty range: %s", err.text);
	tl_study_done(&s);
}

/*
 * Log-uniform values (tl_range.scale = TL_SCALE_LOG): the map and its
 * inverse; a grid in geometric progression; a Latin hypercube stratified in
 * log10 (n = 3 over three decades: one point in each); a Sobol sample whose
 * mean is the log-uniform mean (b - a) / ln(b/a); the refusals; two names of
 * one value refused.
 */
static void
test_log_scale(void)
{
	tl_study s;
	tl_error err;
	tl_range a = unit_range("a"), b = unit_range("b"), c = unit_range("c");
	double sum = 0;

	CHECK_REL("log scale at 0", tl_scale_at(TL_SCALE_LOG, 2, 200, 0), 2, 1e-15);
	CHECK(tl_scale_at(TL_SCALE_LOG, 2, 200, 1) == 200, "log scale at 1 is high exactly");
	CHECK_REL("log scale at 1/2: the geometric mean", tl_scale_at(TL_SCALE_LOG, 2, 200, 0.5),
		  20, 1e-14);
	CHECK_REL("log scale inverse", tl_scale_unit(TL_SCALE_LOG, 2, 200, 20), 0.5, 1e-14);
	CHECK_REL("linear scale at 1/4", tl_scale_at(TL_SCALE_LINEAR, 2, 202, 0.25), 52, 1e-15);
	a.scale = b.scale = c.scale = TL_SCALE_LOG;
	tl_study_init(&s, TL_DESIGN_GRID);
	CHECK(tl_study_add(&s, &a, 3.3e3, 3.3e6, 4, &err) == TL_OK, "%s", err.text);
	CHECK(tl_study_build(&s, &err) == TL_OK && s.nruns == 4, "log grid: %s", err.text);
	CHECK(tl_study_point(&s, 0)[0] == 3.3e3 && tl_study_point(&s, 1)[0] == 3.3e4 &&
		      tl_study_point(&s, 2)[0] == 3.3e5 && tl_study_point(&s, 3)[0] == 3.3e6,
	      "log grid levels %.17g %.17g %.17g %.17g (a decade each, to 15 digits)",
	      tl_study_point(&s, 0)[0], tl_study_point(&s, 1)[0], tl_study_point(&s, 2)[0],
	      tl_study_point(&s, 3)[0]);
	tl_study_done(&s);

	tl_study_init(&s, TL_DESIGN_LHS);
	s.n = 3;
	s.seed = 7;
	tl_study_add(&s, &a, 1, 1000, 0, &err);
	CHECK(tl_study_build(&s, &err) == TL_OK, "log lhs: %s", err.text);
	{
		int seen[3] = { 0 };
		for (long r = 0; r < 3; r++) {
			int d = (int)floor(log10(tl_study_point(&s, r)[0]));
			if (d >= 0 && d < 3)
				seen[d]++;
		}
		CHECK(seen[0] == 1 && seen[1] == 1 && seen[2] == 1,
		      "log lhs: not one point a decade (%d %d %d)", seen[0], seen[1], seen[2]);
	}
	tl_study_done(&s);

	tl_study_init(&s, TL_DESIGN_SOBOL);
	s.n = 4096;
	tl_study_add(&s, &a, 1, 1000, 0, &err);
	CHECK(tl_study_build(&s, &err) == TL_OK, "log sobol: %s", err.text);
	for (long r = 0; r < s.nruns; r++)
		sum += tl_study_point(&s, r)[0];
	CHECK_REL("log-uniform mean (b - a) / ln(b/a)", sum / s.nruns, 999 / log(1000.0), 2e-3);
	tl_study_done(&s);

	tl_study_init(&s, TL_DESIGN_LHS);
	CHECK(tl_study_add(&s, &a, 0, 10, 0, &err) == TL_ERR_INVALID && strstr(err.text, "LOW > 0"),
	      "a log range from 0 taken: %s", err.text);
	tl_study_done(&s);

	/* two names of one value: the second would overwrite the first in every run */
	a = unit_range("backset");
	b = unit_range("seat.head_restraint.backset");
	a.nsections = b.nsections = 1;
	snprintf(a.section[0], sizeof a.section[0], "head_restraint");
	snprintf(b.section[0], sizeof b.section[0], "head_restraint");
	snprintf(a.key[0], sizeof a.key[0], "backset");
	snprintf(b.key[0], sizeof b.key[0], "backset");
	tl_study_init(&s, TL_DESIGN_GRID);
	CHECK(tl_study_add(&s, &a, 0.02, 0.08, 3, &err) == TL_OK, "%s", err.text);
	CHECK(tl_study_add(&s, &b, 0.02, 0.08, 3, &err) == TL_ERR_INVALID &&
		      strstr(err.text, "one value, varied twice"),
	      "two names of one value taken: %s", err.text);
	tl_study_done(&s);

	/* the header's description, and its mark read back */
	{
		char buf[512];
		a = unit_range("recliner");
		a.nsections = 1;
		a.file = TL_RANGE_SEAT;
		snprintf(a.section[0], sizeof a.section[0], "backrest");
		snprintf(a.key[0], sizeof a.key[0], "recliner_stiffness");
		a.low = 3300;
		a.high = 3.3e6;
		a.scale = TL_SCALE_LOG;
		tl_study_format_vary(&a, 4, buf, sizeof buf);
		CHECK(strcmp(buf, "recliner=3300:3300000:4:log") == 0, "vary text '%s'", buf);
		tl_study_format_value(&a, buf, sizeof buf);
		CHECK(tl_study_value_is_log(buf) && strstr(buf, " from 3300 to 3300000 ") != NULL,
		      "value text '%s'", buf);
		a.scale = TL_SCALE_LINEAR;
		tl_study_format_value(&a, buf, sizeof buf);
		CHECK(!tl_study_value_is_log(buf), "a linear value read as log: '%s'", buf);
	}
}

/*
 * The Wilson score interval against Newcombe 1998 (Stat Med 17:857), Table
 * I, method 3, to the four decimals printed there: 81/263 -> 0.2553 to
 * 0.3662, 15/148 -> 0.0624 to 0.1605, 0/20 -> 0 to 0.1611, 1/29 -> 0.0061
 * to 0.1718; and its symmetry, k/n against (n-k)/n.
 */
static void
test_wilson(void)
{
	static const struct { long k, n; double lo, hi; } t[] = {
		{ 81, 263, 0.2553, 0.3662 }, { 15, 148, 0.0624, 0.1605 },
		{ 0, 20, 0.0, 0.1611 }, { 1, 29, 0.0061, 0.1718 },
	};
	double lo, hi, lo2, hi2;
	tl_error err;

	for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
		CHECK(tl_wilson_interval(t[i].k, t[i].n, 0.95, &lo, &hi, &err) == TL_OK, "%s",
		      err.text);
		CHECK(fabs(lo - t[i].lo) < 5e-5 && fabs(hi - t[i].hi) < 5e-5,
		      "Wilson %ld/%ld: %.5f to %.5f, Newcombe %.4f to %.4f", t[i].k, t[i].n, lo, hi,
		      t[i].lo, t[i].hi);
		CHECK(tl_wilson_interval(t[i].n - t[i].k, t[i].n, 0.95, &lo2, &hi2, &err) == TL_OK &&
		      fabs(lo2 - (1.0 - hi)) < 1e-12 && fabs(hi2 - (1.0 - lo)) < 1e-12,
		      "Wilson interval not symmetric in k <-> n - k");
	}
	CHECK(tl_wilson_interval(3, 2, 0.95, &lo, &hi, &err) == TL_ERR_INVALID, "k > n taken");
	CHECK(tl_wilson_interval(1, 0, 0.95, &lo, &hi, &err) == TL_ERR_INVALID, "n = 0 taken");
	CHECK(tl_wilson_interval(1, 2, 1.0, &lo, &hi, &err) == TL_ERR_INVALID, "level 1 taken");
}

int
main(void)
{
	test_rng();
	test_designs();
	test_ishigami();
	test_src();
	test_csv();
	test_abc();
	test_wilson();
	test_log_scale();
	return check_done("test_study");
}
