/*
 * pulse_int.h - private to pulse.c and pulse_read.c: what the shapes share
 * with the readers.
 */
#ifndef TL_PULSE_INT_H
#define TL_PULSE_INT_H

#include <stddef.h>

/* The shape names, comma-separated, into buf (for "unknown shape" errors). */
void tl_pulse_shape_list(char *buf, size_t size);

#endif
