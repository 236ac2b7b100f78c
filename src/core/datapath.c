/*
 * datapath.c - locate shipped data files (see datapath.h).
 */
#include "config.h"
#include "datapath.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef TL_PKGDATADIR
#define TL_PKGDATADIR "/usr/local/share/torsolab"
#endif
#ifndef TL_SRCDATADIR
#define TL_SRCDATADIR ""
#endif
#ifndef TL_SRCLESSONSDIR
#define TL_SRCLESSONSDIR ""
#endif
#ifndef TL_BUILDDIR
#define TL_BUILDDIR ""
#endif

/* Bytes of the "looked in" list of a not-found message. */
#define WHERE_MAX 1024

static int
is_dir(const char *p)
{
	struct stat st;

	return p && *p && stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

static int
is_file(const char *p)
{
	struct stat st;

	return stat(p, &st) == 0 && S_ISREG(st.st_mode);
}

/*
 * 1 when this program runs from the build tree (its executable under
 * TL_BUILDDIR: ./src/torsolab, the tests), the only case in which the
 * source tree's data/ and lessons/ are searched.  An installed copy must
 * not read them: they may have changed or gone since, or another user may
 * have put files where the build tree was.  Linux's /proc/self/exe; where
 * it cannot be read, the program counts as installed.
 */
static int
running_uninstalled(void)
{
	static int known = 0, uninstalled = 0;

	if (!known) {
		char exe[PATH_MAX], build[PATH_MAX];
		ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
		known = 1;
		if (n > 0 && TL_BUILDDIR[0] != '\0' && realpath(TL_BUILDDIR, build) != NULL) {
			size_t b = strlen(build);
			exe[n] = '\0';
			uninstalled = strncmp(exe, build, b) == 0 && exe[b] == '/';
		}
	}
	return uninstalled;
}

static const char *
source_dir(const char *dir)
{
	return running_uninstalled() ? dir : "";
}

int
tl_data_dirs(const char **dirs, int max)
{
	const char *cand[3];
	int n = 0;

	cand[0] = getenv("TORSOLAB_DATADIR");
	cand[1] = TL_PKGDATADIR;
	cand[2] = source_dir(TL_SRCDATADIR);
	for (int i = 0; i < 3 && n < max; i++) {
		int seen = 0;
		if (!cand[i] || !*cand[i])
			continue;
		for (int j = 0; j < n; j++)
			seen |= strcmp(dirs[j], cand[i]) == 0;
		if (!seen)
			dirs[n++] = cand[i];
	}
	return n;
}

static int
try_name(const char *dir, const char *kind, const char *name, char *out, size_t size)
{
	static const char *const ext[] = { "", ".ini", ".txt", ".csv" };

	for (size_t e = 0; e < sizeof ext / sizeof ext[0]; e++) {
		int w;
		if (kind && *kind)
			w = snprintf(out, size, "%s/%s/%s%s", dir, kind, name, ext[e]);
		else
			w = snprintf(out, size, "%s/%s%s", dir, name, ext[e]);
		if (w > 0 && (size_t)w < size && is_file(out))
			return 1;
	}
	return 0;
}

/* dir/kind (dir itself when kind is NULL) into out when it is a directory; name unused. */
static int
try_dir(const char *dir, const char *kind, const char *name, char *out, size_t size)
{
	int w = kind ? snprintf(out, size, "%s/%s", dir, kind) : snprintf(out, size, "%s", dir);

	(void)name;
	return w > 0 && (size_t)w < size && is_dir(out);
}

/*
 * Probe DIR/kind for each data directory in order, then, for lessons, the
 * source tree's lessons/ itself (kind NULL); the first probe that finds
 * (1) leaves its path in out.  Otherwise 0, and where (wsize bytes) lists
 * the places looked in, cut to fit.
 */
static int
search(const char *kind, const char *name,
       int (*probe)(const char *dir, const char *kind, const char *name, char *out, size_t size),
       char *out, size_t size, char *where, size_t wsize)
{
	const char *dirs[3];
	int n = tl_data_dirs(dirs, 3);
	size_t used = 0;

	where[0] = '\0';
	for (int i = 0; i < n; i++) {
		if (probe(dirs[i], kind, name, out, size))
			return 1;
		used += (size_t)snprintf(where + used, used < wsize ? wsize - used : 0, "%s%s/%s",
					 i ? ", " : "", dirs[i], kind);
		if (used >= wsize)
			used = wsize - 1;
	}
	if (strcmp(kind, "lessons") == 0 && source_dir(TL_SRCLESSONSDIR)[0] != '\0') {
		if (probe(TL_SRCLESSONSDIR, NULL, name, out, size))
			return 1;
		snprintf(where + used, used < wsize ? wsize - used : 0, ", %s", TL_SRCLESSONSDIR);
	}
	return 0;
}

tl_status
tl_data_find(const char *kind, const char *name, const char *base, char *out, size_t size,
	     tl_error *err)
{
	char where[WHERE_MAX];

	if (name == NULL || *name == '\0')
		return tl_error_set(err, TL_ERR_NOTFOUND, "empty %s name", kind);
	if (strchr(name, '/') != NULL) {
		if (base && *base && name[0] != '/') {
			/* relative to the file that names it, and only there: the same
			 * lesson or model must not read another file when it is run
			 * from another directory */
			int w = snprintf(out, size, "%s/%s", base, name);
			if (w <= 0 || (size_t)w >= size)
				return tl_error_set(err, TL_ERR_RANGE, "%s: path too long", name);
			if (!is_file(out))
				return tl_error_set(err, TL_ERR_NOTFOUND,
						    "%s: no such file (a relative path is taken from "
						    "the directory of the file that names it: %s)",
						    name, base);
			return TL_OK;
		}
		if ((size_t)snprintf(out, size, "%s", name) >= size)
			return tl_error_set(err, TL_ERR_RANGE, "%s: path too long", name);
		return TL_OK;
	}
	if (base && *base) {
		if (try_name(base, NULL, name, out, size))
			return TL_OK;
	}
	if (search(kind, name, try_name, out, size, where, sizeof where))
		return TL_OK;
	return tl_error_set(err, TL_ERR_NOTFOUND,
			    "%s: no such file, and no shipped one of that name (looked in %s)", name,
			    where);
}

/* 1 when the real path of file lies below the real path of dir. */
static int
inside(const char *file_real, const char *dir)
{
	char d[PATH_MAX];
	size_t n;

	if (dir == NULL || dir[0] == '\0' || realpath(dir, d) == NULL)
		return 0;
	n = strlen(d);
	return strncmp(file_real, d, n) == 0 && (file_real[n] == '/' || n == 1);
}

int
tl_data_is_shipped(const char *path)
{
	const char *dirs[3];
	char real[PATH_MAX];
	int n;

	if (path == NULL || path[0] == '\0' || realpath(path, real) == NULL)
		return 0;
	n = tl_data_dirs(dirs, 3);
	for (int i = 0; i < n; i++)
		if (inside(real, dirs[i]))
			return 1;
	return inside(real, source_dir(TL_SRCLESSONSDIR));
}

tl_status
tl_data_kind_dir(const char *kind, char *out, size_t size, tl_error *err)
{
	char where[WHERE_MAX];

	if (search(kind, NULL, try_dir, out, size, where, sizeof where))
		return TL_OK;
	return tl_error_set(err, TL_ERR_NOTFOUND, "no %s directory (looked in %s)", kind, where);
}
