/*
 * cmd_plot.c - `torsolab plot FIGURE`: the mode shapes (modes), the FRFs
 * (frf) and the rear impact (impact) as text plots on stdout or gnuplot
 * figures (PNG, SVG, PDF, animated GIF, a window, or the script and data
 * to restyle).  The figures are built by src/plot from the same core calls
 * as `modes` and `frf` (tl_analysis_run, tl_shape_point, tl_frf_eval);
 * the impact figures take their time histories, in the interface of
 * src/plot/impactfig.h, from the runs of the flexible and the rigid torso
 * (cli_impact_runs, the runs of `torsolab compare`), filled from each run's
 * channels filtered as `impact --csv` writes them (tl_metrics_filter, then
 * converted to SI), or from CSV files (--data).  The study figures (sweep)
 * read a study file of `torsolab sweep` (tl_study_file_read) and are built
 * by src/plot/sweepfig.h.
 */
#include "config.h"
#include "cli.h"
#include "../core/analysis.h"
#include "../core/frf.h"
#include "../core/impact.h"
#include "../core/metrics.h"
#include "../core/params.h"
#include "../plot/canvas.h"
#include "../plot/gnuplot.h"
#include "../plot/impactfig.h"
#include "../plot/impactrun.h"
#include "../plot/linfig.h"
#include "../plot/sweepfig.h"

#include <errno.h>
#include <getopt.h>
#include <langinfo.h>
#include <locale.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#define TEXT_DEFAULT_WIDTH 78
#define TEXT_DEFAULT_HEIGHT 22
#define TEXT_MIN_SIZE 10
#define MAX_RUNS 8

typedef enum { OUT_TEXT, OUT_FILE, OUT_WINDOW, OUT_SCRIPT_ONLY } out_kind;

typedef struct plot_opts {
	const char *figure;
	int text_mode;            /* -1: from the locale */
	int width, height;        /* text, cells (0: default) */
	const char *output;       /* -o */
	int window;
	const char *script_dir;
	int force;
	int px_w, px_h;           /* --size (0: the figure's default) */
	int animate;
	int frames;
	/* modes */
	const char *modes_arg;
	double scale;
	/* frf */
	cli_frf_opts frf;
	int phase, logx, logy;
	int log_given;             /* --log seen: the axes it names, and only those, are log */
	/* impact */
	const char *data[MAX_RUNS];
	int ndata;
	const char *labels_arg;
	const char *panels_arg;
	double frame_step;        /* s */
	/* impact without --data: the runs (as impact's -m, -s, -p, --duration, --torso) */
	const char *model, *seat, *pulse;
	double duration;          /* ms, 0: the default */
	int torso;                /* -1: not given (flexible for --animate) */
	/* sweep */
	const char *study;        /* the study file */
	const char *metric, *value, *value2;   /* value2: a map's y (a second --value) */
	int tornado, map, level_given;
	double level;                           /* --level: a map's contour */
} plot_opts;

static volatile sig_atomic_t got_interrupt;

static void
on_interrupt(int sig)
{
	(void)sig;
	got_interrupt = 1;
}

static int
parse_int(const char *opt, const char *arg, int lo, int hi, int *out)
{
	if (cli_parse_int(arg, lo, hi, out) != 0)
		return cli_usage("plot", "%s takes a whole number from %d to %d, not '%s'", opt, lo,
				 hi, arg);
	return 0;
}

static int
parse_pos(const char *opt, const char *arg, double *out)
{
	if (tl_parse_real(arg, out) != 0 || !(*out > 0))
		return cli_usage("plot", "%s takes a positive number, not '%s'", opt, arg);
	return 0;
}

static int
parse_size(const char *arg, int *w, int *h)
{
	char *x = strchr(arg, 'x');
	char wbuf[32];

	if (x == NULL || (size_t)(x - arg) >= sizeof wbuf)
		return cli_usage("plot", "--size takes WIDTHxHEIGHT in pixels, not '%s'", arg);
	memcpy(wbuf, arg, (size_t)(x - arg));
	wbuf[x - arg] = '\0';
	if (parse_int("--size width", wbuf, TL_GP_MIN_SIZE, TL_GP_MAX_SIZE, w) ||
	    parse_int("--size height", x + 1, TL_GP_MIN_SIZE, TL_GP_MAX_SIZE, h))
		return TL_EXIT_USAGE;
	return 0;
}

/* The text characters: --chars, else braille when the locale's charset is UTF-8. */
static tl_text_mode
text_mode_of(const plot_opts *o)
{
	const char *cs;

	if (o->text_mode >= 0)
		return (tl_text_mode)o->text_mode;
	setlocale(LC_CTYPE, "");
	cs = nl_langinfo(CODESET);
	return cs && (strcmp(cs, "UTF-8") == 0 || strcmp(cs, "utf8") == 0) ? TL_TEXT_BRAILLE
									    : TL_TEXT_ASCII;
}

static int
print_text(const tl_figure *fig, const plot_opts *o)
{
	int w = o->width, h = o->height;
	tl_canvas *c;
	tl_error err;
	char *buf;
	size_t size;

	if (w == 0 || h == 0) {
		struct winsize ws;
		int tw = TEXT_DEFAULT_WIDTH, th = TEXT_DEFAULT_HEIGHT;
		if (isatty(STDOUT_FILENO) && ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 &&
		    ws.ws_col >= TEXT_MIN_SIZE && ws.ws_row > TEXT_MIN_SIZE) {
			tw = ws.ws_col;
			th = ws.ws_row - 1;   /* a line for the prompt */
		}
		if (w == 0)
			w = tw;
		if (h == 0)
			h = th;
	}
	c = tl_canvas_alloc(w, h);
	size = (size_t)w * 4 + 1;
	buf = malloc(size);
	if (c == NULL || buf == NULL) {
		tl_canvas_free(c);
		free(buf);
		cli_error("out of memory");
		return TL_EXIT_SOFTWARE;
	}
	if (tl_canvas_draw(c, fig, 0, text_mode_of(o), &err) != TL_OK) {
		tl_canvas_free(c);
		free(buf);
		return cli_fail(&err);
	}
	for (int r = 0; r < h; r++) {
		tl_canvas_row(c, r, buf, size);
		puts(buf);
	}
	tl_canvas_free(c);
	free(buf);
	return TL_EXIT_OK;
}

/* Exit status of a rendering error: files that cannot be written are 73. */
static int
render_fail(const tl_error *err)
{
	if (err->status == TL_ERR_IO)
		return cli_fail_write(err);
	cli_error("%s", err->text);
	return cli_exit_status(err->status);
}

static int
output_figure(const tl_figure *fig, const plot_opts *o, const char *name)
{
	tl_gp_opts go;
	tl_error err;

	if (!o->output && !o->window && !o->script_dir)
		return print_text(fig, o);
	/* the size the figure was laid out for (the application's G uses it too) */
	tl_gp_size(fig, &go.width, &go.height);
	if (o->px_w)
		go.width = o->px_w;
	if (o->px_h)
		go.height = o->px_h;
	go.overwrite = o->force;
	if (o->output) {
		if (tl_gp_format_from_path(o->output, &go.format) != 0)
			return cli_usage("plot", "-o takes a file ending in .png, .svg, .pdf or .gif, "
					 "not '%s'", o->output);
		if (go.format == TL_GP_GIF && !o->animate)
			return cli_usage("plot", "a .gif is an animation: add --animate, or write "
					 ".png, .svg or .pdf");
		if (go.format != TL_GP_GIF && o->animate)
			return cli_usage("plot", "an animation is written as .gif (-o FILE.gif), "
					 "not '%s'", o->output);
	} else {
		go.format = o->window ? TL_GP_WINDOW : o->animate ? TL_GP_GIF : TL_GP_PNG;
	}
	if (o->script_dir) {
		char sp[TL_GP_PATH_MAX], dp[TL_GP_PATH_MAX];
		if (mkdir(o->script_dir, 0777) != 0 && errno != EEXIST) {
			cli_error("%s: cannot make the directory: %s", o->script_dir, strerror(errno));
			return TL_EXIT_CANTCREAT;
		}
		if (tl_gp_write(fig, &go, o->script_dir, name, o->force, sp, dp, sizeof sp, &err) !=
		    TL_OK)
			return render_fail(&err);
		printf("%s\n%s\n", sp, dp);
		if (!o->output && !o->window)
			return TL_EXIT_OK;
	}
	{
		struct sigaction sa, old_int, old_quit;
		tl_gp_job *job;
		tl_status st;
		/* Ctrl-C reaches gnuplot (same process group); we wait, clean up, then stop */
		memset(&sa, 0, sizeof sa);
		sa.sa_handler = on_interrupt;
		sigemptyset(&sa.sa_mask);
		got_interrupt = 0;
		sigaction(SIGINT, &sa, &old_int);
		sigaction(SIGQUIT, &sa, &old_quit);
		job = tl_gp_start(fig, &go, o->output, &err);
		st = job ? tl_gp_finish(job, &err) : err.status;
		sigaction(SIGINT, &old_int, NULL);
		sigaction(SIGQUIT, &old_quit, NULL);
		if (got_interrupt) {
			cli_error("interrupted");
			return TL_EXIT_INTERRUPTED;
		}
		if (st != TL_OK) {
			if (st == TL_ERR_UNAVAILABLE && o->window && strstr(err.text, "DISPLAY")) {
				cli_error("%s; write a file with -o FIGURE.png instead", err.text);
				return TL_EXIT_UNAVAILABLE;
			}
			return render_fail(&err);
		}
	}
	return TL_EXIT_OK;
}

/* Oscillatory mode numbers "1,3" -> damped mode indices. */
static int
select_modes(const char *arg, const tl_damped *d, int *sel, int *nsel)
{
	char names[TL_FIG_MAX_PANELS][TL_NAME_MAX];
	int n = cli_split_list(arg, names, TL_FIG_MAX_PANELS), nosc = 0;
	int osc[TL_MAX_ROOTS];

	for (int i = 0; i < d->nmodes; i++)
		if (d->mode[i].kind == TL_ROOT_OSCILLATORY)
			osc[nosc++] = i;
	if (n <= 0)
		return cli_usage("plot", "--mode takes a comma-separated list of mode numbers "
				 "(at most %d), not '%s'", TL_FIG_MAX_PANELS, arg);
	for (int k = 0; k < n; k++) {
		int v;
		if (parse_int("--mode", names[k], 1, nosc > 0 ? nosc : 1, &v))
			return TL_EXIT_USAGE;
		if (v > nosc)
			return cli_usage("plot", "this model has no oscillatory mode %d", v);
		sel[k] = osc[v - 1];
	}
	*nsel = n;
	return 0;
}

static int
plot_modes(const plot_opts *o, const tl_model *m, const tl_analysis *a)
{
	int sel[TL_FIG_MAX_PANELS], nsel = 0, rc;
	tl_figure *fig;
	tl_error err;
	int frames = o->animate ? (o->frames ? o->frames : TL_SHAPE_FRAMES) : 1;

	if (o->modes_arg && (rc = select_modes(o->modes_arg, &a->dmp, sel, &nsel)) != 0)
		return rc;
	if (tl_linfig_modes(a, m->name, o->modes_arg ? sel : NULL, nsel, o->scale, frames, &fig,
			    &err) != TL_OK)
		return cli_fail(&err);
	rc = output_figure(fig, o, o->animate ? "torsolab-modes-anim" : "torsolab-modes");
	tl_figure_free(fig);
	return rc;
}

static int
plot_frf(const plot_opts *o, const tl_model *m, const tl_analysis *a)
{
	int pts[TL_MAX_POINTS], np = 0, rc, ht, hr;
	tl_linfig_frf_opts fo;
	tl_targets t, r;
	tl_figure *fig;
	tl_error err;

	if (o->animate)
		return cli_usage("plot", "--animate applies to modes and impact, not frf");
	if ((rc = cli_frf_points("plot", &o->frf, m, &a->lin, pts, &np)) != 0)
		return rc;
	cli_load_comparisons(m, &t, &ht, &r, &hr);
	fo.exc = o->frf.exc;
	fo.grid = o->frf.grid;
	fo.points = pts;
	fo.npoints = np;
	fo.phase = o->phase;
	/* as the application draws it: log frequency unless --log says otherwise */
	fo.logx = o->log_given ? o->logx : 1;
	fo.logy = o->logy;
	fo.targets = ht ? &t : NULL;
	if (tl_linfig_frf(a, m->name, &fo, &fig, &err) != TL_OK)
		return cli_fail(&err);
	rc = output_figure(fig, o, "torsolab-frf");
	tl_figure_free(fig);
	return rc;
}

static const char *
torso_label(int torso)
{
	return torso == TL_TORSO_RIGID ? "rigid torso" : "flexible torso";
}

static int
plot_impact(const plot_opts *o)
{
	tl_history_data d[MAX_RUNS];
	tl_history runs[MAX_RUNS];
	tl_stick_run sticks[MAX_RUNS];
	char labels[MAX_RUNS][TL_NAME_MAX];
	tl_hist_channel panels[TL_FIG_MAX_PANELS];
	int nlabels = 0, npanels = 0, rc = TL_EXIT_OK;
	char title[TL_FIG_TEXT_MAX];
	tl_figure *fig = NULL;
	tl_error err;

	tl_run_history sim[2];
	tl_impact *w[2] = { NULL, NULL };
	int nruns = o->ndata;

	memset(sim, 0, sizeof sim);
	if (o->labels_arg) {
		nlabels = cli_split_list(o->labels_arg, labels, MAX_RUNS);
		if (nlabels != o->ndata)
			return cli_usage("plot", "--labels takes one name per --data file (%d), "
					 "comma-separated", o->ndata);
	}
	if (o->panels_arg) {
		char names[TL_FIG_MAX_PANELS][TL_NAME_MAX];
		npanels = cli_split_list(o->panels_arg, names, TL_FIG_MAX_PANELS);
		if (npanels <= 0)
			return cli_usage("plot", "--panels takes a comma-separated list such as "
					 "14a,15b, not '%s'", o->panels_arg);
		for (int k = 0; k < npanels; k++) {
			int c = tl_hist_channel_find(names[k]);
			if (c < 0)
				return cli_usage("plot", "--panels: no panel '%s' (14a 14b 14c 15a 15b "
						 "15c, or a channel name)", names[k]);
			panels[k] = (tl_hist_channel)c;
		}
	}
	memset(d, 0, sizeof d);
	if (o->ndata == 0) {
		/* the runs themselves: flexible and rigid, or the one torso animated */
		int torso[2] = { TL_TORSO_FLEXIBLE, TL_TORSO_RIGID };
		char pulse[TL_TITLE_MAX];
		if (o->animate)
			torso[0] = o->torso >= 0 ? o->torso : TL_TORSO_FLEXIBLE;
		nruns = o->animate ? 1 : 2;
		rc = cli_impact_runs("plot", o->model, o->seat, o->pulse,
				     o->duration > 0 ? o->duration : CLI_DURATION_DEFAULT, torso, nruns,
				     w, pulse, sizeof pulse);
		for (int k = 0; k < nruns && rc == 0; k++) {
			if (tl_run_history_fill(&sim[k], w[k], torso_label(torso[k]), &err) != TL_OK)
				rc = cli_fail(&err);
			runs[k] = sim[k].h;
			sticks[k] = sim[k].stick;
		}
		if (rc != 0)
			goto done;
		snprintf(title, sizeof title, "Rear impact: %s; %.*s",
			 o->animate ? torso_label(torso[0]) : "flexible vs rigid torso",
			 TL_FIG_TEXT_MAX / 2, pulse);
	} else {
		for (int k = 0; k < o->ndata; k++) {
			if (tl_history_read_csv(o->data[k], nlabels ? labels[k] : NULL, &d[k], &err) !=
			    TL_OK) {
				rc = cli_fail(&err);
				goto done;
			}
			runs[k] = d[k].h;
			sticks[k] = d[k].stick;
		}
		snprintf(title, sizeof title, "Rear impact:");
		for (int k = 0; k < o->ndata; k++) {
			size_t used = strlen(title);
			snprintf(title + used, sizeof title - used, "%s %.60s", k ? " vs" : "",
				 d[k].label);
		}
	}
	if (o->animate) {
		for (int k = 0; k < nruns; k++)
			if (sticks[k].nframes == 0) {
				if (o->ndata)
					cli_error("%s: no body_NAME_x_m / body_NAME_z_m columns for the "
						  "stick figure", o->data[k]);
				else
					cli_error("the impact run has no stick-figure channels");
				rc = o->ndata ? TL_EXIT_DATAERR : TL_EXIT_SOFTWARE;
				goto done;
			}
		if (tl_impact_stick_figure(sticks, nruns, o->frame_step, title, &fig, &err) !=
		    TL_OK) {
			rc = cli_fail(&err);
			goto done;
		}
		fig->px_width = nruns * 450 > 500 ? nruns * 450 : 500;
		fig->px_height = 560;
		rc = output_figure(fig, o, "torsolab-impact-anim");
	} else {
		if (tl_impact_figure(runs, nruns, npanels ? panels : NULL, npanels, title, &fig,
				     &err) != TL_OK) {
			rc = cli_fail(&err);
			goto done;
		}
		rc = output_figure(fig, o, "torsolab-impact");
	}
done:
	tl_figure_free(fig);
	for (int k = 0; k < o->ndata; k++)
		tl_history_data_done(&d[k]);
	for (int k = 0; k < 2; k++) {
		tl_run_history_done(&sim[k]);
		tl_impact_free(w[k]);
	}
	return rc;
}

#define SWEEP_TORNADO_BOOT 1000   /* bootstrap resamples, as sweep --analyse */

static int
plot_sweep(const plot_opts *o)
{
	tl_study_file f;
	tl_sweep_table t;
	tl_figure *fig = NULL;
	tl_error err;
	tl_status st;
	int rc;

	if (tl_study_file_read(o->study, &f, &err) != TL_OK)
		return cli_fail(&err);
	st = tl_sweep_table_read(&f, &t, &err);
	tl_study_file_done(&f);
	if (st != TL_OK) {
		cli_error("%s", err.text);
		return st == TL_ERR_NOMEM ? TL_EXIT_SOFTWARE : TL_EXIT_DATAERR;
	}
	if (o->map)
		st = tl_sweepfig_map(&t, o->metric, o->value, o->value2,
				     o->level_given ? o->level : NAN, NULL, &fig, &err);
	else if (o->tornado)
		st = tl_sweepfig_tornado(&t, o->metric, SWEEP_TORNADO_BOOT, 1, NULL, &fig, NULL,
					 &err);
	else
		st = tl_sweepfig_scatter(&t, o->metric, o->value, NULL, &fig, &err);
	tl_sweep_table_done(&t);
	if (st != TL_OK) {
		cli_error("%s: %s", o->study, err.text);
		return st == TL_ERR_NOMEM ? TL_EXIT_SOFTWARE : TL_EXIT_DATAERR;
	}
	if (fig->px_width == 0) {
		fig->px_width = 900;
		fig->px_height = o->tornado ? 120 + 70 * fig->panel[0].nseries / 2 + 200
				 : o->map ? 720 : 640;
	}
	rc = output_figure(fig, o, o->map ? "torsolab-sweep-map"
				   : o->tornado ? "torsolab-sweep-tornado" : "torsolab-sweep");
	tl_figure_free(fig);
	return rc;
}

/*
 * Long on purpose: one getopt case per option of the four figures, then the
 * checks across options and the dispatch to each figure.
 */
int
cmd_plot(int argc, char **argv)
{
	enum {
		OPT_TEXT = 0x2101, OPT_ASCII, OPT_CHARS, OPT_WIDTH, OPT_HEIGHT, OPT_WINDOW,
		OPT_SCRIPT, OPT_FORCE, OPT_SIZE, OPT_ANIMATE, OPT_FRAMES, OPT_MODE, OPT_SCALE,
		OPT_PHASE, OPT_LOG, OPT_DATA,
		OPT_LABELS, OPT_PANELS, OPT_FRAME_STEP, OPT_DURATION, OPT_TORSO,
		OPT_METRIC, OPT_VALUE, OPT_TORNADO, OPT_MAP, OPT_LEVEL
	};
	static const struct option longopts[] = {
		CLI_MODEL_LONGOPTS,
		CLI_FRF_LONGOPTS,
		{ "text", no_argument, NULL, OPT_TEXT },
		{ "ascii", no_argument, NULL, OPT_ASCII },
		{ "chars", required_argument, NULL, OPT_CHARS },
		{ "width", required_argument, NULL, OPT_WIDTH },
		{ "height", required_argument, NULL, OPT_HEIGHT },
		{ "output", required_argument, NULL, 'o' },
		{ "window", no_argument, NULL, OPT_WINDOW },
		{ "script", required_argument, NULL, OPT_SCRIPT },
		{ "force", no_argument, NULL, OPT_FORCE },
		{ "size", required_argument, NULL, OPT_SIZE },
		{ "animate", no_argument, NULL, OPT_ANIMATE },
		{ "frames", required_argument, NULL, OPT_FRAMES },
		{ "mode", required_argument, NULL, OPT_MODE },
		{ "scale", required_argument, NULL, OPT_SCALE },
		{ "phase", no_argument, NULL, OPT_PHASE },
		{ "log", required_argument, NULL, OPT_LOG },
		{ "data", required_argument, NULL, OPT_DATA },
		{ "labels", required_argument, NULL, OPT_LABELS },
		{ "panels", required_argument, NULL, OPT_PANELS },
		{ "frame-step", required_argument, NULL, OPT_FRAME_STEP },
		{ "seat", required_argument, NULL, 's' },
		{ "pulse", required_argument, NULL, 'p' },
		{ "duration", required_argument, NULL, OPT_DURATION },
		{ "torso", required_argument, NULL, OPT_TORSO },
		{ "metric", required_argument, NULL, OPT_METRIC },
		{ "value", required_argument, NULL, OPT_VALUE },
		{ "tornado", no_argument, NULL, OPT_TORNADO },
		{ "map", no_argument, NULL, OPT_MAP },
		{ "level", required_argument, NULL, OPT_LEVEL },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 }
	};
	cli_model_opts mo = CLI_MODEL_OPTS_INIT;
	plot_opts o;
	int c, rc, text_given = 0;
	double ms;

	memset(&o, 0, sizeof o);
	o.text_mode = -1;
	o.scale = TL_SHAPE_DEFAULT_SCALE;
	o.frf = (cli_frf_opts)CLI_FRF_OPTS_INIT;
	o.frame_step = TL_STICK_DEFAULT_DT;
	o.torso = -1;
	optind = 1;
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":m:o:s:p:h", longopts, NULL)) != -1) {
		int r = cli_model_option("plot", c, optarg, &mo);
		if (r == 0)
			r = cli_frf_option("plot", c, optarg, &o.frf);
		if (r < 0)
			return TL_EXIT_USAGE;
		if (r > 0)
			continue;
		switch (c) {
		case OPT_TEXT: text_given = 1; break;
		case OPT_ASCII: text_given = 1; o.text_mode = TL_TEXT_ASCII; break;
		case OPT_CHARS:
			text_given = 1;
			if (strcmp(optarg, "braille") == 0)
				o.text_mode = TL_TEXT_BRAILLE;
			else if (strcmp(optarg, "block") == 0)
				o.text_mode = TL_TEXT_BLOCK;
			else if (strcmp(optarg, "ascii") == 0)
				o.text_mode = TL_TEXT_ASCII;
			else
				return cli_usage("plot", "--chars takes braille, block or ascii, not '%s'",
						 optarg);
			break;
		case OPT_WIDTH:
			if (parse_int("--width", optarg, TEXT_MIN_SIZE, TL_CANVAS_MAX, &o.width))
				return TL_EXIT_USAGE;
			break;
		case OPT_HEIGHT:
			if (parse_int("--height", optarg, TEXT_MIN_SIZE, TL_CANVAS_MAX, &o.height))
				return TL_EXIT_USAGE;
			break;
		case 'o': o.output = optarg; break;
		case OPT_WINDOW: o.window = 1; break;
		case OPT_SCRIPT: o.script_dir = optarg; break;
		case OPT_FORCE: o.force = 1; break;
		case OPT_SIZE:
			if (parse_size(optarg, &o.px_w, &o.px_h))
				return TL_EXIT_USAGE;
			break;
		case OPT_ANIMATE: o.animate = 1; break;
		case OPT_FRAMES:
			if (parse_int("--frames", optarg, 2, 720, &o.frames))
				return TL_EXIT_USAGE;
			break;
		case OPT_MODE: o.modes_arg = optarg; break;
		case OPT_SCALE:
			if (parse_pos("--scale", optarg, &o.scale))
				return TL_EXIT_USAGE;
			break;
		case OPT_PHASE: o.phase = 1; break;
		case OPT_LOG:
			o.log_given = 1;
			o.logx = o.logy = 0;
			if (strcmp(optarg, "x") == 0)
				o.logx = 1;
			else if (strcmp(optarg, "y") == 0)
				o.logy = 1;
			else if (strcmp(optarg, "xy") == 0)
				o.logx = o.logy = 1;
			else if (strcmp(optarg, "none") != 0)
				return cli_usage("plot", "--log takes x, y, xy or none, not '%s'", optarg);
			break;
		case OPT_DATA:
			if (o.ndata == MAX_RUNS)
				return cli_usage("plot", "at most %d --data files", MAX_RUNS);
			o.data[o.ndata++] = optarg;
			break;
		case OPT_LABELS: o.labels_arg = optarg; break;
		case OPT_PANELS: o.panels_arg = optarg; break;
		case OPT_FRAME_STEP:
			if (tl_parse_real(optarg, &ms) != 0 || !(ms >= 0))
				return cli_usage("plot", "--frame-step takes milliseconds >= 0, not '%s'",
						 optarg);
			o.frame_step = ms * 1e-3;
			break;
		case 's': o.seat = optarg; break;
		case 'p': o.pulse = optarg; break;
		case OPT_DURATION:
			if (tl_parse_real(optarg, &o.duration) != 0 ||
			    !(o.duration >= CLI_DURATION_MIN && o.duration <= CLI_DURATION_MAX))
				return cli_usage("plot", "--duration takes a number from %g to %g, not "
						 "'%s'", CLI_DURATION_MIN, CLI_DURATION_MAX, optarg);
			break;
		case OPT_TORSO:
			if ((o.torso = cli_parse_torso(optarg)) < 0)
				return cli_usage("plot", "--torso takes 'flexible' or 'rigid', not '%s'",
						 optarg);
			break;
		case OPT_METRIC: o.metric = optarg; break;
		case OPT_VALUE:
			if (o.value2)
				return cli_usage("plot", "--value at most twice (a map's x and y)");
			if (o.value)
				o.value2 = optarg;
			else
				o.value = optarg;
			break;
		case OPT_TORNADO: o.tornado = 1; break;
		case OPT_MAP: o.map = 1; break;
		case OPT_LEVEL:
			if (tl_parse_real(optarg, &o.level) != 0 || !isfinite(o.level))
				return cli_usage("plot", "--level takes a number, not '%s'", optarg);
			o.level_given = 1;
			break;
		default: return cli_bad_option("plot", c, argv);
		}
	}
	if (optind >= argc)
		return cli_usage("plot", "which figure? modes, frf, impact or sweep FILE");
	o.figure = argv[optind++];
	if (strcmp(o.figure, "sweep") == 0) {
		if (optind >= argc)
			return cli_usage("plot", "sweep takes the study file: plot sweep FILE");
		o.study = argv[optind++];
	}
	if (optind < argc)
		return cli_usage("plot", "unexpected argument '%s'", argv[optind]);
	if (text_given && (o.output || o.window || o.script_dir))
		return cli_usage("plot", "--text/--ascii/--chars print on stdout; they do not mix "
				 "with -o, --window or --script");
	if (o.output && o.window)
		return cli_usage("plot", "choose one of -o FILE and --window");
	if (o.animate && !o.output && !o.window && !o.script_dir)
		return cli_usage("plot", "--animate needs -o FILE.gif, --window or --script DIR");
	if (o.force && !o.script_dir && !o.output)
		return cli_usage("plot", "--force applies to -o and --script");
	if ((o.width || o.height) && (o.output || o.window || o.script_dir))
		return cli_usage("plot", "--width/--height size text plots; use --size WxH for "
				 "gnuplot figures");
	if ((rc = cli_frf_check_grid("plot", &o.frf, 0)) != 0)
		return rc;

	if (o.study == NULL && (o.metric || o.value || o.tornado || o.map || o.level_given))
		return cli_usage("plot", "--metric, --value, --tornado, --map and --level apply to "
				 "sweep");
	if (o.study) {
		if (mo.model || mo.gravity >= 0 || mo.lock || mo.unlock || o.seat || o.pulse ||
		    o.duration > 0 || o.torso >= 0 || o.ndata || o.labels_arg || o.panels_arg ||
		    o.animate || o.modes_arg || o.phase || o.log_given)
			return cli_usage("plot", "sweep draws a study file: only --metric, --value, "
					 "--tornado, --map, --level and the output options apply");
		if (o.tornado && o.map)
			return cli_usage("plot", "choose one of --tornado and --map");
		if (o.value2 && !o.map)
			return cli_usage("plot", "a second --value is a map's y: it needs --map");
		if (o.level_given && !o.map)
			return cli_usage("plot", "--level draws a map's contour: it needs --map");
		if (o.tornado && o.value)
			return cli_usage("plot", "--tornado draws every value's index: --value does "
					 "not apply");
		return plot_sweep(&o);
	}
	if (strcmp(o.figure, "impact") == 0) {
		if (mo.gravity >= 0 || mo.lock || mo.unlock)
			return cli_usage("plot", "impact runs as torsolab impact does: --gravity, "
					 "--lock and --unlock do not apply");
		if (o.ndata && (mo.model || o.seat || o.pulse || o.duration > 0 || o.torso >= 0))
			return cli_usage("plot", "impact plots the runs given with --data: -m, -s, -p, "
					 "--duration and --torso apply when it runs them itself");
		if (!o.ndata && o.labels_arg)
			return cli_usage("plot", "--labels names the --data files");
		if (o.torso >= 0 && !o.animate)
			return cli_usage("plot", "--torso chooses the run --animate shows; the figures "
					 "show both torsos");
		o.model = mo.model;
		return plot_impact(&o);
	}
	if (o.ndata || o.labels_arg || o.panels_arg)
		return cli_usage("plot", "--data, --labels and --panels apply to impact");
	if (o.seat || o.pulse || o.duration > 0 || o.torso >= 0)
		return cli_usage("plot", "-s, -p, --duration and --torso apply to impact");
	if (strcmp(o.figure, "modes") == 0 || strcmp(o.figure, "frf") == 0) {
		static tl_analysis a;
		tl_model m;
		tl_gravity_mode grav;
		tl_error err;
		if (strcmp(o.figure, "frf") == 0 && (rc = cli_frf_check_grid("plot", &o.frf, 1)) != 0)
			return rc;
		rc = cli_load_model("plot", &mo, &m, &grav);
		if (rc != 0)
			return rc;
		if (tl_analysis_run(&m, grav, &a, &err) != TL_OK)
			return cli_fail(&err);
		return o.figure[0] == 'm' ? plot_modes(&o, &m, &a) : plot_frf(&o, &m, &a);
	}
	return cli_usage("plot", "no figure '%s' (modes, frf, impact or sweep FILE)", o.figure);
}
