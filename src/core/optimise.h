/*
 * optimise.h - minimise one output of a run over values inside their
 * ranges, with bounds on other outputs (issue 11 item 6: the head-restraint
 * position that minimises NIC with the rebound velocity kept low), by GSL's
 * Nelder-Mead simplex (gsl_multimin_fminimizer_nmsimplex2; Nelder & Mead
 * 1965, Comput J 7:308).  No terminal, no printing: the caller gives the
 * run as a function (`torsolab sweep --optimise`, cli/cmd_sweep.c, runs an
 * impact; tests/test_optimise.c an analytic function).
 *
 * Coordinates.  The simplex moves in unit coordinates u_i = (x_i - lo_i) /
 * (hi_i - lo_i), so one step size and one tolerance mean the same share of
 * every range whatever its units.
 *
 * Bounds: clamp and penalty.  A point u is run at its projection onto the
 * box, x = lo + clamp(u, 0, 1) (hi - lo), and its value gets
 * + |u - clamp(u)|^2 (unit coordinates, squared distance outside): a point
 * outside is always worse than its projection, so the simplex comes back,
 * and a minimum on a bound is reached exactly (a logistic or sine map would
 * only approach it, and would flatten the function near the bound).  The
 * values run are therefore always inside the ranges.
 *
 * Constraints: exterior quadratic penalty, in rounds.  Constraint j says
 * c_j <= b_j (or >= b_j); its violation v_j = max(0, c_j - b_j) / s_j
 * (b_j - c_j for >=), s_j = |b_j| (1 when b_j = 0).  The simplex minimises
 *     P(u) = f(x) / f_s + mu sum_j v_j^2 + |u - clamp(u)|^2,
 * f_s = |f(x0)| (1 when that is 0): the metric in units of its start value.
 * Round k uses mu = TL_OPT_MU0 * TL_OPT_MU_GROWTH^k, each round starting
 * from the previous one's best point with a smaller simplex (the
 * sequential penalty method, Fiacco & McCormick 1968; Nocedal & Wright
 * 2006, 17.1): a small mu first lets the simplex cross infeasible ground,
 * a large one last leaves the optimum infeasible by only about
 * lambda / (2 mu) of a bound.  The answer is the best *feasible* point
 * evaluated (smallest f with every v_j = 0), so the reported optimum always
 * meets the constraints when any evaluated point did; without constraints,
 * one round.
 *
 * Failed runs (a diverged integration): the run is recorded as failed and
 * the simplex gets the worst penalised value of the runs so far plus 1, a
 * finite value (nmsimplex2 stops with GSL_EBADFUNC on a NaN or infinity),
 * so the simplex moves away from it.  A start point that fails is an error:
 * there is no value to measure against.
 *
 * Runs.  Every distinct point is run once: a point the simplex revisits (a
 * clamped point outside the box projects onto one already run) is taken
 * from the record of runs (points within TL_OPT_SAME of each range of one
 * run are that run).  The budget counts distinct runs; when it is
 * spent the search stops (converged = 0); a round whose simplex only
 * revisits points already run, TL_OPT_STALL (n + 1) iterations in a row,
 * ends (stalled = 1: Nelder-Mead cycling on a plateau, where the metric does
 * not depend on a value).  After the search, the
 * neighbourhood: the best point with each value moved by +-near of its
 * range (clamped; a move that a bound cancels is not run), a local check
 * that no small move does better.
 *
 * Starts.  Nelder-Mead is a local method: from one start it finds the
 * minimum whose basin the start lies in (NIC against the backset has two,
 * at 30 and at 85 mm on the default torso).  With nstarts > 1 the search
 * is repeated from the given start and from nstarts - 1 points of GSL's
 * Sobol sequence over the box (gsl_qrng_sobol, the design of `sweep
 * --design sobol`; deterministic), each start's rounds beginning from its
 * own point, the budget shared; the answer is the best run of all, and each
 * start's own best is reported (start_best) so the basins found are shown,
 * not hidden.  A start point that fails is skipped, except the first.
 */
#ifndef TL_OPTIMISE_H
#define TL_OPTIMISE_H

#include "ranges.h"
#include "status.h"

#define TL_OPT_MAX_VARS 40
#define TL_OPT_MAX_CONS 16
#define TL_OPT_MAX_STARTS 64
#define TL_OPT_MU0 1.0           /* the first round's penalty weight */
#define TL_OPT_MU_GROWTH 100.0   /* its growth per round */
#define TL_OPT_ROUNDS 3          /* rounds with constraints (mu 1, 1e2, 1e4) */
#define TL_OPT_STEP_SHRINK 0.2   /* each later round's simplex step, times the last */
#define TL_OPT_SAME 1e-12        /* points closer than this share of each range are one */
#define TL_OPT_STALL 10          /* a round ends after this many (n + 1) iterations that ran
                                    nothing new (a cycle on a plateau; optimise.c) */

/*
 * One run at x (n values): the metric *f and the constrained outputs
 * c[0 .. ncons-1].  *ok = 0 for a run that failed (then f and c are not
 * read); a status other than TL_OK stops the optimisation with that error
 * (out of memory, a file that cannot be written).
 */
typedef tl_status (*tl_opt_fn)(void *ctx, const double *x, double *f, double *c, int *ok,
				tl_error *err);

typedef struct tl_opt_problem {
	int n;                         /* values, 1 .. TL_OPT_MAX_VARS */
	double lo[TL_OPT_MAX_VARS], hi[TL_OPT_MAX_VARS];  /* lo < hi */
	tl_scale scale[TL_OPT_MAX_VARS];  /* the unit coordinates of value i: linear, or
	                                     log (lo > 0; the search steps in log x) */
	double x0[TL_OPT_MAX_VARS];    /* the start (clamped into the box) */
	int ncons;                     /* 0 .. TL_OPT_MAX_CONS */
	double bound[TL_OPT_MAX_CONS];
	int ge[TL_OPT_MAX_CONS];       /* 1: c >= bound; 0: c <= bound */
	long budget;                   /* most distinct runs of the search, >= n + 1 */
	double step;                   /* first simplex step, share of each range (0, 1] */
	double xtol;                   /* stop when the simplex size (GSL) < xtol, unit coords */
	double near;                   /* neighbourhood move, share of the range; 0: none */
	int nstarts;                   /* searches: the start, then Sobol points, 1 .. MAX_STARTS */
	tl_opt_fn fn;
	void *ctx;
} tl_opt_problem;

/* Defaults: budget 200, step 0.1, xtol 1e-3, near 0.02, one start. */
void tl_opt_problem_init(tl_opt_problem *p);

/* A run in the record: x (n values), f, c (ncons), ok, feasible (ok and all v_j = 0). */
typedef struct tl_opt_run {
	double *x, f, *c;
	int ok, feasible;
	int round;                     /* the round that ran it; -1: the neighbourhood */
	int start;                     /* the start whose search ran it */
} tl_opt_run;

typedef struct tl_opt_result {
	long best;                     /* index into run[]: the answer */
	int feasible;                  /* 0: no evaluated point met every constraint (best
	                                  is then the least violating one) */
	int converged;                 /* 1: the last round's simplex shrank below xtol */
	int stalled;                   /* 1: it cycled over points already run (a plateau) */
	int rounds;                    /* rounds run */
	long nsearch;                  /* distinct runs of the search */
	long nfailed;                  /* of every run */
	long nrevisits;                /* points taken from the record, not run again */
	long near_lo[TL_OPT_MAX_VARS], near_hi[TL_OPT_MAX_VARS];  /* run index, -1: none */
	int near_better;               /* 1: a neighbour is feasible with a smaller f */
	int nstarts;                   /* starts searched (fewer than asked when the budget ends) */
	long start_best[TL_OPT_MAX_STARTS];  /* each start's best run; -1: its point failed */
	int start_end[TL_OPT_MAX_STARTS];    /* its last round: 1 converged, 0 stopped, -1 stalled */
	long nruns;                    /* every run, search and neighbourhood */
	tl_opt_run *run;               /* in the order they ran */
	int n, ncons;
} tl_opt_result;

/*
 * Minimise.  Errors: TL_ERR_INVALID for a bad problem (n, bounds, budget,
 * step, xtol, near) or a start that fails ("the start point failed: ...");
 * TL_ERR_NOMEM; an error of fn passes up.  On an error *r is freed.
 */
tl_status tl_optimise(const tl_opt_problem *p, tl_opt_result *r, tl_error *err);
void tl_opt_result_done(tl_opt_result *r);

/* The total violation sum_j v_j of a run's outputs (0: feasible). */
double tl_opt_violation(const tl_opt_problem *p, const double *c);

#endif
