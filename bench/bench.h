/*
 * bench.h - a median-of-N wall-clock timer for the benchmarks (make bench).
 * Medians, not means: one descheduled run must not move the figure.
 */
#ifndef TL_BENCH_H
#define TL_BENCH_H

#include <stdlib.h>
#include <time.h>

static inline double
bench_now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/*
 * The calling thread's CPU time, s: on a shared machine (more runnable
 * processes than cores) the wall clock also counts the time others had
 * the core; this does not (caches and memory bandwidth are still shared).
 */
static inline double
bench_cpu_now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int
bench_cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* Median of n samples (sorts them in place). */
static inline double
bench_median(double *t, int n)
{
	qsort(t, (size_t)n, sizeof *t, bench_cmp);
	return n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
}

#endif
