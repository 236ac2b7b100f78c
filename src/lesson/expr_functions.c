/*
 * expr_functions.c - the built-in quantities of the lesson language
 * (expr.h): one row of tl_expr_functions per function or variable, holding
 * its name, arguments, unit, help and its evaluator (expr_int.h lists which
 * file holds each), and the metrics impact(...) takes.  The manual's table
 * is printed from the same rows (`torsolab lesson --functions`), so the two
 * cannot drift apart; a new function is one row here and one evaluator.
 * The rows are in the manual's order.
 */
#include "config.h"
#include "expr_int.h"

#include <math.h>
#include <string.h>

#define NUM TL_ARG_NUMBER
#define V -1
const tl_expr_function tl_expr_functions[] = {
	{ .name = "pi", .nargs = V, .args = "", .unit = "",
	  .eval = expr_fn_pi,
	  .help = "3.14159..." },
	{ .name = "g", .nargs = V, .args = "", .unit = "m/s^2",
	  .eval = expr_fn_g,
	  .help = "gravity in the linear model's stiffness (0 when gravity or its stiffness is "
		  "off)" },
	{ .name = "ndof", .nargs = V, .args = "", .unit = "",
	  .eval = expr_fn_ndof,
	  .help = "degrees of freedom (unlocked joints)" },
	{ .name = "nosc", .nargs = V, .args = "", .unit = "",
	  .analysis = 1, .eval = expr_fn_nosc,
	  .help = "number of oscillatory damped modes" },
	{ .name = "nunstable", .nargs = V, .args = "", .unit = "",
	  .analysis = 1, .eval = expr_fn_nunstable,
	  .help = "number of undamped modes with omega^2 < 0 (buckling)" },
	{ .name = "total_mass", .nargs = V, .args = "", .unit = "kg",
	  .eval = expr_fn_total_mass,
	  .help = "mass of the whole chain" },
	{ .name = "ntargets", .nargs = V, .args = "", .unit = "",
	  .eval = expr_fn_ntargets,
	  .help = "number of modal targets (@targets)" },
	{ .name = "target_fmin", .nargs = V, .args = "", .unit = "Hz",
	  .eval = expr_fn_target_fmin,
	  .help = "the targets' min_frequency: model modes below it are not paired" },
	{ .name = "npaired", .nargs = V, .args = "", .unit = "",
	  .analysis = 1, .eval = expr_fn_npaired,
	  .help = "number of targets paired with a model mode (see paired)" },
	{ .name = "pulse_dv", .nargs = V, .args = "", .unit = "m/s",
	  .eval = expr_fn_pulse_dv,
	  .help = "velocity change of the lesson's pulse" },
	{ .name = "pulse_peak", .nargs = V, .args = "", .unit = "m/s^2",
	  .eval = expr_fn_pulse_peak,
	  .help = "peak sled acceleration" },
	{ .name = "pulse_duration", .nargs = V, .args = "", .unit = "s",
	  .eval = expr_fn_pulse_duration,
	  .help = "duration of the pulse" },
	{ .name = "pulse_rise", .nargs = V, .args = "", .unit = "s",
	  .eval = expr_fn_pulse_rise,
	  .help = "time from onset to the peak" },
	{ .name = "pulse_slope", .nargs = V, .args = "", .unit = "m/s^3",
	  .eval = expr_fn_pulse_slope,
	  .help = "mean slope between 10 % and 90 % of the peak on the rising edge" },
	{ .name = "f", .nargs = 1, .arg = { NUM }, .args = "r", .unit = "Hz",
	  .analysis = 1, .eval = expr_fn_f,
	  .help = "undamped natural frequency of mode r, sqrt(omega^2)/2pi; negative, "
		  "-sqrt(-omega^2)/2pi, for a buckling mode" },
	{ .name = "omega2", .nargs = 1, .arg = { NUM }, .args = "r", .unit = "1/s^2",
	  .analysis = 1, .eval = expr_fn_omega2,
	  .help = "eigenvalue omega^2 of K phi = omega^2 M phi, mode r" },
	{ .name = "fn", .nargs = 1, .arg = { NUM }, .args = "r", .unit = "Hz",
	  .analysis = 1, .eval = expr_fn_fn,
	  .help = "natural frequency |lambda|/2pi of damped mode r" },
	{ .name = "zeta", .nargs = 1, .arg = { NUM }, .args = "r", .unit = "",
	  .analysis = 1, .eval = expr_fn_zeta,
	  .help = "damping ratio -Re(lambda)/|lambda| of damped mode r" },
	{ .name = "fd", .nargs = 1, .arg = { NUM }, .args = "r", .unit = "Hz",
	  .analysis = 1, .eval = expr_fn_fd,
	  .help = "damped frequency Im(lambda)/2pi of damped mode r" },
	{ .name = "phi", .nargs = 2, .arg = { NUM, TL_ARG_JOINT }, .args = "r, J", .unit = "1/sqrt(kg m^2)",
	  .analysis = 1, .eval = expr_fn_phi,
	  .help = "rotation of joint J in undamped mode r (phi^T M phi = 1, largest component "
		  "positive)" },
	{ .name = "shape", .nargs = 2, .arg = { NUM, TL_ARG_JOINT }, .args = "r, J", .unit = "",
	  .analysis = 1, .eval = expr_fn_shape,
	  .help = "magnitude of joint J's rotation in damped mode r (largest is 1)" },
	{ .name = "phase", .nargs = 2, .arg = { NUM, TL_ARG_JOINT }, .args = "r, J", .unit = "deg",
	  .analysis = 1, .eval = expr_fn_phase,
	  .help = "phase of joint J's rotation in damped mode r (the largest is at 0)" },
	{ .name = "mpc", .nargs = 1, .arg = { NUM }, .args = "r", .unit = "",
	  .analysis = 1, .eval = expr_fn_mpc,
	  .help = "modal phase collinearity of damped mode r: 1 for a real mode" },
	{ .name = "mac", .nargs = 2, .arg = { NUM, NUM }, .args = "r, s", .unit = "",
	  .analysis = 1, .eval = expr_fn_mac,
	  .help = "MAC of undamped modes r and s (plain inner product)" },
	{ .name = "macd", .nargs = 2, .arg = { NUM, NUM }, .args = "r, s", .unit = "",
	  .analysis = 1, .eval = expr_fn_macd,
	  .help = "MAC of damped mode r and undamped mode s" },
	{ .name = "M", .nargs = 2, .arg = { TL_ARG_JOINT, TL_ARG_JOINT }, .args = "J1, J2", .unit = "kg m^2",
	  .analysis = 1, .eval = expr_fn_M,
	  .help = "mass matrix entry" },
	{ .name = "K", .nargs = 2, .arg = { TL_ARG_JOINT, TL_ARG_JOINT }, .args = "J1, J2", .unit = "N m/rad",
	  .analysis = 1, .eval = expr_fn_K,
	  .help = "stiffness matrix entry, springs plus gravity" },
	{ .name = "Ks", .nargs = 2, .arg = { TL_ARG_JOINT, TL_ARG_JOINT }, .args = "J1, J2", .unit = "N m/rad",
	  .analysis = 1, .eval = expr_fn_Ks,
	  .help = "joint-spring part of K (diagonal)" },
	{ .name = "Kg", .nargs = 2, .arg = { TL_ARG_JOINT, TL_ARG_JOINT }, .args = "J1, J2", .unit = "N m/rad",
	  .analysis = 1, .eval = expr_fn_Kg,
	  .help = "gravity (geometric) part of K" },
	{ .name = "C", .nargs = 2, .arg = { TL_ARG_JOINT, TL_ARG_JOINT }, .args = "J1, J2", .unit = "N m s/rad",
	  .analysis = 1, .eval = expr_fn_C,
	  .help = "damping matrix entry (joint dashpots: diagonal)" },
	{ .name = "phiMphi", .nargs = 2, .arg = { NUM, NUM }, .args = "r, s", .unit = "",
	  .analysis = 1, .eval = expr_fn_phiMphi,
	  .help = "phi_r^T M phi_s (1 if r = s, else 0)" },
	{ .name = "phiKphi", .nargs = 2, .arg = { NUM, NUM }, .args = "r, s", .unit = "1/s^2",
	  .analysis = 1, .eval = expr_fn_phiKphi,
	  .help = "phi_r^T K phi_s (omega_r^2 if r = s, else 0)" },
	{ .name = "phiCphi", .nargs = 2, .arg = { NUM, NUM }, .args = "r, s", .unit = "1/s",
	  .analysis = 1, .eval = expr_fn_phiCphi,
	  .help = "phi_r^T C phi_s (2 zeta omega_r for proportional damping; off the diagonal "
		  "the coupling that makes modes complex)" },
	{ .name = "gamma", .nargs = 2, .arg = { NUM, TL_ARG_AXIS }, .args = "r, AXIS", .unit = "sqrt(kg)",
	  .analysis = 1, .eval = expr_fn_gamma,
	  .help = "participation factor phi_r^T b of mode r for platform motion along x or z" },
	{ .name = "meff", .nargs = 2, .arg = { NUM, TL_ARG_AXIS }, .args = "r, AXIS", .unit = "kg",
	  .analysis = 1, .eval = expr_fn_meff,
	  .help = "effective modal mass gamma^2 of mode r along x or z" },
	{ .name = "dfdk", .nargs = 2, .arg = { NUM, TL_ARG_JOINT }, .args = "r, J", .unit = "Hz per N m/rad",
	  .analysis = 1, .eval = expr_fn_dfdk,
	  .help = "sensitivity of f(r) to joint J's stiffness" },
	{ .name = "dfdm", .nargs = 2, .arg = { NUM, TL_ARG_SEGMENT }, .args = "r, S", .unit = "Hz/kg",
	  .analysis = 1, .eval = expr_fn_dfdm,
	  .help = "sensitivity of f(r) to segment S's mass (geometry fixed)" },
	{ .name = "dfdJ", .nargs = 2, .arg = { NUM, TL_ARG_SEGMENT }, .args = "r, S", .unit = "Hz per kg m^2",
	  .analysis = 1, .eval = expr_fn_dfdJ,
	  .help = "sensitivity of f(r) to segment S's inertia" },
	{ .name = "dzdc", .nargs = 2, .arg = { NUM, TL_ARG_JOINT }, .args = "r, J", .unit = "per N m s/rad",
	  .analysis = 1, .eval = expr_fn_dzdc,
	  .help = "sensitivity of zeta(r) to joint J's damping" },
	{ .name = "dfndk", .nargs = 2, .arg = { NUM, TL_ARG_JOINT }, .args = "r, J", .unit = "Hz per N m/rad",
	  .analysis = 1, .eval = expr_fn_dfndk,
	  .help = "sensitivity of fn(r), damped, to joint J's stiffness" },
	{ .name = "xpos", .nargs = 1, .arg = { TL_ARG_POINT }, .args = "P", .unit = "m",
	  .analysis = 1, .eval = expr_fn_xpos,
	  .help = "forward position of point P in the posture (first joint at 0)" },
	{ .name = "zpos", .nargs = 1, .arg = { TL_ARG_POINT }, .args = "P", .unit = "m",
	  .analysis = 1, .eval = expr_fn_zpos,
	  .help = "height of point P above the first joint" },
	{ .name = "frf", .nargs = 2, .arg = { TL_ARG_CHANNEL, NUM }, .args = "CH, f", .unit = "kg or 1 or rad/m",
	  .analysis = 1, .eval = expr_fn_frf,
	  .help = "magnitude of a frequency response at frequency f (Hz)" },
	{ .name = "frf_phase", .nargs = 2, .arg = { TL_ARG_CHANNEL, NUM }, .args = "CH, f", .unit = "deg",
	  .analysis = 1, .eval = expr_fn_frf_phase,
	  .help = "phase of a frequency response at frequency f (Hz)" },
	{ .name = "frf_avg", .nargs = 3, .arg = { TL_ARG_CHANNEL, NUM, NUM }, .args = "CH, f1, f2", .unit = "as frf",
	  .analysis = 1, .eval = expr_fn_frf_avg,
	  .help = "mean magnitude of a response over f1 to f2 (Hz; grid points of the band)" },
	{ .name = "frf_pulse", .nargs = 1, .arg = { TL_ARG_CHANNEL }, .args = "CH", .unit = "as frf",
	  .analysis = 1, .eval = expr_fn_frf_pulse,
	  .help = "magnitude of a response weighted by the pulse's spectrum over the band: sum "
		  "|H| S / sum S with S = pulse_spectrum" },
	{ .name = "npeaks", .nargs = 1, .arg = { TL_ARG_CHANNEL }, .args = "CH", .unit = "",
	  .analysis = 1, .eval = expr_fn_npeaks,
	  .help = "number of peaks of a response over the lesson's frequency band" },
	{ .name = "peak_f", .nargs = 2, .arg = { TL_ARG_CHANNEL, NUM }, .args = "CH, k", .unit = "Hz",
	  .analysis = 1, .eval = expr_fn_peak_f,
	  .help = "frequency of the k-th peak (ascending) of a response" },
	{ .name = "peak_mag", .nargs = 2, .arg = { TL_ARG_CHANNEL, NUM }, .args = "CH, k", .unit = "as frf",
	  .analysis = 1, .eval = expr_fn_peak_mag,
	  .help = "height of the k-th peak" },
	{ .name = "peak_zeta", .nargs = 2, .arg = { TL_ARG_CHANNEL, NUM }, .args = "CH, k", .unit = "",
	  .analysis = 1, .eval = expr_fn_peak_zeta,
	  .help = "half-power damping estimate (f2 - f1)/(2 f) of the k-th peak" },
	{ .name = "peak_f1", .nargs = 2, .arg = { TL_ARG_CHANNEL, NUM }, .args = "CH, k", .unit = "Hz",
	  .analysis = 1, .eval = expr_fn_peak_f1,
	  .help = "lower half-power frequency of the k-th peak" },
	{ .name = "peak_f2", .nargs = 2, .arg = { TL_ARG_CHANNEL, NUM }, .args = "CH, k", .unit = "Hz",
	  .analysis = 1, .eval = expr_fn_peak_f2,
	  .help = "upper half-power frequency of the k-th peak" },
	{ .name = "target_f", .nargs = 1, .arg = { NUM }, .args = "k", .unit = "Hz",
	  .eval = expr_fn_target_f,
	  .help = "frequency of target mode k" },
	{ .name = "target_zeta", .nargs = 1, .arg = { NUM }, .args = "k", .unit = "",
	  .eval = expr_fn_target_zeta,
	  .help = "damping ratio of target mode k" },
	{ .name = "paired", .nargs = 1, .arg = { NUM }, .args = "k", .unit = "",
	  .eval = expr_fn_paired,
	  .help = "number r of the damped mode paired with target k (fn(r), zeta(r)...)" },
	{ .name = "paired_fn", .nargs = 1, .arg = { NUM }, .args = "k", .unit = "Hz",
	  .eval = expr_fn_paired_fn,
	  .help = "natural frequency of the damped mode paired with target k (the rule of "
		  "torsolab modes and identify)" },
	{ .name = "paired_zeta", .nargs = 1, .arg = { NUM }, .args = "k", .unit = "",
	  .eval = expr_fn_paired_zeta,
	  .help = "damping ratio of that mode" },
	{ .name = "fit_f", .nargs = V, .args = "", .unit = "",
	  .analysis = 1, .eval = expr_fn_fit_f,
	  .help = "r.m.s. relative frequency error of the paired modes, sqrt(mean "
		  "(paired_fn/target_f - 1)^2); an error unless every target is paired" },
	{ .name = "fit_zeta", .nargs = V, .args = "", .unit = "",
	  .analysis = 1, .eval = expr_fn_fit_zeta,
	  .help = "r.m.s. damping-ratio error of the paired modes, sqrt(mean (paired_zeta - "
		  "target_zeta)^2)" },
	{ .name = "sqrt", .nargs = 1, .arg = { NUM }, .args = "x", .unit = "",
	  .eval = expr_fn_sqrt,
	  .help = "square root" },
	{ .name = "abs", .nargs = 1, .arg = { NUM }, .args = "x", .unit = "",
	  .eval = expr_fn_abs,
	  .help = "absolute value" },
	{ .name = "exp", .nargs = 1, .arg = { NUM }, .args = "x", .unit = "",
	  .eval = expr_fn_exp,
	  .help = "exponential" },
	{ .name = "log", .nargs = 1, .arg = { NUM }, .args = "x", .unit = "",
	  .eval = expr_fn_log,
	  .help = "natural logarithm" },
	{ .name = "log10", .nargs = 1, .arg = { NUM }, .args = "x", .unit = "",
	  .eval = expr_fn_log10,
	  .help = "decimal logarithm" },
	{ .name = "sin", .nargs = 1, .arg = { NUM }, .args = "x", .unit = "",
	  .eval = expr_fn_sin,
	  .help = "sine (radians)" },
	{ .name = "cos", .nargs = 1, .arg = { NUM }, .args = "x", .unit = "",
	  .eval = expr_fn_cos,
	  .help = "cosine (radians)" },
	{ .name = "tan", .nargs = 1, .arg = { NUM }, .args = "x", .unit = "",
	  .eval = expr_fn_tan,
	  .help = "tangent (radians)" },
	{ .name = "asin", .nargs = 1, .arg = { NUM }, .args = "x", .unit = "rad",
	  .eval = expr_fn_asin,
	  .help = "arc sine" },
	{ .name = "acos", .nargs = 1, .arg = { NUM }, .args = "x", .unit = "rad",
	  .eval = expr_fn_acos,
	  .help = "arc cosine" },
	{ .name = "atan", .nargs = 1, .arg = { NUM }, .args = "x", .unit = "rad",
	  .eval = expr_fn_atan,
	  .help = "arc tangent" },
	{ .name = "atan2", .nargs = 2, .arg = { NUM, NUM }, .args = "y, x", .unit = "rad",
	  .eval = expr_fn_atan2,
	  .help = "atan2(y, x)" },
	{ .name = "min", .nargs = 2, .arg = { NUM, NUM }, .args = "a, b", .unit = "",
	  .eval = expr_fn_min,
	  .help = "smaller of two values" },
	{ .name = "max", .nargs = 2, .arg = { NUM, NUM }, .args = "a, b", .unit = "",
	  .eval = expr_fn_max,
	  .help = "larger of two values" },
	{ .name = "deg", .nargs = 1, .arg = { NUM }, .args = "x", .unit = "deg",
	  .eval = expr_fn_deg,
	  .help = "radians to degrees" },
	{ .name = "rad", .nargs = 1, .arg = { NUM }, .args = "x", .unit = "rad",
	  .eval = expr_fn_rad,
	  .help = "degrees to radians" },
	{ .name = "pulse_a", .nargs = 1, .arg = { NUM }, .args = "t", .unit = "m/s^2",
	  .eval = expr_fn_pulse_a,
	  .help = "sled acceleration at time t (s)" },
	{ .name = "pulse_v", .nargs = 1, .arg = { NUM }, .args = "t", .unit = "m/s",
	  .eval = expr_fn_pulse_v,
	  .help = "sled velocity change up to time t (s)" },
	{ .name = "pulse_spectrum", .nargs = 1, .arg = { NUM }, .args = "f", .unit = "",
	  .eval = expr_fn_pulse_spectrum,
	  .help = "|integral of a(t) exp(-2 pi i f t) dt| / delta-V: the pulse's content at "
		  "frequency f (Hz), 1 at f = 0" },
	{ .name = "shock_primary", .nargs = 2, .arg = { NUM, NUM }, .args = "f, zeta", .unit = "m/s^2",
	  .eval = expr_fn_shock_primary,
	  .help = "largest absolute acceleration, while the pulse lasts, of a one-degree-of-freedom "
		  "system (f Hz, damping ratio zeta) on the sled: the primary shock spectrum" },
	{ .name = "shock_residual", .nargs = 2, .arg = { NUM, NUM }, .args = "f, zeta", .unit = "m/s^2",
	  .eval = expr_fn_shock_residual,
	  .help = "the same after the pulse: the residual shock spectrum" },
	{ .name = "shock_travel", .nargs = 2, .arg = { NUM, NUM }, .args = "f, zeta", .unit = "m",
	  .eval = expr_fn_shock_travel,
	  .help = "largest travel of that system into its support (the mass behind the sled), "
		  "during the pulse or after it" },
	{ .name = "start", .nargs = 1, .arg = { TL_ARG_LAZY }, .args = "EXPR", .unit = "",
	  .eval = expr_fn_start,
	  .help = "value of an expression in the state the current task started from" },
	{ .name = "initial", .nargs = 1, .arg = { TL_ARG_LAZY }, .args = "EXPR", .unit = "",
	  .eval = expr_fn_initial,
	  .help = "value of an expression in the lesson's starting model (and seat)" },
	{ .name = "rigid", .nargs = 1, .arg = { TL_ARG_LAZY }, .args = "EXPR", .unit = "",
	  .eval = expr_fn_rigid,
	  .help = "value of an expression for the paper's rigid torso: the present model with "
		  "every joint below T1 locked" },
	{ .name = "flexible", .nargs = 1, .arg = { TL_ARG_LAZY }, .args = "EXPR", .unit = "",
	  .eval = expr_fn_flexible,
	  .help = "the same for the flexible torso: every joint below T1 unlocked" },
	{ .name = "with", .nargs = 3, .arg = { TL_ARG_LAZY, TL_ARG_LAZY, TL_ARG_LAZY },
	  .args = "P, V, EXPR", .unit = "",
	  .eval = expr_fn_with,
	  .help = "value of an expression with parameter P (JOINT.KEY, SEGMENT.KEY, gravity, "
		  "seat.SECTION.KEY) set to V: a what-if (V is evaluated on the present state)" },
	{ .name = "nvary", .nargs = V, .args = "", .unit = "",
	  .eval = expr_fn_nvary,
	  .help = "number of the lesson's @vary values (k of the Sobol indices' design)" },
	{ .name = "sobol_first", .nargs = 3, .arg = { TL_ARG_LAZY, TL_ARG_LAZY, TL_ARG_LAZY },
	  .args = "EXPR, P, N", .unit = "",
	  .eval = expr_fn_sobol_first,
	  .help = "first-order Sobol index of EXPR for P, one of the lesson's @vary values, all "
		  "varied uniformly together: Saltelli's design of N base rows, as torsolab sweep "
		  "--analyse" },
	{ .name = "sobol_total", .nargs = 3, .arg = { TL_ARG_LAZY, TL_ARG_LAZY, TL_ARG_LAZY },
	  .args = "EXPR, P, N", .unit = "",
	  .eval = expr_fn_sobol_total,
	  .help = "total Sobol index of EXPR for P (Jansen's estimator), the same design" },
	{ .name = "impact", .nargs = 1, .arg = { TL_ARG_METRIC }, .args = "METRIC", .unit = "SI",
	  .eval = expr_fn_impact,
	  .help = "a figure of the seat-coupled rear impact of the present model (@seat, "
		  "@pulse): flexible torso, or inside rigid(...) the paper's rigid torso" },
	{ .name = "paper", .nargs = 1, .arg = { TL_ARG_PAPER }, .args = "KEY", .unit = "",
	  .eval = expr_fn_paper,
	  .help = "a figure the reference paper reports, quoted from its one table "
		  "(core/paper.c; KEY as `torsolab lesson --functions` lists): per cent or mm" },
};
const size_t tl_expr_nfunctions = sizeof tl_expr_functions / sizeof tl_expr_functions[0];
#undef NUM
#undef V

int
expr_find_function(const char *name)
{
	for (size_t i = 0; i < tl_expr_nfunctions; i++)
		if (strcmp(tl_expr_functions[i].name, name) == 0)
			return (int)i;
	return -1;
}

/* impact(...) metrics: the names `torsolab impact --metrics` prints, values in SI. */
enum {
	M_T1_PEAK, M_T1_TIME, M_T1_SLOPE, M_T1S_PEAK, M_T1S_TIME, M_T1S_SLOPE,
	M_C1T1_DX, M_C1T1_DX_T, M_C1T1_VX_MAX, M_C1T1_VX_MIN,
	M_C1T1S_DX, M_C1T1S_DX_T, M_C1T1S_VX_MAX, M_C1T1S_VX_MIN,
	M_ROT_MAX, M_ROT_MIN, M_ROT_FIRST, M_TORSO_ROT, M_HEAD_ROT,
	M_NIC, M_NIC_T, M_NKM, M_THRC_S, M_THRC_E, M_REBOUND,
	M_FX_MAX, M_FX_MIN, M_FZ_MAX, M_MY_MAX, M_MY_MIN,
	M_BACK, M_T1_X_MIN, M_T1_Z_MAX, M_ENERGY
};

const tl_expr_metric tl_expr_metrics[] = {
	[M_T1_PEAK] = { "t1_ax_peak", "m/s^2", "T1 x-acceleration peak (CFC 60, T1's frame)" },
	[M_T1_TIME] = { "t1_ax_peak_time", "s", "its time from pulse onset" },
	[M_T1_SLOPE] = { "t1_ax_rise_slope", "m/s^3",
			 "its mean slope between 10 % and 90 % of the peak on the rising edge" },
	[M_T1S_PEAK] = { "t1_ax_sled_peak", "m/s^2", "the same along the sled's x axis" },
	[M_T1S_TIME] = { "t1_ax_sled_peak_time", "s", "its time" },
	[M_T1S_SLOPE] = { "t1_ax_sled_rise_slope", "m/s^3", "its 10-90 % rise slope" },
	[M_C1T1_DX] = { "c1_t1_dx_max", "m",
			"largest C1-T1 relative displacement in T1's frame (+ rearward)" },
	[M_C1T1_DX_T] = { "c1_t1_dx_max_time", "s", "its time" },
	[M_C1T1_VX_MAX] = { "c1_t1_vx_max", "m/s",
			    "largest C1-T1 relative velocity in T1's frame (+ rearward)" },
	[M_C1T1_VX_MIN] = { "c1_t1_vx_min", "m/s", "smallest C1-T1 relative velocity" },
	[M_C1T1S_DX] = { "c1_t1_dx_sled_max", "m",
			 "largest C1-T1 relative displacement along the sled's x axis (+ rearward): "
			 "the paper's measure" },
	[M_C1T1S_DX_T] = { "c1_t1_dx_sled_max_time", "s", "its time" },
	[M_C1T1S_VX_MAX] = { "c1_t1_vx_sled_max", "m/s",
			     "largest C1-T1 relative velocity along the sled's x axis (+ rearward)" },
	[M_C1T1S_VX_MIN] = { "c1_t1_vx_sled_min", "m/s", "its smallest" },
	[M_ROT_MAX] = { "head_torso_rotation_max", "rad", "largest head-torso rotation (+ retraction)" },
	[M_ROT_MIN] = { "head_torso_rotation_min", "rad", "smallest (- extension)" },
	[M_ROT_FIRST] = { "head_torso_first", "",
			  "sign of its first excursion beyond 1 deg: +1 retraction, -1 extension, 0 none" },
	[M_TORSO_ROT] = { "torso_rot_max", "rad", "largest rearward rotation of the upper torso" },
	[M_HEAD_ROT] = { "head_rot_max", "rad", "largest rearward rotation of the head" },
	[M_NIC] = { "nic_max", "m^2/s^2", "NIC max (Bostrom 1996), up to the end of head-restraint contact" },
	[M_NIC_T] = { "nic_time", "s", "its time" },
	[M_NKM] = { "nkm_max", "", "Nkm max (Schmitt et al. 2001), the worst of its four cases" },
	[M_THRC_S] = { "thrc_start", "s", "head-restraint contact: start (T-HRC)" },
	[M_THRC_E] = { "thrc_end", "s", "head-restraint contact: end" },
	[M_REBOUND] = { "rebound_velocity", "m/s", "head rebound velocity relative to the sled" },
	[M_FX_MAX] = { "neck_fx_max", "N", "largest upper-neck shear force" },
	[M_FX_MIN] = { "neck_fx_min", "N", "smallest upper-neck shear force" },
	[M_FZ_MAX] = { "neck_fz_max", "N", "largest upper-neck tension" },
	[M_MY_MAX] = { "neck_my_max", "N m", "largest upper-neck moment (+ flexion)" },
	[M_MY_MIN] = { "neck_my_min", "N m", "smallest upper-neck moment" },
	[M_BACK] = { "backrest_rot_max", "rad", "largest backrest rotation" },
	[M_T1_X_MIN] = { "t1_x_min", "m", "T1's largest rearward displacement in the sled frame (< 0)" },
	[M_T1_Z_MAX] = { "t1_z_max", "m", "T1's largest rise (ramping)" },
	[M_ENERGY] = { "energy_closure", "", "energy-account closure error over its scale" },
};
const size_t tl_expr_nmetrics = sizeof tl_expr_metrics / sizeof tl_expr_metrics[0];

/* Value of metric k of a run; NAN when the run has none (no contact, no rebound). */
double
expr_metric_value(const tl_impact_metrics *m, int k)
{
	const double d2r = M_PI / 180.0;

	switch (k) {
	case M_T1_PEAK: return m->t1_rise.peak;
	case M_T1_TIME: return m->t1_rise.t_peak;
	case M_T1_SLOPE: return m->t1_rise.slope;
	case M_T1S_PEAK: return m->t1_sled_rise.peak;
	case M_T1S_TIME: return m->t1_sled_rise.t_peak;
	case M_T1S_SLOPE: return m->t1_sled_rise.slope;
	case M_C1T1_DX: return m->c1t1_dx_max;
	case M_C1T1_DX_T: return m->c1t1_dx_t;
	case M_C1T1_VX_MAX: return m->c1t1_vx_max;
	case M_C1T1_VX_MIN: return m->c1t1_vx_min;
	case M_C1T1S_DX: return m->c1t1_sled_dx_max;
	case M_C1T1S_DX_T: return m->c1t1_sled_dx_t;
	case M_C1T1S_VX_MAX: return m->c1t1_sled_vx_max;
	case M_C1T1S_VX_MIN: return m->c1t1_sled_vx_min;
	case M_ROT_MAX: return m->rot_max * d2r;
	case M_ROT_MIN: return m->rot_min * d2r;
	case M_ROT_FIRST:
		return m->rot_pattern == TL_ROT_NONE ? 0
		       : (m->rot_pattern == TL_ROT_RETRACTION_ONLY ||
			  m->rot_pattern == TL_ROT_RETRACTION_EXTENSION) ? 1 : -1;
	case M_TORSO_ROT: return m->torso_rot_max * d2r;
	case M_HEAD_ROT: return m->head_rot_max * d2r;
	case M_NIC: return m->nic.max;
	case M_NIC_T: return m->nic.t_max;
	case M_NKM: return m->nkm.max;
	case M_THRC_S: return m->thrc.contact ? m->thrc.t_start : NAN;
	case M_THRC_E: return m->thrc.contact ? m->thrc.t_end : NAN;
	case M_REBOUND: return m->have_rebound ? m->rebound.velocity : NAN;
	case M_FX_MAX: return m->neck_fx_max;
	case M_FX_MIN: return m->neck_fx_min;
	case M_FZ_MAX: return m->neck_fz_max;
	case M_MY_MAX: return m->neck_my_max;
	case M_MY_MIN: return m->neck_my_min;
	case M_BACK: return m->backrest_rot_max * d2r;
	case M_T1_X_MIN: return m->t1_dx_min;
	case M_T1_Z_MAX: return m->t1_dz_max;
	case M_ENERGY: return m->energy_error;
	}
	return NAN;
}
