/*
 * cmd_sweep.c - `torsolab sweep`: a study of the rear impact over named
 * seat, model and pulse values (core/study.h gives the designs and
 * estimators), run on worker processes and written as one CSV row per run;
 * `sweep --merge` joins shards, `sweep --analyse` estimates sensitivities.
 *
 * Processes.  The parent builds the design, forks -j workers and gives
 * worker w the runs w, w + J, w + 2J, ... of the runs to do (interleaved, so
 * the rows arrive nearly in order); a worker runs each point through
 * tl_study_apply and tl_study_impact (the core calls `compare --csv` and
 * `impact --metrics` make) and writes its formatted row, one line, to its
 * pipe.  The parent reads the pipes with poll, keeps rows that arrive early
 * in a reorder buffer indexed by run and writes them in run order as soon as
 * the next one is there.  A row depends only on its run's values, never on
 * the worker that made it, so the file is the same byte for byte for any -j.
 *
 * Signals.  SIGINT and SIGTERM only set a flag; the loop then stops the
 * workers (SIGTERM to each by its pid), keeps every complete row already
 * read, writes all finished rows in run order (gaps left out) and a last
 * line "# incomplete: D of N runs ...", and exits 130.  --resume FILE reads
 * such a file and runs only the missing runs.  A shard (--shard K/N) holds
 * the runs whose number is K modulo N (round robin, so every shard gets a
 * like share of each part of the design).
 */
#include "config.h"
#include "cli.h"
#include "sweep.h"
#include "core/optimise.h"
#include "../core/csv.h"
#include "../core/datapath.h"
#include "../core/fileio.h"
#include "../core/impact.h"
#include "../core/metrics.h"
#include "../core/paper.h"
#include "../core/pulse.h"
#include "../core/ranges.h"
#include "../core/seat.h"
#include "../core/study.h"

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <inttypes.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

/* ---- signals ------------------------------------------------------------- */

static volatile sig_atomic_t stop_signal;

static void
on_stop(int sig)
{
	stop_signal = sig;
}

static void
catch_stop(void)
{
	struct sigaction sa;

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_stop;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
}

/* ---- formatting ----------------------------------------------------------- */

static const char *
torso_name(int t)
{
	return t == TL_TORSO_RIGID ? "rigid" : "flexible";
}

char *
sweep_format_row(long run, const tl_study *s, const double *x, const sweep_args *a,
		 const tl_impact_metrics *m, int ok, const char *why)
{
	char *text = NULL, v[40];
	size_t size = 0;
	FILE *fp = open_memstream(&text, &size);

	if (fp == NULL)
		return NULL;
	fprintf(fp, "%ld", run);
	for (int i = 0; i < s->nvars; i++) {
		tl_csv_real_exact(x[i], v, sizeof v);
		fprintf(fp, ",%s", v);
	}
	for (int t = 0; t < a->ntorso; t++) {
		for (size_t r = 0; r < tl_metric_ndefs; r++) {
			double y = ok ? tl_metric_defs[r].get(&m[t]) : NAN;
			fputc(',', fp);
			if (!isnan(y))
				fprintf(fp, "%.10g", y);
		}
		fputc(',', fp);
		if (ok)
			tl_csv_put_text(fp, tl_rot_pattern_name(m[t].rot_pattern));
		fprintf(fp, ",%s", ok && m[t].nkm.max > 0 ? tl_nkm_case_names[m[t].nkm.which] : "");
	}
	if (a->ntorso == 2) {   /* both torsos: the distance to the paper (paper.h) */
		tl_paper_distance d;
		int f = a->torso[0] == TL_TORSO_FLEXIBLE ? 0 : 1;
		if (ok) {
			double q[5];
			tl_paper_distance_of(&m[f], &m[1 - f], NULL, &d);
			q[0] = d.peak;
			q[1] = d.slope;
			q[2] = d.c1f;
			q[3] = d.c1r;
			q[4] = d.distance;
			for (int i = 0; i < 4; i++) {
				fputc(',', fp);
				if (!isnan(q[i]))
					fprintf(fp, "%.10g", q[i]);
			}
			fprintf(fp, ",%d,", d.patterns);
			if (!isnan(q[4]))
				fprintf(fp, "%.10g", q[4]);
			fprintf(fp, ",%d", d.accept);
		} else {
			fputs(",,,,,,,", fp);
		}
	}
	fputc(',', fp);
	if (ok) {
		fputs("ok", fp);
	} else {
		/* one line whatever the message: the file is read line by line */
		char one[TL_ERROR_MAX + 32];
		snprintf(one, sizeof one, "%s", why);
		for (char *c = one; *c; c++)
			if (*c == '\n' || *c == '\r')
				*c = ' ';
		tl_csv_put_text(fp, one);
	}
	fputc('\n', fp);
	if (fclose(fp) != 0) {
		free(text);
		return NULL;
	}
	return text;
}

/* ---- the inputs and one run ------------------------------------------------ */

void
sweep_run_point(const tl_study *s, const sweep_args *a, const sweep_inputs *in, long run,
		const double *x, tl_model *m, tl_seat *seat, tl_pulse *p, tl_impact **ws,
		char **row)
{
	tl_impact_metrics mt[2];
	tl_error err;
	char why[TL_ERROR_MAX + 16] = "";
	int ok = 1;

	*m = in->model;
	*seat = in->seat;
	tl_pulse_init(p);
	if (tl_pulse_copy(p, &in->pulse, &err) != TL_OK ||
	    tl_study_apply_values(s, x, seat, m, p, &err) != TL_OK) {
		ok = 0;
		snprintf(why, sizeof why, "%s", err.text);
	}
	for (int t = 0; ok && t < a->ntorso; t++) {
		tl_impact_opts o;
		tl_impact_opts_default(&o);
		o.torso = a->torso[t];
		o.rate = a->rate;
		o.duration = a->duration / 1e3;
		o.tol = a->tol;
		if (tl_study_impact(m, seat, p, &o, &ws[t], &mt[t], &err) != TL_OK) {
			ok = 0;
			snprintf(why, sizeof why, "%s%s%s", a->ntorso > 1 ? torso_name(a->torso[t]) : "",
				 a->ntorso > 1 ? ": " : "", err.text);
		}
	}
	tl_pulse_done(p);
	*row = sweep_format_row(run, s, x, a, mt, ok, why);
}

/* ---- the header -------------------------------------------------------------- */

static int
file_line(FILE *fp, const char *what, const char *path)
{
	uint64_t h;
	tl_error err;

	if (tl_file_fnv1a64(path, &h, &err) != TL_OK)
		return cli_fail(&err);
	fprintf(fp, "# %s: %s fnv1a64=%016" PRIx64 "\n", what, path, h);
	return 0;
}

/*
 * The header: everything that decides the rows (the command as parsed,
 * the files and their checksums, the design, the values), the shard when
 * there is one, then the column line.  Written into a memory buffer so
 * that --resume can compare it with the file's.
 */
int
sweep_format_header(const tl_study *s, const sweep_args *a, const sweep_inputs *in, char **text)
{
	size_t size = 0;
	FILE *fp = open_memstream(text, &size);
	char d[256], line[4 * TL_RANGE_TEXT_MAX];
	int rc = 0;

	if (fp == NULL)
		return TL_EXIT_SOFTWARE;
	fprintf(fp, "# torsolab %s sweep: one row per run (torsolab(1), SWEEP FILES)\n",
		PACKAGE_VERSION);
	if (s->design == TL_DESIGN_OPTIMISE) {
		fprintf(fp, "# command: torsolab sweep --optimise=%s", a->optimise);
		for (int j = 0; j < a->nconstraint; j++)
			fprintf(fp, " --constraint '%s'", a->constraint[j]);
		fprintf(fp, " --budget %ld --step %.10g --xtol %.10g --near %.10g", a->budget,
			a->step, a->xtol, a->near);
		if (a->starts > 1)
			fprintf(fp, " --starts %d", a->starts);
	} else {
		fprintf(fp, "# command: torsolab sweep --design %s", tl_design_name(s->design));
	}
	if (s->design != TL_DESIGN_GRID && s->design != TL_DESIGN_OPTIMISE)
		fprintf(fp, " -n %ld", s->n);
	if (s->design == TL_DESIGN_LHS || (s->design == TL_DESIGN_SALTELLI && s->base_random))
		fprintf(fp, " --seed %" PRIu64, s->seed);
	if (s->design == TL_DESIGN_SALTELLI)
		fprintf(fp, " --base %s", s->base_random ? "random" : "sobol");
	fprintf(fp, " --torso %s", a->ntorso == 2 ? "both" : torso_name(a->torso[0]));
	for (int i = 0; i < s->nvars; i++) {
		tl_study_format_vary(&s->var[i].range,
				     s->design == TL_DESIGN_GRID ? s->var[i].levels : 0, line,
				     sizeof line);
		fprintf(fp, " --vary '%s'", line);
	}
	fprintf(fp, " --rate %.10g --duration %.10g --tol %.10g\n", a->rate, a->duration, a->tol);
	if ((rc = file_line(fp, "model", in->model.path)) == 0 &&
	    (rc = file_line(fp, "seat", in->seat.path)) == 0 &&
	    (rc = file_line(fp, "pulse", in->pulse.path)) == 0 && in->have_ranges)
		rc = file_line(fp, "ranges", in->ranges_path);
	if (rc != 0) {
		fclose(fp);
		free(*text);
		*text = NULL;
		return rc;
	}
	tl_study_format_design(s, d, sizeof d);
	fprintf(fp, "# design: %s\n", d);
	for (int i = 0; i < s->nvars; i++) {
		tl_study_format_value(&s->var[i].range, line, sizeof line);
		fprintf(fp, "# value %s\n", line);
	}
	fprintf(fp, "# metric units:");
	for (size_t r = 0; r < tl_metric_ndefs; r++)
		fprintf(fp, " %s %s;", tl_metric_defs[r].name,
			tl_metric_defs[r].unit[0] ? tl_metric_defs[r].unit : "1");
	fprintf(fp, " failed runs have no metrics, status says why\n");
	if (a->ntorso == 2)
		fprintf(fp, "# paper: the goal's distance (rigid vs flexible T1 peak and 10-90 %% slope "
			"along sled x minus +%g / +%g %%, points; C1-T1 max minus %g / %g mm; "
			"patterns 1 when both are the paper's; distance = max(|points| / %g, "
			"|mm| / %g); accept = distance <= 1 and patterns)\n",
			tl_paper_figures[TL_PAPER_T1_PEAK].value,
			tl_paper_figures[TL_PAPER_T1_SLOPE].value,
			tl_paper_figures[TL_PAPER_C1T1_FLEXIBLE].value,
			tl_paper_figures[TL_PAPER_C1T1_RIGID].value, TL_PAPER_GOAL_POINTS,
			TL_PAPER_GOAL_C1T1_MM);
	if (a->shard_n > 1)
		fprintf(fp, "# shard: %d/%d\n", a->shard_k, a->shard_n);
	fprintf(fp, "run");
	for (int i = 0; i < s->nvars; i++) {
		fputc(',', fp);
		tl_csv_put_text(fp, s->var[i].range.name);
	}
	for (int t = 0; t < a->ntorso; t++) {
		const char *tn = torso_name(a->torso[t]);
		for (size_t r = 0; r < tl_metric_ndefs; r++)
			fprintf(fp, ",%s.%s", tn, tl_metric_defs[r].name);
		fprintf(fp, ",%s.head_torso_rotation_pattern,%s.nkm_case", tn, tn);
	}
	if (a->ntorso == 2)
		fprintf(fp, ",%s", PAPER_COLUMNS);
	fprintf(fp, ",status\n");
	if (fclose(fp) != 0)
		return TL_EXIT_SOFTWARE;
	return 0;
}

/* ---- workers and the reorder buffer ---------------------------------------- */

typedef struct worker {
	pid_t pid;
	int fd;                 /* read end; -1 when closed */
	char *buf;              /* a partial line */
	size_t len, cap;
} worker;

static void
worker_main(const tl_study *s, const sweep_args *a, const sweep_inputs *in, const long *pending,
	    long npending, int w, int nw, int fd)
{
	tl_model *m = malloc(sizeof *m);
	tl_seat *seat = malloc(sizeof *seat);
	tl_impact *ws[2] = { NULL, NULL };  /* one workspace a torso, reused run to run */
	tl_pulse p;

	signal(SIGINT, SIG_DFL);
	signal(SIGTERM, SIG_DFL);
	if (m == NULL || seat == NULL)
		_exit(TL_EXIT_SOFTWARE);
	for (long i = w; i < npending; i += nw) {
		char *row = NULL;
		size_t n, done = 0;
		sweep_run_point(s, a, in, pending[i], tl_study_point(s, pending[i]), m, seat, &p, ws,
				&row);
		if (row == NULL)
			_exit(TL_EXIT_SOFTWARE);
		n = strlen(row);
		while (done < n) {
			ssize_t k = write(fd, row + done, n - done);
			if (k < 0 && errno == EINTR)
				continue;
			if (k <= 0)
				_exit(TL_EXIT_SOFTWARE);
			done += (size_t)k;
		}
		free(row);
	}
	tl_impact_free(ws[0]);
	tl_impact_free(ws[1]);
	_exit(0);
}

static double
now_s(void)
{
	struct timespec t;

	clock_gettime(CLOCK_MONOTONIC, &t);
	return t.tv_sec + t.tv_nsec * 1e-9;
}

static void
progress(long done, long total, double t0, int final)
{
	double el = now_s() - t0, rate = el > 0 ? done / el : 0;
	double eta = rate > 0 ? (total - done) / rate : 0;

	fprintf(stderr, "\rtorsolab sweep: %ld/%ld runs, %.1f runs/s, ETA %ld:%02ld   %s", done,
		total, rate, (long)eta / 60, (long)eta % 60, final ? "\n" : "");
}

/* Take the complete lines of w's buffer into rows[] (by their run numbers). */
static int
take_lines(worker *w, char **rows, long nruns, long *got)
{
	char *start = w->buf, *nl;

	while ((nl = memchr(start, '\n', w->len - (size_t)(start - w->buf))) != NULL) {
		size_t n = (size_t)(nl - start) + 1;
		long run = strtol(start, NULL, 10);
		if (run < 0 || run >= nruns || rows[run] != NULL)
			return -1;
		rows[run] = malloc(n + 1);
		if (rows[run] == NULL)
			return -1;
		memcpy(rows[run], start, n);
		rows[run][n] = '\0';
		(*got)++;
		start = nl + 1;
	}
	w->len -= (size_t)(start - w->buf);
	memmove(w->buf, start, w->len);
	return 0;
}

/*
 * Run the runs pending[0..npending-1] on nw workers; write the shard's rows
 * (order[0..norder-1], some already in rows[] from --resume) to fp in order.
 * Returns 0, TL_EXIT_INTERRUPTED, or an exit status after a message.
 *
 * Long on purpose: one poll loop over the workers' pipes with the reorder
 * buffer, the progress line and the stop signal; then the reaping and the rows
 * written.
 */
static int
run_all(const tl_study *s, const sweep_args *a, const sweep_inputs *in, const long *pending,
	long npending, const long *order, long norder, char **rows, FILE *fp)
{
	int nw = a->jobs < npending ? a->jobs : (int)(npending > 0 ? npending : 1);
	worker *wk = calloc((size_t)nw, sizeof *wk);
	struct pollfd *pfd = calloc((size_t)nw, sizeof *pfd);
	long got = 0, next = 0, written = 0;
	int open_fds = 0, rc = 0, tty = isatty(STDERR_FILENO);
	double t0 = now_s(), shown = 0;

	if (wk == NULL || pfd == NULL) {
		free(wk);
		free(pfd);
		cli_error("out of memory");
		return TL_EXIT_SOFTWARE;
	}
	fflush(fp);
	fflush(stdout);
	fflush(stderr);
	for (int w = 0; w < nw && npending > 0; w++) {
		int p[2];
		if (pipe(p) != 0) {
			cli_error("cannot make a pipe: %s", strerror(errno));
			rc = TL_EXIT_SOFTWARE;
			break;
		}
		wk[w].pid = fork();
		if (wk[w].pid < 0) {
			cli_error("cannot start a worker: %s", strerror(errno));
			close(p[0]);
			close(p[1]);
			rc = TL_EXIT_SOFTWARE;
			break;
		}
		if (wk[w].pid == 0) {
			close(p[0]);
			for (int k = 0; k < w; k++)
				if (wk[k].fd >= 0)
					close(wk[k].fd);
			worker_main(s, a, in, pending, npending, w, nw, p[1]);
		}
		close(p[1]);
		wk[w].fd = p[0];
		open_fds++;
	}
	while (rc == 0 && open_fds > 0) {
		int n = 0;
		if (stop_signal)
			break;
		for (int w = 0; w < nw; w++)
			if (wk[w].fd >= 0) {
				pfd[n].fd = wk[w].fd;
				pfd[n].events = POLLIN;
				n++;
			}
		if (poll(pfd, (nfds_t)n, 200) < 0) {
			if (errno == EINTR)
				continue;
			cli_error("poll: %s", strerror(errno));
			rc = TL_EXIT_SOFTWARE;
			break;
		}
		for (int w = 0, i = 0; w < nw; w++) {
			ssize_t k;
			if (wk[w].fd < 0)
				continue;
			if (!(pfd[i++].revents & (POLLIN | POLLHUP | POLLERR)))
				continue;
			if (wk[w].cap - wk[w].len < 4096) {
				size_t cap = wk[w].cap ? 2 * wk[w].cap : 16384;
				char *b = realloc(wk[w].buf, cap);
				if (b == NULL) {
					rc = TL_EXIT_SOFTWARE;
					break;
				}
				wk[w].buf = b;
				wk[w].cap = cap;
			}
			k = read(wk[w].fd, wk[w].buf + wk[w].len, wk[w].cap - wk[w].len - 1);
			if (k < 0 && errno == EINTR)
				continue;
			if (k <= 0) {
				close(wk[w].fd);
				wk[w].fd = -1;
				open_fds--;
				continue;
			}
			wk[w].len += (size_t)k;
			if (take_lines(&wk[w], rows, s->nruns, &got) != 0) {
				cli_error("internal error: a worker sent a bad row");
				rc = TL_EXIT_SOFTWARE;
			}
		}
		while (next < norder && rows[order[next]] != NULL) {
			fputs(rows[order[next]], fp);
			next++;
			written++;
		}
		if (tty && now_s() - shown > PROGRESS_PERIOD) {
			progress(got, npending, t0, 0);
			shown = now_s();
		}
	}
	if (stop_signal || rc != 0) {
		for (int w = 0; w < nw; w++)
			if (wk[w].pid > 0)
				kill(wk[w].pid, SIGTERM);
	}
	/* reap every worker; one that failed is an internal error unless we stopped it */
	for (int w = 0; w < nw; w++) {
		int status;
		if (wk[w].pid <= 0)
			continue;
		while (waitpid(wk[w].pid, &status, 0) < 0 && errno == EINTR)
			;
		if (!stop_signal && rc == 0 && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
			cli_error("a worker failed (%s %d)",
				  WIFSIGNALED(status) ? "signal" : "status",
				  WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
			rc = TL_EXIT_SOFTWARE;
		}
		if (wk[w].fd >= 0)
			close(wk[w].fd);
		free(wk[w].buf);
	}
	if (tty && npending > 0)
		progress(got, npending, t0, 1);
	free(wk);
	free(pfd);
	if (rc == 0 && stop_signal)
		rc = TL_EXIT_INTERRUPTED;
	/* whatever happened, the finished rows go out in order, gaps left out */
	for (; next < norder; next++)
		if (rows[order[next]] != NULL) {
			fputs(rows[order[next]], fp);
			written++;
		}
	if (written < norder)
		fprintf(fp, "# incomplete: %ld of %ld runs (torsolab sweep --resume FILE "
			"completes it)\n", written, norder);
	if (rc == 0 && written < norder) {
		cli_error("%ld of %ld runs missing", norder - written, norder);
		rc = TL_EXIT_SOFTWARE;
	}
	return rc;
}

/* ---- sweep ---------------------------------------------------------------------- */

char *
sweep_header_text(const tl_study_file *f, int drop_shard)
{
	size_t size = 0;
	char *text = NULL;
	FILE *fp = open_memstream(&text, &size);

	if (fp == NULL)
		return NULL;
	for (int i = 0; i < f->nheader; i++) {
		if (strncmp(f->header[i], "# incomplete:", 13) == 0)
			continue;
		if (drop_shard && strncmp(f->header[i], "# shard:", 8) == 0)
			continue;
		fprintf(fp, "%s\n", f->header[i]);
	}
	fprintf(fp, "%s\n", f->columns);
	fclose(fp);
	return text;
}

int
sweep_first_difference(const char *a, const char *b, const char **la)
{
	int line = 1;
	const char *start = a;

	for (; *a && *a == *b; a++, b++)
		if (*a == '\n') {
			line++;
			start = a + 1;
		}
	*la = start;
	return line;
}

static int
do_sweep(const sweep_args *a)
{
	sweep_inputs *in = calloc(1, sizeof *in);
	tl_study s;
	tl_study_file old;
	char *header = NULL, **rows = NULL;
	long *order = NULL, *pending = NULL, norder = 0, npending = 0;
	tl_atomic_file af;
	FILE *fp = stdout;
	tl_error err;
	int rc, have_old = 0, atomic = 0;

	memset(&af, 0, sizeof af);
	tl_study_init(&s, a->design);
	if (in == NULL) {
		cli_error("out of memory");
		return TL_EXIT_SOFTWARE;
	}
	if ((rc = sweep_load_inputs(a, in)) != 0 || (rc = sweep_build_study(a, in, &s)) != 0 ||
	    (rc = sweep_format_header(&s, a, in, &header)) != 0)
		goto done;
	rows = calloc((size_t)s.nruns, sizeof *rows);
	order = malloc((size_t)s.nruns * sizeof *order);
	pending = malloc((size_t)s.nruns * sizeof *pending);
	if (rows == NULL || order == NULL || pending == NULL) {
		cli_error("out of memory (%ld runs)", s.nruns);
		rc = TL_EXIT_SOFTWARE;
		goto done;
	}
	for (long r = a->shard_k; r < s.nruns; r += a->shard_n)
		order[norder++] = r;
	if (a->resume) {
		char *oh;
		const char *la;
		if (tl_study_file_read(a->resume, &old, &err) != TL_OK) {
			rc = cli_fail(&err);
			goto done;
		}
		have_old = 1;
		oh = sweep_header_text(&old, 0);
		if (oh == NULL || strcmp(oh, header) != 0) {
			int line = oh ? sweep_first_difference(oh, header, &la) : 1;
			cli_error("%s: its header differs from this command's at header line %d (%.*s): "
				  "not this study", a->resume, line, oh ? (int)strcspn(la, "\n") : 0,
				  oh ? la : "");
			free(oh);
			rc = TL_EXIT_DATAERR;
			goto done;
		}
		free(oh);
		for (long i = 0; i < old.nrows; i++) {
			long run = old.row[i].run;
			if (run >= s.nruns || run % a->shard_n != a->shard_k || rows[run] != NULL) {
				cli_error("%s:%d: run %ld %s", a->resume, old.row[i].line, run,
					  rows[run < s.nruns ? run : 0] && run < s.nruns
						  ? "is there twice"
						  : "is not a run of this study");
				rc = TL_EXIT_DATAERR;
				goto done;
			}
			if (asprintf(&rows[run], "%s\n", old.row[i].text) < 0) {
				rows[run] = NULL;
				rc = TL_EXIT_SOFTWARE;
				goto done;
			}
		}
	}
	for (long i = 0; i < norder; i++)
		if (rows[order[i]] == NULL)
			pending[npending++] = order[i];
	if (a->out || a->resume) {
		if (tl_file_atomic_begin(&af, a->resume ? a->resume : a->out, a->force || a->resume,
					 &err) != TL_OK) {
			rc = cli_fail(&err);
			if (rc == TL_EXIT_NOINPUT || rc == TL_EXIT_DATAERR)
				rc = TL_EXIT_CANTCREAT;
			goto done;
		}
		atomic = 1;
		fp = af.fp;
	}
	fputs(header, fp);
	catch_stop();
	rc = run_all(&s, a, in, pending, npending, order, norder, rows, fp);
	if (rc == TL_EXIT_INTERRUPTED)
		cli_error("stopped by signal %d: wrote the finished runs%s%s", (int)stop_signal,
			  atomic ? " to " : "", atomic ? af.path : "");
	if (atomic) {
		tl_error e2;
		int keep = rc == 0 || rc == TL_EXIT_INTERRUPTED;
		if (keep && tl_file_atomic_commit(&af, &e2) != TL_OK) {
			cli_error("%s", e2.text);
			rc = TL_EXIT_CANTCREAT;
		} else if (!keep) {
			tl_file_atomic_abort(&af);
		}
		atomic = 0;
	} else if (fflush(stdout) != 0) {
		rc = TL_EXIT_CANTCREAT;
	}
done:
	if (atomic)
		tl_file_atomic_abort(&af);
	if (have_old)
		tl_study_file_done(&old);
	if (rows)
		for (long r = 0; r < s.nruns; r++)
			free(rows[r]);
	free(rows);
	free(order);
	free(pending);
	free(header);
	tl_study_done(&s);
	tl_pulse_done(&in->pulse);
	free(in);
	return rc;
}

/*
 * A report on a finished file (--analyse, --accept) to -o FILE: its standard
 * output pointed at the atomic write's temporary file (fileio.h) while fn
 * prints, committed when fn succeeds, removed when it fails; without -o,
 * fn prints to standard output.  An exit status.
 */
static int
report_to_output(const sweep_args *a, int (*fn)(const sweep_args *))
{
	tl_atomic_file af;
	tl_error err;
	int saved, rc;

	if (a->out == NULL)
		return fn(a);
	if (tl_file_atomic_begin(&af, a->out, a->force, &err) != TL_OK)
		return cli_fail_write(&err);
	fflush(stdout);
	saved = dup(STDOUT_FILENO);
	if (saved < 0 || dup2(fileno(af.fp), STDOUT_FILENO) < 0) {
		if (saved >= 0)
			close(saved);
		tl_file_atomic_abort(&af);
		cli_error("%s: cannot write: %s", a->out, strerror(errno));
		return TL_EXIT_CANTCREAT;
	}
	rc = fn(a);
	if ((fflush(stdout) != 0 || ferror(stdout)) && (rc == 0 || rc == TL_EXIT_CANTCREAT)) {
		cli_error("%s: write failed: %s", a->out, strerror(errno ? errno : EIO));
		rc = TL_EXIT_CANTCREAT;
	}
	/* the failure was the file's, told above: not the real standard output's */
	clearerr(stdout);
	dup2(saved, STDOUT_FILENO);
	close(saved);
	if (rc != 0)
		tl_file_atomic_abort(&af);
	else if (tl_file_atomic_commit(&af, &err) != TL_OK)
		rc = cli_fail_write(&err);
	return rc;
}

int
cmd_sweep(int argc, char **argv)
{
	sweep_args a;
	int rc = sweep_parse_args(argc, argv, &a);

	if (rc != 0)
		return rc;
	if (a.merge)
		return sweep_merge(&a, argc - optind, argv + optind);
	if (a.analyse)
		return report_to_output(&a, sweep_analyse);
	if (a.accept)
		return report_to_output(&a, sweep_accept);
	if (a.optimise)
		return sweep_optimise(&a);
	return do_sweep(&a);
}
