/*
 * datapath.h - where shipped data (models, targets, seats, pulses, lessons)
 * are found, installed or not.
 *
 * A bare name ("seated-torso", "seated-torso.ini") is looked up in KIND/
 * under, in order: $TORSOLAB_DATADIR, the installed data directory
 * (pkgdatadir, fixed by configure), and, only when the program runs from
 * its build tree, the source tree's data/ (so an uninstalled build works;
 * an installed copy never reads the tree it was built from).  A name with a '/' is a path and is used as is;
 * with a `base` directory (the directory of the file that names it: a
 * model's for the targets it names, a lesson's for its model) a relative
 * one is taken from base alone, never from the current directory.  A bare
 * name is looked up in base first, then as above.  Lessons live in the source tree's
 * top-level lessons/ (not data/lessons/), which is searched last for them.
 */
#ifndef TL_DATAPATH_H
#define TL_DATAPATH_H

#include <stddef.h>
#include "status.h"

/* The default model's file name under models/. */
#define TL_DEFAULT_MODEL "seated-torso.ini"

/*
 * Resolve name of kind ("models", "targets", "seats", "pulses", "lessons")
 * into out.  Tries name, then name + ".ini" (and ".txt" for lessons).
 * Fails with TL_ERR_NOTFOUND and a message listing where it looked.
 */
tl_status tl_data_find(const char *kind, const char *name, const char *base, char *out,
		       size_t size, tl_error *err);

/*
 * The first existing directory holding data of `kind` (DIR/KIND for each
 * data directory in order; for "lessons" then the source tree's lessons/).
 * TL_ERR_NOTFOUND, listing where it looked, when none exists.
 */
tl_status tl_data_kind_dir(const char *kind, char *out, size_t size, tl_error *err);

/*
 * 1 when the file at path lies inside a directory of shipped data (one of
 * tl_data_dirs, or the source tree's lessons/ when searched): a file every
 * user of the installation reads as a default, which the application does
 * not save over without asking.  0 otherwise, and when path does not exist.
 */
int tl_data_is_shipped(const char *path);

/*
 * The directories searched, in order, NULL-terminated list written to dirs
 * (at most max entries).  Returns the count.
 */
int tl_data_dirs(const char **dirs, int max);

#endif
