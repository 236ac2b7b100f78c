/*
 * identify_int.h - private to identify.c (the iteration) and identify_answer.c
 * (the starts' end, the answer rule, the driver): what both use.
 */
#ifndef TL_IDENTIFY_INT_H
#define TL_IDENTIFY_INT_H

#include "identify.h"

#define IDX(i, j, n) ((size_t)(j) * (size_t)(n) + (size_t)(i))

/* A parameter this close (in ln) to a bound is on it. */
#define TL_ID_ON_BOUND 1e-9

/* "k_S2" / "c_T6": the name of parameter i. */
void identify_param_name(const tl_identify *w, int i, char *out, size_t size);
/* Put theta into the tested system's joints. */
void identify_apply_theta(tl_model *sub, const tl_identify *w, const double *theta);
/* theta into analysis a and point pt (identify.c says how): 0, or -1 with why. */
int identify_evaluate(tl_identify *w, const double *theta, tl_analysis *a, tl_id_point *pt,
		      const tl_id_point *ref, tl_error *why);
/* J = dr/dtheta at pt; also d f/d ln p and d zeta/d ln p when jf, jz are given. */
void identify_jacobian(const tl_identify *w, const tl_analysis *a, const tl_id_point *pt,
		       double *J, double jf[][TL_ID_MAX_PARAMS], double jz[][TL_ID_MAX_PARAMS]);
/* SVD of the nr x np matrix A: w->svd_s, w->svd_u (nr x nr), w->svd_vt (np x np). */
tl_status identify_svd(tl_identify *w, const double *A, tl_error *err);

#endif
