/*
 * expr_int.h - the expression language's private header: the parsed node,
 * a call being evaluated, the helpers the evaluators share and the
 * evaluators of tl_expr_functions' rows (expr.h is the API).
 *
 * The parts:
 *   expr_parse.c      the node pool and the recursive-descent parser
 *   expr_params.c     naming the model's and the seat's parameters
 *   expr_eval.c       states, the evaluator (nodes, @let memory, calls), the
 *                     lazy functions (start, initial, rigid, flexible)
 *   expr_functions.c  the table of functions and of impact(...) metrics
 *   expr_modal.c      quantities of the linear analysis: modes, shapes,
 *                     matrices, sensitivities, points
 *   expr_frf.c        frequency responses and their peaks (cached per state)
 *   expr_inputs.c     the lesson's other inputs: targets, pulse, the rear
 *                     impact (seat and pulse), the paper's figures; math
 *
 * A row's evaluator receives the call (tl_expr_call): the numeric arguments
 * already evaluated in x[], the name arguments as the parser resolved them
 * in nd->arg[] and nd->sub[] (a joint's or segment's index, an axis 0 x / 1 z,
 * a point kind, a channel, a metric or paper row).  A row with .analysis set
 * is called only when the state's analysis succeeded.
 */
#ifndef TL_EXPR_INT_H
#define TL_EXPR_INT_H

#include "expr.h"

/* Column-major index of entry (i, j) of an n x n matrix. */
#define IDX(i, j, n) ((size_t)(j) * (size_t)(n) + (size_t)(i))

enum nkind {
	N_NUM, N_VAR, N_PARAM, N_SEATPARAM, N_LET, N_CALL, N_NEG, N_ADD, N_SUB, N_MUL, N_DIV, N_POW
};

struct tl_expr_node {
	int kind;
	double num;                   /* N_NUM */
	int a, b;                     /* children of operators */
	int fn;                       /* N_VAR, N_CALL: function; N_LET: quantity */
	int seg;                      /* N_PARAM: segment, -1 for the model's gravity;
				         N_SEATPARAM: zone, -1 for the other sections */
	const tl_param *param;        /* N_PARAM */
	int arg[TL_EXPR_MAXARGS];     /* expression args: node; name args: segment; axis 0/1 */
	int sub[TL_EXPR_MAXARGS];     /* POINT: tl_point_kind; CHANNEL: tl_frf_channel_kind */
	int depth;                    /* levels of evaluation from here down, a @let's included */
};

struct tl_expr_call {
	const tl_expr_ctx *c;
	tl_expr_state *s;             /* c->cur, the state evaluated */
	const tl_expr_node *nd;       /* the N_CALL or N_VAR node */
	const tl_expr_function *f;    /* its row */
	const double *x;              /* its numeric arguments, evaluated (0 for the others) */
};

/*
 * "; did you mean 'T6.stiffness'?" for a parameter's name the lessons
 * cannot resolve, the nearest real name (core/paramref.h) of m or seat
 * (either may be NULL); "" when none is near (expr_params.c).
 */
void expr_param_suggest(const tl_model *m, const tl_seat *seat, const char *name, char *buf,
			size_t size);

/* The "gravity" row of the model's parameter table (expr_params.c). */
const tl_param *expr_gravity_param(void);

/* The row of function name, or -1 (expr_functions.c). */
int expr_find_function(const char *name);

/* Identifiers (expr_parse.c): a letter or '_', then letters, digits, '_'. */
int expr_is_ident_start(int c);
int expr_is_ident_char(int c);
/* 1 when w is a word of the grammar ("and", "within", ...), not a name. */
int expr_is_reserved(const char *w);
/* The index of the @let quantity name in p, or -1 (expr_parse.c). */
int expr_find_let(const tl_expr_pool *p, const char *name);

/* Shared by the evaluators (expr_eval.c). */
/* A mode or target number: a whole number in 1..count, into 0-based *out. */
tl_status expr_index_arg(double v, int count, const char *fname, const char *what, int *out,
			 tl_error *err);
/* An oscillatory damped mode number, into its index in s->an.dmp.mode. */
tl_status expr_damped_arg(const tl_expr_state *s, double v, const char *fname, int *out,
			  tl_error *err);
/* Degree of freedom of a joint, or an error when it is locked. */
tl_status expr_dof_arg(const tl_expr_state *s, int seg, const char *fname, int *out,
		       tl_error *err);
/* *out = v, or an error "WHAT is not a finite number". */
tl_status expr_finite_or(double v, const char *what, double *out, tl_error *err);
/* The index in lin->point of point kind ptkind of segment seg, or -1 (expr_modal.c). */
int expr_point_index(const tl_linear *lin, int ptkind, int seg);

/* The evaluators of tl_expr_functions' rows, by the file that holds them. */
/* expr_eval.c */
tl_expr_evaluator expr_fn_start, expr_fn_initial, expr_fn_rigid, expr_fn_flexible, expr_fn_with,
	expr_fn_sobol_first, expr_fn_sobol_total, expr_fn_nvary;
/* expr_modal.c */
tl_expr_evaluator expr_fn_g, expr_fn_ndof, expr_fn_nosc, expr_fn_nunstable, expr_fn_total_mass,
	expr_fn_f, expr_fn_omega2, expr_fn_fn, expr_fn_zeta, expr_fn_fd,
	expr_fn_phi, expr_fn_shape, expr_fn_phase, expr_fn_mpc, expr_fn_mac, expr_fn_macd,
	expr_fn_M, expr_fn_K, expr_fn_Ks, expr_fn_Kg, expr_fn_C,
	expr_fn_phiMphi, expr_fn_phiKphi, expr_fn_phiCphi, expr_fn_gamma, expr_fn_meff,
	expr_fn_dfdk, expr_fn_dfdm, expr_fn_dfdJ, expr_fn_dzdc, expr_fn_dfndk,
	expr_fn_xpos, expr_fn_zpos;
/* expr_frf.c */
tl_expr_evaluator expr_fn_frf, expr_fn_frf_phase, expr_fn_frf_avg, expr_fn_frf_pulse,
	expr_fn_npeaks, expr_fn_peak_f, expr_fn_peak_mag, expr_fn_peak_zeta, expr_fn_peak_f1,
	expr_fn_peak_f2;
/* expr_inputs.c */
tl_expr_evaluator expr_fn_ntargets, expr_fn_target_fmin, expr_fn_npaired,
	expr_fn_target_f, expr_fn_target_zeta, expr_fn_paired, expr_fn_paired_fn,
	expr_fn_paired_zeta, expr_fn_fit_f, expr_fn_fit_zeta,
	expr_fn_pulse_dv, expr_fn_pulse_peak, expr_fn_pulse_duration, expr_fn_pulse_rise,
	expr_fn_pulse_slope, expr_fn_pulse_a, expr_fn_pulse_v, expr_fn_pulse_spectrum,
	expr_fn_shock_primary, expr_fn_shock_residual, expr_fn_shock_travel,
	expr_fn_impact, expr_fn_paper,
	expr_fn_pi, expr_fn_sqrt, expr_fn_abs, expr_fn_exp, expr_fn_log, expr_fn_log10,
	expr_fn_sin, expr_fn_cos, expr_fn_tan, expr_fn_asin, expr_fn_acos, expr_fn_atan,
	expr_fn_atan2, expr_fn_min, expr_fn_max, expr_fn_deg, expr_fn_rad;

/* The value of impact(...) metric k from a run's metrics; NAN when it has none. */
double expr_metric_value(const tl_impact_metrics *m, int k);

#endif
