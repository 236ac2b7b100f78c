/*
 * impact_out.c - the output channels of the rear impact (impact.h): the one
 * table of channels (IMPACT_CHANNELS below: name, unit, CFC class, relative
 * to t = 0, help; the enum of their indices is generated from it), the
 * families that follow them (one a seat zone, body, stick-figure point or
 * joint), and the channels of one sample.
 *
 * A sample: from the state and q'' the accelerations of every body by the
 * kinematic recursion (relative to the sled; inertial = relative + a_sled
 * x); the T1, head and C1-T1 channels in both frames (impact.h: "Channels
 * and the paper"); the upper-neck and joint loads by Newton-Euler on the
 * part above a joint once q'' is known: F_j = sum (m a_G - F_ext), M_j =
 * sum (J alpha + (G - J_j) x m a_G) - sum (moments of F_ext about J_j); the
 * stick figure's points; the energy account (the closure error T + V + D -
 * W - (T + V)(0)).  Units SI except angles, in degrees.
 */
#include "config.h"
#include "impact_int.h"
#include "cfc.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* SAE J211 classes (cfc.h): accelerations as for NIC and the T1 criterion;
 * neck loads at CFC 600, and contact forces and joint moments with them [E] */
#define CFC_ACCEL TL_CFC_T1_ACCEL
#define CFC_LOAD TL_CFC_NECK_LOAD

/*
 * The fixed channels, in output order: X(ID, name, unit, CFC class,
 * relative, help).  relative = 1: written as the change from the t = 0
 * value (displacements, rotations, the energy error).  A new channel is one
 * row here and its value in sample().
 */
#define IMPACT_CHANNELS(X) \
	X(TIME, "time", "s", 0, 0, \
	  "time from pulse onset") \
	X(SLED_AX, "sled_ax", "m/s^2", CFC_ACCEL, 0, \
	  "sled acceleration, forward +") \
	X(T1_AX, "t1_ax", "m/s^2", CFC_ACCEL, 0, \
	  "T1 acceleration along the upper torso's anterior axis (accelerometer)") \
	X(T1_AZ, "t1_az", "m/s^2", CFC_ACCEL, 0, \
	  "T1 acceleration along the upper torso's axis, + up the spine") \
	X(T1_AX_SLED, "t1_ax_sled", "m/s^2", CFC_ACCEL, 0, \
	  "T1 inertial acceleration, sled x") \
	X(T1_AZ_SLED, "t1_az_sled", "m/s^2", CFC_ACCEL, 0, \
	  "T1 inertial acceleration, sled z") \
	X(HEAD_AX, "head_ax", "m/s^2", CFC_ACCEL, 0, \
	  "head CG acceleration, head anterior axis") \
	X(HEAD_AZ, "head_az", "m/s^2", CFC_ACCEL, 0, \
	  "head CG acceleration, head axis (up)") \
	X(HEAD_AX_SLED, "head_ax_sled", "m/s^2", CFC_ACCEL, 0, \
	  "head CG inertial acceleration, sled x") \
	X(HEAD_AZ_SLED, "head_az_sled", "m/s^2", CFC_ACCEL, 0, \
	  "head CG inertial acceleration, sled z") \
	X(T1_DX, "t1_x", "m", 0, 1, \
	  "T1 displacement in the sled frame, x (from t = 0)") \
	X(T1_DZ, "t1_z", "m", 0, 1, \
	  "T1 displacement in the sled frame, z (from t = 0)") \
	X(HEAD_DX, "head_x", "m", 0, 1, \
	  "head CG displacement in the sled frame, x") \
	X(HEAD_DZ, "head_z", "m", 0, 1, \
	  "head CG displacement in the sled frame, z") \
	X(HEAD_VX, "head_vx", "m/s", 0, 0, \
	  "head CG velocity relative to the sled, x (+ forward)") \
	X(PELVIS_DX, "pelvis_x", "m", 0, 1, \
	  "H-point displacement in the sled frame, x") \
	X(PELVIS_DZ, "pelvis_z", "m", 0, 1, \
	  "H-point displacement in the sled frame, z") \
	X(C1T1_DX, "c1_t1_dx", "m", 0, 1, \
	  "C1 (C0 joint) - T1 displacement in the T1 frame, + head rearward (retraction)") \
	X(C1T1_DZ, "c1_t1_dz", "m", 0, 1, \
	  "C1 - T1 displacement in the T1 frame, + up") \
	X(C1T1_VX, "c1_t1_vx", "m/s", 0, 0, \
	  "C1 - T1 velocity in the T1 frame, + rearward") \
	X(C1T1_DX_SLED, "c1_t1_dx_sled", "m", 0, 1, \
	  "C1 (C0 joint) - T1 displacement along sled x, + head rearward (paper's Fig. 15a)") \
	X(C1T1_DZ_SLED, "c1_t1_dz_sled", "m", 0, 1, \
	  "C1 - T1 displacement along sled z, + up") \
	X(C1T1_VX_SLED, "c1_t1_vx_sled", "m/s", 0, 0, \
	  "C1 - T1 velocity along sled x, + rearward (paper's Fig. 15c)") \
	X(HEAD_TORSO, "head_torso_rotation", "deg", 0, 1, \
	  "head rotation relative to the upper torso, + retraction/flexion, - extension") \
	X(HEAD_ROT, "head_rot", "deg", 0, 1, \
	  "head rotation in the sled frame, + rearward") \
	X(TORSO_ROT, "torso_rot", "deg", 0, 1, \
	  "upper torso rotation in the sled frame, + rearward") \
	X(PELVIS_ROT, "pelvis_rot", "deg", 0, 1, \
	  "pelvis rotation in the sled frame, + rearward") \
	X(BACK_ROT, "backrest_rot", "deg", 0, 1, \
	  "backrest rotation from t = 0, + rearward") \
	X(RECLINER_ROT, "recliner_rot", "deg", 0, 1, \
	  "recliner spring share of the backrest rotation") \
	X(FRAME_ROT, "frame_rot", "deg", 0, 1, \
	  "seat-frame share of the backrest rotation") \
	X(BACK_M, "backrest_moment", "N m", CFC_LOAD, 0, \
	  "moment of the recliner/frame spring and dashpot on the backrest") \
	X(F_HR, "f_head_restraint", "N", CFC_LOAD, 0, \
	  "head-restraint normal force") \
	X(F_CUSHION, "f_cushion", "N", CFC_LOAD, 0, \
	  "cushion normal force (sum)") \
	X(NECK_FX, "neck_fx", "N", CFC_LOAD, 0, \
	  "upper neck (C0) force on the head, head anterior axis (+ neck pushes forward)") \
	X(NECK_FZ, "neck_fz", "N", CFC_LOAD, 0, \
	  "upper neck (C0) axial force, + tension") \
	X(NECK_MY, "neck_my", "N m", CFC_LOAD, 0, \
	  "upper neck (C0) moment on the head, + flexion (resisting flexion)") \
	X(E_KIN, "e_kinetic", "J", 0, 0, \
	  "kinetic energy (sled frame)") \
	X(E_EL, "e_elastic", "J", 0, 0, \
	  "elastic energy: joints, backrest, foam, suspension") \
	X(E_GRAV, "e_gravity", "J", 0, 0, \
	  "gravitational potential energy") \
	X(E_DISS, "e_dissipated", "J", 0, 0, \
	  "work of dashpots, foam damping and friction") \
	X(W_PULSE, "w_pulse", "J", 0, 0, \
	  "work of the pulse (fictitious force)") \
	X(E_ERR, "e_error", "J", 0, 1, \
	  "energy closure error T+V+D-W - (T+V)(0)")

enum {
#define X(id, name, unit, cfc, rel, help) CH_##id,
	IMPACT_CHANNELS(X)
#undef X
	CH_FIXED
};

static const struct {
	const char *name, *unit;
	int cfc, relative;
	const char *help;
} channel_table[] = {
#define X(id, name, unit, cfc, rel, help) [CH_##id] = { name, unit, cfc, rel, help },
	IMPACT_CHANNELS(X)
#undef X
};
_Static_assert(sizeof channel_table / sizeof channel_table[0] == CH_FIXED,
	       "one row of channel_table for every fixed channel");
_Static_assert(CH_FIXED + MAXB <= MAXCH, "room for the fixed channels and the rotations");

/*
 * The fixed channels a figures-only run keeps (tl_impact_opts.figures_only):
 * those tl_metrics_compute reads (metrics.c) and the energy closure error,
 * in table order.  A figure whose channel is not here fails (metrics.c
 * fetch), so a figure added to metrics.c without its channel here cannot
 * go unnoticed (tests/test_impact_fast compares every figure of both
 * kinds of run).
 */
static const int figure_channels_kept[] = {
	CH_TIME, CH_SLED_AX, CH_T1_AX, CH_T1_AZ, CH_T1_AX_SLED, CH_HEAD_AX, CH_T1_DX, CH_T1_DZ,
	CH_HEAD_VX, CH_C1T1_DX, CH_C1T1_VX, CH_C1T1_DX_SLED, CH_C1T1_VX_SLED, CH_HEAD_TORSO,
	CH_HEAD_ROT, CH_TORSO_ROT, CH_BACK_ROT, CH_F_HR, CH_NECK_FX, CH_NECK_FZ, CH_NECK_MY,
	CH_E_ERR,
};
#define NKEPT ((int)(sizeof figure_channels_kept / sizeof figure_channels_kept[0]))

/* the cushion outline drawn in the stick figure, along the cushion from the
 * H-point's foot, m (a drawing only: contact uses the moulded points) */
#define CUSHION_FRONT 0.50
#define CUSHION_REAR -0.15

static void
add_channel(tl_impact *w, const char *name, const char *unit, int cfc, const char *help)
{
	tl_channel *c = &w->ch[w->nch++];

	snprintf(c->name, sizeof c->name, "%s", name);
	c->unit = unit;
	c->cfc = cfc;
	snprintf(c->help, sizeof c->help, "%s", help);
}

/*
 * The channels of this workspace: the fixed table, then the families, each
 * one channel per item of the seat or the occupant (their first index kept
 * in w->c_first_*): backrest zone forces (f_zone_*), body rotations (rot_*),
 * the stick figure's body polyline (body_*_x/z) and seat outline
 * (seat_*_x/z), joint moments (m_*).
 */
void
impact_build_channels(tl_impact *w)
{
	char name[TL_CHANNEL_NAME_MAX], help[96];

	w->nrel = 0;
	for (int c = 0; c < CH_FIXED; c++)
		if (channel_table[c].relative)
			w->rel[w->nrel++] = c;
	w->nch = 0;
	if (w->opt.figures_only) {
		for (int i = 0; i < NKEPT; i++) {
			int c = figure_channels_kept[i];
			add_channel(w, channel_table[c].name, channel_table[c].unit,
				    channel_table[c].cfc, channel_table[c].help);
		}
		w->c_first_zone = w->c_first_rot = w->c_first_body = w->c_first_seat =
			w->c_first_joint = w->nch;
		w->nbody_pts = w->nseat_pts = 0;
		w->knee_point = -1;
		return;
	}
	for (int c = 0; c < CH_FIXED; c++)
		add_channel(w, channel_table[c].name, channel_table[c].unit, channel_table[c].cfc,
			    channel_table[c].help);
	w->c_first_zone = w->nch;
	for (int z = 0; z < w->seat.nzones && w->have_seat; z++) {
		snprintf(name, sizeof name, "f_zone_%s", w->seat.zone[z].name);
		snprintf(help, sizeof help, "backrest foam zone '%s' normal force (sum)",
			 w->seat.zone[z].name);
		add_channel(w, name, "N", CFC_LOAD, help);
	}
	w->c_first_rot = w->nch;
	for (int b = 1; b < w->nbody; b++) {
		snprintf(name, sizeof name, "rot_%s", w->occ.body[b].name);
		snprintf(help, sizeof help, "rotation of %s %s in the sled frame, + rearward",
			 b < w->nchain ? "segment" : "hinged limb", w->occ.body[b].name);
		add_channel(w, name, "deg", 0, help);
	}
	/* stick figure (torsolab plot impact): body polyline, then the seat's */
	w->c_first_body = w->nch;
	w->knee_point = -1;
	for (int j = 0; j < w->occ.npoints; j++)
		if (w->occ.point[j].body == 0 && w->occ.point[j].surface == TL_OCC_CUSHION &&
		    (w->knee_point < 0 || w->occ.point[j].bx > w->occ.point[w->knee_point].bx))
			w->knee_point = j;
	{
		const char *pts[TL_MAX_SEGMENTS + 3];
		int np = 0;
		if (w->knee_point >= 0)
			pts[np++] = "knee";
		pts[np++] = "hip";
		for (int s = 0; s < w->nseg; s++)
			pts[np++] = w->occ.joint[s];
		pts[np++] = "top";
		w->nbody_pts = np;
		for (int i = 0; i < np; i++)
			for (int a = 0; a < 2; a++) {
				snprintf(name, sizeof name, "body_%s_%c", pts[i], a ? 'z' : 'x');
				snprintf(help, sizeof help, "stick figure: %s, sled frame %c", pts[i],
					 a ? 'z' : 'x');
				add_channel(w, name, "m", 0, help);
			}
	}
	w->c_first_seat = w->nch;
	w->nseat_pts = 0;
	if (w->have_seat) {
		static const char *const spts[] = { "cushion_front", "cushion_rear", "back_bottom",
						    "back_top", "pen", "restraint_bottom",
						    "restraint_top" };
		w->nseat_pts = (int)(sizeof spts / sizeof spts[0]);
		for (int i = 0; i < w->nseat_pts; i++)
			for (int a = 0; a < 2; a++) {
				snprintf(name, sizeof name, "seat_%s_%c", spts[i], a ? 'z' : 'x');
				snprintf(help, sizeof help, "stick figure: seat %s, sled frame %c%s",
					 spts[i], a ? 'z' : 'x', i == 4 ? " (NaN: lifts the pen)" : "");
				add_channel(w, name, "m", 0, help);
			}
	}
	w->c_first_joint = w->nch;
	for (int s = 0; s < w->nseg; s++) {
		snprintf(name, sizeof name, "m_%s", w->occ.joint[s]);
		snprintf(help, sizeof help,
			 "moment through joint %s on the part above, + rearward%s", w->occ.joint[s],
			 w->jdof[s] < 0 ? " (locked: reaction)" : "");
		add_channel(w, name, "N m", CFC_LOAD, help);
	}
}

/* accelerations relative to the sled: angular, CG, reference point, joints */
typedef struct acc {
	double al[MAXB], ax[MAXB], az[MAXB];
	double arx[MAXB], arz[MAXB];
	double ajx[MAXS + 1], ajz[MAXS + 1];
} acc;

/* The accelerations of every body and joint from q'' (the kinematic
 * recursion of impact_kinematics differentiated once more). */
static void
body_accelerations(const tl_impact *w, const kin *k, const double *qdd, acc *a)
{
	const tl_occupant *o = &w->occ;
	const int nb = w->nbody, ns = w->nseg;
	double thpdd = w->ip >= 0 ? qdd[w->ip] : 0.0, cum;
	double ahx = w->ix >= 0 ? qdd[w->ix] : 0.0, ahz = w->iz >= 0 ? qdd[w->iz] : 0.0;
	double dx = k->jx[0] - k->hx, dz = k->jz[0] - k->hz, om = k->om[0];
	a->al[0] = thpdd;
	a->arx[0] = ahx;
	a->arz[0] = ahz;
	a->ajx[0] = ahx - thpdd * dz - om * om * dx;
	a->ajz[0] = ahz + thpdd * dx - om * om * dz;
	dx = k->gx[0] - k->hx;
	dz = k->gz[0] - k->hz;
	a->ax[0] = ahx - thpdd * dz - om * om * dx;
	a->az[0] = ahz + thpdd * dx - om * om * dz;
	cum = thpdd;
	for (int s = 0; s < ns; s++) {
		int b = s + 1;
		double ex = k->jx[s + 1] - k->jx[s], ez = k->jz[s + 1] - k->jz[s];
		cum += w->jdof[s] >= 0 ? qdd[w->jdof[s]] : 0.0;
		a->al[b] = cum;
		a->arx[b] = a->ajx[s];
		a->arz[b] = a->ajz[s];
		om = k->om[b];
		a->ajx[s + 1] = a->ajx[s] - cum * ez - om * om * ex;
		a->ajz[s + 1] = a->ajz[s] + cum * ex - om * om * ez;
		dx = k->gx[b] - k->jx[s];
		dz = k->gz[b] - k->jz[s];
		a->ax[b] = a->ajx[s] - cum * dz - om * om * dx;
		a->az[b] = a->ajz[s] + cum * dx - om * om * dz;
	}
	/* hinged limbs: the hinge accelerates with the parent */
	for (int b = w->nchain; b < nb; b++) {
		int p = o->body[b].parent;
		double hdx = k->rx[b] - k->rx[p], hdz = k->rz[b] - k->rz[p], omp = k->om[p];
		a->al[b] = a->al[p] + qdd[w->ldof[b]];
		a->arx[b] = a->arx[p] - a->al[p] * hdz - omp * omp * hdx;
		a->arz[b] = a->arz[p] + a->al[p] * hdx - omp * omp * hdz;
		om = k->om[b];
		dx = k->gx[b] - k->rx[b];
		dz = k->gz[b] - k->rz[b];
		a->ax[b] = a->arx[b] - a->al[b] * dz - om * om * dx;
		a->az[b] = a->arz[b] + a->al[b] * dx - om * om * dz;
	}}

/* T1, head and C1-T1 channels and the upper-neck load (Newton-Euler on the
 * head); the chain's last three segments are torso, neck and head. */
static void
neck_channels(const tl_impact *w, const kin *k, const acc *a, double as, double *row)
{
	const tl_occupant *o = &w->occ;
	const int ns = w->nseg;

	if (ns < 3)
		return;
int head = ns - 1, neck = ns - 2, torso = ns - 3;
int bh = head + 1, bt = torso + 1;
double tax = a->ajx[neck] + as, taz = a->ajz[neck];      /* T1 = lower joint of the neck */
double hax = a->ax[bh] + as, haz = a->az[bh];
double ntx = k->cs[bt], ntz = k->sn[bt], etx = -k->sn[bt], etz = k->cs[bt];
double nhx = k->cs[bh], nhz = k->sn[bh], ehx = -k->sn[bh], ehz = k->cs[bh];
double rx = k->jx[head] - k->jx[neck], rz = k->jz[head] - k->jz[neck];
double rvx = k->jvx[head] - k->jvx[neck], rvz = k->jvz[head] - k->jvz[neck];
double fx = 0, fz = 0, my;

row[CH_T1_AX] = tax * ntx + taz * ntz;
row[CH_T1_AZ] = tax * etx + taz * etz;
row[CH_T1_AX_SLED] = tax;
row[CH_T1_AZ_SLED] = taz;
row[CH_HEAD_AX] = hax * nhx + haz * nhz;
row[CH_HEAD_AZ] = hax * ehx + haz * ehz;
row[CH_HEAD_AX_SLED] = hax;
row[CH_HEAD_AZ_SLED] = haz;
row[CH_T1_DX] = k->jx[neck];
row[CH_T1_DZ] = k->jz[neck];
row[CH_HEAD_DX] = k->gx[bh];
row[CH_HEAD_DZ] = k->gz[bh];
row[CH_HEAD_VX] = k->gvx[bh];
row[CH_C1T1_DX] = -(rx * ntx + rz * ntz);
row[CH_C1T1_DZ] = rx * etx + rz * etz;
row[CH_C1T1_VX] = -(rvx * ntx + rvz * ntz + k->om[bt] * (rx * etx + rz * etz));
row[CH_C1T1_DX_SLED] = -rx;
row[CH_C1T1_DZ_SLED] = rz;
row[CH_C1T1_VX_SLED] = -rvx;
row[CH_HEAD_TORSO] = -(k->th[bh] - k->th[bt]) * RAD2DEG;
row[CH_HEAD_ROT] = k->th[bh] * RAD2DEG;
row[CH_TORSO_ROT] = k->th[bt] * RAD2DEG;
/* upper neck: Newton-Euler on the head */
fx = o->body[bh].m * a->ax[bh] - k->fx[bh];
fz = o->body[bh].m * a->az[bh] - k->fz[bh];
my = o->body[bh].J * a->al[bh] + cross(k->gx[bh] - k->jx[head], k->gz[bh] - k->jz[head],
				    o->body[bh].m * a->ax[bh], o->body[bh].m * a->az[bh]) -
     (k->mo[bh] - cross(k->jx[head], k->jz[head], k->fx[bh], k->fz[bh]));
row[CH_NECK_FX] = fx * nhx + fz * nhz;
row[CH_NECK_FZ] = -(fx * ehx + fz * ehz);
row[CH_NECK_MY] = my;}

/* The stick figure: knee, hip, the joints and the top of the chain; the
 * seat's outline (cushion, backrest, a pen lift, head restraint). */
static void
figure_channels(const tl_impact *w, const kin *k, double *row)
{
	const tl_occupant *o = &w->occ;
	const int ns = w->nseg;

/* stick figure */
{
	double *b = row + w->c_first_body;
	if (w->knee_point >= 0) {
		const tl_occ_point *p = &o->point[w->knee_point];
		double vx, vz;
		impact_body_point(k, 0, p->bx, p->bz, &b[0], &b[1], &vx, &vz);
		b += 2;
	}
	b[0] = k->hx;
	b[1] = k->hz;
	for (int s = 0; s <= ns; s++) {
		b[2 + 2 * s] = k->jx[s];
		b[3 + 2 * s] = k->jz[s];
	}
}
if (w->nseat_pts > 0) {
	double *p = row + w->c_first_seat;
	double cph = k->cph, sph = k->sph;
	double nbx = k->cb, nbz = k->sb, ebx = -k->sb, ebz = k->cb;
	double s_lo = w->seat.zone[0].s_min, s_hi = w->seat.zone[w->seat.nzones - 1].s_max;
	double ncx = -w->sa, ncz = w->ca, tcx = w->ca, tcz = w->sa;
	p[0] = w->cush_gap * ncx + CUSHION_FRONT * tcx;
	p[1] = w->cush_gap * ncz + CUSHION_FRONT * tcz;
	p[2] = w->cush_gap * ncx + CUSHION_REAR * tcx;
	p[3] = w->cush_gap * ncz + CUSHION_REAR * tcz;
	p[4] = w->prx + w->c0 * nbx + s_lo * ebx;
	p[5] = w->prz + w->c0 * nbz + s_lo * ebz;
	p[6] = w->prx + w->c0 * nbx + s_hi * ebx;
	p[7] = w->prz + w->c0 * nbz + s_hi * ebz;
	p[8] = p[9] = NAN;
	p[10] = w->prx + cph * w->hbx - sph * w->hbz;
	p[11] = w->prz + sph * w->hbx + cph * w->hbz;
	p[12] = w->prx + cph * w->hax - sph * w->haz;
	p[13] = w->prz + sph * w->hax + cph * w->haz;
	if (w->iu >= 0) {
		/* two_body: the top of the foam and the pad on the upper frame
		 * (the outline is drawn straight, without the kink at the hinge) */
		impact_upper_point(w, k, w->c0 * w->cbeta - s_hi * w->sbeta,
				   w->c0 * w->sbeta + s_hi * w->cbeta, &p[6], &p[7]);
		impact_upper_point(w, k, w->hbx, w->hbz, &p[10], &p[11]);
		impact_upper_point(w, k, w->hax, w->haz, &p[12], &p[13]);
	}
}
}

/* joint loads: Newton-Euler on the part above each joint (the chain bodies
 * above it and the hinged limbs they carry), + rearward on the part above */
static void
joint_load_channels(const tl_impact *w, const kin *k, const acc *a, double *row)
{
	const tl_occupant *o = &w->occ;
	const int nb = w->nbody;
double SAx = 0, SAz = 0, SMa = 0, SFx = 0, SFz = 0, SMe = 0;
for (int b = w->nchain - 1; b >= 1; b--) {
	int s = b - 1;
	for (int l = b; l < nb; l = l == b ? w->nchain : l + 1) {
		double m = o->body[l].m;
		if (l != b && o->body[l].parent != b)
			continue;
		SAx += m * a->ax[l];
		SAz += m * a->az[l];
		SMa += o->body[l].J * a->al[l] +
		       cross(k->gx[l], k->gz[l], m * a->ax[l], m * a->az[l]);
		SFx += k->fx[l];
		SFz += k->fz[l];
		SMe += k->mo[l];
	}
	row[w->c_first_joint + s] =
		(SMa - SMe) - cross(k->jx[s], k->jz[s], SAx - SFx, SAz - SFz);
}}

/*
 * The channels of one sample at time t and state y into row (the full
 * table's layout; with figures_only its fixed channels only).  The
 * accelerations q'' are ydot[n..2n-1] when ydot is given (the derivative of
 * the integrator's continuous extension: the equations' own q'' at step
 * ends, 4th-order accurate in between), else they are solved from M q'' = Q
 * here.  The foam energy is *ufoam when given (interpolated between step
 * ends, see tl_impact_step), else computed from its closed forms here.  A
 * figures-only run with both given evaluates only the contacts on the head
 * (kout.head_only): with q'' and U given, the head's external forces are
 * all the upper-neck load and the head-restraint force need, summed in the
 * same order, so the same values; the seat's other forces are not kept.
 */
static tl_status
sample(tl_impact *w, double t, const double *y, const double *ydot, const double *ufoam,
       double *row, tl_error *err)
{
	const int n = w->n, nb = w->nbody, full = !w->opt.figures_only;
	double Q[MAXDOF], M[MAXDOF * MAXDOF], qdd[MAXDOF];
	double as = w->accel ? w->accel(w->actx, t) : 0.0;
	acc a;
	kin k;
	kout out;
	tl_status st;

	memset(&out, 0, sizeof out);
	out.foam_energy = ufoam == NULL;
	out.head_only = !full && ydot != NULL && ufoam != NULL;
	for (int c = 0; c < (full ? w->nch : CH_FIXED); c++)
		row[c] = 0.0;
	/* a sample within a step (q'' given): its cosines and sines from the
	 * step end's (the integrator's last evaluation there, pt_kin; its
	 * angles are within a step's motion of the sample's) by the addition
	 * theorem (impact_kinematics, trig_near) */
	w->trig_ref = ydot && w->pt_valid && !w->opt.sample_libm_trig ? &w->pt_kin : NULL;
	st = impact_kernel(w, y, y + n, y + 2 * n + NENERGY, NULL, as, ydot ? NULL : Q,
			   ydot ? NULL : M, NULL, &k, &out, err);
	w->trig_ref = NULL;
	if (st == TL_OK && ydot == NULL)
		st = impact_accelerations(w, Q, M, qdd, err);
	if (st != TL_OK)
		return st;
	if (ydot)
		memcpy(qdd, ydot + n, (size_t)n * sizeof(double));
	body_accelerations(w, &k, qdd, &a);
	row[CH_TIME] = t;
	row[CH_SLED_AX] = as;
	neck_channels(w, &k, &a, as, row);
	row[CH_PELVIS_ROT] = k.th[0] * RAD2DEG;
	if (full) {
		for (int b = 1; b < nb; b++)
			row[w->c_first_rot + b - 1] = k.th[b] * RAD2DEG;
		figure_channels(w, &k, row);
	}
	row[CH_PELVIS_DX] = k.hx;
	row[CH_PELVIS_DZ] = k.hz;
	if (w->iu >= 0) {
		/* two_body: the seatback turns with the upper frame */
		row[CH_BACK_ROT] = (k.phi + k.ups) * RAD2DEG;
		row[CH_RECLINER_ROT] = k.phi * RAD2DEG;
		row[CH_FRAME_ROT] = k.ups * RAD2DEG;
		row[CH_BACK_M] = out.backM;
		for (int z = 0; z < w->seat.nzones && full; z++)
			row[w->c_first_zone + z] = out.zoneF[z];
	} else if (w->ib >= 0) {
		row[CH_BACK_ROT] = k.phi * RAD2DEG;
		row[CH_RECLINER_ROT] = w->kb / w->seat.recliner_k * k.phi * RAD2DEG;
		row[CH_FRAME_ROT] = w->kb / w->seat.frame_k * k.phi * RAD2DEG;
		row[CH_BACK_M] = out.backM;
		for (int z = 0; z < w->seat.nzones && full; z++)
			row[w->c_first_zone + z] = out.zoneF[z];
	}
	row[CH_F_HR] = out.hrF;
	row[CH_F_CUSHION] = out.cushionF;
	if (full)
		joint_load_channels(w, &k, &a, row);
	row[CH_E_KIN] = out.T;
	if (ufoam)
		out.Ufoam = *ufoam;
	row[CH_E_EL] = out.Vel + out.Ufoam;
	row[CH_E_GRAV] = out.Vg;
	row[CH_E_DISS] = y[2 * n + 1] + y[2 * n + 2] + y[2 * n + 3];
	row[CH_W_PULSE] = y[2 * n];
	row[CH_E_ERR] = out.T + row[CH_E_EL] + out.Vg + row[CH_E_DISS] - row[CH_W_PULSE];
	return TL_OK;
}

/* Make displacement-like channels relative to their t = 0 values; track the
 * energy account's scale and its largest closure error. */
static void
store(tl_impact *w, double *row, int first)
{
	/* the fixed channels marked relative in IMPACT_CHANNELS, then the
	 * rotations of the bodies (rot_*; none in a figures-only run) */
	for (int i = 0; i < w->nrel; i++) {
		int c = w->rel[i];
		if (first)
			w->ref[c] = row[c];
		row[c] -= w->ref[c];
	}
	for (int s = 0; s < w->nbody - 1 && !w->opt.figures_only; s++) {
		int c = w->c_first_rot + s;
		if (first)
			w->ref[c] = row[c];
		row[c] -= w->ref[c];
	}
	{
		double scale = max2(fabs(row[CH_W_PULSE]), fabs(row[CH_E_KIN]));
		scale = max2(scale, fabs(row[CH_E_DISS]));
		w->info.energy_scale = max2(w->info.energy_scale, scale);
		w->info.energy_error_abs = max2(w->info.energy_error_abs, fabs(row[CH_E_ERR]));
		if (w->info.energy_scale > 0.0)
			w->info.energy_error = w->info.energy_error_abs / w->info.energy_scale;
	}
}

/*
 * One sample into row (w->nch values): its channels (sample), made
 * relative to the first sample's where they are (store; first = 1 for the
 * sample at t = 0), the energy account tracked; a figures-only run keeps
 * figure_channels_kept of the fixed row.
 */
tl_status
impact_output(tl_impact *w, double t, const double *y, const double *ydot, const double *ufoam,
	      int first, double *row, tl_error *err)
{
	double fixed[CH_FIXED];
	tl_status st;

	if (!w->opt.figures_only) {
		st = sample(w, t, y, ydot, ufoam, row, err);
		if (st == TL_OK)
			store(w, row, first);
		return st;
	}
	st = sample(w, t, y, ydot, ufoam, fixed, err);
	if (st != TL_OK)
		return st;
	store(w, fixed, first);
	for (int i = 0; i < NKEPT; i++)
		row[i] = fixed[figure_channels_kept[i]];
	return TL_OK;
}

/*
 * The foam and support energy U (closed forms, seat.h) and its rate P =
 * dU/dt (the elastic contact forces times the compression and sliding
 * rates) at time t and state y.
 */
tl_status
impact_foam_energy(tl_impact *w, double t, const double *y, double *U, double *P, tl_error *err)
{
	kin k;
	kout out;
	tl_status st;

	memset(&out, 0, sizeof out);
	out.foam_energy = 1;
	st = impact_kernel(w, y, y + w->n, y + 2 * w->n + NENERGY, NULL,
		    w->accel ? w->accel(w->actx, t) : 0.0, NULL, NULL, NULL, &k, &out, err);
	*U = out.Ufoam;
	*P = out.Pfoam;
	return st;
}
