/*
 * cmd_lesson.c - `torsolab lesson`: list the lessons, print one with its
 * numbers filled in from its model, or check every lesson against its own
 * reference solutions (lesson.h; man torsolab-lessons(7)).
 *
 *   torsolab lesson [N|NAME]             on a terminal (stdin and stdout): the
 *                                        application on that lesson, or on its
 *                                        lessons menu (tui_main_lesson)
 *   torsolab lesson [--print]            the lessons, numbered, with titles
 *                                        and learning objectives
 *   torsolab lesson N|NAME [--print]     the lesson's text and tasks, filled
 *   torsolab lesson N|NAME --solutions   the same, each task followed by its
 *                                        reference solution and what it shows
 *   torsolab lesson --check [LESSON...]  every (or the named) lesson walked
 *                                        through its solutions: exit 1 with
 *                                        one line per failed check
 *   torsolab lesson N|NAME --eval EXPR [--after K]
 *                                        the value of an expression in the
 *                                        lesson's model (after the reference
 *                                        solutions of tasks 1..K)
 *   torsolab lesson --functions          the quantities lessons can use
 */
#include "config.h"
#include "cli.h"
#include "../core/paper.h"
#include "../lesson/lesson.h"
#include "../tui/tui.h"

#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define LESSON_WIDTH 78
#define LESSON_MAX_LIST 128

/* The lessons directory into dir (TL_PATH_MAX bytes), its lessons into list (*n); an exit status. */
static int
read_lesson_list(char *dir, tl_lesson_entry list[LESSON_MAX_LIST], int *n)
{
	tl_error err;

	if (tl_lesson_dir(dir, TL_PATH_MAX, &err) != TL_OK)
		return cli_fail(&err);
	*n = tl_lesson_list(dir, list, LESSON_MAX_LIST, &err);
	if (*n < 0)
		return cli_fail(&err);
	return TL_EXIT_OK;
}

/*
 * Find and read the lesson spec, allocate its run and set m to its starting
 * model; an exit status (on TL_EXIT_OK the caller frees the run and the lesson).
 */
static int
open_lesson(const char *spec, tl_lesson **l, tl_lesson_run **run, tl_model *m)
{
	char path[TL_PATH_MAX];
	tl_error err;

	if (tl_lesson_find(spec, path, sizeof path, &err) != TL_OK)
		return cli_fail(&err);
	if (tl_lesson_read(path, l, &err) != TL_OK)
		return cli_fail(&err);
	if (tl_lesson_run_alloc(*l, run, &err) != TL_OK) {
		tl_lesson_free(*l);
		return cli_fail(&err);
	}
	tl_lesson_start_model(*l, m);
	return TL_EXIT_OK;
}

static void print_indented(const char *text, const char *indent);

static int
list_lessons(void)
{
	char dir[TL_PATH_MAX];
	tl_lesson_entry list[LESSON_MAX_LIST];
	int n, rc = read_lesson_list(dir, list, &n);

	if (rc != TL_EXIT_OK)
		return rc;
	printf("Lessons in %s:\n", dir);
	for (int i = 0; i < n; i++) {
		if (list[i].number >= 0)
			printf("  %2d  %-28s %s\n", list[i].number, list[i].name,
			       list[i].title[0] ? list[i].title : "(no @lesson line)");
		else
			printf("      %-28s %s\n", list[i].name, list[i].title);
		for (const char *o = list[i].objectives; *o;) {
			const char *e = strchr(o, '\n');
			int len = e ? (int)(e - o) : (int)strlen(o);
			char *w, item[TL_OBJECTIVE_MAX + 4];
			snprintf(item, sizeof item, "- %.*s", len, o);
			w = tl_lesson_wrap(item, LESSON_WIDTH - 6);
			if (w)
				print_indented(w, "      ");
			free(w);
			o += len + (e != NULL);
		}
	}
	printf("\n'torsolab lesson N' shows lesson N; 'torsolab lesson --check' checks them all.\n");
	return TL_EXIT_OK;
}

static void
print_indented(const char *text, const char *indent)
{
	const char *p = text;

	while (*p) {
		const char *e = strchr(p, '\n');
		size_t n = e ? (size_t)(e - p) : strlen(p);
		if (n > 0)
			printf("%s%.*s\n", indent, (int)n, p);
		else
			printf("\n");
		p += n;
		if (*p == '\n')
			p++;
	}
}

/* Print a rendered part; a fill-in that fails is a warning, the text still shows. */
static void
print_part(tl_lesson_run *run, tl_lesson_part part, int t, const char *indent)
{
	char *out;
	tl_error err;

	if (tl_lesson_render(run, part, t, LESSON_WIDTH - (int)strlen(indent), &out, &err) !=
	    TL_OK)
		cli_error("warning: %s", err.text);
	if (out)
		print_indented(out, indent);
	free(out);
}

static int
print_lesson(const char *spec, int solutions)
{
	tl_lesson *l;
	tl_lesson_run *run;
	tl_model m;
	tl_error err;
	int rc = open_lesson(spec, &l, &run, &m);

	if (rc != TL_EXIT_OK)
		return rc;
	tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
	printf("%s\n", tl_lesson_title(l));
	for (size_t i = 0; i < strlen(tl_lesson_title(l)); i++)
		putchar('=');
	printf("\nFile: %s\nModel: %s\n\n", tl_lesson_path(l), tl_lesson_model_path(l));
	print_part(run, TL_PART_INTRO, 0, "");
	for (int t = 0; t < tl_lesson_ntasks(l); t++) {
		tl_task_result res;
		tl_lesson_prediction pred;
		char *title;

		if (tl_lesson_begin_task(run, t, &m, TL_GRAVITY_MODEL, &err) != TL_OK) {
			rc = cli_fail(&err);
			break;
		}
		tl_lesson_render(run, TL_PART_TITLE, t, 0, &title, &err);
		printf("\nTask %d: %s", t + 1, title ? title : "");
		free(title);
		print_part(run, TL_PART_TASK, t, "  ");
		if (tl_lesson_task_change(l, t)[0]) {
			/* wrapped as the text is: a long rule would run past the width */
			char rule[TL_ERROR_MAX], *w;
			snprintf(rule, sizeof rule, "You may change: %s", tl_lesson_task_change(l, t));
			if ((w = tl_lesson_wrap(rule, LESSON_WIDTH - 2)) != NULL)
				print_indented(w, "  ");
			else
				printf("  %s\n", rule);
			free(w);
		}
		tl_lesson_task_prediction(l, t, &pred);
		if (pred.kind != TL_PREDICT_NONE) {
			char q[TL_ERROR_MAX], *w;
			if (pred.kind == TL_PREDICT_CHOICE)
				snprintf(q, sizeof q, "Predict before editing: %s (%s or %s)",
					 pred.question, pred.choice[0], pred.choice[1]);
			else
				snprintf(q, sizeof q, "Predict before editing: %s (a number)",
					 pred.question);
			if ((w = tl_lesson_wrap(q, LESSON_WIDTH - 2)) != NULL)
				print_indented(w, "  ");
			free(w);
		}
		tl_lesson_check(run, &res);
		printf("  Now:\n");
		print_indented(res.feedback, "    ");
		for (int h = 0; h < tl_lesson_task_nhints(l, t); h++) {
			char *hint;
			if (tl_lesson_render_hint(run, t, h, LESSON_WIDTH - 10, &hint, &err) != TL_OK)
				cli_error("warning: %s", err.text);
			if (hint) {
				char *nl = strchr(hint, '\n');
				printf("  Hint %d: %.*s\n", h + 1, nl ? (int)(nl - hint) : (int)strlen(hint),
				       hint);
				if (nl)
					print_indented(nl + 1, "          ");
			}
			free(hint);
		}
		if (!solutions)
			continue;
		if (tl_lesson_apply_solution(run, t, &m, TL_GRAVITY_MODEL, &err) != TL_OK) {
			rc = cli_fail(&err);
			break;
		}
		tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
		tl_lesson_check(run, &res);
		printf("  Solution applied:\n");
		print_indented(res.feedback, "    ");
		if (pred.kind != TL_PREDICT_NONE) {
			char ans[64];
			if (tl_lesson_model_answer(run, ans, sizeof ans, &err) != TL_OK)
				cli_error("warning: %s", err.text);
			else if (pred.kind == TL_PREDICT_CHOICE)
				printf("  The model's answer: %s (the reference answer: %s)\n", ans,
				       pred.choice[pred.answer]);
			else
				printf("  The model's answer: %s\n", ans);
		}
		print_part(run, TL_PART_DONE, t, "  ");
	}
	tl_lesson_run_free(run);
	tl_lesson_free(l);
	return rc;
}

static int
eval_lesson(const char *spec, const char *expr, int after)
{
	tl_lesson *l;
	tl_lesson_run *run;
	tl_model m;
	tl_error err;
	double v;
	int rc = open_lesson(spec, &l, &run, &m);

	if (rc != TL_EXIT_OK)
		return rc;
	if (after > tl_lesson_ntasks(l)) {
		cli_usage("lesson", "--after %d: the lesson has %d tasks", after, tl_lesson_ntasks(l));
		rc = TL_EXIT_USAGE;
	}
	for (int t = 0; t < after && rc == TL_EXIT_OK; t++)
		if (tl_lesson_begin_task(run, t, &m, TL_GRAVITY_MODEL, &err) != TL_OK ||
		    tl_lesson_apply_solution(run, t, &m, TL_GRAVITY_MODEL, &err) != TL_OK)
			rc = cli_fail(&err);
	if (rc == TL_EXIT_OK) {
		tl_lesson_update(run, &m, TL_GRAVITY_MODEL);
		tl_status st = tl_lesson_eval_string(l, run, expr, &v, &err);
		if (st == TL_ERR_SYNTAX || st == TL_ERR_NOTFOUND) {
			/* the argument itself is wrong */
			cli_error("--eval: %s", err.text);
			rc = TL_EXIT_USAGE;
		} else if (st != TL_OK) {
			/* a well-formed quantity that has no value in this model */
			cli_error("%s", err.text);
			rc = TL_EXIT_FAILURE;
		} else
			printf("%.10g\n", v);
	}
	tl_lesson_run_free(run);
	tl_lesson_free(l);
	return rc;
}

/* The application on the lesson spec (NULL: on the lessons menu). */
static int
open_in_application(const char *spec)
{
	char path[TL_PATH_MAX];
	tl_error err;

	if (spec && tl_lesson_find(spec, path, sizeof path, &err) != TL_OK)
		return cli_fail(&err);
	if (tui_main_lesson(spec ? path : NULL, &err) != TL_OK)
		return cli_fail(&err);
	return TL_EXIT_OK;
}

/*
 * A lesson of the course (one in the lessons directory) must say what it
 * teaches: a draft elsewhere may leave @objective out, a shipped one may not.
 */
static int
in_lessons_dir(const char *path)
{
	char dir[TL_PATH_MAX], a[PATH_MAX], b[PATH_MAX], *slash;
	char copy[TL_PATH_MAX];
	tl_error err;

	if (tl_lesson_dir(dir, sizeof dir, &err) != TL_OK || realpath(dir, a) == NULL)
		return 0;
	snprintf(copy, sizeof copy, "%s", path);
	slash = strrchr(copy, '/');
	if (slash == NULL)
		snprintf(copy, sizeof copy, ".");
	else if (slash == copy)
		copy[1] = '\0';
	else
		*slash = '\0';
	return realpath(copy, b) != NULL && strcmp(a, b) == 0;
}

static int
check_one(const char *path, int *nproblems)
{
	tl_lesson *l;
	tl_lesson_report rep;
	tl_error err;

	if (tl_lesson_read(path, &l, &err) != TL_OK) {
		cli_error("%s", err.text);
		(*nproblems)++;
		return 0;
	}
	if (tl_lesson_verify(l, &rep, &err) != TL_OK) {
		cli_error("%s", err.text);
		(*nproblems)++;
		tl_lesson_free(l);
		return 0;
	}
	int no_objectives = tl_lesson_nobjectives(l) == 0 && in_lessons_dir(path);
	if (no_objectives)
		/* at its first line, where the header's @objective lines belong */
		cli_error("%s:1: a lesson of the course states its learning objectives "
			  "(@objective lines in its header, torsolab-lessons(7))", path);
	for (int i = 0; i < rep.nproblems; i++)
		cli_error("%s", rep.problem[i].text);
	if (rep.truncated)
		cli_error("%s: more problems not shown", path);
	*nproblems += rep.nproblems + rep.truncated + no_objectives;
	printf("%s %s: %d task%s\n", rep.nproblems || no_objectives ? "FAIL" : "ok  ", path,
	       rep.ntasks, rep.ntasks == 1 ? "" : "s");
	tl_lesson_free(l);
	return rep.ntasks;
}

static int
check_lessons(int argc, char **argv)
{
	int nproblems = 0, ntasks = 0, nlessons = 0;

	if (argc > 0) {
		for (int i = 0; i < argc; i++) {
			char path[TL_PATH_MAX];
			tl_error err;
			if (tl_lesson_find(argv[i], path, sizeof path, &err) != TL_OK) {
				cli_error("%s", err.text);
				nproblems++;
				continue;
			}
			ntasks += check_one(path, &nproblems);
			nlessons++;
		}
	} else {
		char dir[TL_PATH_MAX];
		tl_lesson_entry list[LESSON_MAX_LIST];
		int n, rc = read_lesson_list(dir, list, &n);
		if (rc != TL_EXIT_OK)
			return rc;
		if (n == 0) {
			cli_error("no lessons in %s", dir);
			return TL_EXIT_FAILURE;
		}
		for (int i = 0; i < n; i++) {
			ntasks += check_one(list[i].path, &nproblems);
			nlessons++;
		}
	}
	printf("%d lesson%s, %d task%s, %d problem%s\n", nlessons, nlessons == 1 ? "" : "s",
	       ntasks, ntasks == 1 ? "" : "s", nproblems, nproblems == 1 ? "" : "s");
	return nproblems ? TL_EXIT_FAILURE : TL_EXIT_OK;
}

static int
print_functions(void)
{
	for (size_t i = 0; i < tl_expr_nfunctions; i++) {
		const tl_expr_function *f = &tl_expr_functions[i];
		char head[64];
		if (f->nargs < 0)
			snprintf(head, sizeof head, "%s", f->name);
		else
			snprintf(head, sizeof head, "%s(%s)", f->name, f->args);
		printf("%-18s %-16s %s\n", head, f->unit[0] ? f->unit : "-", f->help);
	}
	printf("\nMETRIC of impact(METRIC), SI:\n");
	for (size_t i = 0; i < tl_expr_nmetrics; i++)
		printf("  %-28s %-10s %s\n", tl_expr_metrics[i].name,
		       tl_expr_metrics[i].unit[0] ? tl_expr_metrics[i].unit : "-",
		       tl_expr_metrics[i].help);
	printf("\nKEY of paper(KEY), the reference paper's reported figures:\n");
	for (int i = 0; i < TL_PAPER_NFIGURES; i++)
		if (!isnan(tl_paper_figures[i].value))
			printf("  %-28s %-10s %s\n", tl_paper_figures[i].key, tl_paper_figures[i].unit,
			       tl_paper_figures[i].compares);
	return TL_EXIT_OK;
}

int
cmd_lesson(int argc, char **argv)
{
	static const struct option longopts[] = {
		{ "check", no_argument, NULL, 'c' },
		{ "print", no_argument, NULL, 'p' },
		{ "solutions", no_argument, NULL, 's' },
		{ "functions", no_argument, NULL, 'f' },
		{ "eval", required_argument, NULL, 'e' },
		{ "after", required_argument, NULL, 'a' },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 }
	};
	int check = 0, solutions = 0, functions = 0, after = 0, print = 0, c;
	const char *expr = NULL;
	char *end;

	optind = 1;
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
		switch (c) {
		case 'c': check = 1; break;
		case 'p': print = 1; break;
		case 's': solutions = 1; break;
		case 'f': functions = 1; break;
		case 'e': expr = optarg; break;
		case 'a':
			after = (int)strtol(optarg, &end, 10);
			if (*optarg == '\0' || *end != '\0' || after < 0)
				return cli_usage("lesson", "--after takes a task number, not '%s'", optarg);
			break;
		case ':': return cli_usage("lesson", "option '%s' needs a value", argv[optind - 1]);
		default:  return cli_usage("lesson", "unknown option '%s'", argv[optind - 1]);
		}
	}
	if (functions)
		return optind < argc ? cli_usage("lesson", "--functions takes no lesson")
				     : print_functions();
	if (check)
		return check_lessons(argc - optind, argv + optind);
	if (optind == argc && (solutions || expr || after))
		return cli_usage("lesson", "%s needs a lesson",
				 solutions ? "--solutions" : expr ? "--eval" : "--after");
	if (optind + 1 < argc)
		return cli_usage("lesson", "one lesson at a time (got '%s' and '%s')", argv[optind],
				 argv[optind + 1]);
	if (expr)
		return eval_lesson(argv[optind], expr, after);
	if (after)
		return cli_usage("lesson", "--after goes with --eval");
	/* on a terminal the lesson runs in the application; --print (or a pipe) prints it */
	if (!print && !solutions && isatty(STDIN_FILENO) && isatty(STDOUT_FILENO))
		return open_in_application(optind < argc ? argv[optind] : NULL);
	if (optind == argc)
		return list_lessons();
	return print_lesson(argv[optind], solutions);
}
