/*
 * keys.h - the one key table of the application.
 *
 * Every key the program reacts to is one row here: its codes, the name a
 * person types, one line of help, an optional short status-line entry, the
 * contexts where it acts, and the handler.  The help screen, the status
 * line, `torsolab keys` and the KEYS section of torsolab(1) are all
 * generated from this table (tests/tui_keys.sh checks the man page against
 * `torsolab keys --man`), so they cannot drift apart.
 *
 * A handler does not draw; it changes the application state and says what
 * the loop must do next (htop's HandlerResult): TUI_REDRAW, TUI_RECOMPUTE
 * (the model changed: modes and FRF before the next key is read),
 * TUI_RESIZE (lay out again) and TUI_QUIT, or'ed.
 */
#ifndef TL_TUI_KEYS_H
#define TL_TUI_KEYS_H

#include <stddef.h>
#include <stdio.h>

struct tui_app;

enum {
	TUI_REDRAW = 1u << 0,
	TUI_RECOMPUTE = 1u << 1,
	TUI_RESIZE = 1u << 2,
	TUI_QUIT = 1u << 3
};

/* Contexts a key acts in (bit mask). */
enum {
	TUI_CTX_MAIN = 1u << 0,     /* the parameter / mode / plot screen */
	TUI_CTX_HELP = 1u << 1,     /* the help screen */
	TUI_CTX_IMPACT = 1u << 2,   /* the rear-impact screen */
	TUI_CTX_IDENT = 1u << 3,    /* the identification screen */
	TUI_CTX_INPUT = 1u << 4,    /* typing a value or a file name */
	TUI_CTX_ASK = 1u << 5,      /* a yes / no question */
	TUI_CTX_LESSON = 1u << 6,   /* a lesson is open (with the main or the seat screen) */
	TUI_CTX_MENU = 1u << 7,     /* the lessons menu */
	TUI_CTX_SEAT = 1u << 8,     /* the seat screen */
	/* what a question offers besides y (TUI_CTX_ASK is set with each) */
	TUI_CTX_ASK_NO = 1u << 9,      /* every question but the recovery one: n, Esc: no */
	TUI_CTX_ASK_SAVE = 1u << 10,   /* a question that offers to save first (quit, open, leave) */
	TUI_CTX_ASK_RECOVER = 1u << 11, /* the recovery question: n deletes, Esc puts it off */
	TUI_CTX_SWEEP = 1u << 12,   /* the sweep screen */
	TUI_CTX_ALL = 0x1fffu
};

/* Every question's keys, for the listings ("Answering a question"). */
#define TUI_CTX_QUESTIONS (TUI_CTX_ASK | TUI_CTX_ASK_NO | TUI_CTX_ASK_SAVE | TUI_CTX_ASK_RECOVER)

typedef unsigned (*tui_handler)(struct tui_app *app, int key);

#define TUI_KEY_CODES 4

typedef struct tui_key {
	int codes[TUI_KEY_CODES];   /* curses key codes; 0 ends the list */
	const char *name;           /* as typed: "Up, k", "PgUp, *" */
	const char *help;           /* one line, a sentence */
	const char *skey, *slabel;  /* status line ("hjkl", "move"), NULL: not there */
	int sprio;                  /* status line priority: 1 shown first, then 2, 3 */
	unsigned ctx;               /* TUI_CTX_* where it acts */
	int hidden;                 /* an event, not a key (terminal resized): not listed */
	tui_handler handler;
} tui_key;

extern const tui_key tui_keys[];
extern const size_t tui_nkeys;

/* The entry for code in context ctx, or NULL. */
const tui_key *tui_key_find(int code, unsigned ctx);

/* Names of the contexts, for the help screen and the man page. */
const char *tui_ctx_title(unsigned ctx);

/*
 * The key table as text: plain (one "  NAME  help" line per key, grouped by
 * context) or, when man is 1, the troff of torsolab(1)'s KEYS section.
 */
void tui_keys_print(FILE *fp, int man);

#endif
