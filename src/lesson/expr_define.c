/*
 * expr_define.c - the lessons' definitions (expr.h): a @let quantity and a
 * @vary value, each name checked against the words and the quantities defined
 * before it (the expressions themselves: expr_parse.c).
 */
#include "config.h"
#include "expr_int.h"
#include "../core/paper.h"
#include "../core/suggest.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* "WORD" with blanks after it at *s: moved past both; 0 when *s does not start so. */
static int
take_word(const char **s, const char *word)
{
	size_t n = strlen(word);

	if (strncmp(*s, word, n) != 0 || !(((*s)[n] == ' ') || (*s)[n] == '\t'))
		return 0;
	*s += n;
	while (**s == ' ' || **s == '\t')
		(*s)++;
	return 1;
}

tl_status
tl_expr_add_vary(tl_expr_pool *pool, const char *text, const tl_model *m, const char *file,
		 int line, const char **end, tl_error *err)
{
	struct tl_expr_vary v;
	const char *s = text;
	tl_status st;

	if (pool->nvary == TL_EXPR_MAX_VARY)
		return tl_error_at(err, TL_ERR_INVALID, file, line, "more than %d @vary values",
				   TL_EXPR_MAX_VARY);
	if ((st = tl_expr_parse(pool, s, m, file, line, &v.param, &s, err)) != TL_OK)
		return st;
	if (pool->node[v.param].kind != N_PARAM && pool->node[v.param].kind != N_SEATPARAM)
		return tl_error_at(err, TL_ERR_SYNTAX, file, line,
				   "@vary PARAM from LOW to HIGH: PARAM must be a parameter "
				   "(JOINT.KEY, SEGMENT.KEY, gravity or seat.SECTION.KEY)");
	for (int i = 0; i < pool->nvary; i++) {
		const tl_expr_node *o = &pool->node[pool->vary[i].param];
		const tl_expr_node *pn = &pool->node[v.param];

		if (o->kind == pn->kind && o->seg == pn->seg && o->param == pn->param)
			return tl_error_at(err, TL_ERR_INVALID, file, line,
					   "@vary: that parameter is varied already");
	}
	if (!take_word(&s, "from"))
		return tl_error_at(err, TL_ERR_SYNTAX, file, line, "@vary PARAM from LOW to HIGH");
	if ((st = tl_expr_parse(pool, s, m, file, line, &v.low, &s, err)) != TL_OK)
		return st;
	if (!take_word(&s, "to"))
		return tl_error_at(err, TL_ERR_SYNTAX, file, line, "@vary PARAM from LOW to HIGH");
	if ((st = tl_expr_parse(pool, s, m, file, line, &v.high, &s, err)) != TL_OK)
		return st;
	pool->vary[pool->nvary++] = v;
	if (end)
		*end = s;
	return TL_OK;
}

tl_status
tl_expr_define(tl_expr_pool *pool, const char *name, int root, const tl_model *m,
	       const char *file, int line, tl_error *err)
{
	const char *p = name;

	if (!expr_is_ident_start(*p))
		return tl_error_at(err, TL_ERR_SYNTAX, file, line,
				   "'%s' is not a name (letters, digits and _, not starting with "
				   "a digit)", name);
	for (; *p; p++)
		if (!expr_is_ident_char(*p))
			return tl_error_at(err, TL_ERR_SYNTAX, file, line,
					   "'%s' is not a name (letters, digits and _ only)", name);
	if (strlen(name) >= TL_NAME_MAX)
		return tl_error_at(err, TL_ERR_SYNTAX, file, line, "name '%s' is too long", name);
	if (expr_is_reserved(name) || expr_find_function(name) >= 0 || strcmp(name, "gravity") == 0 ||
	    strcmp(name, "mass") == 0 || strcmp(name, "top") == 0)
		return tl_error_at(err, TL_ERR_INVALID, file, line,
				   "'%s' is a built-in name: choose another", name);
	if (tl_model_find_joint(m, name) >= 0 || tl_model_find_segment(m, name) >= 0)
		return tl_error_at(err, TL_ERR_INVALID, file, line,
				   "'%s' is a joint or segment of the model: choose another name",
				   name);
	{
		int k = expr_find_let(pool, name);
		if (k >= 0)
			return tl_error_at(err, TL_ERR_INVALID, file, line,
					   "quantity '%s' is already defined on line %d", name,
					   pool->let[k].line);
	}
	if (pool->nlet == pool->letcap) {
		int cap = pool->letcap ? 2 * pool->letcap : 16;
		struct tl_expr_let *nl = realloc(pool->let, (size_t)cap * sizeof *nl);
		tl_expr_memo *nm;
		if (nl == NULL)
			return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		pool->let = nl;
		nm = realloc(pool->memo, (size_t)cap * sizeof *nm);
		if (nm == NULL)
			return tl_error_set(err, TL_ERR_NOMEM, "out of memory");
		pool->memo = nm;
		pool->letcap = cap;
	}
	memset(&pool->memo[pool->nlet], 0, sizeof pool->memo[pool->nlet]);
	snprintf(pool->let[pool->nlet].name, TL_NAME_MAX, "%s", name);
	pool->let[pool->nlet].root = root;
	pool->let[pool->nlet].line = line;
	pool->nlet++;
	return TL_OK;
}
