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

static int fcm_run_default(fcm_context *ctx, fcm_series *s, char *err, size_t errlen)
{
    fcm_run_config cfg = {0.0, ctx->stop, ctx->step, ctx->opt->log, ctx->assign};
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
    if (fcm_run_default(ctx, &s, err, errlen) != 0) return -1;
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
    if (fcm_run_default(ctx, &s, err, errlen) != 0) return -1;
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
        if (fcm_run_default(ctx, &s, err, errlen) != 0) {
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

static const fcm_scenario fcm_scenarios[] = {
    {"straight", "straight run at constant speed (default 5 m/s, 60 s)", fcm_no_options, "",
     60.0, fcm_straight_prepare, fcm_straight_run},
    {"decay", "free decay from an initial offset, no propulsion, zero speed (20 s)",
     fcm_decay_options,
     "--dof heave|roll|pitch (default heave), --offset VALUE (m for heave, deg for roll "
     "and pitch; defaults 0.05 m, 3 deg, 1 deg)",
     20.0, fcm_decay_prepare, fcm_decay_run},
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
    fcm_context ctx = {&opt, fmu, &assign, 0.0, 0.0};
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
