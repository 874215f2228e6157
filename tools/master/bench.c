/* foilcat: the `bench` scenario: the real time factor of each solver on the
 * master's scenarios, and the cost of a first and a second instance. */
#include <errno.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi_os.h"
#include "metrics.h"
#include "scenario.h"

static const char *const fcm_solver_names[] = {"euler", "rk4", "cvode-bdf", "cvode-adams",
                                               "arkode-erk"};
#define FCM_NSOLVER 5

/* The runs of the benchmark: each scenario as `foilcat SCENARIO` runs it
 * (options, controller, stop), recording what follows from the state. */
typedef struct {
    const char *label;
    const char *scenario;
    const char *foils, *speed;
    const char *extra[4]; /* the scenario's own options: name, value */
    const char *sets[5];
    int own_run; /* through the scenario's run (its controller and stop); else a plain run */
} fcm_bench_case;

static const fcm_bench_case fcm_bench_cases[] = {
    {"calm straight, 5 m/s, 60 s", "straight", NULL, NULL, {NULL}, {NULL}, 0},
    {"waves (the scenario: 20 kn, lambda = L, H / lambda = 0.04, quartering, 90 s)", "waves", NULL, NULL,
     {NULL}, {NULL}, 1},
    {"turning circle, bare hull, 35 deg, Fn 0.3", "turning-circle", "none", "3.4460", {"--rudder", "35"},
     {NULL}, 1},
    {"zigzag 20/20, bare hull, 15 kn", "zigzag", "none", "7.717", {"--rudder", "20", "--heading", "20"},
     {NULL}, 1},
    {"L-foils flying, 10 m/s, 60 s", "straight", "L", "10", {NULL},
     {"foil.controller=true", "tfoil.controller=true"}, 0},
    {"waves in a JONSWAP sea (the scenario, 30 components, Hs 0.538 m, Tp 2.94 s: the paper's wave's height "
     "and period)", "waves", NULL, NULL, {NULL},
     {"waves.spectrum=1", "waves.significantHeight=0.538", "waves.peakPeriod=2.94", "waves.components=30"}, 1},
};
#define FCM_NCASE (sizeof fcm_bench_cases / sizeof fcm_bench_cases[0])

/* report groups: "CASE SOLVER" */
#define FCM_G(c) {c "/euler", c "/rk4", c "/cvode-bdf", c "/cvode-adams", c "/arkode-erk"}
static const char *const fcm_bench_groups[][FCM_NSOLVER] = {
    FCM_G("straight"), FCM_G("waves"), FCM_G("turning-circle"), FCM_G("zigzag"), FCM_G("L-foils"),
    FCM_G("waves-jonswap30")};
#undef FCM_G

static int fcm_bench_one(fcm_context *ctx, const fcm_bench_case *bc, int solver, char *err,
                         size_t errlen)
{
    const fcm_scenario *sc = fcm_find_scenario(bc->scenario);
    fcm_options o = *ctx->opt;
    const char *sets[64];
    char solver_set[32];
    size_t ns = 0;
    for (size_t i = 0; i < 5 && bc->sets[i] != NULL; i++) sets[ns++] = bc->sets[i];
    snprintf(solver_set, sizeof solver_set, "solver=%d", solver);
    sets[ns++] = solver_set;
    for (size_t i = 0; i < ctx->opt->n_sets && ns < 64; i++) sets[ns++] = ctx->opt->sets[i];
    o.scenario = bc->scenario;
    o.foils = bc->foils;
    o.speed = bc->speed;
    o.sets = sets;
    o.n_sets = ns;
    o.n_extra = 0;
    o.motions_only = 1;
    for (size_t i = 0; i + 1 < 4 && bc->extra[i] != NULL; i += 2)
        o.extra[o.n_extra++] = (fcm_extra){bc->extra[i], bc->extra[i + 1]};
    fcm_assignments a = {NULL, 0, 0};
    fcm_context c = {&o, ctx->fmu, &a, 0.0, 0.0, NULL, fcm_state_outputs, 0.0, 0.0, 0.0,
                     ctx->interrupt};
    int rc = fcm_build_settings(&c, sc, err, errlen);
    c.record = fcm_state_outputs;
    if (rc == 0 && bc->own_run) {
        fcm_report scratch = {NULL, 0, 0, NULL, NULL, 0, 0};
        rc = sc->run(&c, &scratch, err, errlen);
        fcm_report_free(&scratch);
    } else if (rc == 0) {
        fcm_series s;
        rc = fcm_run_default(&c, NULL, &s, err, errlen);
        if (rc == 0) fcm_series_free(&s);
    }
    fcm_assign_free(&a);
    ctx->sim_time = c.sim_time;
    ctx->cpu_time = c.cpu_time;
    ctx->rhs_count = c.rhs_count;
    return rc;
}

/* Heap in use by the process [bytes] (glibc), or NaN. */
static double fcm_heap_in_use(void)
{
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
    struct mallinfo2 mi = mallinfo2();
    return (double)mi.uordblks + (double)mi.hblkhd;
#else
    return NAN;
#endif
}

static void fcm_bench_logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                             fmi2String category, fmi2String message, ...)
{
    (void)env, (void)name, (void)status, (void)category, (void)message;
}

/* fmi2Instantiate of a first instance and, with it alive, of a second one
 * of the same configuration: CPU time (least of 5 tries) and the heap each
 * adds. */
static int fcm_bench_instantiate(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen)
{
    const fcm_fmi2 *f = &ctx->fmu->fmi;
    const fmi2CallbackFunctions cb = {fcm_bench_logger, calloc, free, NULL, NULL};
    double best[2] = {HUGE_VAL, HUGE_VAL}, heap[2] = {NAN, NAN};
    for (int round = 0; round < 5; round++) {
        fmi2Component c[2] = {NULL, NULL};
        for (int k = 0; k < 2; k++) {
            double h0 = fcm_heap_in_use(), t0 = fcm_os_cpu_seconds();
            c[k] = f->Instantiate(k ? "bench-second" : "bench-first", fmi2CoSimulation, ctx->fmu->guid,
                                  ctx->fmu->resource_uri, &cb, fmi2False, fmi2False);
            double dt = fcm_os_cpu_seconds() - t0;
            if (dt < best[k]) best[k] = dt;
            heap[k] = fcm_heap_in_use() - h0;
        }
        for (int k = 1; k >= 0; k--)
            if (c[k] != NULL) f->FreeInstance(c[k]);
        if (c[0] == NULL || c[1] == NULL) {
            fcm_seterr(err, errlen, "fmi2Instantiate failed");
            return -1;
        }
    }
    FCM_ADD(rep, "instantiate/first", "cpu_time", "s", best[0], 0);
    FCM_ADD(rep, "instantiate/first", "heap_added", "kB", heap[0] / 1024.0, 0);
    FCM_ADD(rep, "instantiate/second", "cpu_time", "s", best[1], 0);
    FCM_ADD(rep, "instantiate/second", "heap_added", "kB", heap[1] / 1024.0, 0);
    return 0;
fail:
    return -1;
}

int fcm_bench_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen)
{
    if (ctx->opt->out != NULL) {
        fcm_seterr(err, errlen, "--out is not available for bench (it runs many simulations)");
        return -1;
    }
    for (size_t k = 0; k < FCM_NCASE; k++)
        for (int i = 0; i < FCM_NSOLVER; i++) {
            const char *g = fcm_bench_groups[k][i];
            if (fcm_bench_one(ctx, &fcm_bench_cases[k], i, err, errlen) != 0) {
                char inner[FCM_ERRLEN];
                snprintf(inner, sizeof inner, "%s", err);
                fcm_seterr(err, errlen, "%s, solver %s: %s", fcm_bench_cases[k].label,
                           fcm_solver_names[i], inner);
                return -1;
            }
            FCM_ADD(rep, g, "simulated", "s", ctx->sim_time, 0);
            FCM_ADD(rep, g, "rhs_evaluations", "", ctx->rhs_count, 1);
            FCM_ADD(rep, g, "cpu_time", "s", ctx->cpu_time, 0);
            FCM_ADD(rep, g, "real_time_factor", "sim. s / CPU s", ctx->sim_time / ctx->cpu_time, 0);
        }
    return fcm_bench_instantiate(ctx, rep, err, errlen);
fail:
    return -1;
}
