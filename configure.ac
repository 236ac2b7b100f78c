dnl torsolab: structural dynamics of the seated human spine and the
dnl seat-coupled rear impact it feeds.  Process with `autoreconf -fi`.

dnl ---------------------------------------------------------------
dnl Package
dnl ---------------------------------------------------------------
AC_PREREQ([2.69])
AC_INIT([torsolab], [0.1.0], [], [torsolab])
AC_CONFIG_SRCDIR([src/core/model.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_CONFIG_HEADERS([config.h])
AH_BOTTOM([/* An inline function the compiler must inline (the small loops of the
   equations, written once and copied per size or per call site). */
#if defined(__GNUC__)
#define TL_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define TL_ALWAYS_INLINE inline
#endif])
AM_INIT_AUTOMAKE([1.15 foreign subdir-objects std-options -Wall -Werror -Wno-portability])
AM_SILENT_RULES([yes])

dnl ---------------------------------------------------------------
dnl Compiler
dnl ---------------------------------------------------------------
AC_PROG_CC
AM_PROG_AR
AC_PROG_RANLIB
AC_DEFINE([_GNU_SOURCE], [1], [Use GNU extensions (mkdtemp, strdup, sigaction).])

AC_ARG_ENABLE([werror],
  [AS_HELP_STRING([--enable-werror], [treat compiler warnings as errors])],
  [], [enable_werror=no])
WARN_CFLAGS="-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wpointer-arith -Wformat=2"
AS_IF([test "x$enable_werror" = xyes], [WARN_CFLAGS="$WARN_CFLAGS -Werror"])
AC_SUBST([WARN_CFLAGS])

AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers], [build with -fsanitize=address,undefined])],
  [], [enable_sanitizers=no])
SAN_CFLAGS=
AS_IF([test "x$enable_sanitizers" = xyes],
  [SAN_CFLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"])
AC_SUBST([SAN_CFLAGS])

dnl Fuzzing (make fuzz): the parser targets of tests/fuzz/ need clang with
dnl libFuzzer and the sanitizers; without them `make fuzz` says so.  The
dnl same targets are replayed on their corpus by make check with any compiler.
AC_ARG_VAR([CLANG], [clang for the libFuzzer targets of make fuzz])
AC_PATH_PROGS([CLANG], [clang], [])
have_fuzzer=no
AS_IF([test -n "$CLANG"], [
  AC_MSG_CHECKING([whether $CLANG supports -fsanitize=fuzzer,address,undefined])
  cat >conftest-fuzz.c <<'_TL_EOF'
#include <stddef.h>
#include <stdint.h>
int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n);
int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { return d && n ? 0 : 0; }
_TL_EOF
  AS_IF([$CLANG -fsanitize=fuzzer,address,undefined conftest-fuzz.c -o conftest-fuzz \
         >&AS_MESSAGE_LOG_FD 2>&1], [have_fuzzer=yes])
  rm -f conftest-fuzz.c conftest-fuzz
  AC_MSG_RESULT([$have_fuzzer])
])
AM_CONDITIONAL([HAVE_FUZZER], [test "x$have_fuzzer" = xyes])

dnl ---------------------------------------------------------------
dnl Libraries (pkg-config first; each failure names its Debian package)
dnl ---------------------------------------------------------------
PKG_PROG_PKG_CONFIG
AS_IF([test -z "$PKG_CONFIG"],
  [AC_MSG_ERROR([pkg-config not found: install the Debian package pkg-config])])

PKG_CHECK_MODULES([LAPACKE], [lapacke], [],
  [AC_MSG_ERROR([LAPACKE not found (pkg-config lapacke): install the Debian package liblapacke-dev])])
PKG_CHECK_MODULES([LAPACK], [lapack], [],
  [AC_MSG_ERROR([LAPACK not found (pkg-config lapack): install the Debian package liblapack-dev])])
PKG_CHECK_MODULES([BLAS], [blas], [],
  [AC_MSG_ERROR([BLAS not found (pkg-config blas): install the Debian package libblas-dev])])
PKG_CHECK_MODULES([NCURSESW], [ncursesw], [],
  [AC_MSG_ERROR([ncursesw not found (pkg-config ncursesw): install the Debian package libncurses-dev])])
PKG_CHECK_MODULES([GSL], [gsl], [],
  [AC_MSG_ERROR([GSL not found (pkg-config gsl): install the Debian package libgsl-dev])])
AC_SEARCH_LIBS([sqrt], [m])

dnl ---------------------------------------------------------------
dnl Run-time tools (not needed to build)
dnl ---------------------------------------------------------------
AC_PATH_PROG([GNUPLOT], [gnuplot], [])
# TMUX_PROG, not TMUX: inside a tmux session TMUX holds the session's socket,
# and AC_PATH_PROG takes a variable already set as the user's choice of program
AC_ARG_VAR([TMUX_PROG], [tmux program for the terminal tests])
AC_PATH_PROG([TMUX_PROG], [tmux], [])
AC_PATH_PROG([MANDOC], [mandoc], [])
AC_PATH_PROG([GROFF], [groff], [])
AC_PATH_PROGS([PYTHON3], [python3], [python3], [/usr/bin:$PATH])
AM_CONDITIONAL([HAVE_MANDOC], [test -n "$MANDOC"])

dnl ---------------------------------------------------------------
dnl Output
dnl ---------------------------------------------------------------
AC_CONFIG_FILES([Makefile])
AC_OUTPUT

AC_MSG_NOTICE([
  torsolab $PACKAGE_VERSION configured
    compiler:     $CC $CFLAGS
    warnings:     $WARN_CFLAGS
    sanitizers:   $enable_sanitizers
    fuzzing:      $have_fuzzer (make fuzz${CLANG:+, $CLANG})
    LAPACKE:      $LAPACKE_LIBS $LAPACK_LIBS $BLAS_LIBS
    ncursesw:     $NCURSESW_LIBS
    GSL:          $GSL_LIBS
    data dir:     ${datadir}/torsolab
    gnuplot:      ${GNUPLOT:-not found (needed at run time for figures only)}
    tmux:         ${TMUX_PROG:-not found (terminal tests will be skipped)}
])
