/*
 * gnuplot_int.h - private to gnuplot.c (the script and data) and
 * gnuplot_run.c (running gnuplot on them).
 */
#ifndef TL_GNUPLOT_INT_H
#define TL_GNUPLOT_INT_H

#include "gnuplot.h"

#define FILE_NAME "figure"   /* the bare name of the files in the temporary directory */

/* A known figure format and a size within TL_GP_MIN_SIZE..TL_GP_MAX_SIZE: TL_OK, or the error. */
tl_status gp_check_opts(const tl_gp_opts *o, tl_error *err);

#endif
