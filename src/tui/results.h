/*
 * results.h - what the screen shows of the linear analysis, recomputed
 * after every edit: modes (analysis.h), their pairing with the targets by
 * the rule `torsolab modes` uses (tl_pair_modes: order above the band, the
 * unreported joints' own modes set aside, the targets' shape hints; in
 * order, tl_pair_in_order, when the hints do not fit the model, as `modes`
 * does too), and one FRF channel over the default grid 0.5-35 Hz by
 * 0.05 Hz (tl_frf_sweep, modal superposition).
 *
 * Two analyses are kept: the last good one is shown; a recompute goes into
 * the other and they swap only when it succeeds, so a failed LAPACK call
 * (or a model with every joint locked) leaves the last good results on
 * screen, marked stale, with the message for the status line.  Nothing here
 * allocates: the whole structure is sized at compile time and embedded in
 * the application.
 */
#ifndef TL_TUI_RESULTS_H
#define TL_TUI_RESULTS_H

#include <complex.h>
#include "../core/analysis.h"
#include "../core/frf.h"
#include "../core/targets.h"

#define TUI_FRF_MAX_POINTS 1024
#define TUI_MAX_MODE_ROWS (TL_MAX_ROOTS + TL_MAX_TARGETS)

/* The FRF channels offered, in the order the channel key cycles them. */
typedef enum tui_channel {
	TUI_CH_MASS,        /* apparent mass along the excitation, kg */
	TUI_CH_T1_X,        /* T1 fore-aft transmissibility */
	TUI_CH_T1_Z,        /* T1 vertical transmissibility */
	TUI_CH_HEAD_X,      /* top segment CG fore-aft transmissibility */
	TUI_CH_HEAD_PITCH,  /* top segment pitch per platform acceleration, rad/m */
	TUI_NCHANNELS
} tui_channel;

/* Title and unit of a channel ("apparent mass, vertical", "kg"). */
void tui_channel_name(tui_channel ch, tl_excitation exc, const tl_model *m, char *title,
		      size_t tsize, const char **unit);

/* One row of the mode table: a model mode, its target, or both. */
typedef struct tui_mode_row {
	int mode;     /* index into dmp.mode, or -1 (a target no model mode reaches) */
	int target;   /* index into targets.mode, or -1 */
	int number;   /* 1, 2, ...: the oscillatory modes in order, as `modes --csv`; 0 otherwise */
	tl_pair_reason reason;   /* why a model mode has (no) target */
	int dominant;            /* segment whose joint holds most of its strain energy, or -1 */
} tui_mode_row;

typedef struct tui_results {
	tl_analysis an[2];
	int cur;                    /* an[cur]: the results shown */
	int valid;                  /* an[cur] holds results */
	int stale;                  /* the last recompute failed: an[cur] is older */
	char error[TL_ERROR_MAX];   /* why (when stale) */
	unsigned gen;               /* incremented by each successful recompute */

	int nrows;
	tui_mode_row row[TUI_MAX_MODE_ROWS];
	int by_rule;                /* 0: paired in order (the hints do not fit: pair_note says why) */
	char pair_note[TL_ERROR_MAX];
	/*
	 * When an edit changes which model mode a target is paired with, why, in
	 * words for the status line ("" when the pairing stayed): a mode that
	 * crossed the band's edge re-pairs every target above it (issue 10,
	 * item 7), which the table alone would show without a word.
	 */
	char pair_change[TL_ERROR_MAX];
	int noverdamped;            /* real (overdamped) roots, not in the table */
	double overdamped_fn[TL_MAX_ROOTS];
	/* real roots that are an unstable pair's decaying root (tl_damped_partner),
	 * not overdamped vibrations: named so, apart from those */
	int npartner;
	double partner_fn[TL_MAX_ROOTS];

	/* the FRF */
	tl_frf_grid grid;
	int npts;
	tui_channel channel;
	tl_excitation exc;
	int frf_valid;
	/* why there is no FRF although the analysis succeeded ("" otherwise):
	 * a growing root leaves no steady state (tl_analysis_steady) */
	char frf_why[TL_ERROR_MAX];
	double f[TUI_FRF_MAX_POINTS];
	double mag[TUI_FRF_MAX_POINTS];
	double complex h[TUI_FRF_MAX_POINTS];
} tui_results;

/* Start empty, with the default grid, channel and excitation. */
void tui_results_init(tui_results *r);

/* The analysis shown (NULL before the first success). */
const tl_analysis *tui_results_analysis(const tui_results *r);

/*
 * Recompute everything for model m with targets t (NULL: none).  On
 * failure keeps the previous results, sets stale and error, returns the
 * status.  No allocation.
 */
tl_status tui_results_compute(tui_results *r, const tl_model *m, const tl_targets *t);

/* Recompute the FRF only (after a channel or excitation change). */
tl_status tui_results_frf(tui_results *r, const tl_model *m);

#endif
