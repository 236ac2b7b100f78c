/*
 * report.h - human-readable tables of the linear results, shared by
 * `modes`, `frf` and the non-terminal fallback.  Plain text, 80 columns.
 */
#ifndef TL_REPORT_H
#define TL_REPORT_H

#include <stdio.h>
#include "../core/analysis.h"
#include "../core/frf.h"

void report_model_header(FILE *fp, const tl_model *m, const tl_linear *lin);

/*
 * How the linear model in force treats gravity, in words for a report or a
 * CSV comment line: with gravity stiffness, the paper's eq. 1, or no gravity.
 */
const char *report_linearisation(const tl_model *m, const tl_linear *lin);

/*
 * The same as a CSV token, the last column of modes --csv and frf --csv:
 * "paper" (eq. 1, no gravity stiffness), "full" (springs + Kg) or
 * "no-gravity".
 */
const char *report_linearisation_token(const tl_model *m, const tl_linear *lin);
void report_damped(FILE *fp, const tl_model *m, const tl_analysis *a);
void report_undamped(FILE *fp, const tl_model *m, const tl_analysis *a);
/*
 * Table-3 style: targets and reference (either may be NULL) beside the model,
 * paired by the rule of tl_pair_modes (the one `identify` uses).
 */
void report_comparison(FILE *fp, const tl_model *m, const tl_analysis *a, const tl_targets *t,
		       const tl_targets *ref);
/*
 * Half-power damping estimates at FRF peaks beside the eigen results, for
 * the platform motion exc: the apparent mass along it, T1's and the top
 * segment's CG fore-aft transmissibility.
 */
void report_halfpower(FILE *fp, const tl_model *m, const tl_analysis *a, tl_excitation exc);
void report_shapes(FILE *fp, const tl_model *m, const tl_analysis *a);
void report_sensitivities(FILE *fp, const tl_model *m, const tl_analysis *a);
void report_sensitivities_csv(FILE *fp, const tl_model *m, const tl_analysis *a);

#endif
