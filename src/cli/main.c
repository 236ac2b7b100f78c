/*
 * main.c - `torsolab [SUBCOMMAND] [OPTIONS]`: the command table, --help,
 * --version and `help`.  With no subcommand on a terminal torsolab opens
 * the interactive application; otherwise it prints the default model's modes.
 */
#include "config.h"
#include "cli.h"
#include "../core/suggest.h"
#include "../tui/tui.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

const cli_command cli_commands[] = {
	{ "modes", cmd_modes,
	  "modes [-m FILE] [--csv] [--gravity-stiffness on|off] [--lock J,...] [--unlock J,...] [--sens] "
	  "[--shapes]",
	  "undamped and damped modes of the seated chain, beside the experiment",
	  "  -m, --model FILE     model file or shipped model name (default: seated-torso)\n"
	  "      --csv            one CSV row per oscillatory mode (header first)\n"
	  "      --gravity-stiffness on|off\n"
	  "                       on: the full Hessian, springs + gravity's geometric\n"
	  "                       stiffness; off: the paper's eq. 1 (cos psi = 1);\n"
	  "                       default: the model's gravity_stiffness key\n"
	  "      --lock J,...     lock these joints (remove their degree of freedom)\n"
	  "      --unlock J,...   unlock these joints\n"
	  "      --sens           sensitivities df/dk, df/dc, df/dm, df/dJ of each mode\n"
	  "      --shapes         print the mode shapes (joint rotations, point motion)\n" },
	{ "frf", cmd_frf,
	  "frf [-m FILE] [--csv] [--excitation z|x] [--from F] [--to F] [--step DF] [--points P,...] "
	  "[--gravity-stiffness on|off] [--lock J,...] [--unlock J,...]",
	  "apparent mass and transmissibilities for platform excitation",
	  "  -m, --model FILE     model file or shipped model name\n"
	  "      --csv            one CSV row per frequency (header first)\n"
	  "      --excitation z|x vertical (default, Kitazaki's test) or fore-aft platform motion\n"
	  "      --from F         first frequency, Hz (default 0.5)\n"
	  "      --to F           last frequency, Hz (default 35)\n"
	  "      --step DF        frequency step, Hz (default 0.05)\n"
	  "      --points P,...   joints or segment names (their CG) to report\n"
	  "                       (default: every joint above the base and the top segment's CG)\n"
	  "      --gravity-stiffness on|off, --lock J,..., --unlock J,...  as for modes\n"
	  "  A model with a growing root (a buckled posture) has no steady-state response:\n"
	  "  frf names the root and exits 1.\n" },
	{ "lesson", cmd_lesson,
	  "lesson [N|NAME [--solutions | --eval EXPR [--after K]]] | --check [LESSON...] | --functions",
	  "list the lessons, show one with its numbers filled in, or check them all",
	  "      (no argument)    list the lessons (number, name, title)\n"
	  "      N|NAME           print lesson N (or by name, or a file path) with every\n"
	  "                       number computed from its model, and its tasks\n"
	  "      --print          the same (the default)\n"
	  "      --solutions      also apply each task's reference solution and show the result\n"
	  "      --check          walk every lesson (or the named ones) through its reference\n"
	  "                       solutions; exit 1 with one line per failed check\n"
	  "      --eval EXPR      print the value of an expression in the lesson's model\n"
	  "      --after K        ... after the reference solutions of tasks 1 to K\n"
	  "      --functions      list the quantities a lesson can use (torsolab-lessons(7))\n" },
	{ "plot", cmd_plot,
	  "plot modes|frf|impact|sweep FILE [--text|--ascii|-o FILE.png|svg|pdf|gif|--window|"
	  "--script DIR] ...",
	  "mode shapes, FRFs, the rear impact or a study as a text plot or a gnuplot figure",
	  "  FIGURE               modes (the mode shapes, as the paper's Figures 4-5),\n"
	  "                       frf (apparent mass, transmissibilities), impact (Figures 14-15),\n"
	  "                       sweep FILE (a study file of torsolab sweep)\n"
	  "      --text           text plot on stdout (the default; braille if the locale is UTF-8)\n"
	  "      --ascii          text plot on stdout in ASCII only\n"
	  "      --chars C        text characters: braille, block or ascii\n"
	  "      --width N, --height N  text plot size (default: the terminal, else 78x22)\n"
	  "  -o, --output FILE    write FILE.png, .svg or .pdf (.gif with --animate) with gnuplot\n"
	  "                       (an existing FILE only with --force)\n"
	  "      --window         show the figure in a gnuplot window (needs DISPLAY)\n"
	  "      --script DIR     write the gnuplot script and data into DIR and print their paths\n"
	  "                       (rendered too with -o or --window)\n"
	  "      --force          let -o and --script replace existing files\n"
	  "      --size WxH       gnuplot figure size in pixels (default: the figure's own,\n"
	  "                       frf 900x900, modes 300 px a mode)\n"
	  "      --animate        modes: the shapes oscillating; impact: the stick figure\n"
	  "      --frames N       frames per cycle of a mode animation (default 24)\n"
	  "  modes:  --mode N,... oscillatory modes to draw (numbers of 'modes --csv'; default all)\n"
	  "          --scale F    largest displacement drawn, fraction of the chain length (0.15)\n"
	  "  frf:    --excitation z|x, --from F, --to F, --step DF, --points P,...  as for frf\n"
	  "          --phase      phase panels beside the magnitudes\n"
	  "          --log x|y|xy|none  logarithmic axes (default x: the frequency)\n"
	  "  impact: runs the flexible and the rigid torso, as compare (--animate: one)\n"
	  "          -m MODEL, -s SEAT, -p PULSE, --duration MS  as for impact\n"
	  "          --torso T    the run --animate shows: flexible (default) or rigid\n"
	  "          --data FILE  instead, a run's time histories as CSV (repeat: flexible,\n"
	  "                       then rigid), as impact --csv writes them\n"
	  "          --labels A,B names of the --data runs (default: the file names)\n"
	  "          --panels P,...  14a 14b 14c 15a 15b 15c (default: all six)\n"
	  "          --frame-step MS  time between stick-figure frames (default 5 ms)\n"
	  "  sweep:  --metric NAME  the metric (default t1_ax_sled_peak; or a column's name)\n"
	  "          --value NAME   the varied value on the x axis (default: the first); with\n"
	  "                       --map give it twice: x, then y (default: the first two)\n"
	  "          --tornado    the total Sobol indices of the metric (a Saltelli study)\n"
	  "          --map        the metric over two varied values: a grid study's map (text:\n"
	  "                       a digit 0-9 per cell, the key below), other designs' runs\n"
	  "                       as points coloured by the metric; an optimum marked\n"
	  "          --level V    the map's contour at V (default: the paper's figure where the\n"
	  "                       metric has one, such as the C1-T1 maxima)\n"
	  "  -m, --model FILE, --gravity-stiffness on|off, --lock J,..., --unlock J,...  as for modes\n"
	  "  (environment: TORSOLAB_GNUPLOT names the gnuplot program; default gnuplot in PATH)\n" },
	{ "keys", cmd_keys, "keys [--man]",
	  "the keys of the interactive application (from its key table)",
	  "      --man            the KEYS section of torsolab(1), in troff\n" },
	{ "identify", cmd_identify,
	  "identify [-m MODEL] [-t TARGETS] [--free J,...] [--fix J,...] [-o OUT] [--force] "
	  "[--keep-best] [--starts N] [--seed S] [--tol-f PCT] [--tol-zeta Z] [--max-iter N] "
	  "[--reference FILE] [-v] [--front[=N] [--front-csv FILE|-] [--front-plot FILE]] "
	  "[--geometry[=PRIORS] [--slow-mode F[:TOL]]] "
	  "[--gravity-stiffness on|off] [--lock J,...] [--unlock J,...]",
	  "fit joint stiffness and damping to measured modes (Levenberg-Marquardt)",
	  "  -m, --model FILE     model file or shipped model name (default: seated-torso)\n"
	  "  -t, --targets FILE   modal targets (default: the model's targets file)\n"
	  "      --free J,...     joints whose k and c are fitted (default: the targets'\n"
	  "                       'identifies' list, else every unlocked joint)\n"
	  "      --fix J,...      keep these joints at the model's values\n"
	  "  -o, --output FILE    write the identified model (atomically; only on success)\n"
	  "      --force          allow -o to replace an existing file, even the input\n"
	  "      --keep-best      with -o, write the best fit even when the targets cannot be\n"
	  "                       reached (the exit status is still 1)\n"
	  "      --starts N       number of starts (default 32; start 0 = the model's values)\n"
	  "      --seed S         seed of the other starts (default 1998)\n"
	  "      --tol-f PCT      frequency tolerance, percent (default 0.5)\n"
	  "      --tol-zeta Z     damping-ratio tolerance (default 0.005)\n"
	  "      --max-iter N     iterations per start (default 200)\n"
	  "  -v, --verbose        every start's first and last parameters and errors\n"
	  "      --reference FILE a published model's modes shown beside (default: the\n"
	  "                       model's reference when fitting its own targets)\n"
	  "      --front[=N]      the Pareto front of the frequency and damping-ratio\n"
	  "                       errors: the fit under N weightings (default 13, 8 starts\n"
	  "                       each unless --starts), the non-dominated points\n"
	  "      --front-csv FILE the front as CSV (- for standard output)\n"
	  "      --front-plot FILE the front drawn by gnuplot (.png .svg .pdf)\n"
	  "      --geometry[=PRIORS]  fit the joints and the geometric values the priors\n"
	  "                       file frees (default: seated-torso-priors), each held\n"
	  "                       near its estimate by a Gaussian prior (MAP, GSL)\n"
	  "      --slow-mode F[:TOL]  with --geometry, a fifth target: the lowest mode\n"
	  "                       under the band at F Hz, +- TOL (default F/4)\n"
	  "      --gravity-stiffness on|off, --lock J,..., --unlock J,...  as for modes\n" },
	{ "pulse", cmd_pulse,
	  "pulse [-p PULSE] [--csv] [--rate HZ] | pulse --list",
	  "a sled pulse's delta-V, peak, duration, rise slope and samples",
	  "  -p, --pulse PULSE    pulse file (INI or CSV) or shipped pulse name\n"
	  "                       (default: euroncap-medium, the paper's 16 km/h pulse)\n"
	  "      --csv            the samples as CSV: time_s,accel_m_s2,accel_g,velocity_m_s\n"
	  "      --rate HZ        sampling rate of the samples (default 1000)\n"
	  "      --list           list the pulse shapes and the shipped pulses\n" },
	{ "impact", cmd_impact,
	  "impact [-m MODEL] [-s SEAT] [-p PULSE] [--torso flexible|rigid] [--csv FILE [--force]] "
	  "[--raw] "
	  "[--metrics] [--rate HZ] [--duration MS] [--tol TOL]",
	  "the seat-coupled rear impact: settle, run the pulse, report the whiplash figures",
	  "  -m, --model FILE     model file or shipped model name (default: seated-torso)\n"
	  "  -s, --seat SEAT      seat file or shipped seat name (default: paper-seat)\n"
	  "  -p, --pulse PULSE    pulse file (INI or CSV) or shipped pulse (default: euroncap-medium)\n"
	  "      --torso T        flexible (every joint free, default) or rigid (joints below T1\n"
	  "                       locked, T1 and C0 free)\n"
	  "      --csv FILE       write the time histories (header: channel_unit; - for stdout),\n"
	  "                       each channel filtered with its CFC class; written atomically\n"
	  "      --force          let --csv replace an existing file\n"
	  "      --raw            no filters: unfiltered channels in --csv, and only the\n"
	  "                       metrics of unfiltered channels (any --rate will do)\n"
	  "      --metrics        the metrics alone, as CSV: metric,unit,value,at_run_end\n"
	  "      --rate HZ        output samples per second (default 10000; CFC 600 needs 6000)\n"
	  "      --duration MS    simulated time after pulse onset (default 300)\n"
	  "      --tol TOL        integrator tolerance (default 1e-5)\n" },
	{ "compare", cmd_compare,
	  "compare [-m MODEL] [-s SEAT] [-p PULSE] [--csv] [--sensitivity[=RANGES]] [--rate HZ] "
	  "[--duration MS] [--tol TOL]",
	  "flexible vs rigid torso in the rear impact, beside the paper's figures",
	  "  -m, --model FILE, -s, --seat SEAT, -p, --pulse PULSE  as for impact\n"
	  "      --csv            one CSV row per metric: metric,unit,flexible,rigid,\n"
	  "                       rigid_vs_flexible_percent,paper,flexible_at_run_end,\n"
	  "                       rigid_at_run_end\n"
	  "      --sensitivity[=RANGES]  the comparison with each uncertain parameter at the\n"
	  "                       two ends of its documented range (ranges file, default\n"
	  "                       paper-seat), one row each; with --csv: parameter,value,unit,\n"
	  "                       t1_peak_percent,t1_slope_percent,c1_t1_flexible_mm,\n"
	  "                       c1_t1_rigid_mm,c1_t1_velocity_percent,pattern_flexible,\n"
	  "                       pattern_rigid,failure,source\n"
	  "      --rate HZ, --duration MS, --tol TOL  as for impact\n" },
	{ "sweep", cmd_sweep,
	  "sweep [-m MODEL] [-s SEAT] [-p PULSE] [--torso flexible|rigid|both] "
	  "[--design grid|lhs|sobol|saltelli] [--vary NAME[=LOW:HIGH[:N]][:log]]... [--ranges[=FILE]] "
	  "[--levels N] [-n N] [--seed S] [--base sobol|random] [-j N] [--shard K/N] "
	  "[-o FILE [--force] | --resume FILE] [--rate HZ] [--duration MS] [--tol TOL] | "
	  "sweep --merge FILE... [-o FILE [--force]] | "
	  "sweep --analyse FILE [--bootstrap B] [--seed S] [--level P] | "
	  "sweep --analyse FILE --criterion 'NAME<=V'|'NAME>=V'|'NAME=TEXT'... [--level P] | "
	  "sweep --accept FILE [--abc-points P] [--abc-mm M] [--bins N] | "
	  "sweep --optimise[=METRIC] [--constraint 'NAME<=V'|'NAME>=V']... [--budget N] "
	  "[--step F] [--xtol F] [--near F] [--starts N] [--vary NAME[=LOW:HIGH]]... [--ranges[=FILE]] "
	  "[-o FILE [--force]]",
	  "a study of the rear impact over seat, model and pulse values, on every core",
	  "  -m MODEL, -s SEAT, -p PULSE  as for impact\n"
	  "      --torso T        flexible (default), rigid, or both (each row runs both)\n"
	  "      --design D       grid (default: every combination of the levels), lhs (Latin\n"
	  "                       hypercube), sobol (GSL's Sobol sequence), saltelli (the\n"
	  "                       design of Sobol indices: n (k + 2) runs for k values)\n"
	  "      --vary NAME[=LOW:HIGH[:N]]  vary NAME: a range of the ranges file, or a\n"
	  "                       parameter's name (T6.stiffness, head.mass,\n"
	  "                       seat.backrest.mass, seat.upper.support, pulse.delta_v;\n"
	  "                       or FILE:SECTION.KEY: seat:zone/upper.support,\n"
	  "                       model:segment/head.stiffness; torsolab-model(5)), in the\n"
	  "                       file's unit; LOW:HIGH default to its documented range;\n"
	  "                       N levels on a grid (default --levels)\n"
	  "                       a last :log samples it log-uniform (NAME=log: its range)\n"
	  "      --ranges[=FILE]  vary every range of a ranges file (default paper-seat); the\n"
	  "                       file where --vary looks up names\n"
	  "      --levels N       grid levels of a --vary without :N (default 5)\n"
	  "  -n, --runs N         points (lhs, sobol) or base rows (saltelli); default 64\n"
	  "      --seed S         seed of lhs and of a random Saltelli base (default 1);\n"
	  "                       of the bootstrap with --analyse\n"
	  "      --base B         Saltelli's A and B: sobol (default, at most 20 values) or random\n"
	  "  -j, --jobs N         worker processes (default: the online cores); the file is the\n"
	  "                       same for any N\n"
	  "      --shard K/N      only the runs whose number is K modulo N (0 <= K < N)\n"
	  "  -o, --output FILE    write the CSV there (atomically; - or none: stdout)\n"
	  "      --force          let -o replace an existing file\n"
	  "      --resume FILE    complete an interrupted study file (same options), keeping\n"
	  "                       its rows\n"
	  "      --merge FILE...  join shards into the one-process file (every run exactly once)\n"
	  "      --analyse FILE   sensitivities per metric: first-order and total Sobol indices\n"
	  "                       with bootstrap intervals (saltelli), else standardised\n"
	  "                       regression coefficients; CSV\n"
	  "      --bootstrap B    bootstrap resamples (default 1000); --level P their level (0.95)\n"
	  "      --criterion C    with --analyse: the share of the runs that ended ok meeting\n"
	  "                       every C (NAME<=V, NAME>=V on a value or metric column,\n"
	  "                       NAME=TEXT on a rotation pattern or Nkm case), its Wilson\n"
	  "                       interval at --level, and those runs; CSV\n"
	  "      --accept FILE    rejection ABC over a --torso both study: the share of runs\n"
	  "                       as the paper (the goal: both rotation patterns, T1 peak and\n"
	  "                       slope within --abc-points P (10) points, C1-T1 within\n"
	  "                       --abc-mm M (15) mm), each value's accepted distribution\n"
	  "                       beside its range, --bins N (10) histograms, the closest runs\n"
	  "      --optimise[=METRIC]  minimise METRIC (default nic_max; a metric or a column\n"
	  "                       such as rigid.nic_max) over the --vary/--ranges values in\n"
	  "                       their ranges from the files' values, by Nelder-Mead (GSL),\n"
	  "                       one run after another; reports the optimum, the constraints\n"
	  "                       and each value moved by --near; -o: the CSV of every run\n"
	  "      --constraint C   NAME<=V or NAME>=V on another metric (repeat; exterior\n"
	  "                       penalty, the answer the best run that meets them all)\n"
	  "      --budget N       most runs of the search (default 200)\n"
	  "      --step F         first simplex step, a share of each range (default 0.1)\n"
	  "      --xtol F         stop when the simplex is smaller (share of range; 0.001)\n"
	  "      --near F         the neighbourhood's move, share of range (0.02; 0: none)\n"
	  "      --starts N       search from the start and N-1 Sobol points of the ranges\n"
	  "                       (Nelder-Mead is local; default 1), each start's best shown\n"
	  "      --rate HZ, --duration MS, --tol TOL  as for impact\n"
	  "  (one CSV row per run: run, the values, every metric impact reports, per torso,\n"
	  "  with both torsos the paper.* distance columns, status ok or the failure;\n"
	  "  interrupted: the finished rows, exit status 130; --optimise: 1 when no run met\n"
	  "  every constraint, 65 when the start failed)\n" },
	{ "help", cmd_help, "help [SUBCOMMAND]", "describe the subcommands or one of them", "" },
};
const size_t cli_ncommands = sizeof cli_commands / sizeof cli_commands[0];

const cli_command *
cli_find_command(const char *name)
{
	for (size_t i = 0; i < cli_ncommands; i++)
		if (strcmp(cli_commands[i].name, name) == 0)
			return &cli_commands[i];
	return NULL;
}

/* The usage error for a subcommand that does not exist, with the nearest one. */
static int
no_command(const char *cmd, const char *name)
{
	tl_suggest near;

	tl_suggest_init(&near, name);
	for (size_t i = 0; i < cli_ncommands; i++)
		tl_suggest_offer(&near, cli_commands[i].name);
	if (tl_suggest_best(&near))
		return cli_usage(cmd, "no subcommand '%s'; did you mean '%s'?", name,
				 tl_suggest_best(&near));
	return cli_usage(cmd, "no subcommand '%s'", name);
}

static void
print_overview(FILE *fp)
{
	fprintf(fp,
		"Usage: torsolab [-m FILE] | SUBCOMMAND [OPTIONS]\n"
		"Structural dynamics of the seated human spine and the seat-coupled rear impact.\n"
		"\n"
		"With no subcommand on a terminal, torsolab opens the interactive application\n"
		"on the default model (or -m FILE); otherwise it prints that model's modes.\n"
		"'torsolab keys' lists the application's keys.\n"
		"\n"
		"Subcommands:\n");
	for (size_t i = 0; i < cli_ncommands; i++)
		fprintf(fp, "  %-10s %s\n", cli_commands[i].name, cli_commands[i].summary);
	fprintf(fp,
		"\n"
		"Options:\n"
		"  -h, --help     show this help and exit\n"
		"  -V, --version  show the version and exit\n"
		"\n"
		"'torsolab help SUBCOMMAND' describes one subcommand.  Files: torsolab-model(5).\n"
		"Environment: TORSOLAB_DATADIR is searched for shipped data before the\n"
		"installed ones (torsolab(1), ENVIRONMENT).\n");
}

static void
print_command_help(FILE *fp, const cli_command *c)
{
	fprintf(fp, "Usage: torsolab %s\n%s.\n", c->synopsis, c->summary);
	if (c->help[0])
		fprintf(fp, "\nOptions:\n%s", c->help);
	fprintf(fp, "  -h, --help           show this help and exit\n");
}

int
cmd_help(int argc, char **argv)
{
	const cli_command *c;

	if (argc < 2) {
		print_overview(stdout);
		return TL_EXIT_OK;
	}
	/* main() leaves help's own options to it: `help --help` describes help */
	if (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0) {
		print_command_help(stdout, cli_find_command("help"));
		return TL_EXIT_OK;
	}
	if (argv[1][0] == '-')
		return cli_usage("help", "unknown option '%s'", argv[1]);
	if (argc > 2)
		return cli_usage("help", "takes at most one subcommand name");
	c = cli_find_command(argv[1]);
	if (c == NULL)
		return no_command("help", argv[1]);
	print_command_help(stdout, c);
	return TL_EXIT_OK;
}

/* True when argv holds -h or --help before any "--". */
static int
wants_help(int argc, char **argv)
{
	for (int i = 1; i < argc; i++) {
		if (strcmp(argv[i], "--") == 0)
			return 0;
		if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0)
			return 1;
	}
	return 0;
}

/*
 * No subcommand: the application on a terminal; otherwise (stdin or stdout
 * redirected) the model's modes and a hint.  model: -m FILE, or NULL.
 */
static int
run_default(const char *model)
{
	char *argv[] = { (char *)"modes", (char *)"-m", (char *)model, NULL };
	int rc;

	if (isatty(STDIN_FILENO) && isatty(STDOUT_FILENO)) {
		tl_error err;
		if (tui_main(model, &err) != TL_OK)
			return cli_fail(&err);
		return TL_EXIT_OK;
	}
	rc = cmd_modes(model ? 3 : 1, argv);
	if (rc == 0)
		printf("\n(not a terminal: printed the model's modes; "
		       "run 'torsolab' on a terminal for the application, "
		       "'torsolab help' for the subcommands)\n");
	return rc;
}

/* The subcommand (or the overview, the version, the application) of argv. */
static int
run_command(int argc, char **argv)
{
	const cli_command *c;

	if (argc < 2)
		return run_default(NULL);
	if ((strcmp(argv[1], "-m") == 0 || strcmp(argv[1], "--model") == 0) && argc == 3)
		return run_default(argv[2]);
	if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
		print_overview(stdout);
		return TL_EXIT_OK;
	}
	if (strcmp(argv[1], "--version") == 0 || strcmp(argv[1], "-V") == 0) {
		printf("torsolab %s\n", PACKAGE_VERSION);
		return TL_EXIT_OK;
	}
	if (argv[1][0] == '-')
		return cli_usage(NULL, "unknown option '%s' (subcommands come first)", argv[1]);
	c = cli_find_command(argv[1]);
	if (c == NULL)
		return no_command(NULL, argv[1]);
	if (c->run != cmd_help && wants_help(argc - 1, argv + 1)) {
		print_command_help(stdout, c);
		return TL_EXIT_OK;
	}
	return c->run(argc - 1, argv + 1);
}

/* The command's exit status, for close_stdout. */
static int exit_status;

/*
 * Standard output is closed here, once for every command (gnulib's
 * close_stdout): whatever a write left in the buffer is flushed, and a
 * failed write - now or earlier, seen by ferror - makes a command that
 * succeeded exit TL_EXIT_CANTCREAT with one message; a command that failed
 * keeps its status.  A stdout closed from the start (>&-) with nothing
 * written to it is no error (fclose's EBADF then).  An atexit handler, as
 * gnulib's, registered before anything else: the application's terminal
 * restore (tui/term.c) is an atexit handler too and flushes stdout, so it
 * must run first, and handlers run in the reverse order of registration.
 */
static void
close_stdout(void)
{
	int e = 0, bad = 0;

	if (fflush(stdout) != 0) {
		e = errno;
		bad = 1;
	}
	if (ferror(stdout))
		bad = 1;
	if (fclose(stdout) != 0 && (bad || errno != EBADF)) {
		if (e == 0)
			e = errno;
		bad = 1;
	}
	if (!bad)
		return;
	/* not cli_error: it flushes stdout, closed now */
	fprintf(stderr, "torsolab: cannot write the standard output%s%s\n", e ? ": " : "",
		e ? strerror(e) : "");
	_exit(exit_status == TL_EXIT_OK ? TL_EXIT_CANTCREAT : exit_status);
}

int
main(int argc, char **argv)
{
	if (atexit(close_stdout) != 0) {
		cli_error("cannot register the check of standard output");
		return TL_EXIT_SOFTWARE;
	}
	exit_status = run_command(argc, argv);
	return exit_status;
}
