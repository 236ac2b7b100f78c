/*
 * bench_impact.c - median times of the rear impact on the default model,
 * seat and pulse (the 16 km/h medium pulse, 300 ms at 10 kHz output):
 *   run       one impact run from the cached settled state (tl_impact_run:
 *             integration and the 3001 output samples) - what the
 *             application reruns after a pulse edit; target (issue 4): 5 ms
 *   metrics   filtering every channel and the criteria (tl_metrics_compute)
 *   setup     placement and settling (tl_impact_alloc), once per model/seat edit
 *   compare   what `torsolab compare` computes: both torsos set up, run and
 *             measured (no printing)
 *   sweep run one run of a study as `torsolab sweep` makes it (tl_study_impact
 *             on a kept workspace: set up, settle, run, metrics; the flexible
 *             torso), and the runs per second on one core that follow from
 *             its median, in wall-clock and in CPU time (bench.h: the machine
 *             may be shared); goal (issue 11): <= 2.5 ms, >= 400 runs/s;
 *             and the same when only the pulse changes (the set-up stands)
 * Each for the flexible and the rigid torso where it applies.
 */
#include "config.h"
#include "bench.h"
#include "core/datapath.h"
#include "core/impact.h"
#include "core/metrics.h"
#include "core/pulse.h"
#include "core/study.h"

#include <stdio.h>

#define RUNS 41

static double
accel(const void *p, double t)
{
	return tl_pulse_accel(p, t);
}

static int
load(tl_model *m, tl_seat *s, tl_pulse *p)
{
	char path[TL_PATH_MAX];
	tl_error err;

	if (tl_data_find("models", TL_DEFAULT_MODEL, NULL, path, sizeof path, &err) != TL_OK ||
	    tl_model_read(path, m, &err) != TL_OK ||
	    tl_data_find("seats", TL_DEFAULT_SEAT, NULL, path, sizeof path, &err) != TL_OK ||
	    tl_seat_read(path, s, &err) != TL_OK ||
	    tl_data_find("pulses", TL_DEFAULT_PULSE, NULL, path, sizeof path, &err) != TL_OK ||
	    tl_pulse_read(path, p, &err) != TL_OK) {
		fprintf(stderr, "bench_impact: %s\n", err.text);
		return -1;
	}
	return 0;
}

int
main(void)
{
	static double t[RUNS];
	tl_model m;
	tl_seat s;
	tl_pulse p;
	tl_error err;
	tl_impact_metrics mt;

	tl_pulse_init(&p);
	if (load(&m, &s, &p) != 0)
		return 1;
	for (int torso = 0; torso < 2; torso++) {
		tl_impact_opts o;
		tl_impact *w;
		const tl_impact_info *in;
		const char *name = torso ? "rigid" : "flexible";

		tl_impact_opts_default(&o);
		o.torso = torso ? TL_TORSO_RIGID : TL_TORSO_FLEXIBLE;
		for (int r = 0; r < RUNS; r++) {
			double t0 = bench_now();
			if (tl_impact_alloc(&m, &s, &o, &w, &err) != TL_OK) {
				fprintf(stderr, "bench_impact: %s\n", err.text);
				return 1;
			}
			t[r] = bench_now() - t0;
			if (r < RUNS - 1)
				tl_impact_free(w);
		}
		printf("impact setup (%s): placement + settling   median %8.3f ms\n", name,
		       1e3 * bench_median(t, RUNS));
		for (int r = 0; r < RUNS; r++) {
			double t0 = bench_now();
			if (tl_impact_run(w, accel, &p, &err) != TL_OK) {
				fprintf(stderr, "bench_impact: %s\n", err.text);
				return 1;
			}
			t[r] = bench_now() - t0;
		}
		in = tl_impact_get_info(w);
		printf("impact run (%s): 300 ms, 3001 samples     median %8.3f ms  "
		       "(%ld steps, %ld rejected, %ld evaluations; target 5 ms)\n",
		       name, 1e3 * bench_median(t, RUNS), in->nsteps, in->nrejected, in->nfev);
		for (int r = 0; r < RUNS; r++) {
			double t0 = bench_now();
			if (tl_metrics_compute(w, &mt, &err) != TL_OK) {
				fprintf(stderr, "bench_impact: %s\n", err.text);
				return 1;
			}
			t[r] = bench_now() - t0;
		}
		printf("impact metrics (%s): filters + criteria   median %8.3f ms\n", name,
		       1e3 * bench_median(t, RUNS));
		tl_impact_free(w);
	}
	for (int r = 0; r < RUNS; r++) {
		double t0 = bench_now();
		for (int torso = 0; torso < 2; torso++) {
			tl_impact_opts o;
			tl_impact *w;
			tl_impact_opts_default(&o);
			o.torso = torso ? TL_TORSO_RIGID : TL_TORSO_FLEXIBLE;
			if (tl_impact_alloc(&m, &s, &o, &w, &err) != TL_OK ||
			    tl_impact_run(w, accel, &p, &err) != TL_OK ||
			    tl_metrics_compute(w, &mt, &err) != TL_OK) {
				fprintf(stderr, "bench_impact: %s\n", err.text);
				return 1;
			}
			tl_impact_free(w);
		}
		t[r] = bench_now() - t0;
	}
	printf("compare: both torsos set up, run, measured median %8.3f ms\n",
	       1e3 * bench_median(t, RUNS));
	{
		tl_impact_opts o;
		tl_impact *ws = NULL;      /* kept from run to run, as a sweep's worker does */
		double med;
		tl_impact_opts_default(&o);
		static double c[RUNS];
		tl_seat sv[2];
		/* two seats in turn (the backset 1 mm apart), so every run sets up
		 * and settles as a study's runs do (a set-up for the same seat
		 * stands: impact.h tl_impact_setup) */
		sv[0] = sv[1] = s;
		sv[1].hr_backset += 1e-3;
		for (int r = 0; r < RUNS; r++) {
			double t0 = bench_now(), c0 = bench_cpu_now();
			if (tl_study_impact(&m, &sv[r % 2], &p, &o, &ws, &mt, &err) != TL_OK) {
				fprintf(stderr, "bench_impact: %s\n", err.text);
				return 1;
			}
			t[r] = bench_now() - t0;
			c[r] = bench_cpu_now() - c0;
		}
		tl_impact_free(ws);
		med = bench_median(t, RUNS);
		printf("sweep run (flexible): set up, settle, run, metrics median %8.3f ms = %6.1f "
		       "runs/s on one core (goal 2.5 ms, 400 runs/s)\n", 1e3 * med, 1.0 / med);
		med = bench_median(c, RUNS);
		printf("sweep run (flexible): the same in CPU time    median %8.3f ms = %6.1f "
		       "runs/s\n", 1e3 * med, 1.0 / med);
		/* only the pulse changing: placement and settling stand */
		ws = NULL;
		for (int r = 0; r < RUNS; r++) {
			double c0 = bench_cpu_now();
			if (tl_study_impact(&m, &s, &p, &o, &ws, &mt, &err) != TL_OK) {
				fprintf(stderr, "bench_impact: %s\n", err.text);
				return 1;
			}
			c[r] = bench_cpu_now() - c0;
		}
		tl_impact_free(ws);
		med = bench_median(c, RUNS);
		printf("sweep run, only the pulse changing (settled state kept): CPU median "
		       "%8.3f ms = %6.1f runs/s\n", 1e3 * med, 1.0 / med);
	}
	tl_pulse_done(&p);
	return 0;
}
