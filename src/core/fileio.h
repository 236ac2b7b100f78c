/*
 * fileio.h - whole-file reads and atomic writes.
 *
 * Saving never loses data: the text goes to a temporary file in the target's
 * directory (mkstemp), is flushed to disk (fsync), and only then renamed over
 * the target, so a crash leaves either the old file or the new one.
 */
#ifndef TL_FILEIO_H
#define TL_FILEIO_H

#include <stddef.h>
#include <stdio.h>
#include "status.h"

/* Largest file read (bytes). */
#define TL_FILE_MAX_BYTES (64u << 20)

/*
 * Read a whole file into a malloc'ed, NUL-terminated buffer.  *len excludes
 * the terminator.  Errors: "PATH: cannot open: ..." etc.
 */
tl_status tl_file_read(const char *path, char **buf, size_t *len, tl_error *err);

/*
 * The text files' check: a NUL byte in buf[0..len) is an error "FILE:LINE:
 * NUL byte in a text file" (TL_ERR_SYNTAX) at its line, for a reader that
 * would otherwise take it as the end of its text.  TL_OK without one.
 */
tl_status tl_text_check_nul(const char *buf, size_t len, const char *filename, tl_error *err);

/*
 * Write len bytes to path atomically (tl_file_atomic_begin, fwrite,
 * tl_file_atomic_commit).  When overwrite is 0 and the name is taken
 * (tl_file_present: a symlink counts, even a dangling one), fails with
 * TL_ERR_IO and "PATH: exists (not overwritten)".  A symlink at path is
 * replaced by the new file, never written through.  The new file gets mode
 * 0644 minus the umask, or the mode of the regular file it replaces.  On any
 * failure (a full disk) the old file is left as it was and no temporary
 * file remains.  A character device or FIFO at path (/dev/null, /dev/stdout,
 * a named pipe) is written in place as a stream, without overwrite: there
 * is nothing to replace, and a rename would put a file where it was.
 */
tl_status tl_file_write_atomic(const char *path, const char *data, size_t len, int overwrite,
			       tl_error *err);

/*
 * tl_file_read for a file that must be a regular one (the recovery file):
 * opened without blocking (O_NONBLOCK, so a FIFO with no writer cannot hang
 * the caller), then anything but a regular file is refused with
 * "PATH: not a regular file".
 */
tl_status tl_file_read_regular(const char *path, char **buf, size_t *len, tl_error *err);

/*
 * A formatter of an object's file text: over template_text (the file the
 * object was read from, its comments and order kept) or fresh when it is
 * NULL; *out malloc'ed.  tl_model_format and tl_seat_format, through an
 * adapter each.
 */
typedef tl_status (*tl_format_fn)(const void *obj, const char *template_text, char **out,
				  tl_error *err);

/*
 * Save obj to path atomically (tl_file_write_atomic's rules) in the text
 * format gives it over the file at template_path (NULL or "": none; a
 * template that cannot be read as a regular file, tl_file_read_regular, is
 * taken as none, so a FIFO there cannot block a save).  The one save path of
 * models and seats.
 */
tl_status tl_file_save_formatted(const void *obj, tl_format_fn format, const char *template_path,
				 const char *path, int overwrite, tl_error *err);

/* The text of the error for a taken name ("PATH: exists (not overwritten)"). */
#define TL_FILE_EXISTS_TEXT "exists (not overwritten)"

/* The temporary of tl_file_write_atomic: PATH TL_FILE_TMP_SUFFIX and mkstemp's six letters. */
#define TL_FILE_TMP_SUFFIX ".tmp."

/*
 * Remove the temporaries that tl_file_write_atomic(path) left behind when it
 * was killed between mkstemp and rename: the regular files of path's
 * directory named exactly path TL_FILE_TMP_SUFFIX XXXXXX, owned by this user
 * and last written at least min_age_s seconds ago (younger ones may be a
 * save in progress by another process).  Returns how many were removed.
 */
int tl_file_remove_stale(const char *path, double min_age_s);


/*
 * An atomic write streamed through a FILE, for output too large to build in
 * memory first (impact --csv).  Embedded by value:
 *
 *     tl_atomic_file af;
 *     if (tl_file_atomic_begin(&af, path, overwrite, &err) != TL_OK) ...;
 *     fprintf(af.fp, ...);                        any stdio writes
 *     st = tl_file_atomic_commit(&af, &err);      or tl_file_atomic_abort(&af)
 *
 * begin refuses a taken name when overwrite is 0 (as tl_file_write_atomic)
 * and opens a temporary file beside path (PATH.tmp.XXXXXX, mode as above).
 * commit flushes, checks ferror, fsyncs and closes it, then renames it over
 * path (without overwrite: link(2), so a name taken meanwhile is still
 * refused); on any failure it removes the temporary file and path is
 * untouched.  abort removes the temporary file.  After either, af holds
 * nothing (abort again is a no-op).
 */
typedef struct tl_atomic_file {
	FILE *fp;          /* write here between begin and commit */
	char *tmp;         /* the temporary file's name (malloc'ed) */
	const char *path;  /* the target (the caller's string, kept until commit) */
	int overwrite;
} tl_atomic_file;

tl_status tl_file_atomic_begin(tl_atomic_file *af, const char *path, int overwrite,
			       tl_error *err);
tl_status tl_file_atomic_commit(tl_atomic_file *af, tl_error *err);
void tl_file_atomic_abort(tl_atomic_file *af);

/*
 * Give the file from the name to, with tl_file_write_atomic's rules: when
 * overwrite is 0 a taken name is refused (TL_FILE_EXISTS_TEXT), even one
 * taken while this runs; a symlink at to is replaced, never followed.  On
 * the same file system a rename (or link), across file systems an atomic
 * copy, then from is removed.  On failure to is untouched and from stays.
 */
tl_status tl_file_move(const char *from, const char *to, int overwrite, tl_error *err);

/* 1 if path exists (any type, a symlink followed), else 0. */
int tl_file_exists(const char *path);

/*
 * 1 if the name path is taken: a file of any type, or a symlink even when
 * it points nowhere (lstat), else 0.  The test of a write that must not
 * replace anything.
 */
int tl_file_present(const char *path);

/*
 * 1 if path is a character device or a FIFO (stat, a symlink followed): an
 * output written in place as a stream, which replaces nothing (so needs no
 * --force), else 0.
 */
int tl_file_stream(const char *path);

/* The last component of path: what follows its last '/', or path itself. */
const char *tl_file_base_name(const char *path);

/* 1 if a and b both exist and are the same file (device and inode), else 0. */
int tl_file_same(const char *a, const char *b);

#endif
