/*
 * keys.c - the key table (keys.h) and what is generated from it: lookup,
 * the plain listing of `torsolab keys` and the KEYS section of torsolab(1).
 */
#include "config.h"
#include "keys.h"
#include "actions.h"

#include <curses.h>
#include <string.h>

#define CTRL(c) ((c) & 0x1f)
#define ESC 27

#define MAIN TUI_CTX_MAIN
#define HELP TUI_CTX_HELP
#define INPUT TUI_CTX_INPUT
#define ASK TUI_CTX_ASK
#define LESSON TUI_CTX_LESSON
#define MENU TUI_CTX_MENU
#define SEAT TUI_CTX_SEAT
#define SWEEP TUI_CTX_SWEEP
#define SCREENS (TUI_CTX_MAIN | TUI_CTX_HELP | TUI_CTX_IMPACT | TUI_CTX_IDENT | MENU | SEAT | SWEEP)

const tui_key tui_keys[] = {
	/* main screen: moving */
	{ { KEY_UP, 'k' }, "Up, k", "Select the segment above in the table.", "hjkl", "move", 1,
	  MAIN, 0, tui_act_up },
	{ { KEY_DOWN, 'j' }, "Down, j", "Select the segment below in the table.", NULL, NULL, 0,
	  MAIN, 0, tui_act_down },
	{ { KEY_LEFT, 'h' }, "Left, h", "Select the parameter to the left.", NULL, NULL, 0,
	  MAIN, 0, tui_act_left },
	{ { KEY_RIGHT, 'l' }, "Right, l", "Select the parameter to the right.", NULL, NULL, 0,
	  MAIN, 0, tui_act_right },
	{ { '\t', 'n' }, "Tab, n", "Show the next mode's shape (the selected row of the mode table).",
	  "Tab", "mode", 3, MAIN, 0, tui_act_mode_next },
	{ { KEY_BTAB, 'N' }, "Shift-Tab, N", "Show the previous mode's shape.", NULL, NULL, 0, MAIN,
	  0, tui_act_mode_prev },
	/* main screen: editing */
	{ { '+', '=' }, "+, =", "Increase the selected value by 1 % (times 1.01).", "+-", "1%", 1,
	  MAIN, 0, tui_act_nudge },
	{ { '-' }, "-", "Decrease the selected value by the same step (divided by 1.01: - undoes +).",
	  NULL, NULL, 0, MAIN, 0, tui_act_nudge },
	{ { KEY_PPAGE, '*' }, "PgUp, *", "Increase the selected value by 10 % (times 1.1).",
	  "PgUp/Dn", "10%", 2, MAIN, 0, tui_act_nudge },
	{ { KEY_NPAGE, '/' }, "PgDn, /",
	  "Decrease the selected value by the same step (divided by 1.1: PgDn undoes PgUp).", NULL,
	  NULL, 0, MAIN, 0, tui_act_nudge },
	{ { '\r', '\n', KEY_ENTER, 'e' }, "Enter, e",
	  "Type an exact value for the selected cell (checked against the parameter's bounds); on a "
	  "lock cell, toggle it.",
	  "Enter", "value", 1, MAIN, 0, tui_act_value },
	{ { ' ' }, "Space", "Lock or unlock the joint of the selected row.", "Spc", "lock", 2,
	  MAIN, 0, tui_act_lock },
	{ { 'g' }, "g",
	  "Switch gravity stiffness in the linear model on (full Hessian) or off (the paper's "
	  "eq. 1); the impact keeps gravity.",
	  "g", "gravity", 3, MAIN, 0, tui_act_gravity },
	{ { 'E' }, "E",
	  "Type the model's gravitational acceleration, m/s^2 (checked against its bounds; 0 "
	  "switches gravity off, for the rear impact too; u undoes it).",
	  NULL, NULL, 0, MAIN, 0, tui_act_gravity_value },
	{ { 'R' }, "R", "Reset every value to the model file (can be undone).", NULL, NULL, 0, MAIN,
	  0, tui_act_reset },
	{ { 'u' }, "u", "Undo the last edit.", "u", "undo", 2,
	  MAIN | SEAT, 0, tui_act_undo },
	{ { CTRL('r'), 'U' }, "Ctrl-R, U", "Redo the edit undone last.", "^R", "redo", 3, MAIN | SEAT,
	  0, tui_act_redo },
	/* main screen: what is shown */
	{ { 'f' }, "f", "Show the next FRF channel (apparent mass, T1 and head transmissibilities).",
	  "f", "FRF", 3, MAIN, 0, tui_act_channel },
	{ { 'x' }, "x", "Excite the platform vertically (Kitazaki's test) or fore-aft.", NULL, NULL,
	  0, MAIN, 0, tui_act_excitation },
	{ { 'a' }, "a", "Pause or resume the mode shape animation.", NULL, NULL, 0, MAIN, 0,
	  tui_act_animate },
	{ { 't' }, "t", "Draw the plots with braille, block or ASCII characters.", NULL, NULL, 0,
	  MAIN, 0, tui_act_chars },
	{ { 'I' }, "I",
	  "Identify the joints' stiffness and damping against the model's targets (as torsolab "
	  "identify), with progress; then accept or reject the answer.",
	  "I", "identify", 3, MAIN, 0, tui_act_ident },
	{ { 'r' }, "r",
	  "Rear impact: run the model as it is, flexible and rigid torso, in the seat under the "
	  "16 km/h pulse (as torsolab compare), and show T1's acceleration and the metrics.",
	  "r", "impact", 2, MAIN | SEAT, 0, tui_act_impact },
	{ { 'w' }, "w",
	  "Sweep the selected value (a joint's k or c, a mass; on the seat screen a seat value) "
	  "across its range (the ranges file's, else +-50 %): the rear impact at each point in "
	  "the background, each metric against the value (as torsolab sweep); a model value's "
	  "modes too.",
	  "w", "sweep", 3, MAIN | SEAT, 0, tui_act_sweep },
	{ { 'S' }, "S",
	  "The seat: its parameters (the seat the rear impact runs in; in a lesson with a seat, "
	  "the lesson's), to edit like the model's.",
	  "S", "seat", 3, MAIN | TUI_CTX_IMPACT, 0, tui_act_seat },
	{ { 'L' }, "L",
	  "Lessons: the menu of the course (torsolab-lessons(7)); a lesson opens with its own model "
	  "and is checked live beside it.",
	  "L", "lessons", 3, MAIN, 0, tui_act_lessons },
	{ { 'G' }, "G",
	  "Send the FRF and the mode shapes to gnuplot: a window when there is a display, else "
	  "PNG files in the current directory (their paths are shown).",
	  NULL, NULL, 0, MAIN, 0, tui_act_gnuplot },
	/* files */
	{ { 'o' }, "o", "Open a model file (asks first when there are unsaved edits).", NULL, NULL, 0,
	  MAIN, 0, tui_act_open },
	{ { 's', CTRL('s') }, "s", "Save the model (written atomically; asks before replacing a file other than the "
	  "one it was opened from or last saved to, and before replacing shipped data: a "
	  "shipped model is offered under its name in the current directory; ~/ is the home "
	  "directory; an edited value's comment becomes 'edited (the file had OLD)').",
	  "s", "save", 2, MAIN, 0, tui_act_save },
	/* everywhere */
	{ { '?', KEY_F(1) }, "?, F1", "Show this list of keys.", "?", "help", 1, SCREENS & ~HELP, 0,
	  tui_act_help },
	{ { 'q', KEY_F(10) }, "q, F10", "Quit (asks first when there are unsaved edits).", "q", "quit",
	  1, MAIN, 0, tui_act_quit },
	{ { CTRL('l') }, "Ctrl-L", "Redraw the whole screen.", NULL, NULL, 0, SCREENS, 0,
	  tui_act_redraw },
	{ { KEY_RESIZE }, "(resize)", "The terminal changed size: lay out again.", NULL, NULL, 0,
	  TUI_CTX_ALL, 1, tui_act_resize },
	/* in a lesson */
	{ { 'c' }, "c",
	  "Check my answer: when the task is not met yet, count a wrong try and show the next "
	  "hint.",
	  "c", "check", 1, LESSON, 0, tui_act_lesson_check },
	{ { 'p' }, "p",
	  "Predict: type your answer to the task's question before editing (judged once the task "
	  "is met).",
	  "p", "predict", 2, LESSON, 0, tui_act_lesson_predict },
	{ { 'A' }, "A", "Show me: apply the task's reference solution (one edit: u undoes it).", "A",
	  "show me", 2, LESSON, 0, tui_act_lesson_show },
	{ { ']', '>' }, "], >", "Go on to the next task, from the model as it stands.", "[]", "task",
	  2, LESSON, 0, tui_act_lesson_next },
	{ { '[', '<' }, "[, <", "Go back to the previous task, from the values it began with (one edit: u undoes it).", NULL,
	  NULL, 0, LESSON, 0, tui_act_lesson_prev },
	{ { 'J', 'K', CTRL('d'), CTRL('u') }, "J, K, Ctrl-D, Ctrl-U",
	  "Scroll the lesson's text: a line down or up, half its panel down or up.", "JK", "scroll",
	  3, LESSON, 0, tui_act_lesson_scroll },
	{ { 'v' }, "v",
	  "Narrower than 130 columns: the mode shape and the FRF in place of the lesson's panels, "
	  "or the panels again.",
	  "v", "view", 3, LESSON, 0, tui_act_lesson_view },
	{ { 'X' }, "X",
	  "Leave the lesson (asks first when its model has unsaved edits): back to the model open "
	  "before it.",
	  "X", "leave", 3, LESSON, 0, tui_act_lesson_leave },
	/* lessons menu */
	{ { KEY_UP, 'k', KEY_DOWN, 'j' }, "Up, Down, j, k", "Select the lesson above or below.", "jk",
	  "select", 1, MENU, 0, tui_act_menu_move },
	{ { KEY_HOME, KEY_END, KEY_PPAGE, KEY_NPAGE }, "Home, End, PgUp, PgDn",
	  "Select the first or the last lesson, or a page up or down.", NULL, NULL, 0, MENU, 0,
	  tui_act_menu_move },
	{ { '\r', '\n', KEY_ENTER }, "Enter",
	  "Open the selected lesson (asks first when there are unsaved edits).", "Enter", "open", 1,
	  MENU, 0, tui_act_menu_open },
	{ { ESC, 'q' }, "Esc, q", "Back to the screen the menu was opened from.", "Esc", "back", 1,
	  MENU, 0, tui_act_menu_back },
	/* seat screen */
	{ { KEY_UP, 'k', KEY_DOWN, 'j' }, "Up, Down, j, k", "Select the seat parameter above or below.",
	  "jk", "move", 1, SEAT, 0, tui_act_seat_move },
	{ { KEY_HOME, KEY_END }, "Home, End", "Select the first or the last seat parameter.", NULL,
	  NULL, 0, SEAT, 0, tui_act_seat_move },
	{ { '+', '=', '-' }, "+, =, -",
	  "Increase the selected value by 1 % (times 1.01), or decrease it by the same step "
	  "(divided by 1.01).",
	  "+-", "1%",
	  1, SEAT, 0, tui_act_seat_nudge },
	{ { KEY_PPAGE, '*', KEY_NPAGE, '/' }, "PgUp, *, PgDn, /",
	  "Increase the selected value by 10 % (times 1.1), or decrease it by the same step "
	  "(divided by 1.1).",
	  "PgUp/Dn", "10%", 2, SEAT, 0,
	  tui_act_seat_nudge },
	{ { '\r', '\n', KEY_ENTER, 'e' }, "Enter, e",
	  "Type an exact value for the selected seat parameter (checked as a seat file is).", "Enter",
	  "value", 1, SEAT, 0, tui_act_seat_value },
	{ { 's', CTRL('s') }, "s",
	  "Save the seat to a seat file (asks before replacing a file other than the seat's own; "
	  "written atomically over the seat's own file: its comments kept, an edited value's "
	  "source marked 'edited').",
	  "s", "save", 2, SEAT, 0, tui_act_save_seat },
	{ { 'R' }, "R", "Reset the seat to its file (can be undone).", NULL, NULL, 0, SEAT, 0,
	  tui_act_seat_reset },
	{ { ESC, 'q' }, "Esc, q", "Back to the screen the seat was opened from.", "Esc", "back", 1,
	  SEAT, 0, tui_act_seat_back },
	/* help screen */
	{ { KEY_UP, 'k', KEY_DOWN, 'j' }, "Up, Down, j, k", "Scroll the list by a line.", "jk",
	  "scroll", 1, HELP, 0, tui_act_help_scroll },
	{ { KEY_PPAGE, KEY_NPAGE, KEY_HOME, KEY_END }, "PgUp, PgDn", "Scroll the list by a page (Home, End: to either end).",
	  NULL, NULL, 0, HELP, 0, tui_act_help_scroll },
	{ { 'q', ESC, '?', KEY_F(1) }, "q, Esc, ?", "Back to the screen the help was opened from.",
	  "q", "back", 1, HELP, 0, tui_act_help_close },
	/* rear-impact screen */
	{ { 'r' }, "r", "Run the impact again on the model as it is now.", "r", "rerun", 1,
	  TUI_CTX_IMPACT, 0, tui_act_impact_rerun },
	{ { 'G' }, "G",
	  "Send the same figure to gnuplot: a window when there is a display, else a PNG file in "
	  "the current directory (its path is shown).",
	  "G", "gnuplot", 1, TUI_CTX_IMPACT, 0, tui_act_impact_gnuplot },
	{ { 27, 'q' }, "Esc, q", "Back to the main screen (the results are kept).", "Esc", "back",
	  1, TUI_CTX_IMPACT, 0, tui_act_impact_back },
	/* sweep screen */
	{ { 'c' }, "c", "Stop the sweep (the points done stay on the plot).", "c", "stop", 1, SWEEP,
	  0, tui_act_sweep_stop },
	{ { 'w', 'r' }, "w, r", "Sweep again (the model as it is now).", "w", "again", 2, SWEEP, 0,
	  tui_act_sweep_again },
	{ { '+', '=', '-' }, "+, =, -",
	  "Twice or half as many intervals between the points, and sweep again (3 to 321 points; "
	  "the first sweep has 11).",
	  "+-", "points", 2, SWEEP, 0, tui_act_sweep_points },
	{ { '\t', 'n', KEY_BTAB, 'N' }, "Tab, n, Shift-Tab, N",
	  "The next or the previous page of metrics (the paper's quantities first, then every "
	  "metric of torsolab sweep).",
	  "Tab", "page", 1, SWEEP, 0, tui_act_sweep_page },
	{ { 'm' }, "m",
	  "A model value: its modes (natural frequency and damping ratio of each mode against "
	  "the value, exact at 101 points) or the impact again.",
	  "m", "modes", 2, SWEEP, 0, tui_act_sweep_modal },
	{ { 'E' }, "E",
	  "Write the points to a CSV file (the columns and rows of torsolab sweep --torso both; "
	  "asks where).",
	  "E", "CSV", 3, SWEEP, 0, tui_act_sweep_csv },
	{ { 'G' }, "G",
	  "Send the page shown to gnuplot: a window when there is a display, else a PNG file.",
	  NULL, NULL, 0, SWEEP, 0, tui_act_sweep_gnuplot },
	{ { 27, 'q' }, "Esc, q", "Back to the screen the sweep was started from (stops a sweep "
	  "running).", "Esc", "back", 1, SWEEP, 0, tui_act_sweep_back },
	/* identification screen */
	{ { 'y', '\r', '\n', KEY_ENTER }, "y, Enter",
	  "Accept the fitted stiffness and damping (one edit: u undoes it).", "y", "accept", 1,
	  TUI_CTX_IDENT, 0, tui_act_ident_accept },
	{ { 'n', 27, 'q' }, "n, Esc, q",
	  "Reject the answer, or stop the fit while it runs; the model is left as it was.", "n",
	  "reject", 1, TUI_CTX_IDENT, 0, tui_act_ident_reject },
	/* typing */
	{ { '\r', '\n', KEY_ENTER }, "Enter", "Accept what was typed.", "Enter", "accept", 1, INPUT,
	  0, tui_act_in_accept },
	{ { ESC, CTRL('c'), CTRL('g') }, "Esc", "Cancel the typing.", "Esc", "cancel", 1, INPUT, 0,
	  tui_act_in_cancel },
	{ { KEY_BACKSPACE, 127, CTRL('h'), KEY_DC }, "Backspace, Delete",
	  "Delete the character before / under the cursor.", NULL, NULL, 0, INPUT, 0,
	  tui_act_in_edit },
	{ { KEY_LEFT, KEY_RIGHT, KEY_HOME, KEY_END }, "Left, Right, Home, End",
	  "Move the cursor in the line.", NULL, NULL, 0, INPUT, 0, tui_act_in_edit },
	{ { CTRL('u'), CTRL('a'), CTRL('e') }, "Ctrl-U, Ctrl-A, Ctrl-E",
	  "Clear the line; go to its start; go to its end.", NULL, NULL, 0, INPUT, 0,
	  tui_act_in_edit },
	/* questions: the status line lists what this question offers */
	{ { 'y', 'Y' }, "y", "Yes.", "y", "yes", 1, ASK, 0, tui_act_yes },
	{ { 'n', 'N', ESC, 'q' }, "n, Esc, q", "No.", "n/Esc", "no", 1, TUI_CTX_ASK_NO, 0,
	  tui_act_no },
	{ { 's', 'S' }, "s",
	  "Save first, then go on (when asked whether to quit, open a model or a lesson, or leave a "
	  "lesson with unsaved edits): the model, then the seat, each asking where.",
	  "s", "save first", 1, TUI_CTX_ASK_SAVE, 0, tui_act_save_first },
	{ { 'n', 'N' }, "n", "To the recovery question at start: delete the recovery file.", "n",
	  "delete", 1, TUI_CTX_ASK_RECOVER, 0, tui_act_no },
	{ { ESC, 'q' }, "Esc, q",
	  "To the recovery question at start: keep the recovery file, to decide at the next start.",
	  "Esc", "later", 1, TUI_CTX_ASK_RECOVER, 0, tui_act_no },
};
const size_t tui_nkeys = sizeof tui_keys / sizeof tui_keys[0];

const tui_key *
tui_key_find(int code, unsigned ctx)
{
	for (size_t i = 0; i < tui_nkeys; i++) {
		if (!(tui_keys[i].ctx & ctx))
			continue;
		for (int k = 0; k < TUI_KEY_CODES && tui_keys[i].codes[k]; k++)
			if (tui_keys[i].codes[k] == code)
				return &tui_keys[i];
	}
	return NULL;
}

const char *
tui_ctx_title(unsigned ctx)
{
	switch (ctx) {
	case TUI_CTX_MAIN: return "Main screen (parameters, modes, shape, FRF)";
	case TUI_CTX_HELP: return "Help screen";
	case TUI_CTX_IMPACT: return "Rear-impact screen";
	case TUI_CTX_IDENT: return "Identification screen";
	case TUI_CTX_INPUT: return "Typing a value or a file name";
	case TUI_CTX_LESSON: return "In a lesson (main and seat screens)";
	case TUI_CTX_MENU: return "Lessons menu";
	case TUI_CTX_SEAT: return "Seat screen";
	case TUI_CTX_SWEEP: return "Sweep screen";
	case TUI_CTX_QUESTIONS: return "Answering a question";
	default: return "Everywhere";
	}
}

/* Contexts in the order the listings use. */
static const unsigned listing_ctx[] = { TUI_CTX_MAIN,  TUI_CTX_LESSON, TUI_CTX_MENU,
					TUI_CTX_SEAT,  TUI_CTX_IMPACT, TUI_CTX_SWEEP,
					TUI_CTX_IDENT,
					TUI_CTX_INPUT, TUI_CTX_QUESTIONS, TUI_CTX_HELP };

/* troff-escape s: backslash, leading dot or quote, hyphens as \- */
static void
man_text(FILE *fp, const char *s)
{
	if (*s == '.' || *s == '\'')
		fputs("\\&", fp);
	for (; *s; s++) {
		if (*s == '\\')
			fputs("\\e", fp);
		else if (*s == '-')
			fputs("\\-", fp);
		else
			fputc(*s, fp);
	}
}

void
tui_keys_print(FILE *fp, int man)
{
	for (size_t c = 0; c < sizeof listing_ctx / sizeof listing_ctx[0]; c++) {
		unsigned ctx = listing_ctx[c];
		int any = 0;
		for (size_t i = 0; i < tui_nkeys; i++) {
			const tui_key *k = &tui_keys[i];
			if (!(k->ctx & ctx) || k->hidden)
				continue;
			if (!any) {
				if (man) {
					fputs(".SS ", fp);
					man_text(fp, tui_ctx_title(ctx));
					fputc('\n', fp);
				} else {
					fprintf(fp, "%s%s\n", c ? "\n" : "", tui_ctx_title(ctx));
				}
				any = 1;
			}
			if (man) {
				fputs(".TP\n.B ", fp);
				man_text(fp, k->name);
				fputc('\n', fp);
				man_text(fp, k->help);
				fputc('\n', fp);
			} else {
				fprintf(fp, "  %-24s %s\n", k->name, k->help);
			}
		}
	}
}
