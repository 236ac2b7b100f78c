/*
 * sweepfig_map.c - the map of a study's metric over two varied values
 * (sweepfig.h): the grid of distinct values, the contour of the paper's
 * figure, the optimum marked (the table, the scatter and the tornado:
 * sweepfig.c; shared: sweepfig_int.h).
 */
#include "config.h"
#include "sweepfig.h"
#include "sweepfig_int.h"
#include "../core/csv.h"
#include "../core/paper.h"
#include "../core/params.h"
#include "../core/study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the map of a metric over two values -------------------------------- */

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
	qsort(v, (size_t)n, sizeof *v, tl_compare_double);
	for (int i = 0; i < n; i++)
		if (m == 0 || v[i] != v[m - 1])
			v[m++] = v[i];
	return m;
}

static int
index_of(const double *v, int n, double x)
{
	const double *p = bsearch(&x, v, (size_t)n, sizeof *v, tl_compare_double);
	return p ? (int)(p - v) : -1;
}

/*
 * A log-uniform value (sweepfig.h's logscale) is mapped in log10 of it:
 * its grid levels are then evenly spaced, as a map's cells and its
 * contour's linear crossings need, and its axis says "log10".  x <= 0
 * cannot be on a log range; NaN leaves such a point out.
 */
static void
to_log10(double *v, long n)
{
	for (long i = 0; i < n; i++)
		v[i] = v[i] > 0 ? log10(v[i]) : NAN;
}

static void
set_value_axis(tl_axis *ax, const tl_sweep_table *t, int c)
{
	char name[TL_FIG_TEXT_MAX];

	if (!t->logscale[c]) {
		tl_axis_set(ax, t->name[c], t->unit[c]);
		return;
	}
	snprintf(name, sizeof name, "log10 %.200s", t->name[c]);
	tl_axis_set(ax, name, t->unit[c]);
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

/*
 * The mean of column zc at each node of the grid gx (nx) x gy (ny), over the
 * runs that ended ok (NaN where none); *maxcount: most runs at one node.
 * Returns the runs counted.
 */
static long
grid_means(const tl_sweep_table *t, int xc, int yc, int zc, const double *gx, int nx,
	   const double *gy, int ny, double *z, int *count, int *maxcount)
{
	long npts = 0;

	for (long r = 0; r < t->nrows; r++) {
		double xv = t->val[(size_t)r * t->ncols + xc];
		double yv = t->val[(size_t)r * t->ncols + yc];
		double zv = t->val[(size_t)r * t->ncols + zc];
		int i = index_of(gx, nx, xv), j = index_of(gy, ny, yv);
		if (!t->ok[r] || !isfinite(zv) || i < 0 || j < 0)
			continue;
		z[(size_t)j * nx + i] += zv;
		count[(size_t)j * nx + i]++;
		npts++;
	}
	for (int k = 0; k < nx * ny; k++) {
		z[k] = count[k] ? z[k] / count[k] : NAN;
		if (count[k] > *maxcount)
			*maxcount = count[k];
	}
	return npts;
}

/* The runs that ended ok with finite values as points (gx, gy) of column zc (pz); their count. */
static long
scatter_points(const tl_sweep_table *t, int xc, int yc, int zc, double *gx, double *gy,
	       double *pz)
{
	long npts = 0;

	for (long r = 0; r < t->nrows; r++) {
		double xv = t->val[(size_t)r * t->ncols + xc];
		double yv = t->val[(size_t)r * t->ncols + yc];
		double zv = t->val[(size_t)r * t->ncols + zc];
		if (!t->ok[r] || !isfinite(xv) || !isfinite(yv) || !isfinite(zv))
			continue;
		gx[npts] = xv;
		gy[npts] = yv;
		pz[npts++] = zv;
	}
	return npts;
}

/*
 * The contour of the level over the grid map m (nx x ny) as a series
 * labelled lev_label, or in note (TL_FIG_TEXT_MAX) that the grid never
 * reaches it; *sx, *sy: its points, the caller's to free.
 */
static tl_status
add_contour(tl_panel *p, const tl_zmap *m, double level, const char *lev_label, int nx,
	    int ny, double **sx, double **sy, char *note, tl_error *err)
{
	size_t cap = (size_t)(nx - 1) * (size_t)(ny - 1) * 6 + 1;
	int ns;

	*sx = malloc(cap * sizeof **sx);
	*sy = malloc(cap * sizeof **sy);
	if (!*sx || !*sy)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	ns = contour_segments(m, level, *sx, *sy);
	if (ns > 0) {
		tl_series *se = tl_panel_add_series(p, lev_label, *sx, *sy, ns, 1, err);
		if (se == NULL)
			return err->status;
		se->color = 6;      /* black over the colours */
		se->dash = 1;
	} else {
		snprintf(note, TL_FIG_TEXT_MAX, "%.120s: not reached on this grid", lev_label);
	}
	return TL_OK;
}

/* The rest of the map's note after what note holds: the grid or the runs, the failed runs. */
static void
map_note(char *note, size_t size, const tl_sweep_table *t, int grid, int nx, int ny,
	 int maxcount, long npts, long nfailed)
{
	size_t u = strlen(note);

	if (grid)
		snprintf(note + u, size - u, "%sgrid %d x %d%s", u ? "; " : "", nx, ny,
			 maxcount > 1 ? ", each node the mean over the other values" : "");
	else
		snprintf(note + u, size - u, "%s%ld runs (%s design)", u ? "; " : "",
			 npts, tl_design_name(t->design.design));
	u = strlen(note);
	if (nfailed)
		snprintf(note + u, size - u, "; %ld failed runs left out", nfailed);
}

/* The optimum of sweep --optimise (t->optimum, if any) as a point of its own. */
static tl_status
add_optimum(const tl_sweep_table *t, tl_panel *p, int xc, int yc, tl_error *err)
{
	char buf[TL_FIG_TEXT_MAX];

	for (long r = 0; t->optimum >= 0 && r < t->nrows; r++)
		if (t->run[r] == t->optimum) {
			double ox = t->val[(size_t)r * t->ncols + xc], oy = t->val[(size_t)r * t->ncols + yc];
			tl_series *se;
			if (t->logscale[xc])
				to_log10(&ox, 1);
			if (t->logscale[yc])
				to_log10(&oy, 1);
			snprintf(buf, sizeof buf, "optimum (run %ld)", t->optimum);
			if ((se = tl_panel_add_series(p, buf, &ox, &oy, 1, 1, err)) == NULL)
				return err->status;
			se->style = TL_STYLE_POINTS;
			se->color = 1;
		}
	return TL_OK;
}

/*
 * Long on purpose (a little): the checks, the two kinds of map, the level
 * and the one cleanup share its buffers.
 */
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
	if (sweepfig_metric_columns(t, metric, col, label) == 0)
		return sweepfig_unknown_metric(t, metric, err);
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
	set_value_axis(&p->x, t, xc);
	set_value_axis(&p->y, t, yc);
	p->legend_pos = TL_LEGEND_BELOW;
	if (grid) {
		z = calloc((size_t)nx * (size_t)ny, sizeof *z);
		count = calloc((size_t)nx * (size_t)ny, sizeof *count);
		if (!z || !count) {
			tl_error_set(err, TL_ERR_NOMEM, "out of memory");
			goto fail;
		}
		npts = grid_means(t, xc, yc, col[0], gx, nx, gy, ny, z, count, &maxcount);
	} else {
		npts = scatter_points(t, xc, yc, col[0], gx, gy, px);
	}
	if (npts == 0) {
		tl_error_set(err, TL_ERR_INVALID, "no run that ended ok has a number for '%s'",
			     metric);
		goto fail;
	}
	/* after the runs found their nodes by their values */
	if (t->logscale[xc])
		to_log10(gx, grid ? nx : npts);
	if (t->logscale[yc])
		to_log10(gy, grid ? ny : npts);
	if (grid)
		m = tl_panel_set_zmap(p, 1, gx, nx, gy, ny, z, t->name[col[0]], t->unit[col[0]], err);
	else
		m = tl_panel_set_zmap(p, 0, gx, (int)npts, gy, 0, px, t->name[col[0]],
				      t->unit[col[0]], err);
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
		if (add_contour(p, m, level, lev_label, nx, ny, &sx, &sy, note, err) != TL_OK)
			goto fail;
	} else if (isfinite(level)) {
		long below = 0;
		for (long k = 0; k < npts; k++)
			below += px[k] <= level;
		snprintf(note, sizeof note, "%.120s: %ld of %ld runs at or below it", lev_label,
			 below, npts);
	}
	/* the optimum of sweep --optimise */
	if (add_optimum(t, p, xc, yc, err) != TL_OK)
		goto fail;
	map_note(note, TL_FIG_TEXT_MAX, t, grid, nx, ny, maxcount, npts, nfailed);
	tl_fig_text(fig->note, note);
	*out = fig;
	fig = NULL;   /* the caller's now; the arrays go either way */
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
	return *out ? TL_OK : err->status;
}
