/* foilcat: the C master of the FoilingCatamaran FMU.
 *
 *   foilcat SCENARIO [options]
 *
 * Loads the .fmu (fcm_import), runs the scenario as a real importer would
 * (sim.c), optionally writes the time series as CSV, and prints the
 * scenario's metrics as a table or, with --json, as one JSON object.
 *
 * This file: the command line (options, the settings they make), the
 * signals that stop a run, and main; the scenarios are a table
 * (scenario.h), one file each.
 *
 * Exit status: 0 done, 1 the run or its output failed, 2 a bad command
 * line or setting, 128 + N stopped by signal N (130 SIGINT, 143 SIGTERM). */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "outfile.h"
#include "scenario.h"

#ifndef FC_DEFAULT_FMU
#define FC_DEFAULT_FMU "FoilingCatamaran.fmu"
#endif
#ifndef FC_VERSION
#define FC_VERSION "unknown"
#endif


static void fcm_usage(FILE *out)
{
    fprintf(out,
            "usage: foilcat SCENARIO [options]\n"
            "\n"
            "scenarios:\n");
    for (size_t i = 0; i < fcm_n_scenarios; i++) {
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
            "  --help             this text\n"
            "  --version          the master's version\n"
            "\n"
            "run works with any FMI 2.0 co-simulation FMU: foilcat run --fmu ANY.fmu --inputs\n"
            "in.csv --out out.csv; the other scenarios need the yacht's variables.\n",
            FC_DEFAULT_FMU);
}

/* ------------------------------------------------------------------------ */
/* SIGINT and SIGTERM: a request to stop, honoured between communication
 * steps and between the rows of --out (sim.c), where the run then ends as
 * a failure does: the instance freed, the FMU's temporary folder and the
 * temporary --out file removed, a message, status 128 + N. */

/* The one mutable object of static storage duration in the project, and
 * only because the C standard leaves no other way: a signal handler may do
 * no more than assign to a `volatile sig_atomic_t` object of static storage
 * duration (C11 7.14.1.1p5). It holds the number of the signal that asked
 * the run to stop, 0 until one did; nothing else is done in the handler. */
static volatile sig_atomic_t fcm_stop_signal = 0;

static void fcm_on_stop_signal(int sig)
{
    fcm_stop_signal = sig;
}

/* The handler for SIGINT and SIGTERM, for one delivery each: a second
 * Ctrl-C ends the process at once (SA_RESETHAND; Windows resets a handler
 * by itself). SIGXFSZ (a file over `ulimit -f`) ignored: the write then
 * fails with EFBIG, which the output files handle, instead of killing the
 * process with its temporary file. */
static void fcm_catch_signals(void)
{
#ifdef _WIN32
    (void)signal(SIGINT, fcm_on_stop_signal);
    (void)signal(SIGTERM, fcm_on_stop_signal);
#else
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sigemptyset(&sa.sa_mask);
    sa.sa_handler = fcm_on_stop_signal;
    sa.sa_flags = SA_RESETHAND | SA_RESTART;
    (void)sigaction(SIGINT, &sa, NULL);
    (void)sigaction(SIGTERM, &sa, NULL);
    sa.sa_handler = SIG_IGN;
    sa.sa_flags = 0;
    (void)sigaction(SIGXFSZ, &sa, NULL);
#endif
}

static const char *fcm_signal_name(int sig)
{
    return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal";
}

/* Parse argv. Returns 0, 1 for --help, 2 for --version, or -1 with a reason. */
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
    if (strcmp(argv[1], "--version") == 0) return 2;
    o->scenario = argv[1];
    *sc = fcm_find_scenario(o->scenario);
    if (*sc == NULL) {
        const char *names[32];
        size_t n = fcm_n_scenarios < 32 ? fcm_n_scenarios : 32;
        for (size_t i = 0; i < n; i++) names[i] = fcm_scenarios[i].name;
        char hint[160];
        fcm_suggest_among(o->scenario, names, n, hint, sizeof hint);
        fcm_seterr(err, errlen, "unknown scenario '%s'%s (try foilcat --help)", o->scenario,
                   hint);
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
int fcm_build_settings(fcm_context *ctx, const fcm_scenario *sc, char *err,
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
    fcm_report rep = {NULL, 0, 0, NULL, NULL, 0, 0};
    fcm_inputs inputs;
    memset(&inputs, 0, sizeof inputs);

    int parsed = fcm_parse_args(argc, argv, &opt, &sc, err, sizeof err);
    if (parsed == 1) {
        fcm_usage(stdout);
        status = 0;
        goto done;
    }
    if (parsed == 2) {
        printf("foilcat %s, an FMI 2.0 co-simulation importer (the C master of foilcat)\n"
               "default FMU: %s\n", FC_VERSION, FC_DEFAULT_FMU);
        status = 0;
        goto done;
    }
    if (parsed != 0) {
        status = 2;
        goto done;
    }
    fcm_catch_signals();
    if (fcm_open(opt.fmu_path, &fmu, err, sizeof err) != 0) goto done;
    fcm_context ctx = {&opt, fmu, &assign, 0.0, 0.0, &inputs, fcm_state_outputs, 0.0, 0.0, 0.0,
                       &fcm_stop_signal};
    if (fcm_build_settings(&ctx, sc, err, sizeof err) != 0) {
        status = 2;
        goto done;
    }
    /* --out that cannot be written is found now, not after the run */
    if (opt.out != NULL && fcm_outfile_check(opt.out, err, sizeof err) != 0) goto done;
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
    int sig = fcm_stop_signal;
    if (status != 0 && sig != 0) { /* whatever failed, the signal is why */
        fprintf(stderr, "foilcat: stopped by %s: %s\n", fcm_signal_name(sig),
                err[0] ? err : "before the run");
        return 128 + sig;
    }
    if (status != 0) {
        for (char *p = err; *p != '\0'; p++)
            if (*p == '\n' || *p == '\r') *p = ' ';
        fprintf(stderr, "foilcat: %s\n", err[0] ? err : "failed");
    }
    return status;
}

