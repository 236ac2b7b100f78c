/*
 * frf.h - frequency response of the linearised chain to platform motion.
 *
 * For a harmonic platform acceleration a e^{i w t} in direction x or z the
 * joint rotations follow from (linear.h)
 *
 *     D(w) q = -b a,   D(w) = K - w^2 M + i w C,   so   q''/a = w^2 D^-1 b.
 *
 * Apparent mass (force the platform exerts on the body per unit platform
 * acceleration, static weight excluded):
 *     F_x / a = m_tot [exc = x] + bx^T q''/a,    F_z / a = m_tot [exc = z] + bz^T q''/a
 * so at w -> 0 the driving-point apparent mass tends to the total carried
 * mass (a check in make check).  Transmissibility of point P:
 *     a_Px / a = [exc = x] + GPx q''/a,  a_Pz / a = [exc = z] + GPz q''/a,
 *     pitch:  theta''_P / a = Gth q''/a   (rad/s^2 per m/s^2, i.e. rad/m),
 * where the pitch of a joint point is the rotation of the segment above it
 * and of a CG point that of its segment.
 */
#ifndef TL_FRF_H
#define TL_FRF_H

#include <complex.h>
#include "linear.h"
#include "modal.h"
#include "status.h"

typedef enum tl_excitation {
	TL_EXCITE_X,   /* fore-aft platform motion */
	TL_EXCITE_Z    /* vertical platform motion (Kitazaki's test) */
} tl_excitation;

/* "fore-aft" or "vertical", as the reports and figures name the motion. */
const char *tl_excitation_name(tl_excitation exc);

typedef struct tl_frf_value {
	double f;                              /* Hz */
	double complex mass_x, mass_z;         /* apparent mass F_x/a, F_z/a, kg */
	double complex tx[TL_MAX_POINTS];      /* a_Px / a */
	double complex tz[TL_MAX_POINTS];      /* a_Pz / a */
	double complex tth[TL_MAX_POINTS];     /* theta''_P / a, rad/m */
} tl_frf_value;

typedef struct tl_frf_work {
	double complex D[TL_MAX_DOF * TL_MAX_DOF];
	double complex q[TL_MAX_DOF];
	int ipiv[TL_MAX_DOF];
} tl_frf_work;

/* Frequency grid f0, f0 + df, ..., up to f1 (inclusive within df/1000). */
typedef struct tl_frf_grid {
	double f0, f1, df;  /* Hz */
} tl_frf_grid;

#define TL_FRF_DEFAULT_F0 0.5
#define TL_FRF_DEFAULT_F1 35.0
#define TL_FRF_DEFAULT_DF 0.05

/* Number of points of a grid; 0 if the grid is invalid (f0 <= 0, f1 < f0, df <= 0). */
int tl_frf_grid_count(const tl_frf_grid *g);

/* The i-th frequency of a grid. */
double tl_frf_grid_at(const tl_frf_grid *g, int i);

/*
 * Evaluate every channel at f_hz (> 0).  Errors: TL_ERR_SINGULAR when D(w)
 * is singular (an undamped resonance hit exactly).
 */
tl_status tl_frf_eval(const tl_linear *lin, tl_excitation exc, double f_hz, tl_frf_work *w,
		      tl_frf_value *out, tl_error *err);

/*
 * The same FRF by modal superposition of the damped (complex) modes, exact
 * when all 2n roots are kept: with state eigenvectors v_k = [x_k; lambda_k x_k]
 * of A (modal.h) and g = V^-1 [0; -M^-1 b] (solved once per recompute),
 *     q(w)/a = sum_k x_k g_k / (i w - lambda_k),     q''/a = -w^2 q/a.
 * Per frequency this costs 2n complex divisions and n x 2n products instead
 * of a complex LU, which is what lets the TUI redraw an FRF per keystroke.
 * When V is singular or ill-conditioned (a defective eigenvalue, e.g.
 * critical damping) `valid` is 0 and callers use tl_frf_eval instead.
 */
typedef struct tl_frf_modal {
	int n, nroots;
	tl_excitation exc;
	int valid;                                   /* 1: usable */
	double complex lambda[2 * TL_MAX_DOF];
	/* real and imaginary parts, laid out for the per-frequency loop */
	double lre[2 * TL_MAX_DOF], lim[2 * TL_MAX_DOF];
	double xgre[TL_MAX_DOF][2 * TL_MAX_DOF];     /* Re(x_k[r] g_k) */
	double xgim[TL_MAX_DOF][2 * TL_MAX_DOF];     /* Im(x_k[r] g_k) */
} tl_frf_modal;

/* Prepare the modal form from the damped modes of lin (tl_modal_damped). */
tl_status tl_frf_modal_prepare(const tl_linear *lin, const tl_damped *d, tl_excitation exc,
			       tl_frf_modal *fm, tl_error *err);

/* q''/a at f_hz for every degree of freedom (n values written to qdd). */
void tl_frf_modal_qdd(const tl_frf_modal *fm, double f_hz, double complex *qdd);

/* Every channel at f_hz from the modal form (same output as tl_frf_eval). */
void tl_frf_modal_eval(const tl_frf_modal *fm, const tl_linear *lin, double f_hz,
		       tl_frf_value *out);

/* One response channel of the FRF. */
typedef enum tl_frf_channel_kind {
	TL_CH_MASS_X,    /* apparent mass F_x/a, kg */
	TL_CH_MASS_Z,    /* apparent mass F_z/a, kg */
	TL_CH_POINT_X,   /* a_Px/a */
	TL_CH_POINT_Z,   /* a_Pz/a */
	TL_CH_PITCH      /* theta''_P/a, rad/m */
} tl_frf_channel_kind;

typedef struct tl_frf_channel {
	tl_frf_channel_kind kind;
	int point;       /* index into lin->point (POINT_* and PITCH) */
} tl_frf_channel;

/* A channel's complex value from q''/a (as computed by tl_frf_modal_qdd). */
double complex tl_frf_channel_from_qdd(const tl_linear *lin, tl_excitation exc,
				       const double complex *qdd, tl_frf_channel ch);

/* A channel's value from a full tl_frf_value. */
double complex tl_frf_channel_value(const tl_frf_value *v, tl_frf_channel ch);

/*
 * nch channels over a grid, out[c * npts + i] (npts = tl_frf_grid_count).
 * By modal residues when the modal form is valid (per channel c and root k
 * R_ck = G_c x_k g_k, so H_c(w) = direct_c + sum_k R_ck (-w^2)/(i w - lambda_k)),
 * else by a direct solve per frequency.  This is the call the plots and the
 * TUI make on every keystroke.  No allocation.
 */
tl_status tl_frf_sweep(const tl_linear *lin, const tl_damped *d, tl_excitation exc,
		       const tl_frf_grid *grid, const tl_frf_channel *ch, int nch,
		       double complex *out, tl_error *err);

/* A peak of an FRF magnitude and its half-power (-3 dB) damping estimate. */
typedef struct tl_peak {
	double f;          /* peak frequency, Hz (parabolic interpolation) */
	double mag;        /* peak magnitude */
	double f1, f2;     /* half-power frequencies, Hz (NAN when not reached) */
	double zeta;       /* (f2 - f1) / (2 f), NAN when a side is not reached */
} tl_peak;

/*
 * Local maxima of mag[0..npts-1] over frequencies f[] (ascending), largest
 * first up to maxpeaks, with half-power bandwidths: f1, f2 are where mag
 * falls to peak/sqrt(2) on either side before rising again (linear
 * interpolation).  Heavily damped or close modes often do not reach the
 * half-power level: then zeta is NAN, which is itself a lesson.
 * Only peaks that stand out count: a peak's prominence (its height above
 * the higher of the two lowest points between it and the nearest higher
 * sample on either side, or the end of the band) must be at least
 * TL_FRF_PEAK_PROMINENCE of the FRF's range (max - min of mag), and a
 * curve whose range is below TL_FRF_FLAT_REL of its largest value is flat
 * (rounding in the solve, not response): no peaks at all.
 * Returns the number of peaks stored (ascending in frequency).
 */
#define TL_FRF_PEAK_PROMINENCE 0.01
#define TL_FRF_FLAT_REL 1e-6
int tl_frf_peaks(const double *f, const double *mag, int npts, tl_peak *peaks, int maxpeaks);

#endif
