/* foilcat: benchmark of the hull pressure integration.
 *
 *   fc_hydrobench [--config yacht.xml] [--evals N] [--repeat R] mesh1.stl [mesh2.stl ...]
 *
 * For each mesh: builds the hull with the configuration's mass (timed), then
 * times N evaluations of the nonlinear hydrostatics in calm water and in the
 * paper's regular wave (lambda / L = 1, H / lambda = 0.04, quartering), at
 * 64 poses that heave (+-3 cm), roll (+-1.1 deg) and pitch (+-0.6 deg) about
 * the equilibrium as a run in a seaway does, the same poses in both.
 *
 * Each figure is the least CPU time of the calling thread over R
 * repetitions (the machine may be shared), taken in rounds over the meshes
 * (every mesh once a round): each mesh's repetitions are then spread over
 * the whole run, so that a busy spell of some seconds costs every mesh a
 * repetition or two rather than all the repetitions of one; the least of
 * each mesh is taken on its own, and may come from another round. Printed per mesh and surface:
 * microseconds per evaluation, nanoseconds per facet, the growth of the
 * cost per 4x facets from the previous mesh ((c2 / c1)^(ln 4 / ln(n2 / n1))),
 * the facets the surface cuts (mean over the poses), and the ratio of the
 * cost to a lower bound measured in the same run: what no exact
 * integration can avoid at those poses, the facets the surface cuts (their
 * three depths and whole-facet pressure sums) and, in waves, the elevation
 * and pressure of the wave at every wet vertex, at the rates of a streaming
 * pass over every facet of the hull's arrays (fc_HydroStream) and of the
 * wave kernel over every vertex in one batch (fc_WavesBatch). Then the
 * two figures of the waves against their limits (the growth from the mesh
 * nearest 4k facets to the next, at most 2.5x; the wave/calm ratio at 4k,
 * at most 3x), each beside the same figure of the lower bound, and what the
 * two limits ask at once of the larger mesh: its wave evaluation within
 * 2.5 x 3 x the calm one at 4k, in microseconds and against its bound.
 * Then, where the processor has AVX2, the same costs with the x86-64 baseline
 * build of the kernels beside those of the AVX2 build. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "hull.h"

#define NPOSE 64

static double cpuNow(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct {
    fc_Pose pose;
    double t;
} Case;

/* the poses: a yacht working in a seaway about its equilibrium */
static void makeCases(const fc_Hull *h, Case *c)
{
    for (int i = 0; i < NPOSE; i++) {
        double s = (double)i / NPOSE * 6.283185307179586 * 7.0;
        c[i].pose = (fc_Pose){{0.37 * i, 0.11 * i, h->zEq + 0.03 * sin(s)},
                              fc_RotationEB(0.02 * sin(1.3 * s), h->pitchEq + 0.01 * cos(0.7 * s), 0.3)};
        c[i].t = 0.173 * i;
    }
}

/* least CPU time per evaluation over `repeat` passes of `laps` laps over the poses */
static double timeEvaluations(fc_HydroKernel kernel, const fc_Hull *h, const fc_Config *cfg, const fc_Waves *w,
                              const Case *cs, int laps, int repeat, fc_HydroWorkspace *ws, double *sink)
{
    double best = HUGE_VAL;
    for (int r = 0; r < repeat; r++) {
        fc_HydroResult res;
        double t0 = cpuNow();
        for (int l = 0; l < laps; l++)
            for (int i = 0; i < NPOSE; i++) {
                fc_HydrostaticsKernel(kernel, h, &cs[i].pose, w, cfg->env.waterDensity, cfg->env.gravity, cs[i].t,
                                      true, ws, &res);
                *sink += res.hydrostatic.f[2] + res.froudeKrylov.f[0];
            }
        double dt = (cpuNow() - t0) / ((double)laps * NPOSE);
        if (dt < best) best = dt;
    }
    return best;
}

/* ---------------------------------------------------------- lower bound */

/* The facets the surface cuts and the wet vertices at each pose (means),
 * found vertex by vertex with the scalar wave functions. */
static bool countCut(const fc_Hull *h, const fc_Waves *w, const Case *cs, double *meanCut, double *meanWet)
{
    const fc_Mesh *m = &h->mesh;
    double *depth = malloc((size_t)m->nvert * sizeof *depth);
    if (!depth) return false;
    double cut = 0.0, wetv = 0.0;
    for (int p = 0; p < NPOSE; p++) {
        const fc_Pose *ps = &cs[p].pose;
        for (int i = 0; i < m->nvert; i++) {
            double e[3];
            fc_MatVec(&ps->R, m->vert[i], e);
            for (int j = 0; j < 3; j++) e[j] += ps->X[j];
            depth[i] = e[2] - fc_WaveElevation(w, e[0], e[1], cs[p].t);
            wetv += w->active && depth[i] < 0.0;
        }
        for (int t = 0; t < m->ntri; t++) {
            int wet = 0;
            for (int c = 0; c < 3; c++) wet += depth[m->tri[t][c]] < 0.0;
            cut += wet == 1 || wet == 2;
        }
    }
    free(depth);
    *meanCut = cut / NPOSE;
    *meanWet = wetv / NPOSE;
    return true;
}

/* The streaming pass: every facet in the hull's own arrays, in order, four
 * at a time with the integration's kernels (fc_HydroStream): the depth of
 * its three vertices and its whole-facet pressure sums, what a cut facet
 * needs at least. Least CPU time per facet. */
static double streamFacets(const fc_Hull *h, const Case *cs, double rg, int laps, int repeat, double *sink)
{
    const int n = h->mesh.ntri;
    double best = HUGE_VAL;
    for (int r = 0; r < repeat; r++) {
        double t0 = cpuNow();
        for (int l = 0; l < laps; l++)
            for (int i = 0; i < NPOSE; i++) {
                double F[6];
                fc_HydroStream(h->kernel, h, &cs[i].pose, rg, F);
                *sink += F[0] + F[1] + F[2] + F[3] + F[4] + F[5];
            }
        double dt = (cpuNow() - t0) / ((double)laps * NPOSE * n);
        if (dt < best) best = dt;
    }
    return best;
}

/* The wave kernel of the hull integration over every vertex, from body to
 * earth coordinates and one batch (what a wet vertex needs at least). Least
 * CPU time per vertex. */
static double streamVertices(fc_HydroKernel kernel, const fc_Hull *h, const fc_Waves *w, const Case *cs, double rho,
                             int laps, int repeat, double *sink)
{
    const int n = h->mesh.nvert;
    double *x = malloc(5 * (size_t)n * sizeof *x);
    if (!x) return NAN;
    double *y = x + n, *z = y + n, *eta = z + n, *q = eta + n, best = HUGE_VAL;
    for (int r = 0; r < repeat; r++) {
        double t0 = cpuNow();
        for (int l = 0; l < laps; l++)
            for (int i = 0; i < NPOSE; i++) {
                const double(*R)[3] = (const double(*)[3])cs[i].pose.R.m;
                const double *X = cs[i].pose.X;
                for (int v = 0; v < n; v++) {
                    const double bx = h->v.x[v], by = h->v.y[v], bz = h->v.z[v];
                    x[v] = R[0][0] * bx + R[0][1] * by + R[0][2] * bz + X[0];
                    y[v] = R[1][0] * bx + R[1][1] * by + R[1][2] * bz + X[1];
                    z[v] = R[2][0] * bx + R[2][1] * by + R[2][2] * bz + X[2];
                }
                fc_WavesBatch(kernel, w, rho, cs[i].t, n, x, y, z, eta, q);
                *sink += q[n / 2];
            }
        double dt = (cpuNow() - t0) / ((double)laps * NPOSE * n);
        if (dt < best) best = dt;
    }
    free(x);
    return best;
}

/* ---------------------------------------------------------------- main */

static int usage(void)
{
    fprintf(stderr, "usage: fc_hydrobench [--config yacht.xml] [--evals N] [--repeat R] mesh.stl ...\n");
    return 2;
}

typedef struct {
    double cost, bound, cut, wet, baseline; /* baseline: the cost with the baseline kernels */
} Figures;

/* one mesh: its hull, what one evaluation needs, its figures */
typedef struct {
    fc_Hull *h;
    fc_HydroWorkspace *ws;
    Case cs[NPOSE];
    double build, perFacet, perVertex; /* [s], [s per facet], [s per vertex] */
    Figures fig[2];                    /* calm, waves */
} Mesh;

int main(int argc, char **argv)
{
    const char *config = FC_DEFAULT_CONFIG;
    int evals = 2048, repeat = 5, first = 1;
    while (first < argc && strncmp(argv[first], "--", 2) == 0) {
        if (first + 1 >= argc) return usage();
        if (strcmp(argv[first], "--config") == 0)
            config = argv[first + 1];
        else if (strcmp(argv[first], "--evals") == 0)
            evals = atoi(argv[first + 1]);
        else if (strcmp(argv[first], "--repeat") == 0)
            repeat = atoi(argv[first + 1]);
        else
            return usage();
        first += 2;
    }
    if (first >= argc || evals <= 0 || repeat <= 0) return usage();
    fc_Config cfg;
    char err[1024];
    if (fc_ConfigLoad(config, &cfg, err, sizeof err) != FC_OK) {
        fprintf(stderr, "fc_hydrobench: %s\n", err);
        return 1;
    }
    fc_Waves surf[2];
    surf[0] = (fc_Waves){0};
    if (!fc_WavesInit(&surf[1], 0.04 * cfg.length, cfg.length, 0.785398, 0.0, cfg.env.waterDepth, cfg.env.gravity)) {
        fprintf(stderr, "fc_hydrobench: bad wave\n");
        return 1;
    }
    const int laps = (evals + NPOSE - 1) / NPOSE;
    printf("cost of one evaluation of the hull pressure integration (hydrostatic + Froude-Krylov),\n"
           "least CPU time of %d repetitions (rounds over the meshes) of %d evaluations at %d poses (heave\n"
           "+-3 cm, roll +-1.1 deg, pitch +-0.6 deg about the equilibrium); waves: lambda = L, H = lambda / 25,\n"
           "quartering.\n"
           "x4: growth of the cost per 4x facets from the previous mesh; cut: facets the surface cuts,\n"
           "wet: wet vertices (means over the poses); sf: a streaming pass over every facet in the hull's\n"
           "arrays with the kernels (the depth of its vertices, its whole-facet pressure sums), per facet;\n"
           "sv: the wave kernel over every vertex, per vertex; bound = sf x cut (+ sv x wet in waves): what\n"
           "no exact integration can avoid, at those rates; ratio: cost / bound\n\n",
           repeat, laps * NPOSE, NPOSE);
    printf("%7s %8s %6s %6s | %8s %7s %5s %6s %7s %6s | %8s %7s %5s %6s %6s %7s %6s | %6s\n", "facets", "build",
           "sf", "sv", "calm", "ns/fac", "x4", "cut", "bound", "ratio", "waves", "ns/fac", "x4", "cut", "wet", "bound",
           "ratio", "w/c");
    printf("%7s %8s %6s %6s | %8s %7s %5s %6s %7s %6s | %8s %7s %5s %6s %6s %7s %6s | %6s\n", "", "[ms]", "[ns]",
           "[ns]", "[us]", "", "", "", "[us]", "", "[us]", "", "", "", "", "[us]", "", "");
    /* every hull first, then the repetitions in rounds over the meshes: a
     * busy spell of the machine then slows one round of every mesh rather
     * than every repetition of one, and the least of each figure is taken
     * over the rounds (the growth compares figures of different meshes) */
    const int nm = argc - first;
    Mesh *mesh = calloc((size_t)nm, sizeof *mesh);
    if (!mesh) {
        fprintf(stderr, "fc_hydrobench: out of memory\n");
        return 1;
    }
    const double rho = cfg.env.waterDensity, rg = rho * cfg.env.gravity;
    const int slaps = laps / 16 + 1; /* the streaming passes take every facet or vertex: fewer laps */
    double sink = 0.0;
    for (int a = 0; a < nm; a++) {
        Mesh *m = &mesh[a];
        snprintf(cfg.meshFile, sizeof cfg.meshFile, "%s", argv[first + a]);
        double t0 = cpuNow();
        m->h = fc_HullCreate(&cfg, err, sizeof err);
        m->build = cpuNow() - t0;
        if (!m->h) {
            fprintf(stderr, "fc_hydrobench: %s\n", err);
            return 1;
        }
        m->ws = fc_HydroWorkspaceCreate(m->h);
        if (!m->ws) {
            fprintf(stderr, "fc_hydrobench: out of memory\n");
            return 1;
        }
        makeCases(m->h, m->cs);
        m->perFacet = m->perVertex = HUGE_VAL;
        for (int k = 0; k < 2; k++) {
            if (!countCut(m->h, &surf[k], m->cs, &m->fig[k].cut, &m->fig[k].wet)) {
                fprintf(stderr, "fc_hydrobench: out of memory\n");
                return 1;
            }
            m->fig[k].cost = m->fig[k].baseline = HUGE_VAL;
        }
    }
    for (int r = 0; r < repeat; r++)
        for (int a = 0; a < nm; a++) {
            Mesh *m = &mesh[a];
            const fc_Hull *h = m->h;
            m->perFacet = fmin(m->perFacet, streamFacets(h, m->cs, rg, slaps, 1, &sink));
            const double perVertex = streamVertices(h->kernel, h, &surf[1], m->cs, rho, slaps, 1, &sink);
            if (isnan(perVertex)) {
                fprintf(stderr, "fc_hydrobench: out of memory\n");
                return 1;
            }
            m->perVertex = fmin(m->perVertex, perVertex);
            for (int k = 0; k < 2; k++) {
                Figures *f = &m->fig[k];
                timeEvaluations(h->kernel, h, &cfg, &surf[k], m->cs, 1, 1, m->ws, &sink); /* warm-up */
                f->cost = fmin(f->cost, timeEvaluations(h->kernel, h, &cfg, &surf[k], m->cs, laps, 1, m->ws, &sink));
                if (h->kernel != FC_KERNEL_BASELINE)
                    f->baseline = fmin(f->baseline, timeEvaluations(FC_KERNEL_BASELINE, h, &cfg, &surf[k], m->cs, laps,
                                                                    1, m->ws, &sink));
            }
        }
    double prevCost[2] = {0, 0};
    int prevN = 0;
    for (int a = 0; a < nm; a++) {
        Mesh *m = &mesh[a];
        const int nt = m->h->mesh.ntri;
        Figures *fig = m->fig;
        for (int k = 0; k < 2; k++) {
            if (m->h->kernel == FC_KERNEL_BASELINE) fig[k].baseline = fig[k].cost;
            fig[k].bound = m->perFacet * fig[k].cut + m->perVertex * fig[k].wet;
        }
        printf("%7d %8.2f %6.2f %6.2f", nt, 1e3 * m->build, 1e9 * m->perFacet, 1e9 * m->perVertex);
        for (int k = 0; k < 2; k++) {
            printf(" | %8.2f %7.1f", 1e6 * fig[k].cost, 1e9 * fig[k].cost / nt);
            if (prevN > 0)
                printf(" %5.2f", pow(fig[k].cost / prevCost[k], log(4.0) / log((double)nt / prevN)));
            else
                printf(" %5s", "-");
            printf(" %6.0f", fig[k].cut);
            if (k == 1) printf(" %6.0f", fig[k].wet);
            printf(" %7.2f %6.1f", 1e6 * fig[k].bound, fig[k].cost / fig[k].bound);
            prevCost[k] = fig[k].cost;
        }
        printf(" | %6.2f\n", fig[1].cost / fig[0].cost);
        prevN = nt;
    }
    /* the two figures of the waves against their limits: the growth from
     * the mesh nearest 4k facets to the next, and the wave/calm ratio there */
    int i4 = -1;
    for (int a = 0; a < nm; a++)
        if (i4 < 0 || fabs(log(mesh[a].h->mesh.ntri / 4000.0)) < fabs(log(mesh[i4].h->mesh.ntri / 4000.0))) i4 = a;
    if (i4 >= 0) {
        /* beside each, what the lower bound alone gives; and what the two
         * limits ask together of the larger mesh: a wave evaluation there
         * of at most 2.5 x 3 x the calm one at 4k */
        const Mesh *m4 = &mesh[i4];
        const Figures *w4 = &m4->fig[1];
        printf("\nwaves at %d facets: %.2f x the calm evaluation (limit 3); their lower bound alone: %.2f x\n",
               m4->h->mesh.ntri, w4->cost / m4->fig[0].cost, w4->bound / m4->fig[0].cost);
        if (i4 + 1 < nm) {
            const Mesh *m16 = &mesh[i4 + 1];
            const Figures *w16 = &m16->fig[1];
            const double most = 2.5 * 3.0 * m4->fig[0].cost;
            printf("waves from %d to %d facets: the evaluation grows %.2f x (limit 2.5); their lower bound: %.2f x\n",
                   m4->h->mesh.ntri, m16->h->mesh.ntri, w16->cost / w4->cost, w16->bound / w4->bound);
            printf("both limits at once: the wave evaluation at %d facets in at most 2.5 x 3 x the calm one at %d\n"
                   "  (%.2f us), %.2f x its lower bound\n",
                   m16->h->mesh.ntri, m4->h->mesh.ntri, 1e6 * most, most / w16->bound);
        }
    }
    if (fc_HydroKernelFor() == FC_KERNEL_AVX2) {
        printf("\nthe kernels' builds (the same results bit for bit): x86-64 baseline against AVX2, chosen here\n\n");
        printf("%7s | %10s %10s %6s | %10s %10s %6s\n", "facets", "calm base", "calm AVX2", "gain", "waves base",
               "waves AVX2", "gain");
        printf("%7s | %10s %10s %6s | %10s %10s %6s\n", "", "[us]", "[us]", "", "[us]", "[us]", "");
        for (int a = 0; a < nm; a++) {
            const Figures *f = mesh[a].fig;
            printf("%7d | %10.2f %10.2f %6.2f | %10.2f %10.2f %6.2f\n", mesh[a].h->mesh.ntri, 1e6 * f[0].baseline,
                   1e6 * f[0].cost, f[0].baseline / f[0].cost, 1e6 * f[1].baseline, 1e6 * f[1].cost,
                   f[1].baseline / f[1].cost);
        }
    } else {
        printf("\nthe kernels: x86-64 baseline (no AVX2 here)\n");
    }
    for (int a = nm - 1; a >= 0; a--) { /* reverse order of creation */
        fc_HydroWorkspaceDestroy(mesh[a].ws);
        fc_HullDestroy(mesh[a].h);
    }
    free(mesh);
    return sink == 12345.678 ? 3 : 0; /* keeps the work observable */
}
