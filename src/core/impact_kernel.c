/*
 * impact_kernel.c - the equations of motion of the seat-coupled rear impact
 * (impact.h): kinematics, mass matrix, generalised forces and the
 * right-hand side of the first-order system; the contacts' forces are
 * impact_contact.c's.
 *
 * One kernel evaluates, for a state (q, q') and a sled acceleration a_s:
 *   - the kinematics of every body (reference point, CG, angle; velocity;
 *     velocity-product acceleration gamma) by a recursion up the chain;
 *   - the external forces per body (gravity -m g z, the pulse -m a_s x,
 *     contacts) as a force and a moment about the sled origin;
 *   - the generalised forces Q_k: for the pelvis translations the sum of
 *     the forces, for a rotation about point O_k (H-point for the pitch,
 *     joint k for psi_k) the moment about O_k of the forces on the bodies it
 *     turns, plus -k psi - c psi' for a joint and its end stop beyond its
 *     range of motion (joint_stop); the velocity-product terms
 *     enter as the D'Alembert forces -m gamma (Lagrange's equations);
 *   - the mass matrix from composite-body sums over the bodies a coordinate
 *     moves (chain bodies b >= f and the limbs hinged on them): S0 = sum m,
 *     S1 = sum m G, S2 = sum m|G|^2 + J, so M_kl = S2 - (O_k + O_l).S1 +
 *     (O_k.O_l) S0 for two rotations, and the translation rows M_xk =
 *     -(S1_z - O_kz S0), M_zk = S1_x - O_kx S0; a hinged limb's coordinate
 *     (about its hinge O_l) moves the limb alone, so its row holds that
 *     limb's own terms where the other coordinate moves it too;
 *   - the energy terms and the rates of the energy integrals.
 * The point Jacobian of a rotation about O is R90 (P - O), R90 (x, z) =
 * (-z, x); the moment of F at P about O is (P - O) x F = (P-O)_x F_z -
 * (P-O)_z F_x.
 * The joint loads, which need q'', are the outputs' (impact_out.c).
 */
#include "config.h"
#include "impact_int.h"
#include "dense.h"
#include "trig.h"

#include <math.h>
#include <string.h>

/* sanity bounds: beyond them the occupant has left the seat (diverged) */
#define BOUND_POSITION 5.0         /* m */
#define BOUND_ANGLE 20.0           /* rad */

/*
 * cos and sin of th: libm's (one sincos; ref 0), or from a nearby angle
 * rth's cos rc and sin rs by the addition theorem (tl_trig_near, trig.h).
 */
static TL_ALWAYS_INLINE void
angle_trig(int ref, double th, double rth, double rc, double rs, double *c, double *s)
{
	if (!ref || !tl_trig_near(th, rth, rc, rs, c, s)) {
		*c = cos(th);
		*s = sin(th);
	}
}

/* cos and sin of body b's angle k->th[b]: libm's, or near the reference's */
static TL_ALWAYS_INLINE void
body_trig(const kin *ref, kin *k, int b)
{
	angle_trig(ref != NULL, k->th[b], ref ? ref->th[b] : 0.0, ref ? ref->cs[b] : 0.0,
		   ref ? ref->sn[b] : 0.0, &k->cs[b], &k->sn[b]);
}

/*
 * The kinematics, the cosines and sines by libm (ref NULL) or near ref's
 * (body_trig).  Inline into the two callers below, each its own copy: the
 * equations' with no branch about ref (libm's cos and sin one sincos), the
 * samples' with the series (GCC and Clang are told to: left to itself GCC
 * keeps one copy and tests ref at every angle, 0.1 ms a run slower).
 */
static TL_ALWAYS_INLINE void
kinematics(const tl_impact *w, const double *q, const double *qd, kin *k, const kin *ref)
{
	const tl_occupant *o = &w->occ;
	double thp = w->ip >= 0 ? q[w->ip] : 0.0, thpd = w->ip >= 0 ? qd[w->ip] : 0.0;
	double cum, cumd;

	k->hx = w->ix >= 0 ? q[w->ix] : 0.0;
	k->hz = w->iz >= 0 ? q[w->iz] : 0.0;
	k->hvx = w->ix >= 0 ? qd[w->ix] : 0.0;
	k->hvz = w->iz >= 0 ? qd[w->iz] : 0.0;
	/* pelvis */
	k->th[0] = o->body[0].theta0 + thp;
	k->om[0] = thpd;
	body_trig(ref, k, 0);
	k->rx[0] = k->hx;
	k->rz[0] = k->hz;
	k->rvx[0] = k->hvx;
	k->rvz[0] = k->hvz;
	k->rgx[0] = k->rgz[0] = 0.0;
	{
		double dx = k->cs[0] * o->s2x - k->sn[0] * o->s2z;
		double dz = k->sn[0] * o->s2x + k->cs[0] * o->s2z;
		k->jx[0] = k->hx + dx;
		k->jz[0] = k->hz + dz;
		k->jvx[0] = k->hvx - thpd * dz;
		k->jvz[0] = k->hvz + thpd * dx;
		k->jgx[0] = -dx * thpd * thpd;
		k->jgz[0] = -dz * thpd * thpd;
	}
	cum = thp;
	cumd = thpd;
	for (int s = 0; s < w->nseg; s++) {
		int b = s + 1, d = w->jdof[s];
		double ex, ez, om2;
		k->psi[s] = d >= 0 ? q[d] : 0.0;
		k->psid[s] = d >= 0 ? qd[d] : 0.0;
		cum += k->psi[s];
		cumd += k->psid[s];
		k->th[b] = o->body[b].theta0 + cum;
		k->om[b] = cumd;
		body_trig(ref, k, b);
		k->rx[b] = k->jx[s];
		k->rz[b] = k->jz[s];
		k->rvx[b] = k->jvx[s];
		k->rvz[b] = k->jvz[s];
		k->rgx[b] = k->jgx[s];
		k->rgz[b] = k->jgz[s];
		ex = -o->L[s] * k->sn[b];
		ez = o->L[s] * k->cs[b];
		om2 = cumd * cumd;
		k->jx[s + 1] = k->jx[s] + ex;
		k->jz[s + 1] = k->jz[s] + ez;
		k->jvx[s + 1] = k->jvx[s] - cumd * ez;
		k->jvz[s + 1] = k->jvz[s] + cumd * ex;
		k->jgx[s + 1] = k->jgx[s] - om2 * ex;
		k->jgz[s + 1] = k->jgz[s] - om2 * ez;
	}
	/* hinged limbs: the hinge is a point of the parent; the limb turns on it */
	for (int b = w->nchain; b < w->nbody; b++) {
		const tl_occ_body *bd = &o->body[b];
		int p = bd->parent, d = w->ldof[b];
		double dx = k->cs[p] * bd->hx - k->sn[p] * bd->hz;
		double dz = k->sn[p] * bd->hx + k->cs[p] * bd->hz;
		double omp = k->om[p];
		k->hpsi[b] = q[d];
		k->hpsid[b] = qd[d];
		k->rx[b] = k->rx[p] + dx;
		k->rz[b] = k->rz[p] + dz;
		k->rvx[b] = k->rvx[p] - omp * dz;
		k->rvz[b] = k->rvz[p] + omp * dx;
		k->rgx[b] = k->rgx[p] - omp * omp * dx;
		k->rgz[b] = k->rgz[p] - omp * omp * dz;
		k->th[b] = bd->theta0 + (k->th[p] - o->body[p].theta0) + k->hpsi[b];
		k->om[b] = omp + k->hpsid[b];
		body_trig(ref, k, b);
	}
	for (int b = 0; b < w->nbody; b++) {
		const tl_occ_body *bd = &o->body[b];
		double dx = k->cs[b] * bd->gx - k->sn[b] * bd->gz;
		double dz = k->sn[b] * bd->gx + k->cs[b] * bd->gz;
		double om = k->om[b];
		k->gx[b] = k->rx[b] + dx;
		k->gz[b] = k->rz[b] + dz;
		k->gvx[b] = k->rvx[b] - om * dz;
		k->gvz[b] = k->rvz[b] + om * dx;
		k->ggx[b] = k->rgx[b] - om * om * dx;
		k->ggz[b] = k->rgz[b] - om * om * dz;
		k->fx[b] = k->fz[b] = k->mo[b] = 0.0;
	}
	if (w->ib >= 0) {
		k->phi = q[w->ib];
		k->phid = qd[w->ib];
	} else {
		k->phi = k->phid = 0.0;
	}
	angle_trig(ref != NULL, k->phi, ref ? ref->phi : 0.0, ref ? ref->cph : 0.0,
		   ref ? ref->sph : 0.0, &k->cph, &k->sph);
	k->cb = w->cbeta * k->cph - w->sbeta * k->sph;
	k->sb = w->sbeta * k->cph + w->cbeta * k->sph;
	if (w->iu >= 0) {
		/* two_body: the hinge H = P + R(phi) H0 moves with the base frame;
		 * the upper frame turns by phi + ups about it */
		double c, sn;
		k->ups = q[w->iu];
		k->upsd = qd[w->iu];
		angle_trig(ref != NULL, k->phi + k->ups, ref ? ref->phi + ref->ups : 0.0,
			   ref ? ref->ucph : 0.0, ref ? ref->usph : 0.0, &c, &sn);
		k->ucph = c;
		k->usph = sn;
		k->ucb = w->cbeta * c - w->sbeta * sn;
		k->usb = w->sbeta * c + w->cbeta * sn;
		k->hgx = w->prx + k->cph * w->hx0 - k->sph * w->hz0;
		k->hgz = w->prz + k->sph * w->hx0 + k->cph * w->hz0;
		k->hgvx = -k->phid * (k->hgz - w->prz);
		k->hgvz = k->phid * (k->hgx - w->prx);
	} else {
		k->ups = k->upsd = 0.0;
		k->ucph = k->cph;
		k->usph = k->sph;
		k->ucb = k->cb;
		k->usb = k->sb;
		k->hgx = w->prx;
		k->hgz = w->prz;
		k->hgvx = k->hgvz = 0.0;
	}
}

static void
kinematics_libm(const tl_impact *w, const double *q, const double *qd, kin *k)
{
	kinematics(w, q, qd, k, NULL);
}

static void
kinematics_near(const tl_impact *w, const double *q, const double *qd, kin *k, const kin *ref)
{
	kinematics(w, q, qd, k, ref);
}

void
impact_kinematics(const tl_impact *w, const double *q, const double *qd, kin *k)
{
	if (w->trig_ref)
		kinematics_near(w, q, qd, k, w->trig_ref);
	else
		kinematics_libm(w, q, qd, k);
}

/*
 * A point of the upper frame given at rest from the pivot (x0, z0): where
 * it is at k.  Lumped: the backrest's point, turned by phi about the pivot.
 */
void
impact_upper_point(const tl_impact *w, const kin *k, double x0, double z0, double *x, double *z)
{
	if (w->iu < 0) {
		*x = w->prx + k->cph * x0 - k->sph * z0;
		*z = w->prz + k->sph * x0 + k->cph * z0;
		return;
	}
	x0 -= w->hx0;
	z0 -= w->hz0;
	*x = k->hgx + k->ucph * x0 - k->usph * z0;
	*z = k->hgz + k->usph * x0 + k->ucph * z0;
}

/*
 * The occupant mass matrix (nocc x nocc, row-major) at the kinematics k,
 * from composite-body sums relative to the H-point (less cancellation).
 * The chain sums S(b) run over the chain bodies >= b and the hinged limbs
 * they carry (what a chain coordinate moves); a hinged limb's coordinate
 * moves that limb alone, so its entries come from the limb's own mass.
 */
void
impact_mass_matrix(const tl_impact *w, const kin *k, double *M)
{
	const tl_occupant *o = &w->occ;
	const int nc = w->nchain;
	double S0[MAXB + 1], S1x[MAXB + 1], S1z[MAXB + 1], S2[MAXB + 1];
	double Ox[MAXDOF], Oz[MAXDOF];
	const int n = w->nocc;

	S0[nc] = S1x[nc] = S1z[nc] = S2[nc] = 0.0;
	for (int b = nc - 1; b >= 0; b--) {
		double m = o->body[b].m, x = k->gx[b] - k->hx, z = k->gz[b] - k->hz;
		S0[b] = S0[b + 1] + m;
		S1x[b] = S1x[b + 1] + m * x;
		S1z[b] = S1z[b + 1] + m * z;
		S2[b] = S2[b + 1] + m * (x * x + z * z) + o->body[b].J;
		for (int l = nc; l < w->nbody; l++) {
			if (o->body[l].parent != b)
				continue;
			m = o->body[l].m;
			x = k->gx[l] - k->hx;
			z = k->gz[l] - k->hz;
			S0[b] += m;
			S1x[b] += m * x;
			S1z[b] += m * z;
			S2[b] += m * (x * x + z * z) + o->body[l].J;
		}
	}
	for (int d = 0; d < n; d++) {
		int s = w->djoint[d];
		if (w->dkind[d] == KIND_LIMB) {
			Ox[d] = k->rx[w->dbody[d]] - k->hx;
			Oz[d] = k->rz[w->dbody[d]] - k->hz;
		} else {
			Ox[d] = (w->dkind[d] == KIND_ROT && s >= 0) ? k->jx[s] - k->hx : 0.0;
			Oz[d] = (w->dkind[d] == KIND_ROT && s >= 0) ? k->jz[s] - k->hz : 0.0;
		}
	}
	for (int d = 0; d < n; d++)
		for (int e = d; e < n; e++) {
			int kd = w->dkind[d], ke = w->dkind[e];
			int rd = kd == KIND_ROT || kd == KIND_LIMB, re = ke == KIND_ROT || ke == KIND_LIMB;
			double v;
			if (!rd && !re) {
				v = kd == ke ? S0[0] : 0.0;
			} else if (!rd || !re) {
				int r = rd ? d : e, t = rd ? e : d;
				double m0, m1x, m1z;
				if (w->dkind[r] == KIND_LIMB) {
					int l = w->dbody[r];
					m0 = o->body[l].m;
					m1x = m0 * (k->gx[l] - k->hx);
					m1z = m0 * (k->gz[l] - k->hz);
				} else {
					int f = w->dfirst[r];
					m0 = S0[f];
					m1x = S1x[f];
					m1z = S1z[f];
				}
				if (w->dkind[t] == KIND_X)
					v = -(m1z - Oz[r] * m0);
				else
					v = m1x - Ox[r] * m0;
			} else if (kd == KIND_LIMB || ke == KIND_LIMB) {
				/* the limb (coordinate r) and what the other moves: the
				 * limb itself when the other carries it, else nothing */
				int r = kd == KIND_LIMB ? d : e, t = r == d ? e : d;
				int l = w->dbody[r];
				int moved = t == r || (w->dkind[t] == KIND_ROT &&
						       o->body[l].parent >= w->dfirst[t]);
				if (moved) {
					double m = o->body[l].m, x = k->gx[l] - k->hx, z = k->gz[l] - k->hz;
					v = m * ((x - Ox[d]) * (x - Ox[e]) + (z - Oz[d]) * (z - Oz[e])) +
					    o->body[l].J;
				} else {
					v = 0.0;
				}
			} else {
				int f = w->dfirst[d] > w->dfirst[e] ? w->dfirst[d] : w->dfirst[e];
				v = S2[f] - (Ox[d] + Ox[e]) * S1x[f] - (Oz[d] + Oz[e]) * S1z[f] +
				    (Ox[d] * Ox[e] + Oz[d] * Oz[e]) * S0[f];
			}
			M[d * n + e] = M[e * n + d] = v;
		}
}

/*
 * The end stop of joint s (model.h, torsolab-model(5) "END STOPS"): beyond
 * its range (rom_ext for psi > 0, rom_flex for psi < 0; 0: no stop on that
 * side) the overshoot e = |psi| - rom > 0 meets the progressive elastic
 * moment M_el = k e^2, potential U = k e^3 / 3, with Hunt-Crossley damping
 * M = M_el (1 + d e'), never pulling (M >= 0).  Returns the generalised
 * force on psi (-sign(psi) M); *U gets the potential, *diss the
 * dissipation rate (M - M_el) e' >= 0.  Continuous at e = 0 with its
 * first derivative, so the integrator sees no jump.
 */
static double
joint_stop(const tl_occupant *o, int s, double psi, double psid, double *U, double *diss)
{
	double rom, e, ed, sg, Mel, M;

	*U = *diss = 0.0;
	if (psi > 0.0) {
		rom = o->rom_ext[s];
		sg = 1.0;
	} else {
		rom = o->rom_flex[s];
		sg = -1.0;
	}
	if (!(rom > 0.0))
		return 0.0;
	e = sg * psi - rom;
	if (e <= 0.0)
		return 0.0;
	ed = sg * psid;
	Mel = o->stop_k[s] * e * e;
	M = Mel * (1.0 + o->stop_d[s] * ed);
	if (M < 0.0)
		M = 0.0;
	*U = Mel * e / 3.0;
	*diss = (M - Mel) * ed;
	return -sg * M;
}

/*
 * Q (n values; Q NULL: none, the body forces in k and out only) and, when M
 * is not NULL, the occupant mass matrix (nocc x nocc, row-major).  rates
 * (may be NULL) get dW_pulse, dD_dash, dD_foam, dD_fric - with Q only; fw
 * are the friction states, dfw (may be NULL) their rates.
 */
tl_status
impact_kernel(const tl_impact *w, const double *q, const double *qd, const double *fw,
	      double *dfw, double as, double *Q, double *M, double *rates, kin *k, kout *out,
	      tl_error *err)
{
	const tl_occupant *o = &w->occ;
	const int nb = w->nbody, nc = w->nchain;
	double Mb = 0.0, Mu = 0.0, U = 0.0, dfoam = 0.0, dfric = 0.0, ddash = 0.0, dW = 0.0;
	double SFx[MAXB + 1], SFz[MAXB + 1], SM[MAXB + 1];
	double Fx[MAXB], Fz[MAXB], Mo[MAXB];
	tl_status st;

	impact_kinematics(w, q, qd, k);
	for (int b = 0; b < nb; b++) {
		if (!(fabs(k->gx[b]) < BOUND_POSITION && fabs(k->gz[b]) < BOUND_POSITION &&
		      fabs(k->th[b]) < BOUND_ANGLE))
			return tl_error_set(err, TL_ERR_DIVERGED,
					    "the occupant left the seat (%s at x = %.3g m, "
					    "z = %.3g m, angle %.3g deg)",
					    o->body[b].name, k->gx[b], k->gz[b], k->th[b] * RAD2DEG);
	}
	/* gravity and the pulse at the CGs */
	for (int b = 0; b < nb; b++) {
		double m = o->body[b].m;
		impact_add_force(k, b, k->gx[b], k->gz[b], -m * as, -m * w->g);
		dW += -m * as * k->gvx[b];
	}
	if (w->have_seat) {
		st = impact_contacts(w, k, fw, dfw, &Mb, &Mu, &U, &dfoam, &dfric, out, err);
		if (st != TL_OK)
			return st;
	}
	/* generalised forces: per body (external - m gamma), force and moment
	 * about the origin; suffix sums over the chain, each chain body with
	 * the hinged limbs it carries (none wanted: the body forces and the
	 * energies of a sample only) */
	for (int b = 0; b < nb && Q; b++) {
		double m = o->body[b].m;
		Fx[b] = k->fx[b] - m * k->ggx[b];
		Fz[b] = k->fz[b] - m * k->ggz[b];
		Mo[b] = k->mo[b] + cross(k->gx[b], k->gz[b], -m * k->ggx[b], -m * k->ggz[b]);
	}
	SFx[nc] = SFz[nc] = SM[nc] = 0.0;
	for (int b = nc - 1; b >= 0 && Q; b--) {
		SFx[b] = SFx[b + 1] + Fx[b];
		SFz[b] = SFz[b + 1] + Fz[b];
		SM[b] = SM[b + 1] + Mo[b];
		for (int l = nc; l < nb; l++)
			if (o->body[l].parent == b) {
				SFx[b] += Fx[l];
				SFz[b] += Fz[l];
				SM[b] += Mo[l];
			}
	}
	for (int d = 0; d < w->nocc && Q; d++) {
		if (w->dkind[d] == KIND_X)
			Q[d] = SFx[0];
		else if (w->dkind[d] == KIND_Z)
			Q[d] = SFz[0];
		else if (w->dkind[d] == KIND_LIMB) {
			const tl_occ_body *bd = &o->body[w->dbody[d]];
			int l = w->dbody[d];
			Q[d] = Mo[l] - cross(k->rx[l], k->rz[l], Fx[l], Fz[l]) -
			       bd->k * k->hpsi[l] - bd->c * k->hpsid[l];
			ddash += bd->c * k->hpsid[l] * k->hpsid[l];
		} else {
			int f = w->dfirst[d], s = w->djoint[d];
			double ox = s < 0 ? k->hx : k->jx[s], oz = s < 0 ? k->hz : k->jz[s];
			Q[d] = SM[f] - cross(ox, oz, SFx[f], SFz[f]);
			if (s >= 0) {
				double Us, Ds;
				Q[d] += -o->k[s] * k->psi[s] - o->c[s] * k->psid[s] +
					joint_stop(o, s, k->psi[s], k->psid[s], &Us, &Ds);
				ddash += o->c[s] * k->psid[s] * k->psid[s] + Ds;
			}
		}
	}
	if (w->iu >= 0) {
		/*
		 * two_body (seat.h): base frame (m1, CG c1 e_b, I1 about the
		 * pivot) turning by phi on the recliner, upper frame (m2, CG d2
		 * along its axis from the hinge H = a e_b, I2h about H) by phi +
		 * ups.  T = 1/2 [M11 phi'^2 + 2 M12 phi' ups' + M22 ups'^2], B =
		 * m2 a d2, M11 = I1 + I2h + m2 a^2 + 2 B cos ups, M12 = I2h + B cos
		 * ups, M22 = I2h (the double pendulum); Lagrange's equations move
		 * the velocity products to the right: B sin ups (2 phi' ups' +
		 * ups'^2) on phi, -B sin ups phi'^2 on ups.  phi's generalised
		 * force is the moment about the pivot of everything on both
		 * frames, ups's that about the hinge of what is on the upper one.
		 */
		const double phi = k->phi, phid = k->phid, ups = k->ups, upsd = k->upsd;
		const double omu = phid + upsd, B = w->m2 * w->ha * w->d2;
		const double cu = cos(ups), su = sin(ups);
		double r1x = -w->c1 * k->sb, r1z = w->c1 * k->cb;
		double g2x = k->hgx - w->d2 * k->usb, g2z = k->hgz + w->d2 * k->ucb;
		double v1x = -phid * r1z, v2x = k->hgvx - omu * (g2z - k->hgz);
		double f1x = -w->m1 * as, f1z = -w->m1 * w->g, f2x = -w->m2 * as, f2z = -w->m2 * w->g;
		double Mr = -w->kr * phi - w->cr * phid, Mf = -w->kf * ups - w->cf * upsd;
		double M11 = w->I1 + w->I2h + w->m2 * w->ha * w->ha + 2.0 * B * cu;
		double M12 = w->I2h + B * cu, M22 = w->I2h;

		if (Q) {
			Q[w->ib] = Mb + Mr + cross(r1x, r1z, f1x, f1z) +
				   cross(g2x - w->prx, g2z - w->prz, f2x, f2z) +
				   B * su * (2.0 * phid * upsd + upsd * upsd);
			Q[w->iu] = Mu + Mf + cross(g2x - k->hgx, g2z - k->hgz, f2x, f2z) -
				   B * su * phid * phid;
		}
		ddash += w->cr * phid * phid + w->cf * upsd * upsd;
		dW += f1x * v1x + f2x * v2x;
		if (out) {
			out->T += 0.5 * (M11 * phid * phid + 2.0 * M12 * phid * upsd +
					 M22 * upsd * upsd);
			out->Vg += w->m1 * w->g * (w->prz + r1z) + w->m2 * w->g * g2z;
			out->Vel += 0.5 * w->kr * phi * phi + 0.5 * w->kf * ups * ups;
			out->backM = Mr;
		}
		if (M) {
			/* after the occupant block: impact_accelerations' 2 x 2 */
			double *Mbk = M + w->nocc * w->nocc;
			Mbk[0] = M11;
			Mbk[1] = M12;
			Mbk[2] = M22;
		}
	} else if (w->ib >= 0) {
		double cph = k->cph, sph = k->sph;
		double rx = cph * w->bgx0 - sph * w->bgz0, rz = sph * w->bgx0 + cph * w->bgz0;
		double spring = -w->kb * k->phi - w->cbk * k->phid;
		if (Q)
			Q[w->ib] = Mb + spring - w->mb * w->g * rx + w->mb * as * rz;
		ddash += w->cbk * k->phid * k->phid;
		dW += -w->mb * as * (-k->phid * rz);
		if (out) {
			out->T += 0.5 * w->Ib * k->phid * k->phid;
			out->Vg += w->mb * w->g * (w->prz + rz);
			out->Vel += 0.5 * w->kb * k->phi * k->phi;
			out->backM = spring;
		}
	}
	if (rates) {
		rates[0] = dW;
		rates[1] = ddash;
		rates[2] = dfoam;
		rates[3] = dfric;
	}
	if (out) {
		for (int b = 0; b < nb; b++) {
			const tl_occ_body *bd = &o->body[b];
			out->T += 0.5 * bd->m * (k->gvx[b] * k->gvx[b] + k->gvz[b] * k->gvz[b]) +
				  0.5 * bd->J * k->om[b] * k->om[b];
			out->Vg += bd->m * w->g * k->gz[b];
		}
		for (int s = 0; s < w->nseg; s++) {
			double Us, Ds;
			joint_stop(o, s, k->psi[s], k->psid[s], &Us, &Ds);
			out->Vel += 0.5 * o->k[s] * k->psi[s] * k->psi[s] + Us;
		}
		for (int l = nc; l < nb; l++)
			out->Vel += 0.5 * o->body[l].k * k->hpsi[l] * k->hpsi[l];
		out->Ufoam = U;
	}
	if (M)
		impact_mass_matrix(w, k, M);   /* the occupant block: the backrest's stays after it */
	return TL_OK;
}

/* Accelerations from the kernel's Q and M: qdd (n values). */
tl_status
impact_accelerations(const tl_impact *w, double *Q, double *M, double *qdd, tl_error *err)
{
	for (int d = 0; d < w->nocc; d++)
		qdd[d] = Q[d];
	if (w->nocc > 0 && tl_dense_chol_solve(w->nocc, M, qdd) != 0)
		return tl_error_set(err, TL_ERR_NOT_PD, "occupant mass matrix not positive definite");
	if (w->iu >= 0) {
		/* two_body: the backrest's 2 x 2 block, stored after the
		 * occupant's by impact_kernel (positive definite: det = I2h I1 +
		 * m2 a^2 (J2 + m2 d2^2 sin^2 ups) > 0) */
		const double *Mbk = M + w->nocc * w->nocc;
		double det = Mbk[0] * Mbk[2] - Mbk[1] * Mbk[1];
		double qb = Q[w->ib], qu = Q[w->iu];
		if (!(det > 0.0))
			return tl_error_set(err, TL_ERR_NOT_PD,
					    "backrest mass matrix not positive definite");
		qdd[w->ib] = (Mbk[2] * qb - Mbk[1] * qu) / det;
		qdd[w->iu] = (Mbk[0] * qu - Mbk[1] * qb) / det;
	} else if (w->ib >= 0)
		qdd[w->ib] = Q[w->ib] / w->Ib;
	return TL_OK;
}

tl_status
impact_rhs(double t, const double *y, double *dy, void *ctx, tl_error *err)
{
	tl_impact *w = ctx;
	const int n = w->n;
	double Q[MAXDOF], M[MAXDOF * MAXDOF];
	double as = w->accel ? w->accel(w->actx, t) : 0.0;
	const int at_point = w->ark.at_point;
	const size_t nn = (size_t)w->nocc * (size_t)w->nocc;
	kin k;
	kout out;
	tl_status st;

	for (int i = 0; i < w->nstate; i++)
		if (!isfinite(y[i]))
			return tl_error_set(err, TL_ERR_DIVERGED, "non-finite state");
	/*
	 * At a step point keep what freeze_implicit and the step's end need
	 * (impact_int.h pt_*); the foam energy's logarithms only when a run's
	 * samples will want it.  The forces do not depend on whether the
	 * energies are asked for (impact_contacts).
	 */
	if (at_point) {
		memset(&out, 0, sizeof out);
		out.foam_energy = !w->settling;
		w->pt_valid = 0;
	}
	st = impact_kernel(w, y, y + n, y + 2 * n + NENERGY, dy + 2 * n + NENERGY, as, Q, M,
			   dy + 2 * n, at_point ? &w->pt_kin : &k, at_point ? &out : NULL, err);
	if (st != TL_OK)
		return st;
	if (at_point)
		memcpy(w->M0, M, nn * sizeof(double));
	memcpy(dy, y + n, (size_t)n * sizeof(double));
	st = impact_accelerations(w, Q, M, dy + n, err);
	if (at_point && st == TL_OK) {
		memcpy(w->M0c, M, nn * sizeof(double));   /* factored in place */
		memcpy(w->pt_y, y, (size_t)w->nstate * sizeof(double));
		w->pt_U = out.Ufoam;
		w->pt_P = out.Pfoam;
		w->pt_have_U = out.foam_energy;
		w->pt_valid = 1;
	}
	if (w->settling)
		for (int i = 0; i < n; i++)
			dy[n + i] -= SETTLE_DAMPING * y[n + i];
	return st;
}
