/*
 * occupant.c - bodies, contact points and placement of the seated occupant
 * (occupant.h).  The placement is a small Gauss-Newton least-squares fit
 * (central-difference Jacobian, normal equations solved by Cholesky).
 */
#include "config.h"
#include "occupant.h"
#include "dense.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PLACE_MAX_UNKNOWNS (TL_MAX_SEGMENTS + 1)
#define PLACE_MAX_ITER 100
#define PLACE_STEP_TOL 1e-11     /* converged when the update is below (rad or m) */
#define PLACE_FD_STEP 1e-6       /* central-difference step (rad or m) */
#define PLACE_MAX_ANGLE_STEP 0.2 /* a Gauss-Newton update turns a segment at most (rad) */

static void
rot(double th, double bx, double bz, double *x, double *z)
{
	double c = cos(th), s = sin(th);

	*x = c * bx - s * bz;
	*z = s * bx + c * bz;
}

void
tl_occupant_joints(const tl_occupant *o, double *jx, double *jz)
{
	jx[0] = o->s2x;
	jz[0] = o->s2z;
	for (int s = 0; s < o->nseg; s++) {
		double th = o->body[s + 1].theta0;
		jx[s + 1] = jx[s] - o->L[s] * sin(th);
		jz[s + 1] = jz[s] + o->L[s] * cos(th);
	}
}

void
tl_occupant_point(const tl_occupant *o, int b, double bx, double bz, double *x, double *z)
{
	double jx[TL_MAX_SEGMENTS + 1], jz[TL_MAX_SEGMENTS + 1], dx, dz;

	if (b == 0) {
		*x = bx;
		*z = bz;
		return;
	}
	if (b > o->nseg) {
		/* a hinged limb: its hinge on the parent, then its own frame */
		double hx, hz;
		tl_occupant_point(o, o->body[b].parent, o->body[b].hx, o->body[b].hz, &hx, &hz);
		rot(o->body[b].theta0, bx, bz, &dx, &dz);
		*x = hx + dx;
		*z = hz + dz;
		return;
	}
	tl_occupant_joints(o, jx, jz);
	rot(o->body[b].theta0, bx, bz, &dx, &dz);
	*x = jx[b - 1] + dx;
	*z = jz[b - 1] + dz;
}

/* Add a rigid part (mass m, inertia J about its CG at body point (x, z)). */
static void
add_mass(tl_occ_body *b, double m, double J, double x, double z)
{
	double M = b->m + m;
	double gx = (b->m * b->gx + m * x) / M, gz = (b->m * b->gz + m * z) / M;

	/* parallel axis theorem, both parts moved to the new CG */
	b->J = b->J + b->m * ((b->gx - gx) * (b->gx - gx) + (b->gz - gz) * (b->gz - gz)) + J +
	       m * ((x - gx) * (x - gx) + (z - gz) * (z - gz));
	b->gx = gx;
	b->gz = gz;
	b->m = M;
}

static tl_status
add_line(tl_occupant *o, int body, double x0, double z0, double x1, double z1, int npts,
	 double width, tl_occ_surface surf, tl_error *err)
{
	double len = hypot(x1 - x0, z1 - z0);

	if (o->npoints + npts > TL_OCC_MAX_POINTS)
		return tl_error_set(err, TL_ERR_INVALID, "more than %d contact points",
				    TL_OCC_MAX_POINTS);
	for (int k = 0; k < npts; k++) {
		tl_occ_point *p = &o->point[o->npoints++];
		double f = (k + 0.5) / npts;
		p->body = body;
		p->bx = x0 + f * (x1 - x0);
		p->bz = z0 + f * (z1 - z0);
		p->length = len / npts;
		p->width = width;
		p->surface = surf;
		p->gap0 = 0.0;
	}
	return TL_OK;
}

/*
 * Gap (m) of the back point p (on the pelvis or a segment, placed posture,
 * joints jx, jz) to the flat surface P.n_b + D = 0, n_b = (nbx, nbz).
 */
static double
back_gap(const tl_occupant *o, const tl_occ_point *p, const double *jx, const double *jz,
	 double nbx, double nbz, double D)
{
	double dx, dz;

	rot(o->body[p->body].theta0, p->bx, p->bz, &dx, &dz);
	if (p->body > 0) {
		dx += jx[p->body - 1];
		dz += jz[p->body - 1];
	}
	return dx * nbx + dz * nbz + D;
}

/*
 * Area-weighted gaps of the back points to the flat surface P.n_b + D = 0
 * for the unknowns u = (angles of the back segments, D).
 */
static int
back_residuals(tl_occupant *o, const int *useg, int nu, const double *u, double *r)
{
	double nbx = cos(o->back_angle), nbz = sin(o->back_angle);
	double D = u[nu - 1];
	double jx[TL_MAX_SEGMENTS + 1], jz[TL_MAX_SEGMENTS + 1];
	int nr = 0;

	for (int i = 0; i < nu - 1; i++)
		o->body[useg[i] + 1].theta0 = u[i];
	tl_occupant_joints(o, jx, jz);
	for (int j = 0; j < o->npoints; j++) {
		const tl_occ_point *p = &o->point[j];
		if (p->surface != TL_OCC_BACKREST)
			continue;
		r[nr++] = sqrt(p->length * p->width) * back_gap(o, p, jx, jz, nbx, nbz, D);
	}
	return nr;
}

static tl_status
place_back(tl_occupant *o, tl_error *err)
{
	int useg[TL_MAX_SEGMENTS], nu = 0, nr, any = 0;
	double u[PLACE_MAX_UNKNOWNS], r[TL_OCC_MAX_POINTS], r2[TL_OCC_MAX_POINTS];
	double Jm[TL_OCC_MAX_POINTS][PLACE_MAX_UNKNOWNS];
	double nbx = cos(o->back_angle), nbz = sin(o->back_angle);
	int it;

	for (int s = 0; s < o->nseg; s++) {
		int has = 0;
		for (int j = 0; j < o->npoints; j++)
			has |= o->point[j].surface == TL_OCC_BACKREST && o->point[j].body == s + 1;
		if (has) {
			useg[nu] = s;
			u[nu++] = o->body[s + 1].theta0;
		}
	}
	for (int j = 0; j < o->npoints; j++)
		any |= o->point[j].surface == TL_OCC_BACKREST;
	if (!any) {
		/* nothing touches the backrest: the posture is the car_angle one */
		o->back_offset = 0.0;
		o->iterations = 0;
		return TL_OK;
	}
	/* first guess of D: the surface through the mean of the back points */
	u[nu] = 0.0;
	nr = back_residuals(o, useg, nu + 1, u, r);
	{
		double sw = 0.0, sr = 0.0;
		for (int j = 0; j < o->npoints; j++)
			if (o->point[j].surface == TL_OCC_BACKREST)
				sw += sqrt(o->point[j].length * o->point[j].width);
		for (int i = 0; i < nr; i++)
			sr += r[i];
		u[nu] = -sr / sw;
	}
	nu++;
	for (it = 1; it <= PLACE_MAX_ITER; it++) {
		double A[PLACE_MAX_UNKNOWNS * PLACE_MAX_UNKNOWNS], g[PLACE_MAX_UNKNOWNS];
		double step = 0.0;

		nr = back_residuals(o, useg, nu, u, r);
		for (int k = 0; k < nu; k++) {
			double save = u[k];
			u[k] = save + PLACE_FD_STEP;
			back_residuals(o, useg, nu, u, r2);
			for (int i = 0; i < nr; i++)
				Jm[i][k] = r2[i];
			u[k] = save - PLACE_FD_STEP;
			back_residuals(o, useg, nu, u, r2);
			u[k] = save;
			for (int i = 0; i < nr; i++)
				Jm[i][k] = (Jm[i][k] - r2[i]) / (2.0 * PLACE_FD_STEP);
		}
		nr = back_residuals(o, useg, nu, u, r);
		/* normal equations J^T J du = -J^T r */
		for (int a = 0; a < nu; a++) {
			g[a] = 0.0;
			for (int i = 0; i < nr; i++)
				g[a] -= Jm[i][a] * r[i];
			for (int b = 0; b < nu; b++) {
				double s = 0.0;
				for (int i = 0; i < nr; i++)
					s += Jm[i][a] * Jm[i][b];
				A[a * nu + b] = s;
			}
		}
		if (tl_dense_chol_solve(nu, A, g) != 0)
			return tl_error_set(err, TL_ERR_SINGULAR,
					    "placement: the back contact lines do not fix the "
					    "segment angles (give each back segment 2 or more points)");
		for (int a = 0; a < nu; a++) {
			double d = g[a];
			if (a < nu - 1 && fabs(d) > PLACE_MAX_ANGLE_STEP)
				d = copysign(PLACE_MAX_ANGLE_STEP, d);
			u[a] += d;
			step = fmax(step, fabs(d));
		}
		if (step < PLACE_STEP_TOL)
			break;
	}
	if (it > PLACE_MAX_ITER)
		return tl_error_set(err, TL_ERR_NOCONV,
				    "placement against the backrest did not converge in %d "
				    "iterations",
				    PLACE_MAX_ITER);
	o->iterations = it;
	o->back_offset = u[nu - 1];
	back_residuals(o, useg, nu, u, r);
	/* keep the residual gaps as moulding */
	{
		double jx[TL_MAX_SEGMENTS + 1], jz[TL_MAX_SEGMENTS + 1], s2 = 0.0;
		int cnt = 0;
		tl_occupant_joints(o, jx, jz);
		o->gap_max = 0.0;
		for (int j = 0; j < o->npoints; j++) {
			tl_occ_point *p = &o->point[j];
			if (p->surface != TL_OCC_BACKREST)
				continue;
			p->gap0 = back_gap(o, p, jx, jz, nbx, nbz, o->back_offset);
			o->gap_max = fmax(o->gap_max, fabs(p->gap0));
			s2 += p->gap0 * p->gap0;
			cnt++;
		}
		o->gap_rms = sqrt(s2 / cnt);
	}
	return TL_OK;
}

/*
 * Long on purpose: the placement in its order: the bodies, each limb in its
 * parent's frame, the contact points, the cushion moulding.
 */
tl_status
tl_occupant_place(const tl_model *m, double back_angle, double cushion_angle, tl_occupant *o,
		  tl_error *err)
{
	const tl_pelvis *pv = &m->pelvis;
	tl_status st;

	memset(o, 0, sizeof *o);
	if (!m->has_pelvis) {
		/* at the model's [model] section (else its first segment), as the
		 * reader's errors name a line */
		int line = m->line ? m->line : m->nseg > 0 ? m->seg[0].line : 0;
		return tl_error_at(err, TL_ERR_INVALID, m->path[0] ? m->path : NULL, line,
				   "model '%s' has no [pelvis] section: the rear impact needs "
				   "occupant data (torsolab-model(5), [pelvis])",
				   m->name);
	}
	o->nseg = m->nseg;
	o->nchain = m->nseg + 1;
	o->nbody = o->nchain;
	o->back_angle = back_angle;
	o->cushion_angle = cushion_angle;
	o->head = -1;
	o->s2x = pv->s2_x;
	o->s2z = pv->s2_z;
	snprintf(o->body[0].name, sizeof o->body[0].name, "pelvis");
	for (int s = 0; s < m->nseg; s++) {
		const tl_segment *sg = &m->seg[s];
		o->L[s] = sg->L;
		o->k[s] = sg->k;
		o->c[s] = sg->c;
		o->rom_ext[s] = sg->rom_ext;
		o->rom_flex[s] = sg->rom_flex;
		o->stop_k[s] = sg->stop_k;
		o->stop_d[s] = sg->stop_d;
		snprintf(o->joint[s], sizeof o->joint[s], "%s", sg->joint);
		snprintf(o->body[s + 1].name, sizeof o->body[s + 1].name, "%s", sg->name);
		o->body[s + 1].theta0 = sg->car_angle;
		if (sg->back_depth > 0.0) {
			st = add_line(o, s + 1, -sg->back_depth, 0.0, -sg->back_depth, sg->L,
				      (int)lround(sg->back_points), sg->back_width, TL_OCC_BACKREST,
				      err);
			if (st != TL_OK)
				return st;
		}
		if (sg->occiput_radius > 0.0 && o->head < 0) {
			o->head = s;
			o->occ_x = sg->occiput_anterior;
			o->occ_z = sg->occiput_axial;
			o->occ_R = sg->occiput_radius;
		}
	}
	if (pv->back_points >= 1) {
		st = add_line(o, 0, pv->back_x0, pv->back_z0, pv->back_x1, pv->back_z1,
			      (int)lround(pv->back_points), pv->back_width, TL_OCC_BACKREST, err);
		if (st != TL_OK)
			return st;
	}
	st = place_back(o, err);
	if (st != TL_OK)
		return st;

	/* bodies: own mass, then limbs (their CG given in placed sled axes) */
	o->body[0].m = pv->m;
	o->body[0].J = pv->J;
	o->body[0].gx = pv->cg_x;
	o->body[0].gz = pv->cg_z;
	o->body[0].parent = -1;
	for (int s = 0; s < m->nseg; s++) {
		o->body[s + 1].m = m->seg[s].m;
		o->body[s + 1].J = m->seg[s].J;
		o->body[s + 1].gx = m->seg[s].cg_anterior;
		o->body[s + 1].gz = m->seg[s].cg_axial;
		o->body[s + 1].parent = -1;
	}
	st = add_line(o, 0, pv->buttock_x0, pv->buttock_z0, pv->buttock_x1, pv->buttock_z1,
		      (int)lround(pv->buttock_points), pv->buttock_width, TL_OCC_CUSHION, err);
	if (st != TL_OK)
		return st;
	for (int i = 0; i < m->nlimbs; i++) {
		const tl_limb *l = &m->limb[i];
		int seg = strcmp(l->body, "pelvis") == 0 ? -1 : tl_model_find_segment(m, l->body);
		int b = seg + 1;
		double th, gx, gz, x0, z0, x1, z1;

		if (seg < 0 && strcmp(l->body, "pelvis") != 0)
			return tl_error_at(err, TL_ERR_INVALID, m->path[0] ? m->path : NULL, l->line,
					   "limb '%s': no body '%s'", l->name, l->body);
		th = o->body[b].theta0;
		/* sled-axes offsets into the body frame: R(-theta) */
		rot(-th, l->cg_dx, l->cg_dz, &gx, &gz);
		if (l->hinge) {
			/* a body of its own, its frame at the hinge, axes as its parent's */
			tl_occ_body *hb = &o->body[o->nbody];
			snprintf(hb->name, sizeof hb->name, "%s", l->name);
			hb->m = l->m;
			hb->J = l->J;
			hb->gx = gx;
			hb->gz = gz;
			hb->theta0 = th;
			hb->parent = b;
			hb->hx = l->attach_anterior;
			hb->hz = l->attach_axial;
			hb->k = l->hinge_k;
			hb->c = l->hinge_c;
			b = o->nbody++;
		} else {
			add_mass(&o->body[b], l->m, l->J, l->attach_anterior + gx,
				 l->attach_axial + gz);
		}
		if (l->contact_points >= 1) {
			double ox = l->hinge ? 0.0 : l->attach_anterior;
			double oz = l->hinge ? 0.0 : l->attach_axial;
			rot(-th, l->contact_x0, l->contact_z0, &x0, &z0);
			rot(-th, l->contact_x1, l->contact_z1, &x1, &z1);
			st = add_line(o, b, ox + x0, oz + z0, ox + x1, oz + z1,
				      (int)lround(l->contact_points), l->contact_width,
				      TL_OCC_CUSHION, err);
			if (st != TL_OK)
				return st;
		}
	}
	/* cushion moulding: every cushion point touches the surface at t = 0 */
	for (int j = 0; j < o->npoints; j++) {
		tl_occ_point *p = &o->point[j];
		double x, z;
		if (p->surface != TL_OCC_CUSHION)
			continue;
		tl_occupant_point(o, p->body, p->bx, p->bz, &x, &z);
		p->gap0 = -x * sin(cushion_angle) + z * cos(cushion_angle);
	}
	for (int b = 0; b < o->nbody; b++)
		o->mass += o->body[b].m;
	return TL_OK;
}
