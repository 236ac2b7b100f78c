/*
 * test_optimise.c - the optimiser (core/optimise.h) on analytic functions
 * whose minima are known: Rosenbrock's valley inside its bounds (minimum
 * (1, 1)); a shifted quadratic whose constrained minimum has an active
 * bound and an active constraint, solved by hand from the KKT conditions;
 * a minimum on a corner (exact, revisited points not run again, the
 * neighbourhood's one-sided moves); failed runs in the way; the budget; a
 * failing start and an error of the function.
 */
#include "config.h"
#include "check.h"
#include "../src/core/optimise.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct ctx {
	int kind;
	long calls;
	long fail_at_call;       /* the call that returns an error (0: none) */
} ctx;

enum { ROSENBROCK, KKT, CORNER, HOLE, START_FAILS, PLATEAU, DOUBLE_WELL, LOG_BOWL };

static tl_status
fn(void *vc, const double *x, double *f, double *c, int *ok, tl_error *err)
{
	ctx *k = vc;

	k->calls++;
	if (k->fail_at_call && k->calls == k->fail_at_call)
		return tl_error_set(err, TL_ERR_IO, "cannot write the run");
	*ok = 1;
	switch (k->kind) {
	case ROSENBROCK:
		*f = 100 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]) + (1 - x[0]) * (1 - x[0]);
		break;
	case KKT:
		*f = (x[0] - 3) * (x[0] - 3) + (x[1] - 2) * (x[1] - 2);
		c[0] = x[0] + x[1];     /* <= 3.5 */
		c[1] = x[1];            /* >= 0.5: inactive at the optimum */
		break;
	case CORNER:
		*f = x[0] + 2 * x[1];
		break;
	case HOLE:
		/* a failed run wherever x + y > 1 (a "divergence"); the minimum is outside it */
		*ok = x[0] + x[1] <= 1.0;
		*f = *ok ? (x[0] - 0.7) * (x[0] - 0.7) + (x[1] - 0.2) * (x[1] - 0.2) : NAN;
		break;
	case START_FAILS:
		*ok = x[0] > 0.5;
		*f = x[0];
		break;
	case DOUBLE_WELL:
		/* two minima, f' = 4x^3 - 4x + 0.3 = 0 near -1.04 (the lower) and 0.96 */
		*f = (x[0] * x[0] - 1) * (x[0] * x[0] - 1) + 0.3 * x[0];
		break;
	case LOG_BOWL:
		/* a bowl in log10 x, minimum at x = 100 (a stiffness over decades) */
		*f = (log10(x[0]) - 2) * (log10(x[0]) - 2);
		break;
	case PLATEAU:
		/* y does not matter above 0.5, as a head-restraint height the head meets anyway */
		*f = (x[0] - 0.3) * (x[0] - 0.3) + (x[1] > 0.5 ? 0 : 1e-3 * (0.5 - x[1]));
		c[0] = x[0];            /* >= 0.4: active */
		break;
	}
	return TL_OK;
}

static void
setup(tl_opt_problem *p, ctx *k, int kind, int n)
{
	tl_opt_problem_init(p);
	memset(k, 0, sizeof *k);
	k->kind = kind;
	p->n = n;
	p->fn = fn;
	p->ctx = k;
}

static void
test_rosenbrock(void)
{
	tl_opt_problem p;
	tl_opt_result r;
	tl_error err;
	ctx k;

	setup(&p, &k, ROSENBROCK, 2);
	p.lo[0] = -2, p.hi[0] = 2, p.x0[0] = -1.2;
	p.lo[1] = -1, p.hi[1] = 3, p.x0[1] = 1;
	p.budget = 5000;
	p.xtol = 1e-7;
	CHECK(tl_optimise(&p, &r, &err) == TL_OK, "rosenbrock: %s", err.text);
	if (r.nruns == 0)
		return;
	CHECK(r.converged && r.feasible, "rosenbrock converged %d feasible %d", r.converged,
	      r.feasible);
	CHECK_ABS("rosenbrock x", r.run[r.best].x[0], 1.0, 1e-4);
	CHECK_ABS("rosenbrock y", r.run[r.best].x[1], 1.0, 2e-4);
	CHECK(r.run[r.best].f < 1e-8, "rosenbrock f %g", r.run[r.best].f);
	CHECK(k.calls == r.nruns, "every distinct point run once: %ld calls, %ld runs", k.calls,
	      r.nruns);
	CHECK(r.nsearch <= p.budget && r.nruns == r.nsearch + 4,
	      "search %ld runs in the budget, + 4 neighbours = %ld", r.nsearch, r.nruns);
	CHECK(r.rounds == 1, "no constraints: one round (%d)", r.rounds);
	/* the neighbourhood of the minimum is worse on every side */
	for (int i = 0; i < 2; i++) {
		CHECK(r.near_lo[i] >= 0 && r.near_hi[i] >= 0, "both neighbours of %d run", i);
		if (r.near_lo[i] >= 0 && r.near_hi[i] >= 0) {
			CHECK(r.run[r.near_lo[i]].f > r.run[r.best].f &&
			      r.run[r.near_hi[i]].f > r.run[r.best].f, "neighbours of %d worse", i);
			CHECK_ABS("neighbour step", r.run[r.near_hi[i]].x[i] - r.run[r.best].x[i],
				  0.02 * (p.hi[i] - p.lo[i]), 1e-12);
			CHECK(r.run[r.near_lo[i]].round == -1, "a neighbour is marked as one");
		}
	}
	CHECK(!r.near_better, "no neighbour better");
	tl_opt_result_done(&r);
}

/*
 * min (x - 3)^2 + (y - 2)^2 on x in [0, 2], y in [0, 4], x + y <= 3.5, y >= 0.5.
 * KKT at (2, 1.5): grad f = (-2, -1) = -(lambda_x (1, 0) + lambda_c (1, 1)) gives
 * lambda_c = 1, lambda_x = 1, both > 0: the bound x <= 2 and the constraint are
 * active, y >= 0.5 is not; f = 1 + 0.25 = 1.25, and no feasible point does better.
 */
static void
test_kkt(void)
{
	tl_opt_problem p;
	tl_opt_result r;
	tl_error err;
	ctx k;

	setup(&p, &k, KKT, 2);
	p.lo[0] = 0, p.hi[0] = 2, p.x0[0] = 0.5;
	p.lo[1] = 0, p.hi[1] = 4, p.x0[1] = 3.5;   /* infeasible start: 4 > 3.5 */
	p.ncons = 2;
	p.bound[0] = 3.5, p.ge[0] = 0;
	p.bound[1] = 0.5, p.ge[1] = 1;
	p.budget = 2000;
	p.xtol = 1e-6;
	CHECK(tl_optimise(&p, &r, &err) == TL_OK, "kkt: %s", err.text);
	if (r.nruns == 0)
		return;
	CHECK(r.feasible && r.run[r.best].feasible, "the answer meets the constraints");
	CHECK(r.run[r.best].c[0] <= 3.5 && r.run[r.best].c[1] >= 0.5, "c = %.9g, %.9g",
	      r.run[r.best].c[0], r.run[r.best].c[1]);
	CHECK(r.run[r.best].x[0] == 2.0, "x on its bound exactly: %.17g", r.run[r.best].x[0]);
	CHECK_ABS("kkt y", r.run[r.best].x[1], 1.5, 1e-3);
	CHECK_ABS("kkt f", r.run[r.best].f, 1.25, 2e-3);
	CHECK(r.run[r.best].f >= 1.25 - 1e-12, "a feasible point cannot beat the optimum: %.12g",
	      r.run[r.best].f);
	CHECK(r.rounds == 3, "constraints: three penalty rounds (%d)", r.rounds);
	CHECK(!r.run[0].feasible, "the start was infeasible");
	/* the values run stayed inside the box */
	for (long q = 0; q < r.nruns; q++)
		CHECK(r.run[q].x[0] >= 0 && r.run[q].x[0] <= 2 && r.run[q].x[1] >= 0 &&
		      r.run[q].x[1] <= 4, "run %ld inside the box", q);
	CHECK(r.near_hi[0] == -1 && r.near_lo[0] >= 0, "x on its upper bound: one neighbour");
	tl_opt_result_done(&r);
}

static void
test_corner(void)
{
	tl_opt_problem p;
	tl_opt_result r;
	tl_error err;
	ctx k;

	setup(&p, &k, CORNER, 2);
	p.lo[0] = -1, p.hi[0] = 1, p.x0[0] = 0.4;
	p.lo[1] = 10, p.hi[1] = 30, p.x0[1] = 25;
	CHECK(tl_optimise(&p, &r, &err) == TL_OK, "corner: %s", err.text);
	if (r.nruns == 0)
		return;
	CHECK(r.run[r.best].x[0] == -1 && r.run[r.best].x[1] == 10, "the corner exactly: %.17g %.17g",
	      r.run[r.best].x[0], r.run[r.best].x[1]);
	CHECK(r.nrevisits > 0, "clamped points outside the box are taken from the record (%ld)",
	      r.nrevisits);
	CHECK(k.calls == r.nruns, "%ld calls for %ld distinct runs", k.calls, r.nruns);
	CHECK(r.near_lo[0] == -1 && r.near_lo[1] == -1 && r.near_hi[0] >= 0 && r.near_hi[1] >= 0,
	      "on the lower bounds only the upward moves are run");
	tl_opt_result_done(&r);
}

static void
test_hole(void)
{
	tl_opt_problem p;
	tl_opt_result r;
	tl_error err;
	ctx k;

	setup(&p, &k, HOLE, 2);
	p.lo[0] = 0, p.hi[0] = 1, p.x0[0] = 0.1;
	p.lo[1] = 0, p.hi[1] = 1, p.x0[1] = 0.9;
	p.xtol = 1e-5;
	p.budget = 1000;
	CHECK(tl_optimise(&p, &r, &err) == TL_OK, "hole: %s", err.text);
	if (r.nruns == 0)
		return;
	CHECK(r.nfailed > 0, "runs failed on the way (%ld)", r.nfailed);
	CHECK(r.run[r.best].ok, "the answer is a run that ended");
	CHECK_ABS("hole x", r.run[r.best].x[0], 0.7, 1e-3);
	CHECK_ABS("hole y", r.run[r.best].x[1], 0.2, 1e-3);
	CHECK(r.converged, "converged past the failures");
	tl_opt_result_done(&r);
}

/*
 * A plateau: Nelder-Mead cycles among points it has run (found in the record,
 * so free); the search must still end (stall or budget) and find x = 0.4, the
 * constrained minimum, with y anywhere on the plateau.
 */
static void
test_plateau(void)
{
	tl_opt_problem p;
	tl_opt_result r;
	tl_error err;
	ctx k;

	setup(&p, &k, PLATEAU, 2);
	p.lo[0] = 0, p.hi[0] = 1, p.x0[0] = 0.8;
	p.lo[1] = 0, p.hi[1] = 1, p.x0[1] = 0.8;
	p.ncons = 1;
	p.bound[0] = 0.4, p.ge[0] = 1;
	CHECK(tl_optimise(&p, &r, &err) == TL_OK, "plateau: %s", err.text);
	if (r.nruns == 0)
		return;
	CHECK(r.nsearch <= p.budget, "the search ended within its budget (%ld runs)", r.nsearch);
	CHECK(r.feasible && r.run[r.best].x[0] >= 0.4, "feasible: x %.9g", r.run[r.best].x[0]);
	CHECK_ABS("plateau x", r.run[r.best].x[0], 0.4, 1e-3);
	CHECK(r.run[r.best].x[1] >= 0.5, "y on the plateau: %g", r.run[r.best].x[1]);
	tl_opt_result_done(&r);

	/* without the constraint the cycle is what ends the search */
	setup(&p, &k, PLATEAU, 2);
	p.lo[0] = 0, p.hi[0] = 1, p.x0[0] = 0.8;
	p.lo[1] = 0, p.hi[1] = 1, p.x0[1] = 0.8;
	p.budget = 100000;
	CHECK(tl_optimise(&p, &r, &err) == TL_OK, "plateau, no constraint: %s", err.text);
	if (r.nruns == 0)
		return;
	CHECK(r.nsearch < 100000 && (r.converged || r.stalled), "ended after %ld runs: converged "
	      "%d stalled %d", r.nsearch, r.converged, r.stalled);
	CHECK_ABS("plateau x, no constraint", r.run[r.best].x[0], 0.3, 1e-3);
	tl_opt_result_done(&r);
}

static void
test_limits(void)
{
	tl_opt_problem p;
	tl_opt_result r;
	tl_error err;
	ctx k;

	/* a budget smaller than the search needs */
	setup(&p, &k, ROSENBROCK, 2);
	p.lo[0] = -2, p.hi[0] = 2, p.x0[0] = -1.2;
	p.lo[1] = -1, p.hi[1] = 3, p.x0[1] = 1;
	p.budget = 12;
	p.near = 0;
	CHECK(tl_optimise(&p, &r, &err) == TL_OK, "budget: %s", err.text);
	CHECK(r.nsearch == 12 && r.nruns == 12 && !r.converged,
	      "budget 12: %ld runs, converged %d", r.nsearch, r.converged);
	CHECK(r.run[r.best].f <= r.run[0].f, "no worse than the start");
	for (int i = 0; i < 2; i++)
		CHECK(r.near_lo[i] == -1 && r.near_hi[i] == -1, "near 0: no neighbourhood");
	tl_opt_result_done(&r);

	setup(&p, &k, START_FAILS, 1);
	p.lo[0] = 0, p.hi[0] = 1, p.x0[0] = 0.2;
	CHECK(tl_optimise(&p, &r, &err) == TL_ERR_INVALID && strstr(err.text, "start point failed"),
	      "a failing start is an error: %s", err.text);
	CHECK(r.nruns == 0 && r.run == NULL, "freed on error");

	setup(&p, &k, ROSENBROCK, 2);
	p.lo[0] = -2, p.hi[0] = 2, p.x0[0] = -1.2;
	p.lo[1] = -1, p.hi[1] = 3, p.x0[1] = 1;
	k.fail_at_call = 5;
	CHECK(tl_optimise(&p, &r, &err) == TL_ERR_IO && strstr(err.text, "cannot write"),
	      "the function's error passes up: %s", err.text);
	CHECK(k.calls == 5, "and stops the search (%ld calls)", k.calls);

	setup(&p, &k, ROSENBROCK, 2);
	p.lo[0] = 1, p.hi[0] = 1;
	p.lo[1] = -1, p.hi[1] = 3;
	CHECK(tl_optimise(&p, &r, &err) == TL_ERR_INVALID, "an empty range is refused");
	setup(&p, &k, ROSENBROCK, 2);
	p.lo[0] = -1, p.hi[0] = 1, p.lo[1] = -1, p.hi[1] = 1;
	p.budget = 2;
	CHECK(tl_optimise(&p, &r, &err) == TL_ERR_INVALID && strstr(err.text, "budget"),
	      "a budget below a simplex is refused: %s", err.text);
	CHECK(k.calls == 0, "nothing run for a bad problem");
}

/* Nelder-Mead is local: from x0 = 1.5 one start ends in the upper well;
 * with Sobol starts one of them lands in the lower, and the answer is its
 * minimum (a root of f' = 4x^3 - 4x + 0.3, by Newton from -1 here). */
static void
test_starts(void)
{
	tl_opt_problem p;
	tl_opt_result r;
	tl_error err;
	ctx k;
	double lo = -1, up = 1;

	for (int i = 0; i < 50; i++) {
		lo -= (4 * lo * lo * lo - 4 * lo + 0.3) / (12 * lo * lo - 4);
		up -= (4 * up * up * up - 4 * up + 0.3) / (12 * up * up - 4);
	}
	setup(&p, &k, DOUBLE_WELL, 1);
	p.lo[0] = -2, p.hi[0] = 2, p.x0[0] = 1.5;
	p.xtol = 1e-6;
	p.budget = 1000;
	CHECK(tl_optimise(&p, &r, &err) == TL_OK, "double well, one start: %s", err.text);
	if (r.nruns > 0) {
		CHECK_ABS("one start: the upper well", r.run[r.best].x[0], up, 1e-4);
		CHECK(r.nstarts == 1 && r.start_best[0] == r.best, "one start reported");
	}
	tl_opt_result_done(&r);
	p.nstarts = 4;
	CHECK(tl_optimise(&p, &r, &err) == TL_OK, "double well, four starts: %s", err.text);
	if (r.nruns > 0) {
		int lower = 0, upper = 0;
		CHECK_ABS("four starts: the lower well", r.run[r.best].x[0], lo, 1e-4);
		CHECK(r.nstarts == 4, "four starts searched (%d)", r.nstarts);
		CHECK_ABS("the first start still ends in the upper well",
			  r.run[r.start_best[0]].x[0], up, 1e-4);
		for (int a = 0; a < r.nstarts; a++) {
			double x = r.run[r.start_best[a]].x[0];
			lower += fabs(x - lo) < 1e-3;
			upper += fabs(x - up) < 1e-3;
			CHECK(r.start_end[a] == 1, "start %d converged", a);
		}
		CHECK(lower >= 1 && upper >= 1 && lower + upper == 4,
		      "every start ends in a well, both found (%d lower, %d upper)", lower, upper);
		CHECK(r.nsearch <= p.budget, "one budget for all starts");
	}
	tl_opt_result_done(&r);
	p.nstarts = TL_OPT_MAX_STARTS + 1;
	CHECK(tl_optimise(&p, &r, &err) == TL_ERR_INVALID, "too many starts refused");
}

/*
 * A value on a log scale (tl_opt_problem.scale): the search steps in log10 x,
 * so a bowl in log10 x over [1, 1e4] is a quadratic in the unit coordinate;
 * from the top end it finds x = 100, and its neighbours are +-near of the
 * range in log10 (100 x 10^(+-0.02 x 4)); a log range from 0 is refused.
 */
static void
test_log_scale(void)
{
	tl_opt_problem p;
	tl_opt_result r;
	tl_error err;
	ctx k;
	long b, lo, hi;

	setup(&p, &k, LOG_BOWL, 1);
	p.lo[0] = 1;
	p.hi[0] = 1e4;
	p.scale[0] = TL_SCALE_LOG;
	p.x0[0] = 1e4;
	p.budget = 200;
	CHECK(tl_optimise(&p, &r, &err) == TL_OK, "log bowl: %s", err.text);
	b = r.best;
	CHECK(fabs(log10(r.run[b].x[0]) - 2) < 1e-2, "log bowl: minimum at %g, not 100",
	      r.run[b].x[0]);
	lo = r.near_lo[0];
	hi = r.near_hi[0];
	CHECK(lo >= 0 && hi >= 0 &&
		      fabs(log10(r.run[hi].x[0]) - log10(r.run[b].x[0]) - 0.08) < 1e-9 &&
		      fabs(log10(r.run[b].x[0]) - log10(r.run[lo].x[0]) - 0.08) < 1e-9,
	      "log bowl: the neighbours are not 0.02 of the four decades away");
	tl_opt_result_done(&r);
	p.lo[0] = 0;
	CHECK(tl_optimise(&p, &r, &err) == TL_ERR_INVALID && strstr(err.text, "log scale"),
	      "a log range from 0 taken: %s", err.text);
}

int
main(void)
{
	test_starts();
	test_rosenbrock();
	test_kkt();
	test_corner();
	test_hole();
	test_plateau();
	test_limits();
	test_log_scale();
	return check_done("test_optimise");
}
