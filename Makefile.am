## torsolab - non-recursive automake file.  Layout: src/README.

ACLOCAL_AMFLAGS = -I m4

AM_CPPFLAGS = -I$(top_srcdir)/src -I$(top_builddir) \
	-DTL_PKGDATADIR='"$(pkgdatadir)"' \
	-DTL_SRCDATADIR='"$(abs_top_srcdir)/data"' \
	-DTL_SRCLESSONSDIR='"$(abs_top_srcdir)/lessons"' \
	-DTL_BUILDDIR='"$(abs_top_builddir)"'
AM_CFLAGS = $(WARN_CFLAGS) $(SAN_CFLAGS)
AM_LDFLAGS = $(SAN_CFLAGS)

LINALG_LIBS = $(LAPACKE_LIBS) $(LAPACK_LIBS) $(BLAS_LIBS)

# ar's default flags (cru) make binutils >= 2.36 warn "`u' modifier ignored
# since `D' is the default" on every library: replace, create, no update check
ARFLAGS = cr

## ---------------------------------------------------------------
## The core library: physics and numerics, no terminal
## ---------------------------------------------------------------
noinst_LIBRARIES = src/libtorsolab.a
src_libtorsolab_a_CFLAGS = $(AM_CFLAGS) $(LAPACKE_CFLAGS) $(GSL_CFLAGS)
src_libtorsolab_a_SOURCES = \
	src/core/status.c src/core/status.h src/core/units.h src/core/splitmix.h src/core/trig.h \
	src/core/strbuf.c src/core/strbuf.h \
	src/core/csv.c src/core/csv.h \
	src/core/suggest.c src/core/suggest.h \
	src/core/fileio.c src/core/fileio.h \
	src/core/ini.c src/core/ini.h \
	src/core/params.c src/core/params.h \
	src/core/datapath.c src/core/datapath.h \
	src/core/model.c src/core/model_write.c src/core/model.h \
	src/core/targets.c src/core/targets.h \
	src/core/linear.c src/core/linear.h \
	src/core/modal.c src/core/modal.h \
	src/core/frf.c src/core/frf.h \
	src/core/analysis.c src/core/analysis.h \
	src/core/pulse.c src/core/pulse_read.c src/core/pulse.h src/core/pulse_int.h \
	src/core/cfc.c src/core/cfc.h \
	src/core/criteria.c src/core/criteria.h \
	src/core/identify.c src/core/identify_answer.c src/core/identify.h src/core/identify_int.h \
	src/core/idfront.c src/core/idfront.h \
	src/core/idgeom.c src/core/idgeom.h \
	src/core/seat.c src/core/seat.h \
	src/core/seat_write.c src/core/seat_write.h \
	src/core/dense.c src/core/dense.h \
	src/core/occupant.c src/core/occupant.h \
	src/core/dopri.c src/core/dopri.h \
	src/core/ark.c src/core/ark.h \
	src/core/impact.c src/core/impact.h src/core/impact_int.h \
	src/core/impact_kernel.c src/core/impact_contact.c src/core/impact_ode.c \
	src/core/impact_settle.c src/core/impact_out.c \
	src/core/metrics.c src/core/metrics.h \
	src/core/paper.c src/core/paper.h \
	src/core/paramref.c src/core/paramref.h \
	src/core/ranges.c src/core/ranges.h \
	src/core/study.c src/core/study_estimate.c src/core/study.h \
	src/core/optimise.c src/core/optimise.h

CORE_LIBS = src/libtorsolab.a $(GSL_LIBS) $(LINALG_LIBS) $(LIBS)

## ---------------------------------------------------------------
## The lesson layer: the course engine and its expression language, on
## top of core, below the front ends (no terminal)
## ---------------------------------------------------------------
noinst_LIBRARIES += src/libtorsolesson.a
src_libtorsolesson_a_CFLAGS = $(AM_CFLAGS) $(LAPACKE_CFLAGS) $(GSL_CFLAGS)
src_libtorsolesson_a_SOURCES = \
	src/lesson/expr.h src/lesson/expr_int.h \
	src/lesson/expr_parse.c \
	src/lesson/expr_define.c \
	src/lesson/expr_params.c \
	src/lesson/expr_eval.c \
	src/lesson/expr_functions.c \
	src/lesson/expr_modal.c \
	src/lesson/expr_frf.c \
	src/lesson/expr_inputs.c \
	src/lesson/lesson.h src/lesson/lesson_int.h \
	src/lesson/lesson_parse.c \
	src/lesson/lesson_directives.c \
	src/lesson/lesson_text.c \
	src/lesson/lesson_run.c \
	src/lesson/lesson_solve.c \
	src/lesson/lesson_check.c \
	src/lesson/lesson_list.c
LESSON_LIBS = src/libtorsolesson.a $(CORE_LIBS)

## ---------------------------------------------------------------
## Plots: figure descriptions, text canvas, gnuplot (no ncurses)
## ---------------------------------------------------------------
noinst_LIBRARIES += src/libtorsoplot.a
src_libtorsoplot_a_SOURCES = \
	src/plot/figure.c src/plot/figure.h \
	src/plot/canvas.c src/plot/canvas_draw.c src/plot/canvas_lines.c src/plot/canvas.h src/plot/canvas_int.h \
	src/plot/gnuplot.c src/plot/gnuplot_run.c src/plot/gnuplot.h src/plot/gnuplot_int.h \
	src/plot/linfig.c src/plot/linfig.h \
	src/plot/frontfig.c src/plot/frontfig.h \
	src/plot/impactrun.c src/plot/impactrun.h \
	src/plot/impactfig.c src/plot/impactfig.h \
	src/plot/sweepfig.c src/plot/sweepfig_map.c src/plot/sweepfig.h src/plot/sweepfig_int.h
PLOT_LIBS = src/libtorsoplot.a $(CORE_LIBS)
# the front ends: plots and lessons over core
FRONT_LIBS = src/libtorsolesson.a $(PLOT_LIBS)

## ---------------------------------------------------------------
## The interactive application (ncursesw; the only part that knows curses)
## ---------------------------------------------------------------
noinst_LIBRARIES += src/libtorsotui.a
src_libtorsotui_a_CFLAGS = $(AM_CFLAGS) $(NCURSESW_CFLAGS)
src_libtorsotui_a_SOURCES = \
	src/tui/tui.c src/tui/tui.h \
	src/tui/app.c src/tui/app.h \
	src/tui/loop.c src/tui/loop.h \
	src/tui/term.c src/tui/term.h \
	src/tui/keys.c src/tui/keys.h \
	src/tui/actions.c src/tui/actions.h \
	src/tui/edit.c src/tui/edit.h \
	src/tui/files.c src/tui/files.h \
	src/tui/figjob.c src/tui/figjob.h \
	src/tui/ident.c src/tui/ident.h \
	src/tui/rear.c src/tui/rear.h \
	src/tui/sweep.c src/tui/sweep.h \
	src/tui/actions_files.c \
	src/tui/actions_sweep.c \
	src/tui/view_sweep.c \
	src/tui/results.c src/tui/results.h \
	src/tui/layout.c src/tui/layout.h \
	src/tui/view.c src/tui/view.h \
	src/tui/view_params.c \
	src/tui/view_modes.c \
	src/tui/view_plot.c \
	src/tui/view_help.c \
	src/tui/view_ident.c \
	src/tui/view_impact.c \
	src/tui/course.c src/tui/course_recover.c src/tui/course.h \
	src/tui/actions_course.c \
	src/tui/seatedit.c src/tui/seatedit.h \
	src/tui/view_lesson.c \
	src/tui/view_seat.c
TUI_LIBS = src/libtorsotui.a $(FRONT_LIBS) $(NCURSESW_LIBS)

## ---------------------------------------------------------------
## The program
## ---------------------------------------------------------------
bin_PROGRAMS = src/torsolab
src_torsolab_SOURCES = \
	src/cli/main.c src/cli/cli.h \
	src/cli/common.c \
	src/cli/report.c src/cli/report.h \
	src/cli/cmd_modes.c \
	src/cli/cmd_frf.c \
	src/cli/cmd_lesson.c \
	src/cli/cmd_plot.c \
	src/cli/cmd_keys.c \
	src/cli/cmd_pulse.c \
	src/cli/cmd_identify.c src/cli/identify_report.c src/cli/identify_report.h \
	src/cli/cmd_impact.c src/cli/cmd_compare.c src/cli/cmd_impact.h \
	src/cli/cmd_sweep.c src/cli/sweep_args.c src/cli/sweep.h src/cli/sweep_files.c src/cli/sweep_criteria.c src/cli/sweep_optimise.c
src_torsolab_CFLAGS = $(AM_CFLAGS) $(NCURSESW_CFLAGS)
src_torsolab_LDADD = $(TUI_LIBS)

## ---------------------------------------------------------------
## Data (installed under $(pkgdatadir))
## ---------------------------------------------------------------
modelsdir = $(pkgdatadir)/models
dist_models_DATA = \
	data/models/seated-torso.ini \
	data/models/seated-torso-estimate.ini \
	data/models/seated-torso-endstops.ini

seatsdir = $(pkgdatadir)/seats
dist_seats_DATA = \
	data/seats/paper-seat.ini \
	data/seats/paper-seat-2frame.ini

rangesdir = $(pkgdatadir)/ranges
dist_ranges_DATA = \
	data/ranges/paper-seat.ini \
	data/ranges/paper-seat-2frame.ini

priorsdir = $(pkgdatadir)/priors
dist_priors_DATA = \
	data/priors/seated-torso-priors.ini

targetsdir = $(pkgdatadir)/targets
dist_targets_DATA = \
	data/targets/kitazaki-griffin-1998.ini \
	data/targets/kitazaki-griffin-1998-spinal.ini \
	data/targets/willinger-bourdet-head-neck.ini \
	data/targets/paper-table3.ini

pulsesdir = $(pkgdatadir)/pulses
dist_pulses_DATA = \
	data/pulses/euroncap-medium.ini \
	data/pulses/euroncap-low.ini \
	data/pulses/euroncap-high.ini \
	data/pulses/iiwpg.ini \
	data/pulses/nhtsa-17.ini \
	data/pulses/nhtsa-24.ini \
	data/pulses/example-table.ini \
	data/pulses/example-table.csv

## The lessons (lessons/, man torsolab-lessons(7)) and their own models
lessonsdir = $(pkgdatadir)/lessons
dist_lessons_DATA = \
	lessons/01-pendulum.txt \
	lessons/02-buckling.txt \
	lessons/03-two-modes.txt \
	lessons/04-damping.txt \
	lessons/05-frf.txt \
	lessons/06-kitazaki.txt \
	lessons/07-pulse-and-seat.txt \
	lessons/08-flexible-rigid.txt \
	lessons/09-nic-seat-study.txt \
	lessons/10-gravity-stiffness.txt \
	lessons/11-identifiability.txt \
	lessons/12-shock-spectra.txt \
	lessons/13-classical-damping.txt \
	lessons/14-sobol-sweep.txt
lessonmodelsdir = $(pkgdatadir)/lessons/models
dist_lessonmodels_DATA = \
	lessons/models/head-on-t1.ini \
	lessons/models/two-link-trunk.ini \
	lessons/models/two-link-seated.ini \
	lessons/models/trunk-on-backrest.ini

## ---------------------------------------------------------------
## Manual pages (from man/*.in, version and paths filled in)
## ---------------------------------------------------------------
MAN_IN = man/torsolab.1.in man/torsolab-model.5.in man/torsolab-lessons.7.in
man_MANS = man/torsolab.1 man/torsolab-model.5 man/torsolab-lessons.7
EXTRA_DIST = $(MAN_IN) src/README
CLEANFILES = $(man_MANS)

SUFFIXES = .in
man/%: $(srcdir)/man/%.in Makefile
	$(AM_V_GEN)$(MKDIR_P) man && \
	sed -e 's|@PACKAGE_VERSION[@]|$(PACKAGE_VERSION)|g' \
	    -e 's|@pkgdatadir[@]|$(pkgdatadir)|g' \
	    -e 's|@docdir[@]|$(docdir)|g' \
	    $< > $@.tmp && mv $@.tmp $@

## ---------------------------------------------------------------
## Tests (make check)
## ---------------------------------------------------------------
TEST_EXTENSIONS = .sh .py
SH_LOG_COMPILER = $(SHELL)
PY_LOG_COMPILER = $(PYTHON3)
AM_TESTS_ENVIRONMENT = \
	TORSOLAB='$(abs_top_builddir)/src/torsolab'; export TORSOLAB; \
	TORSOLAB_DATADIR='$(abs_top_srcdir)/data'; export TORSOLAB_DATADIR; \
	top_srcdir='$(abs_top_srcdir)'; export top_srcdir; \
	MANDOC='$(MANDOC)'; export MANDOC; \
	GROFF='$(GROFF)'; export GROFF; \
	PYTHON3='$(PYTHON3)'; export PYTHON3; \
	WARN_CFLAGS='$(WARN_CFLAGS)'; export WARN_CFLAGS; \
	LSAN_OPTIONS="$${LSAN_OPTIONS:+$$LSAN_OPTIONS:}suppressions=$(abs_top_srcdir)/tests/lsan.supp:print_suppressions=0"; \
	export LSAN_OPTIONS;

check_PROGRAMS = \
	tests/test_ini \
	tests/test_model \
	tests/test_linear \
	tests/test_modal \
	tests/test_frf \
	tests/test_lesson \
	tests/test_pulse \
	tests/test_cfc \
	tests/test_criteria \
	tests/test_identify \
	tests/test_idgeom \
	tests/test_seat \
	tests/test_dopri \
	tests/test_ark \
	tests/test_impact \
	tests/test_impact_fast \
	tests/test_backset \
	tests/test_dense \
	tests/test_ranges \
	tests/test_paramref \
	tests/test_paper \
	tests/test_strbuf \
	tests/test_csv \
	tests/test_expr \
	tests/test_study \
	tests/test_optimise
tests_test_ini_SOURCES = tests/test_ini.c tests/check.h
tests_test_ini_LDADD = $(CORE_LIBS)
tests_test_model_SOURCES = tests/test_model.c tests/check.h
tests_test_model_LDADD = $(CORE_LIBS)
tests_test_linear_SOURCES = tests/test_linear.c tests/check.h tests/testmodel.h
tests_test_linear_LDADD = $(CORE_LIBS)
tests_test_modal_SOURCES = tests/test_modal.c tests/check.h tests/testmodel.h
tests_test_modal_LDADD = $(CORE_LIBS)
tests_test_frf_SOURCES = tests/test_frf.c tests/check.h tests/testmodel.h
tests_test_frf_LDADD = $(CORE_LIBS)
tests_test_lesson_SOURCES = tests/test_lesson.c tests/check.h
tests_test_lesson_LDADD = $(LESSON_LIBS)
tests_test_pulse_SOURCES = tests/test_pulse.c tests/check.h
tests_test_pulse_LDADD = $(CORE_LIBS)
tests_test_cfc_SOURCES = tests/test_cfc.c tests/check.h
tests_test_cfc_LDADD = $(CORE_LIBS)
tests_test_criteria_SOURCES = tests/test_criteria.c tests/check.h
tests_test_criteria_LDADD = $(CORE_LIBS)
tests_test_seat_SOURCES = tests/test_seat.c tests/check.h
tests_test_seat_LDADD = $(CORE_LIBS)
tests_test_dopri_SOURCES = tests/test_dopri.c tests/check.h
tests_test_dopri_LDADD = $(CORE_LIBS)
tests_test_ark_SOURCES = tests/test_ark.c tests/check.h
tests_test_ark_LDADD = $(CORE_LIBS)
tests_test_impact_SOURCES = tests/test_impact.c tests/check.h tests/impact_fns.h
tests_test_impact_LDADD = $(CORE_LIBS)
tests_test_impact_fast_SOURCES = tests/test_impact_fast.c tests/check.h tests/impact_fns.h
tests_test_impact_fast_LDADD = $(CORE_LIBS)
tests_test_backset_SOURCES = tests/test_backset.c tests/check.h tests/impact_fns.h
tests_test_backset_LDADD = $(CORE_LIBS)
tests_test_dense_SOURCES = tests/test_dense.c tests/check.h
tests_test_dense_LDADD = $(CORE_LIBS)
tests_test_ranges_SOURCES = tests/test_ranges.c tests/check.h
tests_test_ranges_LDADD = $(CORE_LIBS)
tests_test_paramref_SOURCES = tests/test_paramref.c tests/check.h
tests_test_paramref_LDADD = $(CORE_LIBS)
tests_test_paper_SOURCES = tests/test_paper.c tests/check.h
tests_test_paper_LDADD = $(CORE_LIBS)
tests_test_identify_SOURCES = tests/test_identify.c tests/check.h
tests_test_identify_LDADD = $(CORE_LIBS)
tests_test_idgeom_SOURCES = tests/test_idgeom.c tests/check.h tests/testmodel.h
tests_test_idgeom_LDADD = $(CORE_LIBS)
tests_test_strbuf_SOURCES = tests/test_strbuf.c tests/check.h
tests_test_strbuf_LDADD = $(CORE_LIBS)
tests_test_expr_SOURCES = tests/test_expr.c tests/check.h tests/testmodel.h
tests_test_expr_LDADD = $(LESSON_LIBS)
tests_test_csv_SOURCES = tests/test_csv.c tests/check.h
tests_test_csv_LDADD = $(CORE_LIBS)
tests_test_study_SOURCES = tests/test_study.c tests/check.h
tests_test_study_LDADD = $(CORE_LIBS)
tests_test_optimise_SOURCES = tests/test_optimise.c tests/check.h
tests_test_optimise_LDADD = $(CORE_LIBS)

TESTS = $(check_PROGRAMS) \
	tests/cli.sh \
	tests/parser_errors.sh \
	tests/independent.sh \
	tests/lesson.sh \
	tests/man.sh \
	tests/pulse.sh \
	tests/identify.sh \
	tests/impact.sh \
	tests/parser_cuts.sh \
	tests/lesson_limits.sh \
	tests/messages.sh \
	tests/seat_frame.sh \
	tests/seat_backset.sh \
	tests/stdout_full.sh \
	tests/output_files.sh \
	tests/clang.sh \
	tests/user_text.sh \
	tests/sweep.sh \
	tests/sweep_optimise.sh \
	tests/sweep_criterion.sh \
	tests/sweep_log.sh \
	tests/paramname.sh \
	tests/sweep_parallel.sh \
	tests/layers.sh
EXTRA_DIST += tests/layers.sh tests/lsan.supp tests/sweep_criterion.sh tests/sweep_log.sh
EXTRA_DIST += tests/parser_cuts.sh tests/lesson_limits.sh tests/messages.sh tests/stdout_full.sh \
	tests/output_files.sh tests/clang.sh tests/user_text.sh tests/sweep.sh tests/sweep_optimise.sh tests/sweep_parallel.sh \
	tests/paramname.sh
EXTRA_DIST += tests/cli.sh tests/parser_errors.sh tests/independent.sh tests/lesson.sh \
	tests/independent_modes.py tests/independent_damping.py tests/man.sh tests/lib.sh
EXTRA_DIST += tests/pulse.sh tests/impact.sh tests/seat_frame.sh tests/seat_backset.sh
EXTRA_DIST += tests/identify.sh

## The interactive application: its parts without a terminal, the key table
## against the man page, and the program driven in tmux (skipped without it)
check_PROGRAMS += tests/test_tui
tests_test_tui_SOURCES = tests/test_tui.c tests/check.h
tests_test_tui_LDADD = $(TUI_LIBS)
TESTS += tests/tui_keys.sh tests/tui.sh tests/tui_golden.sh tests/tui_lesson.sh tests/tui_robust.sh tests/tui_save.sh tests/tui_tasks.sh tests/tui_text.sh tests/tui_sweep.sh
AM_TESTS_ENVIRONMENT += TORSOLAB_TMUX='$(TMUX_PROG)'; export TORSOLAB_TMUX;
EXTRA_DIST += tests/tui_keys.sh tests/tui.sh tests/tui_golden.sh tests/tui_lesson.sh tests/tmux.sh \
	tests/tui_robust.sh tests/tui_save.sh tests/tui_tasks.sh tests/tui_text.sh tests/tui_sweep.sh \
	tests/data/tui-model.ini tests/data/tui-ident.ini tests/golden/start-80x24.txt tests/golden/lesson1-80x24.txt
## plots: text plots, scripts, gnuplot output (skipped without gnuplot), figures
check_PROGRAMS += \
	tests/test_plot_text \
	tests/test_plot_script \
	tests/test_plot_render \
	tests/test_plot_figs
tests_test_plot_text_SOURCES = tests/test_plot_text.c tests/check.h
tests_test_plot_text_LDADD = $(PLOT_LIBS)
tests_test_plot_script_SOURCES = tests/test_plot_script.c tests/check.h tests/testfs.h
tests_test_plot_script_LDADD = $(PLOT_LIBS)
tests_test_plot_render_SOURCES = tests/test_plot_render.c tests/check.h tests/testfs.h
tests_test_plot_render_LDADD = $(PLOT_LIBS)
tests_test_plot_figs_SOURCES = tests/test_plot_figs.c tests/check.h
tests_test_plot_figs_LDADD = $(PLOT_LIBS)
TESTS += tests/plot_cli.sh tests/plot_render.sh tests/plot_impact.sh
EXTRA_DIST += tests/plot_cli.sh tests/plot_render.sh tests/plot_gen.awk tests/plot_impact.sh

## ---------------------------------------------------------------
## Parser fuzzing (tests/fuzz/README): one libFuzzer target per parser.
## make check replays each target's seed corpus (made from data/ and
## lessons/ by tests/fuzz/seeds.sh) and its past crashes
## (tests/fuzz/crashes/) through the same function, built as a plain
## program with the normal compiler; make fuzz builds the libFuzzer
## binaries with clang and the sanitizers, and the corpora.
## ---------------------------------------------------------------
FUZZ_TARGETS = model targets seat pulse lesson expr
FUZZ_REPLAY = tests/fuzz/replay_model tests/fuzz/replay_targets tests/fuzz/replay_seat \
	tests/fuzz/replay_pulse tests/fuzz/replay_lesson tests/fuzz/replay_expr
# not check_PROGRAMS (each of those is a test of its own): EXTRA_PROGRAMS
# (below), built for the one test that runs them
tests/fuzz_replay.log: $(FUZZ_REPLAY)
tests_fuzz_replay_model_SOURCES = tests/fuzz/fuzz_model.c tests/fuzz/replay.c tests/fuzz/fuzz.h
tests_fuzz_replay_model_LDADD = $(CORE_LIBS)
tests_fuzz_replay_targets_SOURCES = tests/fuzz/fuzz_targets.c tests/fuzz/replay.c tests/fuzz/fuzz.h
tests_fuzz_replay_targets_LDADD = $(CORE_LIBS)
tests_fuzz_replay_seat_SOURCES = tests/fuzz/fuzz_seat.c tests/fuzz/replay.c tests/fuzz/fuzz.h
tests_fuzz_replay_seat_LDADD = $(CORE_LIBS)
tests_fuzz_replay_pulse_SOURCES = tests/fuzz/fuzz_pulse.c tests/fuzz/replay.c tests/fuzz/fuzz.h
tests_fuzz_replay_pulse_LDADD = $(CORE_LIBS)
tests_fuzz_replay_lesson_SOURCES = tests/fuzz/fuzz_lesson.c tests/fuzz/replay.c tests/fuzz/fuzz.h
tests_fuzz_replay_lesson_LDADD = $(LESSON_LIBS)
tests_fuzz_replay_expr_SOURCES = tests/fuzz/fuzz_expr.c tests/fuzz/replay.c tests/fuzz/fuzz.h
tests_fuzz_replay_expr_LDADD = $(LESSON_LIBS)
TESTS += tests/fuzz_replay.sh tests/sweep_slurm.sh
EXTRA_DIST += tests/fuzz_replay.sh tests/sweep_slurm.sh tests/fuzz/seeds.sh tests/fuzz/README tests/fuzz/crashes

FUZZ_CFLAGS = -g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined \
	-fno-sanitize-recover=undefined
FUZZ_CPPFLAGS = $(AM_CPPFLAGS) $(DEFS) $(LAPACKE_CFLAGS) $(GSL_CFLAGS)
FUZZ_CORE_OBJS = $(patsubst src/core/%.c,tests/fuzz/obj/%.o,$(filter %.c,$(src_libtorsolab_a_SOURCES))) \
	$(patsubst src/lesson/%.c,tests/fuzz/obj/lesson_%.o,$(filter %.c,$(src_libtorsolesson_a_SOURCES)))
FUZZ_BINS = $(patsubst %,tests/fuzz/fuzz_%,$(FUZZ_TARGETS))

if HAVE_FUZZER
# the core and lesson libraries compiled once more by clang with coverage for libFuzzer
tests/fuzz/obj/%.o: $(srcdir)/src/core/%.c config.h
	@$(MKDIR_P) tests/fuzz/obj
	$(AM_V_CC)$(CLANG) $(FUZZ_CPPFLAGS) $(FUZZ_CFLAGS) -fsanitize=fuzzer-no-link -c $< -o $@
tests/fuzz/obj/lesson_%.o: $(srcdir)/src/lesson/%.c config.h
	@$(MKDIR_P) tests/fuzz/obj
	$(AM_V_CC)$(CLANG) $(FUZZ_CPPFLAGS) $(FUZZ_CFLAGS) -fsanitize=fuzzer-no-link -c $< -o $@
tests/fuzz/libtorsolab-fuzz.a: $(FUZZ_CORE_OBJS)
	$(AM_V_AR)rm -f $@ && $(AR) $(ARFLAGS) $@ $(FUZZ_CORE_OBJS) && $(RANLIB) $@
tests/fuzz/fuzz_%: $(srcdir)/tests/fuzz/fuzz_%.c $(srcdir)/tests/fuzz/fuzz.h tests/fuzz/libtorsolab-fuzz.a
	$(AM_V_CCLD)$(CLANG) $(FUZZ_CPPFLAGS) $(FUZZ_CFLAGS) -fsanitize=fuzzer $< \
		tests/fuzz/libtorsolab-fuzz.a $(GSL_LIBS) $(LINALG_LIBS) $(LIBS) -lm -o $@
# The seeds are made afresh each time (they follow data/ and lessons/); the
# working corpus, which libFuzzer grows over hours, is only created, never
# emptied: a rebuild must not throw away what a long run found.
fuzz: $(FUZZ_BINS)
	@for t in $(FUZZ_TARGETS); do \
		rm -rf tests/fuzz/seeds/$$t; \
		$(SHELL) $(srcdir)/tests/fuzz/seeds.sh $$t tests/fuzz/seeds/$$t $(srcdir) || exit 1; \
		$(MKDIR_P) tests/fuzz/corpus/$$t; \
	done
	@echo "fuzz targets: $(FUZZ_BINS)"
	@echo "run one: tests/fuzz/fuzz_model -max_total_time=120 tests/fuzz/corpus/model tests/fuzz/seeds/model"
	@echo "or all:  make fuzz-run FUZZ_TIME=120"
FUZZ_TIME = 60
fuzz-run: fuzz
	@for t in $(FUZZ_TARGETS); do \
		echo "== fuzz_$$t, $(FUZZ_TIME) s"; \
		$(MKDIR_P) tests/fuzz/found/$$t; \
		tests/fuzz/fuzz_$$t -max_total_time=$(FUZZ_TIME) -print_final_stats=1 \
			-artifact_prefix=tests/fuzz/found/$$t/ tests/fuzz/corpus/$$t \
			tests/fuzz/seeds/$$t || exit 1; \
	done
else
fuzz fuzz-run:
	@echo "make fuzz needs clang with -fsanitize=fuzzer,address,undefined;" \
	      "configure found none (CLANG=$(CLANG)): install clang, or ./configure CLANG=..." >&2
	@exit 1
endif
.PHONY: fuzz fuzz-run
clean-local: clean-fuzz
clean-fuzz:
	rm -rf tests/fuzz/obj tests/fuzz/seeds tests/fuzz/corpus tests/fuzz/found \
		tests/fuzz/libtorsolab-fuzz.a \
		$(FUZZ_BINS)
.PHONY: clean-fuzz

## ---------------------------------------------------------------
## Benchmarks (make bench; not part of make check)
## ---------------------------------------------------------------
EXTRA_PROGRAMS = bench/bench_recompute bench/bench_identify
bench_bench_recompute_SOURCES = bench/bench_recompute.c bench/bench.h
bench_bench_recompute_LDADD = $(CORE_LIBS)
EXTRA_PROGRAMS += bench/bench_cfc
bench_bench_cfc_SOURCES = bench/bench_cfc.c
bench_bench_cfc_LDADD = $(CORE_LIBS)
EXTRA_PROGRAMS += bench/bench_tui
bench_bench_tui_SOURCES = bench/bench_tui.c bench/bench.h
bench_bench_tui_CFLAGS = $(AM_CFLAGS) $(NCURSESW_CFLAGS)
bench_bench_tui_LDADD = $(TUI_LIBS)
EXTRA_DIST += bench/tui_latency.sh bench/sweep.sh
bench_bench_identify_SOURCES = bench/bench_identify.c bench/bench.h
bench_bench_identify_LDADD = $(CORE_LIBS)
EXTRA_PROGRAMS += bench/bench_tui_lesson
bench_bench_tui_lesson_SOURCES = bench/bench_tui_lesson.c bench/bench.h
bench_bench_tui_lesson_CFLAGS = $(AM_CFLAGS) $(NCURSESW_CFLAGS)
bench_bench_tui_lesson_LDADD = $(TUI_LIBS)
EXTRA_PROGRAMS += bench/bench_lesson
bench_bench_lesson_SOURCES = bench/bench_lesson.c bench/bench.h
bench_bench_lesson_LDADD = $(LESSON_LIBS)
EXTRA_PROGRAMS += bench/bench_impact
bench_bench_impact_SOURCES = bench/bench_impact.c bench/bench.h
bench_bench_impact_LDADD = $(CORE_LIBS)
# the fuzz replay drivers (above)
EXTRA_PROGRAMS += $(FUZZ_REPLAY)
CLEANFILES += $(EXTRA_PROGRAMS)

bench: $(EXTRA_PROGRAMS)
	TORSOLAB_DATADIR='$(abs_top_srcdir)/data' bench/bench_recompute
	bench/bench_cfc
	TORSOLAB_DATADIR='$(abs_top_srcdir)/data' bench/bench_tui
	TORSOLAB='$(abs_top_builddir)/src/torsolab' TORSOLAB_TMUX='$(TMUX_PROG)' \
		TORSOLAB_DATADIR='$(abs_top_srcdir)/data' $(SHELL) $(srcdir)/bench/tui_latency.sh
	TORSOLAB_DATADIR='$(abs_top_srcdir)/data' bench/bench_identify
	TORSOLAB_DATADIR='$(abs_top_srcdir)/data' bench/bench_lesson '$(abs_top_srcdir)/lessons'
	TORSOLAB_DATADIR='$(abs_top_srcdir)/data' bench/bench_tui_lesson '$(abs_top_srcdir)/lessons'
	TORSOLAB_DATADIR='$(abs_top_srcdir)/data' bench/bench_impact
	TORSOLAB='$(abs_top_builddir)/src/torsolab' TORSOLAB_DATADIR='$(abs_top_srcdir)/data' \
		$(SHELL) $(srcdir)/bench/sweep.sh
.PHONY: bench

## After `make install`: the installed program finds its installed data
## (run by `make installcheck` and `make distcheck`).
installcheck-local:
	env -u TORSOLAB_DATADIR $(DESTDIR)$(bindir)/torsolab modes > installcheck.out
	grep -q 'File:  $(DESTDIR)$(pkgdatadir)/models/seated-torso.ini' installcheck.out || \
	grep -q 'File:  $(pkgdatadir)/models/seated-torso.ini' installcheck.out
	$(DESTDIR)$(bindir)/torsolab --version
	env -u TORSOLAB_DATADIR $(DESTDIR)$(bindir)/torsolab lesson > installcheck.out
	grep -q 'Lessons in $(DESTDIR)$(pkgdatadir)/lessons:' installcheck.out || \
	grep -q 'Lessons in $(pkgdatadir)/lessons:' installcheck.out
	env -u TORSOLAB_DATADIR $(DESTDIR)$(bindir)/torsolab lesson --check > installcheck.out
	env -u TORSOLAB_DATADIR $(DESTDIR)$(bindir)/torsolab modes -m no-such-model \
		> installcheck.out 2>&1 || test $$? -eq 66
	grep -q 'looked in' installcheck.out
	if grep -q '$(abs_top_srcdir)' installcheck.out; then \
		echo "the installed program searches the source tree: `cat installcheck.out`"; \
		exit 1; fi
	test -f $(DESTDIR)$(docdir)/doc/sources.md
	test -f $(DESTDIR)$(docdir)/doc/figures/impact.png
	rm -f installcheck.out

## ---------------------------------------------------------------
## The README's pictures: made by the tool, committed, never edited
## by hand (`make figures` after a change that moves them)
## ---------------------------------------------------------------
FIGURES = doc/figures/modes.png doc/figures/frf.png doc/figures/impact.png \
	doc/figures/impact-estimate.png doc/figures/application.txt doc/figures/lesson.txt \
	doc/figures/sweep.txt
## the calibration study's figures (doc/impact-comparison.md): from a 10^4-run
## study, scripts/abc-figures.sh, not remade by `make figures` (11 to 19 minutes here)
STUDY_FIGURES = doc/figures/abc-sobol.png doc/figures/abc-accept.png
EXTRA_DIST += doc/figures/capture.sh scripts/abc-figures.sh
## The documentation installed as it lies in the source tree (README.md
## beside doc/, figures in doc/figures/), so its relative links, and the
## seat files' and man pages' "doc/sources.md", hold in $(docdir) too;
## the Slurm recipe with the study guide that explains it.
dist_doc_DATA = README.md
docdocdir = $(docdir)/doc
dist_docdoc_DATA = doc/design.md doc/sources.md doc/impact-comparison.md doc/studies.md
docfiguresdir = $(docdir)/doc/figures
dist_docfigures_DATA = $(FIGURES) $(STUDY_FIGURES)
docscriptsdir = $(docdir)/scripts
dist_docscripts_DATA = scripts/sweep-slurm.sh
figures: src/torsolab
	$(MKDIR_P) $(srcdir)/doc/figures
	TORSOLAB_DATADIR='$(abs_top_srcdir)/data' src/torsolab plot modes --force \
		-o $(srcdir)/doc/figures/modes.png
	TORSOLAB_DATADIR='$(abs_top_srcdir)/data' src/torsolab plot frf --force \
		-o $(srcdir)/doc/figures/frf.png
	TORSOLAB_DATADIR='$(abs_top_srcdir)/data' src/torsolab plot impact --force \
		-o $(srcdir)/doc/figures/impact.png
	TORSOLAB_DATADIR='$(abs_top_srcdir)/data' src/torsolab plot impact --force \
		-m $(abs_top_srcdir)/data/models/seated-torso-estimate.ini \
		-o $(srcdir)/doc/figures/impact-estimate.png
	TORSOLAB='$(abs_top_builddir)/src/torsolab' TORSOLAB_DATADIR='$(abs_top_srcdir)/data' \
		$(SHELL) $(srcdir)/doc/figures/capture.sh $(srcdir)/doc/figures/application.txt
	TORSOLAB='$(abs_top_builddir)/src/torsolab' TORSOLAB_DATADIR='$(abs_top_srcdir)/data' \
		$(SHELL) $(srcdir)/doc/figures/capture.sh $(srcdir)/doc/figures/lesson.txt lesson 1
	TORSOLAB='$(abs_top_builddir)/src/torsolab' TORSOLAB_DATADIR='$(abs_top_srcdir)/data' \
		CAPTURE_KEYS='Down Down Down Down w' CAPTURE_WAIT='points (flexible, rigid) in' \
		$(SHELL) $(srcdir)/doc/figures/capture.sh $(srcdir)/doc/figures/sweep.txt
.PHONY: figures
