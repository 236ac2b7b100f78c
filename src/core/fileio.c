/*
 * fileio.c - whole-file reads and atomic writes (see fileio.h).
 */
#include "config.h"
#include "fileio.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

int
tl_file_exists(const char *path)
{
	struct stat st;

	return stat(path, &st) == 0;
}

int
tl_file_present(const char *path)
{
	struct stat st;

	return lstat(path, &st) == 0;
}

int
tl_file_same(const char *a, const char *b)
{
	struct stat sa, sb;

	return a[0] && b[0] && stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
	       sa.st_ino == sb.st_ino;
}

/* The rest of fp into a malloc'ed, NUL-terminated buffer; closes fp. */
static tl_status
read_stream(FILE *fp, const char *path, char **buf, size_t *len, tl_error *err)
{
	char *b = NULL;
	size_t n = 0, cap = 0;

	for (;;) {
		size_t got;
		if (cap - n < 2) {
			char *grown;
			if (cap >= TL_FILE_MAX_BYTES) {
				free(b);
				fclose(fp);
				return tl_error_at(err, TL_ERR_IO, path, 0,
						   "file larger than %u bytes", TL_FILE_MAX_BYTES);
			}
			cap = cap ? cap * 2 : 8192;
			grown = realloc(b, cap);
			if (grown == NULL) {
				free(b);
				fclose(fp);
				return tl_error_at(err, TL_ERR_NOMEM, path, 0, "out of memory");
			}
			b = grown;
		}
		got = fread(b + n, 1, cap - n - 1, fp);
		n += got;
		if (got == 0)
			break;
	}
	if (ferror(fp)) {
		int e = errno;
		free(b);
		fclose(fp);
		return tl_error_at(err, TL_ERR_IO, path, 0, "read error: %s", strerror(e));
	}
	fclose(fp);
	b[n] = '\0';
	*buf = b;
	*len = n;
	return TL_OK;
}

/* The mode of a new file: that of the regular file it replaces, else 0644 minus the umask. */
static mode_t
new_file_mode(const char *path)
{
	struct stat st;
	mode_t mask;

	if (lstat(path, &st) == 0 && S_ISREG(st.st_mode))
		return st.st_mode & 07777;
	mask = umask(0);
	umask(mask);
	return 0644 & ~mask;
}

const char *
tl_file_base_name(const char *path)
{
	const char *slash = strrchr(path, '/');

	return slash ? slash + 1 : path;
}

int
tl_file_stream(const char *path)
{
	struct stat sb;

	return stat(path, &sb) == 0 && (S_ISCHR(sb.st_mode) || S_ISFIFO(sb.st_mode));
}

tl_status
tl_file_atomic_begin(tl_atomic_file *af, const char *path, int overwrite, tl_error *err)
{
	size_t plen = strlen(path);
	int fd;

	af->fp = NULL;
	af->tmp = NULL;
	af->path = path;
	af->overwrite = overwrite;
	/* a device or a FIFO (/dev/null, /dev/stdout, a pipe's name) is written in
	 * place, as a stream: there is no file to keep or replace, and renaming
	 * a temporary over it would put a regular file where the device was */
	if (tl_file_stream(path)) {
		fd = open(path, O_WRONLY | O_NOCTTY | O_CLOEXEC);
		if (fd < 0 || (af->fp = fdopen(fd, "w")) == NULL) {
			int e = errno;
			if (fd >= 0)
				close(fd);
			return tl_error_at(err, TL_ERR_IO, path, 0, "cannot open: %s", strerror(e));
		}
		return TL_OK;
	}
	if (!overwrite && tl_file_present(path))
		return tl_error_at(err, TL_ERR_IO, path, 0, "%s", TL_FILE_EXISTS_TEXT);
	af->tmp = malloc(plen + sizeof TL_FILE_TMP_SUFFIX + 6);
	if (af->tmp == NULL)
		return tl_error_at(err, TL_ERR_NOMEM, path, 0, "out of memory");
	memcpy(af->tmp, path, plen);
	memcpy(af->tmp + plen, TL_FILE_TMP_SUFFIX "XXXXXX", sizeof TL_FILE_TMP_SUFFIX + 6);
	fd = mkstemp(af->tmp);
	if (fd < 0) {
		int e = errno;
		free(af->tmp);
		af->tmp = NULL;
		return tl_error_at(err, TL_ERR_IO, path, 0, "cannot create temporary file: %s",
				   strerror(e));
	}
	if (fchmod(fd, new_file_mode(path)) != 0 || (af->fp = fdopen(fd, "w")) == NULL) {
		int e = errno;
		close(fd);
		tl_file_atomic_abort(af);
		return tl_error_at(err, TL_ERR_IO, path, 0, "cannot create temporary file: %s",
				   strerror(e));
	}
	return TL_OK;
}

void
tl_file_atomic_abort(tl_atomic_file *af)
{
	if (af->fp != NULL)
		fclose(af->fp);
	if (af->tmp != NULL) {
		unlink(af->tmp);
		free(af->tmp);
	}
	af->fp = NULL;
	af->tmp = NULL;
}

/*
 * The file named from takes the name to: rename (replacing what is there, a
 * symlink included, never following it), or without overwrite link(2) and
 * unlink, so that a name taken meanwhile is still refused; a file system
 * without hard links falls back to a check and a rename.  On failure from
 * is left where it was and *e is the errno (EXDEV: another file system).
 */
static tl_status
take_name(const char *from, const char *to, int overwrite, int *e, tl_error *err)
{
	*e = 0;
	if (!overwrite) {
		if (link(from, to) == 0) {
			unlink(from);
			return TL_OK;
		}
		*e = errno;
		if (*e == EEXIST)
			return tl_error_at(err, TL_ERR_IO, to, 0, "%s", TL_FILE_EXISTS_TEXT);
		if (*e != EPERM && *e != ENOTSUP && *e != ENOSYS && *e != EMLINK)
			return tl_error_at(err, TL_ERR_IO, to, 0, "cannot create: %s",
					   strerror(*e));
		if (tl_file_present(to))
			return tl_error_at(err, TL_ERR_IO, to, 0, "%s", TL_FILE_EXISTS_TEXT);
	}
	if (rename(from, to) == 0)
		return TL_OK;
	*e = errno;
	return tl_error_at(err, TL_ERR_IO, to, 0, "cannot rename into place: %s", strerror(*e));
}

tl_status
tl_file_move(const char *from, const char *to, int overwrite, tl_error *err)
{
	char *buf;
	size_t len;
	tl_status st;
	int e;

	st = take_name(from, to, overwrite, &e, err);
	if (st == TL_OK || e != EXDEV)
		return st;
	st = tl_file_read(from, &buf, &len, err);
	if (st != TL_OK)
		return st;
	st = tl_file_write_atomic(to, buf, len, overwrite, err);
	free(buf);
	if (st == TL_OK)
		unlink(from);
	return st;
}

tl_status
tl_file_atomic_commit(tl_atomic_file *af, tl_error *err)
{
	FILE *fp = af->fp;
	int bad, e = 0;
	tl_status st;

	af->fp = NULL;
	bad = fflush(fp) != 0;
	if (bad)
		e = errno;
	if (!bad && ferror(fp)) {
		bad = 1;
		e = EIO;
	}
	if (!bad && af->tmp != NULL && fsync(fileno(fp)) != 0) {
		bad = 1;
		e = errno;
	}
	if (fclose(fp) != 0 && !bad) {
		bad = 1;
		e = errno;
	}
	if (bad) {
		tl_file_atomic_abort(af);
		return tl_error_at(err, TL_ERR_IO, af->path, 0, "write failed: %s", strerror(e));
	}
	if (af->tmp == NULL)   /* a device or FIFO, written in place */
		return TL_OK;
	st = take_name(af->tmp, af->path, af->overwrite, &e, err);
	if (st == TL_OK) {
		free(af->tmp);
		af->tmp = NULL;
	}
	tl_file_atomic_abort(af); /* on failure: the temporary file */
	return st;
}

tl_status
tl_file_read(const char *path, char **buf, size_t *len, tl_error *err)
{
	FILE *fp;
	struct stat st;

	*buf = NULL;
	*len = 0;
	fp = fopen(path, "rb");
	if (fp == NULL)
		return tl_error_at(err, TL_ERR_IO, path, 0, "cannot open: %s", strerror(errno));
	if (fstat(fileno(fp), &st) == 0 && S_ISDIR(st.st_mode)) {
		fclose(fp);
		return tl_error_at(err, TL_ERR_IO, path, 0, "is a directory");
	}
	return read_stream(fp, path, buf, len, err);
}

tl_status
tl_file_read_regular(const char *path, char **buf, size_t *len, tl_error *err)
{
	FILE *fp;
	struct stat st;
	int fd, fl;

	*buf = NULL;
	*len = 0;
	/* O_NONBLOCK: opening a FIFO with no writer returns at once */
	fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
	if (fd < 0)
		return tl_error_at(err, TL_ERR_IO, path, 0, "cannot open: %s", strerror(errno));
	if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
		close(fd);
		return tl_error_at(err, TL_ERR_IO, path, 0, "not a regular file");
	}
	fl = fcntl(fd, F_GETFL);
	if (fl >= 0)
		fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
	fp = fdopen(fd, "rb");
	if (fp == NULL) {
		int e = errno;
		close(fd);
		return tl_error_at(err, TL_ERR_IO, path, 0, "cannot open: %s", strerror(e));
	}
	return read_stream(fp, path, buf, len, err);
}

tl_status
tl_file_save_formatted(const void *obj, tl_format_fn format, const char *template_path,
		       const char *path, int overwrite, tl_error *err)
{
	char *tpl = NULL, *text;
	size_t len;
	tl_error ignored;
	tl_status st;

	if (template_path && template_path[0] &&
	    tl_file_read_regular(template_path, &tpl, &len, &ignored) != TL_OK)
		tpl = NULL;
	st = format(obj, tpl, &text, err);
	free(tpl);
	if (st != TL_OK)
		return st;
	st = tl_file_write_atomic(path, text, strlen(text), overwrite, err);
	free(text);
	return st;
}

/* 1 when name is base TL_FILE_TMP_SUFFIX and mkstemp's six letters or digits. */
static int
is_own_temporary(const char *name, const char *base)
{
	size_t bl = strlen(base), sl = sizeof TL_FILE_TMP_SUFFIX - 1;

	if (strncmp(name, base, bl) != 0 || strncmp(name + bl, TL_FILE_TMP_SUFFIX, sl) != 0)
		return 0;
	name += bl + sl;
	for (int i = 0; i < 6; i++)
		if (!isalnum((unsigned char)name[i]))
			return 0;
	return name[6] == '\0';
}

int
tl_file_remove_stale(const char *path, double min_age_s)
{
	char dir[PATH_MAX], full[PATH_MAX];
	const char *slash = strrchr(path, '/'), *base = tl_file_base_name(path);
	size_t dl = slash ? (size_t)(slash - path) : 0;
	time_t now = time(NULL);
	DIR *d;
	struct dirent *e;
	int removed = 0;

	if (base[0] == '\0' || dl + 1 >= sizeof dir)
		return 0;
	if (slash) {
		memcpy(dir, path, dl ? dl : 1);   /* "/name": the root */
		dir[dl ? dl : 1] = '\0';
	} else {
		snprintf(dir, sizeof dir, ".");
	}
	d = opendir(dir);
	if (d == NULL)
		return 0;
	while ((e = readdir(d)) != NULL) {
		struct stat st;
		int n;
		if (!is_own_temporary(e->d_name, base))
			continue;
		n = snprintf(full, sizeof full, "%s/%s", dir, e->d_name);
		if (n < 0 || (size_t)n >= sizeof full)
			continue;
		/* our own regular files only, and not a save in progress */
		if (lstat(full, &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != geteuid() ||
		    difftime(now, st.st_mtime) < min_age_s)
			continue;
		if (unlink(full) == 0)
			removed++;
	}
	closedir(d);
	return removed;
}

tl_status
tl_file_write_atomic(const char *path, const char *data, size_t len, int overwrite,
		     tl_error *err)
{
	tl_atomic_file af;
	tl_status st;

	st = tl_file_atomic_begin(&af, path, overwrite, err);
	if (st != TL_OK)
		return st;
	if (len > 0 && fwrite(data, 1, len, af.fp) != len) {
		int e = errno;
		tl_file_atomic_abort(&af);
		return tl_error_at(err, TL_ERR_IO, path, 0, "write failed: %s", strerror(e));
	}
	return tl_file_atomic_commit(&af, err);
}

tl_status
tl_text_check_nul(const char *buf, size_t len, const char *filename, tl_error *err)
{
	const char *nul = memchr(buf, '\0', len);
	int line = 1;

	if (nul == NULL)
		return TL_OK;
	for (const char *p = buf; p < nul; p++)
		line += *p == '\n';
	return tl_error_at(err, TL_ERR_SYNTAX, filename, line, "NUL byte in a text file");
}
