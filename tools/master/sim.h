/* foilcat: one co-simulation run of an opened FMU, as a real importer does
 * it: fmi2Instantiate, fmi2SetupExperiment, the start values and parameters,
 * fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2DoStep over
 * the communication points with fmi2Get* of the outputs recorded, fmi2Terminate,
 * fmi2FreeInstance. */
#ifndef FCM_SIM_H
#define FCM_SIM_H

#include <signal.h>
#include <stddef.h>
#include <stdio.h>

#include "fmi_import.h"

#ifdef __cplusplus
extern "C" {
#endif

/* NAME=VALUE settings applied before initialisation, in order; setting a
 * name twice replaces its value (the later one wins). */
typedef struct {
    const fcm_variable *var;
    char *text;     /* the value as given */
    double real;    /* parsed Real */
    int integer;    /* parsed Integer or Boolean */
} fcm_assign;

typedef struct {
    fcm_assign *items;
    size_t n, cap;
} fcm_assignments;

/* Add or replace `name` = `value`; the value is parsed with the variable's
 * type from the model description. Returns 0, or -1 with a reason naming
 * the variable (unknown name, value not of its type). */
int fcm_assign_set(fcm_assignments *a, const fcm_fmu *fmu, const char *name,
                   const char *value, char *err, size_t errlen);
/* Parse "NAME=VALUE" and call fcm_assign_set. */
int fcm_assign_parse(fcm_assignments *a, const fcm_fmu *fmu, const char *spec, char *err,
                     size_t errlen);
/* The value text currently assigned to `name`, or NULL. */
const char *fcm_assign_get(const fcm_assignments *a, const char *name);
void fcm_assign_free(fcm_assignments *a);

/* The recorded outputs: column c of output variable cols[c] holds n_rows
 * values at time[0..n_rows-1] (column-major, data + c * cap_rows). */
typedef struct {
    size_t n_cols;
    const fcm_variable **cols;
    size_t n_rows, cap_rows;
    double *time;
    double *data;
    double wall_time; /* s, fmi2EnterInitializationMode to the last fmi2DoStep */
    double cpu_time;  /* s, the process's CPU time over the same span */
} fcm_series;

/* A master-side controller: at every communication point from which a step
 * follows (the start, after initialisation, and each point before the
 * last), once the outputs there are recorded (row s->n_rows - 1, columns
 * from fcm_series_column stay valid for the whole run), fcm_run calls
 * at_point, which writes the values of the Real inputs (or tunable
 * parameters) `inputs` (names)
 * into values[0..n_inputs-1] (NaN: leave that input as it is) and may set
 * *stop to end the run there: the record then ends at that point and
 * fmi2Terminate follows. Returns 0, or -1 with a reason that fails the
 * run. The inputs are set with fmi2SetReal before the next fmi2DoStep. */
typedef struct {
    const char *const *inputs;
    size_t n_inputs;
    int (*at_point)(void *user, const fcm_series *s, double *values, int *stop, char *err,
                    size_t errlen);
    void *user;
    /* Event location (all optional; zero or NULL: none). An event is where
     * the event function, computed from the last recorded row, turns from
     * negative to zero or more: a rudder reversal at its checking heading,
     * for one. watch, called after at_point, says whether the next step may
     * reach the event; the runner then takes an FMU state before that step.
     * When the step ends with event() > event_tol, the runner takes it again
     * from that state, to the time where 0 <= event() <= event_tol (regula
     * falsi, Illinois variant, on the step's interval; no try within 1e-9 of
     * the time, relative, from either end, so that no step is too short for
     * the FMU's solver), records that point and calls
     * at_point there: the event gets a row of its own, off the grid, and the
     * run goes on to the next grid point. watch and event see the row being
     * tried as the last one, before at_point has seen it; at_point sees only
     * the rows that stay. At most max_events are located (rows are reserved
     * for them); with an FMU that cannot get and set its state or step by a
     * varying step size, none is. */
    int (*watch)(void *user, const fcm_series *s);
    double (*event)(void *user, const fcm_series *s);
    double event_tol;
    size_t max_events;
} fcm_controller;

typedef struct {
    double start, stop, step; /* communication grid: start + k step, last point stop */
    int debug_log;            /* fmi2Instantiate loggingOn and fmi2SetDebugLogging */
    const fcm_assignments *assign;
    const fcm_controller *control; /* NULL: inputs stay as assigned */
    /* the outputs to record (NULL-terminated names; NULL: every output). An
     * output the FMU computes only when read (its forces, for one) then
     * costs nothing when it is not recorded. */
    const char *const *record;
    /* NULL, or a flag read before each fmi2DoStep: nonzero stops the run
     * there (fails it with "interrupted at t=..."); set by the master's
     * handler of SIGINT and SIGTERM (foilcat.c) */
    const volatile sig_atomic_t *interrupt;
} fcm_run_config;

/* Run one simulation. Returns 0, or -1 with a one-line reason naming the
 * fmi2 function, the variable if any, the time and the FMU's last message
 * (a status above fmi2Warning from any call fails the run).
 * `out` is filled on success and must be freed with fcm_series_free (it is
 * left empty on failure). */
int fcm_run(const fcm_fmu *fmu, const fcm_run_config *cfg, fcm_series *out, char *err,
            size_t errlen);
void fcm_series_free(fcm_series *s);

/* Column of output `name` (n_rows values), or NULL. */
const double *fcm_series_column(const fcm_series *s, const char *name);

/* CSV: header "time" and the output names, one row per communication point,
 * written under a temporary name and renamed to `path` when complete
 * (outfile.h): on a failure, or when `interrupt` (NULL or as in
 * fcm_run_config, read between rows) becomes nonzero, nothing is left at
 * `path` but what was there before. Returns 0, or -1 with a reason. */
int fcm_series_write_csv(const fcm_series *s, const char *path,
                         const volatile sig_atomic_t *interrupt, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif
