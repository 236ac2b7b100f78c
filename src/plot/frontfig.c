/*
 * frontfig.c - the Pareto front of an identification as a figure
 * (frontfig.h): one panel, the front's points joined in order of E_f
 * (they trade one error for the other), the reference model a lone mark.
 */
#include "config.h"
#include "frontfig.h"

#include <math.h>
#include <stdlib.h>

/* Room around the points, a share of their span: none sits on the frame. */
#define FRONT_PAD 0.08

/*
 * Fix an axis to [lo, hi] widened by FRONT_PAD of the span on each side; a
 * span of zero (one point, or all alike) by that share of unit instead.
 * The errors are >= 0, yet the range goes below 0 too: a point at 0 is
 * then inside the frame, not on its corner.
 */
static void
pad_axis(tl_axis *ax, double lo, double hi, double unit)
{
	double span = hi - lo;

	if (!(span > 0))
		span = fmax(fabs(hi), unit);
	tl_axis_range(ax, lo - FRONT_PAD * span, hi + FRONT_PAD * span);
}

tl_figure *
tl_fig_front(const tl_id_front *front, const char *title, double ref_f, double ref_zeta,
	     const char *ref_label, tl_error *err)
{
	tl_figure *fig = tl_figure_alloc(title);
	double *x = malloc(sizeof(double) * (size_t)(front->npoints > 0 ? front->npoints : 1));
	double *y = malloc(sizeof(double) * (size_t)(front->npoints > 0 ? front->npoints : 1));
	tl_panel *p;
	tl_series *s;

	if (fig == NULL || x == NULL || y == NULL)
		goto nomem;
	p = tl_figure_add_panel(fig, "", err);
	if (p == NULL)
		goto fail;
	/* under the figure: inside the frame the legend sat on the reference's point */
	p->legend_pos = TL_LEGEND_BELOW;
	tl_axis_set(&p->x, "max frequency error", "%");
	tl_axis_set(&p->y, "max damping-ratio error", "");
	for (int i = 0; i < front->npoints; i++) {
		x[i] = 100 * front->pt[i].err_f;
		y[i] = front->pt[i].err_zeta;
	}
	s = tl_panel_add_series(p, "front (non-dominated fits)", x, y, front->npoints, 1, err);
	if (s == NULL)
		goto fail;
	s->style = TL_STYLE_LINESPOINTS;
	{
		double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
		int n = 0;
		for (int i = 0; i < front->npoints; i++) {
			if (!isfinite(x[i]) || !isfinite(y[i]))
				continue;
			xlo = fmin(xlo, x[i]);
			xhi = fmax(xhi, x[i]);
			ylo = fmin(ylo, y[i]);
			yhi = fmax(yhi, y[i]);
			n++;
		}
		if (isfinite(ref_f) && isfinite(ref_zeta)) {
			xlo = fmin(xlo, 100 * ref_f);
			xhi = fmax(xhi, 100 * ref_f);
			ylo = fmin(ylo, ref_zeta);
			yhi = fmax(yhi, ref_zeta);
			n++;
		}
		/* units: 1 % of frequency error, 0.01 of damping ratio */
		if (n > 0) {
			pad_axis(&p->x, xlo, xhi, 1.0);
			pad_axis(&p->y, ylo, yhi, 0.01);
		}
	}
	if (isfinite(ref_f) && isfinite(ref_zeta)) {
		double rx = 100 * ref_f, ry = ref_zeta;
		s = tl_panel_add_series(p, ref_label, &rx, &ry, 1, 1, err);
		if (s == NULL)
			goto fail;
		s->style = TL_STYLE_POINTS;
		s->color = 1;
	}
	free(x);
	free(y);
	return fig;
nomem:
	tl_error_set(err, TL_ERR_NOMEM, "out of memory");
fail:
	free(x);
	free(y);
	tl_figure_free(fig);
	return NULL;
}
