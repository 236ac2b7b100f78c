/*
 * sweepfig.h - figures of a study file (the CSV `torsolab sweep` writes,
 * read with tl_study_file_read, core/study.h): a metric against one varied
 * value, and a tornado of the total Sobol indices of one metric.
 *
 * The table.  tl_sweep_table_read turns a study file into numbers: the
 * column names, the varied values (columns 1 .. nvars after "run"), each
 * row's fields as doubles (NaN where empty or not a number), each run's
 * status (ok or not), the design from the "# design:" line and the units
 * from the "# value NAME: ... from LOW to HIGH UNIT" and "# metric units:"
 * lines.  Rows are in file order (not necessarily run order); a run number
 * beyond the design or a run there twice is an error, as `sweep --analyse`
 * says.
 *
 * Metrics are named as `compare --csv` names them ("t1_ax_sled_peak"):
 * the columns "flexible.NAME" and "rigid.NAME" the study has (one series
 * each), or any column by its whole name ("paper.distance",
 * "rigid.nic_max").
 */
#ifndef TL_SWEEPFIG_H
#define TL_SWEEPFIG_H

#include <stdint.h>
#include "figure.h"
#include "../core/study.h"

#define TL_SWEEPFIG_DEFAULT_METRIC "t1_ax_sled_peak"

typedef struct tl_sweep_table {
	tl_design_info design;
	int nvars, ncols;         /* columns: run, nvars values, metrics..., status */
	char **name;              /* ncols column names (in namebuf) */
	char **unit;              /* ncols units ("" when unknown; owned strings) */
	unsigned char *logscale;  /* ncols: 1 for a value sampled log-uniform (its "# value"
	                             line ends ", log-uniform"): its axes are log */
	long nrows;
	long *run;                /* nrows run numbers */
	double *val;              /* nrows x ncols, NaN where empty or not a number */
	signed char *ok;          /* nrows: 1 status ok, 0 not */
	long optimum;             /* "# optimum: run N" of sweep --optimise; -1: none */
	char *namebuf;
} tl_sweep_table;

/* Read the table of f; errors name the file and line (TL_ERR_INVALID, NOMEM). */
tl_status tl_sweep_table_read(const tl_study_file *f, tl_sweep_table *t, tl_error *err);
void tl_sweep_table_done(tl_sweep_table *t);

/* The column index of name, or -1. */
int tl_sweep_table_column(const tl_sweep_table *t, const char *name);

/*
 * The metric against one varied value: one panel, a series of points per
 * torso the study has ("flexible torso (N runs)", "rigid torso (N runs)";
 * or one named after the column), in file order, over the runs that ended
 * ok with both numbers finite.  metric NULL: TL_SWEEPFIG_DEFAULT_METRIC;
 * value NULL: the first varied value.  The paper's figure is a horizontal
 * line where the metric has one in its units (core/paper.h): the C1-T1
 * maxima (77 mm flexible, 93 mm rigid); on the goal's distance columns
 * (paper.*_points, paper.*_mm) the line at 0, where the run equals the
 * paper, with the goal's tolerance either side; for a metric whose paper
 * figure is rigid vs flexible (the T1 peak and slope) the figure's note
 * says so and names the paper.* column to plot.  Errors: TL_ERR_INVALID
 * for an unknown metric or value (the message lists the choices), no
 * point to draw; TL_ERR_NOMEM.
 */
tl_status tl_sweepfig_scatter(const tl_sweep_table *t, const char *metric, const char *value,
			      const char *title, tl_figure **out, tl_error *err);

/*
 * The tornado of a Saltelli study: for one metric (one column, as above;
 * with both torsos, the flexible one unless metric names a column) the
 * total Sobol index ST of each varied value (tl_sobol_estimate: Jansen's
 * estimator, nboot bootstrap resamples seeded with seed, 95 % intervals),
 * as horizontal bars sorted largest on top, each a series labelled
 * "NAME ST=0.62 [0.55, 0.70] S1=0.58", the bootstrap interval as a muted
 * whisker through each bar.  The x axis is ST from 0; the y axis the rank
 * (1 at the bottom).  A base row counts only when its k + 2 runs all
 * ended ok.  Errors: TL_ERR_INVALID for a study of another design, an
 * unknown metric, fewer than 2 whole base rows, an output that does not
 * vary; TL_ERR_NOMEM.  ix, when not NULL, gets the nvars indices in the
 * order of the values (not sorted).
 */
tl_status tl_sweepfig_tornado(const tl_sweep_table *t, const char *metric, int nboot,
			      uint64_t seed, const char *title, tl_figure **out,
			      tl_sobol_index *ix, tl_error *err);

/*
 * A metric over two varied values (xvalue, yvalue; NULL: the first and the
 * second varied value): one panel with a map (figure.h, tl_zmap) of the
 * metric's column (as the tornado chooses it: with both torsos the
 * flexible one unless metric names a column).  A grid study gives a grid
 * map, one node per pair of levels; when the grid varies more than these
 * two values, a node's value is the mean over the runs at it (the note
 * says over how many).  Other designs give their runs as scattered points.
 * Runs that failed, or have no number, are left out (a grid node without a
 * run stays empty).  The level: a contour (marching squares on the grid's
 * cells, linear along their edges, a saddle decided by the cell's mean) at
 * `level`, or with level NaN at the paper's figure for the column where it
 * has one (the C1-T1 maxima; 0, the paper itself, on the paper.*_points
 * and *_mm columns), as a dashed series; scattered points get no contour
 * (the note gives the level and how many runs are at or below it).  A study
 * of sweep --optimise marks its optimum's run as a point series.
 * Errors: TL_ERR_INVALID for fewer than two varied values, the same value
 * twice, an unknown value or metric, nothing to draw; TL_ERR_NOMEM.
 */
tl_status tl_sweepfig_map(const tl_sweep_table *t, const char *metric, const char *xvalue,
			  const char *yvalue, double level, const char *title, tl_figure **out,
			  tl_error *err);

#endif
