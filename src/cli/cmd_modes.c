/*
 * cmd_modes.c - `torsolab modes`: undamped and damped modes of the chain on a
 * fixed platform, beside the experimental targets and the paper's model.
 */
#include "config.h"
#include "cli.h"
#include "report.h"
#include "../core/analysis.h"

#include <complex.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static void
print_csv(const tl_model *m, const tl_analysis *a)
{
	const tl_linear *lin = &a->lin;

	printf("mode,frequency_hz,damping_ratio,damped_frequency_hz,undamped_frequency_hz,"
	       "mac_undamped,real_part_per_s,imag_part_per_s");
	for (int d = 0; d < lin->n; d++) {
		const char *j = m->seg[lin->joint_of_dof[d]].joint;
		printf(",%s_rotation_mag,%s_rotation_phase_deg", j, j);
	}
	printf(",linearisation\n");
	for (int i = 0, k = 0; i < a->dmp.nmodes; i++) {
		const tl_damped_mode *md = &a->dmp.mode[i];
		if (md->kind != TL_ROOT_OSCILLATORY)
			continue;
		printf("%d,%.10g,%.10g,%.10g,", ++k, md->fn, md->zeta, md->fd);
		if (a->match[i] >= 0)
			printf("%.10g,%.6f", a->und.f[a->match[i]], a->mac[i]);
		else
			printf(",");
		printf(",%.10g,%.10g", creal(md->lambda), cimag(md->lambda));
		for (int d = 0; d < lin->n; d++)
			printf(",%.10g,%.6f", cabs(md->x[d]), carg(md->x[d]) * 180 / M_PI);
		printf(",%s\n", report_linearisation_token(m, lin));
	}
}

int
cmd_modes(int argc, char **argv)
{
	static const struct option longopts[] = {
		CLI_MODEL_LONGOPTS,
		{ "csv", no_argument, NULL, 'c' },
		{ "sens", no_argument, NULL, 's' },
		{ "shapes", no_argument, NULL, 'S' },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 }
	};
	cli_model_opts mo = CLI_MODEL_OPTS_INIT;
	int csv = 0, sens = 0, shapes = 0, c, rc;
	tl_model m;
	tl_gravity_mode grav;
	static tl_analysis a;
	tl_error err;

	optind = 1;
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":m:h", longopts, NULL)) != -1) {
		int r = cli_model_option("modes", c, optarg, &mo);
		if (r < 0)
			return TL_EXIT_USAGE;
		if (r > 0)
			continue;
		switch (c) {
		case 'c': csv = 1; break;
		case 's': sens = 1; break;
		case 'S': shapes = 1; break;
		default: return cli_bad_option("modes", c, argv);
		}
	}
	if (optind < argc)
		return cli_usage("modes", "unexpected argument '%s'", argv[optind]);
	rc = cli_load_model("modes", &mo, &m, &grav);
	if (rc != 0)
		return rc;
	if (tl_analysis_run(&m, grav, &a, &err) != TL_OK)
		return cli_fail(&err);
	if (csv) {
		if (sens)
			report_sensitivities_csv(stdout, &m, &a);
		else
			print_csv(&m, &a);
		return TL_EXIT_OK;
	}
	report_model_header(stdout, &m, &a.lin);
	report_damped(stdout, &m, &a);
	report_undamped(stdout, &m, &a);
	{
		tl_targets t, r;
		int ht, hr;
		cli_load_comparisons(&m, &t, &ht, &r, &hr);
		if (ht || hr)
			report_comparison(stdout, &m, &a, ht ? &t : NULL, hr ? &r : NULL);
	}
	report_halfpower(stdout, &m, &a, TL_EXCITE_Z);   /* Kitazaki's test */
	if (shapes)
		report_shapes(stdout, &m, &a);
	if (sens)
		report_sensitivities(stdout, &m, &a);
	return TL_EXIT_OK;
}
