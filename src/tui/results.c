/*
 * results.c - the linear recompute behind the screen (results.h).
 */
#include "config.h"
#include "results.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void
tui_results_init(tui_results *r)
{
	memset(r, 0, sizeof *r);
	r->grid.f0 = TL_FRF_DEFAULT_F0;
	r->grid.f1 = TL_FRF_DEFAULT_F1;
	r->grid.df = TL_FRF_DEFAULT_DF;
	r->channel = TUI_CH_MASS;
	r->exc = TL_EXCITE_Z;
}

const tl_analysis *
tui_results_analysis(const tui_results *r)
{
	return r->valid ? &r->an[r->cur] : NULL;
}

void
tui_channel_name(tui_channel ch, tl_excitation exc, const tl_model *m, char *title,
		 size_t tsize, const char **unit)
{
	const char *top = m->nseg > 0 ? m->seg[m->nseg - 1].name : "top";

	*unit = "";
	switch (ch) {
	case TUI_CH_MASS:
		snprintf(title, tsize, "apparent mass, %s", tl_excitation_name(exc));
		*unit = "kg";
		break;
	case TUI_CH_T1_X:
		snprintf(title, tsize, "T1 fore-aft transmissibility");
		break;
	case TUI_CH_T1_Z:
		snprintf(title, tsize, "T1 vertical transmissibility");
		break;
	case TUI_CH_HEAD_X:
		snprintf(title, tsize, "%s fore-aft transmissibility", top);
		break;
	case TUI_CH_HEAD_PITCH:
		snprintf(title, tsize, "%s pitch per platform acceleration", top);
		*unit = "rad/m";
		break;
	default:
		snprintf(title, tsize, "?");
	}
}

/* The core channel for ch, or -1 when the model has no such point (no T1). */
static int
resolve_channel(const tl_linear *lin, tui_channel ch, tl_excitation exc, tl_frf_channel *out)
{
	int t1 = tl_linear_find_point(lin, "T1");
	int top = tl_linear_cg_point(lin, lin->nseg - 1);

	switch (ch) {
	case TUI_CH_MASS:
		out->kind = exc == TL_EXCITE_Z ? TL_CH_MASS_Z : TL_CH_MASS_X;
		out->point = 0;
		return 0;
	case TUI_CH_T1_X:
	case TUI_CH_T1_Z:
		if (t1 < 0)
			return -1;
		out->kind = ch == TUI_CH_T1_X ? TL_CH_POINT_X : TL_CH_POINT_Z;
		out->point = t1;
		return 0;
	case TUI_CH_HEAD_X:
		out->kind = TL_CH_POINT_X;
		out->point = top;
		return 0;
	case TUI_CH_HEAD_PITCH:
		out->kind = TL_CH_PITCH;
		out->point = top;
		return 0;
	default:
		return -1;
	}
}

/* The FRF of analysis a into r's arrays. */
static tl_status
sweep(tui_results *r, const tl_analysis *a, tl_error *err)
{
	tl_frf_channel ch;
	tl_status st;

	r->frf_valid = 0;
	r->frf_why[0] = '\0';
	r->npts = tl_frf_grid_count(&r->grid);
	if (r->npts <= 0 || r->npts > TUI_FRF_MAX_POINTS)
		return tl_error_set(err, TL_ERR_RANGE, "FRF grid of %d points", r->npts);
	if (resolve_channel(&a->lin, r->channel, r->exc, &ch) != 0) {
		r->channel = TUI_CH_MASS;   /* a model without a T1 joint: always available */
		resolve_channel(&a->lin, r->channel, r->exc, &ch);
	}
	/* a buckled posture is a result (the mode table shows it), its FRF none:
	 * say why in place of the plot, and let the analysis stand */
	if (tl_analysis_steady(a, NULL, err) != TL_OK) {
		snprintf(r->frf_why, sizeof r->frf_why, "%s", err->text);
		return TL_OK;
	}
	st = tl_frf_sweep(&a->lin, &a->dmp, r->exc, &r->grid, &ch, 1, r->h, err);
	if (st != TL_OK)
		return st;
	for (int i = 0; i < r->npts; i++) {
		double re = creal(r->h[i]), im = cimag(r->h[i]);
		r->f[i] = tl_frf_grid_at(&r->grid, i);
		r->mag[i] = sqrt(re * re + im * im);   /* |H|; no overflow risk at these sizes */
	}
	r->frf_valid = 1;
	return TL_OK;
}

static void
build_rows(tui_results *r, const tl_model *m, const tl_analysis *a, const tl_targets *t)
{
	static const tl_pairing none;   /* no targets: nothing paired */
	tl_pairing pr = none;
	tl_error err;
	int npaired;

	for (int i = 0; i < TL_MAX_ROOTS; i++) {
		pr.target[i] = -1;
		pr.dominant[i] = -1;
		pr.reason[i] = TL_PAIR_SPARE;
	}
	r->by_rule = 1;
	r->pair_note[0] = '\0';
	if (t && tl_pair_modes(m, &a->lin, &a->dmp, t, &pr, &npaired, &err) != TL_OK) {
		/* the hints name joints this model lacks: in order, as `modes` does */
		int pair[TL_MAX_TARGETS];
		r->by_rule = 0;
		snprintf(r->pair_note, sizeof r->pair_note, "%s", err.text);
		tl_pair_in_order(&a->dmp, t, pair);
		for (int i = 0; i < TL_MAX_ROOTS; i++) {
			pr.target[i] = -1;
			pr.dominant[i] = -1;
			pr.reason[i] = TL_PAIR_SPARE;
		}
		for (int k = 0; k < t->nmodes; k++) {
			pr.pair[k] = pair[k];
			if (pair[k] >= 0) {
				pr.target[pair[k]] = k;
				pr.reason[pair[k]] = TL_PAIR_PAIRED;
			}
		}
	}
	r->nrows = 0;
	r->noverdamped = 0;
	r->npartner = 0;
	for (int i = 0, osc = 0; i < a->dmp.nmodes; i++) {
		const tl_damped_mode *md = &a->dmp.mode[i];
		tui_mode_row *row;
		if (md->kind == TL_ROOT_OVERDAMPED && tl_damped_partner(&a->dmp, i) >= 0) {
			r->partner_fn[r->npartner++] = md->fn;
			continue;
		}
		if (md->kind == TL_ROOT_OVERDAMPED) {
			r->overdamped_fn[r->noverdamped++] = md->fn;
			continue;
		}
		row = &r->row[r->nrows++];
		row->mode = i;
		row->target = pr.target[i];
		row->number = md->kind == TL_ROOT_OSCILLATORY ? ++osc : 0;
		row->reason = t ? pr.reason[i] : TL_PAIR_SPARE;
		row->dominant = pr.dominant[i];
		if (t && md->kind == TL_ROOT_OSCILLATORY && row->target < 0 &&
		    md->fn < t->min_frequency)
			row->reason = TL_PAIR_BELOW_BAND;
	}
	if (t)
		for (int k = 0; k < t->nmodes; k++)
			if (pr.pair[k] < 0 && r->nrows < TUI_MAX_MODE_ROWS) {
				tui_mode_row *row = &r->row[r->nrows++];
				row->mode = -1;
				row->target = k;
				row->number = 0;
				row->reason = TL_PAIR_SPARE;
				row->dominant = -1;
			}
}

/* The oscillatory mode number paired with each target (0: none), and the modes below the band. */
static void
pairing_of(const tui_results *r, int ntargets, int *num, int *below)
{
	for (int k = 0; k < ntargets; k++)
		num[k] = 0;
	*below = 0;
	for (int i = 0; i < r->nrows; i++) {
		const tui_mode_row *row = &r->row[i];
		if (row->target >= 0 && row->target < ntargets && row->mode >= 0)
			num[row->target] = row->number;
		if (row->reason == TL_PAIR_BELOW_BAND)
			(*below)++;
	}
}

/* Mode numbers paired with the targets in order, "-" for none: "1 2 3 -". */
static size_t
list_modes(char *out, size_t size, const int *num, int n)
{
	size_t used = 0;
	for (int k = 0; k < n && used < size; k++) {
		if (num[k])
			used += (size_t)snprintf(out + used, size - used, "%s%d", k ? " " : "", num[k]);
		else
			used += (size_t)snprintf(out + used, size - used, "%s-", k ? " " : "");
	}
	return used;
}

/* r->pair_change: how the pairing moved from (num0, below0) to r's, and why. */
static void
describe_pair_change(tui_results *r, const tl_targets *t, const int *num0, int below0)
{
	int num[TL_MAX_TARGETS], below, changed = 0;
	char now[4 * TL_MAX_TARGETS + 1], was[4 * TL_MAX_TARGETS + 1];

	r->pair_change[0] = '\0';
	pairing_of(r, t->nmodes, num, &below);
	for (int k = 0; k < t->nmodes; k++)
		changed += num[k] != num0[k];
	if (changed == 0)
		return;
	list_modes(now, sizeof now, num, t->nmodes);
	list_modes(was, sizeof was, num0, t->nmodes);
	if (below != below0)
		snprintf(r->pair_change, sizeof r->pair_change,
			 "re-paired: a mode crossed the band edge %.2f Hz; targets on modes %s, "
			 "were %s", t->min_frequency, now, was);
	else
		snprintf(r->pair_change, sizeof r->pair_change,
			 "re-paired: modes reordered or the shape rule chose anew; targets on "
			 "modes %s, were %s", now, was);
}

tl_status
tui_results_compute(tui_results *r, const tl_model *m, const tl_targets *t)
{
	int num0[TL_MAX_TARGETS], below0 = 0, had = r->valid && t != NULL;
	int next = r->valid ? 1 - r->cur : r->cur;
	tl_analysis *a = &r->an[next];
	tl_error err;
	tl_status st;

	st = tl_analysis_run(m, TL_GRAVITY_MODEL, a, &err);
	if (st == TL_OK)
		st = sweep(r, a, &err);
	if (st != TL_OK) {
		r->stale = r->valid;
		snprintf(r->error, sizeof r->error, "%s", err.text[0] ? err.text : tl_strerror(st));
		/* the FRF arrays may be half written: rebuild them from the good analysis */
		if (r->valid) {
			tl_error ignored;
			sweep(r, &r->an[r->cur], &ignored);
		}
		return st;
	}
	r->cur = next;
	r->valid = 1;
	r->stale = 0;
	r->error[0] = '\0';
	if (had)
		pairing_of(r, t->nmodes, num0, &below0);
	build_rows(r, m, a, t);
	r->pair_change[0] = '\0';
	if (had)
		describe_pair_change(r, t, num0, below0);
	r->gen++;
	return TL_OK;
}

tl_status
tui_results_frf(tui_results *r, const tl_model *m)
{
	tl_error err;
	tl_status st;

	(void)m;
	if (!r->valid)
		return TL_ERR_INVALID;
	st = sweep(r, &r->an[r->cur], &err);
	if (st != TL_OK)
		snprintf(r->error, sizeof r->error, "%s", err.text);
	r->gen++;
	return st;
}
