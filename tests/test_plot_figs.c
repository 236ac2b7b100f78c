/*
 * test_plot_figs.c - the figures built from core data and from time
 * histories, and the figures of a study file (their points are the file's
 * numbers, the tornado's indices those of tl_sobol_estimate); mode shapes are chains of rigid links that do not move at the
 * platform, scaled as documented, their animation is Re(x e^{i phi}); the
 * FRF figure's apparent mass tends to the total mass; impact figures convert
 * units once; the CSV reader and the stick-figure animation.
 */
#include "config.h"
#include "plot/frontfig.h"
#include "plot/impactfig.h"
#include "plot/linfig.h"
#include "plot/sweepfig.h"
#include "plot/canvas.h"
#include "core/datapath.h"
#include "core/fileio.h"
#include "check.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static tl_analysis an;   /* large: static */

static int
load_default(tl_model *m)
{
	char path[TL_PATH_MAX];
	tl_error err;

	if (tl_data_find("models", TL_DEFAULT_MODEL, NULL, path, sizeof path, &err) != TL_OK ||
	    tl_model_read(path, m, &err) != TL_OK || tl_analysis_run(m, TL_GRAVITY_MODEL, &an, &err) != TL_OK) {
		printf("cannot load the default model: %s\n", err.text);
		return -1;
	}
	return 0;
}

static void
test_modes(const tl_model *m)
{
	const tl_linear *lin = &an.lin;
	tl_figure *fig = NULL, *anim = NULL;
	tl_error err;
	int nosc = tl_damped_count_oscillatory(&an.dmp);
	double L = tl_shape_chain_length(lin), seglen = 0;

	for (int s = 0; s < m->nseg; s++)
		seglen += m->seg[s].L;
	CHECK_REL("chain length = sum of the segment lengths", L, seglen, 1e-12);
	CHECK(tl_linfig_modes(&an, m->name, NULL, 0, 0.15, 1, &fig, &err) == TL_OK,
	      "mode figure: %s", err.text);
	if (fig == NULL)
		return;
	CHECK(fig->npanels == nosc, "one panel per oscillatory mode (%d, %d)", fig->npanels, nosc);
	CHECK(strstr(fig->title, m->name) != NULL, "the model name in the title");
	for (int j = 0, i = 0; j < fig->npanels; j++, i++) {
		const tl_panel *p = &fig->panel[j];
		const tl_series *post = &p->series[0], *shape = &p->series[1];
		const tl_damped_mode *md;
		double big = 0, worst = 0;
		char want[64];
		while (an.dmp.mode[i].kind != TL_ROOT_OSCILLATORY)
			i++;
		md = &an.dmp.mode[i];
		snprintf(want, sizeof want, "%.2f Hz, zeta %.3f", md->fn, md->zeta);
		CHECK(strstr(p->title, want) != NULL, "panel %d title '%s' has '%s'", j, p->title, want);
		CHECK(p->nseries == 2 && post->n == lin->nseg + 1 && shape->n == lin->nseg + 1,
		      "panel %d: posture and shape, %d points", j, lin->nseg + 1);
		CHECK(post->x[0] == 0 && post->y[0] == 0, "the chain starts at the first joint");
		CHECK(shape->x[0] == post->x[0] && shape->y[0] == post->y[0] &&
		      shape->x[1] != post->x[1],
		      "panel %d: the joint on the fixed platform does not move", j);
		for (int k = 0; k < shape->n; k++) {
			double complex dx, dz;
			tl_shape_point(lin, md->x, k, &dx, &dz, NULL);
			big = fmax(big, sqrt(pow(cabs(dx), 2) + pow(cabs(dz), 2)));
		}
		/* rigid segments: each drawn link keeps its length */
		for (int k = 0; k + 1 < shape->n; k++) {
			double l0 = hypot(post->x[k + 1] - post->x[k], post->y[k + 1] - post->y[k]);
			double l1 = hypot(shape->x[k + 1] - shape->x[k], shape->y[k + 1] - shape->y[k]);
			worst = fmax(worst, fabs(l1 - l0));
		}
		CHECK(worst < 1e-12, "panel %d: links keep their length (worst %.3g m)", j, worst);
		{
			/* to first order the drawn motion is s Re(d), s = scale L / max|d|; the
			   rest is second order: a tenth of the scale leaves a tenth of the
			   relative error */
			double e[2];
			for (int t = 0; t < 2; t++) {
				double sc = t ? 1e-5 : 1e-4, s = sc * L / big, err_max = 0;
				double xs[TL_MAX_SEGMENTS + 1], zs[TL_MAX_SEGMENTS + 1];
				CHECK_REL("tl_shape_chain returns s", tl_shape_chain(lin, md, 0, sc, xs, zs),
					  s, 1e-12);
				for (int k = 0; k < shape->n; k++) {
					double complex dx, dz;
					tl_shape_point(lin, md->x, k, &dx, &dz, NULL);
					err_max = fmax(err_max, fabs(xs[k] - post->x[k] - s * creal(dx)));
					err_max = fmax(err_max, fabs(zs[k] - post->y[k] - s * creal(dz)));
				}
				e[t] = err_max / (sc * L);
			}
			CHECK(e[1] < 1e-3, "panel %d: drawn motion = s Re(d) to first order (%.3g)", j,
			      e[1]);
			CHECK(e[0] / e[1] > 5 && e[0] / e[1] < 20,
			      "panel %d: the rest is second order (relative error ratio %.3g, 10 expected)",
			      j, e[0] / e[1]);
		}
	}
	tl_figure_free(fig);

	/* animation: 4 frames at phi = 0, pi/2, pi, 3 pi/2: frame f is tl_shape_chain at
	   2 pi f / 4; to first order frame 1 moves by -s Im(d) and frame 2 by -s Re(d) */
	{
		int sel[1] = { 0 };
		while (an.dmp.mode[sel[0]].kind != TL_ROOT_OSCILLATORY)
			sel[0]++;
		CHECK(tl_linfig_modes(&an, m->name, sel, 1, 0.15, 4, &anim, &err) == TL_OK,
		      "animation: %s", err.text);
		if (anim) {
			const tl_series *sh = &anim->panel[0].series[1];
			const tl_damped_mode *md = &an.dmp.mode[sel[0]];
			double xs[TL_MAX_SEGMENTS + 1], zs[TL_MAX_SEGMENTS + 1], same = 0;
			double quarter = 0, half = 0, sc = 1e-4, s;
			int n = sh->n;
			CHECK(anim->nframes == 4 && sh->nframes == 4 && anim->frame_title,
			      "4 frames with titles");
			for (int f = 0; f < 4; f++) {
				tl_shape_chain(lin, md, 2 * M_PI * f / 4, 0.15, xs, zs);
				for (int k = 0; k < n; k++)
					same = fmax(same, fabs(sh->x[f * n + k] - xs[k]) +
							  fabs(sh->y[f * n + k] - zs[k]));
			}
			CHECK(same < 1e-15, "frame f is the chain at phase 2 pi f / 4 (%.3g)", same);
			s = tl_shape_chain(lin, md, M_PI / 2, sc, xs, zs);
			for (int k = 0; k < n; k++) {
				double complex dx, dz;
				tl_shape_point(lin, md->x, k, &dx, &dz, NULL);
				quarter = fmax(quarter, fabs(xs[k] - lin->point[k].x + s * cimag(dx)));
				quarter = fmax(quarter, fabs(zs[k] - lin->point[k].z + s * cimag(dz)));
			}
			tl_shape_chain(lin, md, M_PI, sc, xs, zs);
			for (int k = 0; k < n; k++) {
				double complex dx, dz;
				tl_shape_point(lin, md->x, k, &dx, &dz, NULL);
				half = fmax(half, fabs(xs[k] - lin->point[k].x + s * creal(dx)));
				half = fmax(half, fabs(zs[k] - lin->point[k].z + s * creal(dz)));
			}
			CHECK(quarter < 1e-3 * sc * L, "phase pi/2 moves by -s Im(d) (%.3g)", quarter);
			CHECK(half < 1e-3 * sc * L, "phase pi moves by -s Re(d) (%.3g)", half);
			CHECK(anim->panel[0].x.fixed && anim->panel[0].y.fixed,
			      "the animation's axes stand still");
			{
				/* every frame inside the fixed ranges */
				int inside = 1;
				for (int i = 0; i < 4 * n; i++)
					if (sh->x[i] < anim->panel[0].x.min || sh->x[i] > anim->panel[0].x.max ||
					    sh->y[i] < anim->panel[0].y.min || sh->y[i] > anim->panel[0].y.max)
						inside = 0;
				CHECK(inside, "every frame inside the axes");
			}
		}
		tl_figure_free(anim);
	}
	{
		int bad[1] = { 99 };
		CHECK(tl_linfig_modes(&an, "", bad, 1, 0.15, 1, &fig, &err) == TL_ERR_RANGE,
		      "a mode that does not exist is refused");
	}
}

static void
test_frf(void)
{
	tl_linfig_frf_opts o;
	tl_targets t;
	tl_figure *fig = NULL;
	tl_error err;
	int pts[2] = { 1, tl_linear_cg_point(&an.lin, an.lin.nseg - 1) };

	memset(&t, 0, sizeof t);
	snprintf(t.name, sizeof t.name, "targets");
	t.nmodes = 2;
	t.mode[0].f = 1.82;
	t.mode[1].f = 17.58;
	o.exc = TL_EXCITE_Z;
	o.grid.f0 = 0.01;
	o.grid.f1 = 35;
	o.grid.df = 0.01;
	o.points = pts;
	o.npoints = 2;
	o.phase = 1;
	o.logx = o.logy = 0;
	o.targets = &t;
	CHECK(tl_linfig_frf(&an, "model", &o, &fig, &err) == TL_OK, "FRF figure: %s", err.text);
	if (fig == NULL)
		return;
	CHECK(fig->npanels == 6, "3 magnitude and 3 phase panels (%d)", fig->npanels);
	{
		const tl_panel *p = &fig->panel[0];
		const tl_series *s = &p->series[0];
		CHECK(s->n == tl_frf_grid_count(&o.grid), "one point per frequency");
		/* the apparent mass tends to the total carried mass as f -> 0 */
		CHECK_REL("apparent mass at 0.01 Hz / total mass", s->y[0], an.lin.mass, 1e-3);
		CHECK(p->nmarkers == 3 && p->marker[0].vertical && p->marker[0].value == 1.82 &&
		      !p->marker[2].vertical && p->marker[2].value == an.lin.mass,
		      "target frequencies and the total mass marked");
		CHECK(strcmp(p->marker[0].label, "1.82") == 0, "marker labelled 1.82");
	}
	{
		/* vertical transmissibility of the joint above the base: 1 at f -> 0 */
		const tl_series *s = &fig->panel[2].series[0];
		CHECK_REL("a_z/a_z of L3 at 0.01 Hz", s->y[0], 1.0, 1e-3);
		CHECK(strcmp(s->label, an.lin.point[1].name) == 0, "legend names the point");
		CHECK(strstr(fig->panel[2].series[1].label, " CG") != NULL, "CG points say so");
	}
	{
		/* as a lecturer projects it: the apparent mass from zero (a few per
		 * cent of ripple is not a resonance), one legend for the two
		 * transmissibility panels, under the figure, and a note without
		 * nested parentheses */
		const tl_panel *pm = &fig->panel[0];
		int below = 0, legends = 0;
		CHECK(pm->y.fixed && pm->y.min == 0.0 && pm->y.max >= an.lin.mass,
		      "apparent mass from 0 (%g to %g kg)", pm->y.min, pm->y.max);
		for (int i = 0; i < fig->npanels; i++) {
			legends += fig->panel[i].legend;
			below += fig->panel[i].legend && fig->panel[i].legend_pos == TL_LEGEND_BELOW;
		}
		CHECK(legends == 1 && below == 1, "one legend, under the figure (%d, %d below)",
		      legends, below);
		CHECK(strstr(fig->note, "(targets)") == NULL && strstr(fig->note, ", targets"),
		      "the note names the targets without parentheses: %s", fig->note);
	}
	{
		/* phases are continuous (unwrapped): no step above 180 deg between points */
		const tl_series *s = &fig->panel[5].series[1];
		double jump = 0;
		for (int i = 1; i < s->n; i++)
			jump = fmax(jump, fabs(s->y[i] - s->y[i - 1]));
		CHECK(jump < 180, "phase unwrapped (largest step %.1f deg)", jump);
	}
	/* titles name both ends of each ratio ("a_z / a_z" read as a number over
	 * itself); the size it is laid out for goes with it (plot -o and G alike) */
	CHECK(strcmp(fig->panel[0].title, "apparent mass: seat F_z / seat a_z") == 0 &&
	      strcmp(fig->panel[2].title, "transmissibility: point a_z / seat a_z") == 0,
	      "titles: '%s', '%s'", fig->panel[0].title, fig->panel[2].title);
	CHECK(fig->px_width == 1200 && fig->px_height == 1000, "with phases 1200x1000 (%dx%d)",
	      fig->px_width, fig->px_height);
	tl_figure_free(fig);
	o.npoints = 1;
	o.phase = 0;
	CHECK(tl_linfig_frf(&an, "model", &o, &fig, &err) == TL_OK, "FRF figure: %s", err.text);
	if (fig == NULL)
		return;
	{
		char want[96];
		snprintf(want, sizeof want, "transmissibility: %s a_x / seat a_z", an.lin.point[pts[0]].name);
		CHECK(strcmp(fig->panel[2].title, want) == 0, "one point: '%s', not '%s'",
		      fig->panel[2].title, want);
	}
	CHECK(fig->px_width == 900 && fig->px_height == 900, "900x900 (%dx%d)", fig->px_width,
	      fig->px_height);
	tl_figure_free(fig);
}

/*
 * The Pareto front's figure: a front point at (0, 0) and the reference
 * model's at (4.396 %, 0.046) (identify --front on the shipped model) are
 * inside the frame, not on its corner or edge, and the legend is under the
 * figure, off the data.
 */
static void
test_front(void)
{
	static tl_id_front fr;
	tl_figure *fig;
	tl_error err;
	tl_canvas *c = tl_canvas_alloc(70, 22);
	tl_canvas_area a;

	memset(&fr, 0, sizeof fr);
	fr.npoints = 1;
	fr.pt[0].err_f = 0;
	fr.pt[0].err_zeta = 0;
	fig = tl_fig_front(&fr, "front", 0.04396, 0.046, "reference model", &err);
	CHECK(fig != NULL, "front figure: %s", err.text);
	if (fig == NULL)
		return;
	{
		const tl_panel *p = &fig->panel[0];
		double sx = 4.396, sy = 0.046;
		CHECK(p->x.fixed && p->y.fixed, "front: the axes are fixed");
		CHECK(p->x.min <= -0.05 * sx && p->x.max >= 4.396 + 0.05 * sx,
		      "front: x %g to %g leaves room around 0 and 4.396 %%", p->x.min, p->x.max);
		CHECK(p->y.min <= -0.05 * sy && p->y.max >= 0.046 + 0.05 * sy,
		      "front: y %g to %g leaves room around 0 and 0.046", p->y.min, p->y.max);
		CHECK(p->legend && p->legend_pos == TL_LEGEND_BELOW, "front: the legend under the figure");
	}
	CHECK(tl_canvas_draw(c, fig, 0, TL_TEXT_ASCII, &err) == TL_OK, "front drawn: %s", err.text);
	CHECK(tl_canvas_area_of(c, 0, &a) == 0, "front: a plot area");
	{
		int col, row;
		CHECK(tl_canvas_map(c, 0, 0.0, 0.0, &col, &row) == 0 && col > a.col &&
		      row < a.row + a.height - 1,
		      "front: (0, 0) at cell %d,%d is on the frame (area from %d, rows %d-%d)", col, row,
		      a.col, a.row, a.row + a.height - 1);
	}
	tl_figure_free(fig);
	/* one point and no reference: a span of nothing still gets room */
	fig = tl_fig_front(&fr, "front", NAN, NAN, "", &err);
	CHECK(fig != NULL && fig->panel[0].x.min < 0 && fig->panel[0].x.max > 0 &&
	      fig->panel[0].y.min < 0 && fig->panel[0].y.max > 0,
	      "front: a lone point at 0 is inside the frame");
	tl_figure_free(fig);
	tl_canvas_free(c);
}

#define NT 301

static void
test_impact(void)
{
	static double t[NT], ax[NT], rot[NT], dx[NT], ax2[NT];
	tl_history runs[2];
	tl_figure *fig = NULL;
	tl_error err;
	tl_hist_channel only[2] = { TL_HIST_HEAD_TORSO, TL_HIST_T1_AX };

	for (int i = 0; i < NT; i++) {
		t[i] = i * 1e-3;
		ax[i] = TL_STANDARD_GRAVITY * 10 * sin(M_PI * t[i] / 0.3);  /* 10 g peak */
		ax2[i] = 1.345 * ax[i];
		rot[i] = M_PI / 6 * sin(M_PI * t[i] / 0.3);                /* 30 deg peak */
		dx[i] = -0.077 * sin(M_PI * t[i] / 0.3);                   /* -77 mm */
	}
	memset(runs, 0, sizeof runs);
	runs[0].label = "flexible";
	runs[0].n = NT;
	runs[0].t = t;
	runs[0].ch[TL_HIST_T1_AX] = ax;
	runs[0].ch[TL_HIST_HEAD_TORSO] = rot;
	runs[0].ch[TL_HIST_C1T1_DX] = dx;
	runs[1] = runs[0];
	runs[1].label = "rigid";
	runs[1].ch[TL_HIST_T1_AX] = ax2;
	CHECK(tl_impact_figure(runs, 2, NULL, 0, "impact", &fig, &err) == TL_ERR_INVALID &&
	      strstr(err.text, "t1_x"), "the paper's six panels need every channel: %s", err.text);
	CHECK(tl_impact_figure(runs, 2, only, 2, "impact", &fig, &err) == TL_OK, "two panels: %s",
	      err.text);
	if (fig) {
		const tl_series *r = &fig->panel[0].series[0];
		const tl_series *a1 = &fig->panel[1].series[0], *a2 = &fig->panel[1].series[1];
		CHECK(strstr(fig->panel[0].title, "15b") && strstr(fig->panel[1].title, "14a"),
		      "panels in the order asked, named after the paper's figures");
		CHECK_REL("time in ms", r->x[150], 150.0, 1e-12);
		CHECK_REL("rotation in deg at the peak", r->y[150], 30.0, 1e-12);
		CHECK_REL("acceleration in g at the peak", a1->y[150], 10.0, 1e-12);
		CHECK_REL("second run", a2->y[150], 13.45, 1e-12);
		CHECK(a1->color != a2->color && a1->dash != a2->dash,
		      "the two runs differ in colour and dash");
		CHECK(strcmp(fig->panel[1].y.unit, "g") == 0 && strcmp(fig->panel[0].y.unit, "deg") == 0,
		      "display units");
		CHECK(fig->panel[0].legend && !fig->panel[1].legend, "one legend, in the first panel");
		tl_figure_free(fig);
	}
	runs[0].n = 0;
	CHECK(tl_impact_figure(runs, 2, only, 2, "impact", &fig, &err) == TL_ERR_INVALID,
	      "a run without samples is refused");
}

static void
test_stick(void)
{
	/* run 0 at 1 ms, run 1 at 0.5 ms; bodies of 3 points, seat of 2 */
	static double t0[101], t1[201], b0x[101 * 3], b0z[101 * 3], b1x[201 * 3], b1z[201 * 3];
	static double sx[101 * 2], sz[101 * 2];
	tl_stick_run runs[2];
	tl_figure *fig = NULL;
	tl_error err;

	for (int f = 0; f < 101; f++) {
		t0[f] = f * 1e-3;
		for (int k = 0; k < 3; k++) {
			b0x[f * 3 + k] = -t0[f] * k;
			b0z[f * 3 + k] = 0.3 * k;
		}
		sx[f * 2] = 0;
		sz[f * 2] = 0;
		sx[f * 2 + 1] = -0.2;
		sz[f * 2 + 1] = 0.6;
	}
	for (int f = 0; f < 201; f++) {
		t1[f] = f * 0.5e-3;
		for (int k = 0; k < 3; k++) {
			b1x[f * 3 + k] = -2 * t1[f] * k;
			b1z[f * 3 + k] = 0.3 * k;
		}
	}
	runs[0] = (tl_stick_run){ "flexible", 101, t0, 3, b0x, b0z, 2, sx, sz };
	runs[1] = (tl_stick_run){ "rigid", 201, t1, 3, b1x, b1z, 0, NULL, NULL };
	CHECK(tl_impact_stick_figure(runs, 2, 0.01, "stick", &fig, &err) == TL_OK, "stick: %s",
	      err.text);
	if (fig) {
		const tl_series *body1 = &fig->panel[1].series[0];
		CHECK(fig->nframes == 11, "frames every 10 ms over 100 ms: %d", fig->nframes);
		CHECK(fig->npanels == 2 && fig->panel[0].nseries == 2 && fig->panel[1].nseries == 1,
		      "a panel per run; seat where given");
		CHECK(strcmp(fig->frame_title[3], "t = 30 ms") == 0, "frame title '%s'",
		      fig->frame_title[3]);
		/* frame 3 of run 1 is its sample at 30 ms: x of point 2 = -2 * 0.03 * 2 */
		CHECK_REL("run 1 frame at 30 ms", body1->x[3 * 3 + 2], -0.12, 1e-12);
		CHECK_REL("10 times slower than life", fig->frame_delay, 0.1, 1e-9);
		CHECK(fig->panel[0].equal_aspect, "equal scales");
		tl_figure_free(fig);
	}
	CHECK(tl_impact_stick_figure(runs, 2, 1e-6, "stick", &fig, &err) == TL_OK &&
	      fig->nframes == 101, "dt below the sample step keeps every frame");
	tl_figure_free(fig);
}

static const char *csv_ok =
	"# a run\n"
	"time_ms, t1_ax_g, t1_x_mm, head_torso_rotation_deg, c1_t1_vx_m_s, unknown_col,"
	"body_S2_x_m, body_S2_z_m, body_head_top_z_mm, body_head_top_x_mm, seat_a_x_m, seat_a_z_m\n"
	"0, 0, 0, 0, 0, 7, 0, 0, 800, -10, 0.1, 0\n"
	"\n"
	"10, 1, -5.5, 30, -0.25, 7, 0.01, 0, 790, -20, 0.1, 0\r\n"
	"20, \"2\", , 60, -0.5, 7, 0.02, 0, 780, -30, , \n";

static void
write_text(const char *path, const char *text)
{
	FILE *fp = fopen(path, "w");
	fputs(text, fp);
	fclose(fp);
}

static void
test_csv(void)
{
	tl_history_data d;
	tl_error err;
	const char *path = "test-plot-figs.csv";

	write_text(path, csv_ok);
	CHECK(tl_history_read_csv(path, NULL, &d, &err) == TL_OK, "csv read: %s", err.text);
	CHECK(d.h.n == 3 && strcmp(d.h.label, "test-plot-figs") == 0, "3 rows, label from the name");
	if (d.h.n == 3) {
		CHECK_REL("time_ms -> s", d.h.t[2], 0.020, 1e-15);
		CHECK_REL("g -> m/s^2", d.h.ch[TL_HIST_T1_AX][1], TL_STANDARD_GRAVITY, 1e-15);
		CHECK_REL("mm -> m", d.h.ch[TL_HIST_T1_X][1], -5.5e-3, 1e-15);
		CHECK(isnan(d.h.ch[TL_HIST_T1_X][2]), "an empty field is NaN");
		CHECK_REL("deg -> rad", d.h.ch[TL_HIST_HEAD_TORSO][2], M_PI / 3, 1e-15);
		CHECK_REL("m/s", d.h.ch[TL_HIST_C1T1_VX][2], -0.5, 1e-15);
		CHECK(d.h.ch[TL_HIST_T1_Z] == NULL, "absent channels stay NULL");
		CHECK(d.stick.nframes == 3 && d.stick.nbody == 2 && d.stick.nseat == 1,
		      "stick columns: 2 body points, 1 seat point");
		CHECK_REL("body point 2 x (mm -> m), frame 1", d.stick.body_x[1 * 2 + 1], -0.020, 1e-15);
		CHECK_REL("body point 2 z, frame 2", d.stick.body_z[2 * 2 + 1], 0.780, 1e-15);
		CHECK(isnan(d.stick.seat_x[2]), "an empty seat point lifts the pen");
	}
	tl_history_data_done(&d);

	write_text(path, "time_s,t1_ax_g\n0,1\n0.1,x2\n");
	CHECK(tl_history_read_csv(path, "r", &d, &err) == TL_ERR_SYNTAX &&
	      strstr(err.text, "test-plot-figs.csv:3:") && strstr(err.text, "'x2'"),
	      "a bad number names file and line: %s", err.text);
	write_text(path, "time_s,t1_ax_g\n0,1\n0,2\n");
	CHECK(tl_history_read_csv(path, "r", &d, &err) == TL_ERR_SYNTAX &&
	      strstr(err.text, ":3: time does not increase"), "time must increase: %s", err.text);
	write_text(path, "t1_ax_g,t1_x_mm\n0,1\n");
	CHECK(tl_history_read_csv(path, "r", &d, &err) == TL_ERR_SYNTAX &&
	      strstr(err.text, ":1: no time column"), "no time column: %s", err.text);
	write_text(path, "time_s,foo\n0,1\n");
	CHECK(tl_history_read_csv(path, "r", &d, &err) == TL_ERR_SYNTAX &&
	      strstr(err.text, "no known channel"), "no known channel: %s", err.text);
	write_text(path, "time_s,t1_ax_g\n0,1,2\n");
	CHECK(tl_history_read_csv(path, "r", &d, &err) == TL_ERR_SYNTAX &&
	      strstr(err.text, ":2: 3 fields where the header has 2"), "field count: %s", err.text);
	write_text(path, "time_s,t1_ax_g,body_a_x_m\n0,1,2\n");
	CHECK(tl_history_read_csv(path, "r", &d, &err) == TL_ERR_SYNTAX &&
	      strstr(err.text, "body_a") && strstr(err.text, "_z"), "a point needs x and z: %s",
	      err.text);
	write_text(path, "time_s,t1_ax_g,t1_ax_m_s2\n0,1,2\n");
	CHECK(tl_history_read_csv(path, "r", &d, &err) == TL_ERR_SYNTAX &&
	      strstr(err.text, "two columns"), "a channel twice: %s", err.text);
	/* both definitions of a channel (impact --csv): the sled-axes one is read,
	 * whichever comes first */
	write_text(path, "time_s,t1_ax_sled_g,t1_ax_g,c1_t1_dx_mm,c1_t1_dx_sled_mm\n0,1,2,3,4\n");
	CHECK(tl_history_read_csv(path, "r", &d, &err) == TL_OK, "sled and T1 frame: %s", err.text);
	if (d.h.n == 1) {
		CHECK_REL("t1_ax_sled preferred", d.h.ch[TL_HIST_T1_AX][0], TL_STANDARD_GRAVITY,
			  1e-15);
		CHECK_REL("c1_t1_dx_sled preferred", d.h.ch[TL_HIST_C1T1_DX][0], 4e-3, 1e-15);
	}
	tl_history_data_done(&d);
	write_text(path, "time_s,c1_t1_vx_sled_m_s\n0,1.5\n");
	CHECK(tl_history_read_csv(path, "r", &d, &err) == TL_OK && d.h.ch[TL_HIST_C1T1_VX] &&
	      d.h.ch[TL_HIST_C1T1_VX][0] == 1.5, "the sled variant alone is read: %s", err.text);
	tl_history_data_done(&d);
	write_text(path, "time_s,t1_ax_sled_g,t1_ax_sled_m_s2\n0,1,2\n");
	CHECK(tl_history_read_csv(path, "r", &d, &err) == TL_ERR_SYNTAX &&
	      strstr(err.text, "two columns"), "the sled variant twice: %s", err.text);
	write_text(path, "# only a comment\n");
	CHECK(tl_history_read_csv(path, "r", &d, &err) == TL_ERR_SYNTAX, "no header");
	unlink(path);
	CHECK(tl_history_read_csv(path, "r", &d, &err) == TL_ERR_IO, "a missing file is an I/O error");
	CHECK(tl_hist_channel_find("15a") == TL_HIST_C1T1_DX && tl_hist_channel_find("t1_z") ==
	      TL_HIST_T1_Z && tl_hist_channel_find("16a") == -1, "channel names and panels");
}

/* A grid study of both torsos, written as sweep writes it, one run failed. */
static const char study_grid[] =
	"# torsolab sweep\n"
	"# design: grid n=4 values=2 runs=4 seed=1\n"
	"# value backset: seat [head_restraint] backset from 0.02 to 0.085 m\n"
	"# value friction: seat [contact] friction from 0.3 to 0.5\n"
	"# metric units: t1_ax_sled_peak m/s^2; c1_t1_dx_sled_max mm; failed runs ...\n"
	"run,backset,friction,flexible.t1_ax_sled_peak,flexible.c1_t1_dx_sled_max,"
	"rigid.t1_ax_sled_peak,rigid.c1_t1_dx_sled_max,paper.t1_peak_points,status\n"
	"0,0.02,0.3,92.5,14.7,130.25,59.1,6.2,ok\n"
	"1,0.04166666667,0.3,93.5,21.9,131.5,68.2,5.1,ok\n"
	"2,0.06333333333,0.5,,,,,,\"diverged, at t = 0.1 s\"\n"
	"3,0.085,0.5,94.75,36.2,133,82.6,3.9,ok\n";

static void
test_sweep_scatter(void)
{
	const char *path = "test-plot-figs-study.csv";
	static const double bx[3] = { 0.02, 0.04166666667, 0.085 };
	static const double fy[3] = { 92.5, 93.5, 94.75 }, ry[3] = { 130.25, 131.5, 133 };
	static const double fc[3] = { 14.7, 21.9, 36.2 }, rc[3] = { 59.1, 68.2, 82.6 };
	tl_study_file f;
	tl_sweep_table t;
	tl_figure *fig = NULL;
	tl_error err;

	write_text(path, study_grid);
	CHECK(tl_study_file_read(path, &f, &err) == TL_OK, "study read: %s", err.text);
	CHECK(tl_sweep_table_read(&f, &t, &err) == TL_OK, "study table: %s", err.text);
	tl_study_file_done(&f);
	CHECK(t.nvars == 2 && t.ncols == 9 && t.nrows == 4, "table %d values %d columns %ld rows",
	      t.nvars, t.ncols, t.nrows);
	CHECK(strcmp(t.unit[1], "m") == 0 && t.unit[2][0] == '\0', "value units '%s' '%s'",
	      t.unit[1], t.unit[2]);
	CHECK(strcmp(t.unit[3], "m/s^2") == 0 && strcmp(t.unit[4], "mm") == 0 &&
	      strcmp(t.unit[7], "points") == 0, "metric units '%s' '%s' '%s'", t.unit[3],
	      t.unit[4], t.unit[7]);
	CHECK(!t.ok[2] && t.ok[3], "the failed run is not ok");

	/* the defaults: t1_ax_sled_peak against the first value, the failed run left out */
	CHECK(tl_sweepfig_scatter(&t, NULL, NULL, NULL, &fig, &err) == TL_OK, "scatter: %s",
	      err.text);
	if (fig) {
		const tl_panel *p = &fig->panel[0];
		CHECK(fig->npanels == 1 && p->nseries == 2, "one panel, two series (%d)", p->nseries);
		CHECK(strcmp(p->x.label, "backset") == 0 && strcmp(p->x.unit, "m") == 0,
		      "x axis '%s' [%s]", p->x.label, p->x.unit);
		CHECK(strcmp(p->y.label, "t1_ax_sled_peak") == 0 && strcmp(p->y.unit, "m/s^2") == 0,
		      "y axis '%s' [%s]", p->y.label, p->y.unit);
		CHECK(strstr(p->series[0].label, "flexible") && strstr(p->series[0].label, "3 runs"),
		      "series 0 '%s'", p->series[0].label);
		CHECK(strstr(p->series[1].label, "rigid") != NULL, "series 1 '%s'",
		      p->series[1].label);
		for (int s = 0; s < 2 && p->nseries == 2; s++) {
			CHECK(p->series[s].n == 3 && p->series[s].style == TL_STYLE_POINTS,
			      "series %d: %d points", s, p->series[s].n);
			for (int i = 0; i < 3 && p->series[s].n == 3; i++) {
				CHECK(p->series[s].x[i] == bx[i], "series %d x[%d] %.17g, the file's %.17g",
				      s, i, p->series[s].x[i], bx[i]);
				CHECK(p->series[s].y[i] == (s ? ry : fy)[i],
				      "series %d y[%d] %.17g, the file's", s, i, p->series[s].y[i]);
			}
		}
		CHECK(p->nmarkers == 0, "no absolute paper figure for the T1 peak (%d)", p->nmarkers);
		CHECK(strstr(fig->note, "paper.t1_peak_points") && strstr(fig->note, "1 failed"),
		      "note '%s'", fig->note);
	}
	tl_figure_free(fig);
	fig = NULL;

	/* C1-T1 against friction: the paper's 77 and 93 mm as horizontal lines */
	CHECK(tl_sweepfig_scatter(&t, "c1_t1_dx_sled_max", "friction", NULL, &fig, &err) == TL_OK,
	      "scatter c1_t1: %s", err.text);
	if (fig) {
		const tl_panel *p = &fig->panel[0];
		int has77 = 0, has93 = 0;
		for (int k = 0; k < p->nmarkers; k++) {
			has77 |= !p->marker[k].vertical && p->marker[k].value == 77.0;
			has93 |= !p->marker[k].vertical && p->marker[k].value == 93.0;
		}
		CHECK(p->nmarkers == 2 && has77 && has93, "the paper's lines (%d)", p->nmarkers);
		CHECK(strcmp(p->x.label, "friction") == 0, "x axis '%s'", p->x.label);
		for (int i = 0; i < 3 && p->nseries == 2 && p->series[0].n == 3; i++)
			CHECK(p->series[0].y[i] == fc[i] && p->series[1].y[i] == rc[i],
			      "c1_t1 point %d", i);
		CHECK(p->y.fixed && p->y.max > 93.0, "the y range holds the 93 mm line");
	}
	tl_figure_free(fig);
	fig = NULL;

	/* a column by its whole name: one series, the goal's lines */
	CHECK(tl_sweepfig_scatter(&t, "paper.t1_peak_points", NULL, NULL, &fig, &err) == TL_OK,
	      "scatter paper column: %s", err.text);
	if (fig)
		CHECK(fig->panel[0].nseries == 1 && fig->panel[0].nmarkers == 3 &&
		      fig->panel[0].marker[0].value == 0, "paper column: %d series %d lines",
		      fig->panel[0].nseries, fig->panel[0].nmarkers);
	tl_figure_free(fig);
	fig = NULL;

	CHECK(tl_sweepfig_scatter(&t, "nope", NULL, NULL, &fig, &err) == TL_ERR_INVALID &&
	      fig == NULL, "unknown metric");
	CHECK(tl_sweepfig_scatter(&t, NULL, "nope", NULL, &fig, &err) == TL_ERR_INVALID &&
	      strstr(err.text, "backset, friction"), "unknown value: %s", err.text);
	CHECK(tl_sweepfig_tornado(&t, NULL, 100, 1, NULL, &fig, NULL, &err) == TL_ERR_INVALID,
	      "tornado of a grid");
	tl_sweep_table_done(&t);
	unlink(path);
}

/* A Saltelli study of y = 4 a + b (a, b in [0, 1]): the tornado's ST are the estimator's. */
static void
test_sweep_tornado(void)
{
	const char *path = "test-plot-figs-saltelli.csv";
	static tl_study s;   /* large: static */
	static tl_range ra, rb;
	tl_error err;
	FILE *fp;
	long n = 32;
	double yA[32], yB[32], yAB[64], var;
	tl_sobol_index want[2], got[2];
	tl_study_file f;
	tl_sweep_table t;
	tl_figure *fig = NULL;
	char d[256];

	memset(&ra, 0, sizeof ra);
	memset(&rb, 0, sizeof rb);
	snprintf(ra.name, sizeof ra.name, "a");
	snprintf(rb.name, sizeof rb.name, "b");
	tl_study_init(&s, TL_DESIGN_SALTELLI);
	s.n = n;
	CHECK(tl_study_add(&s, &ra, 0, 1, 0, &err) == TL_OK && tl_study_add(&s, &rb, 0, 1, 0, &err)
	      == TL_OK && tl_study_build(&s, &err) == TL_OK, "saltelli design: %s", err.text);
	if (s.x == NULL)
		return;
	tl_study_format_design(&s, d, sizeof d);
	fp = fopen(path, "w");
	if (fp == NULL) {
		CHECK(0, "cannot write %s", path);
		tl_study_done(&s);
		return;
	}
	fprintf(fp, "# design: %s\nrun,a,b,flexible.y,status\n", d);
	for (long r = 0; r < s.nruns; r++) {
		const double *x = tl_study_point(&s, r);
		double y = 4 * x[0] + x[1];
		long j = r / 4, q = r % 4;
		fprintf(fp, "%ld,%.17g,%.17g,%.17g,ok\n", r, x[0], x[1], y);
		if (q == 0)
			yA[j] = y;
		else if (q == 1)
			yB[j] = y;
		else
			yAB[j * 2 + (q - 2)] = y;
	}
	fclose(fp);
	tl_study_done(&s);
	/* the file's numbers as written (%.17g round-trips) */
	CHECK(tl_sobol_estimate(n, 2, yA, yB, yAB, 200, 1, 0.95, want, &var, &err) == TL_OK,
	      "estimate: %s", err.text);
	CHECK(tl_study_file_read(path, &f, &err) == TL_OK, "saltelli read: %s", err.text);
	CHECK(tl_sweep_table_read(&f, &t, &err) == TL_OK, "saltelli table: %s", err.text);
	tl_study_file_done(&f);
	CHECK(tl_sweepfig_tornado(&t, "y", 200, 1, NULL, &fig, got, &err) == TL_OK, "tornado: %s",
	      err.text);
	if (fig) {
		const tl_panel *p = &fig->panel[0];
		for (int i = 0; i < 2; i++)
			CHECK(got[i].st == want[i].st && got[i].st_lo == want[i].st_lo &&
			      got[i].s1 == want[i].s1, "value %d: ST %.17g, the estimator's %.17g", i,
			      got[i].st, want[i].st);
		CHECK(want[0].st > want[1].st, "a matters more than b");
		/* two series per value (bar, whisker); the largest (a) on top, its bar to ST */
		CHECK(p->nseries == 4, "%d series", p->nseries);
		/* the values' names on the y axis at their bars' heights: b at 1, a at 2 */
		CHECK(p->y.ncat == 2 && strcmp(p->y.cat[0], "b") == 0 && strcmp(p->y.cat[1], "a") == 0,
		      "y axis names: %d '%s' '%s'", p->y.ncat, p->y.cat[0], p->y.cat[1]);
		if (p->nseries == 4)
			CHECK(p->series[0].y[0] + 0.5 > 2 && p->series[0].y[0] < 2 &&
			      p->series[2].y[0] < 1, "a's bar at 2, b's at 1 (%g, %g)",
			      p->series[0].y[0], p->series[2].y[0]);
		if (p->nseries == 4) {
			CHECK(strncmp(p->series[0].label, "a ST=", 5) == 0, "top bar '%s'",
			      p->series[0].label);
			CHECK(p->series[0].x[1] == got[0].st && p->series[0].y[0] > p->series[2].y[0],
			      "a's bar reaches its ST, above b's");
			CHECK(p->series[1].x[0] == got[0].st_lo && p->series[1].x[1] == got[0].st_hi,
			      "a's whisker is its interval");
		}
	}
	tl_figure_free(fig);
	tl_sweep_table_done(&t);
	unlink(path);
}

/*
 * The map of z = 3 a + 2 b over a grid of a in {0, 1, 2, 3} and b in {0, 10, 20}
 * (run 11, a = 3, b = 20, failed): every node's value, the empty node, the
 * digits the text renderer draws at the nodes, the key; the contour at
 * z = 20 lies on the line 3 a + 2 b = 20 (marching squares is exact for a
 * linear z); a scattered design's points and an optimum marked.
 */
static void
write_map_study(const char *path, const char *design, const char *extra, int fail_last)
{
	FILE *fp = fopen(path, "w");
	int r = 0;

	if (fp == NULL)
		return;
	fprintf(fp, "# torsolab sweep\n# design: %s\n%s"
		"# value a: seat [x] a from 0 to 3 m\n# value b: seat [x] b from 0 to 20 deg\n"
		"# metric units: y mm; failed runs ...\nrun,a,b,flexible.y,status\n", design, extra);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 3; j++, r++) {
			double a = i, b = 10 * j;
			/* an lhs-like file: the same points, moved off the grid a little */
			if (strncmp(design, "lhs", 3) == 0)
				a += 0.25, b += 2.5;
			if (fail_last && r == 11)
				fprintf(fp, "%d,%.17g,%.17g,,diverged\n", r, a, b);
			else
				fprintf(fp, "%d,%.17g,%.17g,%.17g,ok\n", r, a, b, 3 * a + 2 * b);
		}
	fclose(fp);
}

static void
test_sweep_map(void)
{
	const char *path = "test-plot-figs-map.csv";
	tl_study_file f;
	tl_sweep_table t;
	tl_figure *fig = NULL;
	tl_error err;
	tl_canvas *cv;

	write_map_study(path, "grid n=12 values=2 runs=12 seed=1", "", 1);
	CHECK(tl_study_file_read(path, &f, &err) == TL_OK, "map study: %s", err.text);
	CHECK(tl_sweep_table_read(&f, &t, &err) == TL_OK, "map table: %s", err.text);
	tl_study_file_done(&f);
	CHECK(t.optimum == -1, "no optimum line: %ld", t.optimum);
	CHECK(tl_sweepfig_map(&t, "y", NULL, NULL, NAN, NULL, &fig, &err) == TL_OK, "map: %s",
	      err.text);
	if (fig) {
		const tl_panel *p = &fig->panel[0];
		const tl_zmap *m = p->zmap;
		CHECK(m && m->grid && m->nx == 4 && m->ny == 3, "a 4 x 3 grid map");
		CHECK(strcmp(p->x.label, "a") == 0 && strcmp(p->y.label, "b") == 0 &&
		      strcmp(p->y.unit, "deg") == 0, "axes '%s' '%s' [%s]", p->x.label, p->y.label,
		      p->y.unit);
		CHECK(p->nseries == 0, "no level for a column without a paper figure (%d series)",
		      p->nseries);
		CHECK(strstr(fig->note, "grid 4 x 3") && strstr(fig->note, "1 failed"), "note '%s'",
		      fig->note);
		if (m && m->grid && m->nx == 4 && m->ny == 3) {
			for (int j = 0; j < 3; j++)
				for (int i = 0; i < 4; i++) {
					double z = m->z[j * 4 + i];
					if (i == 3 && j == 2)
						CHECK(isnan(z), "the failed node is empty");
					else
						CHECK(z == 3.0 * i + 20.0 * j, "node %d,%d: %g", i, j, z);
				}
			/* the failed node (3, 20) = 49 is left out: the top is (2, 20) = 46 */
			CHECK(m->zlo == 0 && m->zhi == 46, "scale %g to %g", m->zlo, m->zhi);
			CHECK(tl_zmap_level(m, 0) == 0 && tl_zmap_level(m, 46) == 9 &&
			      tl_zmap_level(m, 23.1) == 5 && tl_zmap_level(m, NAN) == -1, "levels");
			{
				double lo, hi;
				tl_panel_range(p, 0, -1, &lo, &hi);
				CHECK(lo == -0.5 && hi == 3.5, "x range a half step beyond: %g %g", lo, hi);
			}
		}
		/* the text map: each node's digit in its cell, the failed node blank, the key */
		cv = tl_canvas_alloc(80, 24);
		if (cv && m && tl_canvas_draw(cv, fig, 0, TL_TEXT_ASCII, &err) == TL_OK) {
			char row[256];
			int key = 0;
			for (int j = 0; j < 3; j++)
				for (int i = 0; i < 4; i++) {
					int col, rw;
					const char *c;
					char want[2] = { 0, 0 };
					CHECK(tl_canvas_map(cv, 0, i, 10.0 * j, &col, &rw) == 0, "node %d,%d drawn",
					      i, j);
					c = tl_canvas_cell(cv, col, rw, NULL);
					want[0] = (char)('0' + tl_zmap_level(m, 3.0 * i + 20.0 * j));
					if (i == 3 && j == 2)
						CHECK(strcmp(c, " ") == 0, "the empty node is blank: '%s'", c);
					else
						CHECK(strcmp(c, want) == 0, "node %d,%d: '%s', want '%s'", i, j, c,
						      want);
				}
			for (int r = 0; r < 24; r++) {
				tl_canvas_row(cv, r, row, sizeof row);
				key |= strstr(row, "digit = flexible.y [mm] from:  0 0  1 4.6  2 9.2") != NULL;
				CHECK(strlen(row) <= 80, "row %d within 80 columns", r);
			}
			CHECK(key, "the key row");
		}
		tl_canvas_free(cv);
	}
	tl_figure_free(fig);
	fig = NULL;

	/* a contour at 20: on 3 a + 2 b = 20, dashed, in the legend */
	CHECK(tl_sweepfig_map(&t, "flexible.y", "a", "b", 20, NULL, &fig, &err) == TL_OK,
	      "map with a level: %s", err.text);
	if (fig) {
		const tl_panel *p = &fig->panel[0];
		CHECK(p->nseries == 1 && strcmp(p->series[0].label, "level 20 mm") == 0,
		      "the contour series '%s'", p->nseries ? p->series[0].label : "");
		if (p->nseries == 1) {
			int npts = 0;
			for (int k = 0; k < p->series[0].n; k++) {
				double x = p->series[0].x[k], y = p->series[0].y[k];
				if (isnan(x))
					continue;
				npts++;
				CHECK_ABS("contour on 3a + 2b = 20", 3 * x + 2 * y, 20, 1e-12);
			}
			/* it crosses the cells between b = 0 and 20 with a from 0 to 2 */
			CHECK(npts >= 4, "%d contour points", npts);
		}
	}
	tl_figure_free(fig);
	fig = NULL;
	/* b against a: the axes swap */
	CHECK(tl_sweepfig_map(&t, "y", "b", "a", NAN, NULL, &fig, &err) == TL_OK &&
	      strcmp(fig->panel[0].x.label, "b") == 0 && fig->panel[0].zmap->nx == 3,
	      "the values in the order given");
	tl_figure_free(fig);
	fig = NULL;
	CHECK(tl_sweepfig_map(&t, "y", "a", "a", NAN, NULL, &fig, &err) == TL_ERR_INVALID,
	      "a value against itself");
	CHECK(tl_sweepfig_map(&t, "y", "c", NULL, NAN, NULL, &fig, &err) == TL_ERR_INVALID &&
	      strstr(err.text, "a, b"), "an unknown value: %s", err.text);
	CHECK(tl_sweepfig_map(&t, "nope", NULL, NULL, NAN, NULL, &fig, &err) == TL_ERR_INVALID,
	      "an unknown metric");
	tl_sweep_table_done(&t);

	/* scattered: the same function off the grid, the optimum marked */
	write_map_study(path, "lhs n=12 values=2 runs=12 seed=1", "# optimum: run 4\n", 0);
	CHECK(tl_study_file_read(path, &f, &err) == TL_OK, "lhs map study: %s", err.text);
	CHECK(tl_sweep_table_read(&f, &t, &err) == TL_OK, "lhs map table: %s", err.text);
	tl_study_file_done(&f);
	CHECK(t.optimum == 4, "the optimum line: %ld", t.optimum);
	CHECK(tl_sweepfig_map(&t, "y", NULL, NULL, 20, NULL, &fig, &err) == TL_OK, "lhs map: %s",
	      err.text);
	if (fig) {
		const tl_panel *p = &fig->panel[0];
		const tl_zmap *m = p->zmap;
		CHECK(m && !m->grid && m->n == 12, "12 scattered points");
		for (int k = 0; m && k < m->n; k++)
			CHECK(m->z[k] == 3 * m->x[k] + 2 * m->y[k], "point %d", k);
		/* run 4: a = 1.25, b = 12.5 */
		CHECK(p->nseries == 1 && p->series[0].n == 1 && p->series[0].x[0] == 1.25 &&
		      p->series[0].y[0] == 12.5 && strcmp(p->series[0].label, "optimum (run 4)") == 0,
		      "the optimum's point");
		/* z <= 20: (0.25, 2.5) 5.75, (0.25, 12.5) 25.75 no, (1.25, 2.5) 8.75,
		 * (2.25, 2.5) 11.75, (3.25, 2.5) 14.75: 4 of 12 */
		CHECK(strstr(fig->note, "level 20 mm: 4 of 12 runs at or below it") &&
		      strstr(fig->note, "12 runs (lhs design)"), "note '%s'", fig->note);
	}
	tl_figure_free(fig);
	tl_sweep_table_done(&t);

	/* one value is no map */
	write_text(path, "# design: grid n=2 values=1 runs=2 seed=1\nrun,a,flexible.y,status\n"
		   "0,0,1,ok\n1,1,2,ok\n");
	CHECK(tl_study_file_read(path, &f, &err) == TL_OK && tl_sweep_table_read(&f, &t, &err) ==
	      TL_OK, "one-value study: %s", err.text);
	tl_study_file_done(&f);
	CHECK(tl_sweepfig_map(&t, "y", NULL, NULL, NAN, NULL, &fig, &err) == TL_ERR_INVALID &&
	      strstr(err.text, "two or more values"), "one value: %s", err.text);
	tl_sweep_table_done(&t);
	unlink(path);
}

int
main(void)
{
	tl_model m;

	if (load_default(&m) != 0)
		return 1;
	test_modes(&m);
	test_frf();
	test_impact();
	test_stick();
	test_csv();
	test_sweep_scatter();
	test_sweep_tornado();
	test_sweep_map();
	test_front();
	return check_done("test_plot_figs");
}
