/*
 * sweepfig_int.h - private to sweepfig.c and sweepfig_map.c: a metric's
 * columns in a study table.
 */
#ifndef TL_SWEEPFIG_INT_H
#define TL_SWEEPFIG_INT_H

#include "sweepfig.h"

/* The metric's columns: flexible.NAME and rigid.NAME, or NAME itself.  Returns the count. */
int sweepfig_metric_columns(const tl_sweep_table *t, const char *metric, int col[2],
			    const char *label[2]);
/* The error of a metric the study does not have, naming what it has. */
tl_status sweepfig_unknown_metric(const tl_sweep_table *t, const char *metric, tl_error *err);

#endif
