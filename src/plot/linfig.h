/*
 * linfig.h - figures of the linear analysis, built from the same core
 * results the CSV prints (tl_analysis_run, tl_shape_point, tl_frf_eval):
 * mode shapes of the seated chain (the paper's Figures 4-5), a mode shape
 * oscillating, and apparent mass and transmissibility FRFs.
 *
 * Mode shapes.  Damped modes are complex (joint dashpots make C
 * non-proportional).  modal.c scales each shape x so its largest joint
 * rotation is 1 and real.  The figure draws the chain (the joints, then the
 * top of the last segment) with each segment j turned about its lower joint
 * by s Re(theta_j e^{i phi}), theta_j = its absolute rotation in the shape
 * (the sum of the joint rotations below it), by forward kinematics from the
 * first joint, which the platform holds: segments keep their lengths, and
 * to first order the points move by s Re(d_k e^{i phi}), d_k = G_k x
 * (tl_shape_point).  The still figure is phi = 0, the real part of the
 * shape after modal.c's normalisation; the animation runs phi over one
 * cycle, i.e. Re(x e^{i w t}) over one period with the decay e^{-zeta w t}
 * left out, so non-proportional damping shows as joints that do not pass
 * through rest together.  The scale s makes the largest |d_k| `scale` times
 * the chain length (sum of the segment lengths), or the largest |theta_j|
 * TL_SHAPE_MAX_ROTATION when that comes first (segments that turn against
 * each other move little but rotate much): shapes have no amplitude of their
 * own.
 *
 * FRFs: magnitudes (and, on request, phases unwrapped along frequency, in
 * degrees) of the driving-point apparent mass and of the transmissibilities
 * of chosen points in x and z, for platform motion in z or x, with the
 * target frequencies as marker lines and the total mass (the apparent mass
 * as f -> 0) as a horizontal one.
 *
 * Display units at this edge: m, Hz, kg, degrees.
 */
#ifndef TL_LINFIG_H
#define TL_LINFIG_H

#include "figure.h"
#include "../core/analysis.h"
#include "../core/frf.h"
#include "../core/targets.h"

#define TL_SHAPE_DEFAULT_SCALE 0.15   /* largest displacement / chain length */
#define TL_SHAPE_MAX_ROTATION 0.35    /* rad (20 deg): largest segment rotation drawn */
#define TL_SHAPE_FRAMES 24            /* animation frames per cycle */
#define TL_SHAPE_CYCLE 1.2            /* s: one cycle of the animation, whatever f */

/*
 * Chain of a mode shape at phase phi (rad): the positions of the points
 * 0 .. lin->nseg (each joint, then the top) with every segment turned as
 * above, m, into x[] and z[] (nseg + 1 values each).  scale as above (> 0).
 * Returns s, the factor applied to the shape (rad per unit of its
 * normalisation).  The TUI draws its animated chain with this.
 */
double tl_shape_chain(const tl_linear *lin, const tl_damped_mode *md, double phase,
		      double scale, double *x, double *z);

/* Chain length (sum of the segment lengths of the model the linearisation came from), m. */
double tl_shape_chain_length(const tl_linear *lin);

/*
 * Mode-shape figure: one panel per selected damped mode, undeformed chain
 * (muted) and the mode shape, in the x-z plane with equal scales, the title
 * giving f_n and zeta.  modes[] are indices into a->dmp.mode (NULL: every
 * oscillatory mode), nmodes of them (at most TL_FIG_MAX_PANELS).
 * nframes > 1 makes the animation (phi = 2 pi f / nframes).
 * model_name goes into the figure title.  Errors: RANGE, NOMEM.
 */
tl_status tl_linfig_modes(const tl_analysis *a, const char *model_name, const int *modes,
			  int nmodes, double scale, int nframes, tl_figure **out,
			  tl_error *err);

/* What the FRF figure shows. */
typedef struct tl_linfig_frf_opts {
	tl_excitation exc;     /* platform motion direction */
	tl_frf_grid grid;      /* Hz */
	const int *points;     /* point indices (tl_linear point[]) */
	int npoints;
	int phase;             /* 1: a phase panel beside each magnitude panel */
	int logx, logy;        /* log10 axes */
	const tl_targets *targets;  /* marker lines at their frequencies (may be NULL) */
} tl_linfig_frf_opts;

/*
 * FRF figure: apparent mass in the excitation direction, transmissibility
 * of each point in z and in x.  Errors: those of tl_frf_eval, RANGE, NOMEM,
 * UNDEFINED for a chain with a growing root (tl_analysis_steady).
 */
tl_status tl_linfig_frf(const tl_analysis *a, const char *model_name,
			const tl_linfig_frf_opts *o, tl_figure **out, tl_error *err);

#endif
