/*
 * sweep_files.c - `torsolab sweep` on finished study files: --merge joins
 * shards (every run exactly once, the headers alike), --analyse gives
 * Sobol indices or SRCs (core/study.h), --accept the runs that meet the
 * paper's goal (rejection ABC).  The study itself is cmd_sweep.c's.
 */
#include "config.h"
#include "cli.h"
#include "sweep.h"
#include "../core/csv.h"
#include "../core/datapath.h"
#include "../core/fileio.h"
#include "../core/impact.h"
#include "../core/metrics.h"
#include "../core/paper.h"
#include "../core/pulse.h"
#include "../core/ranges.h"
#include "../core/seat.h"
#include "../core/study.h"

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <inttypes.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>


/* ---- merge ------------------------------------------------------------------------ */

/*
 * Long on purpose: the shards read and checked against the first, every run
 * found once, then the merged file written in run order.
 */
int
sweep_merge(const sweep_args *a, int nfiles, char **files)
{
	tl_study_file *f = calloc((size_t)nfiles, sizeof *f);
	char *ref = NULL;
	const char *dl;
	tl_design_info di;
	struct where { int file, line; } *seen = NULL;
	tl_atomic_file af;
	FILE *fp = stdout;
	tl_error err;
	int rc = 0, nread = 0;
	long missing = 0;

	memset(&af, 0, sizeof af);
	if (f == NULL) {
		cli_error("out of memory");
		return TL_EXIT_SOFTWARE;
	}
	for (int i = 0; i < nfiles; i++, nread++) {
		char *h;
		if (tl_study_file_read(files[i], &f[i], &err) != TL_OK) {
			rc = cli_fail(&err);
			goto done;
		}
		h = sweep_header_text(&f[i], 1);
		if (h == NULL) {
			rc = TL_EXIT_SOFTWARE;
			goto done;
		}
		if (i == 0) {
			ref = h;
			continue;
		}
		if (strcmp(h, ref) != 0) {
			const char *la;
			int line = sweep_first_difference(h, ref, &la);
			cli_error("%s: its header differs from %s's at header line %d (%.*s): not "
				  "shards of one study", files[i], files[0], line,
				  (int)strcspn(la, "\n"), la);
			free(h);
			rc = TL_EXIT_DATAERR;
			nread++;
			goto done;
		}
		free(h);
	}
	dl = tl_study_file_header(&f[0], "# design: ");
	if (dl == NULL || tl_study_parse_design(dl + 10, &di, &err) != TL_OK) {
		cli_error("%s: %s", files[0], dl ? err.text : "no '# design:' line");
		rc = TL_EXIT_DATAERR;
		goto done;
	}
	seen = calloc((size_t)di.nruns, sizeof *seen);
	if (seen == NULL) {
		rc = TL_EXIT_SOFTWARE;
		goto done;
	}
	for (int i = 0; i < nfiles; i++)
		for (long k = 0; k < f[i].nrows; k++) {
			long run = f[i].row[k].run;
			if (run >= di.nruns) {
				cli_error("%s:%d: run %ld is beyond the design's %ld runs", files[i],
					  f[i].row[k].line, run, di.nruns);
				rc = TL_EXIT_DATAERR;
				goto done;
			}
			if (seen[run].line) {
				cli_error("%s:%d: run %ld is also at %s:%d", files[i], f[i].row[k].line,
					  run, files[seen[run].file], seen[run].line);
				rc = TL_EXIT_DATAERR;
				goto done;
			}
			seen[run].file = i;
			seen[run].line = f[i].row[k].line;
		}
	for (long r = 0; r < di.nruns; r++)
		missing += seen[r].line == 0;
	if (missing) {
		char list[256] = "";
		size_t used = 0;
		long named = 0;
		for (long r = 0; r < di.nruns && named < MERGE_NAMED; r++)
			if (seen[r].line == 0 && used < sizeof list) {
				used += (size_t)snprintf(list + used, sizeof list - used, "%s%ld",
							 named ? ", " : "", r);
				named++;
			}
		if (missing > named && used < sizeof list)
			snprintf(list + used, sizeof list - used, " and %ld more", missing - named);
		cli_error("%ld of %ld runs are in none of the files: run %s", missing, di.nruns,
			  list);
		rc = TL_EXIT_DATAERR;
		goto done;
	}
	if (a->out) {
		if (tl_file_atomic_begin(&af, a->out, a->force, &err) != TL_OK) {
			cli_error("%s", err.text);
			rc = TL_EXIT_CANTCREAT;
			goto done;
		}
		fp = af.fp;
	}
	fputs(ref, fp);
	for (long r = 0; r < di.nruns; r++) {
		const tl_study_file *g = &f[seen[r].file];
		/* rows of a file are few lookups apart: find by line */
		for (long k = 0; k < g->nrows; k++)
			if (g->row[k].run == r) {
				fprintf(fp, "%s\n", g->row[k].text);
				break;
			}
	}
	if (a->out) {
		if (tl_file_atomic_commit(&af, &err) != TL_OK) {
			cli_error("%s", err.text);
			rc = TL_EXIT_CANTCREAT;
		}
	} else if (fflush(stdout) != 0) {
		rc = TL_EXIT_CANTCREAT;
	}
done:
	for (int i = 0; i < nread && i < nfiles; i++)
		tl_study_file_done(&f[i]);
	free(f);
	free(ref);
	free(seen);
	return rc;
}

/* ---- reading a finished study ------------------------------------------------------ */

int
sweep_study_open(const char *path, sweep_study_in *s)
{
	tl_error err;

	memset(s, 0, sizeof *s);
	if (tl_study_file_read(path, &s->f, &err) != TL_OK)
		return cli_fail(&err);
	s->design_line = tl_study_file_header(&s->f, "# design: ");
	if (s->design_line == NULL ||
	    tl_study_parse_design(s->design_line + 10, &s->di, &err) != TL_OK) {
		cli_error("%s: %s", path, s->design_line ? err.text : "no '# design:' line");
		tl_study_file_done(&s->f);
		return TL_EXIT_DATAERR;
	}
	s->nc = s->f.ncols;
	s->k = s->di.nvars;
	s->names = malloc((size_t)s->nc * sizeof *s->names);
	s->fld = malloc((size_t)s->nc * sizeof *s->fld);
	s->cbuf = malloc(strlen(s->f.columns) + 1);
	if (s->names == NULL || s->fld == NULL || s->cbuf == NULL) {
		sweep_study_close(s);
		cli_error("out of memory");
		return TL_EXIT_SOFTWARE;
	}
	strcpy(s->cbuf, s->f.columns);
	tl_csv_split(s->cbuf, s->names, s->nc, TL_CSV_QUOTES);
	for (int i = 0; i < s->k && i < TL_STUDY_MAX_VARS && 1 + i < s->nc; i++) {
		char want[TL_NAME_MAX + 16];
		const char *h;
		snprintf(want, sizeof want, "# value %s: ", s->names[1 + i]);
		h = tl_study_file_header(&s->f, want);
		s->log_value[i] = h && tl_study_value_is_log(h);
		/* the last " from " (a section's label may hold the word) */
		for (const char *fr = h ? strstr(h, " from ") : NULL; fr; fr = strstr(fr + 1, " from "))
			s->have_range[i] = sscanf(fr, " from %lf to %lf", &s->lo[i], &s->hi[i]) == 2 &&
					   s->lo[i] < s->hi[i];
	}
	return 0;
}

char **
sweep_study_row(sweep_study_in *s, long i, int *rc)
{
	free(s->rbuf);
	s->rbuf = malloc(strlen(s->f.row[i].text) + 1);
	if (s->rbuf == NULL) {
		*rc = TL_EXIT_SOFTWARE;
		return NULL;
	}
	strcpy(s->rbuf, s->f.row[i].text);
	if (tl_csv_split(s->rbuf, s->fld, s->nc, TL_CSV_QUOTES) != s->nc) {
		cli_error("%s:%d: not %d fields", s->f.path, s->f.row[i].line, s->nc);
		*rc = TL_EXIT_DATAERR;
		return NULL;
	}
	return s->fld;
}

void
sweep_study_close(sweep_study_in *s)
{
	free(s->names);
	free(s->fld);
	free(s->cbuf);
	free(s->rbuf);
	tl_study_file_done(&s->f);
	memset(s, 0, sizeof *s);
}

/* ---- analyse ------------------------------------------------------------------------ */

/* A field as a number: 0, or -1 when it is empty or not one. */
static int
field_number(const char *s, double *v)
{
	return s[0] && tl_parse_real(s, v) == 0 ? 0 : -1;
}

/*
 * --analyse's Sobol indices of a Saltelli study: per metric column and value,
 * S1 and ST with bootstrap intervals over the whole base rows (val: nruns x
 * nc, ok: each run's status).  0, or TL_EXIT_SOFTWARE out of memory.
 */
static int
print_sobol(const sweep_args *a, const tl_design_info *di, char **names, const double *val,
	    const signed char *ok, int nc, int k)
{
	tl_error err;

	long n = di->n;
	double *yA = malloc((size_t)n * sizeof *yA), *yB = malloc((size_t)n * sizeof *yB);
	double *yAB = malloc((size_t)n * (size_t)k * sizeof *yAB);
	tl_sobol_index *ix = malloc((size_t)k * sizeof *ix);
	if (yA == NULL || yB == NULL || yAB == NULL || ix == NULL) {
		free(yA);
		free(yB);
		free(yAB);
		free(ix);
		return TL_EXIT_SOFTWARE;
	}
	printf("# first order: Saltelli et al. 2010 (Comput Phys Commun 181:259) Table 2 (b); "
	       "total: Jansen 1999; %d bootstrap resamples of the base rows, seed %" PRIu64
	       ", %.3g intervals; a base row counts only when its %d runs all ended ok\n",
	       a->nboot, a->seed, a->level, k + 2);
	printf("metric,value,S1,S1_low,S1_high,ST,ST_low,ST_high,base_rows,note\n");
	for (int c = k + 1; c < nc - 1; c++) {
		long m = 0;
		double var;
		for (long j = 0; j < n; j++) {
			long r0 = j * (k + 2);
			int whole = 1;
			for (int q = 0; q < k + 2; q++)
				whole &= ok[r0 + q] == 1 && !isnan(val[(size_t)(r0 + q) * nc + c]);
			if (!whole)
				continue;
			yA[m] = val[(size_t)r0 * nc + c];
			yB[m] = val[(size_t)(r0 + 1) * nc + c];
			for (int i = 0; i < k; i++)
				yAB[(size_t)m * k + i] = val[(size_t)(r0 + 2 + i) * nc + c];
			m++;
		}
		if (m == 0)
			continue;      /* a text column, or a figure no run has */
		if (tl_sobol_estimate(m, k, yA, yB, yAB, a->nboot, a->seed, a->level, ix,
				      &var, &err) != TL_OK) {
			for (int i = 0; i < k; i++) {
				printf("%s,%s,,,,,,,%ld,", names[c], names[i + 1], m);
				tl_csv_put_text(stdout, err.text);
				printf("\n");
			}
			continue;
		}
		for (int i = 0; i < k; i++)
			printf("%s,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%ld,%s\n", names[c],
			       names[i + 1], ix[i].s1, ix[i].s1_lo, ix[i].s1_hi, ix[i].st,
			       ix[i].st_lo, ix[i].st_hi, m, m < n ? "some rows failed" : "");
	}
	free(yA);
	free(yB);
	free(yAB);
	free(ix);
	return 0;
}

/*
 * --analyse's standardised regression coefficients of any other design: per
 * metric column and value, SRC and R2 over the runs that ended ok.  0, or
 * TL_EXIT_SOFTWARE out of memory.
 */
static int
print_src(const tl_design_info *di, char **names, const double *val, const signed char *ok,
	  int nc, int k, const unsigned char *log_value)
{
	tl_error err;

	double *x = malloc((size_t)di->nruns * (size_t)k * sizeof *x);
	double *y = malloc((size_t)di->nruns * sizeof *y), *src = malloc((size_t)k * sizeof *src);
	if (x == NULL || y == NULL || src == NULL) {
		free(x);
		free(y);
		free(src);
		return TL_EXIT_SOFTWARE;
	}
	printf("# standardised regression coefficients SRC_i = b_i sd(x_i)/sd(y) of the "
	       "least-squares fit y = b0 + sum b_i x_i over the runs that ended ok; "
	       "meaningful when R2 is near 1 (Saltelli et al. 2008, The Primer, 1.2.5)\n");
	for (int i = 0; i < k; i++)
		if (log_value[i])
			printf("# %s is log-uniform: its x_i is log10 of the value\n", names[1 + i]);
	printf("metric,value,SRC,R2,runs,note\n");
	for (int c = k + 1; c < nc - 1; c++) {
		long m = 0;
		double r2;
		for (long r = 0; r < di->nruns; r++) {
			if (ok[r] != 1 || isnan(val[(size_t)r * nc + c]))
				continue;
			/* a log-uniform value enters the fit as its logarithm, the
			 * variable it is uniform in */
			for (int i = 0; i < k; i++)
				x[(size_t)m * k + i] = log_value[i] ? log10(val[(size_t)r * nc + 1 + i])
								    : val[(size_t)r * nc + 1 + i];
			y[m++] = val[(size_t)r * nc + c];
		}
		if (m == 0)
			continue;
		if (tl_src_estimate(m, k, x, y, src, &r2, &err) != TL_OK) {
			for (int i = 0; i < k; i++) {
				printf("%s,%s,,,%ld,", names[c], names[i + 1], m);
				tl_csv_put_text(stdout, err.text);
				printf("\n");
			}
			continue;
		}
		for (int i = 0; i < k; i++)
			printf("%s,%s,%.4f,%.4f,%ld,\n", names[c], names[i + 1], src[i], r2, m);
	}
	free(x);
	free(y);
	free(src);
	return 0;
}

/*
 * Where the failed runs lie: the analyses leave them out, so when they
 * gather in one corner of a range (settlings that stall at a soft neck) the
 * indices speak for the rest of the box only.  One comment line: the count,
 * and each value's median position of the failed runs in its range (0 its
 * low end, 1 its high; in log10 for a log value; 0.5 when they are spread).
 * 0, or TL_EXIT_SOFTWARE out of memory.
 */
static int
print_failures(const sweep_study_in *in, const double *val, const signed char *ok)
{
	long nfail = 0, nrun = 0;
	double *u;

	for (long r = 0; r < in->di.nruns; r++) {
		nfail += ok[r] == -1;
		nrun += ok[r] != 0;
	}
	if (nfail == 0)
		return 0;
	u = malloc((size_t)nfail * sizeof *u);
	if (u == NULL)
		return TL_EXIT_SOFTWARE;
	printf("# failed runs: %ld of %ld, left out; their median place in each range (0 low, "
	       "1 high):", nfail, nrun);
	for (int i = 0; i < in->k && i < TL_STUDY_MAX_VARS; i++) {
		long m = 0;
		if (!in->have_range[i])
			continue;
		for (long r = 0; r < in->di.nruns; r++)
			if (ok[r] == -1) {
				double x = val[(size_t)r * in->nc + 1 + i];
				u[m++] = tl_scale_unit(in->log_value[i] ? TL_SCALE_LOG : TL_SCALE_LINEAR,
						       in->lo[i], in->hi[i], x);
			}
		qsort(u, (size_t)m, sizeof *u, tl_compare_double);
		printf(" %s %.2f", in->names[1 + i], tl_quantile_sorted(u, m, 0.5));
	}
	printf("\n");
	free(u);
	return 0;
}

int
sweep_analyse(const sweep_args *a)
{
	sweep_study_in in;
	double *val = NULL;       /* nruns x ncols, NaN where empty */
	signed char *ok = NULL;
	int rc, nc, k;

	if (a->ncriterion > 0)
		return sweep_criteria(a);
	if ((rc = sweep_study_open(a->analyse, &in)) != 0)
		return rc;
	nc = in.nc;
	k = in.k;
	if (nc < k + 3) {
		cli_error("%s:%d: %d columns for %d values: no metrics", a->analyse,
			  in.f.columns_line, nc, k);
		sweep_study_close(&in);
		return TL_EXIT_DATAERR;
	}
	val = malloc((size_t)in.di.nruns * (size_t)nc * sizeof *val);
	ok = calloc((size_t)in.di.nruns, 1);
	if (val == NULL || ok == NULL) {
		rc = TL_EXIT_SOFTWARE;
		goto done;
	}
	for (size_t i = 0; i < (size_t)in.di.nruns * nc; i++)
		val[i] = NAN;
	for (long i = 0; i < in.f.nrows; i++) {
		long run = in.f.row[i].run;
		char **fld;
		if (run >= in.di.nruns || ok[run]) {
			cli_error("%s:%d: run %ld %s", a->analyse, in.f.row[i].line, run,
				  run >= in.di.nruns ? "is beyond the design" : "is there twice");
			rc = TL_EXIT_DATAERR;
			goto done;
		}
		if ((fld = sweep_study_row(&in, i, &rc)) == NULL)
			goto done;
		ok[run] = strcmp(fld[nc - 1], "ok") == 0 ? 1 : -1;
		for (int c = 1; c < nc - 1; c++) {
			double v;
			if (field_number(fld[c], &v) == 0)
				val[(size_t)run * nc + c] = v;
		}
	}
	printf("# torsolab sweep --analyse %s: %s\n", a->analyse, in.design_line + 2);
	if ((rc = print_failures(&in, val, ok)) != 0)
		goto done;
	if (in.di.design == TL_DESIGN_SALTELLI)
		rc = print_sobol(a, &in.di, in.names, val, ok, nc, k);
	else
		rc = print_src(&in.di, in.names, val, ok, nc, k, in.log_value);
	if (rc != 0)
		goto done;
	if (fflush(stdout) != 0)
		rc = TL_EXIT_CANTCREAT;
done:
	if (rc == TL_EXIT_SOFTWARE)
		cli_error("out of memory");
	free(val);
	free(ok);
	sweep_study_close(&in);
	return rc;
}

/*
 * --accept FILE: rejection ABC over a study of both torsos (paper.h's rule,
 * study.h's summary): the fraction accepted, each value's accepted
 * distribution beside its prior range, the bins, the closest runs.
 *
 * Long on purpose: a report in reading order: the study read and checked, the
 * fraction accepted, each value's accepted distribution beside its prior, the
 * bins, the closest runs.
 */
int
sweep_accept(const sweep_args *a)
{
	sweep_study_in in;
	tl_error err;
	tl_abc abc;
	char **names, **fld;
	double *x = NULL, *lo = NULL, *hi = NULL, *dist = NULL;
	long *runs = NULL, *order = NULL;
	signed char *acc = NULL;
	int rc, nc, k, c0 = -1;
	long n = 0;

	memset(&abc, 0, sizeof abc);
	if ((rc = sweep_study_open(a->accept, &in)) != 0)
		return rc;
	nc = in.nc;
	k = in.k;
	names = in.names;
	x = malloc(((size_t)in.f.nrows + 1) * (size_t)(k > 0 ? k : 1) * sizeof *x);
	dist = malloc(((size_t)in.f.nrows + 1) * sizeof *dist);
	runs = malloc(((size_t)in.f.nrows + 1) * sizeof *runs);
	order = malloc(((size_t)in.f.nrows + 1) * sizeof *order);
	acc = malloc((size_t)in.f.nrows + 1);
	lo = malloc((size_t)(k > 0 ? k : 1) * sizeof *lo);
	hi = malloc((size_t)(k > 0 ? k : 1) * sizeof *hi);
	if (!x || !dist || !runs || !order || !acc || !lo || !hi) {
		rc = TL_EXIT_SOFTWARE;
		goto done;
	}
	for (int c = 0; c < nc; c++)
		if (strcmp(names[c], "paper.t1_peak_points") == 0)
			c0 = c;
	if (k < 1 || c0 < 0 || c0 + PAPER_NCOLUMNS >= nc) {
		cli_error("%s:%d: no paper.* columns: --accept needs a study of both torsos "
			  "(sweep --torso both)", a->accept, in.f.columns_line);
		rc = TL_EXIT_DATAERR;
		goto done;
	}
	/* each value's prior range, from the "# value NAME: ... from LOW to HIGH" lines */
	for (int i = 0; i < k; i++) {
		lo[i] = in.lo[i];
		hi[i] = in.hi[i];
		if (!in.have_range[i]) {
			cli_error("%s: no '# value %s: ... from LOW to HIGH' line", a->accept,
				  names[1 + i]);
			rc = TL_EXIT_DATAERR;
			goto done;
		}
	}
	for (long i = 0; i < in.f.nrows; i++) {
		tl_paper_distance d;
		double q[6];
		int bad = 0;
		if ((fld = sweep_study_row(&in, i, &rc)) == NULL)
			goto done;
		for (int j = 0; j < k; j++)
			if (field_number(fld[1 + j], &x[(size_t)n * k + j]) != 0) {
				cli_error("%s:%d: value '%s' is not a number", a->accept, in.f.row[i].line,
					  fld[1 + j]);
				rc = TL_EXIT_DATAERR;
				goto done;
			}
		runs[n] = in.f.row[i].run;
		dist[n] = NAN;
		if (strcmp(fld[nc - 1], "ok") != 0) {
			acc[n++] = -1;
			continue;
		}
		for (int j = 0; j < 5; j++)
			if (field_number(fld[c0 + j], &q[j]) != 0)
				q[j] = NAN;
		d.peak = q[0];
		d.slope = q[1];
		d.c1f = q[2];
		d.c1r = q[3];
		d.patterns = q[4] == 1.0;
		bad = isnan(q[4]);
		if (bad || tl_paper_accept(&d, &a->abc_tol, &err) != TL_OK) {
			cli_error("%s:%d: %s", a->accept, in.f.row[i].line,
				  bad ? "no paper.patterns in a run that ended ok" : err.text);
			rc = TL_EXIT_DATAERR;
			goto done;
		}
		dist[n] = d.patterns ? d.distance : NAN;
		acc[n++] = (signed char)d.accept;
	}
	/* a log-uniform value is summarised in log10 (its uniform variable): its bins
	 * are equal in log10, its median_in_range too; printed back in its unit
	 * (the mean as the geometric mean, the sd in decades) */
	for (int i = 0; i < k; i++)
		if (in.log_value[i]) {
			lo[i] = log10(lo[i]);
			hi[i] = log10(hi[i]);
			for (long r = 0; r < n; r++)
				x[(size_t)r * k + i] = log10(x[(size_t)r * k + i]);
		}
	if (tl_abc_summarise(n, k, x, acc, lo, hi, a->bins, &abc, &err) != TL_OK) {
		rc = cli_fail(&err);
		goto done;
	}
	printf("# torsolab sweep --accept %s: %s\n", a->accept, in.design_line + 2);
	printf("# rejection ABC (Pritchard et al. 1999; Beaumont et al. 2002): prior = the "
	       "study's uniform (or log-uniform) ranges; accepted = both rotation patterns the paper's and "
	       "D = max(|T1 peak points|, |T1 slope points|) / %g, |C1-T1 mm| / %g <= 1\n",
	       a->abc_tol.points, a->abc_tol.c1t1_mm);
	printf("# accepted: %ld of %ld runs that ended ok (%.4g %%); %ld failed, left out\n",
	       abc.naccepted, abc.nruns - abc.nfailed, abc.fraction * 100, abc.nfailed);
	for (int i = 0; i < k; i++)
		if (in.log_value[i])
			printf("# %s is log-uniform: its bins and median_in_range are in log10 of "
			       "the value, its mean is the geometric mean, its sd in decades\n",
			       names[1 + i]);
	printf("value,prior_low,prior_high,accepted,mean,sd,min,q05,q25,median,q75,q95,max,"
	       "median_in_range\n");
	for (int i = 0; i < k; i++) {
		const tl_abc_value *v = &abc.v[i];
		int lg = in.log_value[i];
#define BACK(u) (lg ? pow(10.0, (u)) : (u))
		tl_csv_put_text(stdout, names[1 + i]);
		printf(",%.6g,%.6g,%ld", BACK(lo[i]), BACK(hi[i]), abc.naccepted);
		if (abc.naccepted > 0) {
			printf(",%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.4f\n", BACK(v->mean),
			       v->sd, BACK(v->min), BACK(v->q[0]), BACK(v->q[1]), BACK(v->q[2]),
			       BACK(v->q[3]), BACK(v->q[4]), BACK(v->max),
			       (v->q[2] - lo[i]) / (hi[i] - lo[i]));
		} else {
			printf(",,,,,,,,,,\n");
		}
	}
	if (a->bins > 0) {
		printf("\nvalue,bin,bin_low,bin_high,prior_runs,accepted_runs\n");
		for (int i = 0; i < k; i++)
			for (int b = 0; b < a->bins; b++) {
				double w = (hi[i] - lo[i]) / a->bins;
				int lg = in.log_value[i];
				tl_csv_put_text(stdout, names[1 + i]);
				printf(",%d,%.6g,%.6g,%ld,%ld\n", b, BACK(lo[i] + b * w),
				       BACK(lo[i] + (b + 1) * w), abc.v[i].prior_bin[b],
				       abc.v[i].post_bin[b]);
			}
	}
	/* the closest runs with the paper's patterns, by D */
	{
		long m = 0;
		for (long r = 0; r < n; r++)
			if (!isnan(dist[r]))
				order[m++] = r;
		for (long i = 1; i < m; i++) {   /* insertion sort of the few best */
			long t = order[i], j = i;
			while (j > 0 && dist[order[j - 1]] > dist[t]) {
				order[j] = order[j - 1];
				j--;
			}
			order[j] = t;
		}
		printf("\nclosest,run,distance");
		for (int i = 0; i < k; i++) {
			putchar(',');
			tl_csv_put_text(stdout, names[1 + i]);
		}
		printf("\n");
		for (long i = 0; i < m && i < ACCEPT_CLOSEST; i++) {
			long r = order[i];
			printf("%ld,%ld,%.4f", i + 1, runs[r], dist[r]);
			for (int j = 0; j < k; j++) {
				int lg = in.log_value[j];
				printf(",%.6g", BACK(x[(size_t)r * k + j]));
			}
			printf("\n");
		}
	}
#undef BACK
	if (fflush(stdout) != 0)
		rc = TL_EXIT_CANTCREAT;
done:
	if (rc == TL_EXIT_SOFTWARE)
		cli_error("out of memory");
	tl_abc_done(&abc);
	free(x);
	free(lo);
	free(hi);
	free(dist);
	free(runs);
	free(order);
	free(acc);
	sweep_study_close(&in);
	return rc;
}
