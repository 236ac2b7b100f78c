/*
 * check.h - the tests' assertions, GSL-style: one line per failed check
 * with observed and expected values; the exit status decides (77 = skip).
 */
#ifndef TL_CHECK_H
#define TL_CHECK_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int check_failures;
static int check_count;

#define CHECK(cond, ...)                                                        \
	do {                                                                        \
		check_count++;                                                          \
		if (!(cond)) {                                                          \
			check_failures++;                                                   \
			printf("FAIL %s:%d: ", __FILE__, __LINE__);                         \
			printf(__VA_ARGS__);                                                \
			printf("\n");                                                       \
		}                                                                       \
	} while (0)

/* |got - want| <= tol * max(|want|, tiny) */
static inline int
check_rel_(const char *file, int line, const char *what, double got, double want, double tol)
{
	double scale = fabs(want) > 1e-300 ? fabs(want) : 1.0;
	check_count++;
	if (!(fabs(got - want) <= tol * scale)) {
		check_failures++;
		printf("FAIL %s:%d: %s: got %.15g, expected %.15g (rel err %.3g > %.3g)\n", file,
		       line, what, got, want, fabs(got - want) / scale, tol);
		return 0;
	}
	return 1;
}
#define CHECK_REL(what, got, want, tol) check_rel_(__FILE__, __LINE__, what, got, want, tol)

static inline int
check_abs_(const char *file, int line, const char *what, double got, double want, double tol)
{
	check_count++;
	if (!(fabs(got - want) <= tol)) {
		check_failures++;
		printf("FAIL %s:%d: %s: got %.15g, expected %.15g (abs err %.3g > %.3g)\n", file,
		       line, what, got, want, fabs(got - want), tol);
		return 0;
	}
	return 1;
}
#define CHECK_ABS(what, got, want, tol) check_abs_(__FILE__, __LINE__, what, got, want, tol)

/* A path under the source tree ($top_srcdir, else ".."); two buffers in turn,
 * so two paths can be used in one call. */
static inline const char *
srcpath(const char *rel)
{
	static char buf[2][4096];
	static int k;
	const char *top = getenv("top_srcdir");

	k ^= 1;
	snprintf(buf[k], sizeof buf[k], "%s/%s", top ? top : "..", rel);
	return buf[k];
}

static inline int
check_done(const char *name)
{
	printf("%s: %d checks, %d failed\n", name, check_count, check_failures);
	return check_failures ? 1 : 0;
}

#endif
