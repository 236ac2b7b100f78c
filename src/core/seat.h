/*
 * seat.h - the lumped car seat of the rear impact: its data file and the
 * foam contact law.
 *
 * The seat (the paper's "Car seat model"; doc/design.md, "The rear impact")
 * is lumped in the sagittal plane, in the sled frame (x forward, z up, origin
 * at the seat's H-point, angles from vertical, + = top rearward):
 *
 *   seat base + cushion   rigid to the sled; the cushion is a foam layer on
 *                         a base suspension (the paper's 1.5 mm shell)
 *   backrest              one rigid body (rigid upper frame, suspension,
 *                         foam, cover, head restraint on rigid sockets)
 *                         turning about the recliner pivot.  The recliner
 *                         spring k_r and the deformable seat frame k_f act in
 *                         series through a massless rigid base frame:
 *                         k = (1/k_r + 1/k_f)^-1; the rotation splits as
 *                         phi_r = k phi / k_r, phi_f = k phi / k_f.
 *                         (frame_model = lumped, the default.)
 *   backrest, two bodies  frame_model = two_body: the paper's frame in two
 *                         bodies.  The rigid base frame (the zones below
 *                         base_frame_top) turns by phi about the pivot on
 *                         the recliner spring k_r (and dashpot c_r); the
 *                         upper frame (the zones above it, the head
 *                         restraint) is hinged to it at s = base_frame_top
 *                         on the frame line and turns by psi relative to it
 *                         on the deformable seat frame's spring k_f and
 *                         dashpot c_f.  Mass: the upper frame's mass, CG
 *                         and inertia are given (upper_*); the base frame
 *                         has the rest of the backrest's (mass - upper_mass,
 *                         first and second moments by subtraction, all about
 *                         the pivot at rest).
 *   backrest foam         zones along the backrest (lower, middle, upper),
 *                         each a Winkler layer (modulus E, thickness t,
 *                         contact width) on the suspension (a Winkler
 *                         support of stiffness per area k_s'', in series)
 *   head restraint        foam pad on the backrest, loaded by the back of the
 *                         head (a sphere of radius R indenting a layer),
 *                         `backset` behind the placed or the settled head
 *                         (backset_posture, below)
 *
 * Foam law (Winkler column, nu = 0 as in the paper, so uniaxial strain):
 *     sigma(eps) = E eps / (1 - eps/eps_m)                          (1)
 * linear (modulus E) at small strain, stiffening as the foam densifies
 * towards the lock-up strain eps_m.  Strain energy density
 *     W(eps) = E eps_m^2 [ -ln(1 - x) - x ],  x = eps/eps_m          (2)
 * Beyond x_c = TL_FOAM_CAP (95 % of lock-up) the stress goes on along its
 * tangent, sigma = sigma_c + E_t (eps - eps_c), E_t = E/(1 - x_c)^2 = 400 E,
 * and W and (5) by integrating that: the foam compacted on its backing is a
 * stiff but finite layer.  (The asymptote itself would make the force
 * infinite wherever a point enters a rigidly backed zone already compressed
 * further than that zone's lock-up - sliding down from a zone on the
 * suspension, say, or a soft head-restraint foam within its range: the
 * run could not go on.)
 * A column of area A, thickness t on a support of stiffness K (N/m) in
 * series, compressed in total by delta: equal force in foam and support,
 * delta = t eps + F/K, which with (1) is the quadratic
 *     F^2/(K eps_m) + F (t + E A/K - delta/eps_m) - delta E A = 0     (3)
 * solved in closed form; potential energy U = A t W(eps) + F^2/(2K).
 * A sphere of radius R pressed delta into a layer on a rigid backing, each
 * column strained (delta - r^2/2R)/t:
 *     F = 2 pi R t W(delta/t),                                      (4)
 *     U = 2 pi R t^2 E eps_m^3 [ (1-x) ln(1-x) + x - x^2/2 ]          (5)
 * (for eps_m -> infinity F = pi E R delta^2/t, the linear layer).
 * Damping (Hunt & Crossley 1975 form) F = F_el (1 + alpha delta'), clipped at
 * 0 so the foam never pulls.  Friction is Coulomb's, regularised over a
 * presliding displacement z0 rather than a velocity (Dahl 1968, exponent 1):
 *     F_t = -mu N w,   w' = (v_t - |v_t| w) / z0                       (6)
 * so |w| <= 1, F_t -> -mu N sign(v_t) in sliding, and at rest w' = 0: the
 * contact holds any tangential load up to mu N (stiction).  A velocity
 * regularisation -mu N v/sqrt(v^2 + v_eps^2) cannot hold the seated
 * occupant at rest (it creeps), which would make the settled state drift.
 * The presliding z0 is the shear of the foam under the cover before it slips
 * (seat file).  Sources of every value: the seat
 * file (data/seats/paper-seat.ini) and torsolab-model(5).
 */
#ifndef TL_SEAT_H
#define TL_SEAT_H

#include "ini.h"
#include "model.h"
#include "params.h"
#include "status.h"

#define TL_SEAT_MAX_ZONES 8

/* A foam layer: Winkler law (1) on an optional series support. */
typedef struct tl_foam {
	double E;          /* Young's modulus at small strain, Pa */
	double t;          /* undeformed thickness, m */
	double lockup;     /* lock-up (full densification) strain eps_m, 0..1 */
	double width;      /* contact width across the seat, m */
	double support;    /* support stiffness per contact area, N/m^3 (0: rigid) */
} tl_foam;

/* [backrest] frame_model (seat.h above) */
typedef enum tl_frame_model {
	TL_FRAME_LUMPED = 0,       /* one rigid backrest on k_r, k_f in series */
	TL_FRAME_TWO_BODY = 1      /* base frame on k_r, upper frame hinged on k_f */
} tl_frame_model;

#define TL_FRAME_MODEL_MAX 16

/*
 * [head_restraint] backset_posture: the posture of the occupant the
 * backset is measured on.  placed (the default): the pad is put `backset`
 * behind the head of the placed posture, before settling, so the gap at
 * t = 0 is what settling leaves (85 mm flexible, 93 mm rigid for the
 * default torso and seat's 63 mm: the head sinks and comes forward).
 * settled: the pad is put after settling (the head restraint out of the
 * settling), `backset` behind the settled head in the settled backrest, so
 * every torso starts the pulse with the same measured gap -- a backset
 * measured on a seated occupant, as the data behind the value were, and
 * the paper's positioning "to have an ideal contact at the beginning of
 * impact" (its "Human body-seat coupling").
 */
typedef enum tl_backset_posture {
	TL_BACKSET_PLACED = 0,
	TL_BACKSET_SETTLED = 1
} tl_backset_posture;

typedef struct tl_seat_zone {
	char name[TL_NAME_MAX];
	double s_min, s_max;   /* extent along the backrest from the pivot, m */
	tl_foam foam;
	int line;
} tl_seat_zone;

typedef struct tl_seat {
	char name[TL_TITLE_MAX];
	/* geometry, relative to the H-point (sled frame at placement) */
	double pivot_x, pivot_z;    /* recliner pivot, m */
	double back_angle;          /* backrest (torso line) angle from vertical, rad */
	double cushion_angle;       /* cushion surface angle above horizontal, rad, + nose up */
	/* backrest frame */
	double recliner_k;          /* recliner spring, N m/rad */
	double frame_k;             /* deformable seat frame, N m/rad */
	double frame_c;             /* frame damping, N m s/rad */
	double back_mass;           /* moving backrest mass, kg */
	double back_cg;             /* its CG along the backrest from the pivot, m */
	double back_inertia;        /* about the pivot, kg m^2 */
	/* frame_model = two_body (unused when lumped) */
	char frame_model_name[TL_FRAME_MODEL_MAX];   /* as written; "" = lumped */
	int frame_model;            /* tl_frame_model */
	int frame_model_line;       /* line of the key (0: absent) */
	double base_top;            /* hinge of the upper frame, m along the backrest from the pivot */
	double recliner_c;          /* recliner dashpot, N m s/rad */
	double upper_mass;          /* upper frame (with the head restraint), kg */
	double upper_cg;            /* its CG along the backrest from the pivot, m */
	double upper_inertia;       /* its inertia about the pivot, kg m^2 */
	/* backrest foam zones, bottom to top */
	int nzones;
	tl_seat_zone zone[TL_SEAT_MAX_ZONES];
	/* cushion */
	tl_foam cushion;
	/* head restraint */
	double hr_height;           /* top of the pad above the H-point along the torso line, m */
	double hr_backset;          /* horizontal gap head - pad, m, on the posture below */
	char hr_posture_name[TL_FRAME_MODEL_MAX];   /* backset_posture as written; "" = placed */
	int hr_posture;             /* tl_backset_posture */
	int hr_posture_line;        /* line of the key (0: absent) */
	double hr_pad;              /* pad face length below its top, m */
	double hr_angle;            /* pad face angle from vertical, rad */
	tl_foam hr_foam;            /* width unused (sphere law) */
	int hr_height_line;         /* line of its height key in the file (0: not from a file) */
	int hr_backset_line;        /* line of its backset key (0: not from a file) */
	/* contact */
	double mu;                  /* Coulomb friction coefficient, occupant-cover */
	double z0;                  /* friction presliding displacement, m (6) */
	double alpha;               /* Hunt-Crossley damping, s/m */
	char path[TL_PATH_MAX];
} tl_seat;

/* Parameter tables of the seat file's sections (torsolab-model(5)). */
extern const tl_param tl_seat_params[];
extern const size_t tl_seat_nparams;
extern const tl_param tl_backrest_params[];
extern const size_t tl_backrest_nparams;
extern const tl_param tl_zone_params[];
extern const size_t tl_zone_nparams;
extern const tl_param tl_cushion_params[];
extern const size_t tl_cushion_nparams;
extern const tl_param tl_head_restraint_params[];
extern const size_t tl_head_restraint_nparams;
extern const tl_param tl_contact_params[];
extern const size_t tl_contact_nparams;

/*
 * The sections of a seat file and their parameter tables, in file order:
 * [seat], [backrest], [cushion], [head_restraint], [contact], then one row
 * for every [zone NAME] (type NULL).  The one list of them: the reader, the
 * writer, the ranges, the lessons and the application's seat editor walk
 * it, so a new section is one row here and its table.
 */
typedef struct tl_seat_section {
	const char *type;          /* section type; NULL: the zones */
	const tl_param *table;
	const size_t *n;
} tl_seat_section;

extern const tl_seat_section tl_seat_sections[];
extern const size_t tl_seat_nsections;   /* rows, the zone row included */
#define TL_SEAT_NFIXED 5                 /* the rows before the zones' */

/* The default seat's file name under seats/. */
#define TL_DEFAULT_SEAT "paper-seat.ini"

/*
 * Read a seat file: [seat], [backrest], [zone NAME] (1 to TL_SEAT_MAX_ZONES,
 * bottom to top, not overlapping), [cushion], [head_restraint], [contact].
 * Errors "FILE:LINE: what" (TL_ERR_INVALID, TL_ERR_SYNTAX, TL_ERR_IO).
 */
tl_status tl_seat_read(const char *path, tl_seat *s, tl_error *err);
tl_status tl_seat_from_ini(const tl_ini *doc, tl_seat *s, tl_error *err);

/* Check a seat edited in memory (bounds, zone order). */
tl_status tl_seat_validate(const tl_seat *s, tl_error *err);

/*
 * The two_body frame's split (seat.h above): zone i is on the upper frame
 * (1) or the base frame (0); the base frame's mass, CG (from the pivot) and
 * inertia about the pivot, by subtraction from the backrest's.
 */
int tl_seat_zone_upper(const tl_seat *s, int i);
void tl_seat_base_frame(const tl_seat *s, double *m, double *cg, double *inertia);

/* Series recliner + frame stiffness k = (1/k_r + 1/k_f)^-1, N m/rad. */
double tl_seat_back_stiffness(const tl_seat *s);

/* ---- foam law ------------------------------------------------------ */

/* Below TL_FOAM_CAP of lock-up the law (1); beyond it its tangent (see above). */
#define TL_FOAM_CAP 0.95

/* Stress (1), Pa, at strain eps >= 0 (its continuation beyond the cap). */
double tl_foam_stress(const tl_foam *f, double eps);

/* Strain energy density (2), J/m^3. */
double tl_foam_energy_density(const tl_foam *f, double eps);

/*
 * Column of area A (m^2) compressed delta (m, total of foam and support):
 * elastic force (3) in N, returned (beyond the cap: the continuation in
 * series with the support, linear); *U (J) gets the stored energy, *eps the
 * foam strain (either may be NULL).  delta <= 0 gives 0.  Always finite.
 */
double tl_foam_column(const tl_foam *f, double A, double delta, double *U, double *eps);

/*
 * The same column with what does not depend on delta worked out once (its
 * divisions of the seat's values), for a caller that evaluates one column
 * many times (the impact: every contact point in every evaluation):
 * tl_foam_column_at gives tl_foam_column's values bit for bit, which is
 * tl_foam_column_prepare and tl_foam_column_at in one.  f must outlive c.
 */
typedef struct tl_foam_col {
	const tl_foam *f;
	double A, a, K, Ek, thr;   /* area; E A; support A; E/support; where (3) ends */
} tl_foam_col;
void tl_foam_column_prepare(const tl_foam *f, double A, tl_foam_col *c);
double tl_foam_column_at(const tl_foam_col *c, double delta, double *U, double *eps);

/* Sphere of radius R (m) pressed delta (m) into the layer: force (4), *U (5). */
double tl_foam_sphere(const tl_foam *f, double R, double delta, double *U);

#endif
