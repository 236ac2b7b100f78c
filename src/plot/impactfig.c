/*
 * impactfig.c - time-history figures of the rear impact, the stick-figure
 * animation and the CSV reader of histories (impactfig.h).
 *
 * Display conversions happen here, once: s -> ms, m/s^2 -> g (standard
 * gravity), m -> mm, rad -> deg; velocities stay in m/s as the paper's
 * Figure 15c.
 */
#include "config.h"
#include "impactfig.h"
#include "../core/fileio.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define S_TO_MS 1e3
#define M_TO_MM 1e3
#define RAD_TO_DEG (180.0 / M_PI)

/* The axis labels say "sled x" where a channel has a sled-axes variant: that
 * is what is drawn (every torsolab CSV writes it; the paper's figures are in
 * the global frame), the T1-frame column only when a file lacks it. */
const tl_hist_channel_info tl_hist_channels[TL_HIST_NCHANNELS] = {
	[TL_HIST_T1_AX] = { "t1_ax", "t1_ax_sled", "14a", "T1 x-acceleration", "T1 accel., sled x",
			    TL_Q_ACCELERATION, "g", 1.0 / TL_STANDARD_GRAVITY },
	[TL_HIST_T1_X] = { "t1_x", NULL, "14b", "T1 x displacement", "T1 displacement x",
			   TL_Q_LENGTH, "mm", M_TO_MM },
	[TL_HIST_T1_Z] = { "t1_z", NULL, "14c", "T1 z displacement", "T1 displacement z",
			   TL_Q_LENGTH, "mm", M_TO_MM },
	[TL_HIST_C1T1_DX] = { "c1_t1_dx", "c1_t1_dx_sled", "15a", "C1-T1 relative displacement",
			      "C1-T1 displ., sled x", TL_Q_LENGTH, "mm", M_TO_MM },
	[TL_HIST_HEAD_TORSO] = { "head_torso_rotation", NULL, "15b", "head-torso relative rotation",
				 "rotation (+ retraction)", TL_Q_ANGLE, "deg", RAD_TO_DEG },
	[TL_HIST_C1T1_VX] = { "c1_t1_vx", "c1_t1_vx_sled", "15c", "C1-T1 relative velocity",
			      "C1-T1 vel., sled x", TL_Q_VELOCITY, "m/s", 1.0 },
	[TL_HIST_SLED_AX] = { "sled_ax", NULL, "", "sled acceleration", "sled acceleration x",
			      TL_Q_ACCELERATION, "g", 1.0 / TL_STANDARD_GRAVITY },
};

static const tl_hist_channel paper_panels[] = {
	TL_HIST_T1_AX, TL_HIST_T1_X, TL_HIST_T1_Z, TL_HIST_C1T1_DX, TL_HIST_HEAD_TORSO,
	TL_HIST_C1T1_VX
};

int
tl_hist_channel_find(const char *name)
{
	for (int c = 0; c < TL_HIST_NCHANNELS; c++)
		if (strcmp(name, tl_hist_channels[c].csv) == 0 ||
		    (tl_hist_channels[c].figure[0] && strcmp(name, tl_hist_channels[c].figure) == 0))
			return c;
	return -1;
}

tl_status
tl_impact_figure(const tl_history *runs, int nruns, const tl_hist_channel *panels, int npanels,
		 const char *title, tl_figure **out, tl_error *err)
{
	tl_figure *fig;
	double *tx = NULL, *yv = NULL;
	int nmax = 0;
	tl_status st = TL_OK;

	*out = NULL;
	if (nruns < 1 || nruns > TL_FIG_NCOLORS)
		return tl_error_set(err, TL_ERR_RANGE, "the impact figure takes 1 to %d runs, not %d",
				    TL_FIG_NCOLORS, nruns);
	if (panels == NULL) {
		panels = paper_panels;
		npanels = (int)(sizeof paper_panels / sizeof paper_panels[0]);
	}
	if (npanels < 1 || npanels > TL_FIG_MAX_PANELS)
		return tl_error_set(err, TL_ERR_RANGE, "the impact figure takes 1 to %d panels",
				    TL_FIG_MAX_PANELS);
	for (int r = 0; r < nruns; r++) {
		if (runs[r].n < 1 || runs[r].t == NULL)
			return tl_error_set(err, TL_ERR_INVALID, "run %d (%s) has no samples", r + 1,
					    runs[r].label ? runs[r].label : "");
		if (runs[r].n > nmax)
			nmax = runs[r].n;
	}
	fig = tl_figure_alloc(title);
	tx = malloc(sizeof(double) * (size_t)nmax);
	yv = malloc(sizeof(double) * (size_t)nmax);
	if (fig == NULL || tx == NULL || yv == NULL) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto fail;
	}
	if (panels == paper_panels) {
		fig->rows = 2;
		fig->cols = 3;
	}
	for (int j = 0; j < npanels; j++) {
		const tl_hist_channel_info *ci;
		char pt[TL_FIG_TEXT_MAX];
		tl_panel *p;
		int any = 0;
		if ((unsigned)panels[j] >= TL_HIST_NCHANNELS) {
			st = tl_error_set(err, TL_ERR_RANGE, "no channel %d", (int)panels[j]);
			goto fail;
		}
		ci = &tl_hist_channels[panels[j]];
		if (ci->figure[0])
			snprintf(pt, sizeof pt, "Fig. %s: %s", ci->figure, ci->title);
		else
			snprintf(pt, sizeof pt, "%s", ci->title);
		p = tl_figure_add_panel(fig, pt, err);
		if (p == NULL) {
			st = err ? err->status : TL_ERR_RANGE;
			goto fail;
		}
		tl_axis_set(&p->x, "time", "ms");
		tl_axis_set(&p->y, ci->axis, ci->unit);
		p->legend = j == 0;   /* the runs are the same in every panel: one legend */
		tl_panel_add_marker(p, 0, 0.0, "", NULL);
		if (panels[j] == TL_HIST_T1_AX && runs[0].ch[TL_HIST_SLED_AX]) {
			const double *v = runs[0].ch[TL_HIST_SLED_AX];
			tl_series *s;
			for (int i = 0; i < runs[0].n; i++) {
				tx[i] = runs[0].t[i] * S_TO_MS;
				yv[i] = v[i] * tl_hist_channels[TL_HIST_SLED_AX].scale;
			}
			s = tl_panel_add_series(p, "sled", tx, yv, runs[0].n, 1, err);
			if (s == NULL) {
				st = err ? err->status : TL_ERR_NOMEM;
				goto fail;
			}
			s->color = TL_COLOR_MUTED;
			s->dash = 2;
		}
		for (int r = 0; r < nruns; r++) {
			const double *v = runs[r].ch[panels[j]];
			tl_series *s;
			if (v == NULL)
				continue;
			for (int i = 0; i < runs[r].n; i++) {
				tx[i] = runs[r].t[i] * S_TO_MS;
				yv[i] = v[i] * ci->scale;
			}
			s = tl_panel_add_series(p, runs[r].label ? runs[r].label : "", tx, yv,
						runs[r].n, 1, err);
			if (s == NULL) {
				st = err ? err->status : TL_ERR_NOMEM;
				goto fail;
			}
			s->color = r;
			tl_series_nth_style(s, r);
			any = 1;
		}
		if (!any) {
			st = tl_error_set(err, TL_ERR_INVALID,
					  "no run has the channel %s%s%s%s", ci->csv,
					  ci->figure[0] ? " (Figure " : "", ci->figure,
					  ci->figure[0] ? ")" : "");
			goto fail;
		}
	}
	free(tx);
	free(yv);
	/* more than three channels: two columns; else a row of 280 px each */
	fig->px_width = fig->npanels > 3 ? 1300 : 900;
	fig->px_height = fig->npanels > 3 ? 760 : 280 * fig->npanels + 60;
	*out = fig;
	return TL_OK;
fail:
	free(tx);
	free(yv);
	tl_figure_free(fig);
	return st;
}

/* Index of the frame of run r nearest in time to T (times ascending). */
static int
nearest_frame(const tl_stick_run *r, double T)
{
	int lo = 0, hi = r->nframes - 1;

	while (hi - lo > 1) {
		int mid = (lo + hi) / 2;
		if (r->t[mid] <= T)
			lo = mid;
		else
			hi = mid;
	}
	return fabs(r->t[hi] - T) < fabs(r->t[lo] - T) ? hi : lo;
}

/*
 * Long on purpose: one figure built in order: the frames picked, each run's
 * bodies at each frame, the panels and their titles.
 */
tl_status
tl_impact_stick_figure(const tl_stick_run *runs, int nruns, double dt, const char *title,
		       tl_figure **out, tl_error *err)
{
	const tl_stick_run *r0 = &runs[0];
	int *pick = NULL, npick = 0;
	double *bx = NULL, *bz = NULL;
	char **titles = NULL;
	tl_figure *fig = NULL;
	double delay;
	tl_status st = TL_OK;

	*out = NULL;
	if (nruns < 1 || nruns > TL_FIG_MAX_PANELS)
		return tl_error_set(err, TL_ERR_RANGE, "the stick figure takes 1 to %d runs",
				    TL_FIG_MAX_PANELS);
	if (!(dt >= 0))
		return tl_error_set(err, TL_ERR_RANGE, "the frame interval must be >= 0 s");
	for (int r = 0; r < nruns; r++)
		if (runs[r].nframes < 1 || runs[r].nbody < 1 || runs[r].t == NULL ||
		    runs[r].body_x == NULL || runs[r].body_z == NULL ||
		    (runs[r].nseat > 0 && (runs[r].seat_x == NULL || runs[r].seat_z == NULL)))
			return tl_error_set(err, TL_ERR_INVALID,
					    "stick-figure run %d (%s) has no frames or no body", r + 1,
					    runs[r].label ? runs[r].label : "");
	pick = malloc(sizeof(int) * (size_t)r0->nframes);
	if (pick == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	for (int f = 0; f < r0->nframes; f++)
		if (npick == 0 || dt == 0 ||
		    r0->t[f] >= r0->t[pick[npick - 1]] + dt * (1 - 1e-9))
			pick[npick++] = f;
	if (npick > TL_STICK_MAX_FRAMES) {
		st = tl_error_set(err, TL_ERR_RANGE,
				  "%d frames is more than %d: choose a longer frame interval",
				  npick, TL_STICK_MAX_FRAMES);
		goto fail;
	}
	fig = tl_figure_alloc(title);
	titles = calloc((size_t)npick, sizeof(char *));
	if (fig == NULL || titles == NULL) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto fail;
	}
	fig->rows = 1;
	fig->cols = nruns;
	snprintf(fig->note, sizeof fig->note,
		 "occupant and seat in the sled frame, %.0f times slower than life",
		 TL_STICK_SLOWDOWN);
	for (int r = 0; r < nruns; r++) {
		const tl_stick_run *run = &runs[r];
		int nb = run->nbody, ns = run->nseat, nmax = nb > ns ? nb : ns;
		tl_panel *p = tl_figure_add_panel(fig, run->label, err);
		tl_series *s;
		if (p == NULL) {
			st = err ? err->status : TL_ERR_RANGE;
			goto fail;
		}
		tl_axis_set(&p->x, "x forward", "m");
		tl_axis_set(&p->y, "z up", "m");
		p->equal_aspect = 1;
		p->legend = 0;
		free(bx);
		free(bz);
		bx = malloc(sizeof(double) * (size_t)nmax * (size_t)npick);
		bz = malloc(sizeof(double) * (size_t)nmax * (size_t)npick);
		if (bx == NULL || bz == NULL) {
			st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
			goto fail;
		}
		if (ns > 0) {
			for (int f = 0; f < npick; f++) {
				int g = nearest_frame(run, r0->t[pick[f]]);
				memcpy(bx + (size_t)f * ns, run->seat_x + (size_t)g * ns,
				       sizeof(double) * (size_t)ns);
				memcpy(bz + (size_t)f * ns, run->seat_z + (size_t)g * ns,
				       sizeof(double) * (size_t)ns);
			}
			s = tl_panel_add_series(p, "seat", bx, bz, ns, npick, err);
			if (s == NULL) {
				st = err ? err->status : TL_ERR_NOMEM;
				goto fail;
			}
			s->color = TL_COLOR_MUTED;
		}
		for (int f = 0; f < npick; f++) {
			int g = nearest_frame(run, r0->t[pick[f]]);
			memcpy(bx + (size_t)f * nb, run->body_x + (size_t)g * nb,
			       sizeof(double) * (size_t)nb);
			memcpy(bz + (size_t)f * nb, run->body_z + (size_t)g * nb,
			       sizeof(double) * (size_t)nb);
		}
		s = tl_panel_add_series(p, "occupant", bx, bz, nb, npick, err);
		if (s == NULL) {
			st = err ? err->status : TL_ERR_NOMEM;
			goto fail;
		}
		s->color = r % TL_FIG_NCOLORS;
		s->style = TL_STYLE_LINESPOINTS;
	}
	for (int f = 0; f < npick; f++) {
		char buf[64];
		snprintf(buf, sizeof buf, "t = %.0f ms", r0->t[pick[f]] * S_TO_MS);
		titles[f] = strdup(buf);
		if (titles[f] == NULL) {
			st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
			goto fail;
		}
	}
	if (npick > 1)
		delay = (r0->t[pick[npick - 1]] - r0->t[pick[0]]) / (npick - 1) * TL_STICK_SLOWDOWN;
	else
		delay = 0.1;
	st = tl_figure_set_frames(fig, npick, (const char *const *)titles, delay, err);
	if (st != TL_OK)
		goto fail;
	*out = fig;
	fig = NULL;
fail:
	if (titles)
		for (int f = 0; f < npick; f++)
			free(titles[f]);
	free(titles);
	free(pick);
	free(bx);
	free(bz);
	tl_figure_free(fig);
	return st;
}

/* ---- CSV ---- */

enum { ROLE_IGNORE, ROLE_TIME, ROLE_CHANNEL, ROLE_BODY, ROLE_SEAT };

typedef struct column {
	int role;
	int index;      /* channel, or point number */
	int axis;       /* 0 x, 1 z (points) */
	double to_si;
	int slot;       /* column of buf, or -1 */
	int sled;       /* a channel read from its sled-axes variant */
} column;

#define CSV_MAX_COLUMNS 4096
#define CSV_MAX_POINTS 256

typedef struct point_names {
	int n;
	char name[CSV_MAX_POINTS][TL_FIG_TEXT_MAX];
	int have[CSV_MAX_POINTS][2];
	int slot[CSV_MAX_POINTS][2];
} point_names;

/*
 * A stick-figure column: PREFIX NAME _x|_z _m|_mm.  Returns 1 and fills the
 * point, or 0 when name is not one.
 */
static int
match_point(const char *name, const char *prefix, point_names *pn, int *point, int *axis,
	    double *to_si)
{
	size_t n = strlen(name), pl = strlen(prefix), nl;
	const char *end;

	if (strncmp(name, prefix, pl) != 0)
		return 0;
	if (n > pl + 4 && strcmp(name + n - 3, "_mm") == 0) {
		*to_si = 1e-3;
		end = name + n - 3;
	} else if (n > pl + 3 && strcmp(name + n - 2, "_m") == 0) {
		*to_si = 1.0;
		end = name + n - 2;
	} else {
		return 0;
	}
	if (end - name < (ptrdiff_t)pl + 3 || end[-2] != '_' || (end[-1] != 'x' && end[-1] != 'z'))
		return 0;
	*axis = end[-1] == 'z';
	nl = (size_t)(end - 2 - (name + pl));
	if (nl == 0 || nl >= TL_FIG_TEXT_MAX)
		return 0;
	for (int i = 0; i < pn->n; i++)
		if (strlen(pn->name[i]) == nl && strncmp(pn->name[i], name + pl, nl) == 0) {
			*point = i;
			return 1;
		}
	if (pn->n >= CSV_MAX_POINTS)
		return 0;
	memcpy(pn->name[pn->n], name + pl, nl);
	pn->name[pn->n][nl] = '\0';
	*point = pn->n++;
	return 1;
}

static int
skip_line(const char *s)
{
	while (*s == ' ' || *s == '\t')
		s++;
	return *s == '\0' || *s == '#';
}

void
tl_history_data_done(tl_history_data *d)
{
	free(d->buf);
	free(d->stick_buf);
	memset(d, 0, sizeof *d);
}

/*
 * The header row at line lineno of path: each column's role, unit scale and
 * slot (cols), the body and seat points named; *ncols columns, *nslots kept.
 */
static tl_status
read_header(const char *path, int lineno, char *line, char **fields, column *cols,
	    point_names *body, point_names *seat, int *ncols, int *nslots, tl_error *err)
{
	tl_status st;
	int time_found = 0;

	*ncols = tl_csv_split(line, fields, CSV_MAX_COLUMNS, TL_CSV_TRIM | TL_CSV_QUOTES);
	if (*ncols < 0) {
		st = tl_error_at(err, TL_ERR_SYNTAX, path, lineno,
				 "header: unclosed quote or more than %d columns",
				 CSV_MAX_COLUMNS);
		return st;
	}
	for (int j = 0; j < *ncols; j++) {
		const char *nm = fields[j];
		column *c = &cols[j];
		double f;
		c->slot = -1;
		if ((f = tl_csv_unit(nm, "time", TL_Q_TIME, 0)) > 0) {
			if (time_found) {
				st = tl_error_at(err, TL_ERR_SYNTAX, path, lineno,
						 "two time columns");
				return st;
			}
			time_found = 1;
			c->role = ROLE_TIME;
			c->to_si = f;
		} else if (match_point(nm, "body_", body, &c->index, &c->axis, &c->to_si)) {
			c->role = ROLE_BODY;
		} else if (match_point(nm, "seat_", seat, &c->index, &c->axis, &c->to_si)) {
			c->role = ROLE_SEAT;
		} else {
			for (int k = 0; k < TL_HIST_NCHANNELS && c->role == ROLE_IGNORE;
			     k++)
				for (int v = 0; v < 2; v++) {
					const char *base = v ? tl_hist_channels[k].sled
							     : tl_hist_channels[k].csv;
					if (base == NULL)
						continue;
					f = tl_csv_unit(nm, base, tl_hist_channels[k].quantity, 0);
					if (f > 0) {
						c->role = ROLE_CHANNEL;
						c->index = k;
						c->to_si = f;
						c->sled = v;
						break;
					}
				}
		}
		if (c->role == ROLE_BODY || c->role == ROLE_SEAT) {
			point_names *pn = c->role == ROLE_BODY ? body : seat;
			if (pn->have[c->index][c->axis]) {
				st = tl_error_at(err, TL_ERR_SYNTAX, path, lineno,
						 "column '%s' appears twice", nm);
				return st;
			}
			pn->have[c->index][c->axis] = 1;
		}
		if (c->role == ROLE_CHANNEL)
			for (int i = 0; i < j; i++) {
				if (cols[i].role != ROLE_CHANNEL || cols[i].index != c->index)
					continue;
				if (cols[i].sled == c->sled) {
					st = tl_error_at(err, TL_ERR_SYNTAX, path, lineno,
							 "two columns for channel %s",
							 tl_hist_channels[c->index].csv);
					return st;
				}
				/* both definitions: the sled-axes one is drawn */
				if (c->sled)
					cols[i].role = ROLE_IGNORE;
				else
					c->role = ROLE_IGNORE;
			}
		if (c->role != ROLE_IGNORE)
			c->slot = (*nslots)++;
	}
	if (!time_found) {
		st = tl_error_at(err, TL_ERR_SYNTAX, path, lineno,
				 "no time column (time_s or time_ms)");
		return st;
	}
	if (*nslots < 2) {
		st = tl_error_at(err, TL_ERR_SYNTAX, path, lineno,
				 "no known channel (t1_ax_g, t1_x_mm, ...: see "
				 "torsolab(1), PLOT DATA)");
		return st;
	}
	for (int pass = 0; pass < 2; pass++) {
		point_names *pn = pass ? seat : body;
		for (int i = 0; i < pn->n; i++)
			if (!pn->have[i][0] || !pn->have[i][1]) {
				st = tl_error_at(err, TL_ERR_SYNTAX, path, lineno,
						 "point '%s%s' needs both _x and _z columns",
						 pass ? "seat_" : "body_", pn->name[i]);
				return st;
			}
	}
	return TL_OK;
}

/* The data rows after header_line into buf (slot-major, nrows per slot), checked. */
static tl_status
read_rows(const char *path, char **lines, int nlines, int header_line, char **fields,
	  const column *cols, int ncols, int nrows, double *buf, tl_error *err)
{
	char *line;
	int lineno, row = 0;
	tl_status st;

	for (lineno = header_line + 1; lineno <= nlines && row < nrows; lineno++) {
		int n;
		line = lines[lineno - 1];
		if (skip_line(line))
			continue;
		n = tl_csv_split(line, fields, CSV_MAX_COLUMNS, TL_CSV_TRIM | TL_CSV_QUOTES);
		if (n != ncols) {
			st = tl_error_at(err, TL_ERR_SYNTAX, path, lineno,
					 "%d fields where the header has %d", n < 0 ? 0 : n, ncols);
			return st;
		}
		for (int j = 0; j < ncols; j++) {
			double v;
			char *end;
			if (cols[j].slot < 0)
				continue;
			if (fields[j][0] == '\0' || strcasecmp(fields[j], "nan") == 0) {
				v = NAN;
			} else {
				v = strtod(fields[j], &end);
				if (*end != '\0' || !isfinite(v)) {
					st = tl_error_at(err, TL_ERR_SYNTAX, path, lineno,
							 "column %d: '%s' is not a number", j + 1,
							 fields[j]);
					return st;
				}
			}
			v *= cols[j].to_si;
			if (cols[j].role == ROLE_TIME) {
				if (!isfinite(v)) {
					st = tl_error_at(err, TL_ERR_SYNTAX, path, lineno,
							 "the time is missing");
					return st;
				}
				if (row > 0 && !(v > buf[(size_t)cols[j].slot * nrows + row - 1])) {
					st = tl_error_at(err, TL_ERR_SYNTAX, path, lineno,
							 "time does not increase");
					return st;
				}
			}
			buf[(size_t)cols[j].slot * nrows + row] = v;
		}
		row++;
	}
	return TL_OK;
}

/* The stick figure's points (body, seat) from their columns, frame-major. */
static tl_status
fill_stick(tl_history_data *d, const column *cols, int ncols, const point_names *body,
	   const point_names *seat, int nrows, tl_error *err)
{
	int nb = body->n, ns = seat->n;
	size_t per = (size_t)(nb + ns) * 2;
	d->stick_buf = malloc(sizeof(double) * per * (size_t)nrows);
	if (d->stick_buf == NULL)
		return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
	double *bxv = d->stick_buf, *bzv = bxv + (size_t)nb * nrows;
	double *sxv = bzv + (size_t)nb * nrows, *szv = sxv + (size_t)ns * nrows;
	for (int j = 0; j < ncols; j++) {
		double *dst;
		int np;
		if (cols[j].role == ROLE_BODY) {
			dst = cols[j].axis ? bzv : bxv;
			np = nb;
		} else if (cols[j].role == ROLE_SEAT) {
			dst = cols[j].axis ? szv : sxv;
			np = ns;
		} else {
			continue;
		}
		for (int i = 0; i < nrows; i++)
			dst[(size_t)i * np + cols[j].index] =
				d->buf[(size_t)cols[j].slot * nrows + i];
	}
	d->stick.label = d->label;
	d->stick.nframes = nrows;
	d->stick.t = d->h.t;
	d->stick.nbody = nb;
	d->stick.body_x = bxv;
	d->stick.body_z = bzv;
	d->stick.nseat = ns;
	d->stick.seat_x = ns ? sxv : NULL;
	d->stick.seat_z = ns ? szv : NULL;
	return TL_OK;
}

tl_status
tl_history_read_csv(const char *path, const char *label, tl_history_data *d, tl_error *err)
{
	char *text = NULL, *line, **lines = NULL;
	char **fields = NULL;
	column *cols = NULL;
	point_names *body = NULL, *seat = NULL;
	size_t len;
	int ncols = 0, nslots = 0, nrows = 0, header_line = 0, lineno = 0, nlines = 0;
	tl_status st;

	memset(d, 0, sizeof *d);
	st = tl_file_read(path, &text, &len, err);
	if (st != TL_OK)
		return st;
	/* cut the text into lines (lines[k] is line k + 1) */
	for (size_t i = 0; i < len; i++)
		if (text[i] == '\n')
			nlines++;
	nlines++;
	lines = malloc(sizeof(char *) * (size_t)nlines);
	if (lines == NULL) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto done;
	}
	nlines = 0;
	for (line = text; line;) {
		char *nl = strchr(line, '\n');
		size_t ll;
		if (nl)
			*nl = '\0';
		ll = strlen(line);
		if (ll && line[ll - 1] == '\r')
			line[ll - 1] = '\0';
		lines[nlines++] = line;
		line = nl ? nl + 1 : NULL;
	}
	fields = malloc(sizeof(char *) * CSV_MAX_COLUMNS);
	cols = calloc(CSV_MAX_COLUMNS, sizeof *cols);
	body = calloc(1, sizeof *body);
	seat = calloc(1, sizeof *seat);
	if (fields == NULL || cols == NULL || body == NULL || seat == NULL) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto done;
	}
	/* pass 1: the header, and the number of data rows */
	for (lineno = 1; lineno <= nlines; lineno++) {
		line = lines[lineno - 1];
		if (skip_line(line))
			continue;
		if (header_line == 0) {
			header_line = lineno;
			st = read_header(path, lineno, line, fields, cols, body, seat, &ncols, &nslots,
					 err);
			if (st != TL_OK)
				goto done;
			continue;
		}
		nrows++;
	}
	if (header_line == 0) {
		/* only comments and blank lines: said at line 1, where a header would start */
		st = tl_error_at(err, TL_ERR_SYNTAX, path, 1, "empty (no header row)");
		goto done;
	}
	if (nrows < 1) {
		st = tl_error_at(err, TL_ERR_SYNTAX, path, header_line, "no data rows after the header");
		goto done;
	}
	d->buf = malloc(sizeof(double) * (size_t)nslots * (size_t)nrows);
	if (d->buf == NULL) {
		st = tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		goto done;
	}
	/* pass 2: the rows (the text now has NULs for line ends) */
	st = read_rows(path, lines, nlines, header_line, fields, cols, ncols, nrows, d->buf, err);
	if (st != TL_OK)
		goto done;
	d->ncols = nslots;
	if (label)
		tl_fig_text(d->label, label);
	else {
		char *dot;
		tl_fig_text(d->label, tl_file_base_name(path));
		dot = strrchr(d->label, '.');
		if (dot && dot != d->label)
			*dot = '\0';
	}
	d->h.label = d->label;
	d->h.n = nrows;
	for (int j = 0; j < ncols; j++) {
		const double *colv = cols[j].slot >= 0 ? d->buf + (size_t)cols[j].slot * nrows : NULL;
		if (cols[j].role == ROLE_TIME)
			d->h.t = colv;
		else if (cols[j].role == ROLE_CHANNEL)
			d->h.ch[cols[j].index] = colv;
	}
	if (body->n > 0 && (st = fill_stick(d, cols, ncols, body, seat, nrows, err)) != TL_OK)
		goto done;
	st = TL_OK;
done:
	free(text);
	free(lines);
	free(fields);
	free(cols);
	free(body);
	free(seat);
	if (st != TL_OK) {
		free(d->buf);
		free(d->stick_buf);
		memset(d, 0, sizeof *d);
	}
	return st;
}
