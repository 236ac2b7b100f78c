/*
 * cmd_impact.h - private to cmd_impact.c and cmd_compare.c: the options,
 * the inputs and one run of `torsolab impact` and `torsolab compare`, and
 * what their reports share (the metric table's rows, wrapped lines).
 */
#ifndef TL_CLI_CMD_IMPACT_H
#define TL_CLI_CMD_IMPACT_H

#include "cli.h"
#include "../core/impact.h"
#include "../core/metrics.h"
#include "../core/paper.h"
#include "../core/pulse.h"
#include "../core/seat.h"

#include <stddef.h>

#define G0 TL_G0             /* standard gravity, m/s^2 (for g figures) */
#define MS 1e3              /* s -> ms */
#define MM 1e3              /* m -> mm */

/* The goal: within these of the paper */
#define GOAL_PERCENT_POINTS 10.0
#define GOAL_C1T1_MM 15.0

/* the human reports' width, columns */
#define REPORT_WIDTH 80

#define PAPER(id) (&tl_paper_figures[id])

typedef struct impact_args {
	const char *cmd;         /* "impact" or "compare" */
	cli_model_opts mo;
	const char *seat, *pulse, *csv, *ranges;
	int torso, metrics, raw, csv_flag, sensitivity, force;
	double rate, duration, tol;
} impact_args;

typedef struct inputs {
	tl_model model;
	tl_seat seat;
	tl_pulse pulse;
} inputs;

/* the metric table is core/metrics.h's (impact --metrics, compare, sweep) */
typedef tl_metric_def metric_row;
#define metric_rows tl_metric_defs
#define NROWS tl_metric_ndefs
/* labels: at most LABEL_W columns (the report keeps to REPORT_WIDTH) */
#define LABEL_W TL_METRIC_LABEL_MAX

/* The end of a run and its sample interval, ms: a peak there is the last sample. */
typedef struct run_end {
	double t_ms, dt_ms;
} run_end;

/* What the reports say under their tables when a time is the last sample. */
#define END_NOTE                                                                      \
	"the run ended before the peak, or during the head-restraint contact (the time " \
	"is the last sample, %g ms): the figure is only where the run stopped, and so "  \
	"are the rise slope and what is taken up to T-HRC end; run longer (--duration)."

/* sled acceleration of the pulse p at t (tl_impact_run's input) */
double impact_pulse_accel(const void *p, double t);
/* Options shared by impact and compare (cmd names which) into *a: 0 or an exit status. */
int impact_parse_args(const char *cmd, int argc, char **argv, impact_args *a);
/* The model, seat and pulse of the options: 0 or an exit status. */
int impact_load_inputs(const char *cmd, const impact_args *a, inputs *in);
/* Place, settle, run and compute the metrics of one torso (unfiltered with a->raw). */
int impact_run_one(const impact_args *a, inputs *in, int torso, tl_impact **w,
		   tl_impact_metrics *m);
/* text on stdout wrapped to REPORT_WIDTH, later lines indented by indent blanks */
void impact_print_wrapped(const char *text, int indent);
/* printf to standard output without the blanks the last columns left at the end */
void impact_print_row(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* The setup report of a run (model, seat, pulse, torso, settling, the run). */
void impact_print_setup(const inputs *in, const tl_impact *w, int torso);
/* v in %.5g, fewer digits when that is wider than width; "-" for NaN. */
const char *impact_fmt_value(double v, int width, char *buf, size_t size);
/* A row's figure for the human reports, rounded to what the run resolves. */
double impact_row_value(const metric_row *row, const tl_impact_metrics *m, double tol);
run_end impact_run_end_of(const tl_impact *w);
/* 1 when a time row's value is the run's last sample */
int impact_at_end(const metric_row *row, double t_ms, run_end e);

#endif
