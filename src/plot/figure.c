/*
 * figure.c - building, checking and scaling figure descriptions (figure.h).
 *
 * Autoscaling takes the extent of the finite data (and of the markers on
 * that axis) and widens it by TL_FIG_AUTOSCALE_PAD of the span on each side
 * (in log10 units on a log axis), so curves do not touch the frame.  Ticks
 * follow Heckbert's nice numbers (Graphics Gems, 1990).
 */
#include "config.h"
#include "figure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/*
 * Okabe & Ito (2008), "Color universal design": distinguishable with the
 * common colour-vision deficiencies.  Last entry: the muted grey.
 */
const unsigned tl_fig_palette[TL_FIG_NCOLORS + 1] = {
	0x0072B2, /* blue */
	0xD55E00, /* vermillion */
	0x009E73, /* bluish green */
	0xCC79A7, /* reddish purple */
	0xE69F00, /* orange */
	0x56B4E9, /* sky blue */
	0x000000, /* black */
	0xF0E442, /* yellow (last: poor on white) */
	0x999999  /* muted */
};

void
tl_fig_text(char *dst, const char *src)
{
	size_t n;

	if (src == NULL) {
		dst[0] = '\0';
		return;
	}
	n = strlen(src);
	if (n >= TL_FIG_TEXT_MAX) {
		n = TL_FIG_TEXT_MAX - 1;
		/* do not cut a UTF-8 sequence: back up over continuation bytes */
		while (n > 0 && ((unsigned char)src[n] & 0xC0) == 0x80)
			n--;
	}
	memcpy(dst, src, n);
	dst[n] = '\0';
}

tl_figure *
tl_figure_alloc(const char *title)
{
	tl_figure *fig = calloc(1, sizeof *fig);

	if (fig == NULL)
		return NULL;
	tl_fig_text(fig->title, title);
	fig->nframes = 1;
	return fig;
}

void
tl_figure_free(tl_figure *fig)
{
	if (fig == NULL)
		return;
	for (int i = 0; i < fig->npanels; i++) {
		tl_panel *p = &fig->panel[i];
		for (int k = 0; k < p->nseries; k++) {
			free(p->series[k].x);
			free(p->series[k].y);
		}
		free(p->series);
		if (p->zmap) {
			free(p->zmap->x);
			free(p->zmap->y);
			free(p->zmap->z);
			free(p->zmap);
		}
	}
	if (fig->frame_title) {
		for (int f = 0; f < fig->nframes; f++)
			free(fig->frame_title[f]);
		free(fig->frame_title);
	}
	free(fig);
}

tl_panel *
tl_figure_add_panel(tl_figure *fig, const char *title, tl_error *err)
{
	tl_panel *p;

	if (fig->npanels >= TL_FIG_MAX_PANELS) {
		tl_error_set(err, TL_ERR_RANGE, "a figure holds at most %d panels",
			     TL_FIG_MAX_PANELS);
		return NULL;
	}
	p = &fig->panel[fig->npanels++];
	memset(p, 0, sizeof *p);
	tl_fig_text(p->title, title);
	p->legend = 1;
	return p;
}

void
tl_axis_set(tl_axis *ax, const char *label, const char *unit)
{
	if (label)
		tl_fig_text(ax->label, label);
	if (unit)
		tl_fig_text(ax->unit, unit);
}

void
tl_axis_range(tl_axis *ax, double min, double max)
{
	ax->fixed = 1;
	ax->min = min;
	ax->max = max;
}

void
tl_series_nth_style(tl_series *s, int k)
{
	if (k < 0)
		k = 0;
	s->dash = k % TL_FIG_NDASH;
	s->mark = k < TL_FIG_NDASH ? 0 : 1 + (k - TL_FIG_NDASH) % TL_FIG_NMARKS;
}

tl_series *
tl_panel_add_series(tl_panel *p, const char *label, const double *x, const double *y, int n,
		    int nframes, tl_error *err)
{
	tl_series *s;
	size_t total;

	if (n < 0 || nframes < 1 || (size_t)n > TL_FIG_MAX_POINTS / (size_t)nframes) {
		tl_error_set(err, TL_ERR_RANGE, "a series holds 0 to %d points (got %d x %d)",
			     TL_FIG_MAX_POINTS, n, nframes);
		return NULL;
	}
	total = (size_t)n * (size_t)nframes;
	if (p->nseries == p->cap) {
		int cap = p->cap ? 2 * p->cap : 4;
		tl_series *grown = realloc(p->series, (size_t)cap * sizeof *grown);
		if (grown == NULL) {
			tl_error_set(err, TL_ERR_NOMEM, "out of memory");
			return NULL;
		}
		p->series = grown;
		p->cap = cap;
	}
	s = &p->series[p->nseries];
	memset(s, 0, sizeof *s);
	s->x = malloc(total ? total * sizeof(double) : 1);
	s->y = malloc(total ? total * sizeof(double) : 1);
	if (s->x == NULL || s->y == NULL) {
		free(s->x);
		free(s->y);
		tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		return NULL;
	}
	if (total) {
		memcpy(s->x, x, total * sizeof(double));
		memcpy(s->y, y, total * sizeof(double));
	}
	tl_fig_text(s->label, label);
	s->n = n;
	s->nframes = nframes;
	s->style = TL_STYLE_LINES;
	s->color = p->nseries % TL_FIG_NCOLORS;
	p->nseries++;
	return s;
}

tl_marker *
tl_panel_add_marker(tl_panel *p, int vertical, double value, const char *label, tl_error *err)
{
	tl_marker *mk;

	if (p->nmarkers >= TL_FIG_MAX_MARKERS) {
		tl_error_set(err, TL_ERR_RANGE, "a panel holds at most %d marker lines",
			     TL_FIG_MAX_MARKERS);
		return NULL;
	}
	mk = &p->marker[p->nmarkers++];
	mk->vertical = vertical;
	mk->value = value;
	tl_fig_text(mk->label, label);
	return mk;
}

tl_status
tl_figure_set_frames(tl_figure *fig, int nframes, const char *const *titles, double delay,
		     tl_error *err)
{
	if (nframes < 1)
		return tl_error_set(err, TL_ERR_RANGE, "an animation needs at least one frame");
	if (fig->frame_title) {
		for (int f = 0; f < fig->nframes; f++)
			free(fig->frame_title[f]);
		free(fig->frame_title);
		fig->frame_title = NULL;
	}
	fig->nframes = nframes;
	fig->frame_delay = delay;
	if (titles == NULL)
		return TL_OK;
	fig->frame_title = calloc((size_t)nframes, sizeof(char *));
	if (fig->frame_title == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	for (int f = 0; f < nframes; f++) {
		fig->frame_title[f] = strdup(titles[f] ? titles[f] : "");
		if (fig->frame_title[f] == NULL)
			return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	}
	return TL_OK;
}

static tl_status
check_axis(const tl_axis *ax, int i, const char *name, tl_error *err)
{
	if (!ax->fixed)
		return TL_OK;
	if (!(isfinite(ax->min) && isfinite(ax->max) && ax->min < ax->max))
		return tl_error_set(err, TL_ERR_INVALID, "panel %d: %s range [%g, %g] is empty",
				    i + 1, name, ax->min, ax->max);
	if (ax->log && !(ax->min > 0))
		return tl_error_set(err, TL_ERR_INVALID,
				    "panel %d: log %s axis needs a positive range (got %g)", i + 1,
				    name, ax->min);
	return TL_OK;
}

tl_status
tl_figure_check(const tl_figure *fig, tl_error *err)
{
	if (fig->npanels < 1)
		return tl_error_set(err, TL_ERR_INVALID, "a figure needs at least one panel");
	if (fig->nframes < 1)
		return tl_error_set(err, TL_ERR_INVALID, "a figure needs at least one frame");
	for (int i = 0; i < fig->npanels; i++) {
		const tl_panel *p = &fig->panel[i];
		if (check_axis(&p->x, i, "x", err) != TL_OK ||
		    check_axis(&p->y, i, "y", err) != TL_OK)
			return err ? err->status : TL_ERR_INVALID;
		for (int k = 0; k < p->nseries; k++)
			if (p->series[k].nframes != 1 && p->series[k].nframes != fig->nframes)
				return tl_error_set(err, TL_ERR_INVALID,
						    "panel %d, series %d: %d frames, the figure "
						    "has %d", i + 1, k + 1, p->series[k].nframes,
						    fig->nframes);
	}
	return TL_OK;
}

/* Widen [lo, hi] by pad of its span (or around the value when it has none). */
static void
pad_range(double *lo, double *hi)
{
	double span = *hi - *lo;

	if (!(span > 0)) {
		double mid = *lo;
		double half = fabs(mid) > 0 ? 0.5 * fabs(mid) : 0.5;
		*lo = mid - half;
		*hi = mid + half;
		return;
	}
	*lo -= TL_FIG_AUTOSCALE_PAD * span;
	*hi += TL_FIG_AUTOSCALE_PAD * span;
}

int
tl_panel_range(const tl_panel *p, int yaxis, int frame, double *lo, double *hi)
{
	const tl_axis *ax = yaxis ? &p->y : &p->x;
	double a = INFINITY, b = -INFINITY;

	if (ax->fixed) {
		*lo = ax->min;
		*hi = ax->max;
		return 0;
	}
	if (p->zmap && p->zmap->grid && !ax->log) {
		/* a grid fills the frame: each node owns a cell a grid step wide */
		const tl_zmap *m = p->zmap;
		const double *v = yaxis ? m->y : m->x;
		int n = yaxis ? m->ny : m->nx;
		double half = 0.5 * (v[n - 1] - v[0]) / (n - 1);
		*lo = v[0] - half;
		*hi = v[n - 1] + half;
		return 0;
	}
	for (int k = 0; k < p->nseries; k++) {
		const tl_series *s = &p->series[k];
		int f0 = 0, f1 = s->nframes;
		if (frame >= 0 && s->nframes > 1) {
			f0 = frame < s->nframes ? frame : s->nframes - 1;
			f1 = f0 + 1;
		}
		for (size_t i = (size_t)f0 * (size_t)s->n; i < (size_t)f1 * (size_t)s->n; i++) {
			double v = yaxis ? s->y[i] : s->x[i];
			double w = yaxis ? s->x[i] : s->y[i];
			const tl_axis *other = yaxis ? &p->x : &p->y;
			if (!isfinite(v) || !isfinite(w))
				continue;
			if ((ax->log && v <= 0) || (other->log && w <= 0))
				continue;
			if (v < a)
				a = v;
			if (v > b)
				b = v;
		}
	}
	if (p->zmap && !p->zmap->grid && !ax->log) {
		/* scattered map points count as data */
		const tl_zmap *m = p->zmap;
		const double *v = yaxis ? m->y : m->x;
		for (int i = 0; i < m->n; i++) {
			if (!isfinite(v[i]))
				continue;
			if (v[i] < a)
				a = v[i];
			if (v[i] > b)
				b = v[i];
		}
	}
	for (int k = 0; k < p->nmarkers; k++) {
		const tl_marker *mk = &p->marker[k];
		double v = mk->value;
		if ((mk->vertical != 0) != (yaxis == 0) || !isfinite(v) || (ax->log && v <= 0))
			continue;
		if (v < a)
			a = v;
		if (v > b)
			b = v;
	}
	if (!(a <= b)) {
		*lo = ax->log ? 1 : 0;
		*hi = ax->log ? 10 : 1;
		return -1;
	}
	if (ax->log) {
		a = log10(a);
		b = log10(b);
		pad_range(&a, &b);
		*lo = pow(10, a);
		*hi = pow(10, b);
	} else {
		pad_range(&a, &b);
		*lo = a;
		*hi = b;
	}
	return 0;
}

/* Heckbert's nice number: 1, 2, 5 or 10 times a power of ten near x. */
static double
nice_number(double x, int round_it)
{
	double e = floor(log10(x));
	double f = x / pow(10, e), nf;

	if (round_it)
		nf = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
	else
		nf = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
	return nf * pow(10, e);
}

int
tl_axis_ticks(double lo, double hi, int log, int target, double *ticks, int max, double *step)
{
	int n = 0;

	*step = 0;
	if (!(hi > lo) || max < 1)
		return 0;
	if (target < 2)
		target = 2;
	if (log) {
		static const double sub[] = { 1, 2, 5 };
		double l0 = floor(log10(lo)), l1 = ceil(log10(hi));
		int decades = (int)ceil(log10(hi / lo) - 1e-9);
		int every = 1;
		/* thin the decades when there are far more than wanted */
		while (decades / every > target)
			every++;
		for (double e = l0; e <= l1 && n < max; e += every) {
			for (int j = 0; j < 3 && n < max; j++) {
				double v;
				if (j > 0 && (decades >= 3 || every > 1))
					break;
				v = sub[j] * pow(10, e);
				if (v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12))
					ticks[n++] = v;
			}
		}
		return n;
	}
	{
		double d = nice_number((hi - lo) / (target - 1), 1);
		/* at least two ticks: step down 5 -> 2 -> 1 -> 0.5 ... when needed */
		for (int tries = 0; tries < 4; tries++) {
			double first = ceil(lo / d - 1e-9) * d;
			n = 0;
			for (double v = first; v <= hi + d * 1e-9 && n < max; v += d)
				ticks[n++] = fabs(v) < d * 1e-9 ? 0.0 : v;
			if (n >= 2)
				break;
			d = nice_number(d * 0.45, 1);
		}
		*step = d;
	}
	return n;
}

void
tl_axis_tick_label(double v, double step, int log, char *buf, size_t size)
{
	if (log || !(step > 0)) {
		snprintf(buf, size, "%g", v);
		return;
	}
	if (fabs(v) < step * 1e-9)
		v = 0.0;
	if (step >= 1e-4 && step < 1e6 && fabs(v) < 1e7) {
		int dec = 0;
		double s = step;
		while (dec < 6 && fabs(s - floor(s + 0.5)) > 1e-9 * (s > 1 ? s : 1)) {
			s *= 10;
			dec++;
		}
		snprintf(buf, size, "%.*f", dec, v);
		if (buf[0] == '-' && strspn(buf + 1, "0.") == strlen(buf + 1))
			memmove(buf, buf + 1, strlen(buf));  /* "-0.00" -> "0.00" */
		return;
	}
	snprintf(buf, size, "%.3g", v);
}

void
tl_axis_title(const tl_axis *ax, char *buf, size_t size)
{
	if (ax->unit[0])
		snprintf(buf, size, "%s [%s]", ax->label, ax->unit);
	else
		snprintf(buf, size, "%s", ax->label);
}

int
tl_zmap_level(const tl_zmap *m, double z)
{
	int k;

	if (!isfinite(z))
		return -1;
	k = (int)floor((z - m->zlo) / (m->zhi - m->zlo) * TL_ZMAP_LEVELS);
	return k < 0 ? 0 : k >= TL_ZMAP_LEVELS ? TL_ZMAP_LEVELS - 1 : k;
}

tl_zmap *
tl_panel_set_zmap(tl_panel *p, int grid, const double *x, int nx, const double *y, int ny,
		  const double *z, const char *label, const char *unit, tl_error *err)
{
	int n = grid ? nx * ny : nx;
	int ncx = grid ? nx : n, ncy = grid ? ny : n;
	double lo = INFINITY, hi = -INFINITY;
	tl_zmap *m;

	if (grid) {
		if (nx < 2 || ny < 2) {
			tl_error_set(err, TL_ERR_INVALID, "a grid map needs 2 values of each axis");
			return NULL;
		}
		for (int i = 1; i < nx; i++)
			if (!(x[i] > x[i - 1])) {
				tl_error_set(err, TL_ERR_INVALID, "a grid map's x is not ascending");
				return NULL;
			}
		for (int j = 1; j < ny; j++)
			if (!(y[j] > y[j - 1])) {
				tl_error_set(err, TL_ERR_INVALID, "a grid map's y is not ascending");
				return NULL;
			}
	}
	for (int k = 0; k < n; k++)
		if (isfinite(z[k]) && (grid || (isfinite(x[k]) && isfinite(y[k])))) {
			if (z[k] < lo)
				lo = z[k];
			if (z[k] > hi)
				hi = z[k];
		}
	if (!(lo <= hi)) {
		tl_error_set(err, TL_ERR_INVALID, "a map with no value");
		return NULL;
	}
	if (!(lo < hi)) {
		double d = fabs(lo) > 0 ? 0.01 * fabs(lo) : 1;
		lo -= d;
		hi += d;
	}
	m = calloc(1, sizeof *m);
	if (m == NULL || (m->x = malloc((size_t)ncx * sizeof *m->x)) == NULL ||
	    (m->y = malloc((size_t)ncy * sizeof *m->y)) == NULL ||
	    (m->z = malloc((size_t)n * sizeof *m->z)) == NULL) {
		if (m) {
			free(m->x);
			free(m->y);
		}
		free(m);
		tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		return NULL;
	}
	memcpy(m->x, x, (size_t)ncx * sizeof *x);
	memcpy(m->y, y, (size_t)ncy * sizeof *y);
	memcpy(m->z, z, (size_t)n * sizeof *z);
	m->grid = grid;
	m->nx = grid ? nx : 0;
	m->ny = grid ? ny : 0;
	m->n = n;
	m->zlo = lo;
	m->zhi = hi;
	tl_fig_text(m->label, label);
	tl_fig_text(m->unit, unit);
	if (p->zmap) {
		free(p->zmap->x);
		free(p->zmap->y);
		free(p->zmap->z);
		free(p->zmap);
	}
	p->zmap = m;
	return m;
}
