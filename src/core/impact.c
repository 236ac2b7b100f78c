/*
 * impact.c - the life cycle of a rear-impact workspace (impact.h): the
 * coordinates and the seat geometry set up from the placed occupant,
 * settling once (impact_settle.c), a run started from the settled state and
 * stepped by the chosen integrator (impact_ode.c), the output samples at
 * the fixed rate from its continuous extension (impact_out.c), and the
 * accessors.  The equations are in impact_kernel.c; what these files share
 * is impact_int.h.
 */
#include "config.h"
#include "impact_int.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* integrator settings: absolute tolerance = tol x scale of the state kind */
#define ATOL_POS TL_IMPACT_ATOL_POS         /* m, rad (impact.h) */
#define ATOL_VEL TL_IMPACT_ATOL_VEL         /* m/s, rad/s */
#define ATOL_ENERGY TL_IMPACT_ATOL_ENERGY   /* J */
#define ATOL_FRICTION 1.0          /* friction states (dimensionless, |w| <= 1) */

void
tl_impact_opts_default(tl_impact_opts *o)
{
	memset(o, 0, sizeof *o);
	o->torso = TL_TORSO_FLEXIBLE;
	o->duration = 0.3;
	o->rate = 10000.0;
	o->tol = 1e-5;
	o->gravity = 1;
	o->settle = 1;
}

static tl_status
setup_dofs(tl_impact *w)
{
	int n = 0;

	w->ix = w->iz = w->ip = w->ib = w->iu = -1;
	if (!w->opt.fixed_pelvis) {
		w->ix = n;
		w->dkind[n] = KIND_X;
		snprintf(w->cname[n++], sizeof w->cname[0], "pelvis_x");
		w->iz = n;
		w->dkind[n] = KIND_Z;
		snprintf(w->cname[n++], sizeof w->cname[0], "pelvis_z");
		w->ip = n;
		w->dkind[n] = KIND_ROT;
		w->dfirst[n] = 0;
		w->djoint[n] = -1;
		snprintf(w->cname[n++], sizeof w->cname[0], "pelvis_pitch");
	}
	for (int s = 0; s < w->nseg; s++) {
		int locked = w->opt.torso == TL_TORSO_RIGID && s < w->nseg - 2;
		w->jdof[s] = -1;
		if (locked)
			continue;
		w->jdof[s] = n;
		w->dkind[n] = KIND_ROT;
		w->dfirst[n] = s + 1;
		w->djoint[n] = s;
		snprintf(w->cname[n++], sizeof w->cname[0], "psi_%s", w->occ.joint[s]);
	}
	for (int b = 0; b < w->nbody; b++) {
		w->ldof[b] = -1;
		if (b < w->nchain)
			continue;
		w->ldof[b] = n;
		w->dkind[n] = KIND_LIMB;
		w->dbody[n] = b;
		w->dfirst[n] = -1;
		w->djoint[n] = -1;
		snprintf(w->cname[n++], sizeof w->cname[0], "psi_%s", w->occ.body[b].name);
	}
	w->nocc = n;
	if (w->have_seat) {
		w->ib = n;
		snprintf(w->cname[n++], sizeof w->cname[0], "backrest");
		if (w->seat.frame_model == TL_FRAME_TWO_BODY) {
			w->iu = n;   /* after ib: the backrest block is ib, iu */
			snprintf(w->cname[n++], sizeof w->cname[0], "upper_frame");
		}
	}
	w->n = n;
	return TL_OK;
}

static tl_status place_pad(tl_impact *w, double hx, double hz, tl_error *err);

/* Place the backrest surface, pad and CG from the placed occupant. */
static tl_status
setup_seat(tl_impact *w, tl_error *err)
{
	const tl_seat *s = &w->seat;
	const tl_occupant *o = &w->occ;
	double nbx = cos(s->back_angle), nbz = sin(s->back_angle);
	double ebx = -nbz, ebz = nbx;

	w->prx = s->pivot_x;
	w->prz = s->pivot_z;
	w->beta = s->back_angle;
	w->cbeta = cos(w->beta);
	w->sbeta = sin(w->beta);
	/* surface P.n_b + D = 0  <=>  (P - Pr).n_b - c0 = 0 */
	w->c0 = -o->back_offset - (w->prx * nbx + w->prz * nbz);
	w->kb = tl_seat_back_stiffness(s);
	w->cbk = s->frame_c;
	w->Ib = s->back_inertia;
	w->mb = s->back_mass;
	w->bgx0 = s->back_cg * ebx;
	w->bgz0 = s->back_cg * ebz;
	if (s->frame_model == TL_FRAME_TWO_BODY) {
		/* base frame on the recliner, upper frame on the hinge (seat.h);
		 * kb, cbk, Ib: the base frame's coordinate as the implicit part
		 * of the integrator sees it (impact_ode.c: a frozen approximation,
		 * the whole backrest about the pivot) */
		double m1, c1, I1, c2 = s->upper_cg;
		tl_seat_base_frame(s, &m1, &c1, &I1);
		w->ha = s->base_top;
		w->hx0 = s->base_top * ebx;
		w->hz0 = s->base_top * ebz;
		w->m1 = m1;
		w->c1 = c1;
		w->I1 = I1;
		w->m2 = s->upper_mass;
		w->d2 = c2 - s->base_top;
		/* parallel axes: I_pivot = J + m c^2, I_hinge = J + m d^2 */
		w->I2h = s->upper_inertia - s->upper_mass * (c2 * c2 - w->d2 * w->d2);
		w->kr = s->recliner_k;
		w->cr = s->recliner_c;
		w->kf = s->frame_k;
		w->cf = s->frame_c;
		w->kb = s->recliner_k;
		w->cbk = s->recliner_c;
		w->nzbase = 0;
		while (w->nzbase < s->nzones && !tl_seat_zone_upper(s, w->nzbase))
			w->nzbase++;
	}
	w->sa = sin(s->cushion_angle);
	w->ca = cos(s->cushion_angle);
	{
		double sum = 0.0;
		int cnt = 0;
		for (int j = 0; j < o->npoints; j++)
			if (o->point[j].surface == TL_OCC_CUSHION) {
				sum += o->point[j].gap0;
				cnt++;
			}
		w->cush_gap = cnt ? sum / cnt : 0.0;
	}
	/* head restraint: on the placed head (backset_posture = settled: placed
	 * again on the settled head after settling, place_pad_settled) */
	if (o->head >= 0) {
		double cx, cz;
		tl_occupant_point(o, o->head + 1, o->occ_x, o->occ_z, &cx, &cz);
		return place_pad(w, cx - o->occ_R - s->hr_backset, cz, err);
	}
	return TL_OK;
}

/*
 * Every contact point's foam column against each backrest zone and the
 * cushion (impact_point_columns), its area the point's length times the
 * narrower of its and the foam's widths.
 */
static tl_status
setup_columns(tl_impact *w, tl_error *err)
{
	const tl_occupant *o = &w->occ;
	const int nz = w->seat.nzones;
	size_t need = (size_t)o->npoints * (size_t)(nz + 1);

	if (need > w->colcap) {
		free(w->cols);
		w->colcap = 0;
		w->cols = malloc(need * sizeof *w->cols);
		if (w->cols == NULL)
			return tl_error_set(err, TL_ERR_NOMEM, "out of memory for the contacts");
		w->colcap = need;
	}
	for (int j = 0; j < o->npoints; j++) {
		const tl_occ_point *p = &o->point[j];
		tl_foam_col *c = w->cols + (size_t)j * (size_t)(nz + 1);
		for (int z = 0; z < nz; z++) {
			const tl_foam *f = &w->seat.zone[z].foam;
			tl_foam_column_prepare(f, p->length * min2(p->width, f->width), &c[z]);
		}
		tl_foam_column_prepare(&w->seat.cushion,
				       p->length * min2(p->width, w->seat.cushion.width), &c[nz]);
	}
	return TL_OK;
}

/*
 * The head-restraint pad in the backrest at rest: its face through the
 * point (hx, hz) (sled frame, backrest at rest), at the angle `angle`, its
 * top at `height` along the torso line above the H-point.
 */
static tl_status
place_pad(tl_impact *w, double hx, double hz, tl_error *err)
{
	const tl_seat *s = &w->seat;
	const tl_occupant *o = &w->occ;
	double ebx = -sin(s->back_angle), ebz = cos(s->back_angle);
	double tx = -sin(s->hr_angle), tz = cos(s->hr_angle), lam;

	/* top: the point hx,hz + lam t with (point).e_b = height */
	lam = (s->hr_height - (hx * ebx + hz * ebz)) / (tx * ebx + tz * ebz);
	/* the top depends on both keys (the face through a point `backset` behind
	 * the head, tilted): the message names both, at the height's line */
	if (!(lam >= -o->occ_R)) {
		char at[48] = "";
		if (s->hr_backset_line > 0)
			snprintf(at, sizeof at, ", line %d", s->hr_backset_line);
		return tl_error_at(err, TL_ERR_INVALID, s->path[0] ? s->path : NULL,
				   s->hr_height_line,
				   "[head_restraint]: its top (height %.3g m) is below the "
				   "back of the head with the pad at backset %.3g m%s (raise it above "
				   "%.3g m, or bring the pad forward)",
				   s->hr_height, s->hr_backset, at,
				   s->hr_height - lam * (tx * ebx + tz * ebz) - o->occ_R);
	}
	w->hax = hx + lam * tx - w->prx;
	w->haz = hz + lam * tz - w->prz;
	w->hbx = w->hax - s->hr_pad * tx;
	w->hbz = w->haz - s->hr_pad * tz;
	w->info.backset = s->hr_backset;
	return TL_OK;
}

/*
 * The pad of backset_posture = settled (seat.h), after a settling without
 * the head restraint: the point `backset` behind the settled head's
 * rearmost point at the height of its occiput centre (sled frame) carried
 * back into the backrest at rest -- the inverse of the pad frame's motion
 * (impact_upper_point: the pivot and phi, or the hinge and phi + ups) --
 * and the pad put through it there, so that in the settled backrest its
 * face is `backset` behind the head, horizontally.  The settled state
 * stays a rest point when the head clears the pad; where it does not (a
 * backset below R (1/cos(angle) - 1) for a pad tilted by angle) the seat
 * is refused.
 */
static tl_status
place_pad_settled(tl_impact *w, tl_error *err)
{
	const tl_seat *s = &w->seat;
	const tl_occupant *o = &w->occ;
	const double *q = w->ysettled;
	double qd[MAXDOF] = { 0 }, cx, cz, vx, vz, ox, oz, ux, uz, c, sn, px, pz, dist;
	double ax, az, bx, bz, lam;
	kin k;
	tl_status st;

	impact_kinematics(w, q, qd, &k);
	impact_body_point(&k, o->head + 1, o->occ_x, o->occ_z, &cx, &cz, &vx, &vz);
	/* the pad frame's motion P = F(r) = O + R(a) (r - r_O); a from two points */
	impact_upper_point(w, &k, 0.0, 0.0, &ox, &oz);
	impact_upper_point(w, &k, 1.0, 0.0, &ux, &uz);
	c = ux - ox;
	sn = uz - oz;
	/* r = R(-a) (P - O): the offset from the pivot at rest */
	px = cx - o->occ_R - s->hr_backset - ox;
	pz = cz - oz;
	st = place_pad(w, w->prx + c * px + sn * pz, w->prz - sn * px + c * pz, err);
	if (st != TL_OK)
		return st;
	/* the head must clear the pad so the settled state stays at rest */
	impact_upper_point(w, &k, w->hax, w->haz, &ax, &az);
	impact_upper_point(w, &k, w->hbx, w->hbz, &bx, &bz);
	ux = bx - ax;
	uz = bz - az;
	lam = fmin(1.0, fmax(0.0, ((cx - ax) * ux + (cz - az) * uz) / (ux * ux + uz * uz)));
	dist = hypot(cx - ax - lam * ux, cz - az - lam * uz);
	if (!(dist > o->occ_R))
		return tl_error_at(err, TL_ERR_INVALID, s->path[0] ? s->path : NULL,
				   s->hr_posture_line,
				   "[head_restraint]: backset_posture = settled puts the pad into "
				   "the settled head (%.1f mm of %.1f mm radius): a backset of %.3g m "
				   "is too small for a pad at %.3g deg",
				   1e3 * (o->occ_R - dist), 1e3 * o->occ_R, s->hr_backset,
				   s->hr_angle * 180.0 / M_PI);
	w->info.backset_settled = s->hr_backset;
	return TL_OK;
}

tl_status
tl_impact_setup(tl_impact *w, const tl_model *m, const tl_seat *s, const tl_impact_opts *opt,
		tl_error *err)
{
	double *mem = w->mem;
	tl_foam_col *cols = w->cols;
	size_t memcap = w->memcap, colcap = w->colcap, ns, nsamp, need;
	tl_status st;

	if (!(opt->duration > 0.0 && opt->duration <= 10.0))
		return tl_error_set(err, TL_ERR_RANGE, "duration must be in (0, 10] s");
	if (!(opt->rate >= 100.0 && opt->rate <= 1e6))
		return tl_error_set(err, TL_ERR_RANGE, "output rate must be in [100, 1e6] Hz");
	if (!(opt->tol > 0.0 && opt->tol < 1e-2))
		return tl_error_set(err, TL_ERR_RANGE, "tolerance must be in (0, 0.01)");
	if (impact_method_of(opt->method) == NULL)
		return tl_error_set(err, TL_ERR_RANGE, "no integration method %d", (int)opt->method);
	if (!(opt->settle_hmax >= 0.0 && opt->settle_hmax <= 0.6))
		return tl_error_set(err, TL_ERR_RANGE, "settling step limit must be in [0, 0.6] s");
	/* the model, seat and options of the last set-up, byte for byte: its
	 * placement and settled state stand, as they do not depend on the
	 * pulse (a study that varies only the pulse settles once); any other
	 * byte - padding, -0 for 0 - only costs a set-up */
	if (w->ready && memcmp(&w->opt, opt, sizeof *opt) == 0 &&
	    memcmp(&w->seat, s, sizeof *s) == 0 && memcmp(&w->model, m, sizeof *m) == 0)
		return TL_OK;
	nsamp = (size_t)floor(opt->duration * opt->rate + 1e-9) + 1;
	/* everything of the last run goes but the memory of the states and
	 * the samples, kept when the new run fits in it */
	if (w->method)
		w->method->done(w);
	memset(w, 0, sizeof *w);
	w->mem = mem;
	w->memcap = memcap;
	w->cols = cols;
	w->colcap = colcap;
	w->opt = *opt;
	w->model = *m;
	w->method = impact_method_of(opt->method);
	w->cbeta = 1.0;                    /* no seat: beta = 0 */
	w->seat = *s;
	w->have_seat = !opt->no_seat;
	w->g = opt->gravity ? m->gravity : 0.0;
	st = tl_occupant_place(m, s->back_angle, s->cushion_angle, &w->occ, err);
	if (st != TL_OK)
		return st;
	w->nseg = w->occ.nseg;
	w->nchain = w->occ.nchain;
	w->nbody = w->occ.nbody;
	setup_dofs(w);
	if (w->have_seat && ((st = setup_seat(w, err)) != TL_OK ||
			     (st = setup_columns(w, err)) != TL_OK))
		return st;
	impact_build_channels(w);
	/* the cap (impact.h), checked before the size is multiplied out */
	if (nsamp > (size_t)TL_IMPACT_MAX_VALUES / (size_t)w->nch)
		return tl_error_set(err, TL_ERR_RANGE,
				    "a run of %zu samples x %d channels would need %.1f GB, over "
				    "the cap of %ld Mi values (%ld MiB): lower the rate or the "
				    "duration", nsamp, w->nch, 16e-9 * (double)nsamp * w->nch,
				    TL_IMPACT_MAX_VALUES >> 20, (TL_IMPACT_MAX_VALUES * 16) >> 20);
	w->nw = w->have_seat ? w->occ.npoints + (w->occ.head >= 0) : 0;
	for (int j = 0; j < w->occ.npoints; j++)
		w->head_points += w->occ.point[j].body == w->occ.head + 1;
	w->nstate = 2 * w->n + NENERGY + w->nw;
	ns = (size_t)w->nstate;
	w->ncap = (int)nsamp;
	need = 4 * ns + nsamp * (size_t)w->nch;
	if (need > w->memcap) {
		free(w->mem);
		w->memcap = 0;
		w->mem = malloc(need * sizeof(double));
		if (w->mem == NULL)
			return tl_error_set(err, TL_ERR_NOMEM, "out of memory for %zu samples",
					    nsamp);
		w->memcap = need;
	}
	w->ysettled = w->mem;
	w->ybuf = w->ysettled + ns;
	w->dybuf = w->ybuf + ns;
	w->atol = w->dybuf + ns;
	w->data = w->atol + ns;
	for (int i = 0; i < w->nstate; i++)
		w->ysettled[i] = 0.0;
	for (int i = 0; i < w->n; i++) {
		w->atol[i] = opt->tol * ATOL_POS;
		w->atol[w->n + i] = opt->tol * ATOL_VEL;
	}
	for (int i = 0; i < NENERGY; i++)
		w->atol[2 * w->n + i] = opt->tol * ATOL_ENERGY;
	for (int i = 0; i < w->nw; i++)
		w->atol[2 * w->n + NENERGY + i] = opt->tol * ATOL_FRICTION;
	st = w->method->init(w, err);
	if (st != TL_OK)
		return st;
	w->info.ndof = w->n;
	w->info.nstate = w->nstate;
	w->info.back_offset = w->occ.back_offset;
	w->info.gap_max = w->occ.gap_max;
	w->info.mass = w->occ.mass;
	/* backset_posture = settled: settle without the head restraint, then put
	 * it behind the settled head */
	w->hr_off = w->have_seat && w->occ.head >= 0 && s->hr_posture == TL_BACKSET_SETTLED;
	if (opt->settle && (w->g > 0.0 || w->have_seat)) {
		st = impact_settle(w, w->ysettled, err);
		if (st != TL_OK)
			return st;
	}
	if (w->hr_off) {
		w->hr_off = 0;
		if ((st = place_pad_settled(w, err)) != TL_OK)
			return st;
	}
	if (w->ix >= 0) {
		w->info.settle_dx = w->ysettled[w->ix];
		w->info.settle_dz = w->ysettled[w->iz];
		w->info.settle_dpitch = w->ysettled[w->ip];
	}
	if (w->ib >= 0)
		w->info.backrest_settle = w->ysettled[w->ib];
	if (w->iu >= 0)   /* the upper frame's rotation: the seatback's */
		w->info.backrest_settle += w->ysettled[w->iu];
	w->ready = 1;
	return TL_OK;
}

tl_status
tl_impact_alloc(const tl_model *m, const tl_seat *s, const tl_impact_opts *opt,
		tl_impact **out, tl_error *err)
{
	tl_impact *w;
	tl_status st;

	*out = NULL;
	w = calloc(1, sizeof *w);
	if (w == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	st = tl_impact_setup(w, m, s, opt, err);
	if (st != TL_OK) {
		tl_impact_free(w);
		return st;
	}
	*out = w;
	return TL_OK;
}

void
tl_impact_free(tl_impact *w)
{
	if (w == NULL)
		return;
	if (w->method)
		w->method->done(w);
	free(w->mem);
	free(w->cols);
	free(w);
}

int
impact_point_cached(const tl_impact *w, const double *y)
{
	return w->pt_valid && memcmp(w->pt_y, y, (size_t)w->nstate * sizeof(double)) == 0;
}

/* The foam energy and its rate at a step point: impact_rhs's own when it kept
 * them there (the same evaluation), else evaluated. */
static tl_status
point_foam_energy(tl_impact *w, double t, const double *y, double *U, double *P, tl_error *err)
{
	if (w->pt_have_U && impact_point_cached(w, y)) {
		*U = w->pt_U;
		*P = w->pt_P;
		return TL_OK;
	}
	return impact_foam_energy(w, t, y, U, P, err);
}

tl_status
tl_impact_start(tl_impact *w, tl_accel_fn accel, const void *ctx, tl_error *err)
{
	tl_status st;
	double *row = w->data;

	w->accel = accel;
	w->actx = ctx;
	w->nfill = 0;
	w->info.energy_scale = 0.0;
	w->info.energy_error = 0.0;
	w->info.energy_error_abs = 0.0;
	st = w->method->reset(w, w->ysettled, err);
	if (st != TL_OK)
		return st;
	st = impact_output(w, 0.0, w->ysettled, NULL, NULL, 1, row, err);
	if (st == TL_OK)
		st = point_foam_energy(w, 0.0, w->ysettled, &w->eb_U, &w->eb_P, err);
	if (st != TL_OK)
		return st;
	w->eb_t = 0.0;
	w->nfill = 1;
	w->started = 1;
	return TL_OK;
}

int
tl_impact_finished(const tl_impact *w)
{
	return w->started && w->nfill >= w->ncap;
}

double
tl_impact_time(const tl_impact *w)
{
	return w->method->t(w);
}

tl_status
tl_impact_step(tl_impact *w, tl_error *err)
{
	double t_end = (w->ncap - 1) / w->opt.rate;
	tl_status st;

	if (!w->started)
		return tl_error_set(err, TL_ERR_RANGE, "impact: start before stepping");
	if (tl_impact_finished(w))
		return TL_OK;
	st = w->method->step(w, t_end, err);
	if (st != TL_OK)
		return st;
	/* the foam energy at the new step end, exactly; in between, the cubic
	 * Hermite on (U, dU/dt) at both ends (4th order, as the dense output)
	 * spares the two logarithms per contact point at every sample */
	w->ea_t = w->eb_t;
	w->ea_U = w->eb_U;
	w->ea_P = w->eb_P;
	w->eb_t = w->method->t(w);
	st = point_foam_energy(w, w->eb_t, w->method->y(w), &w->eb_U, &w->eb_P, err);
	if (st != TL_OK)
		return tl_error_set(err, TL_ERR_DIVERGED, "integration diverged at t = %.4g ms: %s",
				    w->eb_t * 1e3, err ? err->text : "bad state");
	while (w->nfill < w->ncap) {
		double ts = w->nfill / w->opt.rate;
		double *row = w->data + (size_t)w->nfill * (size_t)w->nch;
		double h = w->eb_t - w->ea_t, sh, U;
		if (ts > w->method->t(w) + 1e-12)
			break;
		sh = h > 0.0 ? (ts - w->ea_t) / h : 1.0;
		U = ((2 * sh - 3) * sh * sh + 1) * w->ea_U + ((sh - 2) * sh + 1) * sh * h * w->ea_P +
		    (3 - 2 * sh) * sh * sh * w->eb_U + (sh - 1) * sh * sh * h * w->eb_P;
		w->method->dense(w, ts, w->ybuf, w->dybuf);
		st = impact_output(w, ts, w->ybuf, w->dybuf, &U, 0, row, err);
		if (st != TL_OK)
			return tl_error_set(err, TL_ERR_DIVERGED,
					    "integration diverged at t = %.4g ms: %s", ts * 1e3,
					    err ? err->text : "bad state");
		w->nfill++;
	}
	w->method->counts(w, &w->info);
	return TL_OK;
}

tl_status
tl_impact_run(tl_impact *w, tl_accel_fn accel, const void *ctx, tl_error *err)
{
	tl_status st = tl_impact_start(w, accel, ctx, err);

	while (st == TL_OK && !tl_impact_finished(w))
		st = tl_impact_step(w, err);
	return st;
}

int
tl_impact_nchannels(const tl_impact *w)
{
	return w->nch;
}

const tl_channel *
tl_impact_channel(const tl_impact *w, int c)
{
	return c >= 0 && c < w->nch ? &w->ch[c] : NULL;
}

int
tl_impact_find_channel(const tl_impact *w, const char *name)
{
	for (int c = 0; c < w->nch; c++)
		if (strcmp(w->ch[c].name, name) == 0)
			return c;
	return -1;
}

int
tl_impact_nsamples(const tl_impact *w)
{
	return w->nfill;
}

int
tl_impact_capacity(const tl_impact *w)
{
	return w->ncap;
}

const double *
tl_impact_data(const tl_impact *w)
{
	return w->data;
}

double
tl_impact_rate(const tl_impact *w)
{
	return w->opt.rate;
}

const tl_impact_info *
tl_impact_get_info(const tl_impact *w)
{
	return &w->info;
}

const tl_occupant *
tl_impact_occupant(const tl_impact *w)
{
	return &w->occ;
}

const double *
tl_impact_state(const tl_impact *w)
{
	return w->method->y(w);
}

const double *
tl_impact_settled(const tl_impact *w)
{
	return w->ysettled;
}

const char *
tl_impact_coord_name(const tl_impact *w, int i)
{
	return i >= 0 && i < w->n ? w->cname[i] : NULL;
}

