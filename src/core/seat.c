/*
 * seat.c - the seat file and the foam law (seat.h).
 *
 * File layout (torsolab-model(5), "SEAT FILES"): [seat] geometry about the
 * H-point, [backrest] frame springs and inertia, [zone NAME] backrest foam
 * zones bottom to top, [cushion], [head_restraint], [contact] friction and
 * damping.  SI units except angles (degrees).  The foam law is equations
 * (1)-(5) of seat.h.
 */
#include "config.h"
#include "seat.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#define DEG (M_PI / 180.0)

/* Below this x = eps/eps_m the logarithms of (2) and (5) lose digits: series. */
#define FOAM_SERIES_X 1e-3

#define S(f) offsetof(tl_seat, f)
const tl_param tl_seat_params[] = {
	{ "name", TL_PT_NAME, "", 1, 0, 0, 0, TL_PF_REQUIRED, S(name), TL_TITLE_MAX,
	  "title of the seat" },
	{ "pivot_x", TL_PT_REAL, "m", 1, -1, 1, -0.10, TL_PF_EDITABLE, S(pivot_x), 0,
	  "recliner pivot forward of the H-point (moves the H-point in the seat)" },
	{ "pivot_z", TL_PT_REAL, "m", 1, -1, 1, -0.03, TL_PF_EDITABLE, S(pivot_z), 0,
	  "recliner pivot above the H-point" },
	{ "backrest_angle", TL_PT_REAL, "deg", DEG, -10, 60, 25, TL_PF_EDITABLE, S(back_angle), 0,
	  "backrest (torso line) angle from vertical, + reclined" },
	{ "cushion_angle", TL_PT_REAL, "deg", DEG, -10, 40, 14, TL_PF_EDITABLE, S(cushion_angle),
	  0, "cushion surface angle above horizontal, + front edge higher" },
};
const size_t tl_seat_nparams = sizeof tl_seat_params / sizeof tl_seat_params[0];

const tl_param tl_backrest_params[] = {
	{ "recliner_stiffness", TL_PT_REAL, "N m/rad", 1, 0, 1e12, 0,
	  TL_PF_REQUIRED | TL_PF_MIN_OPEN | TL_PF_EDITABLE, S(recliner_k), 0,
	  "recliner spring between seat base and base frame" },
	{ "frame_stiffness", TL_PT_REAL, "N m/rad", 1, 0, 1e12, 0,
	  TL_PF_REQUIRED | TL_PF_MIN_OPEN | TL_PF_EDITABLE, S(frame_k), 0,
	  "deformable seat frame between base frame and upper frame (in series)" },
	{ "frame_damping", TL_PT_REAL, "N m s/rad", 1, 0, 1e8, 0, TL_PF_REQUIRED | TL_PF_EDITABLE,
	  S(frame_c), 0, "damping of the backrest rotation" },
	{ "mass", TL_PT_REAL, "kg", 1, 0, 1000, 0,
	  TL_PF_REQUIRED | TL_PF_MIN_OPEN | TL_PF_EDITABLE, S(back_mass), 0,
	  "mass of the moving backrest (frame, foam, head restraint)" },
	{ "cg_distance", TL_PT_REAL, "m", 1, 0, 2, 0, TL_PF_REQUIRED | TL_PF_EDITABLE, S(back_cg),
	  0, "its centre of gravity along the backrest from the pivot" },
	{ "inertia", TL_PT_REAL, "kg m^2", 1, 0, 1000, 0,
	  TL_PF_REQUIRED | TL_PF_MIN_OPEN | TL_PF_EDITABLE, S(back_inertia), 0,
	  "moment of inertia about the pivot" },
	/* frame_model = two_body (seat.h); read by the frame check below */
	{ "frame_model", TL_PT_NAME, "", 1, 0, 0, 0, 0, S(frame_model_name), TL_FRAME_MODEL_MAX,
	  "lumped (one rigid backrest, springs in series) or two_body (base and upper frame)" },
	{ "base_frame_top", TL_PT_REAL, "m", 1, 0, 3, 0, 0, S(base_top), 0,
	  "two_body: hinge of the upper frame on the base frame, along the backrest from the pivot" },
	{ "recliner_damping", TL_PT_REAL, "N m s/rad", 1, 0, 1e8, 0, 0, S(recliner_c), 0,
	  "two_body: damping of the recliner (base frame); frame_damping is the hinge's" },
	{ "upper_mass", TL_PT_REAL, "kg", 1, 0, 1000, 0, 0, S(upper_mass), 0,
	  "two_body: mass of the upper frame with the head restraint (the base frame has the rest)" },
	{ "upper_cg_distance", TL_PT_REAL, "m", 1, 0, 3, 0, 0, S(upper_cg), 0,
	  "two_body: its centre of gravity along the backrest from the pivot" },
	{ "upper_inertia", TL_PT_REAL, "kg m^2", 1, 0, 1000, 0, 0, S(upper_inertia), 0,
	  "two_body: its moment of inertia about the pivot (at rest)" },
};
const size_t tl_backrest_nparams = sizeof tl_backrest_params / sizeof tl_backrest_params[0];

const tl_param tl_cushion_params[] = {
	{ "modulus", TL_PT_REAL, "Pa", 1, 0, 1e9, 0,
	  TL_PF_REQUIRED | TL_PF_MIN_OPEN | TL_PF_EDITABLE, S(cushion.E), 0,
	  "cushion foam Young's modulus" },
	{ "thickness", TL_PT_REAL, "m", 1, 0, 1, 0, TL_PF_REQUIRED | TL_PF_MIN_OPEN | TL_PF_EDITABLE,
	  S(cushion.t), 0, "cushion foam thickness" },
	{ "lockup_strain", TL_PT_REAL, "", 1, 0, 1, 0.95, TL_PF_MIN_OPEN | TL_PF_EDITABLE,
	  S(cushion.lockup), 0, "strain at full densification (the law's asymptote)" },
	{ "width", TL_PT_REAL, "m", 1, 0, 5, 0, TL_PF_REQUIRED | TL_PF_MIN_OPEN | TL_PF_EDITABLE,
	  S(cushion.width), 0, "cushion width (limits the occupant's contact width)" },
	{ "support", TL_PT_REAL, "N/m^3", 1, 0, 1e12, 0, TL_PF_EDITABLE, S(cushion.support), 0,
	  "base suspension stiffness per contact area, in series (0: rigid)" },
};
const size_t tl_cushion_nparams = sizeof tl_cushion_params / sizeof tl_cushion_params[0];

const tl_param tl_head_restraint_params[] = {
	{ "height", TL_PT_REAL, "m", 1, 0, 2, 0, TL_PF_REQUIRED | TL_PF_EDITABLE, S(hr_height), 0,
	  "top of the pad above the H-point, along the torso line" },
	{ "backset", TL_PT_REAL, "m", 1, 0, 0.5, 0, TL_PF_REQUIRED | TL_PF_EDITABLE, S(hr_backset),
	  0, "horizontal gap between the back of the head and the pad (see backset_posture)" },
	/* read by check_posture below */
	{ "backset_posture", TL_PT_NAME, "", 1, 0, 0, 0, 0, S(hr_posture_name), TL_FRAME_MODEL_MAX,
	  "placed (backset on the placed head) or settled (on the head settled under gravity)" },
	{ "pad_length", TL_PT_REAL, "m", 1, 0, 1, 0,
	  TL_PF_REQUIRED | TL_PF_MIN_OPEN | TL_PF_EDITABLE, S(hr_pad), 0,
	  "length of the pad face below its top" },
	{ "angle", TL_PT_REAL, "deg", DEG, -45, 60, 0, TL_PF_REQUIRED | TL_PF_EDITABLE, S(hr_angle),
	  0, "pad face angle from vertical at t = 0, + top rearward" },
	{ "modulus", TL_PT_REAL, "Pa", 1, 0, 1e9, 0,
	  TL_PF_REQUIRED | TL_PF_MIN_OPEN | TL_PF_EDITABLE, S(hr_foam.E), 0,
	  "head-restraint foam Young's modulus" },
	{ "thickness", TL_PT_REAL, "m", 1, 0, 1, 0, TL_PF_REQUIRED | TL_PF_MIN_OPEN | TL_PF_EDITABLE,
	  S(hr_foam.t), 0, "head-restraint foam thickness" },
	{ "lockup_strain", TL_PT_REAL, "", 1, 0, 1, 0.95, TL_PF_MIN_OPEN | TL_PF_EDITABLE,
	  S(hr_foam.lockup), 0, "strain at full densification" },
};
const size_t tl_head_restraint_nparams =
	sizeof tl_head_restraint_params / sizeof tl_head_restraint_params[0];

const tl_param tl_contact_params[] = {
	{ "friction", TL_PT_REAL, "", 1, 0, 2, 0, TL_PF_REQUIRED | TL_PF_EDITABLE, S(mu), 0,
	  "Coulomb friction coefficient between occupant and seat cover" },
	{ "presliding", TL_PT_REAL, "m", 1, 0, 0.1, 0.005, TL_PF_MIN_OPEN | TL_PF_EDITABLE,
	  S(z0), 0, "regularisation: tangential displacement over which friction builds up to mu N" },
	{ "damping", TL_PT_REAL, "s/m", 1, 0, 100, 0, TL_PF_REQUIRED | TL_PF_EDITABLE, S(alpha), 0,
	  "Hunt-Crossley foam damping: F = F_el (1 + damping * compression rate)" },
};
const size_t tl_contact_nparams = sizeof tl_contact_params / sizeof tl_contact_params[0];
#undef S

#define Z(f) offsetof(tl_seat_zone, f)
const tl_param tl_zone_params[] = {
	{ "s_min", TL_PT_REAL, "m", 1, -1, 3, 0, TL_PF_REQUIRED | TL_PF_EDITABLE, Z(s_min), 0,
	  "lower end of the zone along the backrest from the pivot" },
	{ "s_max", TL_PT_REAL, "m", 1, -1, 3, 0, TL_PF_REQUIRED | TL_PF_EDITABLE, Z(s_max), 0,
	  "upper end of the zone" },
	{ "modulus", TL_PT_REAL, "Pa", 1, 0, 1e9, 0,
	  TL_PF_REQUIRED | TL_PF_MIN_OPEN | TL_PF_EDITABLE, Z(foam.E), 0,
	  "backrest foam Young's modulus" },
	{ "thickness", TL_PT_REAL, "m", 1, 0, 1, 0, TL_PF_REQUIRED | TL_PF_MIN_OPEN | TL_PF_EDITABLE,
	  Z(foam.t), 0, "foam thickness" },
	{ "lockup_strain", TL_PT_REAL, "", 1, 0, 1, 0.95, TL_PF_MIN_OPEN | TL_PF_EDITABLE,
	  Z(foam.lockup), 0, "strain at full densification" },
	{ "width", TL_PT_REAL, "m", 1, 0, 5, 0, TL_PF_REQUIRED | TL_PF_MIN_OPEN | TL_PF_EDITABLE,
	  Z(foam.width), 0, "zone width (limits the occupant's contact width)" },
	{ "support", TL_PT_REAL, "N/m^3", 1, 0, 1e12, 0, TL_PF_EDITABLE, Z(foam.support), 0,
	  "backrest suspension stiffness per contact area, in series (0: rigid)" },
};
const size_t tl_zone_nparams = sizeof tl_zone_params / sizeof tl_zone_params[0];
#undef Z

int
tl_seat_zone_upper(const tl_seat *s, int i)
{
	return s->frame_model == TL_FRAME_TWO_BODY && s->zone[i].s_min >= s->base_top - 1e-12;
}

void
tl_seat_base_frame(const tl_seat *s, double *m, double *cg, double *inertia)
{
	double m1 = s->back_mass - s->upper_mass;

	*m = m1;
	*cg = m1 > 0.0 ? (s->back_mass * s->back_cg - s->upper_mass * s->upper_cg) / m1 : 0.0;
	*inertia = s->back_inertia - s->upper_inertia;
}

/*
 * frame_model and, for two_body, the split: the hinge inside the backrest,
 * no zone across it, an upper frame that is a body (inertia about its CG
 * >= 0) and a base frame left with a mass >= 0, an inertia about the pivot
 * > 0 and >= m c^2 (the rest of a real body).  line: the [backrest]
 * section's line (0: in memory).
 */
static tl_status
check_frame(tl_seat *s, const char *file, int line, tl_error *err)
{
	double m1, c1, I1;
	int at = s->frame_model_line ? s->frame_model_line : line;

	if (s->frame_model_name[0] == '\0' || strcmp(s->frame_model_name, "lumped") == 0)
		s->frame_model = TL_FRAME_LUMPED;
	else if (strcmp(s->frame_model_name, "two_body") == 0)
		s->frame_model = TL_FRAME_TWO_BODY;
	else
		return tl_error_at(err, TL_ERR_INVALID, file, at,
				   "[backrest]: frame_model = '%s' (expected lumped or two_body)",
				   s->frame_model_name);
	if (s->frame_model != TL_FRAME_TWO_BODY)
		return TL_OK;
	if (!(s->base_top > 0.0) || !(s->upper_mass > 0.0) || !(s->upper_inertia > 0.0))
		return tl_error_at(err, TL_ERR_INVALID, file, at,
				   "[backrest]: frame_model = two_body needs base_frame_top, "
				   "upper_mass and upper_inertia > 0");
	for (int i = 0; i < s->nzones; i++)
		if (s->zone[i].s_min < s->base_top - 1e-12 && s->zone[i].s_max > s->base_top + 1e-12)
			return tl_error_at(err, TL_ERR_INVALID, file, s->zone[i].line,
					   "zone '%s' (%.3g to %.3g m) straddles base_frame_top = "
					   "%.3g m: a zone lies on one frame", s->zone[i].name,
					   s->zone[i].s_min, s->zone[i].s_max, s->base_top);
	if (s->upper_inertia < s->upper_mass * s->upper_cg * s->upper_cg * (1.0 - 1e-9))
		return tl_error_at(err, TL_ERR_INVALID, file, at,
				   "[backrest]: upper_inertia %.4g kg m^2 is below upper_mass x "
				   "upper_cg_distance^2 = %.4g (no such body)", s->upper_inertia,
				   s->upper_mass * s->upper_cg * s->upper_cg);
	tl_seat_base_frame(s, &m1, &c1, &I1);
	if (m1 < 0.0 || !(I1 > 0.0) || I1 < m1 * c1 * c1 * (1.0 - 1e-9))
		return tl_error_at(err, TL_ERR_INVALID, file, at,
				   "[backrest]: the base frame left by the upper frame (mass %.4g kg, "
				   "CG %.4g m, inertia %.4g kg m^2 about the pivot) is no body: "
				   "upper_mass <= mass, upper_inertia < inertia", m1, c1, I1);
	return TL_OK;
}

/* [head_restraint] backset_posture (seat.h); line: the section's (0: in memory). */
static tl_status
check_posture(tl_seat *s, const char *file, int line, tl_error *err)
{
	if (s->hr_posture_name[0] == '\0' || strcmp(s->hr_posture_name, "placed") == 0)
		s->hr_posture = TL_BACKSET_PLACED;
	else if (strcmp(s->hr_posture_name, "settled") == 0)
		s->hr_posture = TL_BACKSET_SETTLED;
	else
		return tl_error_at(err, TL_ERR_INVALID, file,
				   s->hr_posture_line ? s->hr_posture_line : line,
				   "[head_restraint]: backset_posture = '%s' (expected placed or "
				   "settled)", s->hr_posture_name);
	return TL_OK;
}

double
tl_seat_back_stiffness(const tl_seat *s)
{
	return 1.0 / (1.0 / s->recliner_k + 1.0 / s->frame_k);
}

/* Zones ascend along the backrest and do not overlap. */
static tl_status
check_zones(const tl_seat *s, const char *file, tl_error *err)
{
	for (int i = 0; i < s->nzones; i++) {
		const tl_seat_zone *z = &s->zone[i];
		if (!(z->s_max > z->s_min))
			return tl_error_at(err, TL_ERR_INVALID, file, z->line,
					   "zone '%s': s_max must be > s_min", z->name);
		for (int j = 0; j < i; j++) {
			if (strcmp(s->zone[j].name, z->name) == 0)
				return tl_error_at(err, TL_ERR_INVALID, file, z->line,
						   "duplicate zone name '%s'", z->name);
		}
		if (i > 0 && z->s_min < s->zone[i - 1].s_max - 1e-12)
			return tl_error_at(err, TL_ERR_INVALID, file, z->line,
					   "zone '%s' overlaps zone '%s' (list zones bottom to top)",
					   z->name, s->zone[i - 1].name);
	}
	return TL_OK;
}

const tl_seat_section tl_seat_sections[] = {
	{ "seat", tl_seat_params, &tl_seat_nparams },
	{ "backrest", tl_backrest_params, &tl_backrest_nparams },
	{ "cushion", tl_cushion_params, &tl_cushion_nparams },
	{ "head_restraint", tl_head_restraint_params, &tl_head_restraint_nparams },
	{ "contact", tl_contact_params, &tl_contact_nparams },
	{ NULL, tl_zone_params, &tl_zone_nparams },
};
const size_t tl_seat_nsections = sizeof tl_seat_sections / sizeof tl_seat_sections[0];
_Static_assert(sizeof tl_seat_sections / sizeof tl_seat_sections[0] == TL_SEAT_NFIXED + 1,
	       "TL_SEAT_NFIXED counts the rows before the zones'");

tl_status
tl_seat_from_ini(const tl_ini *doc, tl_seat *s, tl_error *err)
{
	const tl_seat_section *fixed = tl_seat_sections;
	enum { NFIXED = TL_SEAT_NFIXED };
	int seen[NFIXED] = { 0 };
	const char *file = doc->filename;
	tl_status st;

	memset(s, 0, sizeof *s);
	for (size_t i = 0; i < doc->nsections; i++) {
		const tl_ini_section *sec = &doc->sections[i];
		size_t k;

		if (strcmp(sec->type, "zone") == 0) {
			tl_seat_zone *z;
			char what[TL_NAME_MAX + 16];

			st = tl_ini_check_named(sec, file, s->nzones, TL_SEAT_MAX_ZONES, TL_NAME_MAX,
						err);
			if (st != TL_OK)
				return st;
			z = &s->zone[s->nzones];
			memcpy(z->name, sec->label, strlen(sec->label) + 1);
			z->line = sec->line;
			snprintf(what, sizeof what, "zone '%s'", z->name);
			st = tl_params_apply(tl_zone_params, tl_zone_nparams, sec, file, what, z, err);
			if (st != TL_OK)
				return st;
			s->nzones++;
			continue;
		}
		for (k = 0; k < NFIXED; k++)
			if (strcmp(sec->type, fixed[k].type) == 0)
				break;
		if (k == NFIXED)
			return tl_error_at(err, TL_ERR_INVALID, file, sec->line,
					   "unknown section [%s] (expected [seat], [backrest], "
					   "[zone NAME], [cushion], [head_restraint] or [contact])",
					   sec->type);
		if (sec->label[0] != '\0')
			return tl_error_at(err, TL_ERR_INVALID, file, sec->line,
					   "[%s] takes no label (got '%s')", sec->type, sec->label);
		if (seen[k])
			return tl_error_at(err, TL_ERR_INVALID, file, sec->line,
					   "duplicate [%s] section (first on line %d)", sec->type,
					   seen[k]);
		seen[k] = sec->line;
		if (fixed[k].table == tl_head_restraint_params && tl_ini_find(sec, "height"))
			s->hr_height_line = tl_ini_find(sec, "height")->line;
		if (fixed[k].table == tl_head_restraint_params && tl_ini_find(sec, "backset"))
			s->hr_backset_line = tl_ini_find(sec, "backset")->line;
		if (fixed[k].table == tl_head_restraint_params && tl_ini_find(sec, "backset_posture"))
			s->hr_posture_line = tl_ini_find(sec, "backset_posture")->line;
		if (fixed[k].table == tl_backrest_params && tl_ini_find(sec, "frame_model"))
			s->frame_model_line = tl_ini_find(sec, "frame_model")->line;
		{
			char what[32];
			snprintf(what, sizeof what, "[%s]", sec->type);
			st = tl_params_apply(fixed[k].table, *fixed[k].n, sec, file, what, s, err);
			if (st != TL_OK)
				return st;
		}
	}
	for (size_t k = 0; k < NFIXED; k++)
		if (!seen[k])
			return tl_error_at(err, TL_ERR_INVALID, file, 1, "missing [%s] section",
					   fixed[k].type);
	if (s->nzones == 0)
		return tl_error_at(err, TL_ERR_INVALID, file, seen[1], "no [zone NAME] sections");
	st = check_zones(s, file, err);
	if (st == TL_OK)
		st = check_frame(s, file, seen[1], err);
	if (st == TL_OK)
		st = check_posture(s, file, seen[3], err);
	if (st != TL_OK)
		return st;
	snprintf(s->path, sizeof s->path, "%s", file);
	return TL_OK;
}

tl_status
tl_seat_read(const char *path, tl_seat *s, tl_error *err)
{
	tl_ini *doc;
	tl_status st;

	st = tl_ini_parse_file(path, &doc, err);
	if (st != TL_OK)
		return st;
	st = tl_seat_from_ini(doc, s, err);
	tl_ini_free(doc);
	return st;
}

tl_status
tl_seat_validate(const tl_seat *s, tl_error *err)
{
	tl_status st;

	if ((st = tl_params_check(tl_seat_params, tl_seat_nparams, s, "[seat]", err)) ||
	    (st = tl_params_check(tl_backrest_params, tl_backrest_nparams, s, "[backrest]", err)) ||
	    (st = tl_params_check(tl_cushion_params, tl_cushion_nparams, s, "[cushion]", err)) ||
	    (st = tl_params_check(tl_head_restraint_params, tl_head_restraint_nparams, s,
			      "[head_restraint]", err)) ||
	    (st = tl_params_check(tl_contact_params, tl_contact_nparams, s, "[contact]", err)))
		return st;
	if (s->nzones < 1 || s->nzones > TL_SEAT_MAX_ZONES)
		return tl_error_set(err, TL_ERR_INVALID, "seat needs 1 to %d zones",
				    TL_SEAT_MAX_ZONES);
	for (int i = 0; i < s->nzones; i++) {
		char what[TL_NAME_MAX + 16];
		snprintf(what, sizeof what, "zone '%s'", s->zone[i].name);
		if ((st = tl_params_check(tl_zone_params, tl_zone_nparams, &s->zone[i], what, err)))
			return st;
	}
	if ((st = check_zones(s, NULL, err)) != TL_OK)
		return st;
	{
		tl_seat copy = *s;   /* the checks parse the names into the (const) seat's copy */
		copy.frame_model_line = 0;
		copy.hr_posture_line = 0;
		st = check_frame(&copy, NULL, 0, err);
		return st == TL_OK ? check_posture(&copy, NULL, 0, err) : st;
	}
}

/* ---- foam law ------------------------------------------------------ */

/*
 * The law with its continuation (seat.h): below x_c = TL_FOAM_CAP of the
 * lock-up strain, (1)-(2) and (5); beyond, the stress goes on along its
 * tangent, sigma = sigma_c + E_t (eps - eps_c), E_t = E/(1 - x_c)^2, and the
 * energies by integrating that.  The cap values of one foam:
 */
typedef struct cap {
	double eps, sigma, Et, W, I;   /* eps_c, sigma_c, E_t, W(eps_c), int_0^eps_c W */
} cap;

/* g(x) = -ln(1-x) - x = sum_{k>=2} x^k/k */
static double
g_log(double x)
{
	if (x < FOAM_SERIES_X)
		return x * x * (0.5 + x * (1.0 / 3.0 + x * (0.25 + x * 0.2)));
	return -log1p(-x) - x;
}

/* h(x) = (1-x) ln(1-x) + x - x^2/2 = sum_{k>=3} x^k/(k(k-1)) */
static double
h_log(double x)
{
	if (x < FOAM_SERIES_X)
		return x * x * x * (1.0 / 6.0 + x * (1.0 / 12.0 + x * (1.0 / 20.0)));
	return (1.0 - x) * log1p(-x) + x - 0.5 * x * x;
}

/* The cap's strain, stress and tangent (cheap), and with energies = 1 its
 * energies too (two logarithms: only past the cap). */
static void
cap_values(const tl_foam *f, int energies, cap *c)
{
	const double xc = TL_FOAM_CAP, em = f->lockup;

	c->eps = xc * em;
	c->sigma = f->E * c->eps / (1.0 - xc);
	c->Et = f->E / ((1.0 - xc) * (1.0 - xc));
	c->W = c->I = 0.0;
	if (energies) {
		c->W = f->E * em * em * g_log(xc);
		c->I = f->E * em * em * em * h_log(xc);
	}
}

double
tl_foam_stress(const tl_foam *f, double eps)
{
	double x = eps / f->lockup;
	cap c;

	if (eps <= 0.0)
		return 0.0;
	if (x <= TL_FOAM_CAP)
		return f->E * eps / (1.0 - x);   /* (1) */
	cap_values(f, 0, &c);
	return c.sigma + c.Et * (eps - c.eps);
}

double
tl_foam_energy_density(const tl_foam *f, double eps)
{
	double x = eps / f->lockup, d;
	cap c;

	if (eps <= 0.0)
		return 0.0;
	if (x <= TL_FOAM_CAP)
		return f->E * f->lockup * f->lockup * g_log(x);   /* (2) */
	cap_values(f, 1, &c);
	d = eps - c.eps;
	return c.W + d * (c.sigma + 0.5 * c.Et * d);
}

/* int_0^eps W(e) de, J/m^3 (the sphere's energy per 2 pi R t^2) */
static double
energy_integral(const tl_foam *f, double eps)
{
	double x = eps / f->lockup, d;
	cap c;

	if (eps <= 0.0)
		return 0.0;
	if (x <= TL_FOAM_CAP)
		return f->E * f->lockup * f->lockup * f->lockup * h_log(x);
	cap_values(f, 1, &c);
	d = eps - c.eps;
	return c.I + d * (c.W + d * (0.5 * c.sigma + d * c.Et / 6.0));
}

void
tl_foam_column_prepare(const tl_foam *f, double A, tl_foam_col *c)
{
	c->f = f;
	c->A = A;
	c->a = f->E * A;
	c->K = c->Ek = c->thr = 0.0;
	if (f->support > 0.0) {
		cap cp;
		cap_values(f, 0, &cp);
		c->K = f->support * A;
		c->thr = f->t * cp.eps + A * cp.sigma / c->K;
		c->Ek = f->E / f->support;
	}
}

double
tl_foam_column_at(const tl_foam_col *c, double delta, double *U, double *eps_out)
{
	const tl_foam *f = c->f;
	const double A = c->A, a = c->a;
	double F, eps;

	if (delta <= 0.0) {
		if (U)
			*U = 0.0;
		if (eps_out)
			*eps_out = 0.0;
		return 0.0;
	}
	if (f->support <= 0.0) {
		eps = delta / f->t;
		F = A * tl_foam_stress(f, eps);
		if (U)
			*U = A * f->t * tl_foam_energy_density(f, eps);
	} else {
		double K = c->K;
		if (delta <= c->thr) {
			/* (3) per unit area (F is proportional to A): positive root,
			 * rationalised so that it never cancels */
			double Ek = c->Ek;
			double B = f->t + Ek - delta / f->lockup;
			F = 2.0 * delta * a / (B + sqrt(B * B + 4.0 * delta * Ek / f->lockup));
			if (U == NULL && eps_out == NULL)
				return F;
			eps = F / (a + F / f->lockup);
		} else {
			/* the continuation in series: F = A (sigma_c + E_t (eps - eps_c)),
			 * delta = t eps + F/K, linear in F */
			cap cp;
			cap_values(f, 0, &cp);
			F = A * (cp.sigma + cp.Et * (delta / f->t - cp.eps)) /
			    (1.0 + A * cp.Et / (K * f->t));
			eps = cp.eps + (F / A - cp.sigma) / cp.Et;
		}
		if (U)
			*U = A * f->t * tl_foam_energy_density(f, eps) + 0.5 * F * F / K;
	}
	if (eps_out)
		*eps_out = eps;
	return F;
}

double
tl_foam_column(const tl_foam *f, double A, double delta, double *U, double *eps_out)
{
	tl_foam_col c;

	tl_foam_column_prepare(f, A, &c);
	return tl_foam_column_at(&c, delta, U, eps_out);
}

double
tl_foam_sphere(const tl_foam *f, double R, double delta, double *U)
{
	if (delta <= 0.0) {
		if (U)
			*U = 0.0;
		return 0.0;
	}
	if (U)
		*U = 2.0 * M_PI * R * f->t * f->t * energy_integral(f, delta / f->t);   /* (5) */
	return 2.0 * M_PI * R * f->t * tl_foam_energy_density(f, delta / f->t);   /* (4) */
}
