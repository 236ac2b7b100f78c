/*
 * sweep_criteria.c - `torsolab sweep --analyse FILE --criterion C...`: the
 * share of a finished study's runs that meet a stated criterion (every C at
 * once: NAME<=VALUE, NAME>=VALUE, NAME=TEXT on any value or metric column),
 * with its Wilson interval (core/study.h), each condition's own count, and
 * the runs that meet it, as CSV.  The paper's own goal is --accept's
 * (sweep_files.c); this is the general question a seat engineer asks ("which
 * runs keep NIC under 15 with the rebound under 3 m/s").
 */
#include "config.h"
#include "cli.h"
#include "sweep.h"
#include "../core/csv.h"
#include "../core/study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/*
 * The column a condition names: itself, or with one torso's prefix when the
 * file has exactly one of flexible.NAME and rigid.NAME (a study of one
 * torso).  Not the run number or the status.  The column, or -1 after a
 * usage message.
 */
static int
condition_column(char **names, int nc, const char *spec, const char *name)
{
	static const char *const torso[] = { "flexible.", "rigid." };
	int found = -1, nfound = 0;

	for (int c = 1; c < nc - 1; c++)
		if (strcmp(names[c], name) == 0)
			return c;
	for (int t = 0; t < 2; t++) {
		size_t p = strlen(torso[t]);
		for (int c = 1; c < nc - 1; c++)
			if (strncmp(names[c], torso[t], p) == 0 && strcmp(names[c] + p, name) == 0) {
				found = c;
				nfound++;
			}
	}
	if (nfound == 1)
		return found;
	if (nfound > 1)
		cli_usage(CMD, "--criterion '%s': flexible.%s or rigid.%s?", spec, name, name);
	else
		cli_usage(CMD, "--criterion '%s': the file has no column '%s' (a varied value, a "
			  "metric such as nic_max, or flexible.nic_max)", spec, name);
	return -1;
}

/* Does the field meet the condition?  An empty field (a figure the run has not) meets none. */
static int
meets(const sweep_condition *c, const char *field)
{
	double v;

	if (c->op == '=')
		return strcmp(field, c->text) == 0;
	if (field[0] == '\0' || tl_parse_real(field, &v) != 0 || isnan(v))
		return 0;
	return c->op == '<' ? v <= c->bound : v >= c->bound;
}

/* "NAME <= 15" as the report writes a condition. */
static void
print_condition(const sweep_condition *c, const char *column)
{
	printf("%s %s ", column, c->op == '<' ? "<=" : c->op == '>' ? ">=" : "=");
	if (c->op == '=')
		printf("%s", c->text);
	else
		printf("%.10g", c->bound);
}

/*
 * Long on purpose: a report in reading order: the file and the conditions
 * read and checked, every row tested, the counts and the interval, then the
 * rows that meet all.
 */
int
sweep_criteria(const sweep_args *a)
{
	sweep_condition cond[SWEEP_MAX_CONSTRAINTS];
	int col[SWEEP_MAX_CONSTRAINTS], show[SWEEP_MAX_CONSTRAINTS];
	long alone[SWEEP_MAX_CONSTRAINTS] = { 0 };
	sweep_study_in in;
	tl_error err;
	char **names, **fld;
	signed char *met = NULL;
	long nok = 0, nmet = 0, nfailed = 0;
	double lo, hi;
	int rc, nc, k, nshow = 0;

	if ((rc = sweep_study_open(a->analyse, &in)) != 0)
		return rc;
	nc = in.nc;
	k = in.k;
	names = in.names;
	met = malloc((size_t)in.f.nrows + 1);
	if (met == NULL) {
		rc = TL_EXIT_SOFTWARE;
		goto done;
	}
	for (int j = 0; j < a->ncriterion; j++) {
		if (sweep_parse_condition("--criterion", a->criterion[j], 1, &cond[j]) != 0 ||
		    (col[j] = condition_column(names, nc, a->criterion[j], cond[j].name)) < 0) {
			rc = TL_EXIT_USAGE;
			goto done;
		}
		if (cond[j].op == '=' && !sweep_text_column(names[col[j]])) {
			rc = cli_usage(CMD, "--criterion '%s': '%s' holds numbers: <= or >=",
				       a->criterion[j], names[col[j]]);
			goto done;
		}
		/* the criterion's metric columns after the values, each once */
		if (col[j] > k) {
			int seen = 0;
			for (int i = 0; i < nshow; i++)
				seen |= show[i] == col[j];
			if (!seen)
				show[nshow++] = col[j];
		}
	}
	for (long i = 0; i < in.f.nrows; i++) {
		int all = 1;
		if ((fld = sweep_study_row(&in, i, &rc)) == NULL)
			goto done;
		met[i] = 0;
		/* a failed run has no figures to meet anything with: left out of the share */
		if (strcmp(fld[nc - 1], "ok") != 0) {
			nfailed++;
			continue;
		}
		nok++;
		for (int j = 0; j < a->ncriterion; j++) {
			int m = meets(&cond[j], fld[col[j]]);
			alone[j] += m;
			all &= m;
		}
		met[i] = (signed char)all;
		nmet += all;
	}
	printf("# torsolab sweep --analyse %s: %s\n", a->analyse, in.design_line + 2);
	printf("# criterion (every condition at once; an empty figure meets none):");
	for (int j = 0; j < a->ncriterion; j++) {
		printf("%s ", j ? " and" : "");
		print_condition(&cond[j], names[col[j]]);
	}
	printf("\n");
	for (int j = 0; j < a->ncriterion && a->ncriterion > 1; j++) {
		printf("# alone: ");
		print_condition(&cond[j], names[col[j]]);
		printf(": %ld of %ld\n", alone[j], nok);
	}
	if (nok > 0 && tl_wilson_interval(nmet, nok, a->level, &lo, &hi, &err) == TL_OK)
		printf("# met by %ld of the %ld runs that ended ok (%.4g %%; Wilson score interval "
		       "at %.3g: %.4g to %.4g %%); %ld failed, left out\n", nmet, nok,
		       100.0 * (double)nmet / (double)nok, a->level, 100 * lo, 100 * hi, nfailed);
	else
		printf("# met by none: no run ended ok (%ld failed)\n", nfailed);
	printf("run");
	for (int i = 0; i < k; i++) {
		putchar(',');
		tl_csv_put_text(stdout, names[1 + i]);
	}
	for (int i = 0; i < nshow; i++) {
		putchar(',');
		tl_csv_put_text(stdout, names[show[i]]);
	}
	printf("\n");
	for (long i = 0; i < in.f.nrows; i++) {
		if (!met[i])
			continue;
		if ((fld = sweep_study_row(&in, i, &rc)) == NULL)
			goto done;
		printf("%ld", in.f.row[i].run);
		for (int c = 1; c <= k; c++) {
			putchar(',');
			tl_csv_put_text(stdout, fld[c]);
		}
		for (int c = 0; c < nshow; c++) {
			putchar(',');
			tl_csv_put_text(stdout, fld[show[c]]);
		}
		printf("\n");
	}
	if (fflush(stdout) != 0)
		rc = TL_EXIT_CANTCREAT;
done:
	if (rc == TL_EXIT_SOFTWARE)
		cli_error("out of memory");
	free(met);
	sweep_study_close(&in);
	return rc;
}
