/*
 * linfig.c - mode-shape, mode-animation and FRF figures (linfig.h).
 *
 * Everything comes from the core: positions and shape Jacobians of the
 * points (linear.h), damped modes (modal.h, tl_shape_point) and the FRF
 * (tl_frf_eval), so the figure shows exactly what `torsolab modes --csv`
 * and `torsolab frf --csv` print.
 */
#include "config.h"
#include "linfig.h"
#include "gnuplot.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RAD2DEG (180.0 / M_PI)
#define MODE_PAD 0.04        /* margin around the drawn shapes, fraction of their height */
#define MODE_MIN_WIDTH 0.55  /* narrowest x range of a mode panel, fraction of its height */
#define MODE_RANGE_PHASES 72 /* phases sampled for the fixed axis ranges (every 5 deg) */

double
tl_shape_chain_length(const tl_linear *lin)
{
	double len = 0;

	for (int k = 0; k < lin->nseg; k++)
		len += hypot(lin->point[k + 1].x - lin->point[k].x,
			     lin->point[k + 1].z - lin->point[k].z);
	return len;
}

double
tl_shape_chain(const tl_linear *lin, const tl_damped_mode *md, double phase, double scale,
	       double *x, double *z)
{
	double complex rot = cexp(I * phase);
	double big = 0, big_rot = 0, s, px, pz;

	/*
	 * s: largest linear displacement |d_k| = scale * length, unless that
	 * turns a segment by more than TL_SHAPE_MAX_ROTATION
	 */
	for (int k = 0; k <= lin->nseg; k++) {
		double complex dx, dz;
		tl_shape_point(lin, md->x, k, &dx, &dz, NULL);
		double m = sqrt(creal(dx * conj(dx)) + creal(dz * conj(dz)));
		if (m > big)
			big = m;
	}
	for (int j = 0; j < lin->nseg; j++) {
		double complex th;
		tl_shape_point(lin, md->x, tl_linear_cg_point(lin, j), NULL, NULL, &th);
		if (cabs(th) > big_rot)
			big_rot = cabs(th);
	}
	s = big > 0 ? scale * tl_shape_chain_length(lin) / big : 0;
	if (big_rot > 0 && s * big_rot > TL_SHAPE_MAX_ROTATION)
		s = TL_SHAPE_MAX_ROTATION / big_rot;
	/*
	 * Forward kinematics from the first joint (fixed on the platform):
	 * segment j, of length L_j and posture angle a_j (from its joints'
	 * positions), turns by s Re(theta_j e^{i phi}), theta_j its absolute
	 * rotation in the shape (the Gth row of its CG point).
	 */
	px = lin->point[0].x;
	pz = lin->point[0].z;
	x[0] = px;
	z[0] = pz;
	for (int j = 0; j < lin->nseg; j++) {
		double ex = lin->point[j + 1].x - lin->point[j].x;
		double ez = lin->point[j + 1].z - lin->point[j].z;
		double L = hypot(ex, ez), a = atan2(-ex, ez);   /* e = (-sin a, cos a) */
		double complex th;
		tl_shape_point(lin, md->x, tl_linear_cg_point(lin, j), NULL, NULL, &th);
		a += s * creal(th * rot);
		px += -L * sin(a);
		pz += L * cos(a);
		x[j + 1] = px;
		z[j + 1] = pz;
	}
	return s;
}

/*
 * Long on purpose: one figure built in order: the common range over every mode
 * and phase, then a panel per mode with its frames.
 */
tl_status
tl_linfig_modes(const tl_analysis *a, const char *model_name, const int *modes, int nmodes,
		double scale, int nframes, tl_figure **out, tl_error *err)
{
	const tl_linear *lin = &a->lin;
	int sel[TL_FIG_MAX_PANELS], nsel = 0, np = lin->nseg + 1;
	double x0[TL_MAX_SEGMENTS + 1], z0[TL_MAX_SEGMENTS + 1];
	double *xs = NULL, *zs = NULL, range[4];
	char title[TL_FIG_TEXT_MAX];
	tl_figure *fig;
	tl_status st = TL_OK;

	*out = NULL;
	if (!(scale > 0) || nframes < 1)
		return tl_error_set(err, TL_ERR_RANGE, "a mode figure needs scale > 0 and frames >= 1");
	if (modes) {
		if (nmodes < 1 || nmodes > TL_FIG_MAX_PANELS)
			return tl_error_set(err, TL_ERR_RANGE, "draw 1 to %d modes, not %d",
					    TL_FIG_MAX_PANELS, nmodes);
		for (int k = 0; k < nmodes; k++) {
			if (modes[k] < 0 || modes[k] >= a->dmp.nmodes)
				return tl_error_set(err, TL_ERR_RANGE, "no damped mode %d", modes[k] + 1);
			sel[nsel++] = modes[k];
		}
	} else {
		for (int i = 0; i < a->dmp.nmodes && nsel < TL_FIG_MAX_PANELS; i++)
			if (a->dmp.mode[i].kind == TL_ROOT_OSCILLATORY)
				sel[nsel++] = i;
		if (nsel == 0)
			return tl_error_set(err, TL_ERR_INVALID,
					    "this model has no oscillatory mode to draw");
	}
	snprintf(title, sizeof title, "Mode shapes: %s", model_name ? model_name : "");
	fig = tl_figure_alloc(title);
	xs = malloc(sizeof(double) * (size_t)np * (size_t)nframes);
	zs = malloc(sizeof(double) * (size_t)np * (size_t)nframes);
	if (fig == NULL || xs == NULL || zs == NULL) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto fail;
	}
	snprintf(fig->note, sizeof fig->note,
		 "%s of the complex shape (largest joint rotation 1, real); drawn at %.0f %% "
		 "of the chain length or %.0f deg at most",
		 nframes > 1 ? "Re(x e^(i phi)), one cycle," : "real part", 100 * scale,
		 TL_SHAPE_MAX_ROTATION * RAD2DEG);
	fig->rows = 1;
	fig->cols = nsel;
	for (int k = 0; k <= lin->nseg; k++) {
		x0[k] = lin->point[k].x;
		z0[k] = lin->point[k].z;
	}
	/*
	 * One fixed range for every panel and frame: the extent of the drawn
	 * chains over MODE_RANGE_PHASES phases of every mode, padded, and at
	 * least MODE_MIN_WIDTH of the height across so narrow chains keep
	 * readable x ticks.
	 */
	{
		double xlo = INFINITY, xhi = -INFINITY, zlo = INFINITY, zhi = -INFINITY, pad;
		for (int j = 0; j < nsel; j++)
			for (int f = 0; f < MODE_RANGE_PHASES; f++) {
				tl_shape_chain(lin, &a->dmp.mode[sel[j]], 2 * M_PI * f / MODE_RANGE_PHASES,
					       scale, xs, zs);
				for (int k = 0; k <= lin->nseg; k++) {
					xlo = fmin(xlo, fmin(xs[k], x0[k]));
					xhi = fmax(xhi, fmax(xs[k], x0[k]));
					zlo = fmin(zlo, fmin(zs[k], z0[k]));
					zhi = fmax(zhi, fmax(zs[k], z0[k]));
				}
			}
		pad = MODE_PAD * (zhi - zlo);
		zlo -= pad;
		zhi += pad;
		xlo -= pad;
		xhi += pad;
		if (xhi - xlo < MODE_MIN_WIDTH * (zhi - zlo)) {
			double mid = 0.5 * (xlo + xhi), half = 0.5 * MODE_MIN_WIDTH * (zhi - zlo);
			xlo = mid - half;
			xhi = mid + half;
		}
		range[0] = xlo;
		range[1] = xhi;
		range[2] = zlo;
		range[3] = zhi;
	}
	for (int j = 0; j < nsel; j++) {
		const tl_damped_mode *md = &a->dmp.mode[sel[j]];
		char pt[TL_FIG_TEXT_MAX];
		tl_panel *p;
		tl_series *s;
		/* more than four panels share 78 columns in text: the short forms
		 * keep each title's frequency and the x axis's unit in view */
		if (md->kind == TL_ROOT_OSCILLATORY)
			snprintf(pt, sizeof pt, nsel > 4 ? "%d: %.2f Hz, zeta %.3f"
							 : "mode %d: %.2f Hz, zeta %.3f",
				 tl_damped_oscillatory_number(&a->dmp, sel[j]), md->fn, md->zeta);
		else
			snprintf(pt, sizeof pt, "root %d (%s): %.2f Hz", sel[j] + 1,
				 tl_root_kind_name(md->kind), md->fn);
		p = tl_figure_add_panel(fig, pt, err);
		if (p == NULL) {
			st = err ? err->status : TL_ERR_RANGE;
			goto fail;
		}
		tl_axis_set(&p->x, nsel > 4 ? "x fwd" : "x forward", "m");
		tl_axis_set(&p->y, "z up", "m");
		tl_axis_range(&p->x, range[0], range[1]);
		tl_axis_range(&p->y, range[2], range[3]);
		p->equal_aspect = 1;
		p->legend = j == 0;
		p->legend_pos = TL_LEGEND_BELOW;
		for (int f = 0; f < nframes; f++)
			tl_shape_chain(lin, md, 2 * M_PI * f / nframes, scale, xs + (size_t)f * np,
				       zs + (size_t)f * np);
		s = tl_panel_add_series(p, "posture", x0, z0, np, 1, err);
		if (s == NULL) {
			st = err ? err->status : TL_ERR_NOMEM;
			goto fail;
		}
		s->color = TL_COLOR_MUTED;
		s->style = TL_STYLE_LINESPOINTS;
		s->dash = 1;
		s = tl_panel_add_series(p, "mode shape", xs, zs, np, nframes, err);
		if (s == NULL) {
			st = err ? err->status : TL_ERR_NOMEM;
			goto fail;
		}
		s->color = 0;
		s->style = TL_STYLE_LINESPOINTS;
	}
	if (nframes > 1) {
		char **titles = calloc((size_t)nframes, sizeof(char *));
		char buf[64];
		if (titles == NULL) {
			st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
			goto fail;
		}
		for (int f = 0; f < nframes; f++) {
			snprintf(buf, sizeof buf, "phase %.0f deg", 360.0 * f / nframes);
			titles[f] = strdup(buf);
		}
		st = tl_figure_set_frames(fig, nframes, (const char *const *)titles,
					  TL_SHAPE_CYCLE / nframes, err);
		for (int f = 0; f < nframes; f++)
			free(titles[f]);
		free(titles);
		if (st != TL_OK)
			goto fail;
	}
	free(xs);
	free(zs);
	/* 300 px a panel side by side (600 at least): five shapes' titles and
	 * ticks fit; the height from the shapes' aspect, no empty band */
	fig->px_width = fig->npanels * 300 > 600 ? fig->npanels * 300 : 600;
	fig->px_height = tl_gp_fit_height(fig, fig->px_width, 640);
	*out = fig;
	return TL_OK;
fail:
	free(xs);
	free(zs);
	tl_figure_free(fig);
	return st;
}

/* Unwrap phases (deg) along the array: remove jumps larger than 180 deg. */
static void
unwrap_deg(double *ph, int n)
{
	double shift = 0;

	for (int i = 1; i < n; i++) {
		double d = ph[i] + shift - ph[i - 1];
		if (d > 180)
			shift -= 360 * ceil((d - 180) / 360);
		else if (d < -180)
			shift += 360 * ceil((-180 - d) / 360);
		ph[i] += shift;
	}
}

/* The name of a point for a legend: joint name, or "SEGMENT CG". */
static void
point_label(const tl_linear *lin, int p, char *buf, size_t size)
{
	if (lin->point[p].kind == TL_POINT_CG)
		snprintf(buf, size, "%s CG", lin->point[p].name);
	else
		snprintf(buf, size, "%s", lin->point[p].name);
}

/* Channel selector for the FRF panels. */
enum { CH_MASS, CH_TZ, CH_TX };

static double complex
channel_value(const tl_frf_value *v, tl_excitation exc, int ch, int point)
{
	switch (ch) {
	case CH_MASS: return exc == TL_EXCITE_Z ? v->mass_z : v->mass_x;
	case CH_TZ: return v->tz[point];
	default: return v->tx[point];
	}
}

/*
 * Long on purpose: one figure built in order: the three panels (apparent mass,
 * z and x transmissibility, each with its phase), their markers (the targets'
 * frequencies, the static mass), the shared legend.
 */
tl_status
tl_linfig_frf(const tl_analysis *a, const char *model_name, const tl_linfig_frf_opts *o,
	      tl_figure **out, tl_error *err)
{
	const tl_linear *lin = &a->lin;
	int n = tl_frf_grid_count(&o->grid);
	int nch = 1 + 2 * o->npoints;
	double *f = NULL, *mag = NULL, *ph = NULL;
	tl_frf_work w;
	tl_frf_value v;
	tl_figure *fig = NULL;
	char title[TL_FIG_TEXT_MAX];
	const char *dir = tl_excitation_name(o->exc);
	tl_status st = TL_OK;

	*out = NULL;
	if (n < 2)
		return tl_error_set(err, TL_ERR_RANGE, "the frequency grid needs two points or more");
	/* a growing root: H describes no motion the chain reaches (analysis.h) */
	if ((st = tl_analysis_steady(a, NULL, err)) != TL_OK)
		return st;
	if (o->npoints < 0 || o->npoints > TL_MAX_POINTS)
		return tl_error_set(err, TL_ERR_RANGE, "too many points");
	for (int k = 0; k < o->npoints; k++)
		if (o->points[k] < 0 || o->points[k] >= lin->npoints)
			return tl_error_set(err, TL_ERR_RANGE, "no point %d", o->points[k]);
	f = malloc(sizeof(double) * (size_t)n);
	mag = malloc(sizeof(double) * (size_t)n * (size_t)nch);
	ph = malloc(sizeof(double) * (size_t)n * (size_t)nch);
	if (f == NULL || mag == NULL || ph == NULL) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto done;
	}
	for (int i = 0; i < n; i++) {
		f[i] = tl_frf_grid_at(&o->grid, i);
		st = tl_frf_eval(lin, o->exc, f[i], &w, &v, err);
		if (st != TL_OK)
			goto done;
		for (int c = 0; c < nch; c++) {
			int chan = c == 0 ? CH_MASS : (c - 1) % 2 == 0 ? CH_TZ : CH_TX;
			int point = c == 0 ? 0 : o->points[(c - 1) / 2];
			double complex val = channel_value(&v, o->exc, chan, point);
			mag[(size_t)c * n + i] = cabs(val);
			ph[(size_t)c * n + i] = carg(val) * RAD2DEG;
		}
	}
	for (int c = 0; c < nch; c++)
		unwrap_deg(ph + (size_t)c * n, n);

	snprintf(title, sizeof title, "Frequency response, %s platform motion: %s", dir,
		 model_name ? model_name : "");
	fig = tl_figure_alloc(title);
	if (fig == NULL) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto done;
	}
	if (o->targets && o->targets->nmodes > 0)
		snprintf(fig->note, sizeof fig->note, "dashed lines: target frequencies, %.200s",
			 o->targets->name);
	if (o->phase) {
		fig->rows = 3;
		fig->cols = 2;
	}
	/* panels: apparent mass; transmissibility z; transmissibility x (+ phase each) */
	for (int panel = 0; panel < 3; panel++) {
		for (int which = 0; which <= o->phase; which++) {
			char pt[TL_FIG_TEXT_MAX];
			tl_panel *p;
			/* both ends named: "a_z / a_z" read as a number over itself; the
			 * numerator is the legend's point (the one point when alone) */
			char num[64];   /* a joint name or "SEGMENT CG" */
			if (o->npoints == 1)
				point_label(lin, o->points[0], num, sizeof num);
			else
				snprintf(num, sizeof num, "point");
			if (panel == 0)
				snprintf(pt, sizeof pt, "apparent mass: seat F_%c / seat a_%c%s",
					 o->exc == TL_EXCITE_Z ? 'z' : 'x',
					 o->exc == TL_EXCITE_Z ? 'z' : 'x', which ? ", phase" : "");
			else
				snprintf(pt, sizeof pt, "transmissibility: %s a_%c / seat a_%c%s", num,
					 panel == 1 ? 'z' : 'x', o->exc == TL_EXCITE_Z ? 'z' : 'x',
					 which ? ", phase" : "");
			p = tl_figure_add_panel(fig, pt, err);
			if (p == NULL) {
				st = err ? err->status : TL_ERR_RANGE;
				goto done;
			}
			tl_axis_set(&p->x, "frequency", "Hz");
			tl_axis_range(&p->x, f[0], f[n - 1]);
			p->x.log = o->logx;
			if (which) {
				tl_axis_set(&p->y, "phase", "deg");
			} else {
				tl_axis_set(&p->y, panel == 0 ? "|apparent mass|" : "|transmissibility|",
					    panel == 0 ? "kg" : "");
				p->y.log = o->logy;
			}
			if (o->targets)
				for (int k = 0; k < o->targets->nmodes; k++) {
					char lab[32];
					snprintf(lab, sizeof lab, "%.2f", o->targets->mode[k].f);
					if (tl_panel_add_marker(p, 1, o->targets->mode[k].f, lab, err) == NULL) {
						st = err ? err->status : TL_ERR_RANGE;
						goto done;
					}
				}
			if (panel == 0 && !which) {
				char lab[64];
				snprintf(lab, sizeof lab, "total mass %.1f kg", lin->mass);
				if (tl_panel_add_marker(p, 0, lin->mass, lab, err) == NULL) {
					st = err ? err->status : TL_ERR_RANGE;
					goto done;
				}
			}
			for (int c = 0; c < nch; c++) {
				char lab[TL_FIG_TEXT_MAX];
				int chan = c == 0 ? CH_MASS : (c - 1) % 2 == 0 ? CH_TZ : CH_TX;
				tl_series *s;
				if ((panel == 0) != (chan == CH_MASS) ||
				    (panel == 1 && chan != CH_TZ) || (panel == 2 && chan != CH_TX))
					continue;
				if (c == 0)
					snprintf(lab, sizeof lab, "model");
				else
					point_label(lin, o->points[(c - 1) / 2], lab, sizeof lab);
				s = tl_panel_add_series(p, lab, f, (which ? ph : mag) + (size_t)c * n, n, 1,
							err);
				if (s == NULL) {
					st = err ? err->status : TL_ERR_NOMEM;
					goto done;
				}
				s->color = (p->nseries - 1) % TL_FIG_NCOLORS;
				tl_series_nth_style(s, p->nseries - 1);
			}
			if (panel == 0 && !which && !o->logy) {
				/* from zero: a few per cent of ripple is not a resonance */
				double top = lin->mass;
				for (int i = 0; i < n; i++)
					top = fmax(top, mag[i]);
				tl_axis_range(&p->y, 0.0, 1.1 * top);
			}
			if (panel == 0)
				p->legend = 0;
			/* the two transmissibility panels have the same curves: one
			 * legend, under the figure, off the curves */
			else if (panel == 1 && !which)
				p->legend_pos = TL_LEGEND_BELOW;
			else
				p->legend = 0;
		}
	}
	/* three panels stacked, each tall enough for its tick labels and the
	 * total mass's label off the axis; with phases, six in two columns */
	fig->px_width = o->phase ? 1200 : 900;
	fig->px_height = o->phase ? 1000 : 900;
	*out = fig;
	fig = NULL;
done:
	tl_figure_free(fig);
	free(f);
	free(mag);
	free(ph);
	return st;
}
