/*
 * test_expr.c - the expression layer under the lessons: each @let quantity
 * is evaluated once per state (issue 14: a chain of quantities that each use
 * the one before twice took 2^n evaluations), its value follows every change
 * of the state, and start(...) keeps its own state's value; the Sobol
 * indices of the pendulum's omega^2 over its stiffness and inertia against
 * their closed form.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "testmodel.h"
#include "lesson/expr.h"

/* @let a0 = J0.stiffness, a1 = a0 + a0, ..., aN = aN-1 + aN-1 */
#define CHAIN 24

/* One upright pendulum: head-like mass on a joint of stiffness k (N m/rad). */
static void
pendulum(tl_model *m, double k)
{
	tm_init(m, 9.80665);
	tm_add(m, k, 0.6, 6.2, 0.0566, 0.275, 0, 0.137, 0);
}

static int
define(tl_expr_pool *pool, const tl_model *m, const char *name, const char *text)
{
	tl_error err;
	int root;

	if (tl_expr_parse(pool, text, m, "test", 1, &root, NULL, &err) != TL_OK ||
	    tl_expr_define(pool, name, root, m, "test", 1, &err) != TL_OK) {
		CHECK(0, "@let %s = %s: %s", name, text, err.text);
		return -1;
	}
	return root;
}

/* The most evaluations any quantity of the pool has had. */
static unsigned long
most_evaluations(const tl_expr_pool *pool)
{
	unsigned long most = 0;

	for (int i = 0; i < pool->nlet; i++)
		if (pool->memo[i].evaluations > most)
			most = pool->memo[i].evaluations;
	return most;
}

static void
test_let_chain(void)
{
	tl_frf_grid grid = { TL_FRF_DEFAULT_F0, TL_FRF_DEFAULT_F1, TL_FRF_DEFAULT_DF };
	tl_expr_state *cur = NULL, *base = NULL;
	tl_expr_pool pool;
	tl_expr_ctx c = { 0 };
	tl_model m;
	tl_error err;
	int top = -1, diff;
	double v = 0, k = 21.0;
	const double doubling = (double)(1UL << CHAIN);

	pendulum(&m, k);
	tl_expr_pool_init(&pool);
	define(&pool, &m, "a0", "J0.stiffness");
	for (int i = 1; i <= CHAIN; i++) {
		char name[16], text[40];
		snprintf(name, sizeof name, "a%d", i);
		snprintf(text, sizeof text, "a%d + a%d", i - 1, i - 1);
		top = define(&pool, &m, name, text);
	}
	diff = define(&pool, &m, "rise", "a1 - start(a1)");
	CHECK(tl_expr_state_alloc(&grid, TL_EXCITE_Z, &cur, &err) == TL_OK &&
		      tl_expr_state_alloc(&grid, TL_EXCITE_Z, &base, &err) == TL_OK,
	      "states: %s", err.text);
	if (top < 0 || diff < 0 || cur == NULL || base == NULL)
		goto done;
	tl_expr_state_set(cur, &m, TL_GRAVITY_MODEL);
	tl_expr_state_copy(base, cur);
	c.pool = &pool;
	c.cur = cur;
	c.base = base;

	CHECK(tl_expr_eval(&c, top, &v, &err) == TL_OK, "a%d: %s", CHAIN, err.text);
	CHECK_REL("a24 = 2^24 k", v, doubling * k, 1e-12);
	CHECK(most_evaluations(&pool) == 1, "a chain of %d: a quantity evaluated %lu times, not once",
	      CHAIN, most_evaluations(&pool));
	tl_expr_eval(&c, top, &v, &err);
	CHECK(pool.memo[0].evaluations == 1, "a0 evaluated again (%lu times) on the same state",
	      pool.memo[0].evaluations);

	/* a new model: every quantity once more, with the new stiffness */
	pendulum(&m, 2 * k);
	tl_expr_state_set(cur, &m, TL_GRAVITY_MODEL);
	CHECK(tl_expr_eval(&c, top, &v, &err) == TL_OK, "a%d after the edit: %s", CHAIN, err.text);
	CHECK_REL("a24 after the stiffness doubled", v, doubling * 2 * k, 1e-12);
	CHECK(most_evaluations(&pool) == 2, "after one edit: a quantity evaluated %lu times, not 2",
	      most_evaluations(&pool));

	/* start(...) has its own state's value: a1 - start(a1) = 2 (2k) - 2 k */
	CHECK(tl_expr_eval(&c, diff, &v, &err) == TL_OK, "rise: %s", err.text);
	CHECK_REL("a1 - start(a1)", v, 2 * k, 1e-12);
	CHECK(pool.memo[1].evaluations == 3, "a1 on the start state: %lu evaluations, not 3",
	      pool.memo[1].evaluations);

	/* a state freed and allocated again (perhaps at the same address) is new */
	tl_expr_state_free(cur);
	cur = NULL;
	CHECK(tl_expr_state_alloc(&grid, TL_EXCITE_Z, &cur, &err) == TL_OK, "state again");
	if (cur == NULL)
		goto done;
	pendulum(&m, 3 * k);
	tl_expr_state_set(cur, &m, TL_GRAVITY_MODEL);
	c.cur = cur;
	CHECK(tl_expr_eval(&c, top, &v, &err) == TL_OK, "a%d on a new state: %s", CHAIN, err.text);
	CHECK_REL("a24 on a new state", v, doubling * 3 * k, 1e-12);
done:
	tl_expr_state_free(cur);
	tl_expr_state_free(base);
	tl_expr_pool_done(&pool);
}

/*
 * sobol_first/sobol_total against a closed form.  The pendulum's omega^2 =
 * (k + Kg) / (J + m a^2) (one joint: K = k + Kg, M = J + m a^2, Kg = -m g a
 * or 0 by the linearisation, independent of k and J) with k uniform on
 * [k1, k2] and J on [J1, J2] is a product g(k) h(J) of independent
 * factors, so (Sobol 1993) V_k = Var g (E h)^2, V_J = (E g)^2 Var h,
 * V_kJ = Var g Var h, S = V_x / V, ST = (V_x + V_kJ) / V, with E h =
 * ln((J2 + c)/(J1 + c)) / (J2 - J1) and E h^2 = (1/(J1 + c) - 1/(J2 + c)) /
 * (J2 - J1), c = m a^2.  Saltelli's design of 4096 base rows estimates
 * them to a few thousandths.
 */
static void
test_sobol(void)
{
	tl_frf_grid grid = { TL_FRF_DEFAULT_F0, TL_FRF_DEFAULT_F1, TL_FRF_DEFAULT_DF };
	tl_expr_state *cur = NULL, *alt = NULL;
	tl_expr_pool pool;
	tl_expr_ctx c = { 0 };
	tl_model m;
	tl_error err;
	const double k1 = 20, k2 = 40, J1 = 0.02, J2 = 0.1;
	const char *expr[4] = { "sobol_first(y, J0.stiffness, 4096)", "sobol_first(y, J0.inertia, 4096)",
				"sobol_total(y, J0.stiffness, 4096)", "sobol_total(y, J0.inertia, 4096)" };
	int root[4], kg, ma2, n;
	double Kg = 0, cm = 0, v;

	pendulum(&m, 30);
	tl_expr_pool_init(&pool);
	CHECK(tl_expr_add_vary(&pool, "J0.stiffness from 20 to 40", &m, "test", 1, NULL, &err) == TL_OK,
	      "@vary J0.stiffness: %s", err.text);
	CHECK(tl_expr_add_vary(&pool, "J0.inertia from 0.02 to 2*0.05", &m, "test", 2, NULL, &err) ==
		      TL_OK, "@vary J0.inertia: %s", err.text);
	CHECK(tl_expr_add_vary(&pool, "J0.inertia from 1 to 2", &m, "test", 3, NULL, &err) != TL_OK,
	      "a value varied twice is refused");
	CHECK(define(&pool, &m, "y", "omega2(1)") >= 0, "y");
	kg = define(&pool, &m, "kg", "Kg(J0,J0)");
	ma2 = define(&pool, &m, "ma2", "M(J0,J0) - J0.inertia");
	for (int i = 0; i < 4; i++)
		CHECK(tl_expr_parse(&pool, expr[i], &m, "test", 1, &root[i], NULL, &err) == TL_OK,
		      "%s: %s", expr[i], err.text);
	CHECK(tl_expr_state_alloc(&grid, TL_EXCITE_Z, &cur, &err) == TL_OK &&
		      tl_expr_state_alloc(&grid, TL_EXCITE_Z, &alt, &err) == TL_OK,
	      "states: %s", err.text);
	if (cur == NULL || alt == NULL || kg < 0 || ma2 < 0)
		goto done;
	tl_expr_state_set(cur, &m, TL_GRAVITY_MODEL);
	c.pool = &pool;
	c.cur = cur;
	c.alt = alt;
	CHECK(tl_expr_eval(&c, kg, &Kg, &err) == TL_OK && tl_expr_eval(&c, ma2, &cm, &err) == TL_OK,
	      "Kg, m a^2: %s", err.text);
	{
		double Eg = (k1 + k2) / 2 + Kg, Vg = (k2 - k1) * (k2 - k1) / 12;
		double Eh = log((J2 + cm) / (J1 + cm)) / (J2 - J1);
		double Eh2 = (1 / (J1 + cm) - 1 / (J2 + cm)) / (J2 - J1), Vh = Eh2 - Eh * Eh;
		double Vk = Vg * Eh * Eh, VJ = Eg * Eg * Vh, VkJ = Vg * Vh, V = Vk + VJ + VkJ;
		double want[4] = { Vk / V, VJ / V, (Vk + VkJ) / V, (VJ + VkJ) / V };

		CHECK(VkJ / V > 0.001, "the closed form has an interaction (%g)", VkJ / V);
		for (int i = 0; i < 4; i++) {
			CHECK(tl_expr_eval(&c, root[i], &v, &err) == TL_OK, "%s: %s", expr[i], err.text);
			CHECK(fabs(v - want[i]) < 0.01, "%s = %.5f, closed form %.5f", expr[i], v,
			      want[i]);
		}
	}
	/* the four indices came from one design: y was evaluated N (k + 2) times */
	n = 4096 * 4;
	CHECK(pool.memo[0].evaluations == (unsigned long)n,
	      "y evaluated %lu times for four indices, not once per run (%d)",
	      pool.memo[0].evaluations, n);
	/* inside with(...) there is no scratch state for the design */
	c.alt = NULL;
	CHECK(tl_expr_eval(&c, root[0], &v, &err) == TL_OK, "a cached index needs no design");
	tl_expr_state_set(cur, &m, TL_GRAVITY_MODEL);
	CHECK(tl_expr_eval(&c, root[0], &v, &err) != TL_OK && strstr(err.text, "cannot go inside"),
	      "a design without a scratch state is refused: %s", err.text);
done:
	tl_expr_state_free(cur);
	tl_expr_state_free(alt);
	tl_expr_pool_done(&pool);
}

/* Every function of the language has its evaluator in its row, and a unique name. */
static void
test_function_table(void)
{
	for (size_t i = 0; i < tl_expr_nfunctions; i++) {
		const tl_expr_function *f = &tl_expr_functions[i];
		CHECK(f->eval != NULL, "function '%s' has no evaluator", f->name);
		CHECK(f->nargs >= -1 && f->nargs <= TL_EXPR_MAXARGS, "function '%s': %d arguments",
		      f->name, f->nargs);
		for (size_t j = 0; j < i; j++)
			CHECK(strcmp(tl_expr_functions[j].name, f->name) != 0,
			      "function '%s' is in the table twice", f->name);
	}
}

/*
 * The shock response with damping against the closed form of a rectangular
 * pulse a0 for T0: the step response -z = (a0/w^2) [1 - e^(-zeta w t) (cos wd t
 * + zeta w/wd sin wd t)], z' = -(a0/wd) e^(-zeta w t) sin wd t, and after T0
 * the same minus the step delayed by T0; x'' = -(2 zeta w z' + w^2 z).
 */
static double
step_z(double a0, double w, double zeta, double t, double *zd)
{
	double wd = w * sqrt(1 - zeta * zeta), e = exp(-zeta * w * t);

	if (t <= 0) {
		*zd = 0;
		return 0;
	}
	*zd = -(a0 / wd) * e * sin(wd * t);
	return -(a0 / (w * w)) * (1 - e * (cos(wd * t) + zeta * w / wd * sin(wd * t)));
}

static void
test_shock_rectangle(void)
{
	static const double zetas[] = { 0.0, 0.05, 0.3, 0.7 };
	static const double fs[] = { 3.0, 11.0, 25.0 };
	const double a0 = 50, T0 = 0.08;
	enum { N = 2001 };
	static double a[N];
	tl_error err;

	for (int i = 0; i < N; i++)
		a[i] = a0;
	for (size_t iz = 0; iz < sizeof zetas / sizeof zetas[0]; iz++)
		for (size_t jf = 0; jf < sizeof fs / sizeof fs[0]; jf++) {
			double zeta = zetas[iz], w = 2 * M_PI * fs[jf];
			double pk = 0, res = 0, trav = 0, tend = T0 + 3 * 2 * M_PI / w;
			tl_expr_shock r;
			char what[96];

			/* during the pulse on [0, T0], after it on [T0, tend] (the absolute
			   acceleration is continuous at T0) */
			for (int j = 0; j <= 400000; j++) {
				int during = j <= 200000;
				double t = during ? T0 * j / 200000.0 : T0 + (tend - T0) * (j - 200000) / 200000.0;
				double zd1, zd2;
				double z = step_z(a0, w, zeta, t, &zd1) - step_z(a0, w, zeta, t - T0, &zd2);
				double acc = fabs(2 * zeta * w * (zd1 - zd2) + w * w * z);
				if (during)
					pk = fmax(pk, acc);
				if (j >= 200000)
					res = fmax(res, acc);
				trav = fmax(trav, -z);
			}
			CHECK(tl_expr_shock_response(a, N, T0 / (N - 1), fs[jf], zeta, &r, &err) == TL_OK,
			      "shock response: %s", err.text);
			snprintf(what, sizeof what, "rectangle primary, f %g, zeta %g", fs[jf], zeta);
			CHECK_ABS(what, r.primary, pk, 1e-5 * a0);
			snprintf(what, sizeof what, "rectangle residual, f %g, zeta %g", fs[jf], zeta);
			CHECK_ABS(what, r.residual, res, 1e-5 * a0);
			snprintf(what, sizeof what, "rectangle travel, f %g, zeta %g", fs[jf], zeta);
			CHECK_REL(what, r.travel, trav, 1e-5);
		}
	/* the undamped rectangle's closed forms: travel 2 a0/w^2 when the pulse
	   lasts past half a period, residual 2 a0 |sin(w T0/2)| */
	{
		tl_expr_shock r;
		double w = 2 * M_PI * 11.0;
		tl_expr_shock_response(a, N, T0 / (N - 1), 11.0, 0, &r, &err);
		CHECK_REL("undamped rectangle travel", r.travel, 2 * a0 / (w * w), 1e-6);
		CHECK_REL("undamped rectangle residual", r.residual, 2 * a0 * fabs(sin(w * T0 / 2)), 1e-6);
	}
	CHECK(tl_expr_shock_response(a, N, T0 / (N - 1), 5, 1.0, &(tl_expr_shock){ 0 }, &err) ==
		      TL_ERR_RANGE, "zeta = 1 is refused");
	CHECK(tl_expr_shock_response(a, N, T0 / (N - 1), -1, 0.1, &(tl_expr_shock){ 0 }, &err) ==
		      TL_ERR_RANGE, "a negative frequency is refused");
}

int
main(void)
{
	test_shock_rectangle();
	test_let_chain();
	test_function_table();
	test_sobol();
	return check_done("test_expr");
}
