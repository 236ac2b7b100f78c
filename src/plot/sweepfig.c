/*
 * sweepfig.c - the figures of a study file (sweepfig.h): the table read
 * from tl_study_file, the scatter of a metric against a varied value with
 * the paper's figure marked, and the tornado of total Sobol indices
 * (tl_sobol_estimate, core/study.c, as `sweep --analyse` estimates them);
 * the map over two values: sweepfig_map.c.
 */
#include "config.h"
#include "sweepfig.h"
#include "sweepfig_int.h"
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
	free(t->logscale);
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
		char line[TL_FIG_TEXT_MAX * 4];   /* u may point into it: it outlives the block */
		if (c >= 1 && c <= t->nvars) {
			const char *h, *fr;
			snprintf(want, sizeof want, "# value %s: ", nm);
			h = tl_study_file_header(f, want);
			if (h && tl_study_value_is_log(h)) {
				/* the unit ends before the mark */
				size_t n = strlen(h) - strlen(TL_STUDY_LOG_MARK);
				t->logscale[c] = 1;
				snprintf(line, sizeof line, "%.*s", (int)(n < sizeof line ? n : sizeof line - 1), h);
				h = line;
			}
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
	t->logscale = calloc((size_t)nc, 1);
	t->namebuf = malloc(strlen(f->columns) + 1);
	t->run = malloc(((size_t)f->nrows + 1) * sizeof *t->run);
	t->val = malloc(((size_t)f->nrows + 1) * (size_t)nc * sizeof *t->val);
	t->ok = calloc((size_t)f->nrows + 1, 1);
	seen = calloc((size_t)t->design.nruns + 1, 1);
	fld = malloc((size_t)nc * sizeof *fld);
	if (!t->name || !t->unit || !t->logscale || !t->namebuf || !t->run || !t->val || !t->ok || !seen || !fld) {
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
int
sweepfig_metric_columns(const tl_sweep_table *t, const char *metric, int col[2], const char *label[2])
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

tl_status
sweepfig_unknown_metric(const tl_sweep_table *t, const char *metric, tl_error *err)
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
	ns = sweepfig_metric_columns(t, metric, col, label);
	if (ns == 0)
		return sweepfig_unknown_metric(t, metric, err);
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
	p->x.log = t->logscale[xc];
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

/*
 * Long on purpose: one figure built in order: the Saltelli rows, the bootstrap
 * indices, ranked bars with their intervals, the axes.
 */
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
	if (sweepfig_metric_columns(t, metric, col, label) == 0)
		return sweepfig_unknown_metric(t, metric, err);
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
	tl_axis_set(&p->y, "", "");
	/* the values' names on the y axis, the least at the bottom (yc = k - rank) */
	p->y.ncat = k < TL_FIG_MAX_CATS ? k : TL_FIG_MAX_CATS;
	for (int rank = 0; rank < k; rank++)
		if (k - rank <= TL_FIG_MAX_CATS)
			snprintf(p->y.cat[k - rank - 1], TL_FIG_CAT_MAX, "%s", t->name[1 + order[rank]]);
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
