/*
 * study.c - designs of runs, their generator, one run's values and the
 * study file (study.h, which gives the equations and references; the
 * estimators: study_estimate.c).  Values are in the files' units throughout; the unit cube's
 * points come from the generator or from GSL's Sobol sequence and are
 * mapped to [low, high) last.
 */
#include "config.h"
#include "study.h"
#include "splitmix.h"
#include "csv.h"
#include "fileio.h"

#include <errno.h>
#include <gsl/gsl_qrng.h>
#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- the generator: splitmix64 seeding xoshiro256** -------------------- */

void
tl_rng_seed(tl_rng *g, uint64_t seed)
{
	uint64_t x = seed;

	for (int i = 0; i < 4; i++)
		g->s[i] = tl_splitmix64(&x);
}

static uint64_t
rotl(uint64_t x, int k)
{
	return (x << k) | (x >> (64 - k));
}

uint64_t
tl_rng_next(tl_rng *g)
{
	uint64_t *s = g->s;
	uint64_t r = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;

	s[2] ^= s[0];
	s[3] ^= s[1];
	s[1] ^= s[2];
	s[0] ^= s[3];
	s[2] ^= t;
	s[3] = rotl(s[3], 45);
	return r;
}

double
tl_rng_uniform(tl_rng *g)
{
	return (double)(tl_rng_next(g) >> 11) * 0x1.0p-53;
}

uint64_t
tl_rng_below(tl_rng *g, uint64_t n)
{
	/* reject the top partial copy of [0, n) so every residue is equally likely */
	uint64_t limit = UINT64_MAX - UINT64_MAX % n, v;

	do
		v = tl_rng_next(g);
	while (v >= limit);
	return v % n;
}

/* ---- designs ------------------------------------------------------------- */

static const char *const design_names[] = { "grid", "lhs", "sobol", "saltelli", "optimise" };
#define NDESIGNS 5

const char *
tl_design_name(tl_design d)
{
	return (unsigned)d < NDESIGNS ? design_names[d] : "?";
}

int
tl_design_parse(const char *name, tl_design *d)
{
	for (int i = 0; i < NDESIGNS; i++)
		if (strcmp(name, design_names[i]) == 0) {
			*d = (tl_design)i;
			return 0;
		}
	return -1;
}

void
tl_study_init(tl_study *s, tl_design d)
{
	memset(s, 0, sizeof *s);
	s->design = d;
	s->seed = 1;
}

/*
 * x to 15 significant digits: a grid's levels come a few units in the last
 * place from the round numbers of their progression (0.72 + 3 x 0.022 as
 * 0.7859999999999999; a log grid's 3.3e3 x 10 from exp and log as
 * 32999.99999999998); this puts them back where a reader (and a seat file
 * with the same value) expects them, within the 1e-15 no figure resolves.
 */
static double
round_sig15(double x)
{
	double e, f;

	if (!(x != 0.0) || !isfinite(x))
		return x;
	e = floor(log10(fabs(x)));
	f = pow(10.0, 14.0 - e);
	/* exact when both are powers of ten within double's range of integers */
	return isfinite(x * f) && fabs(x * f) < 9e15 ? round(x * f) / f : x;
}

tl_status
tl_study_add(tl_study *s, const tl_range *r, double low, double high, int levels,
	     tl_error *err)
{
	tl_study_var *v;

	for (int i = 0; i < s->nvars; i++) {
		const tl_range *o = &s->var[i].range;
		if (strcmp(o->name, r->name) == 0)
			return tl_error_set(err, TL_ERR_INVALID, "'%s' is varied twice", r->name);
		/* two names of one value (backset, seat.head_restraint.backset): the
		 * second would overwrite the first in every run */
		if (o->file == r->file)
			for (int a = 0; a < o->nsections; a++)
				for (int b = 0; b < r->nsections; b++)
					if (strcmp(o->section[a], r->section[b]) == 0 &&
					    strcmp(o->key[a], r->key[b]) == 0)
						return tl_error_set(
							err, TL_ERR_INVALID,
							"'%s' and '%s' both set [%s] %s: one value, "
							"varied twice", o->name, r->name, r->section[b],
							r->key[b]);
	}
	if (s->nvars == TL_STUDY_MAX_VARS)
		return tl_error_set(err, TL_ERR_INVALID, "more than %d varied values",
				    TL_STUDY_MAX_VARS);
	if (!(isfinite(low) && isfinite(high) && low < high))
		return tl_error_set(err, TL_ERR_INVALID, "'%s': LOW %g must be below HIGH %g",
				    r->name, low, high);
	if (r->scale == TL_SCALE_LOG && !(low > 0.0))
		return tl_error_set(err, TL_ERR_INVALID, "'%s': a log scale needs LOW > 0 (LOW %g)",
				    r->name, low);
	v = &s->var[s->nvars++];
	v->range = *r;
	v->range.low = low;
	v->range.high = high;
	v->levels = levels;
	return TL_OK;
}

/*
 * n points of the dim-dimensional Sobol sequence into u (rows of stride),
 * after skipping `skip` points.
 */
static tl_status
fill_sobol(double *u, long n, int dim, int stride, int skip, tl_error *err)
{
	gsl_qrng *q = gsl_qrng_alloc(gsl_qrng_sobol, (unsigned)dim);

	if (q == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory (Sobol sequence)");
	for (int j = 0; j < skip; j++)
		gsl_qrng_get(q, u);
	for (long j = 0; j < n; j++)
		gsl_qrng_get(q, u + (size_t)j * (size_t)stride);
	gsl_qrng_free(q);
	return TL_OK;
}

static tl_status
fill_lhs(double *u, long n, int k, uint64_t seed, tl_error *err)
{
	long *perm = malloc((size_t)n * sizeof *perm);
	tl_rng g;

	if (perm == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory (Latin hypercube)");
	tl_rng_seed(&g, seed);
	for (int i = 0; i < k; i++) {
		/* Fisher-Yates: a uniform permutation of the n strata */
		for (long j = 0; j < n; j++)
			perm[j] = j;
		for (long j = n - 1; j > 0; j--) {
			long m = (long)tl_rng_below(&g, (uint64_t)j + 1), t = perm[j];
			perm[j] = perm[m];
			perm[m] = t;
		}
		for (long j = 0; j < n; j++)
			u[(size_t)j * k + i] = (perm[j] + tl_rng_uniform(&g)) / (double)n;
	}
	free(perm);
	return TL_OK;
}

tl_status
tl_study_build(tl_study *s, tl_error *err)
{
	const int k = s->nvars;
	long nruns = 1;
	double *u = NULL;
	tl_status st = TL_OK;

	tl_study_done(s);
	if (k <= 0 || k > TL_STUDY_MAX_VARS)
		return tl_error_set(err, TL_ERR_INVALID, "nothing varied (--vary NAME or --ranges)");
	switch (s->design) {
	case TL_DESIGN_GRID:
		/* the product of the levels, checked before each multiplication */
		for (int i = 0; i < k; i++) {
			if (s->var[i].levels < 2)
				return tl_error_set(err, TL_ERR_INVALID,
						    "'%s': a grid needs at least 2 levels, not %d",
						    s->var[i].range.name, s->var[i].levels);
			if (nruns > TL_STUDY_MAX_RUNS / s->var[i].levels)
				return tl_error_set(err, TL_ERR_INVALID,
						    "the grid has more than %ld runs",
						    TL_STUDY_MAX_RUNS);
			nruns *= s->var[i].levels;
		}
		break;
	case TL_DESIGN_LHS:
	case TL_DESIGN_SOBOL:
		if (s->n < 1 || s->n > TL_STUDY_MAX_RUNS)
			return tl_error_set(err, TL_ERR_INVALID, "%s: the number of points must be "
					    "from 1 to %ld, not %ld", tl_design_name(s->design),
					    TL_STUDY_MAX_RUNS, s->n);
		nruns = s->n;
		break;
	case TL_DESIGN_SALTELLI:
		if (s->n < 2 || s->n > TL_STUDY_MAX_RUNS / (k + 2))
			return tl_error_set(err, TL_ERR_INVALID,
					    "saltelli: the base rows must be from 2 to %ld for %d "
					    "values, not %ld", TL_STUDY_MAX_RUNS / (k + 2), k, s->n);
		if (!s->base_random && 2 * k > TL_STUDY_MAX_VARS)
			return tl_error_set(err, TL_ERR_INVALID,
					    "saltelli: a Sobol base for %d values needs %d dimensions, "
					    "more than gsl_qrng_sobol's %d (at most %d values, or a "
					    "random base)", k, 2 * k, TL_STUDY_MAX_VARS,
					    TL_STUDY_MAX_VARS / 2);
		nruns = s->n * (k + 2);
		break;
	case TL_DESIGN_OPTIMISE:
		return tl_error_set(err, TL_ERR_INVALID,
				    "optimise: the runs come from the search, not from a design");
	}
	s->x = malloc((size_t)nruns * (size_t)k * sizeof *s->x);
	if (s->x == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory (%ld runs)", nruns);
	if (s->design == TL_DESIGN_GRID) {
		for (long r = 0; r < nruns; r++) {
			long rest = r;
			/* the last variable varies fastest; the top level is high itself */
			for (int i = k - 1; i >= 0; i--) {
				const tl_study_var *v = &s->var[i];
				int l = (int)(rest % v->levels);
				rest /= v->levels;
				s->x[(size_t)r * k + i] =
					l == v->levels - 1
						? v->range.high
						: round_sig15(tl_scale_at(v->range.scale, v->range.low,
									  v->range.high,
									  (double)l / (v->levels - 1)));
			}
		}
		s->nruns = nruns;
		return TL_OK;
	}
	if (s->design == TL_DESIGN_SALTELLI) {
		/* the base: n rows of 2k unit values, A the first k, B the last k */
		u = malloc((size_t)s->n * 2 * (size_t)k * sizeof *u);
		if (u == NULL) {
			tl_study_done(s);
			return tl_error_set(err, TL_ERR_NOMEM, "out of memory (Saltelli base)");
		}
		if (s->base_random) {
			tl_rng g;
			tl_rng_seed(&g, s->seed);
			for (size_t j = 0; j < (size_t)s->n * 2 * k; j++)
				u[j] = tl_rng_uniform(&g);
		} else {
			st = fill_sobol(u, s->n, 2 * k, 2 * k, 1, err);
		}
		for (long j = 0; st == TL_OK && j < s->n; j++) {
			const double *a = u + (size_t)j * 2 * k, *b = a + k;
			for (int m = 0; m < k + 2; m++) {
				double *x = s->x + ((size_t)j * (k + 2) + m) * k;
				for (int i = 0; i < k; i++)
					x[i] = m == 1 || (m >= 2 && m - 2 == i) ? b[i] : a[i];
			}
		}
	} else {
		/* lhs, sobol: unit points straight into x, mapped below */
		st = s->design == TL_DESIGN_LHS ? fill_lhs(s->x, nruns, k, s->seed, err)
						: fill_sobol(s->x, nruns, k, k, 0, err);
	}
	free(u);
	if (st != TL_OK) {
		tl_study_done(s);
		return st;
	}
	for (long r = 0; r < nruns; r++)
		for (int i = 0; i < k; i++) {
			const tl_range *g = &s->var[i].range;
			double *x = &s->x[(size_t)r * k + i];
			*x = tl_scale_at(g->scale, g->low, g->high, *x);
		}
	s->nruns = nruns;
	return TL_OK;
}

void
tl_study_format_design(const tl_study *s, char *buf, size_t size)
{
	long n = s->design == TL_DESIGN_GRID ? s->nruns : s->n;
	int len = snprintf(buf, size, "%s n=%ld values=%d runs=%ld seed=%" PRIu64,
			   tl_design_name(s->design), n, s->nvars, s->nruns, s->seed);

	if (s->design == TL_DESIGN_SALTELLI && len > 0 && (size_t)len < size)
		snprintf(buf + len, size - (size_t)len, " base=%s",
			 s->base_random ? "random" : "sobol");
}

void
tl_study_format_vary(const tl_range *r, int levels, char *buf, size_t size)
{
	char lo[40], hi[40], n[24] = "";

	tl_csv_real_exact(r->low, lo, sizeof lo);
	tl_csv_real_exact(r->high, hi, sizeof hi);
	if (levels > 0)
		snprintf(n, sizeof n, ":%d", levels);
	snprintf(buf, size, "%s=%s:%s%s%s", r->name, lo, hi, n,
		 r->scale == TL_SCALE_LOG ? ":log" : "");
}

void
tl_study_format_value(const tl_range *r, char *buf, size_t size)
{
	char lo[40], hi[40];
	const char *unit = tl_range_unit(r);
	size_t len;

	tl_csv_real_exact(r->low, lo, sizeof lo);
	tl_csv_real_exact(r->high, hi, sizeof hi);
	snprintf(buf, size, "%s: %s [%s]", r->name, tl_range_file_name(r->file), r->section[0]);
	for (int k = 1; k < r->nsections; k++) {
		len = strlen(buf);
		snprintf(buf + len, size - len, ", [%s]", r->section[k]);
	}
	len = strlen(buf);
	snprintf(buf + len, size - len, " %s from %s to %s%s%s%s", r->key[0], lo, hi,
		 unit[0] ? " " : "", unit, r->scale == TL_SCALE_LOG ? TL_STUDY_LOG_MARK : "");
}

int
tl_study_value_is_log(const char *value_line)
{
	size_t n = strlen(value_line), m = strlen(TL_STUDY_LOG_MARK);

	/* the mark ends the description; the application's files add "(label); on screen X" */
	return strstr(value_line, TL_STUDY_LOG_MARK " (") != NULL ||
	       (n >= m && strcmp(value_line + n - m, TL_STUDY_LOG_MARK) == 0);
}

tl_status
tl_study_parse_design(const char *text, tl_design_info *out, tl_error *err)
{
	char name[16];
	long n, nruns;
	int k;
	uint64_t seed;

	memset(out, 0, sizeof *out);
	if (sscanf(text, "%15s n=%ld values=%d runs=%ld seed=%" SCNu64, name, &n, &k, &nruns,
		   &seed) != 5 ||
	    tl_design_parse(name, &out->design) != 0 || n < 1 || k < 1 ||
	    k > TL_STUDY_MAX_VARS || nruns < 1 || nruns > TL_STUDY_MAX_RUNS)
		return tl_error_set(err, TL_ERR_INVALID, "not a design line: '%s'", text);
	if (out->design == TL_DESIGN_SALTELLI && nruns != n * (k + 2))
		return tl_error_set(err, TL_ERR_INVALID,
				    "saltelli: %ld runs is not n (values + 2) = %ld", nruns,
				    n * (k + 2));
	out->n = n;
	out->nvars = k;
	out->nruns = nruns;
	out->seed = seed;
	return TL_OK;
}

/* ---- one run ------------------------------------------------------------- */

tl_status
tl_study_apply(const tl_study *s, long r, tl_seat *seat, tl_model *m, tl_pulse *p,
	       tl_error *err)
{
	return tl_study_apply_values(s, tl_study_point(s, r), seat, m, p, err);
}

tl_status
tl_study_apply_values(const tl_study *s, const double *x, tl_seat *seat, tl_model *m,
		      tl_pulse *p, tl_error *err)
{
	int pulse = 0, model = 0, in_seat = 0;
	tl_status st;

	for (int i = 0; i < s->nvars; i++) {
		const tl_range *g = &s->var[i].range;
		st = tl_range_set_in(g, seat, m, p, x[i], err);
		if (st != TL_OK)
			return st;
		pulse |= g->file == TL_RANGE_PULSE;
		model |= g->file == TL_RANGE_MODEL;
		in_seat |= g->file == TL_RANGE_SEAT;
	}
	if (in_seat && (st = tl_seat_validate(seat, err)) != TL_OK)
		return st;
	if (model && (st = tl_model_validate(m, err)) != TL_OK)
		return st;
	if (pulse && (st = tl_pulse_setup(p, err)) != TL_OK)
		return st;
	return TL_OK;
}

static double
pulse_accel(const void *p, double t)
{
	return tl_pulse_accel(p, t);
}

tl_status
tl_study_impact(const tl_model *m, const tl_seat *seat, const tl_pulse *p,
		const tl_impact_opts *o, tl_impact **ws, tl_impact_metrics *out, tl_error *err)
{
	tl_impact *own = NULL, **w = ws ? ws : &own;
	tl_impact_opts fo = *o;
	tl_status st;

	fo.figures_only = 1;   /* the figures are all a study keeps (impact.h) */
	st = *w ? tl_impact_setup(*w, m, seat, &fo, err) : tl_impact_alloc(m, seat, &fo, w, err);

	if (st == TL_OK)
		st = tl_impact_run(*w, pulse_accel, p, err);
	if (st == TL_OK)
		st = tl_metrics_compute(*w, out, err);
	tl_impact_free(own);
	return st;
}

/* ---- the study file ------------------------------------------------------ */

void
tl_study_file_done(tl_study_file *f)
{
	free(f->buf);
	free(f->header);
	free(f->header_line);
	free(f->row);
	memset(f, 0, sizeof *f);
}

/* Fields of a line (quoted, kept verbatim: csv.h); < 0 for an open quote. */
static int
count_fields(char *line)
{
	int n = tl_csv_split(line, NULL, 0, TL_CSV_QUOTES);

	return n < 0 ? -1 : n;
}

tl_status
tl_study_file_read(const char *path, tl_study_file *f, tl_error *err)
{
	size_t len, nlines = 1;
	char *p;
	int line = 0;
	tl_status st;

	memset(f, 0, sizeof *f);
	snprintf(f->path, sizeof f->path, "%s", path);
	st = tl_file_read(path, &f->buf, &len, err);
	if (st != TL_OK)
		return st;
	st = tl_text_check_nul(f->buf, len, path, err);
	if (st != TL_OK) {
		tl_study_file_done(f);
		return st;
	}
	for (size_t i = 0; i < len; i++)
		nlines += f->buf[i] == '\n';
	f->header = malloc(nlines * sizeof *f->header);
	f->header_line = malloc(nlines * sizeof *f->header_line);
	f->row = malloc(nlines * sizeof *f->row);
	if (f->header == NULL || f->header_line == NULL || f->row == NULL) {
		tl_study_file_done(f);
		return tl_error_at(err, TL_ERR_NOMEM, path, 0, "out of memory");
	}
	for (p = f->buf; *p;) {
		char *e = strchr(p, '\n'), *next = e ? e + 1 : p + strlen(p);
		if (e) {
			*e = '\0';
			if (e > p && e[-1] == '\r')
				e[-1] = '\0';
		}
		line++;
		if (p[0] == '#') {
			f->header[f->nheader] = p;
			f->header_line[f->nheader++] = line;
		} else if (p[0] == '\0') {
			/* a blank line (an editor's last) carries nothing */
		} else if (f->columns == NULL) {
			if (strncmp(p, "run,", 4) != 0) {
				st = tl_error_at(err, TL_ERR_INVALID, path, line,
						 "expected the column line 'run,...'");
				break;
			}
			f->columns = p;
			f->columns_line = line;
			f->ncols = count_fields(p);
		} else {
			char *end;
			long run;
			errno = 0;
			run = strtol(p, &end, 10);
			if (end == p || *end != ',' || errno != 0 || run < 0 ||
			    run >= TL_STUDY_MAX_RUNS) {
				st = tl_error_at(err, TL_ERR_INVALID, path, line,
						 "a row must start with its run number");
				break;
			}
			if (count_fields(p) != f->ncols) {
				st = tl_error_at(err, TL_ERR_INVALID, path, line,
						 "%d fields, the columns are %d (a cut row?)",
						 count_fields(p), f->ncols);
				break;
			}
			f->row[f->nrows].run = run;
			f->row[f->nrows].line = line;
			f->row[f->nrows++].text = p;
		}
		p = next;
	}
	if (st == TL_OK && f->columns == NULL)
		st = tl_error_at(err, TL_ERR_INVALID, path, line ? line : 1,
				 "no column line 'run,...': not a study file");
	if (st != TL_OK)
		tl_study_file_done(f);
	return st;
}

const char *
tl_study_file_header(const tl_study_file *f, const char *prefix)
{
	size_t n = strlen(prefix);

	for (int i = 0; i < f->nheader; i++)
		if (strncmp(f->header[i], prefix, n) == 0)
			return f->header[i];
	return NULL;
}

/* ---- checksums ----------------------------------------------------------- */

uint64_t
tl_fnv1a64(const void *data, size_t len)
{
	const unsigned char *b = data;
	uint64_t h = 14695981039346656037u;

	for (size_t i = 0; i < len; i++) {
		h ^= b[i];
		h *= 1099511628211u;
	}
	return h;
}

tl_status
tl_file_fnv1a64(const char *path, uint64_t *hash, tl_error *err)
{
	char *buf;
	size_t len;
	tl_status st = tl_file_read(path, &buf, &len, err);

	if (st != TL_OK)
		return st;
	*hash = tl_fnv1a64(buf, len);
	free(buf);
	return TL_OK;
}

const double *
tl_study_point(const tl_study *s, long r)
{
	return s->x + (size_t)r * (size_t)s->nvars;
}

void
tl_study_done(tl_study *s)
{
	free(s->x);
	s->x = NULL;
	s->nruns = 0;
}
