/*
 * common.c - messages, exit statuses and model loading shared by the
 * subcommands (cli.h).
 */
#include "config.h"
#include "cli.h"
#include "../core/csv.h"
#include "../core/datapath.h"
#include "../core/fileio.h"
#include "../core/strbuf.h"

#include <getopt.h>
#include <libgen.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

char *
cli_term_text(char *dst, size_t size, const char *s, int lines)
{
	size_t n = 0;

	if (size == 0)
		return dst;
	for (s = s ? s : ""; *s && n + 1 < size;) {
		unsigned char ch = (unsigned char)*s;
		int len;
		if (ch == '\n' || ch == '\t' || ch == '\r') {
			dst[n++] = lines && ch != '\r' ? (char)ch : ' ';
			s++;
		} else if (ch < 0x20 || ch == 0x7F) {
			dst[n++] = '?';
			s++;
		} else if (ch < 0x80) {
			dst[n++] = (char)ch;
			s++;
		} else if ((len = tl_utf8_len(s)) > 0) {
			if (n + (size_t)len >= size)
				break;
			memcpy(dst + n, s, (size_t)len);
			n += (size_t)len;
			s += len;
		} else {
			dst[n++] = '?';
			s++;
		}
	}
	dst[n] = '\0';
	return dst;
}

/* A message for stderr, its control bytes made harmless (cli_term_text). */
static void
vmessage(const char *head, const char *fmt, va_list ap, const char *tail)
	__attribute__((format(printf, 2, 0)));

static void
vmessage(const char *head, const char *fmt, va_list ap, const char *tail)
{
	char raw[2 * TL_ERROR_MAX + TL_PATH_MAX], clean[sizeof raw];

	fflush(stdout);
	vsnprintf(raw, sizeof raw, fmt, ap);
	fprintf(stderr, "%s%s%s\n", head, cli_term_text(clean, sizeof clean, raw, 1), tail);
}

void
cli_error(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vmessage("torsolab: ", fmt, ap, "");
	va_end(ap);
}

int
cli_usage(const char *cmd, const char *fmt, ...)
{
	char head[64 + TL_NAME_MAX], tail[64 + TL_NAME_MAX];
	va_list ap;

	snprintf(head, sizeof head, "torsolab%s%s: ", cmd ? " " : "", cmd ? cmd : "");
	snprintf(tail, sizeof tail, " (see 'torsolab help%s%s')", cmd ? " " : "", cmd ? cmd : "");
	va_start(ap, fmt);
	vmessage(head, fmt, ap, tail);
	va_end(ap);
	return TL_EXIT_USAGE;
}

int
cli_exit_status(tl_status st)
{
	switch (st) {
	case TL_OK:
		return TL_EXIT_OK;
	case TL_ERR_SYNTAX:
	case TL_ERR_INVALID:
		return TL_EXIT_DATAERR;
	case TL_ERR_IO:
	case TL_ERR_NOTFOUND:
		return TL_EXIT_NOINPUT;
	case TL_ERR_RANGE:
		return TL_EXIT_USAGE;
	case TL_ERR_NOMEM:
		return TL_EXIT_SOFTWARE;
	case TL_ERR_UNAVAILABLE:
		return TL_EXIT_UNAVAILABLE;
	case TL_ERR_NOT_PD:
	case TL_ERR_LAPACK:
	case TL_ERR_NOCONV:
	case TL_ERR_SINGULAR:
	case TL_ERR_DIVERGED:
	case TL_ERR_UNREACHABLE:
	case TL_ERR_UNDEFINED:
		return TL_EXIT_FAILURE;
	}
	return TL_EXIT_FAILURE;
}

int
cli_fail(const tl_error *err)
{
	cli_error("%s", err->text[0] ? err->text : tl_strerror(err->status));
	return cli_exit_status(err->status);
}

int
cli_find_file(const char *kind, const char *name, const char *default_name, const char *base,
	      char *path, size_t size)
{
	tl_error err;

	if (name != NULL && (strchr(name, '/') != NULL || tl_file_exists(name))) {
		if ((size_t)snprintf(path, size, "%s", name) >= size) {
			cli_error("%s: path too long", name);
			return TL_EXIT_USAGE;
		}
		return 0;
	}
	if (tl_data_find(kind, name ? name : default_name, base, path, size, &err) != TL_OK)
		return cli_fail(&err);
	return 0;
}

int
cli_fail_write(const tl_error *err)
{
	if (err->status != TL_ERR_IO)
		return cli_fail(err);
	if (strstr(err->text, TL_FILE_EXISTS_TEXT) != NULL)
		cli_error("%s; --force replaces it", err->text);
	else
		cli_error("%s", err->text);
	return TL_EXIT_CANTCREAT;
}

int
cli_split_list(const char *s, char names[][TL_NAME_MAX], int max)
{
	int n = 0;
	const char *p = s;

	while (*p) {
		const char *e = strchr(p, ',');
		size_t len = e ? (size_t)(e - p) : strlen(p);
		if (len == 0 || len >= TL_NAME_MAX || n == max)
			return -1;
		memcpy(names[n], p, len);
		names[n][len] = '\0';
		n++;
		if (!e)
			break;
		p = e + 1;
		if (*p == '\0')
			return -1;
	}
	return n;
}

int
cli_model_option(const char *cmd, int c, const char *arg, cli_model_opts *o)
{
	switch (c) {
	case 'm':
		o->model = arg;
		return 1;
	case CLI_OPT_GRAVITY:
		if (strcmp(arg, "on") == 0)
			o->gravity = 1;
		else if (strcmp(arg, "off") == 0)
			o->gravity = 0;
		else {
			cli_usage(cmd, "--gravity-stiffness takes 'on' or 'off', not '%s'", arg);
			return -1;
		}
		return 1;
	case CLI_OPT_LOCK:
		o->lock = arg;
		return 1;
	case CLI_OPT_UNLOCK:
		o->unlock = arg;
		return 1;
	}
	return 0;
}

static int
parse_hz(const char *cmd, const char *opt, const char *arg, double *out)
{
	if (tl_parse_real(arg, out) != 0 || !(*out > 0)) {
		cli_usage(cmd, "%s takes a positive frequency in Hz, not '%s'", opt, arg);
		return -1;
	}
	return 1;
}

int
cli_frf_option(const char *cmd, int c, const char *arg, cli_frf_opts *o)
{
	switch (c) {
	case CLI_OPT_FROM:
		return parse_hz(cmd, "--from", arg, &o->grid.f0);
	case CLI_OPT_TO:
		return parse_hz(cmd, "--to", arg, &o->grid.f1);
	case CLI_OPT_STEP:
		return parse_hz(cmd, "--step", arg, &o->grid.df);
	case CLI_OPT_EXCITATION:
		if (strcmp(arg, "z") == 0)
			o->exc = TL_EXCITE_Z;
		else if (strcmp(arg, "x") == 0)
			o->exc = TL_EXCITE_X;
		else {
			cli_usage(cmd, "--excitation takes z or x, not '%s'", arg);
			return -1;
		}
		return 1;
	case CLI_OPT_POINTS:
		o->points = arg;
		return 1;
	}
	return 0;
}

int
cli_frf_check_grid(const char *cmd, const cli_frf_opts *o, int need_points)
{
	if (o->grid.f1 < o->grid.f0)
		return cli_usage(cmd, "--to (%g Hz) is below --from (%g Hz)", o->grid.f1,
				 o->grid.f0);
	if (need_points && tl_frf_grid_count(&o->grid) == 0)
		return cli_usage(cmd, "the frequency grid has too many points (step too small)");
	return 0;
}

int
cli_frf_points(const char *cmd, const cli_frf_opts *o, const tl_model *m,
	       const tl_linear *lin, int *pts, int *np)
{
	*np = 0;
	if (o->points) {
		char names[TL_MAX_POINTS][TL_NAME_MAX];
		int nn = cli_split_list(o->points, names, TL_MAX_POINTS);
		if (nn <= 0)
			return cli_usage(cmd, "--points takes a comma-separated list, not '%s'",
					 o->points);
		for (int i = 0; i < nn; i++) {
			int p = tl_linear_find_point(lin, names[i]);
			if (p < 0)
				return cli_usage(cmd, "--points: no joint or segment '%s' in this model",
						 names[i]);
			pts[(*np)++] = p;
		}
		return 0;
	}
	for (int s = 1; s < m->nseg; s++)
		pts[(*np)++] = s;
	pts[(*np)++] = tl_linear_cg_point(lin, m->nseg - 1);
	return 0;
}

int
cli_parse_int(const char *s, int lo, int hi, int *out)
{
	char *end;
	long v = strtol(s, &end, 10);

	if (*s == '\0' || *end != '\0' || v < lo || v > hi)
		return -1;
	*out = (int)v;
	return 0;
}

int
cli_bad_option(const char *cmd, int c, char **argv)
{
	if (c == ':')
		return cli_usage(cmd, "option '%s' needs a value", argv[optind - 1]);
	return cli_usage(cmd, "unknown option '%s'", argv[optind - 1]);
}

/* Set locked = value for each joint in list; usage error for unknown joints. */
static int
apply_locks(const char *cmd, const char *opt, const char *list, int value, tl_model *m)
{
	char names[TL_MAX_SEGMENTS][TL_NAME_MAX];
	int n = cli_split_list(list, names, TL_MAX_SEGMENTS);

	if (n <= 0)
		return cli_usage(cmd, "%s takes a comma-separated list of joints, not '%s'", opt,
				 list);
	for (int i = 0; i < n; i++) {
		int s = tl_model_find_joint(m, names[i]);
		if (s < 0) {
			char known[TL_MAX_SEGMENTS * (TL_NAME_MAX + 1)] = "";
			for (int j = 0; j < m->nseg; j++) {
				strcat(known, j ? " " : "");
				strcat(known, m->seg[j].joint);
			}
			return cli_usage(cmd, "%s: no joint '%s' in this model (joints: %s)", opt,
					 names[i], known);
		}
		m->seg[s].locked = value;
	}
	return 0;
}

int
cli_load_model(const char *cmd, const cli_model_opts *o, tl_model *m, tl_gravity_mode *gravity)
{
	char path[TL_PATH_MAX];
	tl_error err;
	tl_status st;
	int rc;

	if ((rc = cli_find_file("models", o->model, TL_DEFAULT_MODEL, NULL, path, sizeof path)) != 0)
		return rc;
	st = tl_model_read(path, m, &err);
	if (st != TL_OK)
		return cli_fail(&err);
	if (o->lock && (rc = apply_locks(cmd, "--lock", o->lock, 1, m)) != 0)
		return rc;
	if (o->unlock && (rc = apply_locks(cmd, "--unlock", o->unlock, 0, m)) != 0)
		return rc;
	/* the option overrides the model's gravity_stiffness key (and is saved with -o) */
	*gravity = TL_GRAVITY_MODEL;
	if (o->gravity >= 0)
		m->gravity_stiffness = o->gravity;
	if (o->gravity == 1 && m->gravity == 0.0)
		m->gravity = TL_STANDARD_GRAVITY;
	return 0;
}

static int
load_one(const tl_model *m, const char *name, tl_targets *t)
{
	char path[TL_PATH_MAX], dir[TL_PATH_MAX];
	tl_error err;

	snprintf(dir, sizeof dir, "%s", m->path);
	if (tl_data_find("targets", name, dirname(dir), path, sizeof path, &err) != TL_OK ||
	    tl_targets_read(path, t, &err) != TL_OK) {
		cli_error("warning: %s (comparison skipped)", err.text);
		return 0;
	}
	return 1;
}

void
cli_load_comparisons(const tl_model *m, tl_targets *targets, int *have_targets,
		     tl_targets *reference, int *have_reference)
{
	*have_targets = m->targets[0] ? load_one(m, m->targets, targets) : 0;
	*have_reference = m->reference[0] ? load_one(m, m->reference, reference) : 0;
}

