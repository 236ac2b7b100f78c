/*
 * gnuplot_run.c - finding gnuplot and running it on a written script (gnuplot.h):
 * the job's temporary directory, its process, its first error lines, the
 * output moved into place (the script and data themselves: gnuplot.c).
 */
#include "config.h"
#include "gnuplot.h"
#include "gnuplot_int.h"
#include "../core/fileio.h"
#include "../core/strbuf.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

/* ---- finding and running gnuplot ---- */

/* An executable regular file? */
static int
is_program(const char *path)
{
	struct stat st;

	return stat(path, &st) == 0 && S_ISREG(st.st_mode) && access(path, X_OK) == 0;
}

tl_status
tl_gp_find(char *path, size_t size, tl_error *err)
{
	const char *want = getenv(TL_GP_ENV);
	const char *pathenv = getenv("PATH");
	const char *from_env = want && want[0] ? want : NULL;

	if (from_env == NULL)
		want = "gnuplot";
	if (strchr(want, '/') != NULL) {
		if (is_program(want) && strlen(want) < size) {
			snprintf(path, size, "%s", want);
			return TL_OK;
		}
	} else {
		const char *p = pathenv ? pathenv : "/usr/bin:/bin";
		while (*p) {
			const char *e = strchr(p, ':');
			size_t len = e ? (size_t)(e - p) : strlen(p);
			char cand[TL_GP_PATH_MAX];
			if (len == 0)
				snprintf(cand, sizeof cand, "./%s", want);
			else
				snprintf(cand, sizeof cand, "%.*s/%s", (int)len, p, want);
			if (is_program(cand) && strlen(cand) < size) {
				snprintf(path, size, "%s", cand);
				return TL_OK;
			}
			if (!e)
				break;
			p = e + 1;
		}
	}
	if (from_env)
		return tl_error_set(err, TL_ERR_UNAVAILABLE,
				    "gnuplot not found (%s=%s is not an executable program; "
				    "install the Debian package gnuplot-nox)", TL_GP_ENV, from_env);
	return tl_error_set(err, TL_ERR_UNAVAILABLE,
			    "gnuplot not found (install the Debian package gnuplot-nox, "
			    "or set %s)", TL_GP_ENV);
}

struct tl_gp_job {
	pid_t pid;
	int done;          /* exited and reaped */
	int status;        /* waitpid status */
	tl_gp_format format;
	char dir[TL_GP_PATH_MAX / 2];  /* short enough for every name in it */
	char output[TL_GP_PATH_MAX];   /* in dir */
	char errfile[TL_GP_PATH_MAX];
	char dest[TL_GP_PATH_MAX];     /* the user's path ("" for the window) */
	int overwrite;                 /* dest may be replaced (tl_gp_opts) */
};

/* Empty and remove the temporary directory (its files only: nothing nests there). */
static void
remove_tree(const char *dir)
{
	DIR *d;
	struct dirent *e;

	if (!dir[0])
		return;
	d = opendir(dir);
	if (d != NULL) {
		while ((e = readdir(d)) != NULL) {
			char p[TL_GP_PATH_MAX];
			if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
				continue;
			if ((size_t)snprintf(p, sizeof p, "%s/%s", dir, e->d_name) < sizeof p)
				unlink(p);
		}
		closedir(d);
	}
	rmdir(dir);
}

static void
job_free(tl_gp_job *job)
{
	if (job == NULL)
		return;
	remove_tree(job->dir);
	free(job);
}

pid_t
tl_gp_pid(const tl_gp_job *job)
{
	return job ? job->pid : -1;
}

tl_gp_job *
tl_gp_start(const tl_figure *fig, const tl_gp_opts *o, const char *out_path, tl_error *err)
{
	char prog[TL_GP_PATH_MAX], script[TL_GP_PATH_MAX];
	const char *tmp = getenv("TMPDIR");
	tl_gp_job *job;
	int devnull, errfd;
	pid_t pid;

	if (tl_figure_check(fig, err) != TL_OK || gp_check_opts(o, err) != TL_OK)
		return NULL;
	if (o->format != TL_GP_WINDOW && (out_path == NULL || !out_path[0])) {
		tl_error_set(err, TL_ERR_RANGE, "no output file given");
		return NULL;
	}
	if (o->format != TL_GP_WINDOW && !o->overwrite && tl_file_present(out_path)) {
		/* refused before the run; tl_file_move checks again */
		tl_error_at(err, TL_ERR_IO, out_path, 0, "%s", TL_FILE_EXISTS_TEXT);
		return NULL;
	}
	if (o->format == TL_GP_WINDOW) {
		const char *disp = getenv("DISPLAY");
		if (disp == NULL || !disp[0]) {
			tl_error_set(err, TL_ERR_UNAVAILABLE,
				     "no display for a window (DISPLAY is not set)");
			return NULL;
		}
	}
	if (tl_gp_find(prog, sizeof prog, err) != TL_OK)
		return NULL;
	job = calloc(1, sizeof *job);
	if (job == NULL) {
		tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		return NULL;
	}
	job->pid = -1;
	job->format = o->format;
	job->overwrite = o->overwrite;
	if (tmp == NULL || tmp[0] != '/')
		tmp = "/tmp";
	if ((size_t)snprintf(job->dir, sizeof job->dir, "%s/torsolab-plot-XXXXXX", tmp) >=
	    sizeof job->dir) {
		free(job);
		tl_error_set(err, TL_ERR_RANGE, "TMPDIR is too long");
		return NULL;
	}
	if (mkdtemp(job->dir) == NULL) {
		tl_error_at(err, TL_ERR_IO, job->dir, 0, "cannot create a temporary directory: %s",
			    strerror(errno));
		job->dir[0] = '\0';
		free(job);
		return NULL;
	}
	snprintf(job->output, sizeof job->output, "%s/%s.%s", job->dir, FILE_NAME,
		 tl_gp_extension(o->format));
	snprintf(job->errfile, sizeof job->errfile, "%s/gnuplot.err", job->dir);
	if (o->format != TL_GP_WINDOW)
		snprintf(job->dest, sizeof job->dest, "%s", out_path);
	if (tl_gp_write(fig, o, job->dir, FILE_NAME, 1, script, NULL, sizeof script, err) !=
	    TL_OK) {
		job_free(job);
		return NULL;
	}
	devnull = open("/dev/null", O_RDWR | O_CLOEXEC);
	errfd = open(job->errfile, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
	if (devnull < 0 || errfd < 0) {
		tl_error_set(err, TL_ERR_IO, "cannot open /dev/null or %s: %s", job->errfile,
			     strerror(errno));
		if (devnull >= 0)
			close(devnull);
		if (errfd >= 0)
			close(errfd);
		job_free(job);
		return NULL;
	}
	pid = fork();
	if (pid < 0) {
		tl_error_set(err, TL_ERR_UNAVAILABLE, "cannot start gnuplot: fork: %s",
			     strerror(errno));
		close(devnull);
		close(errfd);
		job_free(job);
		return NULL;
	}
	if (pid == 0) {
		/* child: only async-signal-safe calls until exec */
		char *argv[3];
		sigset_t none;
		struct sigaction dfl;
		memset(&dfl, 0, sizeof dfl);
		dfl.sa_handler = SIG_DFL;
		sigaction(SIGINT, &dfl, NULL);
		sigaction(SIGQUIT, &dfl, NULL);
		sigaction(SIGTERM, &dfl, NULL);
		sigaction(SIGPIPE, &dfl, NULL);
		sigaction(SIGHUP, &dfl, NULL);
		sigemptyset(&none);
		sigprocmask(SIG_SETMASK, &none, NULL);
		if (chdir(job->dir) != 0)
			_exit(126);
		if (dup2(devnull, 0) < 0 || dup2(devnull, 1) < 0 || dup2(errfd, 2) < 0)
			_exit(126);
		argv[0] = (char *)"gnuplot";
		argv[1] = (char *)FILE_NAME ".gp";
		argv[2] = NULL;
		execv(prog, argv);
		_exit(127);
	}
	close(devnull);
	close(errfd);
	job->pid = pid;
	return job;
}

int
tl_gp_poll(tl_gp_job *job)
{
	pid_t r;

	if (job == NULL || job->done)
		return 1;
	r = waitpid(job->pid, &job->status, WNOHANG);
	if (r == job->pid) {
		job->done = 1;
		return 1;
	}
	return 0;
}

/*
 * The first TL_GP_ERR_LINES meaningful lines of gnuplot's stderr (not blank,
 * not the caret line under an error), control characters as spaces, blanks
 * squeezed, joined by "; ".
 */
static void
first_error_lines(const char *path, char *out, size_t size)
{
	char *buf = NULL, *line, *save = NULL;
	size_t len = 0, n = 0;
	int lines = 0;

	out[0] = '\0';
	if (size < 4 || tl_file_read(path, &buf, &len, NULL) != TL_OK)
		return;
	for (line = strtok_r(buf, "\n", &save); line && lines < TL_GP_ERR_LINES;
	     line = strtok_r(NULL, "\n", &save)) {
		if (line[strspn(line, " \t\r^")] == '\0')
			continue;
		if (lines++ && n + 2 < size) {
			out[n++] = ';';
			out[n++] = ' ';
		}
		for (char *p = line + strspn(line, " \t"); *p && n + 1 < size; p++) {
			char ch = ((unsigned char)*p < 0x20 || *p == 0x7F) ? ' ' : *p;
			if (ch == ' ' && (n == 0 || out[n - 1] == ' '))
				continue;
			out[n++] = ch;
		}
		while (n > 0 && out[n - 1] == ' ')
			n--;
	}
	out[n] = '\0';
	free(buf);
}

/* Move the finished output to its destination (core/fileio.h's rules). */
static tl_status
move_output(const tl_gp_job *job, tl_error *err)
{
	return tl_file_move(job->output, job->dest, job->overwrite, err);
}

tl_status
tl_gp_finish(tl_gp_job *job, tl_error *err)
{
	tl_status st = TL_OK;
	char msg[TL_ERROR_MAX / 2];

	if (job == NULL)
		return TL_OK;
	while (!job->done) {
		pid_t r = waitpid(job->pid, &job->status, 0);
		if (r == job->pid)
			job->done = 1;
		else if (r < 0 && errno != EINTR) {
			st = tl_error_set(err, TL_ERR_UNAVAILABLE, "waiting for gnuplot: %s",
					  strerror(errno));
			job_free(job);
			return st;
		}
	}
	if (WIFSIGNALED(job->status)) {
		st = tl_error_set(err, TL_ERR_UNAVAILABLE, "gnuplot was stopped by signal %d",
				  WTERMSIG(job->status));
	} else if (WIFEXITED(job->status) && WEXITSTATUS(job->status) != 0) {
		int code = WEXITSTATUS(job->status);
		if (code == 127)
			st = tl_error_set(err, TL_ERR_UNAVAILABLE, "gnuplot could not be executed");
		else if (code == TL_GP_EXIT_NO_WINDOW && job->format == TL_GP_WINDOW)
			st = tl_error_set(err, TL_ERR_UNAVAILABLE,
					  "this gnuplot has no window terminal (qt, wxt or x11): "
					  "install the Debian package gnuplot-qt or gnuplot-x11");
		else {
			first_error_lines(job->errfile, msg, sizeof msg);
			st = tl_error_set(err, TL_ERR_UNAVAILABLE, "gnuplot failed (exit %d)%s%s",
					  code, msg[0] ? ": " : "", msg);
		}
	} else if (job->format != TL_GP_WINDOW) {
		if (!tl_file_exists(job->output)) {
			first_error_lines(job->errfile, msg, sizeof msg);
			st = tl_error_set(err, TL_ERR_UNAVAILABLE, "gnuplot wrote no figure%s%s",
					  msg[0] ? ": " : "", msg);
		} else {
			st = move_output(job, err);
		}
	}
	job_free(job);
	return st;
}

tl_status
tl_gp_render(const tl_figure *fig, const tl_gp_opts *o, const char *out_path, tl_error *err)
{
	tl_gp_job *job = tl_gp_start(fig, o, out_path, err);

	if (job == NULL)
		return err ? err->status : TL_ERR_UNAVAILABLE;
	return tl_gp_finish(job, err);
}
