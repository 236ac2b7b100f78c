/*
 * test_lesson.c - the lesson engine (lesson.h, expr.h): expressions against
 * hand values, fill-ins against the pendulum's closed form, @solve
 * against the inverted formula, live checks (open, met, broken, hints),
 * the self-check's verdicts, wrapping, and the parser's FILE:LINE errors.
 *
 * The model is lessons/models/head-on-t1.ini (one rigid body on T1):
 *     f = sqrt((k - m g a) / (J + m a^2)) / (2 pi)
 * computed here from the model's own numbers, independently of the
 * eigensolver the engine uses.
 */
#include "config.h"
#include "check.h"
#include "lesson/lesson.h"
#include "core/model.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char lessons_dir[TL_PATH_MAX];

#define HEAD "@lesson Test lesson\n@model models/head-on-t1.ini\n"

static tl_lesson *
parse(const char *text, tl_error *err)
{
	tl_lesson *l = NULL;

	if (tl_lesson_parse(text, strlen(text), "test.txt", lessons_dir, &l, err) != TL_OK)
		return NULL;
	return l;
}

/*
 * A run of lesson l and its start model in m (the two steps every test here
 * begins with); a failed allocation ends the test program, which cannot go
 * on without a run.
 */
static tl_lesson_run *
start_run(const tl_lesson *l, tl_model *m)
{
	tl_lesson_run *run = NULL;
	tl_error err;

	if (tl_lesson_run_alloc(l, &run, &err) != TL_OK) {
		printf("FAIL: tl_lesson_run_alloc: %s\n", err.text);
		exit(1);
	}
	tl_lesson_start_model(l, m);
	return run;
}

/* The same, with task 1 begun and the state analysed: the student at the first task. */
static tl_lesson_run *
start_first_task(const tl_lesson *l, tl_model *m)
{
	tl_lesson_run *run = start_run(l, m);
	tl_error err;

	CHECK(tl_lesson_begin_task(run, 0, m, TL_GRAVITY_MODEL, &err) == TL_OK, "task 1 begun: %s",
	      err.text);
	tl_lesson_update(run, m, TL_GRAVITY_MODEL);
	return run;
}

/* Closed form of the pendulum for model m (one upright segment, CG on the axis). */
static double
pendulum_f(const tl_model *m)
{
	const tl_segment *s = &m->seg[0];
	double K = s->k - s->m * m->gravity * s->cg_axial;
	double M = s->J + s->m * s->cg_axial * s->cg_axial;

	return sqrt(K / M) / (2 * M_PI);
}

/* Render the intro of a lesson with one text line, from its start model. */
static char *
render_intro(const char *text, tl_status *st, tl_error *err)
{
	char buf[2048];
	tl_lesson *l;
	tl_lesson_run *run;
	tl_model m;
	char *out = NULL;

	snprintf(buf, sizeof buf, HEAD "%s\n", text);
	l = parse(buf, err);
	if (l == NULL) {
		*st = err->status;
		return NULL;
	}
	run = start_run(l, &m);
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	*st = tl_lesson_render(run, TL_PART_INTRO, 0, 0, &out, err);
	tl_lesson_run_free(run);
	tl_lesson_free(l);
	return out;
}

static void
test_expressions(void)
{
	static const struct {
		const char *expr;
		double want;
	} cases[] = {
		{ "-2^2", -4 },
		{ "2^3^2", 512 },
		{ "(1 + 2) * 3 - 4 / 8", 8.5 },
		{ "2*pi", 2 * M_PI },
		{ "deg(pi/4)", 45 },
		{ "rad(180)", M_PI },
		{ "min(3, 2) + max(3, 2)", 5 },
		{ "atan2(1, 1)", M_PI / 4 },
		{ "T1.stiffness", 21 },
		{ "head_neck.mass", 6.2 },
		{ "T1.locked", 0 },
		{ "gravity", 9.80665 },
		{ "g", 9.80665 },
		{ "ndof + nosc", 2 },
		{ "total_mass", 6.2 },
		{ "zpos(head_neck)", 0.137 },
		{ "zpos(top)", 0.275 },
		{ "xpos(T1)", 0 },
		{ "M(T1,T1)", 0.0566 + 6.2 * 0.137 * 0.137 },
		{ "Kg(T1,T1)", -6.2 * 9.80665 * 0.137 },
		{ "K(T1,T1) - Ks(T1,T1) - Kg(T1,T1)", 0 },
		{ "C(T1,T1)", 0.6 },
		{ "phiMphi(1,1)", 1 },
		{ "phiKphi(1,1) - omega2(1)", 0 },
		{ "mac(1,1)", 1 },
		{ "mpc(1)", 1 },
		{ "shape(1, T1)", 1 },
		{ "phase(1, T1)", 0 },
		/* one degree of freedom: |lambda| = omega_n, 2 zeta omega_n M = c */
		{ "fn(1) - f(1)", 0 },
		{ "zeta(1) - C(T1,T1)/(2*sqrt(K(T1,T1)*M(T1,T1)))", 0 },
		{ "fd(1) - fn(1)*sqrt(1 - zeta(1)^2)", 0 },
		/* d f/d k = 1 / (8 pi^2 f M) */
		{ "dfdk(1,T1)*8*pi^2*f(1)*M(T1,T1)", 1 },
		/* low-frequency apparent mass of a body on a moving base: its mass */
		{ "frf(mass, 0.01)", 6.2 },
	};
	tl_error err;
	tl_lesson *l = parse(HEAD, &err);
	tl_lesson_run *run;
	tl_model m;

	CHECK(l != NULL, "minimal lesson: %s", err.text);
	if (l == NULL)
		return;
	run = start_run(l, &m);
	CHECK(tl_lesson_update(run, &m, TL_GRAVITY_MODEL) == TL_OK, "analysis of head-on-t1");
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		double v = NAN;
		tl_status st = tl_lesson_eval_string(l, run, cases[i].expr, &v, &err);
		CHECK(st == TL_OK, "%s: %s", cases[i].expr, err.text);
		if (cases[i].want == 0)
			CHECK_ABS(cases[i].expr, v, 0, 1e-9);
		else
			CHECK_REL(cases[i].expr, v, cases[i].want, 1e-6);
	}
	{
		double v;
		CHECK_REL("f(1) against the closed form",
			  (tl_lesson_eval_string(l, run, "f(1)", &v, &err), v), pendulum_f(&m), 1e-12);
	}
	{
		static const struct {
			const char *expr, *why;
		} bad[] = {
			{ "1/0", "division by zero" },
			{ "sqrt(-1)", "negative" },
			{ "log(0)", "not a positive" },
			{ "f(2)", "mode numbers run from 1 to 1" },
			{ "f(1.5)", "mode numbers run from 1 to 1" },
			{ "zeta(0)", "run from 1 to 1" },
			{ "start(f(1))", "only inside a task" },
			{ "target_f(1)", "no targets" },
			{ "(-8)^(1/3)", "fractional power" },
		};
		for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
			double v;
			tl_status st = tl_lesson_eval_string(l, run, bad[i].expr, &v, &err);
			CHECK(st != TL_OK && strstr(err.text, bad[i].why) != NULL,
			      "%s: expected an error with '%s', got %d '%s'", bad[i].expr, bad[i].why,
			      (int)st, st == TL_OK ? "" : err.text);
		}
	}
	/* gravity switched off by the caller's mode, not the model */
	{
		double v;
		tl_lesson_update(run, &m, TL_GRAVITY_OFF);
		tl_lesson_eval_string(l, run, "g", &v, &err);
		CHECK_ABS("g with gravity off", v, 0, 0);
		tl_lesson_eval_string(l, run, "Kg(T1,T1)", &v, &err);
		CHECK_ABS("Kg with gravity off", v, 0, 0);
	}
	/* a failed analysis is reported, parameters still evaluate */
	{
		double v;
		m.seg[0].locked = 1;
		CHECK(tl_lesson_update(run, &m, TL_GRAVITY_MODEL) != TL_OK, "all joints locked");
		CHECK(tl_lesson_eval_string(l, run, "f(1)", &v, &err) != TL_OK &&
			      strstr(err.text, "no analysis") != NULL,
		      "f(1) of a locked chain: %s", err.text);
		CHECK(tl_lesson_eval_string(l, run, "T1.locked", &v, &err) == TL_OK && v == 1,
		      "T1.locked of a locked chain");
	}
	tl_lesson_run_free(run);
	tl_lesson_free(l);
}

static void
test_fill_ins(void)
{
	tl_error err;
	tl_status st;
	tl_model m;
	char want[256], *out;

	tl_model_read(strcat(strcpy(want, lessons_dir), "/models/head-on-t1.ini"), &m, &err);
	snprintf(want, sizeof want, "The mode is at %.4f Hz.\n", pendulum_f(&m));
	out = render_intro("The mode is at {f(1):.4f} Hz.", &st, &err);
	CHECK(st == TL_OK && out && strcmp(out, want) == 0, "f(1) fill-in: '%s' vs '%s'",
	      out ? out : "(null)", want);
	free(out);

	static const struct {
		const char *text, *want;
	} cases[] = {
		{ "k = {T1.stiffness}", "k = 21\n" },
		{ "k = {T1.stiffness:.2f}", "k = 21.00\n" },
		{ "k = {T1.stiffness:.3e}", "k = 2.100e+01\n" },
		{ "n = {ndof:d} dof", "n = 1 dof\n" },
		{ "m = {head_neck.mass*1000:.5g} g", "m = 6200 g\n" },
		{ "braces {{like this}} stay", "braces {like this} stay\n" },
		{ "zero {0 - 0.0001:.2f}", "zero 0.00\n" },
		{ "[{T1.stiffness:6.1f}] [{ndof:3d}] [{-0.0001:5.2f}]", "[  21.0] [  1] [ 0.00]\n" },
		/* negative values keep their minus on every path of the format */
		{ "Kg = {Kg(T1,T1):.2f}", "Kg = -8.33\n" },
		{ "{-3.3:.2f} {-3.3:.3g} {-3.3:.2e} {-3.3} {-3.3:d}", "-3.30 -3.3 -3.30e+00 -3.3 -3\n" },
		{ "[{-3.3:7.2f}] [{-3.3:7.3g}] [{-3.3:10.2e}] [{-3.3:4d}]",
		  "[  -3.30] [   -3.3] [ -3.30e+00] [  -3]\n" },
		{ "small {-0.00012} {-0.00012:.2e} {-0.006:.2f}", "small -0.00012 -1.20e-04 -0.01\n" },
		{ "large {-123456789:.4g} {-123456789:.1f} {-123456789:d} {123456789:.4g}",
		  "large -1.235e+08 -123456789.0 -123456789 1.235e+08\n" },
		/* a rounded zero has no sign, with or without a width */
		{ "zeros {-0.004:.2f} {-0.4:d} {-0.00001:.1e} {0*(-1)} {-0.00004:.3f}",
		  "zeros 0.00 0 -1.0e-05 0 0.000\n" },
		{ "[{-0.004:6.2f}] [{-0.4:3d}] [{0*(-1):4.1g}]", "[  0.00] [  0] [   0]\n" },
		{ "two {1+1} and {2*2}", "two 2 and 4\n" },
		{ "para one\nstill one\n\npara two", "para one still one\n\npara two\n" },
		{ "text\n    pre {1+1}\n    pre 2\nafter", "text\n    pre 2\n    pre 2\nafter\n" },
		{ "text\n\n    pre\n\nafter", "text\n\n    pre\n\nafter\n" },
		{ "- item {1}\n  more\n- item 2", "- item 1 more\n- item 2\n" },
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		out = render_intro(cases[i].text, &st, &err);
		CHECK(st == TL_OK && out && strcmp(out, cases[i].want) == 0,
		      "render '%s': got '%s' (status %d %s), want '%s'", cases[i].text,
		      out ? out : "(null)", (int)st, st ? err.text : "", cases[i].want);
		free(out);
	}
	/* a fill-in that cannot be evaluated shows n/a and names its line */
	out = render_intro("\nmode three at {f(3)} Hz", &st, &err);
	CHECK(st != TL_OK && out && strcmp(out, "mode three at n/a Hz\n") == 0,
	      "n/a fill-in: '%s'", out ? out : "(null)");
	CHECK(st != TL_OK && strncmp(err.text, "test.txt:4: {f(3)}: ", 20) == 0,
	      "n/a fill-in error: '%s'", err.text);
	free(out);
}

static void
test_wrap(void)
{
	char *w;

	w = tl_lesson_wrap("aaa bbb ccc ddd\n", 8);
	CHECK(w && strcmp(w, "aaa bbb\nccc ddd\n") == 0, "wrap: '%s'", w);
	free(w);
	w = tl_lesson_wrap("- aaa bbb ccc\n", 9);
	CHECK(w && strcmp(w, "- aaa bbb\n  ccc\n") == 0, "item indent: '%s'", w);
	free(w);
	w = tl_lesson_wrap("    a long preformatted line stays\n", 10);
	CHECK(w && strcmp(w, "    a long preformatted line stays\n") == 0, "pre kept: '%s'", w);
	free(w);
	w = tl_lesson_wrap("averyveryverylongword x\n", 5);
	CHECK(w && strcmp(w, "averyveryverylongword\nx\n") == 0, "long word: '%s'", w);
	free(w);
	/* UTF-8 counts code points: "ζζζ ζζζ" is 7 columns */
	w = tl_lesson_wrap("\xce\xb6\xce\xb6\xce\xb6 \xce\xb6\xce\xb6\xce\xb6\n", 7);
	CHECK(w && strchr(w, '\n') == w + strlen(w) - 1, "utf-8 width: '%s'", w);
	free(w);
}

static const char *task_lesson =
	HEAD
	"@let k = T1.stiffness\n"
	"Intro at {f(1):.3f} Hz.\n"
	"@task Tune\n"
	"Make it {1.3} Hz from {start(f(1)):.3f}.\n"
	"@goal f(1) = 1.3 within 0.01\n"
	"@change T1.stiffness\n"
	"@hint first hint\n"
	"@hint second hint with {k:.1f}\n"
	"continued\n"
	"@done\n"
	"Done: k = {k:.2f}, was {start(k):.2f}.\n"
	"@solution\n"
	"@solve T1.stiffness so that f(1) = 1.3\n"
	"@task Gravity off\n"
	"@goal g < 1 and f(1) > start(f(1))\n"
	"@change gravity\n"
	"@solution\n"
	"@gravity off\n";

static void
test_tasks(void)
{
	tl_error err;
	tl_lesson *l = parse(task_lesson, &err);
	tl_lesson_run *run;
	tl_task_result res;
	tl_model m, m0;
	char *out;

	CHECK(l != NULL, "task lesson: %s", l ? "" : err.text);
	if (l == NULL)
		return;
	CHECK(tl_lesson_ntasks(l) == 2, "two tasks, got %d", tl_lesson_ntasks(l));
	CHECK(tl_lesson_task_nhints(l, 0) == 2, "two hints");
	CHECK(strcmp(tl_lesson_task_change(l, 0), "T1.stiffness") == 0, "change text");
	CHECK(strcmp(tl_lesson_task_change(l, 1), "gravity") == 0, "change text 2");
	run = start_run(l, &m);
	m0 = m;
	CHECK(tl_lesson_current_task(run) == -1, "no task yet");
	tl_lesson_begin_task(run, 0, &m, TL_GRAVITY_MODEL, &err);
	CHECK(tl_lesson_current_task(run) == 0, "task 0 begun");
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	tl_lesson_check(run, &res);
	CHECK(res.state == TL_TASK_OPEN && res.nconds == 1 && res.nheld == 0, "open at start");
	CHECK(strncmp(res.feedback, "no: f(1) is 1.362, wanted 1.3 (1.29 to 1.31)", 44) == 0,
	      "feedback '%s'", res.feedback);
	/* wrong tries bring the hints in turn, the last one repeated */
	tl_lesson_attempt(run, &res);
	CHECK(res.tries == 1 && res.hint == 0, "try 1: tries %d hint %d", res.tries, res.hint);
	tl_lesson_attempt(run, &res);
	CHECK(res.tries == 2 && res.hint == 1, "try 2: hint %d", res.hint);
	tl_lesson_attempt(run, &res);
	CHECK(res.tries == 3 && res.hint == 1, "try 3: hint %d", res.hint);
	tl_lesson_render_hint(run, 0, 1, 0, &out, &err);
	CHECK(out && strcmp(out, "second hint with 21.0 continued\n") == 0, "hint 2 '%s'", out);
	free(out);
	/* a change outside @change breaks the task, whatever the goal says */
	m.seg[0].m *= 1.01;
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	tl_lesson_check(run, &res);
	CHECK(res.state == TL_TASK_BROKEN && strcmp(res.changed, "head_neck.mass") == 0,
	      "broken by mass: state %d '%s'", res.state, res.changed);
	CHECK_REL("changed from", res.changed_from, 6.2, 1e-12);
	m = m0;
	/* gravity switched off by the caller counts as a change of gravity */
	tl_lesson_update(run, &m, TL_GRAVITY_OFF);
	tl_lesson_check(run, &res);
	CHECK(res.state == TL_TASK_BROKEN && strcmp(res.changed, "gravity") == 0,
	      "broken by gravity: '%s'", res.changed);
	/* the solution: k = M (2 pi f)^2 + m g a */
	tl_lesson_apply_solution(run, 0, &m, TL_GRAVITY_MODEL, &err);
	{
		const tl_segment *s = &m.seg[0];
		double w = 2 * M_PI * 1.3;
		CHECK_REL("solved k", s->k, (s->J + s->m * s->cg_axial * s->cg_axial) * w * w +
						    s->m * m.gravity * s->cg_axial,
			  1e-9);
	}
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	tl_lesson_check(run, &res);
	CHECK(res.state == TL_TASK_MET && res.nheld == 1, "met after the solution: %s",
	      res.feedback);
	tl_lesson_attempt(run, &res);
	CHECK(res.hint == -1, "no hint once met");
	tl_lesson_render(run, TL_PART_DONE, 0, 0, &out, &err);
	CHECK(out && strcmp(out, "Done: k = 19.87, was 21.00.\n") == 0, "done text '%s'", out);
	free(out);
	tl_lesson_render(run, TL_PART_TASK, 0, 0, &out, &err);
	CHECK(out && strcmp(out, "Make it 1.3 Hz from 1.362.\n") == 0, "task text '%s'", out);
	free(out);
	/* task 2 starts from the solved model */
	tl_lesson_begin_task(run, 1, &m, TL_GRAVITY_MODEL, &err);
	tl_lesson_check(run, &res);
	CHECK(res.state == TL_TASK_OPEN && res.nconds == 2 && res.nheld == 0, "task 2 open: %s",
	      res.feedback);
	tl_lesson_apply_solution(run, 1, &m, TL_GRAVITY_MODEL, &err);
	CHECK(m.gravity == 0, "@gravity off");
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	tl_lesson_check(run, &res);
	CHECK(res.state == TL_TASK_MET, "task 2 met: %s", res.feedback);
	/* the whole lesson verifies */
	{
		tl_lesson_report rep;
		tl_lesson_verify(l, &rep, &err);
		CHECK(rep.ntasks == 2 && rep.nproblems == 0, "verify: %d tasks, %d problems: %s",
		      rep.ntasks, rep.nproblems, rep.nproblems ? rep.problem[0].text : "");
	}
	tl_lesson_run_free(run);
	tl_lesson_free(l);
}

/* Lessons that --check must reject, with the words of the reason. */
static void
test_verify(void)
{
	static const struct {
		const char *text, *why;
	} cases[] = {
		{ HEAD "@task Trivial\n@goal f(1) > 0\n@solution\n@set T1.stiffness = 30\n",
		  "task 1 'Trivial': the goal already holds before the solution" },
		{ HEAD "@task Wrong\n@goal f(1) = 2 within 0.01\n@solution\n@set T1.stiffness = 30\n",
		  "the goal does not hold after the solution" },
		{ HEAD "@task Cheat\n@goal f(1) > 1.5\n@change T1.stiffness\n@solution\n"
		       "@set head_neck.inertia = 0.01\n",
		  "head_neck.inertia was changed" },
		{ HEAD "@task Impossible\n@goal f(1) = 50 within 1\n@solution\n"
		       "@solve head_neck.mass so that f(1) = 50\n",
		  "the solution fails" },
		{ HEAD "@task Bad text {f(2)}\n@goal f(1) > 1.5\n@solution\n@set T1.stiffness = 30\n",
		  "test.txt:3: {f(2)}: f(2): mode numbers run from 1 to 1" },
		{ HEAD "@task Bad hint\n@goal f(1) > 1.5\n@hint see {zeta(4)}\n@solution\n"
		       "@set T1.stiffness = 30\n",
		  "{zeta(4)}" },
		{ HEAD "@task Bad set\n@goal f(1) > 1.5\n@solution\n@set T1.stiffness = -5\n",
		  "@set T1.stiffness = -5: stiffness must be" },
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		tl_error err;
		tl_lesson_report rep;
		tl_lesson *l = parse(cases[i].text, &err);
		int found = 0;
		CHECK(l != NULL, "verify case %zu parses: %s", i, l ? "" : err.text);
		if (l == NULL)
			continue;
		tl_lesson_verify(l, &rep, &err);
		for (int k = 0; k < rep.nproblems; k++)
			found |= strstr(rep.problem[k].text, cases[i].why) != NULL;
		CHECK(found, "verify case %zu: no problem mentions '%s' (%d problems%s%s)", i,
		      cases[i].why, rep.nproblems, rep.nproblems ? ": " : "",
		      rep.nproblems ? rep.problem[0].text : "");
		tl_lesson_free(l);
	}
}

/* Every parser error names the file and the line, and says what is wrong. */
static void
test_parse_errors(void)
{
	static const struct {
		const char *text, *want;
	} cases[] = {
		{ "", "test.txt:1: no @lesson TITLE line" },
		{ "@model models/head-on-t1.ini\n", "test.txt:1: the first directive must be @lesson" },
		{ "@lesson T\nsome text\n", "test.txt:2: text before @model" },
		{ "@lesson T\n@model nosuch-model\n", "test.txt:2: @model: nosuch-model: no such file, and no shipped one of that name" },
		{ "@lesson T\n@lesson U\n", "test.txt:2: a second @lesson" },
		{ HEAD "@frobnicate\n", "test.txt:3: unknown directive @frobnicate" },
		{ HEAD "{f(1)\n", "test.txt:3: expected '}' to close the fill-in" },
		{ HEAD "a lone } here\n", "test.txt:3: a lone '}'" },
		{ HEAD "{f(1):.2x}\n", "test.txt:3: fill-in format" },
		{ HEAD "{f(1):123.2f}\n", "test.txt:3: fill-in format" },
		{ HEAD "{nosuch}\n", "test.txt:3: unknown name 'nosuch'" },
		{ HEAD "{nosuch(1)}\n", "test.txt:3: no function 'nosuch'" },
		{ HEAD "{f(1, 2)}\n", "test.txt:3: f takes 1 argument: expected ')'" },
		{ HEAD "{phi(1)}\n", "test.txt:3: phi takes 2 arguments: expected ','" },
		{ HEAD "{phi(1, L5)}\n", "test.txt:3: phi: no joint 'L5' in the model (joints: T1)" },
		{ HEAD "{T1.springiness}\n", "test.txt:3: 'T1.springiness': 'springiness' is not a numeric key" },
		{ HEAD "{T9.stiffness}\n", "test.txt:3: no joint or segment 'T9'" },
		{ HEAD "{T1}\n", "test.txt:3: 'T1' is a joint or segment" },
		{ HEAD "{pi()}\n", "test.txt:3: 'pi' is a value, not a function" },
		{ HEAD "{sqrt}\n", "test.txt:3: 'sqrt' is a function" },
		{ HEAD "{2pi}\n", "test.txt:3: a number is followed by a name" },
		{ HEAD "{frf(T1.y, 2)}\n", "test.txt:3: frf: a point's response is .x, .z or .pitch" },
		{ HEAD "{gamma(1, y)}\n", "test.txt:3: gamma: the axis is x or z" },
		{ HEAD "@let g = 1\n", "test.txt:3: 'g' is a built-in name" },
		{ HEAD "@let T1 = 1\n", "test.txt:3: 'T1' is a joint or segment" },
		{ HEAD "@let a = 1\n@let a = 2\n", "test.txt:4: quantity 'a' is already defined on line 3" },
		{ HEAD "@let a = 1 2\n", "test.txt:3: unexpected '2' after the expression" },
		{ HEAD "@goal f(1) > 1\n", "test.txt:3: @goal belongs inside a task" },
		{ HEAD "@summary late\nx\n@summary later\n", "test.txt:5: @summary belongs to the lesson's header" },
		{ HEAD "@task T\n@goal f(1) = 1\n", "test.txt:4: @goal: 'f(1) = ...' needs a tolerance" },
		{ HEAD "@task T\n@goal f(1) < 1 within 2\n", "test.txt:4: @goal: 'within' goes with '=' only" },
		{ HEAD "@task T\n@goal f(1) ! 1\n", "test.txt:4: @goal: expected =, <, >, <= or >= after 'f(1)'" },
		{ HEAD "@task T\n@goal f(1) < 1 or f(1) > 2\n", "test.txt:4: @goal: expected 'and'" },
		{ HEAD "@task T\n@solution\n@set T1.stiffness = 3\n", "test.txt:3: task 'T' has no @goal" },
		{ HEAD "@task T\n@goal f(1) < 1\n", "test.txt:3: task 'T' has no @solution" },
		{ HEAD "@task T\n@goal f(1) < 1\n@solution\n", "test.txt:5: task 'T': @solution has no edits" },
		{ HEAD "@task T\n@goal f(1) < 1\n@solution\nexplanation\n", "test.txt:6: text after @solution" },
		{ HEAD "@task T\n@goal f(1) < 1\n@change T1.stifness\n", "test.txt:5: @change: 'stifness' is not a numeric key" },
		{ HEAD "@task T\n@goal f(1) < 1\n@change X9.mass\n", "test.txt:5: @change: no joint or segment 'X9'" },
		{ HEAD "@task T\n@goal f(1) < 1\n@change T1.mass\n@change T1.damping\n", "test.txt:6: a second @change" },
		{ HEAD "@task T\n@goal f(1) < 1\n@solution\n@solve T1.stiffness f(1) = 1\n", "test.txt:6: @solve PARAM so that EXPR = EXPR" },
		{ HEAD "@task T\n@goal f(1) < 1\n@solution\n@solve T1.locked so that f(1) = 1\n", "test.txt:6: @solve needs a numeric parameter" },
		{ HEAD "@task T\n@goal f(1) < 1\n@solution\n@set stiffness = 1\n", "test.txt:6: 'stiffness' is not a parameter" },
		{ HEAD "@task T\n@goal f(1) < 1\n@solution\n@lock T2\n", "test.txt:6: no joint 'T2' in the model" },
		{ HEAD "@task T\n@goal f(1) < 1\n@solution\n@gravity maybe\n", "test.txt:6: @gravity takes on or off" },
		{ HEAD "@excitation y\n", "test.txt:3: @excitation is z (vertical) or x (fore-aft)" },
		{ HEAD "@frequencies 1 0.5 0.1\n", "test.txt:3: @frequencies 1 0.5 0.1: need 0 < FROM < TO" },
		{ HEAD "@set T1.stiffness = -1\n", "test.txt:3: @set T1.stiffness = -1: stiffness must be" },
		{ HEAD "@targets nosuch-targets\n", "test.txt:3: @targets: nosuch-targets: no such file, and no shipped one of that name" },
		{ HEAD "@pulse nosuch-pulse\n", "test.txt:3: @pulse: nosuch-pulse: no such file, and no shipped one of that name" },
		{ HEAD "@task T\n@goal f(1) < 1\n@solution\n@identify\n", "test.txt:6: @identify needs the list of joints" },
		{ HEAD "@task T\n@goal f(1) < 1\n@solution\n@identify T1, X\n", "test.txt:6: @identify: no joint 'X'" },
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		tl_error err;
		tl_lesson *l = parse(cases[i].text, &err);
		CHECK(l == NULL && strncmp(err.text, cases[i].want, strlen(cases[i].want)) == 0,
		      "parse error %zu: got '%s', want '%s...'", i, l ? "(no error)" : err.text,
		      cases[i].want);
		tl_lesson_free(l);
	}
}

/* Quantities of the pulse, the rigid/flexible torso and the targets, on the default model. */
static void
test_seated(void)
{
	static const char *text =
		"@lesson Seated\n@model seated-torso\n@targets kitazaki-griffin-1998\n"
		"@pulse euroncap-medium\n@excitation x\n@frequencies 0.5 30 0.05\n";
	tl_error err;
	tl_lesson *l = parse(text, &err);
	tl_lesson_run *run;
	tl_model m;
	double v, w, T;

	CHECK(l != NULL, "seated lesson: %s", l ? "" : err.text);
	if (l == NULL)
		return;
	run = start_run(l, &m);
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
#define EV(e) (tl_lesson_eval_string(l, run, (e), &v, &err) == TL_OK ? v : (printf("%s: %s\n", (e), err.text), NAN))
	/* the shipped medium pulse is a haversine: T = 2 dv / a_p, |A(f)|/dv closed form */
	T = EV("pulse_duration");
	CHECK_REL("pulse_dv", EV("pulse_dv"), 16 / 3.6, 1e-12);
	CHECK_REL("pulse_duration = 2 dv / peak", T, 2 * EV("pulse_dv") / EV("pulse_peak"), 1e-9);
	CHECK_REL("pulse_rise = T/2", EV("pulse_rise"), T / 2, 1e-9);
	CHECK_REL("pulse_v(end) = dv", EV("pulse_v(1)"), 16 / 3.6, 1e-12);
	CHECK_REL("pulse_a(T/2) = peak", EV("pulse_a(pulse_duration/2)"), EV("pulse_peak"), 1e-12);
	CHECK_REL("pulse_spectrum(0)", EV("pulse_spectrum(0)"), 1, 1e-6);
	{
		static const double fs[] = { 2.5, 7.0, 13.0, 29.0 };
		for (size_t i = 0; i < sizeof fs / sizeof fs[0]; i++) {
			double x = fs[i] * T;
			double want = fabs(sin(M_PI * x) / (M_PI * x)) / fabs(1 - x * x);
			char e[64];
			snprintf(e, sizeof e, "pulse_spectrum(%g)", fs[i]);
			CHECK_ABS(e, EV(e), want, 2e-6);
		}
	}
	/* the shock spectra of the haversine a_p sin^2(pi t/T), undamped, against the
	   closed form: from rest the absolute acceleration is a_p [(1 - cos w t)/2 - R
	   (cos(2 pi t/T) - cos w t)/2], R = (fT)^2/((fT)^2 - 1), during the pulse; after
	   it the amplitude is w |A(f)| (A the pulse's Fourier transform); the travel
	   -z = x''/w^2 */
	{
		static const double fts[] = { 0.5, 1.5, 1.82, 2.0, 2.5, 4.0 };
		double ap = EV("pulse_peak"), dv = EV("pulse_dv");
		for (size_t i = 0; i < sizeof fts / sizeof fts[0]; i++) {
			double x = fts[i], om = 2 * M_PI * x / T, R = x * x / (x * x - 1), pk = 0, spk = 0;
			double res = om * dv * fabs(sin(M_PI * x) / (M_PI * x)) / fabs(1 - x * x);
			char e[96];
			for (int j = 0; j <= 200000; j++) {
				double t = T * j / 200000.0;
				double acc = ap * ((1 - cos(om * t)) / 2 - R * (cos(2 * M_PI * t / T) - cos(om * t)) / 2);
				pk = fmax(pk, fabs(acc));
				spk = fmax(spk, acc);
			}
			snprintf(e, sizeof e, "shock_primary(%.17g/pulse_duration, 0)", x);
			CHECK_REL(e, EV(e), pk, 2e-6);
			snprintf(e, sizeof e, "shock_residual(%.17g/pulse_duration, 0)", x);
			CHECK_ABS(e, EV(e), res, 2e-6 * ap);
			snprintf(e, sizeof e, "shock_travel(%.17g/pulse_duration, 0)", x);
			CHECK_REL(e, EV(e), fmax(spk, res) / (om * om), 2e-6);
		}
		CHECK(tl_lesson_eval_string(l, run, "shock_primary(5, 1)", &v, &err) != TL_OK &&
			      strstr(err.text, "damping ratio") != NULL,
		      "shock_primary with zeta = 1: %s", err.text);
		CHECK(tl_lesson_eval_string(l, run, "shock_travel(0, 0.1)", &v, &err) != TL_OK &&
			      strstr(err.text, "frequency") != NULL,
		      "shock_travel at 0 Hz: %s", err.text);
	}
	/* the 10-90 % rise of a haversine: t = (T/pi) asin(sqrt(level)) */
	{
		double t10 = T / M_PI * asin(sqrt(0.1)), t90 = T / M_PI * asin(sqrt(0.9));
		CHECK_REL("pulse_slope", EV("pulse_slope"), 0.8 * EV("pulse_peak") / (t90 - t10), 1e-3);
	}
	/* rigid and flexible torso */
	CHECK_ABS("ndof", EV("ndof"), 5, 0);
	CHECK_ABS("rigid(ndof)", EV("rigid(ndof)"), 1, 0);
	CHECK_ABS("flexible(ndof)", EV("flexible(ndof)"), 5, 0);
	CHECK_ABS("rigid(flexible(ndof)) is refused", tl_lesson_eval_string(l, run, "rigid(flexible(ndof))", &v, &err) == TL_OK, 0, 0);
	CHECK_REL("rigid: apparent mass at 0.01 Hz is the mass", EV("rigid(frf(mass, 0.01))"),
		  EV("total_mass"), 1e-3);
	/* the rigid torso's T1 rides on locked joints: transmissibility 1 */
	CHECK_REL("rigid(frf(T1.x, 8))", EV("rigid(frf(T1.x, 8))"), 1, 1e-12);
	w = EV("frf(mass, 8)");
	CHECK_REL("the flexible value is unchanged after rigid()", EV("frf(mass, 8) + 0*rigid(ndof)"), w, 1e-12);
	/* band average over one grid point is that point's value */
	CHECK_REL("frf_avg over one point", EV("frf_avg(mass, 8, 8)"), w, 1e-9);
	CHECK(EV("frf_avg(mass, 1, 2)") > 0, "frf_avg over a band");
	CHECK(tl_lesson_eval_string(l, run, "frf_avg(mass, 40, 50)", &v, &err) != TL_OK &&
		      strstr(err.text, "no grid frequency") != NULL,
	      "frf_avg outside the band: %s", err.text);
	/* pulse weighting of a constant is the constant: the rigid T1 transmissibility */
	CHECK_REL("frf_pulse of a flat response", EV("rigid(frf_pulse(T1.x))"), 1, 1e-12);
	/*
	 * frf_pulse from its definition, sum |H(f_i)| S(f_i) / sum S(f_i) over
	 * the lesson's grid (0.5 to 30 Hz by 0.05): the lesson's text names no
	 * frf_pulse, so the spectrum it weights by is computed when an evaluated
	 * expression first asks for it (lesson_pulse_spectrum).
	 */
	{
		double num = 0, den = 0;
		for (int i = 0; i <= 590; i++) {
			char e[96];
			double s, h;
			snprintf(e, sizeof e, "pulse_spectrum(%.17g)", 0.5 + 0.05 * i);
			s = EV(e);
			snprintf(e, sizeof e, "frf(mass, %.17g)", 0.5 + 0.05 * i);
			h = EV(e);
			num += s * h;
			den += s;
		}
		CHECK_REL("frf_pulse(mass) from its definition", EV("frf_pulse(mass)"), num / den, 1e-9);
	}
	/* fit measures from their definition */
	{
		double sf = 0, sz = 0;
		int n = (int)EV("ntargets");
		for (int k = 1; k <= n; k++) {
			char e[64];
			snprintf(e, sizeof e, "paired_fn(%d)/target_f(%d) - 1", k, k);
			sf += EV(e) * EV(e);
			snprintf(e, sizeof e, "paired_zeta(%d) - target_zeta(%d)", k, k);
			sz += EV(e) * EV(e);
		}
		CHECK_REL("fit_f", EV("fit_f"), sqrt(sf / n), 1e-12);
		CHECK_REL("fit_zeta", EV("fit_zeta"), sqrt(sz / n), 1e-12);
		CHECK_ABS("npaired", EV("npaired"), n, 0);
		CHECK_REL("fn(paired(2)) = paired_fn(2)", EV("fn(paired(2))"), EV("paired_fn(2)"), 1e-12);
	}
	CHECK_REL("target_fmin", EV("target_fmin"), 1.0, 1e-12);
	/* d fn/dk against a central difference of the damped eigenvalue */
	{
		double k0 = m.seg[3].k, h = 1e-4 * k0, fp, fm;
		double d = EV("dfndk(2, T6)");
		m.seg[3].k = k0 + h;
		tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
		fp = EV("fn(2)");
		m.seg[3].k = k0 - h;
		tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
		fm = EV("fn(2)");
		CHECK_REL("dfndk(2, T6) vs central difference", d, (fp - fm) / (2 * h), 1e-4);
		m.seg[3].k = k0;
	}
#undef EV
	/* the change rule as the TUI asks it */
	{
		const char *t2 = "@lesson C\n@model seated-torso\n@task T\n@goal f(1) > 99\n"
				 "@change T6.*, *.damping, gravity\n@solution\n@set T6.stiffness = 1e5\n";
		tl_lesson *l2 = parse(t2, &err);
		const tl_param *k = tl_params_find(tl_segment_params, tl_segment_nparams, "stiffness");
		const tl_param *c = tl_params_find(tl_segment_params, tl_segment_nparams, "damping");
		const tl_param *g = tl_params_find(tl_model_params, tl_model_nparams, "gravity");
		CHECK(l2 != NULL, "change lesson: %s", l2 ? "" : err.text);
		if (l2) {
			CHECK(tl_lesson_task_allows(l2, 0, 3, k), "T6.* allows T6 stiffness");
			CHECK(!tl_lesson_task_allows(l2, 0, 2, k), "T11 stiffness is not allowed");
			CHECK(tl_lesson_task_allows(l2, 0, 0, c), "*.damping allows S2 damping");
			CHECK(tl_lesson_task_allows(l2, 0, -1, g), "gravity allowed");
			tl_lesson_free(l2);
		}
	}
	tl_lesson_run_free(run);
	tl_lesson_free(l);
}

/* Seat parameters: names, values, edits, the change rule. */
static void
test_seat(void)
{
	static const char *text =
		"@lesson Seat\n@model seated-torso\n@seat paper-seat\n@pulse euroncap-medium\n"
		"@set seat.upper.modulus = 2*seat.upper.modulus\n"
		"@task T\n@goal seat.head_restraint.backset < 0.05\n"
		"@change seat.head_restraint.backset\n@solution\n"
		"@solve seat.head_restraint.backset so that seat.head_restraint.backset = 0.04\n";
	tl_error err;
	tl_lesson *l = parse(text, &err);
	tl_lesson_run *run;
	tl_task_result res;
	tl_model m;
	tl_seat seat;
	double v;

	CHECK(l != NULL, "seat lesson: %s", l ? "" : err.text);
	if (l == NULL)
		return;
	run = start_run(l, &m);
	CHECK(tl_lesson_seat(run) != NULL, "the run has a seat");
	seat = *tl_lesson_seat(run);
	CHECK_REL("the lesson's seat edit", seat.zone[3].foam.E, 160e3, 1e-12);
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	CHECK(tl_lesson_eval_string(l, run, "seat.upper.modulus", &v, &err) == TL_OK && v == 160e3,
	      "seat.upper.modulus: %g %s", v, err.text);
	CHECK(tl_lesson_eval_string(l, run, "initial(seat.upper.modulus)", &v, &err) == TL_OK &&
		      v == 160e3,
	      "initial(): %g", v);
	CHECK(tl_lesson_eval_string(l, run, "deg(seat.backrest_angle)", &v, &err) == TL_OK &&
		      fabs(v - 25) < 1e-12,
	      "seat.backrest_angle in rad: %g", v);
	tl_lesson_begin_task(run, 0, &m, TL_GRAVITY_MODEL, &err);
	/* a seat change outside @change breaks the task */
	seat.cushion.E *= 1.5;
	tl_lesson_set_seat(run, &seat);
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	tl_lesson_check(run, &res);
	CHECK(res.state == TL_TASK_BROKEN && strcmp(res.changed, "seat.cushion.modulus") == 0,
	      "seat change breaks: %d '%s'", res.state, res.changed);
	seat.cushion.E /= 1.5;
	tl_lesson_set_seat(run, &seat);
	CHECK(tl_lesson_apply_solution(run, 0, &m, TL_GRAVITY_MODEL, &err) == TL_OK,
	      "seat solve: %s", err.text);
	CHECK_REL("solved backset", tl_lesson_seat(run)->hr_backset, 0.04, 1e-9);
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	tl_lesson_check(run, &res);
	CHECK(res.state == TL_TASK_MET, "seat task met: %s", res.feedback);
	{
		const tl_param *b = tl_params_find(tl_head_restraint_params, tl_head_restraint_nparams,
						   "backset");
		const tl_param *e = tl_params_find(tl_cushion_params, tl_cushion_nparams, "modulus");
		CHECK(tl_lesson_task_allows_seat(l, 0, -1, b), "backset allowed");
		CHECK(!tl_lesson_task_allows_seat(l, 0, -1, e), "cushion modulus not allowed");
	}
	tl_lesson_run_free(run);
	tl_lesson_free(l);
	{
		static const struct {
			const char *text, *want;
		} bad[] = {
			{ "@lesson S\n@model seated-torso\n@seat paper-seat\n{seat.nosuch.modulus}\n",
			  "test.txt:4: the seat has no section or zone 'nosuch'" },
			{ "@lesson S\n@model seated-torso\n@seat paper-seat\n{seat.cushion.colour}\n",
			  "test.txt:4: the seat's [cushion] has no numeric key 'colour'" },
			{ "@lesson S\n@model seated-torso\n@seat nosuch-seat\n",
			  "test.txt:3: @seat: nosuch-seat: no such file, and no shipped one of that name" },
			{ "@lesson S\n@model seated-torso\n@seat paper-seat\n{impact(t1)}\n",
			  "test.txt:4: impact: no metric 't1'" },
			{ "@lesson S\n@model seated-torso\n@seat paper-seat\n@task T\n@goal f(1) > 9\n"
			  "@change seat.cushion.colour\n",
			  "test.txt:6: @change: the seat has no parameter 'cushion.colour'" },
		};
		for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
			tl_lesson *l2 = parse(bad[i].text, &err);
			CHECK(l2 == NULL && strncmp(err.text, bad[i].want, strlen(bad[i].want)) == 0,
			      "seat parse error %zu: '%s'", i, l2 ? "(none)" : err.text);
			tl_lesson_free(l2);
		}
	}
}

/*
 * A task's goal lines keep the wanted side back while its @predict waits
 * for an answer (the value and its direction would give the answer away),
 * and show it once the student has predicted, or once the task is met;
 * lesson --check's own lines (lesson_check.c) keep every value.
 */
static void
test_withheld_goals(void)
{
	static const char text[] = HEAD
		"@task Soften\n"
		"Lower the frequency.\n"
		"@predict \"Softer spring: faster or slower?\" faster|slower: slower if f(1) < start(f(1))\n"
		"@goal f(1) < 1.2\n"
		"@change T1.stiffness\n"
		"@solution\n"
		"@solve T1.stiffness so that f(1) = 1.1\n";
	tl_error err;
	tl_lesson *l = parse(text, &err);
	tl_lesson_run *run;
	tl_task_result res;
	tl_model m, m0;

	CHECK(l != NULL, "prediction lesson: %s", l ? "" : err.text);
	if (l == NULL)
		return;
	run = start_first_task(l, &m);
	m0 = m;
	tl_lesson_check(run, &res);
	CHECK(strcmp(res.feedback, "no: f(1) is 1.362, wanted: hidden until you predict") == 0,
	      "before the prediction: '%s'", res.feedback);
	CHECK(strstr(res.feedback, "1.2") == NULL && strchr(res.feedback, '<') == NULL,
	      "neither the value nor the direction shown: '%s'", res.feedback);
	/* the solution met without a prediction: the line is whole */
	tl_lesson_apply_solution(run, 0, &m, TL_GRAVITY_MODEL, &err);
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	tl_lesson_check(run, &res);
	CHECK(res.state == TL_TASK_MET && strstr(res.feedback, "wanted < 1.2") != NULL,
	      "met: '%s'", res.feedback);
	/* back at the start, predicted: the goal is shown while the task is open */
	m = m0;
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	CHECK(tl_lesson_predict(run, "slower", &err) == TL_OK, "predict: %s", err.text);
	tl_lesson_check(run, &res);
	CHECK(res.state == TL_TASK_OPEN &&
	      strcmp(res.feedback, "no: f(1) is 1.362, wanted < 1.2") == 0,
	      "after the prediction: '%s'", res.feedback);
	tl_lesson_run_free(run);
	tl_lesson_free(l);
}

/*
 * @budget: edits count from the task's start; the goals reached past the
 * budget do not count; back at the start the count starts again; a
 * solution longer than the budget is a --check problem.
 */
static void
test_budget(void)
{
	static const char text[] = HEAD
		"@task Tune\n"
		"Put the head at 1.3 Hz.\n"
		"@goal f(1) = 1.3 within 0.01\n"
		"@change T1.stiffness\n"
		"@budget 2\n"
		"@solution\n"
		"@solve T1.stiffness so that f(1) = 1.3\n";
	tl_error err;
	tl_lesson *l = parse(text, &err);
	tl_lesson_run *run;
	tl_task_result res;
	tl_model m, m0;
	double k0, kgoal;

	CHECK(l != NULL, "budget lesson: %s", l ? "" : err.text);
	if (l == NULL)
		return;
	run = start_first_task(l, &m);
	m0 = m;
	k0 = m.seg[0].k;
	/* the stiffness the goal wants, from the reference solution */
	tl_lesson_apply_solution(run, 0, &m, TL_GRAVITY_MODEL, &err);
	kgoal = m.seg[0].k;
	m = m0;
	tl_lesson_check(run, &res);
	CHECK(res.budget == 2 && res.edits == 0, "budget 2, no edit yet (%d %d)", res.budget,
	      res.edits);
	CHECK(strstr(res.feedback, "edits: 0 of 2") != NULL, "feedback '%s'", res.feedback);
	/* three edits, the third on the goal: past the budget, not met */
	m.seg[0].k = 1.1 * k0;
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);   /* no change: not an edit */
	m.seg[0].k = 0.9 * k0;
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	m.seg[0].k = kgoal;
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	tl_lesson_check(run, &res);
	CHECK(res.edits == 3 && res.state == TL_TASK_OPEN && res.over_budget,
	      "three edits: open, over budget (%d, state %d)", res.edits, (int)res.state);
	CHECK(strstr(res.feedback, "after 3 edits: the budget is 2") != NULL, "feedback '%s'",
	      res.feedback);
	/* back at the start (undo) the count starts again; one edit meets it */
	tl_lesson_update(run, &m0, TL_GRAVITY_MODEL);
	tl_lesson_check(run, &res);
	CHECK(res.edits == 0, "back at the start: %d edits", res.edits);
	m = m0;
	m.seg[0].k = kgoal;
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	tl_lesson_check(run, &res);
	CHECK(res.edits == 1 && res.state == TL_TASK_MET && !res.over_budget,
	      "one edit within the budget: met (%d, state %d)", res.edits, (int)res.state);
	/* a new task start resets it too */
	tl_lesson_begin_task(run, 0, &m0, TL_GRAVITY_MODEL, &err);
	tl_lesson_check(run, &res);
	CHECK(res.edits == 0, "begin_task resets the edits");
	tl_lesson_run_free(run);
	tl_lesson_free(l);
	/* the reference solution must fit the budget */
	{
		static const char two[] = HEAD
			"@task Tune\nPut the head at 1.3 Hz.\n@goal f(1) = 1.3 within 0.01\n"
			"@change T1.stiffness\n@budget 1\n@solution\n@set T1.stiffness = 10\n"
			"@solve T1.stiffness so that f(1) = 1.3\n";
		tl_lesson_report rep;
		l = parse(two, &err);
		CHECK(l != NULL, "two-line solution lesson: %s", l ? "" : err.text);
		if (l != NULL) {
			tl_lesson_verify(l, &rep, &err);
			CHECK(rep.nproblems >= 1 && strstr(rep.problem[0].text, "the solution takes 2 "
							   "edits, over the task's @budget of 1"),
			      "a solution over the budget is a problem (%d: %s)", rep.nproblems,
			      rep.nproblems ? rep.problem[0].text : "");
			tl_lesson_free(l);
		}
	}
	/* parse errors */
	{
		static const char *bad[] = { "0", "100", "two", "3 edits", "" };
		for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
			char buf[512];
			snprintf(buf, sizeof buf,
				 HEAD "@task T\nx\n@goal f(1) > 0\n@budget %s\n", bad[i]);
			l = parse(buf, &err);
			CHECK(l == NULL && strstr(err.text, "test.txt:6: @budget N") != NULL,
			      "@budget '%s' refused: %s", bad[i], l ? "accepted" : err.text);
			tl_lesson_free(l);
		}
		l = parse(HEAD "@task T\nx\n@goal f(1) > 0\n@budget 2\n@budget 3\n", &err);
		CHECK(l == NULL && strstr(err.text, "a second @budget") != NULL, "two budgets: %s",
		      l ? "accepted" : err.text);
		tl_lesson_free(l);
	}
}

int
main(void)
{
	const char *top = getenv("top_srcdir");

	if (top == NULL) {
		printf("top_srcdir not set: skipped\n");
		return 77;
	}
	snprintf(lessons_dir, sizeof lessons_dir, "%s/lessons", top);
	test_budget();
	test_withheld_goals();
	test_expressions();
	test_fill_ins();
	test_wrap();
	test_tasks();
	test_verify();
	test_parse_errors();
	test_seated();
	test_seat();
	return check_done("test_lesson");
}
