/*
 * cmd_impact.c - `torsolab impact`: the seat-coupled rear impact of one
 * torso configuration (report, metrics, time histories as CSV), the options
 * and runs `torsolab compare` shares (cmd_compare.c, through cmd_impact.h),
 * and cli_impact_runs, the same runs for `plot impact`.
 * Physics: core/impact.h; metrics and channel filtering: core/metrics.h;
 * seat file: core/seat.h; pulses: core/pulse.h; the paper's figures:
 * core/paper.h.  The human reports keep to REPORT_WIDTH columns.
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

enum {
	OPT_SEAT = 's', OPT_PULSE = 'p',
	OPT_TORSO = 0x2001, OPT_CSV, OPT_METRICS, OPT_RATE, OPT_DURATION, OPT_RAW, OPT_TOL,
	OPT_SENS, OPT_FORCE
};

int
cli_load_seat(const char *name, tl_seat *s)
{
	char path[TL_PATH_MAX];
	tl_error err;

	int rc = cli_find_file("seats", name, TL_DEFAULT_SEAT, NULL, path, sizeof path);

	if (rc != 0)
		return rc;
	if (tl_seat_read(path, s, &err) != TL_OK)
		return cli_fail(&err);
	return 0;
}

double
impact_pulse_accel(const void *p, double t)
{
	return tl_pulse_accel(p, t);
}

static int
parse_positive(const char *cmd, const char *opt, const char *arg, double lo, double hi,
	       double *out)
{
	if (tl_parse_real(arg, out) != 0 || !(*out >= lo && *out <= hi))
		return cli_usage(cmd, "%s takes a number from %g to %g, not '%s'", opt, lo, hi, arg);
	return 0;
}

int
cli_parse_torso(const char *s)
{
	if (strcmp(s, "flexible") == 0)
		return TL_TORSO_FLEXIBLE;
	if (strcmp(s, "rigid") == 0)
		return TL_TORSO_RIGID;
	return -1;
}

/* The defaults of impact and compare (man torsolab(1)). */
static void
args_default(const char *cmd, impact_args *a)
{
	tl_impact_opts lib;

	tl_impact_opts_default(&lib);
	memset(a, 0, sizeof *a);
	a->cmd = cmd;
	a->mo = (cli_model_opts)CLI_MODEL_OPTS_INIT;
	a->torso = TL_TORSO_FLEXIBLE;
	a->rate = lib.rate;   /* the library's defaults (impact.h) */
	a->duration = CLI_DURATION_DEFAULT;
	a->tol = lib.tol;
}

/* Options shared by impact and compare; returns 0, or an exit status. */
int
impact_parse_args(const char *cmd, int argc, char **argv, impact_args *a)
{
	static const struct option longopts[] = {
		{ "model", required_argument, NULL, 'm' },
		{ "seat", required_argument, NULL, OPT_SEAT },
		{ "pulse", required_argument, NULL, OPT_PULSE },
		{ "torso", required_argument, NULL, OPT_TORSO },
		{ "csv", optional_argument, NULL, OPT_CSV },
		{ "metrics", no_argument, NULL, OPT_METRICS },
		{ "rate", required_argument, NULL, OPT_RATE },
		{ "duration", required_argument, NULL, OPT_DURATION },
		{ "raw", no_argument, NULL, OPT_RAW },
		{ "tol", required_argument, NULL, OPT_TOL },
		{ "sensitivity", optional_argument, NULL, OPT_SENS },
		{ "force", no_argument, NULL, OPT_FORCE },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 }
	};
	int c, is_compare = strcmp(cmd, "compare") == 0;

	args_default(cmd, a);
	optind = 1;
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":m:s:p:h", longopts, NULL)) != -1) {
		switch (c) {
		case 'm': a->mo.model = optarg; break;
		case OPT_SEAT: a->seat = optarg; break;
		case OPT_PULSE: a->pulse = optarg; break;
		case OPT_TORSO:
			if (is_compare)
				return cli_usage(cmd, "compare runs both torsos (no --torso)");
			if ((a->torso = cli_parse_torso(optarg)) < 0)
				return cli_usage(cmd, "--torso takes 'flexible' or 'rigid', not '%s'",
						 optarg);
			break;
		case OPT_CSV:
			if (is_compare) {
				if (optarg)
					return cli_usage(cmd, "--csv takes no value here");
				a->csv_flag = 1;
			} else {
				if (!optarg && optind < argc &&
				    (argv[optind][0] != '-' || strcmp(argv[optind], "-") == 0))
					optarg = argv[optind++];
				if (!optarg)
					return cli_usage(cmd, "--csv needs a FILE (- for stdout)");
				a->csv = optarg;
			}
			break;
		case OPT_METRICS:
			if (is_compare)
				return cli_usage(cmd, "compare prints the metrics anyway (no --metrics)");
			a->metrics = 1;
			break;
		case OPT_RATE:
			if (parse_positive(cmd, "--rate", optarg, 100, 1e6, &a->rate))
				return TL_EXIT_USAGE;
			break;
		case OPT_DURATION:
			if (parse_positive(cmd, "--duration", optarg, CLI_DURATION_MIN, CLI_DURATION_MAX,
					   &a->duration))
				return TL_EXIT_USAGE;
			break;
		case OPT_RAW:
			if (is_compare)
				return cli_usage(cmd, "--raw belongs to impact (compare's figures are "
						 "the filtered ones)");
			a->raw = 1;
			break;
		case OPT_TOL:
			if (parse_positive(cmd, "--tol", optarg, 1e-12, 1e-3, &a->tol))
				return TL_EXIT_USAGE;
			break;
		case OPT_SENS:
			if (!is_compare)
				return cli_usage(cmd, "--sensitivity belongs to compare");
			a->sensitivity = 1;
			a->ranges = optarg;
			break;
		case OPT_FORCE:
			if (is_compare)
				return cli_usage(cmd, "compare writes no file (no --force)");
			a->force = 1;
			break;
		case ':': return cli_usage(cmd, "option '%s' needs a value", argv[optind - 1]);
		default:  return cli_usage(cmd, "unknown option '%s'", argv[optind - 1]);
		}
	}
	if (optind < argc)
		return cli_usage(cmd, "unexpected argument '%s'", argv[optind]);
	if (a->force && (a->csv == NULL || strcmp(a->csv, "-") == 0))
		return cli_usage(cmd, "--force applies to --csv FILE");
	return 0;
}

int
impact_load_inputs(const char *cmd, const impact_args *a, inputs *in)
{
	tl_gravity_mode grav;
	int rc;

	tl_pulse_init(&in->pulse);
	if ((rc = cli_load_model(cmd, &a->mo, &in->model, &grav)) != 0)
		return rc;
	if ((rc = cli_load_seat(a->seat, &in->seat)) != 0)
		return rc;
	return cli_load_pulse(a->pulse, &in->pulse);
}

/*
 * Allocate (place + settle), run and compute the metrics of one torso
 * (unfiltered ones with a->raw).
 */
int
impact_run_one(const impact_args *a, inputs *in, int torso, tl_impact **w, tl_impact_metrics *m)
{
	tl_impact_opts o;
	tl_error err;
	tl_status st;

	tl_impact_opts_default(&o);
	o.torso = torso;
	o.rate = a->rate;
	o.duration = a->duration / MS;
	o.tol = a->tol;
	*w = NULL;
	if (tl_impact_alloc(&in->model, &in->seat, &o, w, &err) != TL_OK ||
	    tl_impact_run(*w, impact_pulse_accel, &in->pulse, &err) != TL_OK)
		return cli_fail(&err);
	if (m == NULL)
		return 0;
	st = a->raw ? tl_metrics_compute_raw(*w, m, &err) : tl_metrics_compute(*w, m, &err);
	if (st == TL_ERR_RANGE && strstr(err.text, "CFC") && strcmp(a->cmd, "impact") == 0) {
		cli_error("%s (--raw reports the figures of the unfiltered channels only)",
			  err.text);
		return cli_exit_status(st);
	}
	if (st != TL_OK)
		return cli_fail(&err);
	return 0;
}

static const char *
torso_name(int torso)
{
	return torso == TL_TORSO_RIGID ? "rigid" : "flexible";
}

/*
 * text on standard output, its words wrapped to REPORT_WIDTH columns; the
 * first line keeps text's leading blanks, the others are indented by indent
 * blanks; runs of blanks (and line breaks) between words become one blank;
 * a word longer than a line stands alone.
 */
void
impact_print_wrapped(const char *text, int indent)
{
	int col = 0, fresh = 1;     /* fresh: no word on this line yet */

	while (*text == ' ') {
		putchar(' ');
		col++;
		text++;
	}
	while (*text) {
		size_t n = strcspn(text, " \n");
		if (n > 0) {
			if (!fresh && col + 1 + (int)n > REPORT_WIDTH) {
				printf("\n%*s", indent, "");
				col = indent;
				fresh = 1;
			}
			if (!fresh) {
				putchar(' ');
				col++;
			}
			printf("%.*s", (int)n, text);
			col += (int)n;
			fresh = 0;
			text += n;
		}
		while (*text == ' ' || *text == '\n')
			text++;
	}
	putchar('\n');
}

void
impact_print_row(const char *fmt, ...)
{
	char buf[4 * REPORT_WIDTH];
	va_list ap;
	size_t n;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	n = strlen(buf);
	while (n > 0 && (buf[n - 1] == ' ' || buf[n - 1] == '\n'))
		n--;
	printf("%.*s\n", (int)n, buf);
}

/* One line of the setup report, from printf arguments, wrapped (indent 2). */
static void
setup_line(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

static void
setup_line(const char *fmt, ...)
{
	char buf[4 * TL_TITLE_MAX];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	impact_print_wrapped(buf, 2);
}

void
impact_print_setup(const inputs *in, const tl_impact *w, int torso)
{
	const tl_impact_info *i = tl_impact_get_info(w);
	const tl_occupant *o = tl_impact_occupant(w);

	char mname[TL_TITLE_MAX], sname[TL_TITLE_MAX], pname[TL_TITLE_MAX];

	/* the user's text as the terminal may show it (cli_term_text) */
	setup_line("Rear impact: %s in %s", cli_term_text(mname, sizeof mname, in->model.name, 0),
		   cli_term_text(sname, sizeof sname, in->seat.name, 0));
	setup_line("Pulse: %s (delta-V %.2f km/h, peak %.2f g, %.1f ms)",
		   cli_term_text(pname, sizeof pname, in->pulse.name, 0),
		   tl_pulse_velocity(&in->pulse, tl_pulse_end(&in->pulse)) * 3.6,
		   in->pulse.peak / G0, tl_pulse_end(&in->pulse) * MS);
	setup_line("Torso: %s (%s)", torso_name(torso),
		   torso == TL_TORSO_RIGID ? "joints below T1 locked; T1 and C0 free"
					   : "every joint free, C0 included");
	setup_line("Occupant: %.1f kg, %d coordinates; backrest surface %.1f mm behind the "
		   "H-point, back moulding up to %.1f mm",
		   i->mass, i->ndof, i->back_offset * MM, o->gap_max * MM);
	setup_line("Settled under gravity: H-point %+.1f mm x, %+.1f mm z, pelvis %+.2f deg, "
		   "backrest %+.2f deg (residual %.1e)",
		   i->settle_dx * MM, i->settle_dz * MM, i->settle_dpitch * 180 / M_PI,
		   i->backrest_settle * 180 / M_PI, i->settle_residual);
	setup_line("Run: %.0f ms, %d samples at %.0f Hz; %ld steps (%ld rejected), %ld "
		   "evaluations; energy closure %.1e of %.0f J",
		   (tl_impact_nsamples(w) - 1) / tl_impact_rate(w) * MS, tl_impact_nsamples(w),
		   tl_impact_rate(w), i->nsteps, i->nrejected, i->nfev, i->energy_error,
		   i->energy_scale);
}

/* ---- the metric table (impact --metrics and compare) ------------------ */

/* v in %.5g, fewer digits when that is wider than width; "-" for NaN. */
const char *
impact_fmt_value(double v, int width, char *buf, size_t size)
{
	if (isnan(v)) {
		snprintf(buf, size, "-");
		return buf;
	}
	for (int digits = 5; digits >= 2; digits--)
		if (snprintf(buf, size, "%.*g", digits, v) <= width)
			break;
	return buf;
}

/*
 * A row's figure for the human reports, rounded to what the run resolves
 * (tol: the integrator tolerance; tl_metric_kind, metrics.h); -0 is 0.
 */
double
impact_row_value(const metric_row *row, const tl_impact_metrics *m, double tol)
{
	double v = row->get(m);

	/* the time of an extreme that is noise (resolved to 0) is no time */
	if (row->kind == TL_METRIC_TIME && row > metric_rows && row[-1].kind != TL_METRIC_PLAIN &&
	    row[-1].kind != TL_METRIC_TIME && impact_row_value(row - 1, m, tol) == 0.0)
		return NAN;
	switch (row->kind) {
	case TL_METRIC_MM:
		return tl_metric_resolved(v, tol * TL_IMPACT_ATOL_POS * MM);
	case TL_METRIC_DEG:
		return tl_metric_resolved(v, tol * TL_IMPACT_ATOL_POS * 180.0 / M_PI);
	case TL_METRIC_M_S:
		return tl_metric_resolved(v, tol * TL_IMPACT_ATOL_VEL);
	case TL_METRIC_PLAIN:
	case TL_METRIC_TIME:
		break;
	}
	return v + 0.0;
}

run_end
impact_run_end_of(const tl_impact *w)
{
	run_end e;

	e.dt_ms = MS / tl_impact_rate(w);
	e.t_ms = (tl_impact_nsamples(w) - 1) * e.dt_ms;
	return e;
}

/* 1 when a time row's value is the run's last sample */
int
impact_at_end(const metric_row *row, double t_ms, run_end e)
{
	return row->kind == TL_METRIC_TIME && isfinite(t_ms) && fabs(t_ms - e.t_ms) < 0.5 * e.dt_ms;
}

/* "  LABEL ... VALUE UNIT" (no unit, no trailing blank) */
static void
print_metric_line(const char *label, const char *value, const char *unit)
{
	impact_print_row("  %-*s %11s %s", LABEL_W, label, value, unit);
}

static void
print_metrics_human(const tl_impact_metrics *m, double tol, run_end e)
{
	char v[32], note[512];
	int ends = 0;

	if (m->filtered)
		printf("\nMetrics (accelerations at CFC 60, neck loads at CFC 600; rise slope = mean\n"
		       "slope between 10 %% and 90 %% of the peak on the rising edge):\n");
	else
		printf("\nMetrics of the unfiltered channels (--raw):\n");
	for (size_t r = 0; r < NROWS; r++) {
		double x = impact_row_value(&metric_rows[r], m, tol);
		int end = impact_at_end(&metric_rows[r], x, e);
		ends += end;
		print_metric_line(metric_rows[r].label, impact_fmt_value(x, 11, v, sizeof v),
				  isnan(x) ? "" : end ? "ms (end)" : metric_rows[r].unit);
	}
	printf("  %-*s %s\n", LABEL_W, "head-torso rotation pattern",
	       tl_rot_pattern_name(m->rot_pattern));
	if (m->nkm.max > 0)
		printf("  %-*s %11s\n", LABEL_W, "Nkm load case", tl_nkm_case_names[m->nkm.which]);
	if (ends) {
		snprintf(note, sizeof note, "  (end): " END_NOTE, e.t_ms);
		impact_print_wrapped(note, 3);
	}
	if (!m->filtered)
		impact_print_wrapped("  (--raw: no filter ran, so the figures of filtered channels - T1 "
			      "and head accelerations, NIC, the neck loads and Nkm, T-HRC and the "
			      "rebound that starts there - are not computed: '-'.)", 3);
}

/*
 * at_run_end is 1 on a time whose value is the run's last sample, which the
 * human report marks "(end)": the event had not ended (T-HRC still in
 * contact) or the peak was not reached when the run stopped (END_NOTE), so
 * the figure is only where the run stopped.
 */
static void
print_metrics_csv(const tl_impact_metrics *m, run_end e)
{
	printf("metric,unit,value,at_run_end\n");
	for (size_t r = 0; r < NROWS; r++) {
		double v = metric_rows[r].get(m);
		printf("%s,%s,", metric_rows[r].name, metric_rows[r].unit);
		if (!isnan(v))
			printf("%.10g", v + 0.0);   /* + 0.0: never -0 */
		printf(",%d\n", impact_at_end(&metric_rows[r], v, e));
	}
	printf("head_torso_rotation_pattern,,");
	tl_csv_put_text(stdout, tl_rot_pattern_name(m->rot_pattern));
	printf(",0\nnkm_case,,%s,0\n", m->nkm.max > 0 ? tl_nkm_case_names[m->nkm.which] : "");
}

/* A unit as a name suffix: "m/s^2" -> "m_s2", "N m" -> "N_m", "m^2/s^2" -> "m2_s2". */
static void
unit_suffix(const char *unit, char *out, size_t size)
{
	size_t k = 0;

	for (; *unit && k + 1 < size; unit++) {
		if (*unit == '^')
			continue;
		out[k++] = (*unit == '/' || *unit == ' ') ? '_' : *unit;
	}
	out[k] = '\0';
}

/* Time histories: header "name_unit" then one row per sample, to fp. */
static void
print_histories(const tl_impact *w, const double *d, FILE *fp)
{
	const int nc = tl_impact_nchannels(w), ns = tl_impact_nsamples(w);

	for (int c = 0; c < nc; c++) {
		const tl_channel *ch = tl_impact_channel(w, c);
		char unit[32];
		unit_suffix(ch->unit, unit, sizeof unit);
		fprintf(fp, "%s%s%s%s", c ? "," : "", ch->name, unit[0] ? "_" : "", unit);
	}
	fputc('\n', fp);
	for (int i = 0; i < ns; i++) {
		for (int c = 0; c < nc; c++)
			fprintf(fp, "%s%.9g", c ? "," : "", d[(size_t)i * nc + c]);
		fputc('\n', fp);
	}
}

/*
 * The time histories (filtered unless raw) to path: "-" is standard output
 * (checked at exit, main.c), a file is written atomically (core/fileio.h):
 * an existing name is refused unless force, a symlink is replaced, never
 * written through, and a failed write leaves the old file as it was.
 */
static int
write_histories(const tl_impact *w, const char *path, int raw, int force)
{
	const int nc = tl_impact_nchannels(w), ns = tl_impact_nsamples(w);
	const double *d = tl_impact_data(w);
	double *f = NULL;
	tl_atomic_file af;
	tl_error err;
	int rc = 0;

	if (!raw) {
		f = malloc((size_t)nc * (size_t)ns * sizeof(double));
		if (f == NULL) {
			cli_error("out of memory");
			return TL_EXIT_SOFTWARE;
		}
		if (tl_metrics_filter(w, f, &err) != TL_OK) {
			free(f);
			return cli_fail(&err);
		}
		d = f;
	}
	if (strcmp(path, "-") == 0) {
		print_histories(w, d, stdout);
	} else if (tl_file_atomic_begin(&af, path, force, &err) != TL_OK) {
		rc = cli_fail_write(&err);
	} else {
		print_histories(w, d, af.fp);
		if (tl_file_atomic_commit(&af, &err) != TL_OK)
			rc = cli_fail_write(&err);
	}
	free(f);
	return rc;
}

int
cmd_impact(int argc, char **argv)
{
	impact_args a;
	inputs in;
	tl_impact *w = NULL;
	tl_impact_metrics m;
	int rc, to_stdout;

	if ((rc = impact_parse_args("impact", argc, argv, &a)) != 0)
		return rc;
	/* both want the standard output: the CSV would drown the metrics, or they it */
	if (a.csv && strcmp(a.csv, "-") == 0 && a.metrics)
		return cli_usage("impact", "--csv - and --metrics both write to standard output: "
				 "give --csv a file");
	if ((rc = impact_load_inputs("impact", &a, &in)) != 0) {
		tl_pulse_done(&in.pulse);
		return rc;
	}
	to_stdout = a.csv && strcmp(a.csv, "-") == 0;
	if (a.csv && !to_stdout && !a.force && tl_file_present(a.csv) && !tl_file_stream(a.csv)) {
		/* refused before the run; tl_file_atomic_commit checks again */
		cli_error("%s: %s; --force replaces it", a.csv, TL_FILE_EXISTS_TEXT);
		tl_pulse_done(&in.pulse);
		return TL_EXIT_CANTCREAT;
	}
	rc = impact_run_one(&a, &in, a.torso, &w, to_stdout ? NULL : &m);
	if (rc == 0 && a.csv)
		rc = write_histories(w, a.csv, a.raw, a.force);
	if (rc == 0 && !to_stdout) {
		if (a.metrics) {
			print_metrics_csv(&m, impact_run_end_of(w));
		} else {
			impact_print_setup(&in, w, a.torso);
			print_metrics_human(&m, a.tol, impact_run_end_of(w));
		}
	}
	tl_impact_free(w);
	tl_pulse_done(&in.pulse);
	return rc;
}

/* ---- the runs of plot impact ---------------------------------------------- */

int
cli_impact_runs(const char *cmd, const char *model, const char *seat, const char *pulse,
		double duration, const int *torso, int n, struct tl_impact **w, char *pulse_name,
		size_t size)
{
	impact_args a;
	inputs *in = malloc(sizeof *in);
	int rc = 0;

	for (int k = 0; k < n; k++)
		w[k] = NULL;
	if (in == NULL) {
		cli_error("out of memory");
		return TL_EXIT_SOFTWARE;
	}
	args_default(cmd, &a);
	a.mo.model = model;
	a.seat = seat;
	a.pulse = pulse;
	a.duration = duration;
	rc = impact_load_inputs(cmd, &a, in);
	if (rc == 0)
		snprintf(pulse_name, size, "%s", in->pulse.name);
	for (int k = 0; k < n && rc == 0; k++)
		rc = impact_run_one(&a, in, torso[k], &w[k], NULL);
	if (rc != 0)
		for (int k = 0; k < n; k++) {
			tl_impact_free(w[k]);
			w[k] = NULL;
		}
	tl_pulse_done(&in->pulse);
	free(in);
	return rc;
}
