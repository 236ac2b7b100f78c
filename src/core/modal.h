/*
 * modal.h - undamped and damped modes of the linearised chain (linear.h).
 *
 * Undamped:  K phi = omega^2 M phi, the symmetric-definite generalised
 *            problem (LAPACK dsygv, itype 1).  Modes are mass-normalised,
 *            phi^T M phi = I, and sorted by omega^2 ascending.  A negative
 *            omega^2 is a divergence (buckling) mode: reported, not dropped.
 *
 * Damped:    (lambda^2 M + lambda C + K) x = 0 through the 2n first-order
 *            form  z' = A z,  A = [0 I; -M^-1 K  -M^-1 C]  (LAPACK dgeev).
 *            For each root: natural frequency f_n = |lambda|/2 pi, damping
 *            ratio zeta = -Re(lambda)/|lambda|, damped frequency
 *            f_d = |Im(lambda)|/2 pi.  A complex pair is one oscillatory
 *            mode (the root with Im > 0 is kept); real roots are reported one
 *            by one as overdamped (or unstable when positive).  Joint dashpots
 *            make C non-proportional, so the shapes x are complex: they are
 *            scaled so the largest |x_j| is 1 and that component is real.
 *
 * Sensitivities (first-order perturbation, Lancaster 1966; Adhikari 1999):
 *   undamped  d(omega^2)/dp = phi^T (dK/dp - omega^2 dM/dp) phi
 *   damped    dlambda/dp   = -x^T (lambda^2 dM/dp + lambda dC/dp + dK/dp) x
 *                             / x^T (2 lambda M + C) x
 *   (M, C, K symmetric, so the left eigenvector is x itself, unconjugated.)
 *
 * Workspaces are fixed-size arrays inside tl_modal_work: no allocation.
 */
#ifndef TL_MODAL_H
#define TL_MODAL_H

#include <complex.h>
#include "linear.h"
#include "status.h"

#define TL_MAX_ROOTS (2 * TL_MAX_DOF)

typedef struct tl_undamped {
	int n;
	double omega2[TL_MAX_DOF];            /* rad^2/s^2, ascending */
	double f[TL_MAX_DOF];                 /* Hz; sqrt(omega2)/2pi, or -sqrt(-omega2)/2pi */
	double phi[TL_MAX_DOF * TL_MAX_DOF];  /* column r = mode r, phi^T M phi = I */
} tl_undamped;

typedef enum tl_root_kind {
	TL_ROOT_OSCILLATORY,   /* stable complex pair */
	TL_ROOT_OVERDAMPED,    /* real, negative */
	TL_ROOT_ZERO,          /* |lambda| negligible: a mechanism (no stiffness) */
	TL_ROOT_UNSTABLE       /* Re(lambda) > 0: flutter (complex) or divergence (real) */
} tl_root_kind;

typedef struct tl_damped_mode {
	tl_root_kind kind;
	double complex lambda;                /* 1/s */
	double fn;                            /* |lambda|/2pi, Hz */
	double zeta;                          /* -Re lambda/|lambda| */
	double fd;                            /* |Im lambda|/2pi, Hz */
	int complex_pair;                     /* 1: the conjugate root is implied */
	double complex x[TL_MAX_DOF];         /* joint rotations, max |x_j| = 1 and real */
} tl_damped_mode;

typedef struct tl_damped {
	int n;                                /* degrees of freedom */
	int nmodes;                           /* entries in mode[] (pairs count once) */
	tl_damped_mode mode[TL_MAX_ROOTS];    /* sorted by |lambda| ascending */
} tl_damped;

typedef struct tl_modal_work {
	double A[TL_MAX_ROOTS * TL_MAX_ROOTS];
	double VR[TL_MAX_ROOTS * TL_MAX_ROOTS];
	double wr[TL_MAX_ROOTS], wi[TL_MAX_ROOTS];
	double L[TL_MAX_DOF * TL_MAX_DOF];
	double B[TL_MAX_DOF * 2 * TL_MAX_DOF];
	double Ka[TL_MAX_DOF * TL_MAX_DOF], Ma[TL_MAX_DOF * TL_MAX_DOF];
	double work[64 * TL_MAX_ROOTS];
} tl_modal_work;

/* Undamped modes.  Errors: TL_ERR_NOT_PD (M), TL_ERR_LAPACK. */
tl_status tl_modal_undamped(const tl_linear *lin, tl_modal_work *w, tl_undamped *out,
			    tl_error *err);

/* Damped modes.  Errors: TL_ERR_NOT_PD (M), TL_ERR_LAPACK. */
tl_status tl_modal_damped(const tl_linear *lin, tl_modal_work *w, tl_damped *out,
			  tl_error *err);

/* Number of oscillatory (stable complex) modes in d. */
int tl_damped_count_oscillatory(const tl_damped *d);

/*
 * The number every face gives damped mode i when it is oscillatory: 1 for
 * the lowest oscillatory mode, 2 for the next ... (the mode column of
 * `torsolab modes --csv`, the TUI's mode table, plot --mode); 0 when mode i
 * is not oscillatory (overdamped, zero or unstable roots are not numbered).
 */
int tl_damped_oscillatory_number(const tl_damped *d, int i);

/*
 * The unstable root whose decaying partner real root i is, or -1.  A
 * buckling mode is a pair of real roots, not one: for a single joint,
 * J lambda^2 + c lambda + (k - m g h) = 0 with k < m g h has
 * lambda = (-c +- sqrt(c^2 + 4 J (m g h - k))) / 2J, one root growing and
 * one decaying, of the same shape (and with c = 0 the mirror images
 * +-sqrt((m g h - k)/J)).  So a negative real root is that pair's decaying
 * root, not an overdamped vibration, when an unstable real root has its
 * shape: MAC >= TL_PARTNER_MAC.
 */
#define TL_PARTNER_MAC 0.9
int tl_damped_partner(const tl_damped *d, int i);

/* A short word for a root kind: "oscillatory", "overdamped", "zero", "unstable". */
const char *tl_root_kind_name(tl_root_kind kind);

/*
 * Modal assurance criterion |a^H b|^2 / ((a^H a)(b^H b)) of two shapes of
 * length n (1: same shape up to a complex factor, 0: orthogonal).
 */
double tl_mac(const double complex *a, const double complex *b, int n);

/* The same for a real shape b (an undamped mode column). */
double tl_mac_real(const double complex *a, const double *b, int n);

/*
 * For each damped mode i, the undamped mode best matching its shape
 * (greatest MAC, each undamped mode used at most once, pairs taken greedily
 * from the highest MAC down).  match[i] = r or -1; mac[i] its MAC (may be NULL).
 */
void tl_modal_match(const tl_damped *d, const tl_undamped *u, int *match, double *mac);

/*
 * Point displacement of a shape: for point p, the complex x, z displacement
 * (m per rad of the shape's unit) and segment rotation.
 */
void tl_shape_point(const tl_linear *lin, const double complex *x, int p, double complex *dx,
		    double complex *dz, double complex *dth);

/* What a sensitivity is taken with respect to. */
typedef enum tl_sens_param {
	TL_SENS_STIFFNESS,   /* k of the joint of segment s, per N m/rad */
	TL_SENS_DAMPING,     /* c of the joint of segment s, per N m s/rad */
	TL_SENS_MASS,        /* m of segment s, per kg (geometry fixed) */
	TL_SENS_INERTIA      /* J of segment s, per kg m^2 */
} tl_sens_param;

/*
 * d f_r / d p for every undamped mode r (Hz per unit of p); a locked joint's
 * k gives 0.  Damping does not enter the undamped problem (gives 0).  For a
 * buckling mode (f_r = -sqrt(-omega^2)/2pi) it is the derivative of that
 * signed f_r, so a stiffer spring gives df > 0 for every mode.
 */
void tl_sens_undamped(const tl_linear *lin, const tl_undamped *u, tl_sens_param what, int s,
		      double *dfdp);

/*
 * d lambda / d p for every damped mode, then d f_n/dp (Hz per unit) and
 * d zeta/dp (per unit); any output pointer may be NULL.
 */
void tl_sens_damped(const tl_linear *lin, const tl_damped *d, tl_sens_param what, int s,
		    double complex *dlambda, double *dfn, double *dzeta);

/*
 * Scale-free residual of an undamped eigenpair:
 * ||K phi - w2 M phi|| / ((||K|| + |w2| ||M||) ||phi||), Frobenius/2-norms.
 * 0 when the pair is exact, as for a mechanism (K = 0, w2 = 0), where the
 * quotient would be 0/0.
 */
double tl_undamped_residual(const tl_linear *lin, const tl_undamped *u, int r);

/*
 * The same for a damped root: ||(l^2 M + l C + K) x|| / ((|l|^2||M||+|l|||C||+||K||)||x||),
 * 0 when the pair is exact (a zero root on K = C = 0).
 */
double tl_damped_residual(const tl_linear *lin, const tl_damped_mode *mode);

#endif
