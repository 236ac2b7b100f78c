/*
 * model.c - the segment-chain model's tables, read and checked (model.h;
 * formatted and saved: model_write.c).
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
