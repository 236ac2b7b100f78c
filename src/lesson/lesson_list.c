/*
 * lesson_list.c - the lessons directory (lesson.h): the list the menu and
 * `torsolab lesson` show (NN-name.txt files in name order, titles and
 * learning objectives read from their @lesson and @objective lines without
 * parsing the rest), and a lesson found by its number, its name or a path.
 */
#include "config.h"
#include "lesson.h"
#include "../core/datapath.h"
#include "../core/strbuf.h"

#include <ctype.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

tl_status
tl_lesson_dir(char *out, size_t size, tl_error *err)
{
	return tl_data_kind_dir("lessons", out, size, err);
}

static int
cmp_entries(const void *a, const void *b)
{
	return strcmp(((const tl_lesson_entry *)a)->name, ((const tl_lesson_entry *)b)->name);
}

/*
 * The @lesson title and the @objective lines of a file, without parsing the
 * rest: the header ends at the first @task at the latest.
 */
static void
quick_header(const char *path, tl_lesson_entry *e)
{
	FILE *fp = fopen(path, "r");
	char line[TL_TITLE_MAX + TL_OBJECTIVE_MAX + 16];
	size_t used = 0;

	e->title[0] = '\0';
	e->objectives[0] = '\0';
	if (fp == NULL)
		return;
	while (fgets(line, sizeof line, fp)) {
		char *nl = strchr(line, '\n');
		if (nl)
			*nl = '\0';
		if (strncmp(line, "@task", 5) == 0)
			break;
		if (strncmp(line, "@lesson", 7) == 0 && isspace((unsigned char)line[7]) &&
		    e->title[0] == '\0') {
			snprintf(e->title, sizeof e->title, "%s", tl_str_trim(line + 8));
		} else if (strncmp(line, "@objective", 10) == 0 &&
			   isspace((unsigned char)line[10])) {
			const char *o = tl_str_trim(line + 11);
			size_t n = strlen(o);
			if (n > 0 && used + n + 2 <= sizeof e->objectives) {
				memcpy(e->objectives + used, o, n);
				used += n;
				e->objectives[used++] = '\n';
				e->objectives[used] = '\0';
			}
		}
		if (nl == NULL) {	/* a line longer than the buffer: skip its rest */
			int ch;
			while ((ch = fgetc(fp)) != EOF && ch != '\n')
				;
		}
	}
	fclose(fp);
}

int
tl_lesson_list(const char *dir, tl_lesson_entry *out, int max, tl_error *err)
{
	DIR *d = opendir(dir);
	struct dirent *de;
	int n = 0;

	if (d == NULL) {
		tl_error_set(err, TL_ERR_IO, "%s: cannot open the lessons directory", dir);
		return -1;
	}
	while ((de = readdir(d)) != NULL && n < max) {
		size_t len = strlen(de->d_name);
		tl_lesson_entry *e = &out[n];
		struct stat sb;
		if (len < 5 || strcmp(de->d_name + len - 4, ".txt") != 0 || de->d_name[0] == '.' ||
		    len - 4 >= sizeof e->name)
			continue;
		if ((size_t)snprintf(e->path, sizeof e->path, "%s/%s", dir, de->d_name) >=
			    sizeof e->path ||
		    stat(e->path, &sb) != 0 || !S_ISREG(sb.st_mode))
			continue;
		memcpy(e->name, de->d_name, len - 4);
		e->name[len - 4] = '\0';
		e->number = isdigit((unsigned char)e->name[0]) ? atoi(e->name) : -1;
		quick_header(e->path, e);
		n++;
	}
	closedir(d);
	qsort(out, (size_t)n, sizeof *out, cmp_entries);
	return n;
}

tl_status
tl_lesson_find(const char *spec, char *path, size_t size, tl_error *err)
{
	char dir[TL_PATH_MAX], want[TL_NAME_MAX];
	tl_lesson_entry list[128];
	struct stat sb;
	int n, number = -1;
	size_t len;
	tl_status st;

	/* a path; or, as for models and seats (torsolab(1), ENVIRONMENT), a bare
	 * name that is a file in the current directory -- but not a number,
	 * which names a lesson of the course */
	if (strchr(spec, '/') != NULL ||
	    (spec[strspn(spec, "0123456789")] != '\0' && stat(spec, &sb) == 0 &&
	     S_ISREG(sb.st_mode))) {
		if ((size_t)snprintf(path, size, "%s", spec) >= size)
			return tl_error_set(err, TL_ERR_RANGE, "%s: path too long", spec);
		return TL_OK;
	}
	if ((st = tl_lesson_dir(dir, sizeof dir, err)) != TL_OK)
		return st;
	n = tl_lesson_list(dir, list, (int)(sizeof list / sizeof list[0]), err);
	if (n < 0)
		return err ? err->status : TL_ERR_IO;
	snprintf(want, sizeof want, "%s", spec);
	len = strlen(want);
	if (len > 4 && strcmp(want + len - 4, ".txt") == 0)
		want[len - 4] = '\0';
	if (want[0] && strspn(want, "0123456789") == strlen(want))
		number = atoi(want);
	for (int i = 0; i < n; i++) {
		const char *nm = list[i].name, *dash = strchr(nm, '-');
		if ((number >= 0 && list[i].number == number) || strcmp(nm, want) == 0 ||
		    (list[i].number >= 0 && dash && strcmp(dash + 1, want) == 0)) {
			if ((size_t)snprintf(path, size, "%s", list[i].path) >= size)
				return tl_error_set(err, TL_ERR_RANGE, "%s: path too long", list[i].path);
			return TL_OK;
		}
	}
	return tl_error_set(err, TL_ERR_NOTFOUND,
			    "no lesson '%s' in %s ('torsolab lesson' lists them)", spec, dir);
}
