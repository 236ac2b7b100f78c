/*
 * sweepfig.c - the figures of a study file (sweepfig.h): the table read
 * from tl_study_file, the scatter of a metric against a varied value with
 * the paper's figure marked, and the tornado of total Sobol indices
 * (tl_sobol_estimate, core/study.c, as `sweep --analyse` estimates them).
 */
#include "config.h"
#include "sweepfig.h"
#include "../core/csv.h"
#include "../core/paper.h"
#include "../core/params.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TORNADO_HALF 0.35     /* half the height of a bar, in rank units */
#define TORNADO_LEVEL 0.95

void
tl_sweep_table_done(tl_sweep_table *t)
{
	if (t == NULL)
		return;
	if (t->unit)
		for (int c = 0; c < t->ncols; c++)
			free(t->unit[c]);
	free(t->unit);
	free(t->name);
	free(t->namebuf);
	free(t->run);
	free(t->val);
	free(t->ok);
	memset(t, 0, sizeof *t);
}

int
tl_sweep_table_column(const tl_sweep_table *t, const char *name)
{
	for (int c = 0; c < t->ncols; c++)
		if (strcmp(t->name[c], name) == 0)
			return c;
	return -1;
}

static char *
dup_text(const char *s, size_t len)
{
	char *d = malloc(len + 1);
	if (d) {
		memcpy(d, s, len);
		d[len] = '\0';
	}
	return d;
}

/* The units of the header: values from "# value" lines, metrics from "# metric units:". */
static int
read_units(const tl_study_file *f, tl_sweep_table *t)
{
	const char *mu = tl_study_file_header(f, "# metric units:");

	for (int c = 0; c < t->ncols; c++) {
		const char *nm = t->name[c], *u = "", *dot = strchr(nm, '.');
		size_t ulen = 0;
		char want[TL_FIG_TEXT_MAX + 16];
		if (c >= 1 && c <= t->nvars) {
			const char *h, *fr;
			snprintf(want, sizeof want, "# value %s: ", nm);
			h = tl_study_file_header(f, want);
			fr = h ? strstr(h, " from ") : NULL;
			while (fr && strstr(fr + 1, " from "))
				fr = strstr(fr + 1, " from ");
			if (fr && (fr = strstr(fr, " to ")) != NULL) {
				fr += 4;
				fr = strchr(fr, ' ');
				if (fr) {
					u = fr + 1;
					ulen = strlen(u);
				}
			}
		} else if (dot && strncmp(nm, "paper.", 6) == 0) {
			size_t n = strlen(nm);
			if (n > 7 && strcmp(nm + n - 7, "_points") == 0)
				u = "points", ulen = 6;
			else if (n > 3 && strcmp(nm + n - 3, "_mm") == 0)
				u = "mm", ulen = 2;
		} else if (dot && mu) {
			/* " NAME UNIT;" */
			size_t n = strlen(dot + 1);
			const char *p = mu;
			while ((p = strstr(p, dot + 1)) != NULL) {
				if (p[-1] == ' ' && p[n] == ' ') {
					const char *e = strchr(p + n + 1, ';');
					if (e) {
						u = p + n + 1;
						ulen = (size_t)(e - u);
						if (ulen == 1 && u[0] == '1')
							ulen = 0;
					}
					break;
				}
				p += n;
			}
		}
		if ((t->unit[c] = dup_text(u, ulen)) == NULL)
			return -1;
	}
	return 0;
}

tl_status
tl_sweep_table_read(const tl_study_file *f, tl_sweep_table *t, tl_error *err)
{
	const char *dl;
	char *rbuf = NULL, **fld = NULL;
	signed char *seen = NULL;
	int nc = f->ncols;
	tl_status st = TL_OK;

	memset(t, 0, sizeof *t);
	dl = tl_study_file_header(f, "# design: ");
	if (dl == NULL)
		return tl_error_set(err, TL_ERR_INVALID, "%s: no '# design:' line", f->path);
	if (tl_study_parse_design(dl + 10, &t->design, err) != TL_OK)
		return tl_error_set(err, TL_ERR_INVALID, "%s: %s", f->path, err->text);
	t->nvars = t->design.nvars;
	{
		const char *ol = tl_study_file_header(f, "# optimum: run ");
		t->optimum = ol ? strtol(ol + 15, NULL, 10) : -1;
	}
	if (nc < t->nvars + 3)
		return tl_error_at(err, TL_ERR_INVALID, f->path, f->columns_line,
				   "%d columns for %d values: no metrics", nc, t->nvars);
	t->ncols = nc;
	t->nrows = f->nrows;
	t->name = calloc((size_t)nc, sizeof *t->name);
	t->unit = calloc((size_t)nc, sizeof *t->unit);
	t->namebuf = malloc(strlen(f->columns) + 1);
	t->run = malloc(((size_t)f->nrows + 1) * sizeof *t->run);
	t->val = malloc(((size_t)f->nrows + 1) * (size_t)nc * sizeof *t->val);
	t->ok = calloc((size_t)f->nrows + 1, 1);
	seen = calloc((size_t)t->design.nruns + 1, 1);
	fld = malloc((size_t)nc * sizeof *fld);
	if (!t->name || !t->unit || !t->namebuf || !t->run || !t->val || !t->ok || !seen || !fld) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto fail;
	}
	/* the one splitter splits in place: split a copy of the header line */
	memcpy(t->namebuf, f->columns, strlen(f->columns) + 1);
	tl_csv_split(t->namebuf, t->name, nc, TL_CSV_QUOTES);
	if (read_units(f, t) != 0) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto fail;
	}
	for (long i = 0; i < f->nrows; i++) {
		long run = f->row[i].run;
		free(rbuf);
		rbuf = malloc(strlen(f->row[i].text) + 1);
		if (rbuf == NULL) {
			st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
			goto fail;
		}
		if (run < 0 || run >= t->design.nruns || seen[run]) {
			st = tl_error_at(err, TL_ERR_INVALID, f->path, f->row[i].line, "run %ld %s",
					 run, run < 0 || run >= t->design.nruns ? "is beyond the design"
										: "is there twice");
			goto fail;
		}
		seen[run] = 1;
		memcpy(rbuf, f->row[i].text, strlen(f->row[i].text) + 1);
		if (tl_csv_split(rbuf, fld, nc, TL_CSV_QUOTES) != nc) {
			st = tl_error_at(err, TL_ERR_INVALID, f->path, f->row[i].line,
					 "not %d fields", nc);
			goto fail;
		}
		t->run[i] = run;
		t->ok[i] = strcmp(fld[nc - 1], "ok") == 0;
		for (int c = 0; c < nc; c++) {
			double v;
			t->val[(size_t)i * nc + c] =
				fld[c][0] && c < nc - 1 && tl_parse_real(fld[c], &v) == 0 ? v : NAN;
		}
	}
	free(rbuf);
	free(fld);
	free(seen);
	return TL_OK;
fail:
	free(rbuf);
	free(fld);
	free(seen);
	tl_sweep_table_done(t);
	return st;
}

/* The metric's columns: flexible.NAME and rigid.NAME, or NAME itself.  Returns the count. */
static int
metric_columns(const tl_sweep_table *t, const char *metric, int col[2], const char *label[2])
{
	static const char *const torso[2] = { "flexible", "rigid" };
	int n = 0;

	for (int k = 0; k < 2; k++) {
		char want[TL_FIG_TEXT_MAX + 16];
		int c;
		snprintf(want, sizeof want, "%s.%s", torso[k], metric);
		if ((c = tl_sweep_table_column(t, want)) > t->nvars && c < t->ncols - 1) {
			col[n] = c;
			label[n++] = k ? "rigid torso" : "flexible torso";
		}
	}
	if (n == 0) {
		int c = tl_sweep_table_column(t, metric);
		if (c > t->nvars && c < t->ncols - 1) {
			col[n] = c;
			label[n++] = t->name[c];
		}
	}
	return n;
}

static tl_status
unknown_metric(const tl_sweep_table *t, const char *metric, tl_error *err)
{
	return tl_error_set(err, TL_ERR_INVALID,
			    "the study has no metric '%s' (a metric of compare --csv such as %s, "
			    "or a column such as %s)", metric, TL_SWEEPFIG_DEFAULT_METRIC,
			    t->name[t->nvars + 1]);
}

/* The paper's horizontal lines for a column; the note when the figure is a ratio. */
static tl_status
paper_marks(tl_panel *p, const char *colname, char *note, size_t nsize, tl_error *err)
{
	const char *dot = strchr(colname, '.');
	const char *base = dot ? dot + 1 : colname;
	char buf[TL_FIG_TEXT_MAX];

	if (strncmp(colname, "paper.", 6) == 0) {
		double tol = 0;
		size_t n = strlen(base);
		if (n > 7 && strcmp(base + n - 7, "_points") == 0)
			tol = TL_PAPER_GOAL_POINTS;
		else if (n > 3 && strcmp(base + n - 3, "_mm") == 0)
			tol = TL_PAPER_GOAL_C1T1_MM;
		if (tol > 0) {
			if (!tl_panel_add_marker(p, 0, 0, "paper", err) ||
			    !tl_panel_add_marker(p, 0, tol, "goal +", err) ||
			    !tl_panel_add_marker(p, 0, -tol, "goal -", err))
				return err->status;
		}
		return TL_OK;
	}
	for (int i = 0; i < TL_PAPER_NFIGURES; i++) {
		const tl_paper_figure *pf = &tl_paper_figures[i];
		if (strcmp(pf->metric, base) != 0)
			continue;
		if (pf->kind == TL_PAPER_VALUE) {
			const char *torso = pf->torso == TL_TORSO_RIGID ? "rigid" : "flexible";
			char lab[TL_FIG_TEXT_MAX];
			/* the line of the column's torso (both for a column without one) */
			if (dot && strncmp(colname, torso, strlen(torso)) != 0)
				continue;
			tl_paper_format(pf, buf, sizeof buf);
			snprintf(lab, sizeof lab, "paper: %.200s", buf);
			if (!tl_panel_add_marker(p, 0, pf->value, lab, err))
				return err->status;
		} else if ((i == TL_PAPER_T1_PEAK || i == TL_PAPER_T1_SLOPE ||
			    i == TL_PAPER_C1T1_VELOCITY) && note[0] == '\0') {
			tl_paper_format(pf, buf, sizeof buf);
			snprintf(note, nsize, "the paper's figure is rigid vs flexible (%.80s)%s", buf,
				 i == TL_PAPER_T1_PEAK ? ": plot paper.t1_peak_points"
				 : i == TL_PAPER_T1_SLOPE ? ": plot paper.t1_slope_points" : "");
		}
	}
	return TL_OK;
}

tl_status
tl_sweepfig_scatter(const tl_sweep_table *t, const char *metric, const char *value,
		    const char *title, tl_figure **out, tl_error *err)
{
	int col[2], xc, ns, total = 0;
	const char *label[2];
	double *x = NULL, *y = NULL;
	tl_figure *fig = NULL;
	tl_panel *p;
	char buf[TL_FIG_TEXT_MAX], note[TL_FIG_TEXT_MAX] = "";
	long nfailed = 0;

	*out = NULL;
	if (metric == NULL)
		metric = TL_SWEEPFIG_DEFAULT_METRIC;
	if (value == NULL) {
		xc = 1;
	} else {
		xc = tl_sweep_table_column(t, value);
		if (xc < 1 || xc > t->nvars) {
			char list[TL_FIG_TEXT_MAX] = "";
			for (int i = 1; i <= t->nvars; i++) {
				size_t u = strlen(list);
				snprintf(list + u, sizeof list - u, "%s%.60s", i > 1 ? ", " : "",
					 t->name[i]);
			}
			return tl_error_set(err, TL_ERR_INVALID,
					    "the study varies no value '%s' (it varies %s)", value, list);
		}
	}
	ns = metric_columns(t, metric, col, label);
	if (ns == 0)
		return unknown_metric(t, metric, err);
	snprintf(buf, sizeof buf, "%.200s", title ? title : "");
	if (!title)
		snprintf(buf, sizeof buf, "Study: %.100s against %.100s", metric, t->name[xc]);
	fig = tl_figure_alloc(buf);
	x = malloc(((size_t)t->nrows + 1) * sizeof *x);
	y = malloc(((size_t)t->nrows + 1) * sizeof *y);
	if (fig == NULL || x == NULL || y == NULL) {
		tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto fail;
	}
	if ((p = tl_figure_add_panel(fig, "", err)) == NULL)
		goto fail;
	tl_axis_set(&p->x, t->name[xc], t->unit[xc]);
	p->legend_pos = TL_LEGEND_BELOW;
	{
		const char *dot = strchr(t->name[col[0]], '.');
		tl_axis_set(&p->y, ns == 2 || !dot ? metric : t->name[col[0]], t->unit[col[0]]);
	}
	for (long r = 0; r < t->nrows; r++)
		nfailed += !t->ok[r];
	for (int s = 0; s < ns; s++) {
		int n = 0;
		tl_series *se;
		for (long r = 0; r < t->nrows; r++) {
			double xv = t->val[(size_t)r * t->ncols + xc];
			double yv = t->val[(size_t)r * t->ncols + col[s]];
			if (!t->ok[r] || !isfinite(xv) || !isfinite(yv))
				continue;
			x[n] = xv;
			y[n++] = yv;
		}
		if (n == 0)
			continue;
		snprintf(buf, sizeof buf, "%.200s (%d runs)", label[s], n);
		if ((se = tl_panel_add_series(p, buf, x, y, n, 1, err)) == NULL)
			goto fail;
		se->style = TL_STYLE_POINTS;
		se->color = s;
		total += n;
		if (paper_marks(p, t->name[col[s]], note, sizeof note, err) != TL_OK)
			goto fail;
	}
	if (total == 0) {
		tl_error_set(err, TL_ERR_INVALID, "no run that ended ok has a number for '%s'",
			     metric);
		goto fail;
	}
	{
		/* the paper's lines inside the frame: the y range over the points and the lines */
		double lo, hi;
		if (tl_panel_range(p, 1, -1, &lo, &hi) == 0)
			tl_axis_range(&p->y, lo, hi);
	}
	if (nfailed) {
		size_t u = strlen(note);
		snprintf(note + u, sizeof note - u, "%s%ld failed runs left out", u ? "; " : "",
			 nfailed);
	}
	tl_fig_text(fig->note, note);
	free(x);
	free(y);
	*out = fig;
	return TL_OK;
fail:
	free(x);
	free(y);
	tl_figure_free(fig);
	return err->status;
}

tl_status
tl_sweepfig_tornado(const tl_sweep_table *t, const char *metric, int nboot, uint64_t seed,
		    const char *title, tl_figure **out, tl_sobol_index *ixout, tl_error *err)
{
	int col[2], k = t->nvars, *order = NULL;
	const char *label[2];
	long n = t->design.n, m = 0;
	double *yA = NULL, *yB = NULL, *yAB = NULL, var, xmax = 1;
	tl_sobol_index *ix = NULL;
	long *row = NULL;         /* row of each run, -1 when missing */
	tl_figure *fig = NULL;
	tl_panel *p;
	char buf[TL_FIG_TEXT_MAX];
	tl_series *se;

	*out = NULL;
	if (metric == NULL)
		metric = TL_SWEEPFIG_DEFAULT_METRIC;
	if (t->design.design != TL_DESIGN_SALTELLI)
		return tl_error_set(err, TL_ERR_INVALID,
				    "a tornado of Sobol indices needs a Saltelli study (sweep "
				    "--design saltelli), not a %s one", tl_design_name(t->design.design));
	if (metric_columns(t, metric, col, label) == 0)
		return unknown_metric(t, metric, err);
	yA = malloc((size_t)n * sizeof *yA);
	yB = malloc((size_t)n * sizeof *yB);
	yAB = malloc((size_t)n * (size_t)k * sizeof *yAB);
	ix = malloc((size_t)k * sizeof *ix);
	order = malloc((size_t)k * sizeof *order);
	row = malloc(((size_t)t->design.nruns + 1) * sizeof *row);
	if (!yA || !yB || !yAB || !ix || !order || !row) {
		tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto fail;
	}
	for (long r = 0; r < t->design.nruns; r++)
		row[r] = -1;
	for (long i = 0; i < t->nrows; i++)
		row[t->run[i]] = i;
	for (long j = 0; j < n; j++) {
		long r0 = j * (k + 2);
		int whole = r0 + k + 1 < t->design.nruns;
		for (int q = 0; q < k + 2 && whole; q++) {
			long i = row[r0 + q];
			whole = i >= 0 && t->ok[i] && isfinite(t->val[(size_t)i * t->ncols + col[0]]);
		}
		if (!whole)
			continue;
		yA[m] = t->val[(size_t)row[r0] * t->ncols + col[0]];
		yB[m] = t->val[(size_t)row[r0 + 1] * t->ncols + col[0]];
		for (int i = 0; i < k; i++)
			yAB[(size_t)m * k + i] = t->val[(size_t)row[r0 + 2 + i] * t->ncols + col[0]];
		m++;
	}
	if (m < 2) {
		tl_error_set(err, TL_ERR_INVALID, "%s: %ld whole base rows of the %ld; Sobol indices "
			     "need 2", t->name[col[0]], m, n);
		goto fail;
	}
	if (tl_sobol_estimate(m, k, yA, yB, yAB, nboot, seed, TORNADO_LEVEL, ix, &var, err) !=
	    TL_OK) {
		tl_error_set(err, err->status, "%s: %s", t->name[col[0]], err->text);
		goto fail;
	}
	/* largest ST first; ties in the order of the values */
	for (int i = 0; i < k; i++)
		order[i] = i;
	for (int i = 1; i < k; i++)
		for (int j = i; j > 0 && ix[order[j]].st > ix[order[j - 1]].st; j--) {
			int tmp = order[j];
			order[j] = order[j - 1];
			order[j - 1] = tmp;
		}
	if (title)
		snprintf(buf, sizeof buf, "%.200s", title);
	else
		snprintf(buf, sizeof buf, "Total Sobol indices of %.120s", t->name[col[0]]);
	if ((fig = tl_figure_alloc(buf)) == NULL) {
		tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto fail;
	}
	if ((p = tl_figure_add_panel(fig, "", err)) == NULL)
		goto fail;
	tl_axis_set(&p->x, "total Sobol index ST", "");
	p->legend_pos = TL_LEGEND_BOTTOM_RIGHT;   /* the shortest bars are at the bottom */
	tl_axis_set(&p->y, "rank (1: least)", "");
	for (int i = 0; i < k; i++) {
		if (ix[i].st_hi > xmax && isfinite(ix[i].st_hi))
			xmax = ix[i].st_hi;
		if (ix[i].st > xmax && isfinite(ix[i].st))
			xmax = ix[i].st;
	}
	tl_axis_range(&p->x, 0, xmax * 1.05);
	tl_axis_range(&p->y, 0.5 - TORNADO_HALF / 2, k + 0.5 + TORNADO_HALF / 2);
	for (int rank = 0; rank < k; rank++) {
		int i = order[rank];
		double yc = k - rank, st = ix[i].st > 0 ? ix[i].st : 0;
		double bx[5] = { 0, st, st, 0, 0 };
		double by[5] = { yc - TORNADO_HALF, yc - TORNADO_HALF, yc + TORNADO_HALF,
				 yc + TORNADO_HALF, yc - TORNADO_HALF };
		double wx[2] = { ix[i].st_lo, ix[i].st_hi }, wy[2] = { yc, yc };
		snprintf(buf, sizeof buf, "%.100s ST=%.2f [%.2f, %.2f] S1=%.2f", t->name[1 + i],
			 ix[i].st, ix[i].st_lo, ix[i].st_hi, ix[i].s1);
		if ((se = tl_panel_add_series(p, buf, bx, by, 5, 1, err)) == NULL)
			goto fail;
		se->color = i % TL_FIG_NCOLORS;
		if ((se = tl_panel_add_series(p, "", wx, wy, 2, 1, err)) == NULL)
			goto fail;
		se->color = TL_COLOR_MUTED;
	}
	snprintf(buf, sizeof buf, "ST: Jansen; 95 %% bootstrap (%d); %ld/%ld base rows", nboot, m,
		 n);
	tl_fig_text(fig->note, buf);
	if (ixout)
		memcpy(ixout, ix, (size_t)k * sizeof *ix);
	*out = fig;
	free(yA);
	free(yB);
	free(yAB);
	free(ix);
	free(order);
	free(row);
	return TL_OK;
fail:
	free(yA);
	free(yB);
	free(yAB);
	free(ix);
	free(order);
	free(row);
	tl_figure_free(fig);
	return err->status;
}

/* ---- the map of a metric over two values -------------------------------- */

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

/* The sorted distinct finite values of column c over all rows into v; their count. */
static int
distinct_values(const tl_sweep_table *t, int c, double *v)
{
	int n = 0, m = 0;

	for (long r = 0; r < t->nrows; r++) {
		double x = t->val[(size_t)r * t->ncols + c];
		if (isfinite(x))
			v[n++] = x;
	}
	qsort(v, (size_t)n, sizeof *v, cmp_double);
	for (int i = 0; i < n; i++)
		if (m == 0 || v[i] != v[m - 1])
			v[m++] = v[i];
	return m;
}

static int
index_of(const double *v, int n, double x)
{
	const double *p = bsearch(&x, v, (size_t)n, sizeof *v, cmp_double);
	return p ? (int)(p - v) : -1;
}

/* A value column by name (NULL: the default'th varied value); the list of choices on error. */
static int
value_column(const tl_sweep_table *t, const char *value, int dflt, tl_error *err)
{
	int c;
	char list[TL_FIG_TEXT_MAX] = "";

	if (value == NULL)
		return dflt;
	c = tl_sweep_table_column(t, value);
	if (c >= 1 && c <= t->nvars)
		return c;
	for (int i = 1; i <= t->nvars; i++) {
		size_t u = strlen(list);
		snprintf(list + u, sizeof list - u, "%s%.60s", i > 1 ? ", " : "", t->name[i]);
	}
	tl_error_set(err, TL_ERR_INVALID, "the study varies no value '%s' (it varies %s)", value,
		     list);
	return -1;
}

/* The paper's level for a column (NaN: none) and its label. */
static double
paper_level(const char *colname, char *label, size_t size)
{
	const char *dot = strchr(colname, '.');
	const char *base = dot ? dot + 1 : colname;

	if (strncmp(colname, "paper.", 6) == 0) {
		size_t n = strlen(base);
		if ((n > 7 && strcmp(base + n - 7, "_points") == 0) ||
		    (n > 3 && strcmp(base + n - 3, "_mm") == 0)) {
			snprintf(label, size, "0: the paper");
			return 0;
		}
		return NAN;
	}
	for (int i = 0; i < TL_PAPER_NFIGURES; i++) {
		const tl_paper_figure *pf = &tl_paper_figures[i];
		const char *torso = pf->torso == TL_TORSO_RIGID ? "rigid" : "flexible";
		char buf[TL_FIG_TEXT_MAX];
		if (pf->kind != TL_PAPER_VALUE || strcmp(pf->metric, base) != 0)
			continue;
		if (dot && strncmp(colname, torso, strlen(torso)) != 0)
			continue;
		tl_paper_format(pf, buf, sizeof buf);
		snprintf(label, size, "paper: %.200s", buf);
		return pf->value;
	}
	return NAN;
}

/* Where level crosses the edge from (xa, ya, za) to (xb, yb, zb): linear. */
static void
crossing(double xa, double ya, double za, double xb, double yb, double zb, double level,
	 double *x, double *y)
{
	double f = (level - za) / (zb - za);
	*x = xa + f * (xb - xa);
	*y = ya + f * (yb - ya);
}

/*
 * Marching squares: the contour z = level through each grid cell whose four
 * corners have values, as segments (x0 y0, x1 y1, NaN NaN) into sx, sy
 * (room for 6 points per cell); the count of points written.
 */
static int
contour_segments(const tl_zmap *m, double level, double *sx, double *sy)
{
	int n = 0;

	for (int j = 0; j + 1 < m->ny; j++)
		for (int i = 0; i + 1 < m->nx; i++) {
			/* corners anticlockwise: (i,j) (i+1,j) (i+1,j+1) (i,j+1) */
			double cx[4] = { m->x[i], m->x[i + 1], m->x[i + 1], m->x[i] };
			double cy[4] = { m->y[j], m->y[j], m->y[j + 1], m->y[j + 1] };
			double cz[4] = { m->z[(size_t)j * m->nx + i], m->z[(size_t)j * m->nx + i + 1],
					 m->z[(size_t)(j + 1) * m->nx + i + 1],
					 m->z[(size_t)(j + 1) * m->nx + i] };
			double px[4], py[4];
			int np = 0, above[4], ok = 1;
			for (int k = 0; k < 4; k++) {
				ok &= isfinite(cz[k]);
				above[k] = cz[k] > level;
			}
			if (!ok)
				continue;
			/* edge k runs from corner k to corner k+1 */
			for (int k = 0; k < 4; k++) {
				int k1 = (k + 1) % 4;
				if (above[k] != above[k1])
					crossing(cx[k], cy[k], cz[k], cx[k1], cy[k1], cz[k1], level, &px[np],
						 &py[np]), np++;
			}
			if (np == 2) {
				sx[n] = px[0], sy[n++] = py[0];
				sx[n] = px[1], sy[n++] = py[1];
				sx[n] = NAN, sy[n++] = NAN;
			} else if (np == 4) {
				/* a saddle: the crossings on edges 0,1,2,3 in order; the cell's mean
				 * says whether the high corners (0 and 2, or 1 and 3) join */
				double mean = 0.25 * (cz[0] + cz[1] + cz[2] + cz[3]);
				int pair = (mean > level) == above[0];
				/* pair: corner 0's side joins across the centre; cut off corners 1, 3 */
				int a0 = pair ? 0 : 3, a1 = pair ? 1 : 0, b0 = pair ? 2 : 1, b1 = pair ? 3 : 2;
				sx[n] = px[a0], sy[n++] = py[a0];
				sx[n] = px[a1], sy[n++] = py[a1];
				sx[n] = NAN, sy[n++] = NAN;
				sx[n] = px[b0], sy[n++] = py[b0];
				sx[n] = px[b1], sy[n++] = py[b1];
				sx[n] = NAN, sy[n++] = NAN;
			}
		}
	return n;
}

tl_status
tl_sweepfig_map(const tl_sweep_table *t, const char *metric, const char *xvalue,
		const char *yvalue, double level, const char *title, tl_figure **out,
		tl_error *err)
{
	int col[2], xc, yc, nx = 0, ny = 0, grid, maxcount = 0;
	const char *label[2];
	double *gx = NULL, *gy = NULL, *z = NULL, *sx = NULL, *sy = NULL, *px = NULL, *py = NULL;
	int *count = NULL;
	long nfailed = 0, npts = 0;
	tl_figure *fig = NULL;
	tl_panel *p;
	tl_zmap *m;
	char buf[TL_FIG_TEXT_MAX], note[TL_FIG_TEXT_MAX] = "", lev_label[TL_FIG_TEXT_MAX] = "";

	*out = NULL;
	if (metric == NULL)
		metric = TL_SWEEPFIG_DEFAULT_METRIC;
	if (t->nvars < 2)
		return tl_error_set(err, TL_ERR_INVALID,
				    "a map needs a study of two or more values; this one varies %s",
				    t->name[1]);
	if ((xc = value_column(t, xvalue, 1, err)) < 0 || (yc = value_column(t, yvalue, 2, err)) < 0)
		return err->status;
	if (xc == yc)
		return tl_error_set(err, TL_ERR_INVALID, "a map of '%s' against itself", t->name[xc]);
	if (metric_columns(t, metric, col, label) == 0)
		return unknown_metric(t, metric, err);
	gx = malloc(((size_t)t->nrows + 1) * sizeof *gx);
	gy = malloc(((size_t)t->nrows + 1) * sizeof *gy);
	px = malloc(((size_t)t->nrows + 1) * sizeof *px);
	py = malloc(((size_t)t->nrows + 1) * sizeof *py);
	if (!gx || !gy || !px || !py) {
		tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto fail;
	}
	for (long r = 0; r < t->nrows; r++)
		nfailed += !t->ok[r];
	grid = t->design.design == TL_DESIGN_GRID;
	if (grid) {
		nx = distinct_values(t, xc, gx);
		ny = distinct_values(t, yc, gy);
		if (nx < 2 || ny < 2 || (size_t)nx * (size_t)ny > 4000000u)
			grid = 0;
	}
	if (title)
		snprintf(buf, sizeof buf, "%.200s", title);
	else
		snprintf(buf, sizeof buf, "Study: %.80s over %.60s and %.60s", t->name[col[0]],
			 t->name[xc], t->name[yc]);
	if ((fig = tl_figure_alloc(buf)) == NULL) {
		tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto fail;
	}
	if ((p = tl_figure_add_panel(fig, "", err)) == NULL)
		goto fail;
	tl_axis_set(&p->x, t->name[xc], t->unit[xc]);
	tl_axis_set(&p->y, t->name[yc], t->unit[yc]);
	p->legend_pos = TL_LEGEND_BELOW;
	if (grid) {
		z = calloc((size_t)nx * (size_t)ny, sizeof *z);
		count = calloc((size_t)nx * (size_t)ny, sizeof *count);
		if (!z || !count) {
			tl_error_set(err, TL_ERR_NOMEM, "out of memory");
			goto fail;
		}
		for (long r = 0; r < t->nrows; r++) {
			double xv = t->val[(size_t)r * t->ncols + xc];
			double yv = t->val[(size_t)r * t->ncols + yc];
			double zv = t->val[(size_t)r * t->ncols + col[0]];
			int i = index_of(gx, nx, xv), j = index_of(gy, ny, yv);
			if (!t->ok[r] || !isfinite(zv) || i < 0 || j < 0)
				continue;
			z[(size_t)j * nx + i] += zv;
			count[(size_t)j * nx + i]++;
			npts++;
		}
		for (int k = 0; k < nx * ny; k++) {
			z[k] = count[k] ? z[k] / count[k] : NAN;
			if (count[k] > maxcount)
				maxcount = count[k];
		}
		if (npts == 0) {
			tl_error_set(err, TL_ERR_INVALID, "no run that ended ok has a number for '%s'",
				     metric);
			goto fail;
		}
		m = tl_panel_set_zmap(p, 1, gx, nx, gy, ny, z, t->name[col[0]], t->unit[col[0]], err);
	} else {
		for (long r = 0; r < t->nrows; r++) {
			double xv = t->val[(size_t)r * t->ncols + xc];
			double yv = t->val[(size_t)r * t->ncols + yc];
			double zv = t->val[(size_t)r * t->ncols + col[0]];
			if (!t->ok[r] || !isfinite(xv) || !isfinite(yv) || !isfinite(zv))
				continue;
			gx[npts] = xv;
			gy[npts] = yv;
			px[npts++] = zv;
		}
		if (npts == 0) {
			tl_error_set(err, TL_ERR_INVALID, "no run that ended ok has a number for '%s'",
				     metric);
			goto fail;
		}
		m = tl_panel_set_zmap(p, 0, gx, (int)npts, gy, 0, px, t->name[col[0]],
				      t->unit[col[0]], err);
	}
	if (m == NULL)
		goto fail;
	/* the level */
	if (isnan(level)) {
		level = paper_level(t->name[col[0]], lev_label, sizeof lev_label);
	} else {
		snprintf(lev_label, sizeof lev_label, "level %.6g%s%.40s", level,
			 m->unit[0] ? " " : "", m->unit);
	}
	if (isfinite(level) && grid) {
		size_t cap = (size_t)(nx - 1) * (size_t)(ny - 1) * 6 + 1;
		int ns;
		sx = malloc(cap * sizeof *sx);
		sy = malloc(cap * sizeof *sy);
		if (!sx || !sy) {
			tl_error_set(err, TL_ERR_NOMEM, "out of memory");
			goto fail;
		}
		ns = contour_segments(m, level, sx, sy);
		if (ns > 0) {
			tl_series *se = tl_panel_add_series(p, lev_label, sx, sy, ns, 1, err);
			if (se == NULL)
				goto fail;
			se->color = 6;      /* black over the colours */
			se->dash = 1;
		} else {
			snprintf(note, sizeof note, "%.120s: not reached on this grid", lev_label);
		}
	} else if (isfinite(level)) {
		long below = 0;
		for (long k = 0; k < npts; k++)
			below += px[k] <= level;
		snprintf(note, sizeof note, "%.120s: %ld of %ld runs at or below it", lev_label,
			 below, npts);
	}
	/* the optimum of sweep --optimise */
	for (long r = 0; t->optimum >= 0 && r < t->nrows; r++)
		if (t->run[r] == t->optimum) {
			double ox = t->val[(size_t)r * t->ncols + xc], oy = t->val[(size_t)r * t->ncols + yc];
			tl_series *se;
			snprintf(buf, sizeof buf, "optimum (run %ld)", t->optimum);
			if ((se = tl_panel_add_series(p, buf, &ox, &oy, 1, 1, err)) == NULL)
				goto fail;
			se->style = TL_STYLE_POINTS;
			se->color = 1;
		}
	{
		size_t u = strlen(note);
		if (grid)
			snprintf(note + u, sizeof note - u, "%sgrid %d x %d%s", u ? "; " : "", nx, ny,
				 maxcount > 1 ? ", each node the mean over the other values" : "");
		else
			snprintf(note + u, sizeof note - u, "%s%ld runs (%s design)", u ? "; " : "",
				 npts, tl_design_name(t->design.design));
		u = strlen(note);
		if (nfailed)
			snprintf(note + u, sizeof note - u, "; %ld failed runs left out", nfailed);
	}
	tl_fig_text(fig->note, note);
	free(gx);
	free(gy);
	free(px);
	free(py);
	free(z);
	free(count);
	free(sx);
	free(sy);
	*out = fig;
	return TL_OK;
fail:
	free(gx);
	free(gy);
	free(px);
	free(py);
	free(z);
	free(count);
	free(sx);
	free(sy);
	tl_figure_free(fig);
	return err->status;
}
