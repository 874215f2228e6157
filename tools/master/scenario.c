/* foilcat: the scenario table and the helpers the scenarios share (scenario.h). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "metrics.h"
#include "numbers.h" /* fc_ReadNumber */
#include "scenario.h"

const char *fcm_extra_value(const fcm_options *o, const char *name)
{
    for (size_t i = 0; i < o->n_extra; i++)
        if (strcmp(o->extra[i].name, name) == 0) return o->extra[i].value;
    return NULL;
}

int fcm_number(const char *text, const char *what, double *v, char *err, size_t errlen)
{
    fc_NumberFormat number; /* decimal notation, as the files' numbers */
    fc_NumberFormatCurrent(&number);
    double d = 0.0;
    const fc_NumberStatus read = fc_ReadNumber(&number, text, strlen(text), &d);
    if (read != FC_NUMBER_OK) {
        fcm_seterr(err, errlen, "%s expects a finite number in decimal notation: '%s' %s", what, text,
                   fc_NumberProblem(read));
        return -1;
    }
    *v = d;
    return 0;
}

int fcm_set_number(fcm_context *ctx, const char *name, double v, char *err,
                          size_t errlen)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%.17g", v);
    return fcm_assign_set(ctx->assign, ctx->fmu, name, buf, err, errlen);
}

/* The Real value currently assigned to `name` (NaN if none or not a number). */
double fcm_assigned_real(const fcm_context *ctx, const char *name)
{
    const char *text = fcm_assign_get(ctx->assign, name);
    if (text == NULL) return NAN;
    char *end = NULL;
    double v = strtod(text, &end);
    return (end == text || *end != '\0') ? NAN : v;
}

/* Runs the scenario's set-up (with a controller at the communication points,
 * or none) and writes --out. On failure s holds nothing. */
const char *const fcm_state_outputs[] = {
    "position.x", "position.y", "position.z", "attitude.roll", "attitude.pitch", "attitude.yaw",
    "velocity.u", "velocity.v", "velocity.w", "rate.p", "rate.q", "rate.r", "speed", "drift",
    "rudder.angle", "foil.rake", "tfoil.angle", "wing.angle", "yacht.length", "environment.gravity",
    "yacht.draft", "position.zRest", "solver.rhsCount", "solver.stepCount", NULL};

int fcm_run_default(fcm_context *ctx, fcm_controller *ctl, fcm_series *s, char *err, size_t errlen)
{
    fcm_run_config cfg = {0.0, ctx->stop, ctx->step, ctx->opt->log, ctx->assign, ctl,
                          ctx->opt->out != NULL ? NULL : ctx->record, ctx->interrupt};
    if (fcm_run(ctx->fmu, &cfg, s, err, errlen) != 0) return -1;
    const double *rhs = fcm_series_column(s, "solver.rhsCount");
    ctx->sim_time = s->time[s->n_rows - 1] - s->time[0];
    ctx->cpu_time = s->cpu_time;
    ctx->rhs_count = rhs != NULL ? rhs[s->n_rows - 1] : NAN;
    if (ctx->opt->out != NULL &&
        fcm_series_write_csv(s, ctx->opt->out, ctx->interrupt, err, errlen) != 0) {
        fcm_series_free(s);
        return -1;
    }
    return 0;
}

int fcm_probe(fcm_context *ctx, const char *const *names, size_t n, double *values, char *err,
              size_t errlen)
{
    fcm_run_config cfg = {0.0, ctx->step, ctx->step, 0, ctx->assign, NULL, NULL, ctx->interrupt};
    fcm_series s;
    if (fcm_run(ctx->fmu, &cfg, &s, err, errlen) != 0) return -1;
    for (size_t i = 0; i < n; i++) {
        const double *c = fcm_series_column(&s, names[i]);
        values[i] = c != NULL && s.n_rows > 0 ? c[0] : NAN;
    }
    fcm_series_free(&s);
    return 0;
}

int fcm_froude_speed(fcm_context *ctx, char *err, size_t errlen)
{
    const char *text = fcm_extra_value(ctx->opt, "--froude");
    if (text == NULL) return 0;
    double fn = 0.0;
    if (fcm_number(text, "--froude", &fn, err, errlen) != 0) return -1;
    if (!(fn >= 0.0)) {
        fcm_seterr(err, errlen, "--froude must not be negative, got '%s'", text);
        return -1;
    }
    if (ctx->opt->speed != NULL) {
        fcm_seterr(err, errlen, "--froude and --speed both set the speed: give one");
        return -1;
    }
    static const char *const names[] = {"yacht.length", "environment.gravity"};
    double v[2];
    if (fcm_probe(ctx, names, 2, v, err, errlen) != 0) return -1;
    if (!(v[0] > 0.0 && v[1] > 0.0)) {
        fcm_seterr(err, errlen, "--froude needs the FMU's yacht.length and environment.gravity "
                   "outputs ('%s' has no reference length)", ctx->fmu->path);
        return -1;
    }
    double u = fn * sqrt(v[1] * v[0]);
    if (fcm_set_number(ctx, "initial.speed", u, err, errlen) != 0) return -1;
    return fcm_set_number(ctx, "autopilot.speed", u, err, errlen);
}

const double *fcm_column(const fcm_series *s, const char *name, char *err,
                                size_t errlen)
{
    const double *c = fcm_series_column(s, name);
    if (c == NULL) fcm_seterr(err, errlen, "the FMU has no output '%s'", name);
    return c;
}

/* Predicates of option values, and the rule each states in messages. */
int fcm_positive(double v) { return v > 0.0; }
int fcm_not_negative(double v) { return v >= 0.0; }
int fcm_heading_range(double v) { return v > 0.0 && v <= 90.0; }
int fcm_direction_range(double v) { return fabs(v) <= 360.0; }

/* Reads option `name`, when given, into *value; a value that is not a number
 * or fails `valid` is an error "NAME RULE, got 'TEXT'". */
int fcm_checked_option(const fcm_options *o, const char *name, double *value, int (*valid)(double),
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

/* Whether the command line has --set NAME=... */
int fcm_user_sets(const fcm_options *o, const char *name)
{
    size_t len = strlen(name);
    for (size_t i = 0; i < o->n_sets; i++)
        if (strncmp(o->sets[i], name, len) == 0 && o->sets[i][len] == '=') return 1;
    return 0;
}

/* ------------------------------------------------------------------------ */
/* the scenario table */

static const char *const fcm_decay_options[] = {"--dof", "--offset", NULL};
static const char *const fcm_no_options[] = {NULL};
static const char *const fcm_turning_options[] = {"--rudder", "--approach", "--froude", NULL};
static const char *const fcm_zigzag_options[] = {"--rudder", "--heading", "--approach", "--froude",
                                                 NULL};
static const char *const fcm_run_options[] = {"--inputs", NULL};
static const char *const fcm_waves_options[] = {"--wave-length", "--wave-height",
                                                "--wave-direction", "--settle", NULL};
static const char *const fcm_polar_options[] = {"--tws", "--twa", "--tack", "--window", NULL};

const fcm_scenario fcm_scenarios[] = {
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
     "--rudder DEG (default 35, > 0 to port), --approach S (execute time, default 20), "
     "--froude FN (the speed of a Froude number, with the FMU's L and g); stop at 720 deg "
     "or t_e + 300 s",
     320.0, fcm_turning_prepare, fcm_turning_run},
    {"zigzag", "straight approach, then a zigzag DEG/HEADING (docs/maneuvers.md)",
     fcm_zigzag_options,
     "--rudder DEG --heading DEG (defaults 20/20; a negative rudder starts to starboard), "
     "--approach S (default 20), --froude FN; stop after the extremum following the 4th "
     "reversal or t_e + 200 s",
     220.0, fcm_zigzag_prepare, fcm_zigzag_run},
    {"waves",
     "straight-line course keeping in regular waves under the heading autopilot, prescribed "
     "speed (default 20 kn = 10.29 m/s, 90 s; docs/maneuvers.md)",
     fcm_waves_options,
     "--wave-length M (default L, the FMU's yacht.length: lambda/L = 1), --wave-height M "
     "(default 0.04 lambda), --wave-direction DEG (travel-to minus the course, like psi; default "
     "45: quartering, from the starboard quarter), --settle S (excluded from the metrics, "
     "default 30)",
     90.0, fcm_waves_prepare, fcm_waves_run},
    {"polar",
     "velocity polar: for each true wind speed and angle the yacht sails under its wing, "
     "heading, ride-height and pitch controllers until steady (docs/polars.md)",
     fcm_polar_options,
     "--tws LIST (m/s) --twa LIST (deg, 0-180), comma-separated; --tack starboard|port "
     "(default starboard: wind from starboard, crew on the starboard hull); --window S "
     "(default 10: steady when over the last S s the ranges of speed < 1 %, heel < 0.5 deg, "
     "ride height < 0.02 m, tried from 3 windows on); --stop-time S is the time limit of a "
     "point (default 180); start at 0.667 TWS (--speed: a fixed start and wing set point); "
     "--out FILE.csv: one row per point",
     180.0, fcm_polar_prepare, fcm_polar_run},
    {"run",
     "inputs from a CSV file: linear between rows, a time repeated is a step, held after "
     "the last row; stop at the last row's time; FMU start values otherwise",
     fcm_run_options,
     "--inputs FILE.csv (header time,NAME,... of FMU inputs, SI units, angles in rad; rows "
     "at times that do not decrease)",
     0.0, fcm_run_prepare, fcm_run_run},
    {"bench",
     "each solver on a calm straight run, the waves scenario, a turning circle, a zigzag and "
     "L-foils flying (recording the state's outputs): rhs evaluations, CPU time, real time "
     "factor; then fmi2Instantiate of a first and a second instance",
     fcm_no_options, "", 60.0, NULL, fcm_bench_run},
};

const size_t fcm_n_scenarios = sizeof fcm_scenarios / sizeof fcm_scenarios[0];

const fcm_scenario *fcm_find_scenario(const char *name)
{
    for (size_t i = 0; i < fcm_n_scenarios; i++)
        if (strcmp(fcm_scenarios[i].name, name) == 0) return &fcm_scenarios[i];
    return NULL;
}

