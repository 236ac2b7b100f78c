/*
 * dense.c - Cholesky and LU solves of small dense row-major systems
 * (dense.h).  Element (i, j) of an n x n matrix is A[i * n + j].
 */
#include "config.h"
#include "dense.h"

#include <math.h>

/*
 * The factorisation and the solve are written once (chol_factor,
 * chol_apply) and inlined into a copy for each small size the rear impact
 * uses (its occupant: 5 to 12 coordinates), where the bounds are constants
 * and the compiler unrolls and schedules the loops; the arithmetic and its
 * order are the same in every copy, so the same bits (tests/test_dense).
 * Both are chains of dependent operations on a 10 x 10 matrix in every
 * evaluation of the equations, the general loop's bookkeeping a good part
 * of their time.
 */
static TL_ALWAYS_INLINE int
chol_factor(int n, double *A)
{
	for (int j = 0; j < n; j++) {
		double s = A[j * n + j], r;
		/* L_jj^2 = A_jj - sum_k<j L_jk^2 */
		for (int k = 0; k < j; k++)
			s -= A[j * n + k] * A[j * n + k];
		if (!(s > 0.0))
			return -1;
		r = 1.0 / sqrt(s);
		A[j * n + j] = r;
		/* L_ij = (A_ij - sum_k<j L_ik L_jk) / L_jj, i > j */
		for (int i = j + 1; i < n; i++) {
			double t = A[i * n + j];
			for (int k = 0; k < j; k++)
				t -= A[i * n + k] * A[j * n + k];
			A[i * n + j] = t * r;
		}
	}
	return 0;
}

static TL_ALWAYS_INLINE void
chol_apply(int n, const double *L, double *b)
{
	/* b = L\b (forward) */
	for (int i = 0; i < n; i++) {
		double s = b[i];
		for (int k = 0; k < i; k++)
			s -= L[i * n + k] * b[k];
		b[i] = s * L[i * n + i];
	}
	/* b = L^T\b (backward) */
	for (int i = n - 1; i >= 0; i--) {
		double s = b[i];
		for (int k = i + 1; k < n; k++)
			s -= L[k * n + i] * b[k];
		b[i] = s * L[i * n + i];
	}
}

#define DENSE_SIZES(X) X(5) X(6) X(7) X(8) X(9) X(10) X(11) X(12)

int
tl_dense_chol_factor(int n, double *A)
{
	switch (n) {
#define DENSE_CASE(N) \
	case N: \
		return chol_factor(N, A);
		DENSE_SIZES(DENSE_CASE)
#undef DENSE_CASE
	default:
		return chol_factor(n, A);
	}
}

void
tl_dense_chol_apply(int n, const double *L, double *b)
{
	switch (n) {
#define DENSE_CASE(N) \
	case N: \
		chol_apply(N, L, b); \
		return;
		DENSE_SIZES(DENSE_CASE)
#undef DENSE_CASE
	default:
		chol_apply(n, L, b);
	}
}

int
tl_dense_chol_solve(int n, double *A, double *b)
{
	if (tl_dense_chol_factor(n, A) != 0)
		return -1;
	tl_dense_chol_apply(n, A, b);
	return 0;
}

int
tl_dense_lu_solve(int n, double *A, double *b)
{
	for (int c = 0; c < n; c++) {
		int p = c;
		/* pivot: the largest |A_rc| at or below the diagonal */
		for (int r = c + 1; r < n; r++)
			if (fabs(A[r * n + c]) > fabs(A[p * n + c]))
				p = r;
		if (!(fabs(A[p * n + c]) > 0.0))
			return -1;
		if (p != c) {
			double t;
			for (int j = 0; j < n; j++) {
				t = A[c * n + j];
				A[c * n + j] = A[p * n + j];
				A[p * n + j] = t;
			}
			t = b[c];
			b[c] = b[p];
			b[p] = t;
		}
		/* eliminate below the pivot, on A and b alike */
		for (int r = c + 1; r < n; r++) {
			double f = A[r * n + c] / A[c * n + c];
			for (int j = c; j < n; j++)
				A[r * n + j] -= f * A[c * n + j];
			b[r] -= f * b[c];
		}
	}
	/* x = U\b */
	for (int r = n - 1; r >= 0; r--) {
		double s = b[r];
		for (int j = r + 1; j < n; j++)
			s -= A[r * n + j] * b[j];
		b[r] = s / A[r * n + r];
	}
	return 0;
}
