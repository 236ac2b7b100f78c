/*
 * cmd_compare.c - `torsolab compare`: the flexible and the rigid torso side by
 * side with the paper's figures, and the one-at-a-time sensitivity of
 * compare --sensitivity.  The options, the runs and the metric table it shares
 * with `torsolab impact`: cmd_impact.c, cmd_impact.h.
 */
#include "config.h"
#include "cli.h"
#include "cmd_impact.h"
#include "../core/csv.h"
#include "../core/criteria.h"
#include "../core/datapath.h"
#include "../core/fileio.h"
#include "../core/impact.h"
#include "../core/metrics.h"
#include "../core/paper.h"
#include "../core/pulse.h"
#include "../core/ranges.h"
#include "../core/seat.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- compare ------------------------------------------------------------- */

/* rigid vs flexible: the one rule of core (metrics.h) */
#define PERCENT_DEFINITION TL_METRIC_PERCENT_DEFINITION

/* "R", "E-R", ... for the tables */
static const char *
pattern_short(tl_rot_pattern p)
{
	switch (p) {
	case TL_ROT_NONE: return "-";
	case TL_ROT_RETRACTION_ONLY: return "R";
	case TL_ROT_EXTENSION_ONLY: return "E";
	case TL_ROT_RETRACTION_EXTENSION: return "R-E";
	case TL_ROT_EXTENSION_RETRACTION: return "E-R";
	}
	return "?";
}

#define PATTERN_LEGEND                                                                 \
	"R retraction only, E-R extension then retraction, R-E retraction then "         \
	"extension, E extension only, - neither beyond 1 deg"

/* The paper's own figures set against metric (paper.h), the abstract's roundings left out. */
static int
paper_figures_of(const char *metric, const tl_paper_figure **out, int max)
{
	int n = 0;

	for (int i = 0; i < TL_PAPER_NFIGURES && n < max; i++)
		if (tl_paper_figures[i].rounds < 0 && strcmp(tl_paper_figures[i].metric, metric) == 0)
			out[n++] = &tl_paper_figures[i];
	return n;
}

/* The paper's figures of a row in words ("" when it gives none), for the CSV. */
static void
paper_text(const char *metric, char *buf, size_t size)
{
	const tl_paper_figure *f[TL_PAPER_NFIGURES];
	int n = paper_figures_of(metric, f, TL_PAPER_NFIGURES);
	size_t used = 0;

	buf[0] = '\0';
	for (int k = 0; k < n && used + 1 < size; k++) {
		if (k)
			used += (size_t)snprintf(buf + used, size - used, "; ");
		if (used < size)
			used += (size_t)tl_paper_format(f[k], buf + used, size - used);
	}
}

/*
 * The same in the table's paper column (at most 8 columns): "+34.5 %" rigid
 * vs flexible, "77 / 93" flexible / rigid in the row's unit, "<= 45 %" (up
 * to), "R / E-R" rotation patterns.
 */
static void
paper_short(const char *metric, char *buf, size_t size)
{
	const tl_paper_figure *f[TL_PAPER_NFIGURES], *ratio = NULL, *apart = NULL;
	const tl_paper_figure *val[2] = { NULL, NULL }, *pat[2] = { NULL, NULL };
	int n = paper_figures_of(metric, f, TL_PAPER_NFIGURES);

	for (int k = 0; k < n; k++) {
		int rigid = f[k]->torso == TL_TORSO_RIGID;
		switch (f[k]->kind) {
		case TL_PAPER_RATIO: ratio = f[k]; break;
		case TL_PAPER_APART: apart = f[k]; break;
		case TL_PAPER_VALUE: val[rigid] = f[k]; break;
		case TL_PAPER_PATTERN: pat[rigid] = f[k]; break;
		}
	}
	if (val[0] && val[1])
		snprintf(buf, size, "%g / %g", val[0]->value, val[1]->value);
	else if (ratio)
		snprintf(buf, size, "%+g %%", ratio->value);
	else if (apart)
		snprintf(buf, size, "<= %g %%", apart->value);
	else if (pat[0] && pat[1])
		snprintf(buf, size, "%s / %s", pattern_short(pat[0]->pattern),
			 pattern_short(pat[1]->pattern));
	else
		buf[0] = '\0';
}

/* ---- one-at-a-time sensitivity (compare --sensitivity) -------------------- */

/* The paper's comparison of one seat and model: rigid vs flexible, sled x. */
typedef struct comparison {
	int ok;
	char why[TL_ERROR_MAX + 16];
	double peak, slope, c1f, c1r, vel;     /* %, %, mm, mm, % */
	tl_rot_pattern pf, pr;
} comparison;

static void
compare_one(const impact_args *a, const tl_model *m, const tl_seat *s, const tl_pulse *p,
	    comparison *c)
{
	tl_impact_metrics mt[2];
	tl_error err;

	memset(c, 0, sizeof *c);
	for (int r = 0; r < 2; r++) {
		tl_impact_opts o;
		tl_impact *w = NULL;
		tl_impact_opts_default(&o);
		o.torso = r ? TL_TORSO_RIGID : TL_TORSO_FLEXIBLE;
		o.rate = a->rate;
		o.duration = a->duration / MS;
		o.tol = a->tol;
		if (tl_impact_alloc(m, s, &o, &w, &err) != TL_OK ||
		    tl_impact_run(w, impact_pulse_accel, p, &err) != TL_OK ||
		    tl_metrics_compute(w, &mt[r], &err) != TL_OK) {
			snprintf(c->why, sizeof c->why, "%s: %s", r ? "rigid" : "flexible", err.text);
			tl_impact_free(w);
			return;
		}
		tl_impact_free(w);
	}
	c->ok = 1;
	c->peak = tl_metric_percent(mt[0].t1_sled_rise.peak, mt[1].t1_sled_rise.peak);
	c->slope = tl_metric_percent(mt[0].t1_sled_rise.slope, mt[1].t1_sled_rise.slope);
	c->c1f = mt[0].c1t1_sled_dx_max * MM;
	c->c1r = mt[1].c1t1_sled_dx_max * MM;
	c->vel = tl_metric_percent(mt[0].c1t1_sled_vx_max, mt[1].c1t1_sled_vx_max);
	c->pf = mt[0].rot_pattern;
	c->pr = mt[1].rot_pattern;
}

/* x as "+12.3 %" ("-" for NaN) */
static const char *
fmt_percent(double x, char *buf, size_t size)
{
	if (isnan(x))
		snprintf(buf, size, "-");
	else
		snprintf(buf, size, "%+.1f %%", x);
	return buf;
}

/* the result columns of a sensitivity row (and of the paper's row) */
#define SENS_COLUMNS "%9s %9s %10s %10s %9s  %s"

static void
print_comparison_row(int csv, const char *name, const char *what, double value,
		     const char *unit, const comparison *c, const char *source)
{
	char v[64] = "", p1[32], p2[32], p3[32], f1[32], f2[32], pat[32];

	if (!isnan(value))
		snprintf(v, sizeof v, "%.6g", value);
	if (csv) {
		printf("%s,%s,%s,", name, v, unit);
		if (c->ok)
			printf("%.4g,%.4g,%.4g,%.4g,%.4g,", c->peak, c->slope, c->c1f, c->c1r, c->vel);
		else
			printf(",,,,,");
		tl_csv_put_text(stdout, c->ok ? tl_rot_pattern_name(c->pf) : "");
		printf(",");
		tl_csv_put_text(stdout, c->ok ? tl_rot_pattern_name(c->pr) : "");
		printf(",");
		tl_csv_put_text(stdout, c->ok ? "" : c->why);
		printf(",");
		tl_csv_put_text(stdout, source ? source : "");
		printf("\n");
		return;
	}
	if (what) {
		char head[TL_NAME_MAX + 96];
		snprintf(head, sizeof head, "  %s", what);
		impact_print_wrapped(head, 4);
	}
	if (!isnan(value) && unit[0])
		snprintf(v + strlen(v), sizeof v - strlen(v), " %s", unit);
	if (!c->ok) {
		char line[TL_ERROR_MAX + 64];
		snprintf(line, sizeof line, "  %15s  failed: %s", v, c->why);
		impact_print_wrapped(line, 19);
		return;
	}
	snprintf(f1, sizeof f1, "%.1f mm", c->c1f);
	snprintf(f2, sizeof f2, "%.1f mm", c->c1r);
	snprintf(pat, sizeof pat, "%s / %s", pattern_short(c->pf), pattern_short(c->pr));
	impact_print_row("  %15s " SENS_COLUMNS, v, fmt_percent(c->peak, p1, sizeof p1),
	       fmt_percent(c->slope, p2, sizeof p2), f1, f2, fmt_percent(c->vel, p3, sizeof p3),
	       pat);
}

/*
 * Every range of the ranges file at its two ends, the rest as the files
 * give it; one comparison (both torsos) per row.
 */
static int
run_sensitivity(const impact_args *a, inputs *in)
{
	char path[TL_PATH_MAX];
	tl_ranges *rg;
	tl_error err;
	comparison c;
	int csv = a->csv_flag;
	int rc = cli_find_file("ranges", a->ranges, TL_DEFAULT_RANGES, NULL, path, sizeof path);

	if (rc != 0)
		return rc;
	rg = malloc(sizeof *rg);
	if (rg == NULL) {
		cli_error("out of memory");
		return TL_EXIT_SOFTWARE;
	}
	if (tl_ranges_read(path, rg, &err) != TL_OK) {
		free(rg);
		return cli_fail(&err);
	}
	/* every range must fit the files before anything runs */
	for (int i = 0; i < rg->n; i++) {
		double v;
		if (tl_range_get(&rg->r[i], &in->seat, &in->model, &v, &err) != TL_OK) {
			cli_error("%s:%d: %s", path, rg->r[i].line, err.text);
			free(rg);
			return TL_EXIT_DATAERR;
		}
	}
	compare_one(a, &in->model, &in->seat, &in->pulse, &c);
	if (csv) {
		printf("parameter,value,unit,t1_peak_percent,t1_slope_percent,c1_t1_flexible_mm,"
		       "c1_t1_rigid_mm,c1_t1_velocity_percent,pattern_flexible,pattern_rigid,"
		       "failure,source\n");
	} else {
		char text[2 * TL_PATH_MAX];
		impact_print_wrapped("One-at-a-time sensitivity of the rigid vs flexible comparison: each "
			      "parameter at the two ends of its documented range, everything else as "
			      "the model and seat files give it.", 0);
		char clean[TL_PATH_MAX];
		snprintf(text, sizeof text, "Ranges: %s", cli_term_text(clean, sizeof clean, path, 0));
		impact_print_wrapped(text, 2);
		snprintf(text, sizeof text,
			 "T1 acceleration along sled x (the paper's frame), rigid vs flexible; "
			 "slope = %s.  C1-T1: largest rearward displacement along sled x, of the "
			 "flexible and the rigid torso; its velocity: the largest, rigid vs "
			 "flexible.  Rotation: flexible / rigid, %s.",
			 TL_RISE_DEFINITION, PATTERN_LEGEND);
		impact_print_wrapped(text, 0);
		printf("\n");
		impact_print_row("  %15s " SENS_COLUMNS, "value", "T1 peak", "T1 slope",
		       "C1-T1 flex", "C1-T1 rig", "C1-T1 vel", "rotation");
	}
	print_comparison_row(csv, "as_given", "as given: the model and seat files", NAN, "", &c,
			     "the model and seat files");
	for (int i = 0; i < rg->n; i++) {
		const tl_range *r = &rg->r[i];
		double given;
		tl_range_get(r, &in->seat, &in->model, &given, &err);
		for (int end = 0; end < 2; end++) {
			tl_model *m = malloc(sizeof *m);
			tl_seat s = in->seat;
			double v = end ? r->high : r->low;
			char what[TL_NAME_MAX + 64];
			if (m == NULL) {
				cli_error("out of memory");
				free(rg);
				return TL_EXIT_SOFTWARE;
			}
			*m = in->model;
			snprintf(what, sizeof what, "%s (as given: %.4g%s%s)", r->name, given,
				 tl_range_unit(r)[0] ? " " : "", tl_range_unit(r));
			if (tl_range_set(r, &s, m, v, &err) != TL_OK ||
			    tl_seat_validate(&s, &err) != TL_OK || tl_model_validate(m, &err) != TL_OK) {
				memset(&c, 0, sizeof c);
				snprintf(c.why, sizeof c.why, "%s", err.text);
			} else {
				compare_one(a, m, &s, &in->pulse, &c);
			}
			print_comparison_row(csv, r->name, end ? NULL : what, v, tl_range_unit(r), &c,
					     r->source);
			free(m);
		}
	}
	if (!csv) {
		char p1[32], p2[32], f1[32], f2[32], vel[32], pat[32];
		snprintf(p1, sizeof p1, "%+g %%", PAPER(TL_PAPER_T1_PEAK)->value);
		snprintf(p2, sizeof p2, "%+g %%", PAPER(TL_PAPER_T1_SLOPE)->value);
		snprintf(f1, sizeof f1, "%g mm", PAPER(TL_PAPER_C1T1_FLEXIBLE)->value);
		snprintf(f2, sizeof f2, "%g mm", PAPER(TL_PAPER_C1T1_RIGID)->value);
		snprintf(vel, sizeof vel, "<= %g %%", PAPER(TL_PAPER_C1T1_VELOCITY)->value);
		snprintf(pat, sizeof pat, "%s / %s",
			 pattern_short(PAPER(TL_PAPER_ROT_FLEXIBLE)->pattern),
			 pattern_short(PAPER(TL_PAPER_ROT_RIGID)->pattern));
		printf("  the paper\n");
		impact_print_row("  %15s " SENS_COLUMNS, "", p1, p2, f1, f2, vel, pat);
	}
	free(rg);
	return 0;
}

/* "  LABEL  THIS RUN  PAPER  DISTANCE VERDICT" of the paper's block */
static void
against_line(const char *label, const char *ours, const char *paper, double distance,
	     const char *unit, double goal)
{
	if (isnan(distance))
		impact_print_row("  %-30s %10s %10s", label, ours, paper);
	else
		impact_print_row("  %-30s %10s %10s  %5.1f %-6s  %s", label, ours, paper, distance, unit,
			  distance <= goal ? "within" : "outside");
}

static void
print_against_paper(const tl_impact_metrics *mf, const tl_impact_metrics *mr)
{
	const tl_paper_figure *fp = PAPER(TL_PAPER_T1_PEAK), *fs = PAPER(TL_PAPER_T1_SLOPE);
	const tl_paper_figure *ff = PAPER(TL_PAPER_C1T1_FLEXIBLE), *fr = PAPER(TL_PAPER_C1T1_RIGID);
	const tl_paper_figure *fv = PAPER(TL_PAPER_C1T1_VELOCITY);
	const tl_paper_figure *rf = PAPER(TL_PAPER_ROT_FLEXIBLE), *rr = PAPER(TL_PAPER_ROT_RIGID);
	double dp = tl_metric_percent(mf->t1_sled_rise.peak, mr->t1_sled_rise.peak);
	double ds = tl_metric_percent(mf->t1_sled_rise.slope, mr->t1_sled_rise.slope);
	double dv = tl_metric_percent(mf->c1t1_sled_vx_max, mr->c1t1_sled_vx_max);
	double cf = mf->c1t1_sled_dx_max * MM, cr = mr->c1t1_sled_dx_max * MM;
	char text[512], a[32], b[32];

	printf("\n");
	snprintf(text, sizeof text,
		 "Against the paper (goal: within %.0f points on the T1 peak and slope, %.0f mm "
		 "on C1-T1, the same rotation patterns).  Every quantity along the sled's x axis: "
		 "T1's inertial acceleration, C1 minus T1 displacement and velocity - the global "
		 "frame of the paper's finite element output (torsolab-model(5), IMPACT "
		 "CHANNELS); the T1-frame rows are above:",
		 GOAL_PERCENT_POINTS, GOAL_C1T1_MM);
	impact_print_wrapped(text, 0);
	impact_print_row("  %-30s %10s %10s  %s", "", "this run", "paper", "distance");
	snprintf(b, sizeof b, "%+g %%", fp->value);
	against_line("T1 peak, rigid vs flexible", fmt_percent(dp, a, sizeof a), b,
		     fabs(dp - fp->value), "points", GOAL_PERCENT_POINTS);
	snprintf(b, sizeof b, "%+g %%", fs->value);
	against_line("T1 slope, rigid vs flexible", fmt_percent(ds, a, sizeof a), b,
		     fabs(ds - fs->value), "points", GOAL_PERCENT_POINTS);
	/* the two other readings of the paper's undefined slope, beside (not the goal's) */
	{
		double d2 = tl_metric_percent(mf->t1_sled_rise.slope_peak, mr->t1_sled_rise.slope_peak);
		double d3 = tl_metric_percent(mf->t1_sled_rise.steep, mr->t1_sled_rise.steep);
		char c[32];
		fmt_percent(d2, a, sizeof a);
		snprintf(c, sizeof c, "%.1f", fabs(d2 - fs->value));
		impact_print_row("  %-30s %10s %10s  %5s %-6s  %s", "  slope read to the peak", a, b,
			  isnan(d2) ? "-" : c, "points", "not goal");
		fmt_percent(d3, a, sizeof a);
		snprintf(c, sizeof c, "%.1f", fabs(d3 - fs->value));
		impact_print_row("  %-30s %10s %10s  %5s %-6s  %s", "  slope read steepest 10 ms", a, b,
			  isnan(d3) ? "-" : c, "points", "not goal");
	}
	snprintf(a, sizeof a, "%.1f mm", cf);
	snprintf(b, sizeof b, "%g mm", ff->value);
	against_line("C1-T1 max, flexible", a, b, fabs(cf - ff->value), "mm", GOAL_C1T1_MM);
	snprintf(a, sizeof a, "%.1f mm", cr);
	snprintf(b, sizeof b, "%g mm", fr->value);
	against_line("C1-T1 max, rigid", a, b, fabs(cr - fr->value), "mm", GOAL_C1T1_MM);
	snprintf(b, sizeof b, "<= %g %%", fv->value);
	against_line("C1-T1 velocity max, rigid/flex", fmt_percent(dv, a, sizeof a), b, NAN, "",
		     0);
	impact_print_row("  %-30s %10s %10s  %s", "head-torso rotation, flexible",
	       pattern_short(mf->rot_pattern), pattern_short(rf->pattern),
	       mf->rot_pattern == rf->pattern ? "as the paper" : "not as the paper");
	impact_print_row("  %-30s %10s %10s  %s", "head-torso rotation, rigid",
	       pattern_short(mr->rot_pattern), pattern_short(rr->pattern),
	       mr->rot_pattern == rr->pattern ? "as the paper" : "not as the paper");
}

/* the compare table's columns */
#define NAME_W 27

static void
print_compare_table(const tl_impact_metrics *mf, const tl_impact_metrics *mr, double tol,
		    run_end e)
{
	char text[512], ends[256] = "";
	size_t nends = 0;

	snprintf(text, sizeof text,
		 "Flexible vs rigid torso (accelerations at CFC 60, neck loads at CFC 600; "
		 "slope = %s; %s; paper: the paper's figure, flexible / rigid where it gives "
		 "two, <= for its \"up to\"):",
		 TL_RISE_DEFINITION, PERCENT_DEFINITION);
	impact_print_wrapped(text, 0);
	printf("\n  %-*s %-7s %10s %10s %10s  %s\n", NAME_W, "metric", "unit", "flexible", "rigid",
	       "rigid/flex", "paper");
	for (size_t r = 0; r < NROWS; r++) {
		const metric_row *row = &metric_rows[r];
		double f = impact_row_value(row, mf, tol), g = impact_row_value(row, mr, tol);
		double p = tl_metric_percent(f, g);
		char vf[32], vg[32], pc[32] = "", pp[32];
		if ((impact_at_end(row, f, e) || impact_at_end(row, g, e)) && nends < sizeof ends)
			nends += (size_t)snprintf(ends + nends, sizeof ends - nends, "%s%s",
						  nends ? ", " : "", row->name);
		if (row->percent && !isnan(p))
			fmt_percent(p, pc, sizeof pc);
		paper_short(row->name, pp, sizeof pp);
		impact_print_row("  %-*s %-7s %10s %10s %10s  %s", NAME_W, row->name, row->unit,
			  impact_fmt_value(f, 10, vf, sizeof vf), impact_fmt_value(g, 10, vg, sizeof vg), pc, pp);
	}
	{
		char pp[32];
		paper_short("head_torso_rotation_pattern", pp, sizeof pp);
		impact_print_row("  %-*s %-7s %10s %10s %10s  %s", NAME_W, "head_torso_rotation_pattern", "",
			  pattern_short(mf->rot_pattern), pattern_short(mr->rot_pattern), "", pp);
	}
	snprintf(text, sizeof text, "  (rotation patterns: %s)", PATTERN_LEGEND);
	impact_print_wrapped(text, 3);
	if (nends) {
		snprintf(text, sizeof text, "  (%s: " END_NOTE ")", ends, e.t_ms);
		impact_print_wrapped(text, 3);
	}
}

int
cmd_compare(int argc, char **argv)
{
	impact_args a;
	inputs in;
	tl_impact *wf = NULL, *wr = NULL;
	tl_impact_metrics mf, mr;
	int rc;

	if ((rc = impact_parse_args("compare", argc, argv, &a)) != 0)
		return rc;
	if ((rc = impact_load_inputs("compare", &a, &in)) != 0) {
		tl_pulse_done(&in.pulse);
		return rc;
	}
	if (a.sensitivity) {
		rc = run_sensitivity(&a, &in);
		goto done;
	}
	rc = impact_run_one(&a, &in, TL_TORSO_FLEXIBLE, &wf, &mf);
	if (rc == 0)
		rc = impact_run_one(&a, &in, TL_TORSO_RIGID, &wr, &mr);
	if (rc != 0)
		goto done;
	if (a.csv_flag) {
		char pt[256];
		run_end ef = impact_run_end_of(wf), er = impact_run_end_of(wr);
		/* the *_at_run_end columns as impact --metrics's at_run_end */
		printf("metric,unit,flexible,rigid,rigid_vs_flexible_percent,paper,"
		       "flexible_at_run_end,rigid_at_run_end\n");
		for (size_t r = 0; r < NROWS; r++) {
			const metric_row *row = &metric_rows[r];
			double f = row->get(&mf), g = row->get(&mr), p = tl_metric_percent(f, g);
			printf("%s,%s,", row->name, row->unit);
			if (!isnan(f))
				printf("%.10g", f + 0.0);   /* + 0.0: never -0 */
			printf(",");
			if (!isnan(g))
				printf("%.10g", g + 0.0);
			printf(",");
			if (row->percent && !isnan(p))
				printf("%.6g", p);
			printf(",");
			paper_text(row->name, pt, sizeof pt);
			tl_csv_put_text(stdout, pt);
			printf(",%d,%d\n", impact_at_end(row, f, ef), impact_at_end(row, g, er));
		}
		printf("head_torso_rotation_pattern,,");
		tl_csv_put_text(stdout, tl_rot_pattern_name(mf.rot_pattern));
		printf(",");
		tl_csv_put_text(stdout, tl_rot_pattern_name(mr.rot_pattern));
		printf(",,");
		paper_text("head_torso_rotation_pattern", pt, sizeof pt);
		tl_csv_put_text(stdout, pt);
		printf(",0,0\n");
		goto done;
	}
	impact_print_setup(&in, wf, TL_TORSO_FLEXIBLE);
	printf("\n");
	impact_print_setup(&in, wr, TL_TORSO_RIGID);
	printf("\n");
	print_compare_table(&mf, &mr, a.tol, impact_run_end_of(wf));
	print_against_paper(&mf, &mr);
done:
	tl_impact_free(wf);
	tl_impact_free(wr);
	tl_pulse_done(&in.pulse);
	return rc;
}
