/* foilcat: the C master of the FoilingCatamaran FMU.
 *
 *   foilcat SCENARIO [options]
 *
 * Loads the .fmu (fcm_import), runs the scenario as a real importer would
 * (sim.c), optionally writes the time series as CSV, and prints the
 * scenario's metrics as a table or, with --json, as one JSON object.
 *
 * Scenarios live in one table (fcm_scenarios below): a name, the options of
 * its own, its default stop time, a `prepare` hook that adds its default
 * settings and a `run` hook that simulates and fills the report. Adding a
 * scenario is adding a row and its two functions. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi_import.h"
#include "inputs.h"
#include "metrics.h"
#include "report.h"
#include "sim.h"

#ifndef FC_DEFAULT_FMU
#define FC_DEFAULT_FMU "FoilingCatamaran.fmu"
#endif

#if defined(__GNUC__)
#define FCM_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define FCM_PRINTF(a, b)
#endif

static const double fcm_deg = 0.017453292519943295769236907684886; /* rad per degree */

/* ------------------------------------------------------------------------ */
/* options */

#define FCM_MAX_EXTRA 8

typedef struct {
    const char *name;  /* e.g. "--dof" */
    const char *value; /* NULL if not given */
} fcm_extra;

typedef struct {
    const char *scenario;
    const char *fmu_path;
    const char *foils;
    const char *speed;
    const char *stop_time;
    const char *step;
    const char *out;
    int json, log;
    const char **sets;
    size_t n_sets;
    fcm_extra extra[FCM_MAX_EXTRA]; /* the scenario's own options */
    size_t n_extra;
} fcm_options;

typedef struct {
    const fcm_options *opt;
    const fcm_fmu *fmu;
    fcm_assignments *assign;
    double stop, step;
    fcm_inputs *inputs; /* run: the --inputs table (main frees it) */
} fcm_context;

typedef struct {
    const char *name;
    const char *summary;
    const char *const *options; /* own options taking a value, NULL-terminated */
    const char *options_help;
    double default_stop;
    int (*prepare)(fcm_context *ctx, char *err, size_t errlen);
    int (*run)(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen);
} fcm_scenario;

static const char *fcm_extra_value(const fcm_options *o, const char *name)
{
    for (size_t i = 0; i < o->n_extra; i++)
        if (strcmp(o->extra[i].name, name) == 0) return o->extra[i].value;
    return NULL;
}

static int fcm_number(const char *text, const char *what, double *v, char *err, size_t errlen)
{
    char *end = NULL;
    errno = 0;
    double d = strtod(text, &end);
    if (end == text || *end != '\0' || errno == ERANGE || !isfinite(d)) {
        fcm_seterr(err, errlen, "%s expects a finite number, got '%s'", what, text);
        return -1;
    }
    *v = d;
    return 0;
}

static int fcm_set_number(fcm_context *ctx, const char *name, double v, char *err,
                          size_t errlen)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%.17g", v);
    return fcm_assign_set(ctx->assign, ctx->fmu, name, buf, err, errlen);
}

/* The Real value currently assigned to `name` (NaN if none or not a number). */
static double fcm_assigned_real(const fcm_context *ctx, const char *name)
{
    const char *text = fcm_assign_get(ctx->assign, name);
    if (text == NULL) return NAN;
    char *end = NULL;
    double v = strtod(text, &end);
    return (end == text || *end != '\0') ? NAN : v;
}

/* Runs the scenario's set-up (with a controller at the communication points,
 * or none) and writes --out. On failure s holds nothing. */
static int fcm_run_default(fcm_context *ctx, fcm_controller *ctl, fcm_series *s, char *err, size_t errlen)
{
    fcm_run_config cfg = {0.0, ctx->stop, ctx->step, ctx->opt->log, ctx->assign, ctl};
    if (fcm_run(ctx->fmu, &cfg, s, err, errlen) != 0) return -1;
    if (ctx->opt->out != NULL && fcm_series_write_csv(s, ctx->opt->out, err, errlen) != 0) {
        fcm_series_free(s);
        return -1;
    }
    return 0;
}

static const double *fcm_column(const fcm_series *s, const char *name, char *err,
                                size_t errlen)
{
    const double *c = fcm_series_column(s, name);
    if (c == NULL) fcm_seterr(err, errlen, "the FMU has no output '%s'", name);
    return c;
}

#define FCM_ADD(rep, group, key, unit, value, integer)                                  \
    do {                                                                                \
        if (fcm_report_add(rep, group, key, unit, value, integer) != 0) {               \
            fcm_seterr(err, errlen, "out of memory");                                   \
            goto fail;                                                                  \
        }                                                                               \
    } while (0)

/* ------------------------------------------------------------------------ */
/* straight */

static int fcm_straight_prepare(fcm_context *ctx, char *err, size_t errlen)
{
    if (fcm_set_number(ctx, "initial.speed", 5.0, err, errlen) != 0) return -1;
    return fcm_set_number(ctx, "autopilot.speed", 5.0, err, errlen);
}

static int fcm_straight_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen)
{
    fcm_series s;
    if (fcm_run_default(ctx, NULL, &s, err, errlen) != 0) return -1;
    const double *speed = fcm_column(&s, "speed", err, errlen);
    const double *x = speed ? fcm_column(&s, "position.x", err, errlen) : NULL;
    const double *y = x ? fcm_column(&s, "position.y", err, errlen) : NULL;
    const double *z = y ? fcm_column(&s, "position.z", err, errlen) : NULL;
    const double *roll = z ? fcm_column(&s, "attitude.roll", err, errlen) : NULL;
    const double *pitch = roll ? fcm_column(&s, "attitude.pitch", err, errlen) : NULL;
    const double *thrust = pitch ? fcm_column(&s, "propulsion.thrust", err, errlen) : NULL;
    if (thrust == NULL) goto fail;
    size_t n = s.n_rows;
    const double *t = s.time;
    FCM_ADD(rep, NULL, "speed_mean", "m/s", fcm_mean(t, speed, n), 0);
    FCM_ADD(rep, NULL, "x_final", "m", x[n - 1], 0);
    FCM_ADD(rep, NULL, "y_final", "m", y[n - 1], 0);
    FCM_ADD(rep, NULL, "roll_mean", "deg", fcm_mean(t, roll, n) / fcm_deg, 0);
    FCM_ADD(rep, NULL, "pitch_mean", "deg", fcm_mean(t, pitch, n) / fcm_deg, 0);
    FCM_ADD(rep, NULL, "heave_mean", "m", fcm_mean(t, z, n), 0);
    FCM_ADD(rep, NULL, "thrust_mean", "N", fcm_mean(t, thrust, n), 0);
    FCM_ADD(rep, NULL, "wall_time", "s", s.wall_time, 0);
    FCM_ADD(rep, NULL, "real_time_factor", "", (t[n - 1] - t[0]) / s.wall_time, 0);
    fcm_series_free(&s);
    return 0;
fail:
    fcm_series_free(&s);
    return -1;
}

/* ------------------------------------------------------------------------ */
/* decay */

typedef struct {
    const char *dof;
    const char *parameter; /* initial offset */
    const char *output;    /* the signal */
    double default_offset; /* in the unit of --offset */
    double to_si;          /* --offset unit -> SI */
    const char *unit;      /* of --offset and of the amplitude */
} fcm_dof;

static const fcm_dof fcm_dofs[] = {
    {"heave", "initial.heave", "position.z", 0.05, 1.0, "m"},
    {"roll", "initial.roll", "attitude.roll", 3.0, 0.017453292519943295769236907684886, "deg"},
    {"pitch", "initial.pitch", "attitude.pitch", 1.0, 0.017453292519943295769236907684886,
     "deg"},
};

static const fcm_dof *fcm_decay_dof(const fcm_options *o, char *err, size_t errlen)
{
    const char *name = fcm_extra_value(o, "--dof");
    if (name == NULL) name = "heave";
    for (size_t i = 0; i < sizeof fcm_dofs / sizeof fcm_dofs[0]; i++)
        if (strcmp(fcm_dofs[i].dof, name) == 0) return &fcm_dofs[i];
    fcm_seterr(err, errlen, "--dof expects heave, roll or pitch, got '%s'", name);
    return NULL;
}

static int fcm_decay_prepare(fcm_context *ctx, char *err, size_t errlen)
{
    const fcm_dof *d = fcm_decay_dof(ctx->opt, err, errlen);
    if (d == NULL) return -1;
    double offset = d->default_offset;
    const char *text = fcm_extra_value(ctx->opt, "--offset");
    if (text != NULL && fcm_number(text, "--offset", &offset, err, errlen) != 0) return -1;
    if (fcm_set_number(ctx, "propulsion.mode", 0, err, errlen) != 0) return -1;
    if (fcm_set_number(ctx, "initial.speed", 0.0, err, errlen) != 0) return -1;
    return fcm_set_number(ctx, d->parameter, offset * d->to_si, err, errlen);
}

static int fcm_decay_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen)
{
    const fcm_dof *d = fcm_decay_dof(ctx->opt, err, errlen);
    if (d == NULL) return -1;
    fcm_series s;
    if (fcm_run_default(ctx, NULL, &s, err, errlen) != 0) return -1;
    const double *y = fcm_column(&s, d->output, err, errlen);
    if (y == NULL) goto fail;
    fcm_decay_result r;
    if (fcm_decay_analyse(s.time, y, s.n_rows, &r) != 0) {
        fcm_seterr(err, errlen, "cannot analyse the decay of %s (%zu samples)", d->output,
                   s.n_rows);
        goto fail;
    }
    FCM_ADD(rep, NULL, "period", "s", r.period, 0);
    FCM_ADD(rep, NULL, "natural_frequency", "rad/s (damped)", r.natural_frequency, 0);
    FCM_ADD(rep, NULL, "damping_ratio", "", r.damping_ratio, 0);
    FCM_ADD(rep, NULL, "amplitude", d->unit, r.amplitude / d->to_si, 0);
    fcm_series_free(&s);
    return 0;
fail:
    fcm_series_free(&s);
    return -1;
}

/* ------------------------------------------------------------------------ */
/* turning-circle and zigzag (docs/maneuvers.md) */

/* The maneuver's own options, read once by prepare and again by run (the
 * two hooks share nothing but the context). */
typedef struct {
    int zigzag;
    double rudder_deg;   /* +DEG */
    double heading_deg;  /* zigzag HEADING */
    double approach;     /* t_e, s */
} fcm_maneuver_args;

/* Predicates of option values, and the rule each states in messages. */
static int fcm_positive(double v) { return v > 0.0; }
static int fcm_not_negative(double v) { return v >= 0.0; }
static int fcm_heading_range(double v) { return v > 0.0 && v <= 90.0; }
static int fcm_direction_range(double v) { return fabs(v) <= 360.0; }

/* Reads option `name`, when given, into *value; a value that is not a number
 * or fails `valid` is an error "NAME RULE, got 'TEXT'". */
static int fcm_checked_option(const fcm_options *o, const char *name, double *value, int (*valid)(double),
                              const char *rule, char *err, size_t errlen)
{
    const char *text = fcm_extra_value(o, name);
    if (text == NULL) return 0;
    if (fcm_number(text, name, value, err, errlen) != 0) return -1;
    if (!valid(*value)) {
        fcm_seterr(err, errlen, "%s %s, got '%s'", name, rule, text);
        return -1;
    }
    return 0;
}

static int fcm_maneuver_read(const fcm_context *ctx, int zigzag, fcm_maneuver_args *m, char *err,
                             size_t errlen)
{
    const fcm_options *o = ctx->opt;
    m->zigzag = zigzag;
    m->rudder_deg = zigzag ? 20.0 : 35.0;
    m->heading_deg = 20.0;
    m->approach = 20.0;
    const char *text = fcm_extra_value(o, "--rudder");
    if (text != NULL && fcm_number(text, "--rudder", &m->rudder_deg, err, errlen) != 0) return -1;
    if (zigzag && !(m->rudder_deg > 0.0 && m->rudder_deg <= 90.0)) {
        fcm_seterr(err, errlen,
                   "--rudder for zigzag must be above 0 and at most 90 deg (the first execute "
                   "is to port), got '%s'", text);
        return -1;
    }
    if (!zigzag && !(fabs(m->rudder_deg) <= 90.0)) {
        fcm_seterr(err, errlen, "--rudder must be within -90..90 deg, got '%s'", text);
        return -1;
    }
    if (fcm_checked_option(o, "--heading", &m->heading_deg, fcm_heading_range,
                           "must be above 0 and at most 90 deg", err, errlen) != 0 ||
        fcm_checked_option(o, "--approach", &m->approach, fcm_not_negative, "must not be negative", err,
                           errlen) != 0)
        return -1;
    return 0;
}

static int fcm_maneuver_prepare(fcm_context *ctx, int zigzag, char *err, size_t errlen)
{
    fcm_maneuver_args m;
    if (fcm_maneuver_read(ctx, zigzag, &m, err, errlen) != 0) return -1;
    if (ctx->opt->stop_time == NULL) ctx->stop = m.approach + (zigzag ? 200.0 : 300.0);
    if (!(ctx->stop > m.approach)) {
        fcm_seterr(err, errlen, "--stop-time %g must be after the execute time %g s (--approach)",
                   ctx->stop, m.approach);
        return -1;
    }
    /* the common set-up; --foils, --speed and --set come after */
    if (fcm_set_number(ctx, "initial.speed", 5.0, err, errlen) != 0) return -1;
    if (fcm_set_number(ctx, "autopilot.speed", 5.0, err, errlen) != 0) return -1;
    if (fcm_set_number(ctx, "initial.heading", 0.0, err, errlen) != 0) return -1;
    if (fcm_assign_set(ctx->assign, ctx->fmu, "rudder.autopilot", "false", err, errlen) != 0)
        return -1;
    /* a wing that is not sailing is eased to the apparent wind (docs/maneuvers.md) */
    if (fcm_assign_set(ctx->assign, ctx->fmu, "wing.feather", "true", err, errlen) != 0) return -1;
    if (fcm_set_number(ctx, "propulsion.mode", 2, err, errlen) != 0) return -1;
    return fcm_set_number(ctx, "foils", 0, err, errlen);
}

static int fcm_turning_prepare(fcm_context *ctx, char *err, size_t errlen)
{
    return fcm_maneuver_prepare(ctx, 0, err, errlen);
}

static int fcm_zigzag_prepare(fcm_context *ctx, char *err, size_t errlen)
{
    return fcm_maneuver_prepare(ctx, 1, err, errlen);
}

/* The master's rudder logic, one call per communication point. psi_r is
 * followed sample by sample with the same arithmetic as the analysis
 * (fcm_unwrap_next, fcm_relative_deg), so both see the same reversals. */
typedef struct {
    fcm_maneuver_args m;
    double t_exec_tol;  /* "at or after t_e" up to rounding of the time grid */
    double rudder_rad;
    const double *yaw;  /* attitude.yaw column */
    size_t row;         /* rows seen */
    double unwrapped;   /* unwrapped yaw at the last row */
    int executed;
    size_t i_exec;
    double unwrapped_exec;
    double psi_r_prev;
    int sense;          /* zigzag: +1 heading for +HEADING, -1 for -HEADING */
    size_t reversals;
    double command;     /* rad */
} fcm_maneuver_state;

static int fcm_maneuver_at_point(void *user, const fcm_series *s, double *values, int *stop,
                                 char *err, size_t errlen)
{
    fcm_maneuver_state *st = user;
    if (st->yaw == NULL) {
        st->yaw = fcm_series_column(s, "attitude.yaw");
        if (st->yaw == NULL) {
            fcm_seterr(err, errlen, "the FMU has no output 'attitude.yaw'");
            return -1;
        }
    }
    size_t row = s->n_rows - 1;
    double t = s->time[row];
    for (; st->row <= row; st->row++) {
        size_t i = st->row;
        st->unwrapped =
            i == 0 ? st->yaw[0] : fcm_unwrap_next(st->unwrapped, st->yaw[i - 1], st->yaw[i]);
    }
    if (!st->executed) {
        if (t >= st->m.approach - st->t_exec_tol) {
            st->executed = 1;
            st->i_exec = row;
            st->unwrapped_exec = st->unwrapped;
            st->psi_r_prev = 0.0;
            st->command = st->rudder_rad;
        }
        values[0] = st->command;
        return 0;
    }
    double psi_r = fcm_relative_deg(st->unwrapped, st->unwrapped_exec);
    if (!st->m.zigzag) {
        if (fabs(psi_r) >= 720.0) *stop = 1;
    } else if (st->reversals >= 4) {
        /* after the 4th reversal: stop once the heading has turned back,
         * the extremum then has a sample on either side */
        if (st->sense * (psi_r - st->psi_r_prev) > 0.0) *stop = 1;
    } else if (st->sense * psi_r >= st->m.heading_deg) {
        st->command = -st->command;
        st->sense = -st->sense;
        st->reversals++;
    }
    st->psi_r_prev = psi_r;
    values[0] = st->command;
    return 0;
}

static int fcm_maneuver_run(fcm_context *ctx, fcm_report *rep, int zigzag, char *err,
                            size_t errlen)
{
    fcm_maneuver_state st;
    memset(&st, 0, sizeof st);
    if (fcm_maneuver_read(ctx, zigzag, &st.m, err, errlen) != 0) return -1;
    st.t_exec_tol = 1e-6 * ctx->step;
    st.rudder_rad = st.m.rudder_deg * fcm_deg;
    /* 90 deg times the rounded rad-per-degree can exceed the FMU's max pi/2 */
    if (st.rudder_rad > 1.5707963267948966) st.rudder_rad = 1.5707963267948966;
    if (st.rudder_rad < -1.5707963267948966) st.rudder_rad = -1.5707963267948966;
    st.sense = 1;
    static const char *const inputs[] = {"rudder.command"};
    fcm_controller ctl = {inputs, 1, fcm_maneuver_at_point, &st};
    fcm_series s;
    if (fcm_run_default(ctx, &ctl, &s, err, errlen) != 0) return -1;
    const double *x = fcm_column(&s, "position.x", err, errlen);
    const double *y = x ? fcm_column(&s, "position.y", err, errlen) : NULL;
    const double *z = y ? fcm_column(&s, "position.z", err, errlen) : NULL;
    const double *yaw = z ? fcm_column(&s, "attitude.yaw", err, errlen) : NULL;
    const double *roll = yaw ? fcm_column(&s, "attitude.roll", err, errlen) : NULL;
    const double *pitch = roll ? fcm_column(&s, "attitude.pitch", err, errlen) : NULL;
    const double *speed = pitch ? fcm_column(&s, "speed", err, errlen) : NULL;
    if (speed == NULL) goto fail;
    size_t n = s.n_rows;
    /* the run never reached the execute (cannot happen with stop > t_e):
     * every metric is null */
    size_t ie = st.executed ? st.i_exec : n;
    const char *rudder_json = "rudder_deg";
    FCM_ADD(rep, NULL, rudder_json, "deg", st.m.rudder_deg, 0);
    if (zigzag) FCM_ADD(rep, NULL, "heading_deg", "deg", st.m.heading_deg, 0);
    double u0 = ie < n ? speed[ie] : NAN;
    FCM_ADD(rep, NULL, "speed", "m/s", u0, 0);
    FCM_ADD(rep, NULL, "approach_speed", "m/s", fcm_assigned_real(ctx, "autopilot.speed"), 0);
    FCM_ADD(rep, NULL, "execute_time", "s", ie < n ? s.time[ie] : NAN, 0);
    if (!zigzag) {
        fcm_turning_result r;
        if (fcm_turning_analyse(s.time, x, y, yaw, speed, roll, pitch, z, n, ie, &r) != 0 &&
            ie < n) {
            fcm_seterr(err, errlen, "out of memory");
            goto fail;
        }
        FCM_ADD(rep, NULL, "advance", "m", r.advance, 0);
        FCM_ADD(rep, NULL, "advance_L", "L", r.advance_L, 0);
        FCM_ADD(rep, NULL, "transfer", "m", r.transfer, 0);
        FCM_ADD(rep, NULL, "transfer_L", "L", r.transfer_L, 0);
        FCM_ADD(rep, NULL, "tactical_diameter", "m", r.tactical_diameter, 0);
        FCM_ADD(rep, NULL, "tactical_diameter_L", "L", r.tactical_diameter_L, 0);
        FCM_ADD(rep, NULL, "steady_diameter", "m", r.steady_diameter, 0);
        FCM_ADD(rep, NULL, "steady_diameter_L", "L", r.steady_diameter_L, 0);
        FCM_ADD(rep, NULL, "speed_loss", "", r.speed_loss, 0);
        FCM_ADD(rep, NULL, "roll_mean", "deg", r.roll_mean, 0);
        FCM_ADD(rep, NULL, "roll_amplitude", "deg", r.roll_amplitude, 0);
        FCM_ADD(rep, NULL, "heave_mean", "m", r.heave_mean, 0);
        FCM_ADD(rep, NULL, "heave_amplitude", "m", r.heave_amplitude, 0);
        FCM_ADD(rep, NULL, "pitch_mean", "deg", r.pitch_mean, 0);
        FCM_ADD(rep, NULL, "pitch_amplitude", "deg", r.pitch_amplitude, 0);
        FCM_ADD(rep, NULL, "initial_turning_time", "s", r.initial_turning_time, 0);
        FCM_ADD(rep, NULL, "initial_turning_distance", "m", r.initial_turning_distance, 0);
        FCM_ADD(rep, NULL, "initial_turning_distance_L", "L", r.initial_turning_distance_L, 0);
        FCM_ADD(rep, NULL, "heading_change", "deg", r.max_heading_change, 0);
        FCM_ADD(rep, NULL, "imo_advance_max_L", "L", 4.5, 0);
        FCM_ADD(rep, NULL, "imo_tactical_diameter_max_L", "L", 5.0, 0);
    } else {
        double *psi_r = malloc((n ? n : 1) * sizeof *psi_r);
        if (psi_r == NULL) {
            fcm_seterr(err, errlen, "out of memory");
            goto fail;
        }
        fcm_relative_heading_deg(yaw, n, ie, psi_r);
        fcm_zigzag_result r;
        (void)fcm_zigzag_analyse(s.time, psi_r, n, ie, st.m.heading_deg, &r);
        free(psi_r);
        FCM_ADD(rep, NULL, "first_overshoot", "deg", r.first_overshoot, 0);
        FCM_ADD(rep, NULL, "second_overshoot", "deg", r.second_overshoot, 0);
        FCM_ADD(rep, NULL, "initial_turning_time", "s", r.initial_turning_time, 0);
        FCM_ADD(rep, NULL, "time_to_check_yaw", "s", r.time_to_check_yaw, 0);
        FCM_ADD(rep, NULL, "period", "s", r.period, 0);
        FCM_ADD(rep, NULL, "heading_change", "deg", r.max_heading_change, 0);
        /* IMO MSC.137(76) markers: 10/10 (both, by L/U0) and 20/20 (first) */
        double lu = FCM_LENGTH_L / u0; /* s; NaN or Inf at U0 <= 0 */
        if (st.m.rudder_deg == 10.0 && st.m.heading_deg == 10.0) {
            double first = NAN, second = NAN;
            if (lu >= 0.0 && lu < 10.0) {
                first = 10.0;
                second = 25.0;
            } else if (lu >= 10.0 && lu < 30.0) {
                first = 5.0 + 0.5 * lu;
                second = 17.5 + 0.75 * lu;
            } else if (lu >= 30.0) {
                first = 20.0;
                second = 40.0;
            }
            FCM_ADD(rep, NULL, "imo_first_overshoot_max", "deg", first, 0);
            FCM_ADD(rep, NULL, "imo_second_overshoot_max", "deg", second, 0);
        } else if (st.m.rudder_deg == 20.0 && st.m.heading_deg == 20.0) {
            FCM_ADD(rep, NULL, "imo_first_overshoot_max", "deg", 25.0, 0);
        }
    }
    fcm_series_free(&s);
    return 0;
fail:
    fcm_series_free(&s);
    return -1;
}

static int fcm_turning_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen)
{
    return fcm_maneuver_run(ctx, rep, 0, err, errlen);
}

static int fcm_zigzag_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen)
{
    return fcm_maneuver_run(ctx, rep, 1, err, errlen);
}

/* ------------------------------------------------------------------------ */
/* waves: straight-line course keeping in regular waves (docs/maneuvers.md) */

#define FCM_WAVES_LENGTH 13.45    /* m, lambda / L = 1 (data.md, the paper's wave case) */
#define FCM_WAVES_HEIGHT 0.538    /* m, H / lambda = 0.04 */
#define FCM_WAVES_DIRECTION 45.0  /* deg, travel-to minus the course: quartering */
#define FCM_WAVES_SPEED 10.29     /* m/s, 20 kn */
#define FCM_WAVES_SETTLE 30.0     /* s excluded from the metrics */

typedef struct {
    double length, height, direction_deg, settle;
} fcm_waves_args;

static int fcm_waves_read(const fcm_context *ctx, fcm_waves_args *w, char *err, size_t errlen)
{
    const fcm_options *o = ctx->opt;
    w->length = FCM_WAVES_LENGTH;
    w->height = FCM_WAVES_HEIGHT;
    w->direction_deg = FCM_WAVES_DIRECTION;
    w->settle = FCM_WAVES_SETTLE;
    if (fcm_checked_option(o, "--wave-length", &w->length, fcm_positive, "must be positive", err, errlen) != 0 ||
        fcm_checked_option(o, "--wave-height", &w->height, fcm_not_negative, "must not be negative", err,
                           errlen) != 0 ||
        fcm_checked_option(o, "--wave-direction", &w->direction_deg, fcm_direction_range,
                           "must be within -360..360 deg", err, errlen) != 0 ||
        fcm_checked_option(o, "--settle", &w->settle, fcm_not_negative, "must not be negative", err, errlen) != 0)
        return -1;
    return 0;
}

/* Whether the command line has --set NAME=... */
static int fcm_user_sets(const fcm_options *o, const char *name)
{
    size_t len = strlen(name);
    for (size_t i = 0; i < o->n_sets; i++)
        if (strncmp(o->sets[i], name, len) == 0 && o->sets[i][len] == '=') return 1;
    return 0;
}

static int fcm_waves_prepare(fcm_context *ctx, char *err, size_t errlen)
{
    fcm_waves_args w;
    if (fcm_waves_read(ctx, &w, err, errlen) != 0) return -1;
    if (!(ctx->stop > w.settle)) {
        fcm_seterr(err, errlen, "--stop-time %g must be after the settling time %g s (--settle)",
                   ctx->stop, w.settle);
        return -1;
    }
    /* the common set-up; --foils, --speed and --set come after. The wave
     * direction and the autopilot's heading follow initial.heading in run. */
    if (fcm_set_number(ctx, "initial.speed", FCM_WAVES_SPEED, err, errlen) != 0) return -1;
    if (fcm_set_number(ctx, "autopilot.speed", FCM_WAVES_SPEED, err, errlen) != 0) return -1;
    if (fcm_set_number(ctx, "initial.heading", 0.0, err, errlen) != 0) return -1;
    if (fcm_assign_set(ctx->assign, ctx->fmu, "rudder.autopilot", "true", err, errlen) != 0)
        return -1;
    if (fcm_set_number(ctx, "propulsion.mode", 1, err, errlen) != 0) return -1;
    if (fcm_set_number(ctx, "foils", 0, err, errlen) != 0) return -1;
    if (fcm_set_number(ctx, "waves.length", w.length, err, errlen) != 0) return -1;
    return fcm_set_number(ctx, "waves.height", w.height, err, errlen);
}

typedef struct {
    const char *output; /* FMU output */
    const char *key;    /* JSON prefix */
    const char *unit;
    double scale;       /* SI -> unit */
} fcm_waves_signal;

static int fcm_waves_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen)
{
    fcm_waves_args w;
    if (fcm_waves_read(ctx, &w, err, errlen) != 0) return -1;
    double psi0 = fcm_assigned_real(ctx, "initial.heading");
    if (!isfinite(psi0)) psi0 = 0.0;
    if (!fcm_user_sets(ctx->opt, "autopilot.heading") &&
        fcm_set_number(ctx, "autopilot.heading", psi0, err, errlen) != 0)
        return -1;
    if (!fcm_user_sets(ctx->opt, "waves.direction")) {
        /* travel-to direction, measured like psi, brought into (-pi, pi] */
        double mu = remainder(psi0 + w.direction_deg * fcm_deg, 6.283185307179586476925);
        if (fcm_set_number(ctx, "waves.direction", mu, err, errlen) != 0) return -1;
    }
    double psi_c = fcm_assigned_real(ctx, "autopilot.heading");
    double mu = fcm_assigned_real(ctx, "waves.direction");

    fcm_series s;
    if (fcm_run_default(ctx, NULL, &s, err, errlen) != 0) return -1;
    double *dev = NULL;
    const double *yaw = fcm_column(&s, "attitude.yaw", err, errlen);
    const double *speed = yaw ? fcm_column(&s, "speed", err, errlen) : NULL;
    if (speed == NULL) goto fail;
    size_t n = s.n_rows;
    const double *t = s.time;
    /* yaw as the heading error psi - psi_c (deg), unwrapped from sample 0 */
    dev = malloc((n ? n : 1) * sizeof *dev);
    if (dev == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        goto fail;
    }
    fcm_relative_heading_deg(yaw, n, 0, dev);
    double off = n ? remainder(yaw[0] - psi_c, 6.283185307179586476925) / fcm_deg : 0.0;
    for (size_t i = 0; i < n; i++) dev[i] += off;

    double ta = w.settle, tb = t[n - 1];
    FCM_ADD(rep, NULL, "wave_length", "m", fcm_assigned_real(ctx, "waves.length"), 0);
    FCM_ADD(rep, NULL, "wave_height", "m", fcm_assigned_real(ctx, "waves.height"), 0);
    FCM_ADD(rep, NULL, "wave_direction", "deg (travel-to, like psi)", mu / fcm_deg, 0);
    FCM_ADD(rep, NULL, "wave_direction_relative", "deg (travel-to minus the course)",
            remainder(mu - psi_c, 6.283185307179586476925) / fcm_deg, 0);
    FCM_ADD(rep, NULL, "heading", "deg (autopilot.heading)", psi_c / fcm_deg, 0);
    FCM_ADD(rep, NULL, "settle", "s", ta, 0);
    fcm_oscillation o;
    (void)fcm_oscillation_between(t, speed, n, ta, tb, &o);
    FCM_ADD(rep, NULL, "samples", "", (double)o.n, 1);
    FCM_ADD(rep, NULL, "speed_mean", "m/s", o.mean, 0);

    static const fcm_waves_signal sig[] = {
        {"attitude.roll", "roll", "deg", 57.295779513082320876798154814105},
        {"attitude.pitch", "pitch", "deg", 57.295779513082320876798154814105},
        {NULL, "yaw", "deg (psi - autopilot.heading)", 1.0},
        {"position.z", "heave", "m", 1.0},
        {"rudder.angle", "rudder", "deg", 57.295779513082320876798154814105},
        {"foil.rake", "rake", "deg", 57.295779513082320876798154814105},
        {"tfoil.angle", "tfoil", "deg", 57.295779513082320876798154814105},
    };
    /* keys: KEY_mean, KEY_amplitude, KEY_rms (string literals, the report
     * keeps pointers) */
    static const char *const keys[][3] = {
        {"roll_mean", "roll_amplitude", "roll_rms"},
        {"pitch_mean", "pitch_amplitude", "pitch_rms"},
        {"yaw_mean", "yaw_amplitude", "yaw_rms"},
        {"heave_mean", "heave_amplitude", "heave_rms"},
        {"rudder_mean", "rudder_amplitude", "rudder_rms"},
        {"rake_mean", "rake_amplitude", "rake_rms"},
        {"tfoil_mean", "tfoil_amplitude", "tfoil_rms"},
    };
    for (size_t k = 0; k < sizeof sig / sizeof sig[0]; k++) {
        const double *y = dev;
        if (sig[k].output != NULL) {
            y = fcm_column(&s, sig[k].output, err, errlen);
            if (y == NULL) goto fail;
        }
        (void)fcm_oscillation_between(t, y, n, ta, tb, &o);
        FCM_ADD(rep, NULL, keys[k][0], sig[k].unit, o.mean * sig[k].scale, 0);
        FCM_ADD(rep, NULL, keys[k][1], sig[k].unit, o.amplitude * sig[k].scale, 0);
        FCM_ADD(rep, NULL, keys[k][2], sig[k].unit, o.rms * sig[k].scale, 0);
    }
    FCM_ADD(rep, NULL, "wall_time", "s", s.wall_time, 0);
    free(dev);
    fcm_series_free(&s);
    return 0;
fail:
    free(dev);
    fcm_series_free(&s);
    return -1;
}

/* ------------------------------------------------------------------------ */
/* run: inputs from a CSV file (tools/inputs.h for the file and the
 * interpolation) */

static int fcm_run_prepare(fcm_context *ctx, char *err, size_t errlen)
{
    const char *path = fcm_extra_value(ctx->opt, "--inputs");
    if (path == NULL) {
        fcm_seterr(err, errlen, "run needs --inputs FILE.csv (a header time,NAME,... of FMU "
                   "inputs, then rows)");
        return -1;
    }
    fcm_inputs *in = ctx->inputs;
    if (fcm_inputs_read(path, in, err, errlen) != 0) return -1;
    for (size_t c = 0; c < in->n_cols; c++) {
        const char *name = in->names[c];
        const fcm_variable *v = fcm_find(ctx->fmu, name);
        if (v == NULL) {
            fcm_seterr(err, errlen,
                       "%s:%zu: column %zu (%s): unknown variable (not in "
                       "modelDescription.xml of '%s')",
                       path, in->header_line, c + 2, name, ctx->fmu->path);
            return -1;
        }
        int tunable = v->causality == FCM_CAUSALITY_PARAMETER &&
                      v->variability == FCM_VARIABILITY_TUNABLE;
        if (v->causality != FCM_CAUSALITY_INPUT && !tunable) {
            if (v->causality == FCM_CAUSALITY_PARAMETER)
                fcm_seterr(err, errlen,
                           "%s:%zu: column %zu (%s): a fixed parameter, not an input (set it "
                           "once with --set %s=VALUE)",
                           path, in->header_line, c + 2, name, name);
            else
                fcm_seterr(err, errlen, "%s:%zu: column %zu (%s): causality %s, not an input", path,
                           in->header_line, c + 2, name, fcm_causality_name(v->causality));
            return -1;
        }
        if (v->type != FCM_REAL) {
            fcm_seterr(err, errlen, "%s:%zu: column %zu (%s): an input of type %s, the "
                       "CSV gives Real signals", path, in->header_line, c + 2, name, fcm_type_name(v->type));
            return -1;
        }
        for (size_t r = 0; r < in->n_rows; r++) {
            double x = in->values[r * in->n_cols + c];
            if ((v->has_min && x < v->min) || (v->has_max && x > v->max)) {
                fcm_seterr(err, errlen,
                           "%s:%zu: column %zu (%s): %.17g is outside the variable's range "
                           "[%.17g, %.17g] (%s)",
                           path, in->line[r], c + 2, name, x, v->has_min ? v->min : -INFINITY,
                           v->has_max ? v->max : INFINITY, v->unit ? v->unit : "no unit");
                return -1;
            }
        }
    }
    if (ctx->opt->stop_time == NULL) {
        ctx->stop = in->time[in->n_rows - 1];
        if (!(ctx->stop > 0.0)) {
            fcm_seterr(err, errlen, "%s:%zu: the last row is at time %g, the run starts at 0: "
                       "give --stop-time", path, in->line[in->n_rows - 1], ctx->stop);
            return -1;
        }
    }
    return 0;
}

typedef struct {
    const fcm_inputs *in;
    double tol;
} fcm_run_inputs_state;

static int fcm_run_at_point(void *user, const fcm_series *s, double *values, int *stop,
                            char *err, size_t errlen)
{
    const fcm_run_inputs_state *st = user;
    (void)stop;
    (void)err;
    (void)errlen;
    fcm_inputs_at(st->in, s->time[s->n_rows - 1], st->tol, values);
    return 0;
}

static int fcm_run_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen)
{
    const fcm_inputs *in = ctx->inputs;
    double tol = 1e-6 * ctx->step;
    double *v0 = malloc(in->n_cols * sizeof *v0);
    double *psi_r = NULL;
    if (v0 == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        return -1;
    }
    /* the values at the start are also the start values, before the
     * initialisation, as an importer sets inputs there */
    fcm_inputs_at(in, 0.0, tol, v0);
    for (size_t c = 0; c < in->n_cols; c++) {
        if (fcm_user_sets(ctx->opt, in->names[c])) {
            fcm_seterr(err, errlen, "%s is both a column of %s and --set: give it in one place",
                       in->names[c], in->path);
            free(v0);
            return -1;
        }
        if (fcm_set_number(ctx, in->names[c], v0[c], err, errlen) != 0) {
            free(v0);
            return -1;
        }
    }
    free(v0);
    fcm_run_inputs_state st = {in, tol};
    fcm_controller ctl = {(const char *const *)in->names, in->n_cols, fcm_run_at_point, &st};
    fcm_series s;
    if (fcm_run_default(ctx, &ctl, &s, err, errlen) != 0) return -1;
    const double *x = fcm_column(&s, "position.x", err, errlen);
    const double *y = x ? fcm_column(&s, "position.y", err, errlen) : NULL;
    const double *z = y ? fcm_column(&s, "position.z", err, errlen) : NULL;
    const double *roll = z ? fcm_column(&s, "attitude.roll", err, errlen) : NULL;
    const double *pitch = roll ? fcm_column(&s, "attitude.pitch", err, errlen) : NULL;
    const double *yaw = pitch ? fcm_column(&s, "attitude.yaw", err, errlen) : NULL;
    const double *speed = yaw ? fcm_column(&s, "speed", err, errlen) : NULL;
    const double *rudder = speed ? fcm_column(&s, "rudder.angle", err, errlen) : NULL;
    if (rudder == NULL) goto fail;
    size_t n = s.n_rows;
    const double *t = s.time;
    psi_r = malloc(n * sizeof *psi_r);
    if (psi_r == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        goto fail;
    }
    fcm_relative_heading_deg(yaw, n, 0, psi_r);
    double roll_max = 0.0, pitch_max = 0.0, rudder_max = 0.0, z_min = z[0], z_max = z[0];
    for (size_t i = 0; i < n; i++) {
        if (fabs(roll[i]) > roll_max) roll_max = fabs(roll[i]);
        if (fabs(pitch[i]) > pitch_max) pitch_max = fabs(pitch[i]);
        if (fabs(rudder[i]) > rudder_max) rudder_max = fabs(rudder[i]);
        if (z[i] < z_min) z_min = z[i];
        if (z[i] > z_max) z_max = z[i];
    }
    double duration = t[n - 1] - t[0];
    FCM_ADD(rep, NULL, "inputs", "", (double)in->n_cols, 1);
    FCM_ADD(rep, NULL, "rows", "", (double)in->n_rows, 1);
    FCM_ADD(rep, NULL, "time_final", "s", t[n - 1], 0);
    FCM_ADD(rep, NULL, "x_final", "m", x[n - 1], 0);
    FCM_ADD(rep, NULL, "y_final", "m", y[n - 1], 0);
    FCM_ADD(rep, NULL, "heave_final", "m", z[n - 1], 0);
    FCM_ADD(rep, NULL, "heading_final", "deg (attitude.yaw)", yaw[n - 1] / fcm_deg, 0);
    FCM_ADD(rep, NULL, "heading_change", "deg (unwrapped, from t = 0)", psi_r[n - 1], 0);
    FCM_ADD(rep, NULL, "speed_final", "m/s", speed[n - 1], 0);
    FCM_ADD(rep, NULL, "speed_mean", "m/s", fcm_mean(t, speed, n), 0);
    FCM_ADD(rep, NULL, "distance", "m (sailed, integral of speed)",
            fcm_mean(t, speed, n) * duration, 0);
    FCM_ADD(rep, NULL, "roll_max", "deg (max |roll|)", roll_max / fcm_deg, 0);
    FCM_ADD(rep, NULL, "pitch_max", "deg (max |pitch|)", pitch_max / fcm_deg, 0);
    FCM_ADD(rep, NULL, "heave_min", "m", z_min, 0);
    FCM_ADD(rep, NULL, "heave_max", "m", z_max, 0);
    FCM_ADD(rep, NULL, "rudder_max", "deg (max |rudder.angle|)", rudder_max / fcm_deg, 0);
    FCM_ADD(rep, NULL, "rudder_final", "deg (rudder.angle)", rudder[n - 1] / fcm_deg, 0);
    FCM_ADD(rep, NULL, "wall_time", "s", s.wall_time, 0);
    FCM_ADD(rep, NULL, "real_time_factor", "", duration / s.wall_time, 0);
    free(psi_r);
    fcm_series_free(&s);
    return 0;
fail:
    free(psi_r);
    fcm_series_free(&s);
    return -1;
}

/* ------------------------------------------------------------------------ */
/* bench */

static const char *const fcm_solver_names[] = {"euler", "rk4", "cvode-bdf", "cvode-adams",
                                               "arkode-erk"};

static int fcm_bench_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen)
{
    if (ctx->opt->out != NULL) {
        fcm_seterr(err, errlen, "--out is not available for bench (it runs five simulations)");
        return -1;
    }
    fcm_series s;
    memset(&s, 0, sizeof s);
    for (size_t i = 0; i < sizeof fcm_solver_names / sizeof fcm_solver_names[0]; i++) {
        const char *g = fcm_solver_names[i];
        if (fcm_set_number(ctx, "solver", (double)i, err, errlen) != 0) return -1;
        if (fcm_run_default(ctx, NULL, &s, err, errlen) != 0) {
            char inner[FCM_ERRLEN];
            snprintf(inner, sizeof inner, "%s", err);
            fcm_seterr(err, errlen, "solver %s: %s", g, inner);
            return -1;
        }
        const double *rhs = fcm_column(&s, "solver.rhsCount", err, errlen);
        const double *steps = rhs ? fcm_column(&s, "solver.stepCount", err, errlen) : NULL;
        if (steps == NULL) goto fail;
        size_t n = s.n_rows;
        FCM_ADD(rep, g, "rhs_evaluations", "", rhs[n - 1], 1);
        FCM_ADD(rep, g, "internal_steps", "", steps[n - 1], 1);
        FCM_ADD(rep, g, "wall_time", "s", s.wall_time, 0);
        FCM_ADD(rep, g, "real_time_factor", "", (s.time[n - 1] - s.time[0]) / s.wall_time, 0);
        fcm_series_free(&s);
    }
    return 0;
fail:
    fcm_series_free(&s);
    return -1;
}

/* ------------------------------------------------------------------------ */
/* the scenario table */

static const char *const fcm_decay_options[] = {"--dof", "--offset", NULL};
static const char *const fcm_no_options[] = {NULL};
static const char *const fcm_turning_options[] = {"--rudder", "--approach", NULL};
static const char *const fcm_zigzag_options[] = {"--rudder", "--heading", "--approach", NULL};
static const char *const fcm_run_options[] = {"--inputs", NULL};
static const char *const fcm_waves_options[] = {"--wave-length", "--wave-height",
                                                "--wave-direction", "--settle", NULL};

static const fcm_scenario fcm_scenarios[] = {
    {"straight", "straight run at constant speed (default 5 m/s, 60 s)", fcm_no_options, "",
     60.0, fcm_straight_prepare, fcm_straight_run},
    {"decay", "free decay from an initial offset, no propulsion, zero speed (20 s)",
     fcm_decay_options,
     "--dof heave|roll|pitch (default heave), --offset VALUE (m for heave, deg for roll "
     "and pitch; defaults 0.05 m, 3 deg, 1 deg)",
     20.0, fcm_decay_prepare, fcm_decay_run},
    {"turning-circle",
     "straight approach, then a turning circle with fixed rudder (docs/maneuvers.md)",
     fcm_turning_options,
     "--rudder DEG (default 35, > 0 to port), --approach S (execute time, default 20); "
     "stop at 720 deg or t_e + 300 s",
     320.0, fcm_turning_prepare, fcm_turning_run},
    {"zigzag", "straight approach, then a zigzag DEG/HEADING (docs/maneuvers.md)",
     fcm_zigzag_options,
     "--rudder DEG --heading DEG (defaults 20/20), --approach S (default 20); stop after "
     "the extremum following the 4th reversal or t_e + 200 s",
     220.0, fcm_zigzag_prepare, fcm_zigzag_run},
    {"waves",
     "straight-line course keeping in regular waves under the heading autopilot, prescribed "
     "speed (default 20 kn = 10.29 m/s, 90 s; docs/maneuvers.md)",
     fcm_waves_options,
     "--wave-length M (default 13.45, lambda/L = 1), --wave-height M (default 0.538, "
     "H/lambda = 0.04), --wave-direction DEG (travel-to minus the course, like psi; default "
     "45: quartering, from the starboard quarter), --settle S (excluded from the metrics, "
     "default 30)",
     90.0, fcm_waves_prepare, fcm_waves_run},
    {"run",
     "inputs from a CSV file: linear between rows, a time repeated is a step, held after "
     "the last row; stop at the last row's time; FMU start values otherwise",
     fcm_run_options,
     "--inputs FILE.csv (header time,NAME,... of FMU inputs, SI units, angles in rad; rows "
     "at times that do not decrease)",
     0.0, fcm_run_prepare, fcm_run_run},
    {"bench", "60 s straight run with each solver: rhs evaluations, steps, wall time",
     fcm_no_options, "", 60.0, fcm_straight_prepare, fcm_bench_run},
};

static const fcm_scenario *fcm_find_scenario(const char *name)
{
    for (size_t i = 0; i < sizeof fcm_scenarios / sizeof fcm_scenarios[0]; i++)
        if (strcmp(fcm_scenarios[i].name, name) == 0) return &fcm_scenarios[i];
    return NULL;
}

static void fcm_usage(FILE *out)
{
    fprintf(out,
            "usage: foilcat SCENARIO [options]\n"
            "\n"
            "scenarios:\n");
    for (size_t i = 0; i < sizeof fcm_scenarios / sizeof fcm_scenarios[0]; i++) {
        fprintf(out, "  %-16s %s\n", fcm_scenarios[i].name, fcm_scenarios[i].summary);
        if (fcm_scenarios[i].options_help[0] != '\0')
            fprintf(out, "  %-16s   %s\n", "", fcm_scenarios[i].options_help);
    }
    fprintf(out,
            "\n"
            "options:\n"
            "  --fmu PATH         the FMU (default %s)\n"
            "  --foils none|L|V   appendage set (parameter foils 0/1/2)\n"
            "  --speed M/S        initial.speed and autopilot.speed\n"
            "  --stop-time S      end of the simulation\n"
            "  --step S           communication step (default 0.05)\n"
            "  --set NAME=VALUE   any FMU variable by name (repeatable, applied last)\n"
            "  --out FILE.csv     time series: time and every output, one row per step\n"
            "  --json             metrics as one JSON object on stdout\n"
            "  --log              FMU debug logging to stderr\n"
            "  --help             this text\n",
            FC_DEFAULT_FMU);
}

/* Parse argv. Returns 0, 1 for --help, or -1 with a reason. */
static int fcm_parse_args(int argc, char **argv, fcm_options *o, const fcm_scenario **sc,
                          char *err, size_t errlen)
{
    memset(o, 0, sizeof *o);
    o->fmu_path = FC_DEFAULT_FMU;
    o->sets = calloc((size_t)argc, sizeof *o->sets);
    if (o->sets == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        return -1;
    }
    if (argc < 2) {
        fcm_seterr(err, errlen, "no scenario given (try foilcat --help)");
        return -1;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) return 1;
    o->scenario = argv[1];
    *sc = fcm_find_scenario(o->scenario);
    if (*sc == NULL) {
        fcm_seterr(err, errlen, "unknown scenario '%s' (try foilcat --help)", o->scenario);
        return -1;
    }
    for (int i = 2; i < argc; i++) {
        const char *arg = argv[i];
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) return 1;
        if (strcmp(arg, "--json") == 0) {
            o->json = 1;
            continue;
        }
        if (strcmp(arg, "--log") == 0) {
            o->log = 1;
            continue;
        }
        if (strncmp(arg, "--", 2) != 0) {
            fcm_seterr(err, errlen, "unexpected argument '%s'", arg);
            return -1;
        }
        /* options with a value: --name VALUE or --name=VALUE */
        char name[64];
        const char *value = NULL;
        const char *eq = strchr(arg, '=');
        size_t len = eq ? (size_t)(eq - arg) : strlen(arg);
        if (len >= sizeof name) {
            fcm_seterr(err, errlen, "unknown option '%s'", arg);
            return -1;
        }
        memcpy(name, arg, len);
        name[len] = '\0';
        const char **slot = NULL;
        if (strcmp(name, "--fmu") == 0) slot = &o->fmu_path;
        else if (strcmp(name, "--foils") == 0) slot = &o->foils;
        else if (strcmp(name, "--speed") == 0) slot = &o->speed;
        else if (strcmp(name, "--stop-time") == 0) slot = &o->stop_time;
        else if (strcmp(name, "--step") == 0) slot = &o->step;
        else if (strcmp(name, "--out") == 0) slot = &o->out;
        else if (strcmp(name, "--set") == 0) slot = &o->sets[o->n_sets];
        else {
            for (size_t k = 0; (*sc)->options[k] != NULL && slot == NULL; k++)
                if (strcmp((*sc)->options[k], name) == 0) {
                    size_t e = 0;
                    while (e < o->n_extra && strcmp(o->extra[e].name, name) != 0) e++;
                    if (e == o->n_extra) {
                        if (o->n_extra == FCM_MAX_EXTRA) break;
                        o->extra[o->n_extra++].name = (*sc)->options[k];
                    }
                    slot = &o->extra[e].value;
                }
        }
        if (slot == NULL) {
            fcm_seterr(err, errlen, "unknown option '%s' for scenario %s", name, (*sc)->name);
            return -1;
        }
        if (eq != NULL) {
            value = eq + 1;
        } else {
            if (i + 1 >= argc) {
                fcm_seterr(err, errlen, "option %s expects a value", name);
                return -1;
            }
            value = argv[++i];
        }
        *slot = value;
        if (slot == &o->sets[o->n_sets]) o->n_sets++;
    }
    return 0;
}

/* Settings in order: the scenario's defaults, --foils and --speed, --set. */
static int fcm_build_settings(fcm_context *ctx, const fcm_scenario *sc, char *err,
                              size_t errlen)
{
    const fcm_options *o = ctx->opt;
    ctx->stop = sc->default_stop;
    ctx->step = 0.05;
    if (o->stop_time != NULL) {
        if (fcm_number(o->stop_time, "--stop-time", &ctx->stop, err, errlen) != 0) return -1;
        if (!(ctx->stop > 0.0)) {
            fcm_seterr(err, errlen, "--stop-time must be positive, got '%s'", o->stop_time);
            return -1;
        }
    }
    if (o->step != NULL) {
        if (fcm_number(o->step, "--step", &ctx->step, err, errlen) != 0) return -1;
        if (!(ctx->step > 0.0)) {
            fcm_seterr(err, errlen, "--step must be positive, got '%s'", o->step);
            return -1;
        }
    }
    if (sc->prepare != NULL && sc->prepare(ctx, err, errlen) != 0) return -1;
    if (o->foils != NULL) {
        static const char *const names[] = {"none", "L", "V"};
        int found = -1;
        for (int k = 0; k < 3; k++)
            if (strcmp(o->foils, names[k]) == 0) found = k;
        if (found < 0) {
            fcm_seterr(err, errlen, "--foils expects none, L or V, got '%s'", o->foils);
            return -1;
        }
        if (fcm_set_number(ctx, "foils", found, err, errlen) != 0) return -1;
    }
    if (o->speed != NULL) {
        double v = 0.0;
        if (fcm_number(o->speed, "--speed", &v, err, errlen) != 0) return -1;
        if (fcm_set_number(ctx, "initial.speed", v, err, errlen) != 0) return -1;
        if (fcm_set_number(ctx, "autopilot.speed", v, err, errlen) != 0) return -1;
    }
    for (size_t i = 0; i < o->n_sets; i++) {
        char inner[FCM_ERRLEN];
        if (fcm_assign_parse(ctx->assign, ctx->fmu, o->sets[i], inner, sizeof inner) != 0) {
            fcm_seterr(err, errlen, "--set %s: %s", o->sets[i], inner);
            return -1;
        }
    }
    return 0;
}

int main(int argc, char **argv)
{
    char err[FCM_ERRLEN] = "";
    int status = 1;
    fcm_options opt;
    const fcm_scenario *sc = NULL;
    fcm_fmu *fmu = NULL;
    fcm_assignments assign = {NULL, 0, 0};
    fcm_report rep = {NULL, 0, 0};
    fcm_inputs inputs;
    memset(&inputs, 0, sizeof inputs);

    int parsed = fcm_parse_args(argc, argv, &opt, &sc, err, sizeof err);
    if (parsed == 1) {
        fcm_usage(stdout);
        status = 0;
        goto done;
    }
    if (parsed != 0) {
        status = 2;
        goto done;
    }
    if (fcm_open(opt.fmu_path, &fmu, err, sizeof err) != 0) goto done;
    fcm_context ctx = {&opt, fmu, &assign, 0.0, 0.0, &inputs};
    if (fcm_build_settings(&ctx, sc, err, sizeof err) != 0) {
        status = 2;
        goto done;
    }
    if (sc->run(&ctx, &rep, err, sizeof err) != 0) goto done;
    if (opt.json) {
        fcm_report_json(&rep, stdout);
    } else {
        char title[256];
        snprintf(title, sizeof title, "foilcat %s (%s, stop %g s, step %g s)", sc->name,
                 fmu->path, ctx.stop, ctx.step);
        fcm_report_table(&rep, title, stdout);
    }
    if (fflush(stdout) != 0) {
        fcm_seterr(err, sizeof err, "cannot write to stdout: %s", strerror(errno));
        goto done;
    }
    status = 0;
done:
    fcm_inputs_free(&inputs);
    fcm_report_free(&rep);
    fcm_assign_free(&assign);
    fcm_close(fmu);
    free(opt.sets);
    if (status != 0) {
        for (char *p = err; *p != '\0'; p++)
            if (*p == '\n' || *p == '\r') *p = ' ';
        fprintf(stderr, "foilcat: %s\n", err[0] ? err : "failed");
    }
    return status;
}
