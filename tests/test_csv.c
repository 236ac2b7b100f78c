/*
 * test_csv.c - the one CSV splitter's rules (core/csv.h): commas, blanks
 * trimmed or kept, quoted fields with "" escapes, quotes as characters
 * without TL_CSV_QUOTES, the errors (unclosed quote, text after a closing
 * quote, too many fields), counting without writing; the unit table.
 */
#include "config.h"
#include "check.h"
#include "core/csv.h"
#include "core/units.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TQ (TL_CSV_TRIM | TL_CSV_QUOTES)

static int
split(const char *text, char *buf, char **f, int max, unsigned flags)
{
	strcpy(buf, text);
	return tl_csv_split(buf, f, max, flags);
}

static void
test_split(void)
{
	char buf[256], *f[8];
	int n;

	n = split("", buf, f, 8, TQ);
	CHECK(n == 1 && f[0][0] == '\0', "an empty line is one empty field (%d)", n);
	n = split("a,b,,c", buf, f, 8, TQ);
	CHECK(n == 4 && strcmp(f[0], "a") == 0 && strcmp(f[1], "b") == 0 && f[2][0] == '\0' &&
		      strcmp(f[3], "c") == 0,
	      "commas separate (%d)", n);
	n = split("a,", buf, f, 8, TQ);
	CHECK(n == 2 && f[1][0] == '\0', "a trailing comma gives an empty field");
	n = split(" \ta b \t, c\r", buf, f, 8, TQ);
	CHECK(n == 2 && strcmp(f[0], "a b") == 0 && strcmp(f[1], "c") == 0,
	      "TRIM drops blanks around fields, keeps them inside ('%s' '%s')", f[0], f[1]);
	n = split(" a , b", buf, f, 8, TL_CSV_QUOTES);
	CHECK(n == 2 && strcmp(f[0], " a ") == 0 && strcmp(f[1], " b") == 0,
	      "without TRIM fields are verbatim");
	n = split(" \"x, \"\"y\"\"\" ,z", buf, f, 8, TQ);
	CHECK(n == 2 && strcmp(f[0], "x, \"y\"") == 0 && strcmp(f[1], "z") == 0,
	      "a quoted field: commas are text, \"\" is a quote ('%s')", n > 0 ? f[0] : "");
	n = split("\" a \"", buf, f, 8, TQ);
	CHECK(n == 1 && strcmp(f[0], " a ") == 0, "blanks inside quotes are kept");
	n = split("\"\"", buf, f, 8, TQ);
	CHECK(n == 1 && f[0][0] == '\0', "\"\" alone is an empty field");
	n = split("\"a,b\",c", buf, f, 8, TL_CSV_TRIM);
	CHECK(n == 3 && strcmp(f[0], "\"a") == 0 && strcmp(f[1], "b\"") == 0,
	      "without QUOTES a quote is a character (%d)", n);
	CHECK(split("1,\"open", buf, f, 8, TQ) == TL_CSV_EQUOTE, "an unclosed quote");
	CHECK(split("\"a\"b,c", buf, f, 8, TQ) == TL_CSV_EQUOTE, "text after a closing quote");
	CHECK(split("\"a\" ,c", buf, f, 8, TL_CSV_QUOTES) == TL_CSV_EQUOTE,
	      "without TRIM not even a blank after a closing quote");
	CHECK(split("a,b,c", buf, f, 3, TQ) == 3, "max fields exactly");
	CHECK(split("a,b,c,d", buf, f, 3, TQ) == TL_CSV_ETOOMANY, "more than max fields");
}

static void
test_count(void)
{
	char line[] = "a, \"b,c\" ,d";

	CHECK(tl_csv_split(line, NULL, 0, TQ) == 3, "counting with quotes");
	CHECK(tl_csv_split(line, NULL, 0, TL_CSV_TRIM) == 4, "counting without quotes");
	CHECK(strcmp(line, "a, \"b,c\" ,d") == 0, "counting leaves the line as it was");
	{
		char open[] = "a,\"b";
		CHECK(tl_csv_split(open, NULL, 0, TQ) == TL_CSV_EQUOTE, "counting sees an open quote");
	}
}

static void
test_units(void)
{
	CHECK(tl_csv_unit("t1_ax_g", "t1_ax", TL_Q_ACCELERATION, 0) == TL_STANDARD_GRAVITY,
	      "base + _g");
	CHECK(tl_csv_unit("t1_ax_m_s2", "t1_ax", TL_Q_ACCELERATION, 0) == 1.0, "base + _m_s2");
	CHECK(tl_csv_unit("t1_ax_G", "t1_ax", TL_Q_ACCELERATION, 0) == 0.0, "case matters by default");
	CHECK(tl_csv_unit("t1_ax_G", "t1_ax", TL_Q_ACCELERATION, TL_CSV_ANYCASE) ==
		      TL_STANDARD_GRAVITY,
	      "ANYCASE");
	CHECK(tl_csv_unit("t1_axx_g", "t1_ax", TL_Q_ACCELERATION, 0) == 0.0, "base must end at _");
	CHECK(tl_csv_unit("t1_x_mm", "t1_x", TL_Q_LENGTH, 0) == 1e-3, "mm");
	CHECK(tl_csv_unit("v_mm_s", "v", TL_Q_VELOCITY, 0) == 1e-3, "mm_s");
	CHECK(fabs(tl_csv_unit("a_deg", "a", TL_Q_ANGLE, 0) - M_PI / 180) < 1e-15, "deg");
	CHECK(tl_csv_unit("time_ms", "time", TL_Q_TIME, 0) == 1e-3, "time_ms");
	CHECK(tl_csv_unit("accel_g", NULL, TL_Q_ACCELERATION, 0) == TL_STANDARD_GRAVITY,
	      "any base");
	CHECK(tl_csv_unit("_g", NULL, TL_Q_ACCELERATION, 0) == 0.0, "any base, but not empty");
	CHECK(tl_csv_unit("time_ms", NULL, TL_Q_TIME, 0) == 1e-3, "_ms is not _s");
	CHECK(tl_csv_unit("time", NULL, TL_Q_TIME, 0) == 0.0, "no suffix");
}

/* The writer is the splitter's inverse: a text written and split back is
 * the text; an exact real reads back as the same double, in the fewest of
 * 15 to 17 digits. */
static void
test_write(void)
{
	static const char *texts[] = { "plain", "a, b", "say \"hi\"", "two\nlines", "", "\"",
				       "a,\"b\",c" };
	static const double reals[] = { 0.04, 0.1 + 0.2, 1.0 / 3, -2.5e-300, 6.02214076e23,
					5e-324, 0.0 };
	for (size_t i = 0; i < sizeof texts / sizeof texts[0]; i++) {
		char buf[256], *field[4];
		FILE *fp = fmemopen(buf, sizeof buf, "w");
		int n;
		CHECK(fp != NULL, "fmemopen");
		if (fp == NULL)
			return;
		tl_csv_put_text(fp, texts[i]);
		fputs(",x", fp);
		fclose(fp);
		if (strchr(texts[i], '\n'))
			continue;   /* a line end is quoted, but the splitter reads one line */
		n = tl_csv_split(buf, field, 4, TL_CSV_QUOTES);
		CHECK(n == 2 && strcmp(field[0], texts[i]) == 0 && strcmp(field[1], "x") == 0,
		      "text %zu round-trips ('%s')", i, n > 0 ? field[0] : "");
	}
	for (size_t i = 0; i < sizeof reals / sizeof reals[0]; i++) {
		char buf[64];
		tl_csv_real_exact(reals[i], buf, sizeof buf);
		CHECK(strtod(buf, NULL) == reals[i], "%s reads back exactly", buf);
	}
	{
		char buf[64];
		tl_csv_real_exact(0.04, buf, sizeof buf);
		CHECK(strcmp(buf, "0.04") == 0, "0.04 stays 0.04 (%s)", buf);
		tl_csv_real_exact(0.1 + 0.2, buf, sizeof buf);
		CHECK(strcmp(buf, "0.30000000000000004") == 0, "0.1 + 0.2 needs 17 digits (%s)", buf);
	}
}

int
main(void)
{
	test_write();
	test_split();
	test_count();
	test_units();
	return check_done("test_csv");
}
