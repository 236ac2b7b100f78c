/*
 * cmd_pulse.c - `torsolab pulse`: a sled pulse's characteristics (delta-V,
 * peak and its time, duration, mean acceleration, 10-90 % rise slope) and its
 * samples; `--list` shows the shapes and the shipped pulses.  Also
 * cli_load_pulse, the -p PULSE resolution every pulse-driven subcommand uses.
 * Equations: core/pulse.h; rise slope definition: core/criteria.h.
 */
#include "config.h"
#include "cli.h"
#include "../core/criteria.h"
#include "../core/datapath.h"
#include "../core/fileio.h"
#include "../core/params.h"
#include "../core/pulse.h"

#include <dirent.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* a table's pulse spans where |a| exceeds this share of its peak (the report's span) */
#define PULSE_SPAN_SHARE 0.01
/* Sampling rate of the characteristics (rise slope), Hz: 100 samples per ms. */
#define PULSE_ANALYSIS_RATE 100000.0
/* Default --rate of the printed samples, Hz. */
#define PULSE_DEFAULT_RATE 1000.0
/* Human table: one row every PULSE_TABLE_STEP s. */
#define PULSE_TABLE_STEP 0.005

int
cli_load_pulse(const char *name, tl_pulse *p)
{
	char path[TL_PATH_MAX];
	tl_error err;

	int rc = cli_find_file("pulses", name, TL_DEFAULT_PULSE, NULL, path, sizeof path);

	if (rc != 0) {
		tl_pulse_init(p);
		return rc;
	}
	if (tl_pulse_read(path, p, &err) != TL_OK)
		return cli_fail(&err);
	return 0;
}

static int
has_suffix(const char *s, const char *suffix)
{
	size_t n = strlen(s), m = strlen(suffix);

	return n > m && strcmp(s + n - m, suffix) == 0;
}

static int
compare_names(const void *a, const void *b)
{
	return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* Shapes, then the shipped pulses of the first data directory that has some. */
static int
list_pulses(void)
{
	const char *dirs[3];
	int nd = tl_data_dirs(dirs, 3);

	printf("Shapes (shape = NAME in a [pulse] section):\n");
	for (size_t i = 0; i < tl_pulse_nshapes; i++)
		printf("  %-10s %s\n", tl_pulse_shapes[i]->name, tl_pulse_shapes[i]->summary);
	for (int d = 0; d < nd; d++) {
		char dir[TL_PATH_MAX];
		char *names[256];
		int nn = 0;
		DIR *dp;
		struct dirent *de;

		snprintf(dir, sizeof dir, "%s/pulses", dirs[d]);
		dp = opendir(dir);
		if (dp == NULL)
			continue;
		while ((de = readdir(dp)) != NULL && nn < 256)
			if (has_suffix(de->d_name, ".ini") && (names[nn] = strdup(de->d_name)))
				nn++;
		closedir(dp);
		if (nn == 0)
			continue;
		qsort(names, (size_t)nn, sizeof names[0], compare_names);
		printf("\nPulses in %s (-p NAME; default %s):\n", dir, TL_DEFAULT_PULSE);
		for (int i = 0; i < nn; i++) {
			char path[2 * TL_PATH_MAX];
			tl_pulse p;
			tl_error err;
			snprintf(path, sizeof path, "%s/%s", dir, names[i]);
			if (tl_pulse_read(path, &p, &err) == TL_OK)
				printf("  %-22s %-9s %5.1f km/h %5.1f g  %s\n", names[i], p.shape,
				       p.delta_v / TL_KMH, p.peak / TL_G0, p.name);
			else
				printf("  %-22s (cannot be read: %s)\n", names[i], err.text);
			tl_pulse_done(&p);
			free(names[i]);
		}
		return TL_EXIT_OK;
	}
	printf("\nNo shipped pulses found (looked in the pulses/ of:");
	for (int d = 0; d < nd; d++)
		printf(" %s", dirs[d]);
	printf(")\n");
	return TL_EXIT_OK;
}

static int
print_characteristics(const tl_pulse *p)
{
	double T = tl_pulse_end(p);
	double dt = 1.0 / PULSE_ANALYSIS_RATE;
	size_t n = (size_t)ceil(T / dt) + 2;
	double *a = NULL;
	tl_extrema e;
	tl_rise r;
	tl_error err;
	int have_rise = 0;
	char span[160] = "";

	char t1[TL_PATH_MAX];   /* the user's text, cli_term_text */
	printf("Pulse: %s\n", cli_term_text(t1, sizeof t1, p->name, 0));
	printf("  file:       %s\n", cli_term_text(t1, sizeof t1, p->path, 0));
	if (p->source[0])
		printf("  source:     %s\n", cli_term_text(t1, sizeof t1, p->source, 0));
	printf("  shape:      %s (%s)\n", p->shape, p->type ? p->type->summary : "");
	if (p->type == &tl_pulse_table)
		printf("  samples:    %d from %s\n", p->nsamples, p->file);
	printf("  delta-V:    %.3f km/h (%.4f m/s)\n", p->delta_v / TL_KMH, p->delta_v);
	if (T <= 0.0) {
		printf("  (no acceleration)\n");
		return TL_EXIT_OK;
	}
	a = malloc(n * sizeof *a);
	if (a == NULL) {
		cli_error("out of memory for %zu samples", n);
		return TL_EXIT_SOFTWARE;
	}
	tl_pulse_sample(p, 0.0, dt, n, a);
	if (tl_crit_extrema(a, n, dt, &e, &err) != TL_OK) {
		free(a);
		return cli_fail(&err);
	}
	have_rise = tl_crit_rise(a, n, dt, &r, &err) == TL_OK;
	/* a record's length is not its pulse's: say where the acceleration is */
	if (p->type == &tl_pulse_table && e.max > 0) {
		size_t i0 = 0, i1 = 0;
		int seen = 0;
		for (size_t i = 0; i < n; i++)
			if (fabs(a[i]) > PULSE_SPAN_SHARE * e.max) {
				if (!seen)
					i0 = i;
				i1 = i;
				seen = 1;
			}
		snprintf(span, sizeof span, " (the record's; the acceleration is above %g %% of "
			 "its peak from %.2f to %.2f ms)", 100 * PULSE_SPAN_SHARE, i0 * dt * 1e3,
			 i1 * dt * 1e3);
	}
	free(a);
	printf("  peak:       %.3f g (%.2f m/s^2) at %.2f ms\n", p->peak / TL_G0, p->peak,
	       e.t_max * 1e3);
	printf("  duration:   %.2f ms%s\n", T * 1e3, span);
	printf("  mean:       %.3f g (delta-V / %s)\n", p->delta_v / T / TL_G0,
	       span[0] ? "the record's duration" : "duration");
	if (have_rise)
		printf("  rise slope: %.4f g/ms (%s: 10 %% at %.2f ms, 90 %% at %.2f ms)\n",
		       r.slope / TL_G0 * 1e-3, TL_RISE_DEFINITION, r.t10 * 1e3, r.t90 * 1e3);
	else
		printf("  rise slope: not defined (%s)\n", err.text);
	return TL_EXIT_OK;
}

int
cmd_pulse(int argc, char **argv)
{
	enum { OPT_RATE = 0x2101, OPT_LIST };
	static const struct option longopts[] = {
		{ "pulse", required_argument, NULL, 'p' },
		{ "csv", no_argument, NULL, 'c' },
		{ "rate", required_argument, NULL, OPT_RATE },
		{ "list", no_argument, NULL, OPT_LIST },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 }
	};
	const char *name = NULL;
	double rate = PULSE_DEFAULT_RATE;
	int csv = 0, list = 0, c, rc;
	size_t nout;
	tl_pulse p;

	optind = 1;
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":p:h", longopts, NULL)) != -1) {
		switch (c) {
		case 'p': name = optarg; break;
		case 'c': csv = 1; break;
		case OPT_LIST: list = 1; break;
		case OPT_RATE:
			if (tl_parse_real(optarg, &rate) != 0 || !(rate > 0) || rate > 1e7)
				return cli_usage("pulse",
						 "--rate takes a sampling rate in Hz (> 0, at most "
						 "1e7), not '%s'",
						 optarg);
			break;
		default: return cli_bad_option("pulse", c, argv);
		}
	}
	if (optind < argc)
		return cli_usage("pulse", "unexpected argument '%s'", argv[optind]);
	if (list) {
		if (name || csv)
			return cli_usage("pulse", "--list takes no other option");
		return list_pulses();
	}
	if ((rc = cli_load_pulse(name, &p)) != 0)
		return rc;
	/* samples 0 .. N with N / rate >= the end, so the last one shows a = 0 */
	nout = (size_t)ceil(tl_pulse_end(&p) * rate * (1.0 - 1e-12)) + 1;
	if (nout > 10u * TL_PULSE_MAX_SAMPLES) {
		tl_pulse_done(&p);
		return cli_usage("pulse", "--rate %g Hz gives %zu samples (at most %d)", rate,
				 nout, 10 * TL_PULSE_MAX_SAMPLES);
	}
	if (csv) {
		printf("time_s,accel_m_s2,accel_g,velocity_m_s\n");
		for (size_t i = 0; i < nout; i++) {
			double t = (double)i / rate, a = tl_pulse_accel(&p, t);
			printf("%.9g,%.10g,%.10g,%.10g\n", t, a, a / TL_G0, tl_pulse_velocity(&p, t));
		}
	} else {
		rc = print_characteristics(&p);
		if (rc != 0) {
			tl_pulse_done(&p);
			return rc;
		}
		if (tl_pulse_end(&p) > 0.0) {
			printf("\n  t [ms]    a [g]  v [km/h]   (every %g ms; --csv for every sample at "
			       "--rate)\n",
			       PULSE_TABLE_STEP * 1e3);
			for (int k = 0;; k++) {
				double t = k * PULSE_TABLE_STEP;
				printf("  %6.1f  %7.3f  %8.3f\n", t * 1e3, tl_pulse_accel(&p, t) / TL_G0,
				       tl_pulse_velocity(&p, t) / TL_KMH);
				if (t >= tl_pulse_end(&p))
					break;
			}
		}
	}
	tl_pulse_done(&p);
	return TL_EXIT_OK;
}
