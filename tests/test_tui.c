/*
 * test_tui.c - the application's parts that need no terminal: the key table
 * (no key shadowed by another in the same context), the editable columns
 * against the core parameter table, checked edits, the undo ring, the
 * layout at several sizes, the results against a direct FRF solve, stale
 * results after a failed recompute, and the recovery file round trip; the
 * lesson layouts, the seat's edits and their undo, and a lesson driven as
 * the keys drive it (check, hint, solution against the closed form, the
 * change rule, the recovery file that brings the student back); the sweep
 * (sweep.h): its range, its points against one-shot runs of the same
 * values, a stop, and the modal sweep of a one-joint chain against the
 * closed forms of one degree of freedom.
 */
#include "config.h"
#include "check.h"
#include "core/datapath.h"
#include "core/fileio.h"
#include "core/frf.h"
#include "tui/actions.h"
#include "tui/app.h"
#include "tui/course.h"
#include "tui/edit.h"
#include "tui/files.h"
#include "tui/seatedit.h"
#include "lesson/expr.h"
#include "tui/keys.h"
#include "tui/layout.h"
#include "tui/results.h"
#include "tui/sweep.h"
#include "core/ranges.h"
#include "core/study.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void
test_keys(void)
{
	for (size_t i = 0; i < tui_nkeys; i++) {
		const tui_key *a = &tui_keys[i];
		CHECK(a->name && a->name[0] && a->help && a->help[0] && a->handler,
		      "key entry %zu lacks a name, help or handler", i);
		CHECK(a->codes[0] != 0, "key entry %zu (%s) has no code", i, a->name);
		CHECK((a->skey == NULL) == (a->slabel == NULL) &&
			      (a->skey == NULL || (a->sprio >= 1 && a->sprio <= 3)),
		      "key %s: status entry needs a key, a label and a priority 1-3", a->name);
		for (size_t j = i + 1; j < tui_nkeys; j++) {
			const tui_key *b = &tui_keys[j];
			if (!(a->ctx & b->ctx))
				continue;
			for (int x = 0; x < TUI_KEY_CODES && a->codes[x]; x++)
				for (int y = 0; y < TUI_KEY_CODES && b->codes[y]; y++)
					CHECK(a->codes[x] != b->codes[y],
					      "key code %d of '%s' is also '%s' in the same context "
					      "(the second is unreachable)",
					      a->codes[x], a->name, b->name);
		}
	}
	/* every context a screen can be in has a way out or back */
	CHECK(tui_key_find('q', TUI_CTX_MAIN) != NULL, "q does nothing on the main screen");
	CHECK(tui_key_find(27, TUI_CTX_INPUT) != NULL, "Esc does not cancel typing");
	CHECK(tui_key_find(27, TUI_CTX_HELP) != NULL, "Esc does not leave the help");
	CHECK(tui_key_find('y', TUI_CTX_ASK) && tui_key_find('n', TUI_CTX_ASK | TUI_CTX_ASK_NO) &&
		      tui_key_find('n', TUI_CTX_ASK | TUI_CTX_ASK_RECOVER),
	      "questions lack y or n");
	/* s saves first only where a question offers it; Esc to the recovery question puts it off */
	CHECK(tui_key_find('s', TUI_CTX_ASK | TUI_CTX_ASK_NO) == NULL,
	      "s acts in a question that does not offer to save first");
	CHECK(tui_key_find('s', TUI_CTX_ASK | TUI_CTX_ASK_NO | TUI_CTX_ASK_SAVE) != NULL &&
		      tui_key_find('s', TUI_CTX_ASK | TUI_CTX_ASK_NO | TUI_CTX_ASK_SAVE)->handler ==
			      tui_act_save_first,
	      "s does not save first where a question offers it");
	CHECK(tui_key_find(27, TUI_CTX_ASK | TUI_CTX_ASK_RECOVER) != NULL &&
		      tui_key_find(27, TUI_CTX_ASK | TUI_CTX_ASK_RECOVER) !=
			      tui_key_find('n', TUI_CTX_ASK | TUI_CTX_ASK_RECOVER),
	      "Esc and n are the same answer to the recovery question");
}

static void
test_columns(void)
{
	tui_column cols[TUI_MAX_COLUMNS];
	int n = tui_columns(cols, TUI_MAX_COLUMNS), want = 0;

	for (size_t i = 0; i < tl_segment_nparams; i++)
		if ((tl_segment_params[i].flags & TL_PF_EDITABLE) &&
		    (tl_segment_params[i].type == TL_PT_REAL || tl_segment_params[i].type == TL_PT_BOOL))
			want++;
	CHECK(n == want, "%d editable columns, the core table has %d", n, want);
	{
		static const char *const first[TUI_MAIN_COLUMNS] = { "stiffness", "damping", "locked",
								      "mass", "inertia" };
		for (int c = 0; c < TUI_MAIN_COLUMNS && c < n; c++)
			CHECK(strcmp(cols[c].p->key, first[c]) == 0, "column %d is %s, expected %s", c,
			      cols[c].p->key, first[c]);
	}
	for (int c = 0; c < n; c++) {
		CHECK(cols[c].p->flags & TL_PF_EDITABLE, "column %s is not editable in the core table",
		      cols[c].sym);
		if (c < TUI_MAIN_COLUMNS)
			CHECK((cols[c].sens >= 0) == (cols[c].p->type == TL_PT_REAL),
			      "column %s: k, c, m and J have a sensitivity, the lock none", cols[c].sym);
		else
			CHECK(cols[c].sens < 0, "column %s: no modal sensitivity is known for it",
			      cols[c].sym);
	}
}

static int
column_of(const tui_column *cols, int n, const char *key)
{
	for (int c = 0; c < n; c++)
		if (strcmp(cols[c].p->key, key) == 0)
			return c;
	return -1;
}

static void
test_edit(tl_model *m)
{
	tui_column cols[TUI_MAX_COLUMNS];
	int n = tui_columns(cols, TUI_MAX_COLUMNS);
	int ck = column_of(cols, n, "stiffness"), cm = column_of(cols, n, "mass");
	int cl = column_of(cols, n, "locked");
	tl_model before = *m;
	tl_error err;

	CHECK(ck >= 0 && cm >= 0 && cl >= 0, "stiffness, mass or locked is not editable");
	if (ck < 0 || cm < 0 || cl < 0)
		return;
	/* refused values leave the model as it was, with the core table's reason */
	CHECK(tui_edit_set(m, 2, &cols[ck], -5, &err) == TL_ERR_INVALID, "negative k accepted");
	CHECK(strstr(err.text, "stiffness must be >= 0") != NULL, "message '%s'", err.text);
	CHECK(tui_edit_set(m, 2, &cols[ck], 2e9, &err) == TL_ERR_INVALID, "k above 1e9 accepted");
	CHECK(tui_edit_set(m, 1, &cols[cm], 0, &err) == TL_ERR_INVALID, "zero mass accepted");
	CHECK(tui_edit_set(m, 1, &cols[cm], NAN, &err) == TL_ERR_INVALID, "NaN mass accepted");
	CHECK(tui_state_same(m, &before), "a refused edit changed the model");
	/* accepted ones */
	CHECK(tui_edit_set(m, 2, &cols[ck], 0, &err) == TL_OK, "k = 0 (the bound) refused: %s",
	      err.text);
	CHECK_REL("k after set", m->seg[2].k, 0.0, 0);
	CHECK(tui_edit_set(m, 2, &cols[ck], 1234.5, &err) == TL_OK, "k = 1234.5 refused");
	CHECK(tui_edit_nudge(m, 2, &cols[ck], TUI_NUDGE_SMALL, &err) == TL_OK, "+1 %% refused");
	CHECK_REL("k after +1 %", m->seg[2].k, 1234.5 * 1.01, 1e-15);
	CHECK(tui_edit_nudge(m, 2, &cols[ck], -TUI_NUDGE_LARGE, &err) == TL_OK, "-10 %% refused");
	CHECK_REL("k after -10 %", m->seg[2].k, 1234.5 * 1.01 / 1.1, 1e-15);
	/* a step down undoes a step up, large and small (issue 14, item 24) */
	CHECK(tui_edit_nudge(m, 2, &cols[ck], TUI_NUDGE_LARGE, &err) == TL_OK, "+10 %% refused");
	CHECK_REL("k after -10 % +10 %", m->seg[2].k, 1234.5 * 1.01, 1e-15);
	CHECK(tui_edit_nudge(m, 2, &cols[ck], -TUI_NUDGE_SMALL, &err) == TL_OK, "-1 %% refused");
	CHECK_REL("k after +1 % -10 % +10 % -1 %", m->seg[2].k, 1234.5, 1e-15);
	/* the seat screen's steps are the same factors */
	CHECK_REL("factor up 10 % times down 10 %",
		  tui_nudge_factor(TUI_NUDGE_LARGE) * tui_nudge_factor(-TUI_NUDGE_LARGE), 1.0, 1e-15);
	CHECK_REL("factor up 1 % times down 1 %",
		  tui_nudge_factor(TUI_NUDGE_SMALL) * tui_nudge_factor(-TUI_NUDGE_SMALL), 1.0, 1e-15);
	CHECK(tui_edit_nudge(m, 2, &cols[cl], TUI_NUDGE_SMALL, &err) == TL_ERR_INVALID,
	      "nudging a switch accepted");
	CHECK(!tui_state_same(m, &before), "an edit not seen as a change");
	CHECK(tui_edit_set(m, 2, &cols[cl], 1, &err) == TL_OK && m->seg[2].locked == 1,
	      "lock by set");
	/* gravity stiffness: off (gravity itself stays, for the impact), on */
	tui_edit_gravity(m, &before, 0);
	CHECK(!tui_gravity_stiffness_on(m) && m->gravity == before.gravity,
	      "gravity stiffness off, gravity %g kept", m->gravity);
	CHECK(!tui_state_same(m, &before) || !before.gravity_stiffness,
	      "switching the linearisation is an edit");
	tui_edit_gravity(m, &before, 1);
	CHECK(tui_gravity_stiffness_on(m) == (before.gravity > 0), "gravity stiffness on");
	/* on a model without gravity, "on" brings the file's or standard gravity */
	m->gravity = 0;
	tui_edit_gravity(m, &before, 1);
	CHECK(tui_gravity_stiffness_on(m) && m->gravity > 0, "stiffness on gives gravity %g",
	      m->gravity);
	*m = before;
}

static void
test_history(tl_model *m)
{
	static tui_history h;
	tl_model start = *m, after3;
	char what[TUI_WHAT_MAX];

	tui_history_reset(&h, m, NULL);
	CHECK(tui_history_undo(&h, m, what, sizeof what) == -1, "undo with no edit");
	for (int i = 1; i <= 3; i++) {
		m->seg[1].k = 100.0 * i;
		snprintf(what, sizeof what, "edit %d", i);
		tui_history_record(&h, m, what);
	}
	after3 = *m;
	CHECK(tui_history_undo_steps(&h) == 3, "can undo %d, expected 3",
	      tui_history_undo_steps(&h));
	CHECK(tui_history_undo(&h, m, what, sizeof what) == 0 && strcmp(what, "edit 3") == 0,
	      "undo names '%s'", what);
	CHECK_REL("k after one undo", m->seg[1].k, 200.0, 0);
	tui_history_undo(&h, m, what, sizeof what);
	tui_history_undo(&h, m, what, sizeof what);
	CHECK(tui_state_same(m, &start), "three undos do not give the start");
	CHECK(tui_history_redo(&h, m, what, sizeof what) == 0 && strcmp(what, "edit 1") == 0,
	      "redo names '%s'", what);
	CHECK_REL("k after redo", m->seg[1].k, 100.0, 0);
	/* a new edit drops what could be redone */
	m->seg[1].k = 777;
	tui_history_record(&h, m, "edit 4");
	CHECK(tui_history_redo(&h, m, what, sizeof what) == -1, "redo after a new edit");
	(void)after3;
	/* the ring: more edits than it holds keeps the newest TUI_UNDO_DEPTH states */
	*m = start;
	tui_history_reset(&h, m, NULL);
	for (int i = 1; i <= TUI_UNDO_DEPTH + 10; i++) {
		m->seg[1].k = (double)i;
		tui_history_record(&h, m, "ring edit");
	}
	CHECK(tui_history_undo_steps(&h) == TUI_UNDO_DEPTH - 1, "can undo %d after overflow",
	      tui_history_undo_steps(&h));
	while (tui_history_undo(&h, m, what, sizeof what) == 0)
		;
	CHECK_REL("oldest state kept", m->seg[1].k, (double)(10 + 1), 0);
	*m = start;
}

static int
inside(const tui_rect *r, const tui_layout *l)
{
	return r->y >= 0 && r->x >= 0 && r->y + r->h <= l->lines && r->x + r->w <= l->cols;
}

static int
overlap(const tui_rect *a, const tui_rect *b)
{
	return a->h > 0 && b->h > 0 && a->w > 0 && b->w > 0 && a->x < b->x + b->w &&
	       b->x < a->x + a->w && a->y < b->y + b->h && b->y < a->y + a->h;
}

static void
test_layout(void)
{
	static const int sizes[][2] = { { 24, 80 }, { 30, 100 }, { 60, 200 }, { 25, 81 } };
	tui_layout l;

	for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
		const tui_rect *v[4];
		tui_layout_compute(&l, sizes[i][0], sizes[i][1], 6, 5);
		v[0] = &l.params;
		v[1] = &l.modes;
		v[2] = &l.shape;
		v[3] = &l.frf;
		CHECK(!l.too_small, "%dx%d called too small", sizes[i][1], sizes[i][0]);
		CHECK(l.title.y == 0 && l.status.y == sizes[i][0] - 1, "title or status misplaced");
		for (int a = 0; a < 4; a++) {
			CHECK(inside(v[a], &l), "%dx%d: view %d outside the screen", sizes[i][1],
			      sizes[i][0], a);
			CHECK(!overlap(v[a], &l.title) && !overlap(v[a], &l.status),
			      "%dx%d: view %d over the title or status line", sizes[i][1], sizes[i][0], a);
			for (int b = a + 1; b < 4; b++)
				CHECK(!overlap(v[a], v[b]), "%dx%d: views %d and %d overlap", sizes[i][1],
				      sizes[i][0], a, b);
		}
		CHECK(l.params.h == 6 + 2, "%dx%d: parameter table of %d rows for 6 segments",
		      sizes[i][1], sizes[i][0], l.params.h);
		CHECK(l.frf.h >= TUI_FRF_MIN_ROWS, "%dx%d: FRF of %d rows", sizes[i][1], sizes[i][0],
		      l.frf.h);
		CHECK(l.params.w + l.shape.w == sizes[i][1], "left and right columns do not fill");
	}
	/* at 80x24 the whole mode table of the default model fits (5 rows + header + line) */
	tui_layout_compute(&l, 24, 80, 6, 5);
	CHECK(l.modes.h == 7, "80x24: mode table of %d rows", l.modes.h);
	tui_layout_compute(&l, 24, 79, 6, 5);
	CHECK(l.too_small, "79 columns not too small");
	tui_layout_compute(&l, 23, 80, 6, 5);
	CHECK(l.too_small, "23 lines not too small");
}

static void
test_results(const tl_model *m0, const tl_targets *t)
{
	static tui_results r;
	static tl_model m;
	tl_frf_work w;
	tl_frf_value v;
	tl_error err;
	unsigned gen;
	int pair[TL_MAX_TARGETS];

	m = *m0;
	tui_results_init(&r);
	CHECK(tui_results_compute(&r, &m, t) == TL_OK, "recompute failed: %s", r.error);
	CHECK(r.valid && !r.stale && r.frf_valid, "results not valid");
	CHECK(r.npts == tl_frf_grid_count(&r.grid), "FRF points");
	/* the sweep against a direct complex solve, at a few frequencies */
	for (int i = 0; i < r.npts; i += 97) {
		CHECK(tl_frf_eval(&tui_results_analysis(&r)->lin, TL_EXCITE_Z, r.f[i], &w, &v, &err) ==
			      TL_OK,
		      "direct solve: %s", err.text);
		CHECK_REL("|apparent mass| at a grid frequency", r.mag[i], cabs(v.mass_z), 1e-9);
	}
	/* the rows hold the pairing `torsolab modes` prints: the rule of tl_pair_modes */
	if (t) {
		tl_pairing pr;
		int npaired;
		CHECK(tl_pair_modes(&m, &tui_results_analysis(&r)->lin, &tui_results_analysis(&r)->dmp,
				    t, &pr, &npaired, &err) == TL_OK,
		      "pairing rule: %s", err.text);
		CHECK(r.by_rule, "the screen paired in order: %s", r.pair_note);
		memcpy(pair, pr.pair, sizeof pair);
		for (int k = 0; k < t->nmodes; k++) {
			int found = 0;
			for (int i = 0; i < r.nrows; i++) {
				if (r.row[i].target != k)
					continue;
				found = 1;
				CHECK(r.row[i].mode == pair[k], "target %d paired with %d, expected %d", k,
				      r.row[i].mode, pair[k]);
			}
			CHECK(found, "target %d has no row", k);
		}
	}
	/* oscillatory rows are numbered 1, 2, ... in order */
	for (int i = 0, n = 0; i < r.nrows; i++)
		if (r.row[i].number > 0)
			CHECK(r.row[i].number == ++n, "row %d numbered %d", i, r.row[i].number);
	/* a failed recompute keeps the last good results, marked stale */
	gen = r.gen;
	for (int s = 0; s < m.nseg; s++)
		m.seg[s].locked = 1;
	CHECK(tui_results_compute(&r, &m, t) != TL_OK, "every joint locked computed");
	CHECK(r.valid && r.stale && r.error[0] && r.gen == gen, "failure did not keep the results");
	CHECK(r.frf_valid, "failure lost the FRF");
	m = *m0;
	CHECK(tui_results_compute(&r, &m, t) == TL_OK && !r.stale && r.gen == gen + 1,
	      "recovery after a failure");
}

static void
test_recovery(const tl_model *m0, const char *dir)
{
	static tl_model m, back;
	char path[TL_PATH_MAX], want[TL_PATH_MAX], origin[TL_PATH_MAX], when[64], *text;
	size_t len;
	tl_error err;

	setenv("XDG_STATE_HOME", dir, 1);
	CHECK(tui_recovery_path(path, sizeof path) == 0, "no recovery path");
	snprintf(want, sizeof want, "%s/torsolab/%s", dir, TUI_RECOVERY_NAME);
	CHECK(strcmp(path, want) == 0, "recovery path %s, expected %s", path, want);
	m = *m0;
	m.seg[2].k = 1400.25;
	m.seg[4].locked = 1;
	m.gravity = 0;
	CHECK(tui_recovery_write(&m, m0->path, "on SIGTERM", NULL, path, sizeof path, &err) ==
		      TL_OK,
	      "recovery write: %s", err.text);
	CHECK(tl_file_read(path, &text, &len, &err) == TL_OK, "recovery file not written");
	if (text) {
		CHECK(strncmp(text, "; torsolab recovery file", 24) == 0, "header: %.40s", text);
		free(text);
	}
	CHECK(tui_recovery_read(path, &back, origin, sizeof origin, when, sizeof when, &err) ==
		      TL_OK,
	      "recovery read: %s", err.text);
	CHECK(strcmp(origin, m0->path) == 0, "origin '%s', expected '%s'", origin, m0->path);
	CHECK(strcmp(back.path, m0->path) == 0, "recovered model's path '%s'", back.path);
	CHECK(when[0] != '\0', "no time in the header");
	CHECK(tui_state_same(&back, &m), "recovered edits differ");
	tui_recovery_remove();
	CHECK(!tl_file_exists(want), "recovery file not removed");
	/* a relative XDG_STATE_HOME is ignored (the specification): HOME is used */
	setenv("XDG_STATE_HOME", "relative/dir", 1);
	setenv("HOME", dir, 1);
	CHECK(tui_recovery_path(path, sizeof path) == 0, "no recovery path from HOME");
	snprintf(want, sizeof want, "%s/.local/state/torsolab/%s", dir, TUI_RECOVERY_NAME);
	CHECK(strcmp(path, want) == 0, "recovery path %s, expected %s", path, want);
}


/* Keys of a lesson act together with the main and seat screens' keys: no code twice. */
static void
test_lesson_keys(void)
{
	for (size_t i = 0; i < tui_nkeys; i++) {
		const tui_key *a = &tui_keys[i];
		if (!(a->ctx & TUI_CTX_LESSON))
			continue;
		for (size_t j = 0; j < tui_nkeys; j++) {
			const tui_key *b = &tui_keys[j];
			if (j == i || !(b->ctx & (TUI_CTX_MAIN | TUI_CTX_SEAT)))
				continue;
			for (int x = 0; x < TUI_KEY_CODES && a->codes[x]; x++)
				for (int y = 0; y < TUI_KEY_CODES && b->codes[y]; y++)
					CHECK(a->codes[x] != b->codes[y],
					      "key code %d of the lesson's '%s' is also '%s' of the "
					      "main or seat screen",
					      a->codes[x], a->name, b->name);
		}
	}
	CHECK(tui_key_find('L', TUI_CTX_MAIN) != NULL, "no lessons key on the main screen");
	CHECK(tui_key_find(27, TUI_CTX_MENU) != NULL, "Esc does not leave the lessons menu");
	CHECK(tui_key_find(27, TUI_CTX_SEAT) != NULL, "Esc does not leave the seat screen");
	CHECK(tui_key_find('c', TUI_CTX_MAIN | TUI_CTX_LESSON) != NULL, "no check key in a lesson");
}

static int
empty(const tui_rect *r)
{
	return r->w <= 0 || r->h <= 0;
}

static void
test_layout_lesson(void)
{
	static const int sizes[][2] = { { 24, 80 }, { 30, 100 }, { 40, 129 }, { 40, 140 }, { 60, 200 } };
	tui_layout l;

	for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++)
		for (int plots = 0; plots <= 1; plots++) {
			int lines = sizes[i][0], cols = sizes[i][1];
			const tui_rect *v[6];
			tui_layout_lesson(&l, lines, cols, 6, 5, plots);
			v[0] = &l.params;
			v[1] = &l.modes;
			v[2] = &l.shape;
			v[3] = &l.frf;
			v[4] = &l.ltask;
			v[5] = &l.ltext;
			CHECK(!l.too_small, "%dx%d called too small", cols, lines);
			for (int a = 0; a < 6; a++) {
				if (empty(v[a]))
					continue;
				CHECK(inside(v[a], &l), "%dx%d lesson: view %d outside", cols, lines, a);
				CHECK(!overlap(v[a], &l.title) && !overlap(v[a], &l.status),
				      "%dx%d lesson: view %d over the title or status", cols, lines, a);
				for (int b = a + 1; b < 6; b++)
					CHECK(empty(v[b]) || !overlap(v[a], v[b]),
					      "%dx%d lesson: views %d and %d overlap", cols, lines, a, b);
			}
			CHECK(l.lesson_wide == (cols >= TUI_LESSON_WIDE_COLS), "%dx%d: wide %d", cols,
			      lines, l.lesson_wide);
			if (l.lesson_wide) {
				CHECK(!empty(&l.shape) && !empty(&l.frf) && !empty(&l.ltask) &&
					      !empty(&l.ltext),
				      "%dx%d: the wide layout lacks a view", cols, lines);
				CHECK(l.params.w + l.shape.w + l.ltask.w == cols,
				      "%dx%d: the three columns do not fill", cols, lines);
				CHECK(cols - l.ltask.w >= TUI_MIN_COLS, "%dx%d: the main part is narrower "
				      "than 80", cols, lines);
			} else if (plots) {
				CHECK(empty(&l.ltask) && empty(&l.ltext) && !empty(&l.shape) &&
					      !empty(&l.frf),
				      "%dx%d: the plots asked for, not shown", cols, lines);
			} else {
				CHECK(empty(&l.shape) && empty(&l.frf), "%dx%d: plots under the lesson",
				      cols, lines);
				CHECK(l.ltask.h >= TUI_LESSON_TASK_ROWS, "%dx%d: task panel of %d rows",
				      cols, lines, l.ltask.h);
				CHECK(l.ltext.w == cols && l.ltext.h >= TUI_FRF_MIN_ROWS,
				      "%dx%d: text panel %dx%d", cols, lines, l.ltext.w, l.ltext.h);
			}
			CHECK(l.params.h == 6 + 2, "%dx%d lesson: parameter table of %d rows", cols,
			      lines, l.params.h);
		}
}

/* The seat's rows against the core tables, checked edits, values in the undo history. */
static void
test_seat(const tl_model *m0)
{
	static tl_seat s, s0;
	static tl_model m;
	static tui_history h;
	tui_seat_row rows[TUI_SEAT_MAX_ROWS];
	char path[TL_PATH_MAX], what[TUI_WHAT_MAX];
	int n, want = 0, backset = -1, smax = -1;
	tl_error err;

	if (tl_data_find("seats", TL_DEFAULT_SEAT, NULL, path, sizeof path, &err) != TL_OK ||
	    tl_seat_read(path, &s, &err) != TL_OK) {
		CHECK(0, "the default seat: %s", err.text);
		return;
	}
	s0 = s;
	n = tui_seat_rows(&s, rows, TUI_SEAT_MAX_ROWS);
	for (size_t k = 0; k < tl_seat_nsections; k++) {
		const tl_seat_section *sec = &tl_seat_sections[k];
		for (size_t i = 0; i < *sec->n; i++)
			if ((sec->table[i].flags & TL_PF_EDITABLE) &&
			    (sec->table[i].type == TL_PT_REAL || sec->table[i].type == TL_PT_BOOL))
				want += sec->type ? 1 : s.nzones;
	}
	CHECK(n == want, "%d seat rows, the core tables have %d editable numbers", n, want);
	for (int i = 0; i < n; i++) {
		if (strcmp(rows[i].p->key, "backset") == 0)
			backset = i;
		if (rows[i].zone == 0 && strcmp(rows[i].p->key, "s_max") == 0)
			smax = i;
	}
	CHECK(backset >= 0 && smax >= 0, "no backset or zone s_max row");
	if (backset < 0 || smax < 0)
		return;
	{
		char name[3 * TL_NAME_MAX];
		tui_seat_row_name(&s, &rows[backset], name, sizeof name);
		CHECK(strcmp(name, "seat.head_restraint.backset") == 0, "row named %s", name);
	}
	CHECK(tui_seat_set(&s, &rows[backset], 0.04, &err) == TL_OK, "backset 0.04: %s", err.text);
	CHECK_REL("backset set", s.hr_backset, 0.04, 0);
	CHECK(tui_seat_set(&s, &rows[backset], 0.9, &err) != TL_OK, "backset 0.9 m (max 0.5) taken");
	CHECK_REL("a refused backset changes nothing", s.hr_backset, 0.04, 0);
	/* within its own bounds, but the zone would end below its start: the seat refuses it */
	CHECK(tui_seat_set(&s, &rows[smax], s.zone[0].s_min - 0.01, &err) != TL_OK,
	      "a zone ending below its start taken");
	CHECK_REL("a refused zone end changes nothing", s.zone[0].s_max, s0.zone[0].s_max, 0);
	/* the history keeps the seat with the model */
	s = s0;
	m = *m0;
	tui_history_reset(&h, &m, &s);
	CHECK(tui_seat_set(&s, &rows[backset], 0.02, &err) == TL_OK, "backset 0.02: %s", err.text);
	tui_history_record(&h, &m, "backset");
	m.seg[1].k *= 2;
	tui_history_record(&h, &m, "k");
	CHECK(tui_history_undo(&h, &m, what, sizeof what) == 0, "undo k");
	CHECK_REL("undo k: k back", m.seg[1].k, m0->seg[1].k, 0);
	CHECK_REL("undo k: the seat stays", s.hr_backset, 0.02, 0);
	CHECK(tui_history_undo(&h, &m, what, sizeof what) == 0 && strcmp(what, "backset") == 0,
	      "undo the seat edit: %s", what);
	CHECK_REL("undo: the backset back", s.hr_backset, s0.hr_backset, 0);
	CHECK(tui_seat_same(&s, &s0), "after the undo the seat is its file's");
	CHECK(tui_history_redo(&h, &m, what, sizeof what) == 0, "redo");
	CHECK_REL("redo: the backset again", s.hr_backset, 0.02, 0);
	/* a seat read after the history began: earlier states take its values */
	s = s0;
	m = *m0;
	tui_history_reset(&h, &m, NULL);
	m.seg[0].k *= 1.5;
	tui_history_record(&h, &m, "k before the seat");
	tui_history_attach_seat(&h, &s);
	CHECK(tui_seat_set(&s, &rows[backset], 0.03, &err) == TL_OK, "backset 0.03");
	tui_history_record(&h, &m, "backset");
	tui_history_undo(&h, &m, what, sizeof what);
	tui_history_undo(&h, &m, what, sizeof what);
	CHECK_REL("undo past the seat's arrival: backset of the file", s.hr_backset, s0.hr_backset,
		  0);
	CHECK_REL("and k of the file", m.seg[0].k, m0->seg[0].k, 0);
}

/* Lesson 1 driven as the keys drive it, without a terminal. */
static void
test_course(const char *dir)
{
	char ldir[TL_PATH_MAX], path[TL_PATH_MAX + 32], rec[TL_PATH_MAX];
	tui_app *app = tui_app_alloc(), *back = tui_app_alloc();
	tui_course *c;
	tl_error err;
	const char *origin;
	char *header;
	double J, mass, a, g, k_closed, k_solved;

	if (app == NULL || back == NULL || tl_lesson_dir(ldir, sizeof ldir, &err) != TL_OK) {
		CHECK(0, "no lessons to drive: %s", err.text);
		tui_app_free(app);
		tui_app_free(back);
		return;
	}
	snprintf(path, sizeof path, "%s/01-pendulum.txt", ldir);
	CHECK(tui_course_open(app, path, &err) == TL_OK, "lesson 1: %s", err.text);
	c = &app->course;
	if (!tui_course_active(app)) {
		tui_app_free(app);
		tui_app_free(back);
		return;
	}
	CHECK(strcmp(c->name, "01-pendulum") == 0 && c->number == 1, "lesson %s (%d)", c->name,
	      c->number);
	CHECK(app->model.path[0] == '\0', "the lesson's model has a path: saving would not ask");
	CHECK(!tui_app_modified(app), "a lesson just opened is modified");
	/* task 2 changes the CG height: the table gains that column, always shown */
	{
		int have = 0;
		for (int k = 0; k < app->ncols_required; k++)
			have |= strcmp(app->cols[k].p->key, "cg_axial") == 0;
		CHECK(have, "no cg_axial column for task 2");
	}
	tui_course_evaluate(app);
	CHECK(c->res.state == TL_TASK_OPEN, "task 1 is %s at the start",
	      tui_course_state_name(c->res.state));
	CHECK(c->nlines > 10 && c->doc.s != NULL, "the text has %d lines", c->nlines);
	CHECK(tui_course_allows(app, 0, tl_params_find(tl_segment_params, tl_segment_nparams,
						      "stiffness")) == 1,
	      "task 1 does not allow T1.stiffness");
	CHECK(tui_course_allows(app, 0, tl_params_find(tl_segment_params, tl_segment_nparams,
						      "mass")) == 0,
	      "task 1 allows the mass");
	/* a wrong edit, then check: a try and the first hint */
	app->model.seg[0].k *= 1.01;
	tui_course_changed(app);
	tui_act_lesson_check(app, 'c');
	CHECK(c->res.state == TL_TASK_OPEN && c->res.tries == 1, "after a wrong try: %s, %d tries",
	      tui_course_state_name(c->res.state), c->res.tries);
	CHECK(c->hint == 0 && c->hint_text && strstr(c->hint_text, "square"),
	      "the first hint is not shown");
	/* show me: the solved k is the closed form k = (2 pi f)^2 (J + m a^2) + m g a */
	tui_course_show(app);
	tui_course_evaluate(app);
	CHECK(c->res.state == TL_TASK_MET, "after the solution: %s",
	      tui_course_state_name(c->res.state));
	J = app->model.seg[0].J;
	mass = app->model.seg[0].m;
	a = app->model.seg[0].cg_axial;
	g = app->model.gravity;
	k_closed = pow(2 * M_PI * 1.3, 2) * (J + mass * a * a) + mass * g * a;
	k_solved = app->model.seg[0].k;
	CHECK_REL("solved k(T1) against the closed form", k_solved, k_closed, 1e-6);
	CHECK(c->done_line > c->task_line, "the done text is not shown");
	CHECK(tui_history_undo_steps(&app->hist) == 1, "the solution is not one edit");
	/* the mass is outside task 1's rule */
	app->model.seg[0].m *= 1.01;
	tui_course_changed(app);
	tui_course_evaluate(app);
	CHECK(c->res.state == TL_TASK_BROKEN && strcmp(c->res.changed, "head_neck.mass") == 0,
	      "a changed mass: %s (%s)", tui_course_state_name(c->res.state), c->res.changed);
	app->model.seg[0].m = mass;
	/* task 2 from the solved model; k changed in it breaks its rule */
	tui_course_begin(app, 1);
	tui_course_evaluate(app);
	CHECK(c->task == 1 && c->res.state == TL_TASK_OPEN, "task 2: %d, %s", c->task,
	      tui_course_state_name(c->res.state));
	app->model.seg[0].k = 25;
	tui_course_evaluate(app);
	CHECK(c->res.state == TL_TASK_BROKEN, "k changed in task 2: %s",
	      tui_course_state_name(c->res.state));
	/* the recovery file: lesson, task, and the task's start */
	setenv("XDG_STATE_HOME", dir, 1);
	header = tui_course_recovery_header(app, &origin);
	CHECK(header && strstr(header, "; task = 2\n"), "recovery header: %s", header ? header : "-");
	CHECK(tui_recovery_write(&app->model, origin, "test", header, rec, sizeof rec, &err) ==
		      TL_OK,
	      "recovery write: %s", err.text);
	free(header);
	{
		char lesson[TL_PATH_MAX];
		int task = 0;
		CHECK(tui_course_recovery_lesson(rec, lesson, sizeof lesson, &task) && task == 2 &&
			      strcmp(lesson, path) == 0,
		      "the recovery file names %s task %d", lesson, task);
	}
	CHECK(tui_course_recover(back, rec, &err) == TL_OK, "recover: %s", err.text);
	if (tui_course_active(back)) {
		tui_course_evaluate(back);
		CHECK(back->course.task == 1, "recovered into task %d", back->course.task + 1);
		CHECK_REL("recovered k(T1)", back->model.seg[0].k, 25, 0);
		CHECK(back->course.res.state == TL_TASK_BROKEN &&
			      strcmp(back->course.res.changed, "T1.stiffness") == 0,
		      "recovered task 2 does not find k(T1) changed from its start: %s (%s)",
		      tui_course_state_name(back->course.res.state), back->course.res.changed);
		CHECK_REL("the task's start is the solved k", back->course.res.changed_from, k_solved,
			  1e-12);
		CHECK(tui_app_modified(back), "recovered work is not unsaved work");
		/* leaving goes back to a model of its own */
		tui_course_leave(back);
		CHECK(!tui_course_active(back) && back->model.path[0], "leaving the lesson: no model");
	}
	tui_recovery_remove();
	tui_app_free(app);
	tui_app_free(back);
}

static tl_status
sweep_address(const char *addr, tl_range *r)
{
	tl_error err;
	tl_status st = tl_range_parse_address(addr, r, &err);

	CHECK(st == TL_OK, "address %s: %s", addr, err.text);
	return st;
}

/* The sweep's range: the ranges file's, else +- 50 % cut to the bounds; none for 0. */
static void
test_sweep_range(const tl_model *m0)
{
	static tl_ranges rg;
	char path[TL_PATH_MAX], from[TL_PATH_MAX + 64];
	const tl_param *fr = tl_params_find(tl_contact_params, tl_contact_nparams,
					    "friction");
	tl_range r;
	tl_error err;

	(void)m0;
	if (tl_data_find("ranges", TL_DEFAULT_RANGES, NULL, path, sizeof path, &err) != TL_OK ||
	    tl_ranges_read(path, &rg, &err) != TL_OK) {
		CHECK(0, "the shipped ranges: %s", err.text);
		return;
	}
	if (sweep_address("model:segment neck.stiffness", &r) != TL_OK)
		return;
	CHECK(tui_sweep_range(&r, 12.4, NULL, &rg, from, sizeof from, &err) == TL_OK, "%s",
	      err.text);
	CHECK(r.low == 9.11 && r.high == 16.85 && strstr(from, "k_T1"),
	      "k(T1) swept over k_T1 of the ranges: %g to %g (%s)", r.low, r.high, from);
	CHECK(tui_sweep_range(&r, 12, NULL, NULL, from, sizeof from, &err) == TL_OK &&
		      r.low == 6 && r.high == 18,
	      "without a range: 12 +- 50 %%: %g to %g", r.low, r.high);
	/* a seat value whose +50 % passes its bound (friction <= 2) is cut there */
	if (fr == NULL || sweep_address("seat:contact.friction", &r) != TL_OK) {
		CHECK(fr != NULL, "the friction's table entry");
		return;
	}
	CHECK(tui_sweep_range(&r, 1.6, fr, NULL, from, sizeof from, &err) == TL_OK &&
		      r.low == 0.8 && r.high == fr->max,
	      "friction 1.6 +- 50 %% cut at %g: %g to %g", fr->max, r.low, r.high);
	CHECK(tui_sweep_range(&r, 0, fr, NULL, from, sizeof from, &err) != TL_OK,
	      "a value of 0 without a range has nothing to sweep");
}

static double fake_now;
static double fake_clock(void) { return fake_now += 1e-3; }

static int
read_inputs(tl_seat *seat, tl_pulse *p)
{
	char path[TL_PATH_MAX];
	tl_error err;

	tl_pulse_init(p);
	if (tl_data_find("seats", TL_DEFAULT_SEAT, NULL, path, sizeof path, &err) != TL_OK ||
	    tl_seat_read(path, seat, &err) != TL_OK ||
	    tl_data_find("pulses", TL_DEFAULT_PULSE, NULL, path, sizeof path, &err) != TL_OK ||
	    tl_pulse_read(path, p, &err) != TL_OK) {
		CHECK(0, "the shipped seat and pulse: %s", err.text);
		return -1;
	}
	return 0;
}

/*
 * The stepped sweep's points are the one-shot runs of the same values
 * (tl_study_impact, what `sweep` calls), to the last bit; a stop keeps the
 * points done and frees the run.
 */
static void
test_sweep_points(const tl_model *m0)
{
	static tl_seat seat, s1;
	static tl_model m1;
	static tui_sweep sw;
	tl_pulse p;
	tl_range r;
	tl_error err;
	int guard = 0;

	if (read_inputs(&seat, &p) != 0 || sweep_address("seat:backrest.mass", &r) != TL_OK)
		return;
	r.low = 8;
	r.high = 12;
	if (tui_sweep_start(&sw, &r, "backrest mass", 3, m0, &seat, &p, 1, 0, &err) != TL_OK) {
		CHECK(0, "sweep start: %s", err.text);
		tl_pulse_done(&p);
		return;
	}
	CHECK(!sw.have_modal, "no modal sweep of a seat value");
	CHECK(sw.npoints == 3 && sw.pt[0].value == 8 && sw.pt[1].value == 10 && sw.pt[2].value == 12,
	      "the grid 8, 10, 12: %g %g %g", sw.pt[0].value, sw.pt[1].value, sw.pt[2].value);
	CHECK(sw.current == seat.back_mass, "the value now %g (seat %g kg)", sw.current,
	      seat.back_mass);
	while (sw.state == TUI_SWEEP_RUNNING && guard++ < 1000000)
		tui_sweep_step(&sw, 0.05, fake_clock);
	CHECK(sw.state == TUI_SWEEP_DONE && sw.done == 3, "the sweep ends: state %d, %d done",
	      (int)sw.state, sw.done);
	CHECK(tui_sweep_progress(&sw) == 1, "progress 1 at the end");
	for (int i = 0; i < sw.done; i++) {
		for (int t = 0; t < TUI_SWEEP_NTORSO; t++) {
			tl_impact_opts o;
			tl_impact_metrics want;
			tl_impact_opts_default(&o);
			o.torso = t ? TL_TORSO_RIGID : TL_TORSO_FLEXIBLE;
			s1 = seat;
			m1 = *m0;
			if (tl_range_set_in(&r, &s1, &m1, NULL, sw.pt[i].value, &err) != TL_OK ||
			    tl_seat_validate(&s1, &err) != TL_OK ||
			    tl_study_impact(&m1, &s1, &p, &o, NULL, &want, &err) != TL_OK) {
				CHECK(!sw.pt[i].ok, "point %d: the one-shot run fails (%s), the sweep's "
				      "did not", i, err.text);
				continue;
			}
			CHECK(sw.pt[i].ok, "point %d failed: %s", i, sw.pt[i].why);
			for (size_t k = 0; k < tl_metric_ndefs; k++) {
				double a = tl_metric_defs[k].get(&sw.pt[i].m[t]);
				double b = tl_metric_defs[k].get(&want);
				CHECK((isnan(a) && isnan(b)) || a == b,
				      "point %d torso %d %s: sweep %.17g, one-shot run %.17g", i, t,
				      tl_metric_defs[k].name, a, b);
			}
		}
	}
	/* a stop: the point running is dropped, those done stay */
	if (tui_sweep_start(&sw, &r, "backrest mass", 5, m0, &seat, &p, 0, 0, &err) == TL_OK) {
		tui_sweep_step(&sw, 0.003, fake_clock);
		tui_sweep_cancel(&sw);
		CHECK(sw.state == TUI_SWEEP_CANCELLED && sw.done < 5 && sw.w == NULL,
		      "a stop: state %d, %d of 5 done", (int)sw.state, sw.done);
		CHECK(tui_sweep_step(&sw, 1, fake_clock) == 0 && sw.state == TUI_SWEEP_CANCELLED,
		      "nothing runs after a stop");
	}
	tui_sweep_free(&sw);
	tui_sweep_free(&sw);   /* safe twice */
	tl_pulse_done(&p);
}

/*
 * The modal sweep of a chain with one free joint and no gravity: one
 * degree of freedom, I theta'' + c theta' + k theta = 0, so at every grid
 * value f_n^2 / k = 1 / (4 pi^2 I) is the same and the damping ratio is
 * c / (2 sqrt(k I)) = pi c f_n / k.
 */
static void
test_sweep_modal(const tl_model *m0)
{
	static tl_model m;
	static tl_seat seat;
	static tui_sweep sw;
	tl_pulse p;
	tl_range r;
	tl_error err;
	int free_joint = -1;
	double ratio0 = NAN, c;

	if (read_inputs(&seat, &p) != 0)
		return;
	m = *m0;
	m.gravity = 0;
	for (int i = 0; i < m.nseg; i++) {
		m.seg[i].locked = strcmp(m.seg[i].name, "neck") != 0;
		if (!m.seg[i].locked)
			free_joint = i;
	}
	if (free_joint < 0 || sweep_address("model:segment neck.stiffness", &r) != TL_OK) {
		CHECK(free_joint >= 0, "the default model has a neck segment");
		tl_pulse_done(&p);
		return;
	}
	c = m.seg[free_joint].c;
	r.low = 5;
	r.high = 50;
	if (tui_sweep_start(&sw, &r, "k(T1)", 3, &m, &seat, &p, 1, 0, &err) != TL_OK) {
		CHECK(0, "modal sweep start: %s", err.text);
		tl_pulse_done(&p);
		return;
	}
	CHECK(sw.have_modal && sw.nmodes == 1 && sw.nmodal == TUI_SWEEP_MODAL_POINTS,
	      "one free joint: one mode at %d values (%d modes, %s)", sw.nmodal, sw.nmodes,
	      sw.modal_error);
	for (int i = 0; sw.have_modal && i < sw.nmodal; i++) {
		double k = sw.modal_x[i], f = sw.fn[0][i];
		double ratio = f * f / k;
		if (i == 0)
			ratio0 = ratio;
		CHECK(k == r.low + i * (r.high - r.low) / (sw.nmodal - 1), "grid value %d: %g", i, k);
		CHECK_REL("f_n^2 / k of one degree of freedom", ratio, ratio0, 1e-9);
		CHECK_REL("damping ratio pi c f_n / k", sw.zeta[0][i], M_PI * c * f / k, 1e-9);
	}
	tui_sweep_free(&sw);
	tl_pulse_done(&p);
}

int
main(void)
{
	static tl_model m;
	static tl_targets t;
	char why[TL_ERROR_MAX], dir[] = "/tmp/torsolab-test-tui.XXXXXX";
	tl_error err;
	int ht;

	test_keys();
	test_columns();
	test_layout();
	if (tui_model_open(NULL, &m, &err) != TL_OK) {
		printf("FAIL: the default model: %s\n", err.text);
		return 1;
	}
	ht = tui_targets_load(&m, &t, why, sizeof why);
	CHECK(ht == 1, "the default model's targets: %s", why);
	test_edit(&m);
	test_history(&m);
	test_results(&m, ht == 1 ? &t : NULL);
	if (mkdtemp(dir) == NULL) {
		printf("FAIL: mkdtemp\n");
		return 1;
	}
	test_recovery(&m, dir);
	test_lesson_keys();
	test_layout_lesson();
	test_seat(&m);
	test_course(dir);
	test_sweep_range(&m);
	test_sweep_points(&m);
	test_sweep_modal(&m);
	{
		char cmd[sizeof dir + 16];
		snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
		if (system(cmd) != 0)
			printf("note: could not remove %s\n", dir);
	}
	return check_done("test_tui");
}
