/* foilcat: what the C master's scenarios share. A scenario is a row of
 * fcm_scenarios (scenario.c): a name, the options of its own, its default
 * stop time, a `prepare` hook that adds its default settings (before
 * --foils, --speed and --set) and a `run` hook that simulates and fills the
 * report; each lives in a file of its own (straight.c, decay.c,
 * maneuver.c, waves.c, polar.c, run.c, bench.c). Adding a scenario is adding its file
 * with the two hooks, its row and the file in CMakeLists.txt. */
#ifndef FCM_SCENARIO_H
#define FCM_SCENARIO_H

#include <signal.h>
#include <stddef.h>

#include "fmi_import.h"
#include "inputs.h"
#include "report.h"
#include "sim.h"

#define FCM_DEG 0.017453292519943295769236907684886 /* rad per degree */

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
    int motions_only; /* the benchmark: the outputs of the state alone, as an importer watching the
                         motions records them (metrics that need others are left out) */
} fcm_options;

typedef struct {
    const fcm_options *opt;
    const fcm_fmu *fmu;
    fcm_assignments *assign;
    double stop, step;
    fcm_inputs *inputs; /* run: the --inputs table (main frees it) */
    /* the outputs the scenario's metrics read, recorded when there is no
     * --out (which records every output); NULL: every output */
    const char *const *record;
    /* of the last run: simulated time, CPU time, right-hand sides */
    double sim_time, cpu_time, rhs_count;
    /* the stop request of SIGINT and SIGTERM (foilcat.c), read between
     * communication steps and between the rows of --out; NULL: none */
    const volatile sig_atomic_t *interrupt;
} fcm_context;

/* What follows from the state: the outputs the FMU gives without an
 * evaluation of its right-hand side (its forces, wetted surface, thrust and
 * apparent wind need one each step they are read). */
extern const char *const fcm_state_outputs[];

typedef struct {
    const char *name;
    const char *summary;
    const char *const *options; /* own options taking a value, NULL-terminated */
    const char *options_help;
    double default_stop;
    int (*prepare)(fcm_context *ctx, char *err, size_t errlen);
    int (*run)(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen);
} fcm_scenario;

extern const fcm_scenario fcm_scenarios[];
extern const size_t fcm_n_scenarios;
const fcm_scenario *fcm_find_scenario(const char *name);

/* ---- helpers of the scenarios (scenario.c) */

/* The settings of scenario `sc` into ctx->assign: its `prepare`, then
 * --foils, --speed and --set, then the stop time and step (foilcat.c). */
int fcm_build_settings(fcm_context *ctx, const fcm_scenario *sc, char *err, size_t errlen);

/* The value of the scenario's own option `name`, or NULL. */
const char *fcm_extra_value(const fcm_options *o, const char *name);
/* `text` as a finite number, or -1 with "WHAT expects a finite number". */
int fcm_number(const char *text, const char *what, double *v, char *err, size_t errlen);
/* Assigns a number to an FMU variable (with the variable's type). */
int fcm_set_number(fcm_context *ctx, const char *name, double v, char *err, size_t errlen);
/* The Real value currently assigned to `name` (NaN if none or not a number). */
double fcm_assigned_real(const fcm_context *ctx, const char *name);
/* Runs the scenario's set-up (with a controller at the communication points,
 * or none) and writes --out. On failure s holds nothing. */
int fcm_run_default(fcm_context *ctx, fcm_controller *ctl, fcm_series *s, char *err, size_t errlen);
/* Runs one communication step with the settings so far and reads the named
 * outputs at the start (NaN for one the FMU does not have): what the FMU
 * makes of its configuration (yacht.length, ...) before the scenario's run. */
int fcm_probe(fcm_context *ctx, const char *const *names, size_t n, double *values, char *err,
              size_t errlen);
/* --froude FN (a scenario's own option): initial.speed = autopilot.speed =
 * FN sqrt(g L) with the FMU's yacht.length and environment.gravity; nothing
 * without the option. */
int fcm_froude_speed(fcm_context *ctx, char *err, size_t errlen);
/* The column of output `name`, or NULL with "the FMU has no output". */
const double *fcm_column(const fcm_series *s, const char *name, char *err, size_t errlen);
/* Whether the command line has --set NAME=... */
int fcm_user_sets(const fcm_options *o, const char *name);
/* Predicates of option values, for fcm_checked_option. */
int fcm_positive(double v);
int fcm_not_negative(double v);
int fcm_heading_range(double v);
int fcm_direction_range(double v);
/* Reads option `name`, when given, into *value; a value that is not a number
 * or fails `valid` is an error "NAME RULE, got 'TEXT'". */
int fcm_checked_option(const fcm_options *o, const char *name, double *value, int (*valid)(double),
                       const char *rule, char *err, size_t errlen);

/* Adds a metric to the report; on failure "out of memory" and goto fail
 * (the caller has `err`, `errlen` and a `fail` label). */
#define FCM_ADD(rep, group, key, unit, value, integer)                                  \
    do {                                                                                \
        if (fcm_report_add(rep, group, key, unit, value, integer) != 0) {               \
            fcm_seterr(err, errlen, "out of memory");                                   \
            goto fail;                                                                  \
        }                                                                               \
    } while (0)

/* ---- the scenarios' hooks */
int fcm_straight_prepare(fcm_context *ctx, char *err, size_t errlen);
int fcm_straight_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen);
int fcm_decay_prepare(fcm_context *ctx, char *err, size_t errlen);
int fcm_decay_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen);
int fcm_turning_prepare(fcm_context *ctx, char *err, size_t errlen);
int fcm_turning_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen);
int fcm_zigzag_prepare(fcm_context *ctx, char *err, size_t errlen);
int fcm_zigzag_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen);
int fcm_waves_prepare(fcm_context *ctx, char *err, size_t errlen);
int fcm_waves_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen);
int fcm_polar_prepare(fcm_context *ctx, char *err, size_t errlen);
int fcm_polar_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen);
int fcm_run_prepare(fcm_context *ctx, char *err, size_t errlen);
int fcm_run_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen);
int fcm_bench_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen);

#endif
