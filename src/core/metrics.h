/*
 * metrics.h - the rear-impact figures of a finished run: each channel
 * filtered with its SAE J211 class (cfc.h), then the whiplash criteria
 * (criteria.h) and the quantities the paper compares for the flexible and
 * the rigid torso.
 *
 * Channel classes (impact.h channel table; cfc.h): CFC 60 for the sled, T1
 * and head accelerations (those entering NIC and the T1 criterion), CFC 600
 * for the upper-neck loads (Nkm), contact forces and joint moments; the
 * kinematic channels (displacements, rotations, velocities) and energies of
 * the simulation are smooth and are not filtered.
 *
 * Definitions:
 *   T1 x-acceleration   t1_ax (T1 frame, an accelerometer on T1), CFC 60:
 *                       its peak and time, and the rise slope = mean slope
 *                       between 10 % and 90 % of the peak on the rising edge
 *                       (criteria.h TL_RISE_DEFINITION; the paper gives none);
 *                       the same of t1_ax_sled, T1's acceleration along the
 *                       sled's x axis: the paper's FE code (RADIOSS) reports
 *                       node accelerations in the global frame, so this is
 *                       the one its Fig. 14a most likely shows; beside
 *                       the 10-90 % slope, two other readings of the
 *                       paper's undefined "slope": the mean slope from 10 %
 *                       of the peak to the peak and the steepest 10 ms
 *                       before the peak (criteria.h; none when the peak
 *                       comes within the first 10 ms)
 *   C1-T1               C0 joint relative to T1 along sled x, + rearward
 *                       (the paper's definition, impact.h): maximum and its
 *                       time, velocity extremes; the same in the T1 frame
 *   head-torso rotation + retraction/flexion, - extension (the paper's
 *                       Fig. 15b): extremes and the pattern, i.e. the order
 *                       in which the curve first goes beyond
 *                       +-TL_METRICS_ROT_THRESHOLD
 *   NIC                 t1_ax and head_ax (own frames), CFC 60, up to
 *                       T-HRC(end)
 *   Nkm                 neck_fx, neck_my at CFC 600 (criteria.h signs)
 *   T-HRC               head-restraint force above TL_THRC_THRESHOLD
 *   rebound             head_vx (relative to the sled) after T-HRC(start)
 *   upper neck          neck_fx extremes, neck_fz largest tension
 *
 * Unfiltered (tl_metrics_compute_raw, `impact --raw`): the figures above
 * are defined on filtered channels where their channel has a class (the
 * accelerations: UN GTR 7 for NIC; the neck loads and the head-restraint
 * force of T-HRC, and so the rebound that starts at T-HRC), so without the
 * filters only the figures of unfiltered channels are computed - C1-T1,
 * rotations, T1 and backrest displacements, the energy closure - and they
 * equal tl_metrics_compute's; the others are NaN (tl_thrc.contact 0, no
 * rebound).
 *
 * A run whose T1 x-acceleration never rises to a positive peak, or starts
 * above 10 % of it, has no rise slope: TL_ERR_UNDEFINED, with the channel
 * and its largest value (a computed result, not bad input data).
 */
#ifndef TL_METRICS_H
#define TL_METRICS_H

#include "criteria.h"
#include "impact.h"
#include "status.h"

/* A head-torso rotation excursion counts when it passes this, deg. */
#define TL_METRICS_ROT_THRESHOLD 1.0

/*
 * Accelerations whose size stays below this (m/s^2, 1e-7 g) are round-off,
 * not a peak: a settled occupant under no pulse shows about 1e-12 m/s^2
 * (its force balance closes to about 1e-12 of its 760 N weight), a crash
 * pulse peaks near 1e2 m/s^2.  A rise slope needs a peak above it.
 */
#define TL_METRICS_ACCEL_ROUNDOFF 1e-6

/*
 * Nor is a T1 "peak" below this share of the pulse's largest acceleration
 * (the sled channel's |max|): a pulse that pushes the seat rearward leaves
 * the torso off the backrest, and what its T1 channel shows, 4e-3 m/s^2
 * against a 98 m/s^2 pulse, is the filter's ringing, not a response; a rear
 * impact's T1 peaks near the sled's (0.5 to 1.5 times it).  Unless that
 * largest value is the run's last sample: a run shorter than the rise.
 */
#define TL_METRICS_RISE_SHARE 0.01

typedef enum tl_rot_pattern {
	TL_ROT_NONE,                   /* never beyond the threshold */
	TL_ROT_RETRACTION_ONLY,        /* positive only */
	TL_ROT_EXTENSION_ONLY,         /* negative only */
	TL_ROT_RETRACTION_EXTENSION,   /* positive first, then negative */
	TL_ROT_EXTENSION_RETRACTION    /* negative first, then positive */
} tl_rot_pattern;

/* "retraction only", "extension then retraction", ... */
const char *tl_rot_pattern_name(tl_rot_pattern p);

typedef struct tl_impact_metrics {
	tl_rise t1_rise;               /* t1_ax peak (m/s^2), its time, slope (m/s^3) */
	tl_rise t1_sled_rise;          /* the same of t1_ax_sled (global x, as FE output) */
	double t1_az_max;              /* m/s^2 */
	double c1t1_dx_max, c1t1_dx_t; /* m, s */
	double c1t1_vx_max, c1t1_vx_t; /* m/s, s (rearward +) */
	double c1t1_vx_min;            /* m/s */
	double c1t1_sled_dx_max, c1t1_sled_dx_t;   /* the same along sled x, m, s */
	double c1t1_sled_vx_max, c1t1_sled_vx_t;   /* m/s, s (rearward +) */
	double c1t1_sled_vx_min;       /* m/s */
	double rot_max, rot_max_t;     /* head-torso rotation, deg, s */
	double rot_max_loading;        /* its max up to T-HRC end, deg (NaN: no contact) */
	double rot_min, rot_min_t;
	tl_rot_pattern rot_pattern;
	double rot_first_t;            /* time of the first excursion, s */
	double torso_rot_max;          /* upper torso rotation rearward, deg */
	double head_rot_max;           /* head rotation rearward, deg */
	tl_thrc thrc;
	tl_nic nic;
	tl_nkm nkm;
	int have_rebound;
	tl_rebound rebound;
	double neck_fx_max, neck_fx_min;   /* N */
	double neck_fz_max;            /* N, largest tension */
	double neck_my_max, neck_my_min;   /* N m */
	double backrest_rot_max;       /* deg */
	double t1_dx_min;              /* T1 rearward displacement in the sled frame, m (< 0) */
	double t1_dz_max;              /* T1 rise (ramping), m */
	double energy_error;           /* closure error / energy scale */
	int filtered;                  /* 1: tl_metrics_compute; 0: tl_metrics_compute_raw */
} tl_impact_metrics;

/*
 * Filter every channel of the run with its class into out (same layout as
 * tl_impact_data: nsamples x nchannels); channels without a class are
 * copied.  Fails with TL_ERR_RANGE when the output rate is below what a
 * class needs (10 x CFC) or the run has fewer than 2 samples.
 */
tl_status tl_metrics_filter(const tl_impact *w, double *out, tl_error *err);

/*
 * The metrics of a finished run.  Only the channels the figures read are
 * filtered, one column at a time, with the same arithmetic as
 * tl_metrics_filter (so the figures equal those of the filtered table
 * bit for bit); it allocates two columns and the filter's workspace and
 * frees them.  The classes of every channel are checked first, as
 * tl_metrics_filter does.  Errors from filtering or the criteria pass up.
 */
tl_status tl_metrics_compute(const tl_impact *w, tl_impact_metrics *m, tl_error *err);

/*
 * The figures of the unfiltered channels only (above): no filter runs, so
 * any output rate will do.  The figures of filtered channels are NaN.
 */
tl_status tl_metrics_compute_raw(const tl_impact *w, tl_impact_metrics *m, tl_error *err);

/*
 * A figure rounded to what the integration resolves: v (in any unit) to the
 * decade of res, the absolute tolerance the integrator held that state to
 * in the same unit (impact.h: tol x TL_IMPACT_ATOL_POS for a displacement
 * or an angle, tol x TL_IMPACT_ATOL_VEL for a velocity), and 0 - never -0 -
 * when |v| < res: the digits below the tolerance are noise.  With the
 * default tol 1e-5: 0.01 mm, 1e-4 deg (1e-5 rad = 5.7e-4 deg), 0.001 m/s.
 * res <= 0 or not finite: v unchanged (-0 still made 0).  NaN stays NaN.
 */
double tl_metric_resolved(double v, double res);

/*
 * The figures of a run as one table: name (the CSV's), unit, a label of at
 * most TL_METRIC_LABEL_MAX columns for the reports, the getter (NaN when
 * the run has no such figure: no head-restraint contact, no rebound, a
 * filtered figure of a --raw run) and whether `compare` gives rigid vs
 * flexible in per cent.  `impact --metrics`, `compare --csv` and `sweep`
 * print these rows in this order, so their columns cannot disagree.
 */
#define TL_METRIC_LABEL_MAX 52

/*
 * Rigid against flexible torso, in per cent of the flexible value:
 * (rigid - flexible) / flexible x 100.  For two negative values (a minimum)
 * that is the change of their size (-1.42 against -1.24 is +15 %).  NaN
 * when the two have opposite signs, when either is not finite, or when the
 * flexible value is (near) zero beside the rigid one, below
 * TL_METRIC_PERCENT_FLOOR of it: a percentage of nothing says nothing.
 * The one rule for every face (compare, the application's impact screen).
 */
#define TL_METRIC_PERCENT_FLOOR 1e-3
double tl_metric_percent(double flexible, double rigid);

/* The rule in words, for the reports' headers. */
#define TL_METRIC_PERCENT_DEFINITION                                                   \
	"rigid/flex = (rigid - flexible) / flexible, for two values of one sign (of a "  \
	"minimum: the change of its size)"

/*
 * What a row is, for the resolution the reports round it to
 * (tl_metric_resolved): a displacement in mm, an angle in deg, a velocity
 * in m/s, a time (of the extreme above it, or of T-HRC: the reports mark
 * one that is the run's last sample), or a figure kept as computed.
 */
typedef enum tl_metric_kind {
	TL_METRIC_PLAIN, TL_METRIC_MM, TL_METRIC_DEG, TL_METRIC_M_S, TL_METRIC_TIME
} tl_metric_kind;

typedef struct tl_metric_def {
	const char *name, *unit, *label;
	double (*get)(const tl_impact_metrics *m);
	int percent;
	tl_metric_kind kind;
} tl_metric_def;

extern const tl_metric_def tl_metric_defs[];
extern const size_t tl_metric_ndefs;

#endif
