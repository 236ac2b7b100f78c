/*
 * csv.c - the CSV field splitter and the unit-suffix table (rules: csv.h).
 */
#include "config.h"
#include "csv.h"
#include "units.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <stddef.h>
#include <string.h>
#include <strings.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static int
is_blank(char c)
{
	return c == ' ' || c == '\t';
}

int
tl_csv_split(char *line, char **field, int max, unsigned flags)
{
	int n = 0, trim = (flags & TL_CSV_TRIM) != 0, write = field != NULL;
	char *p = line;

	for (;;) {
		char *start, *w, *end;

		if (trim)
			while (is_blank(*p))
				p++;
		if (write && n == max)
			return TL_CSV_ETOOMANY;
		if ((flags & TL_CSV_QUOTES) && *p == '"') {
			start = w = ++p;
			for (;;) {
				if (*p == '\0')
					return TL_CSV_EQUOTE;
				if (*p == '"' && p[1] == '"') {
					if (write)
						*w = '"';
					w++;
					p += 2;
				} else if (*p == '"') {
					p++;
					break;
				} else {
					if (write)
						*w = *p;
					w++;
					p++;
				}
			}
			if (trim)
				while (is_blank(*p) || *p == '\r')
					p++;
			if (*p != ',' && *p != '\0')
				return TL_CSV_EQUOTE;
		} else {
			start = p;
			while (*p && *p != ',')
				p++;
			w = p;
			if (trim)
				while (w > start && (is_blank(w[-1]) || w[-1] == '\r'))
					w--;
		}
		end = p;
		if (write)
			field[n] = start;
		n++;
		if (*end == '\0') {
			if (write)
				*w = '\0';
			return n;
		}
		if (write)
			*w = '\0';
		p = end + 1;
	}
}

typedef struct unit_suffix {
	const char *suffix;
	double to_si;
} unit_suffix;

/* The one unit table: each quantity's suffixes and their factors to SI. */
static const unit_suffix suffixes[TL_Q_NQUANTITIES][3] = {
	[TL_Q_ACCELERATION] = { { "m_s2", 1.0 }, { "g", TL_STANDARD_GRAVITY }, { NULL, 0 } },
	[TL_Q_LENGTH] = { { "m", 1.0 }, { "mm", 1e-3 }, { NULL, 0 } },
	[TL_Q_VELOCITY] = { { "m_s", 1.0 }, { "mm_s", 1e-3 }, { NULL, 0 } },
	[TL_Q_ANGLE] = { { "rad", 1.0 }, { "deg", M_PI / 180.0 }, { NULL, 0 } },
	[TL_Q_TIME] = { { "s", 1.0 }, { "ms", 1e-3 }, { NULL, 0 } },
};

double
tl_csv_unit(const char *name, const char *base, tl_quantity q, unsigned flags)
{
	int anycase = (flags & TL_CSV_ANYCASE) != 0;
	size_t n = strlen(name);

	if ((unsigned)q >= TL_Q_NQUANTITIES)
		return 0;
	if (base != NULL) {
		size_t b = strlen(base);
		if ((anycase ? strncasecmp(name, base, b) : strncmp(name, base, b)) != 0 ||
		    name[b] != '_')
			return 0;
		for (int i = 0; suffixes[q][i].suffix; i++) {
			const char *s = suffixes[q][i].suffix;
			if ((anycase ? strcasecmp(name + b + 1, s) : strcmp(name + b + 1, s)) == 0)
				return suffixes[q][i].to_si;
		}
		return 0;
	}
	for (int i = 0; suffixes[q][i].suffix; i++) {
		const char *s = suffixes[q][i].suffix;
		size_t m = strlen(s);
		if (n > m + 1 && name[n - m - 1] == '_' &&
		    (anycase ? strcasecmp(name + n - m, s) : strcmp(name + n - m, s)) == 0)
			return suffixes[q][i].to_si;
	}
	return 0;
}

void
tl_csv_put_text(FILE *fp, const char *s)
{
	if (strpbrk(s, ",\"\n\r") == NULL) {
		fputs(s, fp);
		return;
	}
	fputc('"', fp);
	for (; *s; s++) {
		if (*s == '"')
			fputc('"', fp);
		fputc(*s, fp);
	}
	fputc('"', fp);
}

void
tl_csv_real_exact(double v, char *buf, size_t size)
{
	for (int d = 15; d <= 17; d++) {
		snprintf(buf, size, "%.*g", d, v);
		if (strtod(buf, NULL) == v)
			return;
	}
}
