/*
 * bench_identify.c - the identifications the shipped models' files name, on
 * seated-torso-estimate.ini, from which the default is made (torsolab
 * identify -m seated-torso-estimate: S2, L3, T11, T6 against
 * Kitazaki & Griffin, default options: 32 starts), and the head-neck T1
 * identification, each from setup to conclusion, and the Pareto front of
 * the first (identify --front: 13 weights, 8 starts each), and the fit with
 * the geometry free (identify --geometry --slow-mode 0.38:0.05, the shipped
 * priors).  Median of repeated runs; the goals: under 0.2 s wall for the
 * first, under 0.5 s for the front, under 5 s for the geometry (issue 10).
 */
#include "config.h"
#include "bench.h"
#include "core/datapath.h"
#include "core/identify.h"
#include "core/idfront.h"
#include "core/idgeom.h"

#include <libgen.h>
#include <stdio.h>
#include <string.h>

#define RUNS 21

/* "NAME: median X ms (min, max; N runs)" from times in seconds (sorted by bench_median). */
static void
report(const char *name, double *t, int n)
{
	double med = bench_median(t, n);

	printf("%s: median %.4g ms (min %.4g, max %.4g; %d runs)\n", name, med * 1e3, t[0] * 1e3,
	       t[n - 1] * 1e3, n);
}

static int
load_targets(const tl_model *m, const char *name, tl_targets *t, tl_error *err)
{
	char dir[TL_PATH_MAX], path[TL_PATH_MAX];

	snprintf(dir, sizeof dir, "%s", m->path);
	if (tl_data_find("targets", name, dirname(dir), path, sizeof path, err) != TL_OK)
		return -1;
	return tl_targets_read(path, t, err) == TL_OK ? 0 : -1;
}

/* Time RUNS identifications; returns the last status. */
static tl_status
run(const char *label, const tl_model *m, const tl_targets *t, char free[][TL_NAME_MAX],
    int nfree, tl_identify *w)
{
	static double times[RUNS];
	tl_id_options o;
	tl_error err;
	tl_status st = TL_OK;
	int iters = 0, evals = 0;

	tl_id_options_default(&o);
	for (int i = 0; i < RUNS; i++) {
		double t0 = bench_now();
		st = tl_identify_setup(w, m, t, free, nfree, &o, &err);
		if (st == TL_OK)
			st = tl_identify_run(w, &err);
		times[i] = bench_now() - t0;
	}
	for (int s = 0; s < w->nresults; s++) {
		iters += w->result[s].iter;
		evals += w->result[s].nevals;
	}
	report(label, times, RUNS);
	printf("  %d starts, %d iterations, %d eigen evaluations in all; status: %s%s%s\n",
	       w->nresults, iters, evals, tl_strerror(st), st == TL_OK ? "" : " -- ",
	       st == TL_OK ? "" : err.text);
	return st;
}

int
main(void)
{
	char path[TL_PATH_MAX];
	char trunk[4][TL_NAME_MAX] = { "S2", "L3", "T11", "T6" }, t1[1][TL_NAME_MAX] = { "T1" };
	tl_model m;
	tl_targets kg, hn;
	tl_error err;
	tl_identify *w = tl_identify_alloc();

	if (w == NULL || tl_data_find("models", "seated-torso-estimate", NULL, path, sizeof path,
				      &err) != TL_OK ||
	    tl_model_read(path, &m, &err) != TL_OK || load_targets(&m, m.targets, &kg, &err) ||
	    load_targets(&m, "willinger-bourdet-head-neck", &hn, &err)) {
		fprintf(stderr, "bench_identify: %s\n", w ? err.text : "out of memory");
		return 1;
	}
	run("identify S2 L3 T11 T6 against Kitazaki & Griffin (estimate model)", &m, &kg, trunk, 4,
	    w);
	run("identify T1 against the head-neck mode", &m, &hn, t1, 1, w);
	{
		/* the front: fewer runs, each is 13 fits */
		enum { FRONT_RUNS = 7 };
		static double times[FRONT_RUNS];
		tl_id_front *fr = malloc(sizeof *fr);
		tl_id_options o;
		tl_status st = TL_OK;
		tl_id_options_default(&o);
		o.nstarts = TL_ID_FRONT_DEFAULT_STARTS;
		for (int i = 0; i < FRONT_RUNS && fr; i++) {
			double t0 = bench_now();
			st = tl_identify_front(w, &m, &kg, trunk, 4, &o, TL_ID_FRONT_DEFAULT_WEIGHTS, fr,
					       &err);
			times[i] = bench_now() - t0;
		}
		if (fr) {
			report("identify --front (13 weights x 8 starts, estimate model)", times,
			       FRONT_RUNS);
			printf("  %d stationary points, %d on the front; status: %s\n", fr->ncandidates,
			       fr->npoints, tl_strerror(st));
		}
		free(fr);
	}
	{
		enum { GEOM_RUNS = 7 };
		static double times[GEOM_RUNS];
		char dir[TL_PATH_MAX], ppath[TL_PATH_MAX];
		tl_geom_fit *fit = malloc(sizeof *fit);
		tl_geom_priors pr;
		tl_geom_opts go;
		tl_status st = TL_OK;
		snprintf(dir, sizeof dir, "%s", m.path);
		if (fit == NULL ||
		    tl_data_find("priors", "seated-torso-priors", dirname(dir), ppath, sizeof ppath,
				 &err) != TL_OK ||
		    tl_geom_priors_read(ppath, &m, &pr, &err) != TL_OK) {
			fprintf(stderr, "bench_identify: %s\n", fit ? err.text : "out of memory");
			free(fit);
			tl_identify_free(w);
			return 1;
		}
		tl_geom_opts_default(&go);
		go.slow_f = 0.38;
		go.slow_tol = 0.05;
		for (int i = 0; i < GEOM_RUNS; i++) {
			double t0 = bench_now();
			st = tl_geom_identify(&m, &kg, trunk, 4, &pr, &go, fit, &err);
			times[i] = bench_now() - t0;
		}
		report("identify --geometry --slow-mode 0.38:0.05 (12 geometric values)", times,
		       GEOM_RUNS);
		printf("  %d iterations, %d evaluations; status: %s\n", fit->iter, fit->nevals,
		       tl_strerror(st));
		free(fit);
	}
	tl_identify_free(w);
	return 0;
}
