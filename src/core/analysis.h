/*
 * analysis.h - one full linear recompute of a model: linearise, undamped and
 * damped modes, and the pairing between them.  The CLI, the TUI and the
 * bench all call this, so a number on screen and in a CSV cannot differ.
 * No allocation: a tl_analysis can live on the stack or be reused.
 */
#ifndef TL_ANALYSIS_H
#define TL_ANALYSIS_H

#include "linear.h"
#include "modal.h"
#include "targets.h"

typedef struct tl_analysis {
	tl_linear lin;
	tl_undamped und;
	tl_damped dmp;
	int match[TL_MAX_ROOTS];      /* undamped mode of each damped mode (or -1) */
	double mac[TL_MAX_ROOTS];     /* its MAC */
	tl_modal_work work;
} tl_analysis;

tl_status tl_analysis_run(const tl_model *m, tl_gravity_mode gravity, tl_analysis *a,
			  tl_error *err);

/*
 * Whether the chain has a steady-state response to harmonic motion.  The
 * frequency response H(i omega) = (K - omega^2 M + i omega C)^-1 F is the
 * limit of the motion after the transient has died out; with a root of
 * Re lambda > 0 the transient grows as e^{Re lambda t} instead, so H is a
 * number of no motion the chain reaches (a buckled posture falls over).
 * Returns TL_OK when no root has Re lambda > 0; else TL_ERR_UNDEFINED with
 * one line naming the fastest-growing root, e.g. "no steady-state response:
 * the posture buckles (undamped mode 1 grows at 5.195 1/s)" -- a divergence (a real
 * root) is named by its undamped mode (the one of negative omega^2; the
 * damped list does not number it), a
 * flutter (a complex root) "the chain flutters".  *root (may be NULL) gets
 * the root's index into a->dmp.mode, or -1.
 */
tl_status tl_analysis_steady(const tl_analysis *a, int *root, tl_error *err);

/*
 * Share of a damped mode's strain energy stored in each joint spring:
 *   e_d = k_d |x_d|^2 / sum_i k_i |x_i|^2      (d = degree of freedom)
 * with k the joint stiffnesses (the diagonal of Ks; gravity's geometric
 * stiffness, which couples the joints and can be negative, is left out so
 * the shares are >= 0 and sum to 1).  When every k is 0 the shares of
 * |x_d|^2 are used.  Writes lin->n values; returns the dominant degree of
 * freedom (the largest share; the lower joint on a tie).
 */
int tl_mode_energy_shares(const tl_linear *lin, const tl_damped_mode *md, double *share);

/* Why a damped mode was or was not given to a target (tl_pairing.reason). */
typedef enum tl_pair_reason {
	TL_PAIR_PAIRED,        /* given to target tl_pairing.target[i] */
	TL_PAIR_NOT_OSC,       /* overdamped, zero or unstable root: no resonance */
	TL_PAIR_BELOW_BAND,    /* f_n < min_frequency of the targets */
	TL_PAIR_UNREPORTED,    /* the own mode of a joint listed in `unreported` */
	TL_PAIR_SPARE          /* a candidate no target took (more modes than targets, hints) */
} tl_pair_reason;

/* A short phrase for a reason ("below the experiment's band", ...). */
const char *tl_pair_reason_text(tl_pair_reason r);

typedef struct tl_pairing {
	int ntargets;
	int pair[TL_MAX_TARGETS];         /* damped mode of each target, or -1 */
	int target[TL_MAX_ROOTS];         /* target of each damped mode, or -1 */
	tl_pair_reason reason[TL_MAX_ROOTS];
	int dominant[TL_MAX_ROOTS];       /* segment of each mode's dominant joint */
	double share[TL_MAX_ROOTS];       /* that joint's share of the strain energy */
} tl_pairing;

/*
 * Pair target modes with damped modes, the rule `modes` and `identify`
 * both use (man torsolab-model(5), TARGETS FILES):
 *  1. for each joint J listed in t->unreported, the oscillatory mode in
 *     which J's spring holds the largest share of the strain energy (J's
 *     own mode: for T1 the head-neck mode) is set aside, unreported;
 *     candidates are the other oscillatory modes with f_n >= min_frequency;
 *  2. the targets, in ascending frequency, each take the lowest candidate
 *     above the previous target's mode whose dominant joint satisfies the
 *     target's `dominant` hint (any joint when it has none), so paired
 *     modes keep the targets' order.
 * m names the joints of lin (the model lin was built from).  Returns the
 * number of targets paired; fails with TL_ERR_INVALID when the targets name
 * a joint the model does not have.
 */
tl_status tl_pair_modes(const tl_model *m, const tl_linear *lin, const tl_damped *d,
			const tl_targets *t, tl_pairing *p, int *npaired, tl_error *err);

/*
 * Pair target modes with damped modes by order: the oscillatory modes with
 * f_n >= t->min_frequency, ascending, are given to the targets in turn.
 * pair[k] = index into a->dmp.mode of target k, or -1 (fewer modes).
 * Returns the number of targets paired.
 */
int tl_pair_in_order(const tl_damped *d, const tl_targets *t, int *pair);

#endif
