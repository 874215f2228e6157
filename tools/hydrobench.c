/* foilcat: benchmark of the hull pressure integration.
 *
 *   fc_hydrobench [--config yacht.xml] [--evals N] mesh1.stl [mesh2.stl ...]
 *
 * For each mesh: builds the hull with the configuration's mass, then times
 * N evaluations of the nonlinear hydrostatics in calm water and in the
 * paper's regular wave (lambda / L = 1, H / lambda = 0.04, quartering), at
 * poses that heave, roll and pitch around the equilibrium as a run does.
 * Prints microseconds per evaluation, nanoseconds per facet, and the growth
 * of the cost from one mesh to the next. Wall-clock figures: compare them
 * within one run. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "hull.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double timeEvaluations(const fc_Hull *h, const fc_Config *cfg, const fc_Waves *w, int n, fc_HydroWorkspace *ws,
                              double *sink)
{
    fc_HydroResult r;
    double t0 = now();
    for (int i = 0; i < n; i++) {
        double s = (double)i / (double)n * 6.283185307179586 * 7.0;
        fc_Pose pose = {{0.5 * i * 0.01, 0.0, h->zEq + 0.03 * sin(s)},
                        fc_RotationEB(0.02 * sin(1.3 * s), h->pitchEq + 0.01 * cos(0.7 * s), 0.3)};
        fc_HydrostaticsNonlinear(h, &pose, w, cfg->env.waterDensity, cfg->env.gravity, 0.01 * i, true, ws, &r);
        *sink += r.hydrostatic.f[2] + r.froudeKrylov.f[0];
    }
    return (now() - t0) / n;
}

int main(int argc, char **argv)
{
    const char *config = FC_DEFAULT_CONFIG;
    int evals = 2000, first = 1;
    while (first < argc && strncmp(argv[first], "--", 2) == 0) {
        if (strcmp(argv[first], "--config") == 0 && first + 1 < argc)
            config = argv[first + 1];
        else if (strcmp(argv[first], "--evals") == 0 && first + 1 < argc)
            evals = atoi(argv[first + 1]);
        else {
            fprintf(stderr, "usage: fc_hydrobench [--config yacht.xml] [--evals N] mesh.stl ...\n");
            return 2;
        }
        first += 2;
    }
    if (first >= argc || evals <= 0) {
        fprintf(stderr, "usage: fc_hydrobench [--config yacht.xml] [--evals N] mesh.stl ...\n");
        return 2;
    }
    fc_Config cfg;
    char err[1024];
    if (fc_ConfigLoad(config, &cfg, err, sizeof err) != FC_OK) {
        fprintf(stderr, "fc_hydrobench: %s\n", err);
        return 1;
    }
    fc_Waves calm = {0}, waves;
    if (!fc_WavesInit(&waves, 0.04 * cfg.length, cfg.length, 0.785398, 0.0, cfg.env.waterDepth, cfg.env.gravity)) {
        fprintf(stderr, "fc_hydrobench: bad wave\n");
        return 1;
    }
    printf("%8s %8s %12s %10s %12s %10s %9s %9s\n", "facets", "nodes", "calm us/ev", "ns/facet", "waves us/ev",
           "ns/facet", "calm x", "waves x");
    double prevCalm = 0.0, prevWaves = 0.0, sink = 0.0;
    int prevFacets = 0;
    for (int a = first; a < argc; a++) {
        snprintf(cfg.meshFile, sizeof cfg.meshFile, "%s", argv[a]);
        fc_Hull *h = fc_HullCreate(&cfg, err, sizeof err);
        if (!h) {
            fprintf(stderr, "fc_hydrobench: %s\n", err);
            return 1;
        }
        fc_HydroWorkspace *ws = fc_HydroWorkspaceCreate(h);
        if (!ws) {
            fc_HullDestroy(h);
            fprintf(stderr, "fc_hydrobench: out of memory\n");
            return 1;
        }
        timeEvaluations(h, &cfg, &calm, evals / 10 + 1, ws, &sink); /* warm-up */
        double c = timeEvaluations(h, &cfg, &calm, evals, ws, &sink);
        double w = timeEvaluations(h, &cfg, &waves, evals, ws, &sink);
        int nt = h->mesh.ntri;
        printf("%8d %8d %12.2f %10.2f %12.2f %10.2f", nt, h->nnode, 1e6 * c, 1e9 * c / nt, 1e6 * w, 1e9 * w / nt);
        if (prevFacets > 0)
            printf(" %9.2f %9.2f   (facets x %.2f)\n", c / prevCalm, w / prevWaves, (double)nt / prevFacets);
        else
            printf(" %9s %9s\n", "-", "-");
        prevCalm = c;
        prevWaves = w;
        prevFacets = nt;
        fc_HydroWorkspaceDestroy(ws);
        fc_HullDestroy(h);
    }
    return sink == 12345.678 ? 3 : 0; /* keeps the work observable */
}
