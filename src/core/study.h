/*
 * study.h - designs of runs over named values (grid, Latin hypercube,
 * Sobol sequence, Saltelli's A/B/A_B^i), the seeded generator behind them,
 * the application of one run's values to a seat, model and pulse, the
 * estimators of a finished study (Sobol indices with bootstrap intervals,
 * standardised regression coefficients) and the reader of a study's CSV.
 * No terminal, no printing, no processes: `torsolab sweep` (cli/cmd_sweep.c)
 * runs the points and writes the file.
 *
 * Values.  Every varied value is a tl_range (ranges.h): a range of a ranges
 * file by its name, or an address FILE:SECTION.KEY, so a study names a
 * value exactly as the ranges files do.  Values are in the files' units
 * (degrees, km/h, g, mm where the file says so), from low to high.
 *
 * Designs (run r = 0 .. nruns-1; x[r][i] the value of variable i):
 *   grid      full factorial of each variable's `levels` values
 *             low + l (high - low) / (levels - 1), l = 0 .. levels-1, rounded
 *             to 15 significant digits (0.786, not 0.7859999999999999); the
 *             first variable varies slowest (row-major order).
 *   lhs       Latin hypercube of n points (McKay, Beckman & Conover 1979):
 *             each variable's range cut in n equal strata, one point in each,
 *             the strata paired by independent random permutations;
 *             u = (perm_i[r] + U) / n, U uniform in [0,1) from the seeded
 *             generator (below).  Reproducible from the seed.
 *   sobol     the first n points of GSL's Sobol sequence (gsl_qrng_sobol,
 *             Bratley & Fox 1988; GSL skips the all-zero point) in nvars
 *             dimensions; deterministic (the seed is not used).
 *   saltelli  the design of Saltelli et al. 2010 (Comput Phys Commun 181:259,
 *             section 3) for first-order and total Sobol indices: two base
 *             matrices A and B of n rows (the first and last k columns of a
 *             2k-dimensional Sobol sequence after its first point, which
 *             is 0.5 in every dimension and would make A_0 = B_0, a row
 *             that says nothing; or with base_random, of the seeded
 *             generator), and for each variable i the matrix A_B^i,
 *             A with its column i from B.  Run j (k + 2) is A_j, run
 *             j (k + 2) + 1 is B_j, run j (k + 2) + 2 + i is (A_B^i)_j:
 *             each base row's k + 2 runs are consecutive, so any complete set
 *             of rows is analysable.  nruns = n (k + 2).
 * A unit value u in [0,1) maps to low + u (high - low) (uniform), or for a
 * range on a log scale (tl_range.scale) to low (high/low)^u (log-uniform;
 * a grid's levels then stand in geometric progression).
 *
 * Generator: xoshiro256** 1.0 (Blackman & Vigna 2018, "Scrambled linear
 * pseudorandom number generators", ACM TOMS 47:36), its state filled from the
 * 64-bit seed by splitmix64 (Steele, Lea & Flood 2014), as its authors
 * advise; doubles from the top 53 bits.  Written here (30 lines) rather than
 * taken from GSL so the streams are fixed by this file, whatever GSL version
 * is installed.
 */
#ifndef TL_STUDY_H
#define TL_STUDY_H

#include <stdint.h>
#include <stdio.h>
#include "impact.h"
#include "metrics.h"
#include "model.h"
#include "pulse.h"
#include "ranges.h"
#include "seat.h"
#include "status.h"

/* Most varied values: gsl_qrng_sobol's 40 dimensions. */
#define TL_STUDY_MAX_VARS 40
/* Most runs of one study (the file's run numbers stay below 2^31). */
#define TL_STUDY_MAX_RUNS 100000000L

/* ---- the generator ---------------------------------------------------- */

typedef struct tl_rng {
	uint64_t s[4];
} tl_rng;

void tl_rng_seed(tl_rng *g, uint64_t seed);
uint64_t tl_rng_next(tl_rng *g);
/* Uniform in [0,1): the top 53 bits times 2^-53. */
double tl_rng_uniform(tl_rng *g);
/* Uniform integer in [0, n), n >= 1, without modulo bias (rejection). */
uint64_t tl_rng_below(tl_rng *g, uint64_t n);

/* ---- designs ---------------------------------------------------------- */

typedef enum tl_design {
	TL_DESIGN_GRID,
	TL_DESIGN_LHS,
	TL_DESIGN_SOBOL,
	TL_DESIGN_SALTELLI,
	TL_DESIGN_OPTIMISE        /* the runs of a search (optimise.h), in the order run:
	                             a file's design, never built (tl_study_build refuses) */
} tl_design;

/* "grid", "lhs", "sobol", "saltelli", "optimise"; parse: 0 or -1 for an unknown name. */
const char *tl_design_name(tl_design d);
int tl_design_parse(const char *name, tl_design *d);

typedef struct tl_study_var {
	tl_range range;           /* where the value lives; low, high in file units */
	int levels;               /* grid: number of values (>= 2); else unused */
} tl_study_var;

typedef struct tl_study {
	tl_design design;
	int nvars;
	tl_study_var var[TL_STUDY_MAX_VARS];
	long n;                   /* lhs, sobol: points; saltelli: base rows; grid: unused */
	uint64_t seed;            /* lhs, saltelli with base_random */
	int base_random;          /* saltelli: A and B from the generator, not Sobol */
	long nruns;               /* tl_study_build */
	double *x;                /* tl_study_build: nruns x nvars, file units */
} tl_study;

/* An empty study of design d (n 0, seed 1, no values). */
void tl_study_init(tl_study *s, tl_design d);

/*
 * Add a varied value: the range r (its name and place) between low and
 * high (low < high, finite), with levels values on a grid.  TL_ERR_INVALID
 * for a second value of the same name, too many values, bad bounds.
 */
tl_status tl_study_add(tl_study *s, const tl_range *r, double low, double high, int levels,
		       tl_error *err);

/*
 * Compute every run's values into s->x (allocated; previous freed) and
 * s->nruns.  Checks the design: at least one value, n >= 1 where used
 * (saltelli: n >= 2), grid levels >= 2, the run count at most
 * TL_STUDY_MAX_RUNS (checked before it is multiplied out), Sobol
 * dimensions (nvars, or 2 nvars for a Saltelli base) at most 40.
 * Errors TL_ERR_INVALID, TL_ERR_NOMEM.
 */
tl_status tl_study_build(tl_study *s, tl_error *err);

/* Run r's nvars values (file units); r < s->nruns. */
const double *tl_study_point(const tl_study *s, long r);

/* Free s->x (safe twice). */
void tl_study_done(tl_study *s);

/*
 * The design's one-line description, as the study file's "# design:" line
 * writes it and tl_study_parse_design reads it back:
 *     "saltelli n=64 values=3 runs=320 seed=1 base=sobol"
 * (grid: n is the run count; base only for saltelli).
 */
void tl_study_format_design(const tl_study *s, char *buf, size_t size);

/*
 * A varied value as the command line gives it, "NAME=LOW:HIGH[:N][:log]"
 * (levels N when levels > 0; :log for a log scale), and as a study file's
 * header describes it, "NAME: seat [backrest] mass from 8 to 12 kg" with
 * ", log-uniform" after a log range (tl_study_value_is_log reads that back
 * from the text after "# value ").  Bounds with tl_csv_real_exact's digits.
 */
void tl_study_format_vary(const tl_range *r, int levels, char *buf, size_t size);
void tl_study_format_value(const tl_range *r, char *buf, size_t size);
#define TL_STUDY_LOG_MARK ", log-uniform"
int tl_study_value_is_log(const char *value_line);

/* What a "# design:" line says (the text after "design: "). */
typedef struct tl_design_info {
	tl_design design;
	long n, nruns;
	int nvars;
	uint64_t seed;
} tl_design_info;

tl_status tl_study_parse_design(const char *text, tl_design_info *out, tl_error *err);

/* ---- one run ---------------------------------------------------------- */

/*
 * Set run r's values in the seat s, the model m and the pulse p (the
 * caller's copies, changed in place), then check what changed as a file
 * reader would (tl_seat_validate, tl_model_validate, tl_pulse_setup).
 * Errors (TL_ERR_INVALID) name the value: "range 'backset': ...".
 */
tl_status tl_study_apply(const tl_study *s, long r, tl_seat *seat, tl_model *m, tl_pulse *p,
			 tl_error *err);
/* The same with the values x[0 .. s->nvars-1] (file units) of any point. */
tl_status tl_study_apply_values(const tl_study *s, const double *x, tl_seat *seat, tl_model *m,
				tl_pulse *p, tl_error *err);

/*
 * One rear impact as `impact --metrics` and `compare --csv` run it:
 * tl_impact_alloc (place, settle), tl_impact_run with the pulse,
 * tl_metrics_compute - the same figures, bit for bit, from a figures-only
 * run (o with figures_only set, impact.h).  ws: the caller's workspace, kept from run to run
 * (*ws NULL: allocated here; set up again with tl_impact_setup when not,
 * which gives the same figures without the allocation; the caller frees
 * it with tl_impact_free), or NULL: one for this run alone.  Errors of
 * any step pass up (divergence: TL_ERR_DIVERGED with "integration diverged
 * at t = ...").
 */
tl_status tl_study_impact(const tl_model *m, const tl_seat *seat, const tl_pulse *p,
			  const tl_impact_opts *o, tl_impact **ws, tl_impact_metrics *out,
			  tl_error *err);

/* ---- estimators ------------------------------------------------------- */

typedef struct tl_sobol_index {
	double s1, s1_lo, s1_hi;  /* first order, and its bootstrap interval */
	double st, st_lo, st_hi;  /* total */
} tl_sobol_index;

/*
 * Sobol indices of k variables from a Saltelli design's outputs: yA[j],
 * yB[j] and yAB[j k + i] = f((A_B^i)_j), j = 0 .. n-1.  With V the variance
 * of the 2n outputs of A and B together,
 *     S_i  = (1/n) sum_j yB_j (yAB_ji - yA_j) / V
 *            (Saltelli et al. 2010, Table 2 (b), after Saltelli 2002),
 *     ST_i = (1/(2n)) sum_j (yA_j - yAB_ji)^2 / V
 *            (Jansen 1999, Comput Phys Commun 117:35; Saltelli 2010 Table 2 (f)).
 * Intervals: nboot bootstrap resamples of the n base rows with replacement
 * (Efron's percentile interval; Archer, Saltelli & Sobol 1997), drawn from
 * the generator seeded with seed, at confidence level (0.95: the 2.5 % and
 * 97.5 % quantiles).  *variance gets V.  Every y must be finite (a failed
 * run's row is the caller's to leave out, whole).  TL_ERR_INVALID for n < 2
 * or V = 0 (the output does not vary), TL_ERR_NOMEM.
 */
tl_status tl_sobol_estimate(long n, int k, const double *yA, const double *yB,
			    const double *yAB, int nboot, uint64_t seed, double level,
			    tl_sobol_index *out, double *variance, tl_error *err);

/*
 * Standardised regression coefficients of y on the k columns of x (n rows,
 * x[r k + i]): the least-squares fit y = b0 + sum b_i x_i (GSL
 * gsl_multifit_linear), SRC_i = b_i sd(x_i) / sd(y), and R^2 of the fit
 * (Saltelli et al. 2008, Global Sensitivity Analysis: The Primer, 1.2.5:
 * for a near-linear output, R^2 near 1, SRC_i^2 is the share of the
 * variance due to x_i).  TL_ERR_INVALID for n <= k + 1, a constant column
 * or output; TL_ERR_NOMEM.
 */
tl_status tl_src_estimate(long n, int k, const double *x, const double *y, double *src,
			  double *r2, tl_error *err);

/*
 * qsort's comparison of two doubles (NaN not ordered: keep them out), and
 * the q-quantile of sorted v[0..n-1], n >= 1, linear between order
 * statistics (Hyndman & Fan 1996 type 7; q = 0.5 gives the median).
 */
int tl_compare_double(const void *a, const void *b);
double tl_quantile_sorted(const double *v, long n, double q);

/*
 * The Wilson score interval of a binomial proportion, k successes in n
 * trials (the share of a study's runs that meet a criterion), at confidence
 * level (0.95): with p = k/n and z the standard normal quantile of
 * (1 + level)/2 (GSL gsl_cdf_ugaussian_Pinv),
 *     (p + z^2/2n -+ z sqrt(p (1 - p)/n + z^2/4n^2)) / (1 + z^2/n)
 * (Wilson 1927, J Am Stat Assoc 22:209; Newcombe 1998, Stat Med 17:857,
 * method 3: unlike p -+ z sqrt(p(1-p)/n) it stays in [0, 1] and does not
 * collapse to a point at k = 0 or k = n).  TL_ERR_INVALID for n < 1,
 * k outside 0..n or level outside (0, 1).
 */
tl_status tl_wilson_interval(long k, long n, double level, double *lo, double *hi,
			     tl_error *err);

/*
 * Rejection ABC's summary of one study (Pritchard et al. 1999; Beaumont,
 * Zhang & Balding 2002): the runs are draws from the prior (every design
 * here samples each value uniformly over its range; a grid only on its
 * levels), the accepted ones (accept[r] = 1; 0 rejected; -1 a run that
 * failed, left out of both counts) are draws from the approximate
 * posterior.  For each of the k values (x[r k + i]) over [lo[i], hi[i]]:
 * the accepted runs' mean, standard deviation (n - 1), minimum, maximum
 * and the 5, 25, 50, 75, 95 % quantiles (type 7: linear between order
 * statistics, Hyndman & Fan 1996), and, with nbins > 0, counts of all and
 * of accepted runs in nbins equal bins of the range (a value on hi in the
 * last bin).  With no accepted run the statistics are NaN.
 * TL_ERR_INVALID for k < 1, n < 0, a range with lo >= hi, nbins < 0;
 * TL_ERR_NOMEM.
 */
typedef struct tl_abc_value {
	double mean, sd, min, max;
	double q[5];              /* 5, 25, 50, 75, 95 % */
	long *prior_bin, *post_bin;   /* nbins counts each (owned: tl_abc_done) */
} tl_abc_value;

typedef struct tl_abc {
	long nruns, nfailed, naccepted;   /* runs ok = nruns - nfailed */
	double fraction;          /* naccepted / (nruns - nfailed), NaN with none ok */
	int k, nbins;
	tl_abc_value *v;          /* k values */
} tl_abc;

tl_status tl_abc_summarise(long n, int k, const double *x, const signed char *accept,
			   const double *lo, const double *hi, int nbins, tl_abc *out,
			   tl_error *err);
void tl_abc_done(tl_abc *a);

/* ---- the study file (CSV) --------------------------------------------- */

/*
 * A study's CSV as `torsolab sweep` writes it: "# " comment lines (the
 * header; a "# incomplete: ..." line may end an interrupted file), one
 * line of column names starting "run,", then one row per run beginning
 * with its run number.  Fields as RFC 4180: a field holding a comma, a
 * quote or a line break is quoted, quotes doubled (only the status column
 * ever is).  Lines keep their text without the line break.
 */
typedef struct tl_study_row {
	long run;
	int line;                 /* line number in the file */
	char *text;               /* the whole row, in the file's buffer */
} tl_study_row;

typedef struct tl_study_file {
	char path[TL_PATH_MAX];
	char *buf;                /* the file, lines cut at their breaks */
	int nheader;
	char **header;            /* comment lines, "# " kept */
	int *header_line;
	char *columns;            /* the column line */
	int columns_line;
	int ncols;
	long nrows;
	tl_study_row *row;        /* in file order */
} tl_study_file;

/*
 * Read a study file: errors "FILE:LINE: ..." (TL_ERR_IO, TL_ERR_INVALID for
 * no column line, a row whose run number is not a number, a field count
 * other than the columns'); a "# incomplete" line is read as a header line.
 */
tl_status tl_study_file_read(const char *path, tl_study_file *f, tl_error *err);
void tl_study_file_done(tl_study_file *f);

/* The header line starting with prefix ("# design: "), or NULL. */
const char *tl_study_file_header(const tl_study_file *f, const char *prefix);

/* A study file's lines are split by tl_csv_split (core/csv.h, TL_CSV_QUOTES). */

/* ---- checksums -------------------------------------------------------- */

/*
 * FNV-1a 64 (Fowler, Noll, Vo; offset basis 14695981039346656037, prime
 * 1099511628211) of a file's bytes: the study file's record of which
 * inputs made it.  Not a cryptographic hash: it tells files apart, it does
 * not authenticate them.  TL_ERR_IO when it cannot be read.
 */
uint64_t tl_fnv1a64(const void *data, size_t len);
tl_status tl_file_fnv1a64(const char *path, uint64_t *hash, tl_error *err);

#endif
