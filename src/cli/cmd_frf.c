/*
 * cmd_frf.c - `torsolab frf`: apparent mass and transmissibilities of the
 * chain for vertical or fore-aft platform motion (equations in core/frf.h).
 */
#include "config.h"
#include "cli.h"
#include "report.h"
#include "../core/analysis.h"
#include "../core/frf.h"

#include <complex.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>

#define RAD2DEG (180.0 / M_PI)

int
cmd_frf(int argc, char **argv)
{
	static const struct option longopts[] = {
		CLI_MODEL_LONGOPTS,
		CLI_FRF_LONGOPTS,
		{ "csv", no_argument, NULL, 'c' },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 }
	};
	cli_model_opts mo = CLI_MODEL_OPTS_INIT;
	cli_frf_opts fo = CLI_FRF_OPTS_INIT;
	int csv = 0, c, rc, npts;
	int pts[TL_MAX_POINTS], np = 0;
	tl_model m;
	tl_gravity_mode grav;
	static tl_analysis a;
	tl_frf_work w;
	tl_frf_value v;
	tl_error err;

	optind = 1;
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":m:h", longopts, NULL)) != -1) {
		int r = cli_model_option("frf", c, optarg, &mo);
		if (r == 0)
			r = cli_frf_option("frf", c, optarg, &fo);
		if (r < 0)
			return TL_EXIT_USAGE;
		if (r > 0)
			continue;
		if (c == 'c')
			csv = 1;
		else
			return cli_bad_option("frf", c, argv);
	}
	if (optind < argc)
		return cli_usage("frf", "unexpected argument '%s'", argv[optind]);
	if ((rc = cli_frf_check_grid("frf", &fo, 1)) != 0)
		return rc;
	npts = tl_frf_grid_count(&fo.grid);
	rc = cli_load_model("frf", &mo, &m, &grav);
	if (rc != 0)
		return rc;
	if (tl_analysis_run(&m, grav, &a, &err) != TL_OK)
		return cli_fail(&err);
	/* a buckled or fluttering chain has no steady state to tabulate: exit 1, not numbers */
	if (tl_analysis_steady(&a, NULL, &err) != TL_OK)
		return cli_fail(&err);
	if ((rc = cli_frf_points("frf", &fo, &m, &a.lin, pts, &np)) != 0)
		return rc;

	if (!csv) {
		report_model_header(stdout, &m, &a.lin);
		report_halfpower(stdout, &m, &a, fo.exc);
		printf("\nApparent mass and transmissibility magnitudes, %s platform motion "
		       "(every 1 Hz; --csv for all %d points with phase)\n",
		       tl_excitation_name(fo.exc), npts);
		printf(" f [Hz]  |M_z| [kg] |M_x| [kg]");
		for (int k = 0; k < np; k++)
			printf(" %8.8s x", a.lin.point[pts[k]].name);
		printf("\n");
	} else {
		printf("frequency_hz,mass_x_mag_kg,mass_x_phase_deg,mass_z_mag_kg,mass_z_phase_deg");
		for (int k = 0; k < np; k++) {
			const char *n = a.lin.point[pts[k]].name;
			printf(",%s_x_mag,%s_x_phase_deg,%s_z_mag,%s_z_phase_deg,"
			       "%s_pitch_mag_rad_per_m,%s_pitch_phase_deg", n, n, n, n, n, n);
		}
		printf(",linearisation\n");
	}
	for (int i = 0; i < npts; i++) {
		double f = tl_frf_grid_at(&fo.grid, i);
		if (tl_frf_eval(&a.lin, fo.exc, f, &w, &v, &err) != TL_OK)
			return cli_fail(&err);
		if (csv) {
			printf("%.10g,%.10g,%.6f,%.10g,%.6f", f, cabs(v.mass_x),
			       carg(v.mass_x) * RAD2DEG, cabs(v.mass_z), carg(v.mass_z) * RAD2DEG);
			for (int k = 0; k < np; k++) {
				int p = pts[k];
				printf(",%.10g,%.6f,%.10g,%.6f,%.10g,%.6f", cabs(v.tx[p]),
				       carg(v.tx[p]) * RAD2DEG, cabs(v.tz[p]), carg(v.tz[p]) * RAD2DEG,
				       cabs(v.tth[p]), carg(v.tth[p]) * RAD2DEG);
			}
			printf(",%s\n", report_linearisation_token(&m, &a.lin));
		} else if (fabs(f - round(f)) < 0.5 * fo.grid.df || i == 0) {
			printf(" %6.2f  %10.3f %10.3f", f, cabs(v.mass_z), cabs(v.mass_x));
			for (int k = 0; k < np; k++)
				printf(" %10.4f", cabs(v.tx[pts[k]]));
			printf("\n");
		}
	}
	return TL_EXIT_OK;
}
