/*
 * model.c - read, check, format and save the segment-chain model (model.h).
 *
 * File layout (man/torsolab-model.5):
 *   [model]            name, gravity, optional targets and reference
 *   [segment NAME]     one per segment, bottom to top; carries its lower joint
 * Section and key names are fixed by the tables below; the same tables feed
 * the TUI's editor and the manual.
 */
#include "config.h"
#include "model.h"
#include "fileio.h"
#include "strbuf.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG (M_PI / 180.0)

#define SEG(f) offsetof(tl_segment, f)
const tl_param tl_segment_params[] = {
	{ "joint", TL_PT_NAME, "", 1, 0, 0, 0, TL_PF_REQUIRED, SEG(joint), TL_NAME_MAX,
	  "name of the joint at the segment's lower end" },
	{ "stiffness", TL_PT_REAL, "N m/rad", 1, 0, 1e9, 0,
	  TL_PF_REQUIRED | TL_PF_EDITABLE | TL_PF_JOINT,
	  SEG(k), 0, "rotational stiffness of the lower joint" },
	{ "damping", TL_PT_REAL, "N m s/rad", 1, 0, 1e7, 0,
	  TL_PF_REQUIRED | TL_PF_EDITABLE | TL_PF_JOINT,
	  SEG(c), 0, "rotational damping of the lower joint" },
	{ "stiffness_min", TL_PT_REAL, "N m/rad", 1, 0, 1e9, 0, TL_PF_JOINT, SEG(k_min), 0,
	  "lowest plausible stiffness, a bound for identification (0: not given)" },
	{ "stiffness_max", TL_PT_REAL, "N m/rad", 1, 0, 1e9, 0, TL_PF_JOINT, SEG(k_max), 0,
	  "highest plausible stiffness, a bound for identification (0: not given)" },
	{ "damping_min", TL_PT_REAL, "N m s/rad", 1, 0, 1e7, 0, TL_PF_JOINT, SEG(c_min), 0,
	  "lowest plausible damping, a bound for identification (0: not given)" },
	{ "damping_max", TL_PT_REAL, "N m s/rad", 1, 0, 1e7, 0, TL_PF_JOINT, SEG(c_max), 0,
	  "highest plausible damping, a bound for identification (0: not given)" },
	{ "locked", TL_PT_BOOL, "", 1, 0, 1, 0, TL_PF_REQUIRED | TL_PF_EDITABLE | TL_PF_JOINT,
	  SEG(locked), 0,
	  "yes: the lower joint is rigid and removes its degree of freedom" },
	{ "mass", TL_PT_REAL, "kg", 1, TL_MASS_MIN, TL_MASS_MAX, 0, TL_PF_REQUIRED | TL_PF_EDITABLE,
	  SEG(m), 0, "segment mass" },
	{ "inertia", TL_PT_REAL, "kg m^2", 1, TL_INERTIA_MIN, TL_INERTIA_MAX, 0,
	  TL_PF_REQUIRED | TL_PF_EDITABLE, SEG(J), 0,
	  "moment of inertia about the CG, sagittal (y) axis" },
	{ "length", TL_PT_REAL, "m", 1, 0, 5, 0, TL_PF_REQUIRED | TL_PF_MIN_OPEN, SEG(L), 0,
	  "distance from the lower to the upper joint" },
	{ "angle", TL_PT_REAL, "deg", DEG, -180, 180, 0, TL_PF_REQUIRED, SEG(angle), 0,
	  "posture: inclination of the axis from vertical, + tilts the top rearward" },
	{ "cg_axial", TL_PT_REAL, "m", 1, -5, 5, 0, TL_PF_REQUIRED, SEG(cg_axial), 0,
	  "CG distance along the axis from the lower joint" },
	{ "cg_anterior", TL_PT_REAL, "m", 1, -5, 5, 0, TL_PF_REQUIRED, SEG(cg_anterior), 0,
	  "CG distance forward of the axis" },
	/* occupant keys of the rear impact, optional */
	{ "car_angle", TL_PT_REAL, "deg", DEG, -180, 180, 0, 0, SEG(car_angle), 0,
	  "posture in the car seat (default: angle); torso segments with a back line "
	  "are re-solved against the backrest, this is their first guess" },
	{ "back_depth", TL_PT_REAL, "m", 1, 0, 1, 0, TL_PF_EDITABLE, SEG(back_depth), 0,
	  "back contact line behind the axis (0: the segment does not touch the backrest)" },
	{ "back_width", TL_PT_REAL, "m", 1, 0, 2, 0.30, TL_PF_EDITABLE, SEG(back_width), 0,
	  "contact width of the back line" },
	{ "back_points", TL_PT_REAL, "", 1, 1, 16, 3, 0, SEG(back_points), 0,
	  "sample points on the back line (whole number)" },
	{ "occiput_radius", TL_PT_REAL, "m", 1, 0, 1, 0, TL_PF_EDITABLE, SEG(occiput_radius), 0,
	  "radius of the back-of-head contact circle (0: none)" },
	{ "occiput_axial", TL_PT_REAL, "m", 1, -5, 5, 0, 0, SEG(occiput_axial), 0,
	  "centre of that circle along the axis from the lower joint" },
	{ "occiput_anterior", TL_PT_REAL, "m", 1, -5, 5, 0, 0, SEG(occiput_anterior), 0,
	  "centre of that circle forward of the axis" },
	/* end stops of the lower joint, rear impact only, optional */
	{ "rom_extension", TL_PT_REAL, "deg", DEG, 0, 180, 0, TL_PF_JOINT, SEG(rom_ext), 0,
	  "impact: range of the lower joint in extension from the car posture, "
	  "beyond it the end stop (0: no stop)" },
	{ "rom_flexion", TL_PT_REAL, "deg", DEG, 0, 180, 0, TL_PF_JOINT, SEG(rom_flex), 0,
	  "impact: range of the lower joint in flexion from the car posture, "
	  "beyond it the end stop (0: no stop)" },
	{ "stop_stiffness", TL_PT_REAL, "N m/rad^2", 1, 0, 1e7, 0, TL_PF_JOINT, SEG(stop_k), 0,
	  "impact: end-stop law M = k e^2 beyond the range (e: overshoot, rad)" },
	{ "stop_damping", TL_PT_REAL, "s/rad", 1, 0, 100, 0, TL_PF_JOINT, SEG(stop_d), 0,
	  "impact: end-stop damping, M = k e^2 (1 + d e') (Hunt-Crossley)" },
};
const size_t tl_segment_nparams = sizeof tl_segment_params / sizeof tl_segment_params[0];
#undef SEG

#define PEL(f) offsetof(tl_pelvis, f)
const tl_param tl_pelvis_params[] = {
	{ "mass", TL_PT_REAL, "kg", 1, TL_MASS_MIN, TL_MASS_MAX, 0, TL_PF_REQUIRED | TL_PF_EDITABLE,
	  PEL(m), 0, "pelvis mass" },
	{ "inertia", TL_PT_REAL, "kg m^2", 1, TL_INERTIA_MIN, TL_INERTIA_MAX, 0,
	  TL_PF_REQUIRED | TL_PF_EDITABLE, PEL(J), 0,
	  "pelvis moment of inertia about its CG" },
	{ "cg_x", TL_PT_REAL, "m", 1, -2, 2, 0, TL_PF_REQUIRED, PEL(cg_x), 0,
	  "CG forward of the H-point (placed posture)" },
	{ "cg_z", TL_PT_REAL, "m", 1, -2, 2, 0, TL_PF_REQUIRED, PEL(cg_z), 0,
	  "CG above the H-point" },
	{ "s2_x", TL_PT_REAL, "m", 1, -2, 2, 0, TL_PF_REQUIRED, PEL(s2_x), 0,
	  "first joint (S2) forward of the H-point" },
	{ "s2_z", TL_PT_REAL, "m", 1, -2, 2, 0, TL_PF_REQUIRED, PEL(s2_z), 0,
	  "first joint (S2) above the H-point" },
	{ "buttock_x0", TL_PT_REAL, "m", 1, -2, 2, 0, TL_PF_REQUIRED, PEL(buttock_x0), 0,
	  "rear end of the buttock contact line, forward of the H-point" },
	{ "buttock_z0", TL_PT_REAL, "m", 1, -2, 2, 0, TL_PF_REQUIRED, PEL(buttock_z0), 0,
	  "rear end of the buttock contact line, above the H-point" },
	{ "buttock_x1", TL_PT_REAL, "m", 1, -2, 2, 0, TL_PF_REQUIRED, PEL(buttock_x1), 0,
	  "front end of the buttock contact line" },
	{ "buttock_z1", TL_PT_REAL, "m", 1, -2, 2, 0, TL_PF_REQUIRED, PEL(buttock_z1), 0,
	  "front end of the buttock contact line" },
	{ "buttock_width", TL_PT_REAL, "m", 1, 0, 2, 0, TL_PF_REQUIRED | TL_PF_MIN_OPEN,
	  PEL(buttock_width), 0, "contact width of the buttocks" },
	{ "buttock_points", TL_PT_REAL, "", 1, 1, 16, 3, 0, PEL(buttock_points), 0,
	  "sample points on the buttock line (whole number)" },
	{ "back_x0", TL_PT_REAL, "m", 1, -2, 2, 0, 0, PEL(back_x0), 0,
	  "lower end of the pelvis back line (sacrum, buttocks) against the backrest" },
	{ "back_z0", TL_PT_REAL, "m", 1, -2, 2, 0, 0, PEL(back_z0), 0,
	  "lower end of the pelvis back line, above the H-point" },
	{ "back_x1", TL_PT_REAL, "m", 1, -2, 2, 0, 0, PEL(back_x1), 0,
	  "upper end of the pelvis back line" },
	{ "back_z1", TL_PT_REAL, "m", 1, -2, 2, 0, 0, PEL(back_z1), 0,
	  "upper end of the pelvis back line" },
	{ "back_width", TL_PT_REAL, "m", 1, 0, 2, 0.30, 0, PEL(back_width), 0,
	  "contact width of the pelvis back line" },
	{ "back_points", TL_PT_REAL, "", 1, 0, 16, 0, 0, PEL(back_points), 0,
	  "sample points on the pelvis back line (0: none)" },
};
const size_t tl_pelvis_nparams = sizeof tl_pelvis_params / sizeof tl_pelvis_params[0];
#undef PEL

#define LIMB(f) offsetof(tl_limb, f)
const tl_param tl_limb_params[] = {
	{ "body", TL_PT_NAME, "", 1, 0, 0, 0, TL_PF_REQUIRED, LIMB(body), TL_NAME_MAX,
	  "body carrying the limb: pelvis or a segment name" },
	{ "attach_axial", TL_PT_REAL, "m", 1, -2, 2, 0, TL_PF_REQUIRED, LIMB(attach_axial), 0,
	  "attachment point along the body axis (pelvis: above the H-point)" },
	{ "attach_anterior", TL_PT_REAL, "m", 1, -2, 2, 0, TL_PF_REQUIRED, LIMB(attach_anterior), 0,
	  "attachment point forward of the body axis (pelvis: forward of the H-point)" },
	{ "cg_dx", TL_PT_REAL, "m", 1, -2, 2, 0, TL_PF_REQUIRED, LIMB(cg_dx), 0,
	  "limb CG forward of the attachment point (placed posture)" },
	{ "cg_dz", TL_PT_REAL, "m", 1, -2, 2, 0, TL_PF_REQUIRED, LIMB(cg_dz), 0,
	  "limb CG above the attachment point" },
	{ "mass", TL_PT_REAL, "kg", 1, TL_MASS_MIN, TL_MASS_MAX, 0, TL_PF_REQUIRED | TL_PF_EDITABLE,
	  LIMB(m), 0, "limb mass" },
	{ "inertia", TL_PT_REAL, "kg m^2", 1, TL_INERTIA_MIN, TL_INERTIA_MAX, 0,
	  TL_PF_REQUIRED | TL_PF_EDITABLE, LIMB(J), 0,
	  "limb moment of inertia about its own CG" },
	{ "contact_points", TL_PT_REAL, "", 1, 0, 16, 0, 0, LIMB(contact_points), 0,
	  "sample points of a cushion contact line (0: none)" },
	{ "contact_x0", TL_PT_REAL, "m", 1, -2, 2, 0, 0, LIMB(contact_x0), 0,
	  "contact line start, forward of the attachment point" },
	{ "contact_z0", TL_PT_REAL, "m", 1, -2, 2, 0, 0, LIMB(contact_z0), 0,
	  "contact line start, above the attachment point" },
	{ "contact_x1", TL_PT_REAL, "m", 1, -2, 2, 0, 0, LIMB(contact_x1), 0,
	  "contact line end, forward of the attachment point" },
	{ "contact_z1", TL_PT_REAL, "m", 1, -2, 2, 0, 0, LIMB(contact_z1), 0,
	  "contact line end, above the attachment point" },
	{ "contact_width", TL_PT_REAL, "m", 1, 0, 2, 0, 0, LIMB(contact_width), 0,
	  "contact width of that line" },
	{ "hinge", TL_PT_BOOL, "", 1, 0, 1, 0, TL_PF_EDITABLE, LIMB(hinge), 0,
	  "yes: the limb turns about its attachment point; no: fixed to its body" },
	{ "hinge_stiffness", TL_PT_REAL, "N m/rad", 1, 0, 1e6, 0, TL_PF_EDITABLE, LIMB(hinge_k), 0,
	  "rotational spring of the hinge, neutral at the placed posture" },
	{ "hinge_damping", TL_PT_REAL, "N m s/rad", 1, 0, 1e5, 0, TL_PF_EDITABLE, LIMB(hinge_c), 0,
	  "rotational dashpot of the hinge" },
};
const size_t tl_limb_nparams = sizeof tl_limb_params / sizeof tl_limb_params[0];
#undef LIMB

#define MOD(f) offsetof(tl_model, f)
const tl_param tl_model_params[] = {
	{ "name", TL_PT_NAME, "", 1, 0, 0, 0, TL_PF_REQUIRED, MOD(name), TL_TITLE_MAX,
	  "title of the model" },
	{ "gravity", TL_PT_REAL, "m/s^2", 1, 0, 100, 0, TL_PF_REQUIRED | TL_PF_EDITABLE,
	  MOD(gravity), 0, "gravitational acceleration; 0 switches gravity off" },
	{ "gravity_stiffness", TL_PT_BOOL, "", 1, 0, 1, 1, 0, MOD(gravity_stiffness), 0,
	  "linear model: yes adds gravity's geometric stiffness (full Hessian); "
	  "no is the paper's eq. 1 (cos psi = 1)" },
	{ "targets", TL_PT_TEXT, "", 1, 0, 0, 0, 0, MOD(targets), TL_PATH_MAX,
	  "modal targets file (experiment) shown beside the modes" },
	{ "reference", TL_PT_TEXT, "", 1, 0, 0, 0, 0, MOD(reference), TL_PATH_MAX,
	  "published model's modes file shown beside the modes" },
};
const size_t tl_model_nparams = sizeof tl_model_params / sizeof tl_model_params[0];
#undef MOD

int
tl_model_find_joint(const tl_model *m, const char *joint)
{
	for (int i = 0; i < m->nseg; i++)
		if (strcmp(m->seg[i].joint, joint) == 0)
			return i;
	return -1;
}

int
tl_model_find_segment(const tl_model *m, const char *name)
{
	for (int i = 0; i < m->nseg; i++)
		if (strcmp(m->seg[i].name, name) == 0)
			return i;
	return -1;
}

double
tl_model_mass(const tl_model *m)
{
	double sum = 0.0;

	for (int i = 0; i < m->nseg; i++)
		sum += m->seg[i].m;
	return sum;
}

int
tl_model_ndof(const tl_model *m)
{
	int n = 0;

	for (int i = 0; i < m->nseg; i++)
		n += !m->seg[i].locked;
	return n;
}

/* Names must be unique among segments and among joints (line is where to blame). */
static tl_status
check_names(const tl_model *m, int i, const char *file, tl_error *err)
{
	const tl_segment *s = &m->seg[i];

	if (!tl_ini_valid_name(s->joint, sizeof s->joint))
		return tl_error_at(err, TL_ERR_INVALID, file, s->line,
				   "segment '%s': joint name '%s' may only use letters, digits, _ - .",
				   s->name, s->joint);
	for (int j = 0; j < i; j++) {
		if (strcmp(m->seg[j].name, s->name) == 0)
			return tl_error_at(err, TL_ERR_INVALID, file, s->line,
					   "duplicate segment name '%s' (first on line %d)", s->name,
					   m->seg[j].line);
		if (strcmp(m->seg[j].joint, s->joint) == 0)
			return tl_error_at(err, TL_ERR_INVALID, file, s->line,
					   "duplicate joint name '%s' (first in segment '%s')", s->joint,
					   m->seg[j].name);
	}
	return TL_OK;
}

/* A plausible range, when both ends are given, must not be empty. */
static tl_status
check_ranges(const tl_segment *s, const char *file, tl_error *err)
{
	if (s->k_max > 0 && s->k_min > s->k_max)
		return tl_error_at(err, TL_ERR_INVALID, file, s->line,
				   "segment '%s': stiffness_min %g exceeds stiffness_max %g", s->name,
				   s->k_min, s->k_max);
	if (s->c_max > 0 && s->c_min > s->c_max)
		return tl_error_at(err, TL_ERR_INVALID, file, s->line,
				   "segment '%s': damping_min %g exceeds damping_max %g", s->name,
				   s->c_min, s->c_max);
	if ((s->rom_ext > 0 || s->rom_flex > 0) && !(s->stop_k > 0))
		return tl_error_at(err, TL_ERR_INVALID, file, s->line,
				   "segment '%s': rom_extension or rom_flexion needs stop_stiffness "
				   "(the end-stop law)",
				   s->name);
	if ((s->stop_k > 0 || s->stop_d > 0) && !(s->rom_ext > 0 || s->rom_flex > 0))
		return tl_error_at(err, TL_ERR_INVALID, file, s->line,
				   "segment '%s': stop_stiffness and stop_damping need rom_extension "
				   "or rom_flexion (the range the stop ends)",
				   s->name);
	return TL_OK;
}

tl_status
tl_model_from_ini(const tl_ini *doc, tl_model *m, tl_error *err)
{
	const char *file = doc->filename;
	int have_model = 0;
	tl_status st;

	memset(m, 0, sizeof *m);
	for (size_t i = 0; i < doc->nsections; i++) {
		const tl_ini_section *sec = &doc->sections[i];

		if (strcmp(sec->type, "model") == 0) {
			if (sec->label[0] != '\0')
				return tl_error_at(err, TL_ERR_INVALID, file, sec->line,
						   "[model] takes no label (got '%s')", sec->label);
			if (have_model)
				return tl_error_at(err, TL_ERR_INVALID, file, sec->line,
						   "duplicate [model] section (first on line %d)",
						   have_model);
			have_model = sec->line;
			st = tl_params_apply(tl_model_params, tl_model_nparams, sec, file, "[model]", m,
					     err);
			if (st != TL_OK)
				return st;
		} else if (strcmp(sec->type, "segment") == 0) {
			tl_segment *s;
			char what[TL_NAME_MAX + 16];

			st = tl_ini_check_named(sec, file, m->nseg, TL_MAX_SEGMENTS, TL_NAME_MAX, err);
			if (st != TL_OK)
				return st;
			s = &m->seg[m->nseg];
			memcpy(s->name, sec->label, strlen(sec->label) + 1);
			s->line = sec->line;
			snprintf(what, sizeof what, "segment '%s'", s->name);
			st = tl_params_apply(tl_segment_params, tl_segment_nparams, sec, file, what, s,
					     err);
			if (st != TL_OK)
				return st;
			if (tl_ini_find(sec, "car_angle") == NULL)
				s->car_angle = s->angle;
			st = check_names(m, m->nseg, file, err);
			if (st == TL_OK)
				st = check_ranges(s, file, err);
			if (st != TL_OK)
				return st;
			m->nseg++;
		} else if (strcmp(sec->type, "pelvis") == 0) {
			if (sec->label[0] != '\0')
				return tl_error_at(err, TL_ERR_INVALID, file, sec->line,
						   "[pelvis] takes no label (got '%s')", sec->label);
			if (m->has_pelvis)
				return tl_error_at(err, TL_ERR_INVALID, file, sec->line,
						   "duplicate [pelvis] section (first on line %d)",
						   m->pelvis.line);
			st = tl_params_apply(tl_pelvis_params, tl_pelvis_nparams, sec, file,
					     "[pelvis]", &m->pelvis, err);
			if (st != TL_OK)
				return st;
			m->has_pelvis = 1;
			m->pelvis.line = sec->line;
		} else if (strcmp(sec->type, "limb") == 0) {
			tl_limb *l;
			char what[TL_NAME_MAX + 16];

			st = tl_ini_check_named(sec, file, m->nlimbs, TL_MAX_LIMBS, TL_NAME_MAX, err);
			if (st != TL_OK)
				return st;
			l = &m->limb[m->nlimbs];
			memcpy(l->name, sec->label, strlen(sec->label) + 1);
			l->line = sec->line;
			snprintf(what, sizeof what, "limb '%s'", l->name);
			st = tl_params_apply(tl_limb_params, tl_limb_nparams, sec, file, what, l, err);
			if (st != TL_OK)
				return st;
			for (int j = 0; j < m->nlimbs; j++)
				if (strcmp(m->limb[j].name, l->name) == 0)
					return tl_error_at(err, TL_ERR_INVALID, file, sec->line,
							   "duplicate limb name '%s'", l->name);
			m->nlimbs++;
		} else {
			return tl_error_at(err, TL_ERR_INVALID, file, sec->line,
					   "unknown section [%s] (expected [model], [segment NAME], "
					   "[pelvis] or [limb NAME])",
					   sec->type);
		}
	}
	if (!have_model)
		return tl_error_at(err, TL_ERR_INVALID, file, 1, "missing [model] section");
	if (m->nseg == 0)
		return tl_error_at(err, TL_ERR_INVALID, file, have_model,
				   "no [segment NAME] sections");
	for (int i = 0; i < m->nlimbs; i++)
		if (strcmp(m->limb[i].body, "pelvis") != 0 &&
		    tl_model_find_segment(m, m->limb[i].body) < 0)
			return tl_error_at(err, TL_ERR_INVALID, file, m->limb[i].line,
					   "limb '%s': body '%s' is neither pelvis nor a segment",
					   m->limb[i].name, m->limb[i].body);
	snprintf(m->path, sizeof m->path, "%s", file);
	m->line = have_model;
	return TL_OK;
}

tl_status
tl_model_parse(const char *buf, size_t len, const char *path, tl_model *m, tl_error *err)
{
	tl_ini *doc;
	tl_status st;

	st = tl_ini_parse_buffer(buf, len, path, &doc, err);
	if (st != TL_OK)
		return st;
	st = tl_model_from_ini(doc, m, err);
	tl_ini_free(doc);
	if (st == TL_OK && strlen(path) >= sizeof m->path)
		st = tl_error_at(err, TL_ERR_INVALID, path, 0, "path too long");
	return st;
}

tl_status
tl_model_read(const char *path, tl_model *m, tl_error *err)
{
	char *buf;
	size_t len;
	tl_status st = tl_file_read(path, &buf, &len, err);

	if (st != TL_OK)
		return st;
	st = tl_model_parse(buf, len, path, m, err);
	free(buf);
	return st;
}

tl_status
tl_model_validate(const tl_model *m, tl_error *err)
{
	char what[TL_NAME_MAX + 16];

	if (m->nseg < 1 || m->nseg > TL_MAX_SEGMENTS)
		return tl_error_set(err, TL_ERR_INVALID, "model needs 1 to %d segments",
				    TL_MAX_SEGMENTS);
	if (tl_params_check(tl_model_params, tl_model_nparams, m, "[model]", err) != TL_OK)
		return TL_ERR_INVALID;
	for (int i = 0; i < m->nseg; i++) {
		const tl_segment *s = &m->seg[i];
		snprintf(what, sizeof what, "segment '%s'", s->name);
		if (tl_params_check(tl_segment_params, tl_segment_nparams, s, what, err) != TL_OK ||
		    check_names(m, i, NULL, err) != TL_OK || check_ranges(s, NULL, err) != TL_OK)
			return TL_ERR_INVALID;
	}
	if (m->has_pelvis &&
	    tl_params_check(tl_pelvis_params, tl_pelvis_nparams, &m->pelvis, "[pelvis]", err) !=
		    TL_OK)
		return TL_ERR_INVALID;
	for (int i = 0; i < m->nlimbs; i++) {
		snprintf(what, sizeof what, "limb '%s'", m->limb[i].name);
		if (tl_params_check(tl_limb_params, tl_limb_nparams, &m->limb[i], what, err) != TL_OK)
			return TL_ERR_INVALID;
		if (strcmp(m->limb[i].body, "pelvis") != 0 &&
		    tl_model_find_segment(m, m->limb[i].body) < 0)
			return tl_error_set(err, TL_ERR_INVALID,
					    "limb '%s': body '%s' is neither pelvis nor a segment",
					    m->limb[i].name, m->limb[i].body);
	}
	return TL_OK;
}

/* ---- formatting ------------------------------------------------------ */

/* The value of parameter p of obj as it is written in a file. */
static void
format_value(const tl_param *p, const void *obj, char *out, size_t size)
{
	const char *field = (const char *)obj + p->offset;
	int b;

	switch (p->type) {
	case TL_PT_REAL:
		snprintf(out, size, "%.10g", tl_param_get(p, obj) / p->to_si);
		break;
	case TL_PT_BOOL:
		memcpy(&b, field, sizeof b);
		snprintf(out, size, "%s", b ? "yes" : "no");
		break;
	case TL_PT_NAME:
	case TL_PT_TEXT:
		tl_ini_quote(out, size, field);
		break;
	}
}

/*
 * 1 when text[0..len-1], a value as written in a file, reads as the value
 * obj holds for p (formatted: that value as format_value writes it).
 */
static int
same_value(const tl_param *p, const void *obj, const char *text, size_t len, const char *formatted)
{
	char raw[2 * TL_PATH_MAX + 8];
	double v;
	int b, have;

	if (len >= sizeof raw)
		return 0;
	memcpy(raw, text, len);
	raw[len] = '\0';
	switch (p->type) {
	case TL_PT_REAL:
		return tl_parse_real(raw, &v) == 0 && v * p->to_si == tl_param_get(p, obj);
	case TL_PT_BOOL:
		memcpy(&have, (const char *)obj + p->offset, sizeof have);
		return tl_parse_bool(raw, &b) == 0 && !b == !have;
	case TL_PT_NAME:
	case TL_PT_TEXT:
		break;
	}
	return strcmp(raw, formatted) == 0;
}

/*
 * 1 when parameter p of obj holds what a file that does not spell p would
 * give it (its default; an empty text), so leaving the key out loses nothing.
 */
static int
at_default(const tl_param *p, const void *obj)
{
	const char *field = (const char *)obj + p->offset;
	int b;

	switch (p->type) {
	case TL_PT_REAL:
		return tl_param_get(p, obj) == p->def * p->to_si;
	case TL_PT_BOOL:
		memcpy(&b, field, sizeof b);
		return !b == !(p->def != 0.0);
	case TL_PT_NAME:
	case TL_PT_TEXT:
		return field[0] == '\0';
	}
	return 0;
}

/* One "key = value    ; unit" line, the way a fresh file spells it. */
static void
add_key_line(tl_strbuf *b, const tl_param *p, const void *obj)
{
	char value[2 * TL_PATH_MAX + 8];

	format_value(p, obj, value, sizeof value);
	tl_strbuf_addstr(b, p->key);
	tl_strbuf_addstr(b, " = ");
	tl_strbuf_addstr(b, value);
	if (p->unit[0]) {
		tl_strbuf_addstr(b, "    ; ");
		tl_strbuf_addstr(b, p->unit);
	}
	tl_strbuf_addstr(b, "\n");
}

static void
fresh_section(tl_strbuf *b, const tl_param *table, size_t n, const void *obj, const char *header)
{
	tl_strbuf_addstr(b, header);
	for (size_t i = 0; i < n; i++) {
		const tl_param *p = &table[i];
		/* empty texts and optional numbers at their default are left out */
		if (p->type == TL_PT_TEXT && at_default(p, obj))
			continue;
		if (p->type == TL_PT_REAL && !(p->flags & TL_PF_REQUIRED) && at_default(p, obj))
			continue;
		add_key_line(b, p, obj);
	}
}

static void
format_fresh(const tl_model *m, tl_strbuf *b)
{
	char header[TL_NAME_MAX + 16];

	tl_strbuf_addstr(b, "; torsolab model file (see torsolab-model(5))\n");
	fresh_section(b, tl_model_params, tl_model_nparams, m, "[model]\n");
	for (int i = 0; i < m->nseg; i++) {
		snprintf(header, sizeof header, "\n[segment %s]\n", m->seg[i].name);
		fresh_section(b, tl_segment_params, tl_segment_nparams, &m->seg[i], header);
	}
	if (m->has_pelvis)
		fresh_section(b, tl_pelvis_params, tl_pelvis_nparams, &m->pelvis, "\n[pelvis]\n");
	for (int i = 0; i < m->nlimbs; i++) {
		snprintf(header, sizeof header, "\n[limb %s]\n", m->limb[i].name);
		fresh_section(b, tl_limb_params, tl_limb_nparams, &m->limb[i], header);
	}
}

/* What a template section fills: its parameter table and object in m. */
typedef struct section_target {
	const tl_param *table;   /* NULL: a section the writer copies as it is */
	size_t ntable;
	const void *obj;
} section_target;

/*
 * The targets of the template's sections, by the section types the reader
 * parsed (so "[ segment lower ]" is a segment as it is for the reader).
 * Returns 0, or -1 when the template does not name exactly the model's
 * segments and limbs in order, and its pelvis when the model has one.
 */
static int
template_targets(const tl_model *m, const tl_ini *doc, section_target *tgt)
{
	int nseg = 0, nlimb = 0, pelvis = 0;

	for (size_t i = 0; i < doc->nsections; i++) {
		const tl_ini_section *sec = &doc->sections[i];
		section_target *t = &tgt[i];

		t->table = NULL;
		if (strcmp(sec->type, "model") == 0) {
			*t = (section_target){ tl_model_params, tl_model_nparams, m };
		} else if (strcmp(sec->type, "segment") == 0) {
			if (nseg >= m->nseg || strcmp(sec->label, m->seg[nseg].name) != 0)
				return -1;
			*t = (section_target){ tl_segment_params, tl_segment_nparams, &m->seg[nseg++] };
		} else if (strcmp(sec->type, "limb") == 0) {
			if (nlimb >= m->nlimbs || strcmp(sec->label, m->limb[nlimb].name) != 0)
				return -1;
			*t = (section_target){ tl_limb_params, tl_limb_nparams, &m->limb[nlimb++] };
		} else if (strcmp(sec->type, "pelvis") == 0) {
			pelvis++;
			*t = (section_target){ tl_pelvis_params, tl_pelvis_nparams, &m->pelvis };
		}
	}
	return nseg == m->nseg && nlimb == m->nlimbs && pelvis == m->has_pelvis ? 0 : -1;
}

/*
 * One key line of the template with the model's value put in: an unchanged
 * value keeps its spelling ("0.30"); a changed one keeps the text before it,
 * and its comment, at its column when the new value is no longer, becomes
 * "; UNIT  edited (the file had OLD)" (a line without a comment gets one when
 * the key has a unit).
 */
static void
rewrite_key_line(tl_strbuf *b, const tl_param *par, const void *obj, const char *p, size_t n)
{
	const char *e = p + n, *eq = memchr(p, '=', n), *rest, *comment = NULL;
	char value[2 * TL_PATH_MAX + 8];

	if (eq == NULL) {	/* the reader parsed a key here: it has an '=' */
		tl_strbuf_add(b, p, n);
		return;
	}
	rest = eq + 1;
	while (rest < e && (*rest == ' ' || *rest == '\t'))
		rest++;
	format_value(par, obj, value, sizeof value);
	if (*rest != '"') {
		for (const char *q = rest; q < e; q++)
			if ((*q == ';' || *q == '#') && (q == rest || q[-1] == ' ' || q[-1] == '\t')) {
				comment = q;
				break;
			}
	} else {
		const char *q = rest + 1;
		while (q < e && *q != '"') {
			if (*q == '\\')
				q++;
			q++;
		}
		for (; q < e; q++)
			if (*q == ';' || *q == '#') {
				comment = q;
				break;
			}
	}
	/* the old value: rest .. vend; gap .. comment the blanks before it */
	const char *gap = comment ? comment : e, *vend;
	while (gap > rest &&
	       (gap[-1] == ' ' || gap[-1] == '\t' || gap[-1] == '\n' || gap[-1] == '\r'))
		gap--;
	vend = gap;
	if (same_value(par, obj, rest, (size_t)(vend - rest), value)) {
		tl_strbuf_add(b, p, n);
		return;
	}
	/*
	 * The old comment said where the old value came from ("[E] identified"),
	 * which is no longer true: it becomes the unit and "edited (the file had
	 * OLD)", as the seat writer marks its edits (seat_write.c).
	 */
	size_t oldw = (size_t)(vend - rest), neww = strlen(value);
	size_t width = (size_t)((comment ? comment : vend) - rest);   /* value and its gap */
	tl_strbuf_add(b, p, (size_t)(rest - p));
	tl_strbuf_addstr(b, value);
	if (comment != NULL || par->unit[0]) {
		for (size_t k = neww; k < width; k++)	/* the comment keeps its column */
			tl_strbuf_addstr(b, " ");
		if (neww >= width)
			tl_strbuf_addstr(b, "   ");
		tl_strbuf_addstr(b, "; ");
		if (par->unit[0])
			tl_strbuf_addf(b, "%s  ", par->unit);
		tl_strbuf_addf(b, "edited (the file had %.*s)", (int)oldw, rest);
	}
	{
		const char *eol = e;   /* the line's own ending ("\n", "\r\n", none at the end) */
		while (eol > rest && (eol[-1] == '\n' || eol[-1] == '\r'))
			eol--;
		if (eol < e)
			tl_strbuf_add(b, eol, (size_t)(e - eol));
		else
			tl_strbuf_addstr(b, "\n");
	}
}

/*
 * 1 when parameter p reads differently in obj and in back (the same
 * parameter of the model as a reader of the written text gets it).
 */
static int
reads_differently(const tl_param *p, const void *obj, const void *back)
{
	char a[2 * TL_PATH_MAX + 8], b[2 * TL_PATH_MAX + 8];

	format_value(p, obj, a, sizeof a);
	format_value(p, back, b, sizeof b);
	return strcmp(a, b) != 0;
}

/*
 * The keys of a section's object that the template does not spell and that a
 * reader of the text without them gets wrong (back: the model read back from
 * that text; an optional key edited away from its default, say), each on a
 * line of its own.  No keys when back is NULL.
 */
static void
add_missing_keys(tl_strbuf *b, const section_target *t, const tl_ini_section *sec,
		 const tl_model *m, const tl_model *back)
{
	const void *back_obj;

	if (back == NULL)
		return;
	/* the object's place in the read-back model: every object lives inside tl_model */
	back_obj = (const char *)back + ((const char *)t->obj - (const char *)m);
	for (size_t k = 0; k < t->ntable; k++) {
		const tl_param *par = &t->table[k];
		if (tl_ini_find(sec, par->key) == NULL && reads_differently(par, t->obj, back_obj))
			add_key_line(b, par, t->obj);
	}
}

/*
 * Rewrite the template's values from the model, keeping comments and layout.
 * The lines are matched to the model by the reader's own parse of the
 * template (its section of every header, its line of every key), never by a
 * second reading of the text, so whatever the reader accepts the writer
 * places where the reader will find it.  A value the template does not spell
 * is added after the last key of its section when back (the model read back
 * from an earlier pass) shows a reader would miss it.  Returns 0, or -1 when the
 * template does not describe the same sections (the caller writes fresh).
 */
static int
format_over_template(const tl_model *m, const char *tpl, const tl_model *back, tl_strbuf *b)
{
	tl_ini *doc;
	tl_error err;
	section_target *tgt;
	const char *p = tpl;
	const tl_ini_section *sec = NULL;
	const section_target *t = NULL;
	size_t si = 0, ei = 0;
	int line = 0;

	if (tl_ini_parse_buffer(tpl, strlen(tpl), "template", &doc, &err) != TL_OK)
		return -1;
	tgt = calloc(doc->nsections ? doc->nsections : 1, sizeof *tgt);
	if (tgt == NULL || template_targets(m, doc, tgt) != 0) {
		free(tgt);
		tl_ini_free(doc);
		return -1;
	}
	while (*p) {
		const char *nl = strchr(p, '\n');
		size_t n = nl ? (size_t)(nl - p) + 1 : strlen(p);
		int last_of_section;

		line++;
		if (si < doc->nsections && doc->sections[si].line == line) {
			sec = &doc->sections[si];
			t = &tgt[si++];
			ei = 0;
			tl_strbuf_add(b, p, n);
		} else if (sec != NULL && ei < sec->nentries && sec->entries[ei].line == line) {
			const tl_param *par =
				t->table ? tl_params_find(t->table, t->ntable, sec->entries[ei].key) : NULL;
			if (par != NULL)
				rewrite_key_line(b, par, t->obj, p, n);
			else
				tl_strbuf_add(b, p, n);
			ei++;
		} else {
			tl_strbuf_add(b, p, n);
		}
		/* after the section's last key (or its header when it has none) */
		last_of_section = sec != NULL && t->table != NULL &&
				  (sec->nentries ? sec->entries[sec->nentries - 1].line
						 : sec->line) == line;
		if (last_of_section) {
			if (b->len > 0 && b->s[b->len - 1] != '\n')
				tl_strbuf_addstr(b, "\n");
			add_missing_keys(b, t, sec, m, back);
		}
		p += n;
	}
	if (b->len > 0 && b->s[b->len - 1] != '\n')
		tl_strbuf_addstr(b, "\n");
	free(tgt);
	tl_ini_free(doc);
	return 0;
}

/*
 * The first parameter of the model's objects that reads differently in back,
 * as "segment 'lower': car_angle", or NULL when every value reads the same.
 */
static const char *
first_difference(const tl_model *m, const tl_model *back, char *what, size_t size)
{
	typedef struct {
		const tl_param *table;
		size_t n;
		const void *a, *b;
		const char *kind, *name;
	} object_pair;
	object_pair obj[1 + TL_MAX_SEGMENTS + 1 + TL_MAX_LIMBS];
	int nobj = 0;

	if (m->nseg != back->nseg || m->nlimbs != back->nlimbs || !m->has_pelvis != !back->has_pelvis) {
		snprintf(what, size, "its sections");
		return what;
	}
	obj[nobj++] = (object_pair){ tl_model_params, tl_model_nparams, m, back, "[model]", NULL };
	for (int i = 0; i < m->nseg; i++)
		obj[nobj++] = (object_pair){ tl_segment_params, tl_segment_nparams, &m->seg[i],
						&back->seg[i], "segment", m->seg[i].name };
	if (m->has_pelvis)
		obj[nobj++] = (object_pair){ tl_pelvis_params, tl_pelvis_nparams, &m->pelvis,
						&back->pelvis, "[pelvis]", NULL };
	for (int i = 0; i < m->nlimbs; i++)
		obj[nobj++] = (object_pair){ tl_limb_params, tl_limb_nparams, &m->limb[i],
						&back->limb[i], "limb", m->limb[i].name };
	for (int o = 0; o < nobj; o++)
		for (size_t k = 0; k < obj[o].n; k++)
			if (reads_differently(&obj[o].table[k], obj[o].a, obj[o].b)) {
				if (obj[o].name)
					snprintf(what, size, "%s '%s': %s", obj[o].kind, obj[o].name,
						 obj[o].table[k].key);
				else
					snprintf(what, size, "%s: %s", obj[o].kind, obj[o].table[k].key);
				return what;
			}
	return NULL;
}

/*
 * Render the model as file text, and prove it: the text is read back and
 * every value compared with the model's, as the file would give it.  The
 * first pass rewrites the template (or writes fresh); keys that a reader of
 * it gets wrong (not spelt, and not at what the reader would assume) are
 * added in a second pass; a text that still reads back differently is an
 * error, never a file that silently holds another model.
 */
tl_status
tl_model_format(const tl_model *m, const char *template_text, char **out, tl_error *err)
{
	tl_strbuf b = { 0 };
	tl_model *back = malloc(sizeof *back);
	char *first = NULL, what[TL_NAME_MAX * 2 + 32] = "its sections";
	tl_error perr;
	tl_status st = TL_OK;

	*out = NULL;
	if (back == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory formatting the model");
	if (template_text == NULL || format_over_template(m, template_text, NULL, &b) != 0) {
		tl_strbuf_done(&b);
		format_fresh(m, &b);
	}
	first = tl_strbuf_take(&b);
	if (first == NULL) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory formatting the model");
		goto done;
	}
	if (tl_model_parse(first, strlen(first), "model text", back, &perr) != TL_OK) {
		st = tl_error_set(err, TL_ERR_INVALID, "the model does not format as a file that "
				  "reads back: %s", perr.text);
		goto done;
	}
	if (first_difference(m, back, what, sizeof what) == NULL) {
		*out = first;
		first = NULL;
		goto done;
	}
	if (format_over_template(m, first, back, &b) != 0 || (*out = tl_strbuf_take(&b)) == NULL ||
	    tl_model_parse(*out, strlen(*out), "model text", back, &perr) != TL_OK ||
	    first_difference(m, back, what, sizeof what) != NULL) {
		free(*out);
		*out = NULL;
		st = tl_error_set(err, TL_ERR_INVALID,
				  "the model's file text would not read back as the model (%s)", what);
	}
done:
	tl_strbuf_done(&b);
	free(first);
	free(back);
	return st;
}

tl_status
tl_model_save(const tl_model *m, const char *path, int overwrite, tl_error *err)
{
	char *tpl = NULL, *text;
	size_t len;
	tl_status st;
	tl_error ignored;

	st = tl_model_validate(m, err);
	if (st != TL_OK)
		return st;
	if (m->path[0] != '\0' && tl_file_read(m->path, &tpl, &len, &ignored) != TL_OK)
		tpl = NULL;
	st = tl_model_format(m, tpl, &text, err);
	free(tpl);
	if (st != TL_OK)
		return st;
	st = tl_file_write_atomic(path, text, strlen(text), overwrite, err);
	free(text);
	return st;
}
