/*
 * identify_report.h - what `torsolab identify` prints (identify_report.c),
 * for cmd_identify.c.  Private to src/cli.
 */
#ifndef TL_CLI_IDENTIFY_REPORT_H
#define TL_CLI_IDENTIFY_REPORT_H

#include "../core/identify.h"
#include "../core/targets.h"

/* The model, the targets (tpath) and the paper's model ref (or NULL). */
void identify_print_header(const tl_identify *w, const char *tpath, const tl_targets *ref);
/* The pairing rule: which model modes are candidates and how targets follow them. */
void identify_print_pairing_rule(const tl_identify *w);
/* The starts: each one's outcome, iterations, evaluations, cost and errors. */
void identify_print_starts(const tl_identify *w, int verbose);
/* The answer as the paper's Table 3: the targets, the fit, ref beside them. */
void identify_print_table3(const tl_identify *w, const tl_targets *ref);
/* The identified parameters, their plausible ranges and standard deviations. */
void identify_print_parameters(const tl_identify *w);
/* What the data determine: the Jacobian at the answer and its singular values. */
void identify_print_jacobian(const tl_identify *w);
/* The modes of the branch r: each paired mode's dominant joint, the modes under the band. */
void identify_print_branch_modes(const tl_identify *w, const tl_id_result *r);
/* The reference model's errors against the targets: max |e_f| and max |e_zeta| (NaN: none). */
void identify_reference_errors(const tl_targets *t, const tl_targets *ref, double *ef,
			       double *ez);
/* The whole report of a fit that ran, in this order (the functions above). */
void identify_print_answer(const tl_identify *w, const char *tpath, const tl_targets *ref,
			   int verbose);

#endif
