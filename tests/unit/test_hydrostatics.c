/* Nonlinear hydrostatics against analytic results: a box floats at its
 * exact draft with its exact centre of buoyancy and the wall-sided restoring
 * moment; a sphere's buoyancy and centre of buoyancy converge at second order
 * with the mesh; clipping is exact with 0 to 3 wet vertices and with a
 * vertex, an edge or a face on the surface; the default yacht floats at its
 * design draft; linear and nonlinear restoring forces agree for small
 * offsets; and a small deeply submerged box in a long wave feels the
 * Froude-Krylov force of the undisturbed wave's fluid acceleration. */
#include "check.h"
#include "hull.h"

#define PI 3.14159265358979323846
#define RHO 1025.0
#define G 9.81

/* ------------------------------------------------------------ meshes */

typedef struct {
    double (*v)[3];
    int (*t)[3];
    int nv, nt, capv, capt;
} Soup;

static int addVertex(Soup *s, double x, double y, double z)
{
    if (s->nv == s->capv) {
        s->capv = s->capv ? 2 * s->capv : 64;
        s->v = realloc(s->v, (size_t)s->capv * sizeof *s->v);
    }
    s->v[s->nv][0] = x, s->v[s->nv][1] = y, s->v[s->nv][2] = z;
    return s->nv++;
}

static void addTri(Soup *s, int a, int b, int c)
{
    if (s->nt == s->capt) {
        s->capt = s->capt ? 2 * s->capt : 64;
        s->t = realloc(s->t, (size_t)s->capt * sizeof *s->t);
    }
    s->t[s->nt][0] = a, s->t[s->nt][1] = b, s->t[s->nt][2] = c;
    s->nt++;
}

/* Box [lo, hi] with each face cut into n x n squares (vertices weld at the
 * edges since their coordinates are computed alike). */
static void box(Soup *s, const double lo[3], const double hi[3], int n)
{
    for (int axis = 0; axis < 3; axis++)
        for (int side = 0; side < 2; side++) {
            int u = (axis + 1) % 3, w = (axis + 2) % 3;
            int base = s->nv;
            for (int i = 0; i <= n; i++)
                for (int j = 0; j <= n; j++) {
                    double p[3];
                    p[axis] = side ? hi[axis] : lo[axis];
                    p[u] = lo[u] + (hi[u] - lo[u]) * i / n;
                    p[w] = lo[w] + (hi[w] - lo[w]) * j / n;
                    addVertex(s, p[0], p[1], p[2]);
                }
            for (int i = 0; i < n; i++)
                for (int j = 0; j < n; j++) {
                    int a = base + i * (n + 1) + j, b = a + (n + 1), c = b + 1, d = a + 1;
                    /* (u, w, axis) is right-handed: u x w = +axis; outward on the hi side */
                    if (side) {
                        addTri(s, a, b, c);
                        addTri(s, a, c, d);
                    } else {
                        addTri(s, a, c, b);
                        addTri(s, a, d, c);
                    }
                }
        }
}

/* UV sphere of radius r about c: nlat bands, 2 nlat meridians, poles shared. */
static void sphere(Soup *s, const double c[3], double r, int nlat)
{
    int nlon = 2 * nlat;
    int south = addVertex(s, c[0], c[1], c[2] - r);
    int first = s->nv;
    for (int i = 1; i < nlat; i++) {
        double th = -PI / 2 + PI * i / nlat;
        for (int j = 0; j < nlon; j++) {
            double ph = 2 * PI * j / nlon;
            addVertex(s, c[0] + r * cos(th) * cos(ph), c[1] + r * cos(th) * sin(ph), c[2] + r * sin(th));
        }
    }
    int north = addVertex(s, c[0], c[1], c[2] + r);
#define RING(i, j) (first + ((i)-1) * nlon + ((j) % nlon))
    for (int j = 0; j < nlon; j++) addTri(s, south, RING(1, j + 1), RING(1, j));
    for (int i = 1; i < nlat - 1; i++)
        for (int j = 0; j < nlon; j++) {
            addTri(s, RING(i, j), RING(i, j + 1), RING(i + 1, j + 1));
            addTri(s, RING(i, j), RING(i + 1, j + 1), RING(i + 1, j));
        }
    for (int j = 0; j < nlon; j++) addTri(s, north, RING(nlat - 1, j), RING(nlat - 1, j + 1));
#undef RING
}

/* Tetrahedron with the given corners, oriented outward. */
static void tetra(Soup *s, const double p[4][3])
{
    int v[4];
    for (int i = 0; i < 4; i++) v[i] = addVertex(s, p[i][0], p[i][1], p[i][2]);
    const int f[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    double a[3], b[3], c[3], n[3];
    for (int i = 0; i < 3; i++) a[i] = p[1][i] - p[0][i], b[i] = p[2][i] - p[0][i], c[i] = p[3][i] - p[0][i];
    fc_Cross(a, b, n);
    bool flip = fc_Dot(n, c) > 0; /* face 0,1,2 must point away from vertex 3 */
    for (int k = 0; k < 4; k++) {
        if (flip)
            addTri(s, v[f[k][0]], v[f[k][2]], v[f[k][1]]);
        else
            addTri(s, v[f[k][0]], v[f[k][1]], v[f[k][2]]);
    }
}

static double tetraVolume(const double p[4][3])
{
    double a[3], b[3], c[3], n[3];
    for (int i = 0; i < 3; i++) a[i] = p[1][i] - p[0][i], b[i] = p[2][i] - p[0][i], c[i] = p[3][i] - p[0][i];
    fc_Cross(a, b, n);
    return fabs(fc_Dot(n, c)) / 6.0;
}

static fc_Hull *geometry(Soup *s, const double g[3])
{
    fc_Mesh mesh;
    char err[512];
    if (fc_MeshFromArrays("test mesh", (const double(*)[3])s->v, s->nv, (const int(*)[3])s->t, s->nt, &mesh, err,
                          sizeof err) != FC_OK) {
        fprintf(stderr, "mesh: %s\n", err);
        exit(2);
    }
    free(s->v);
    free(s->t);
    memset(s, 0, sizeof *s);
    fc_Hull *h = fc_HullBuild(&mesh, g, "test mesh", err, sizeof err);
    if (!h) {
        fprintf(stderr, "hull: %s\n", err);
        exit(2);
    }
    return h;
}

static fc_HydroResult pressure(const fc_Hull *h, const fc_Pose *pose, const fc_Waves *w, double t)
{
    fc_HydroWorkspace *ws = fc_HydroWorkspaceCreate(h);
    fc_HydroResult r;
    fc_HydrostaticsNonlinear(h, pose, w, RHO, G, t, true, ws, &r);
    fc_HydroWorkspaceDestroy(ws);
    return r;
}

/* A configuration whose only mass is `mass` at g (yacht frame). */
static fc_Config pointMass(double mass, const double g[3], double length)
{
    fc_Config cfg;
    char err[512];
    if (fc_ConfigLoad(FC_TEST_CONFIG, &cfg, err, sizeof err) != FC_OK) {
        fprintf(stderr, "%s\n", err);
        exit(2);
    }
    memset(cfg.component, 0, sizeof cfg.component);
    cfg.component[FC_COMPONENT_HULL] = (fc_MassComponent){mass, {g[0], g[1], g[2]}, {mass, mass, mass, 0.0}};
    cfg.env.waterDensity = RHO;
    cfg.env.gravity = G;
    cfg.length = length;
    return cfg;
}

/* ------------------------------------------------------------ tests */

static void testBox(fc_TestCounts *c)
{
    /* 10 x 4 x 2 m box, z from -1 to 1 in the yacht frame, G at z = 0.3;
     * mass for a draft of 0.6 m */
    const double Lx = 10, Ly = 4, T = 0.6, zg = 0.3, g[3] = {0, 0, zg};
    const double V = Lx * Ly * T, mass = RHO * V;
    Soup s = {0};
    box(&s, (double[3]){-Lx / 2, -Ly / 2, -1}, (double[3]){Lx / 2, Ly / 2, 1}, 6);
    fc_Mesh mesh;
    char err[512];
    fc_MeshFromArrays("box", (const double(*)[3])s.v, s.nv, (const int(*)[3])s.t, s.nt, &mesh, err, sizeof err);
    free(s.v);
    free(s.t);
    fc_Config cfg = pointMass(mass, g, Lx);
    fc_Hull *h = fc_HullFromMesh(&mesh, &cfg, err, sizeof err);
    CHECK_TRUE(c, h != NULL, "box hull: %s", err);
    if (!h) return;
    /* bottom at z_E = zEq + (-1 - zg) = -T */
    double draft = -(h->zEq - 1.0 - zg);
    printf("box: draft %.15f m (exact %.15f), relative error %.2e\n", draft, T, fabs(draft / T - 1));
    CHECK_NEAR(c, draft / T, 1.0, 1e-9, "box draft");
    CHECK_NEAR(c, h->rollEq, 0.0, 1e-12, "box heel");
    CHECK_NEAR(c, h->pitchEq, 0.0, 1e-12, "box trim");
    CHECK_NEAR(c, h->wettedRest, Lx * Ly + 2 * (Lx + Ly) * T, 1e-9 * Lx * Ly, "box wetted surface");

    fc_Pose level = {{0, 0, h->zEq}, fc_RotationEB(0, 0, 0)};
    double vol, cb[3];
    fc_DisplacedVolume(h, &level, &vol, cb);
    CHECK_NEAR(c, vol / V, 1.0, 1e-12, "displaced volume");
    CHECK_NEAR(c, cb[0], 0.0, 1e-12, "centre of buoyancy x");
    CHECK_NEAR(c, cb[1], 0.0, 1e-12, "centre of buoyancy y");
    CHECK_NEAR(c, cb[2], -T / 2, 1e-12, "centre of buoyancy z = -T/2");
    fc_Waves calm = {0};
    fc_HydroResult r = pressure(h, &level, &calm, 0);
    CHECK_NEAR(c, r.hydrostatic.f[2] / (RHO * G * V), 1.0, 1e-12, "buoyancy rho g V");

    /* GM_T = KB + BM - KG = T/2 + Ly^2 / (12 T) - (1 + zg) */
    const double BM = Ly * Ly / (12 * T), GM = T / 2 + BM - (1.0 + zg);
    double C44 = RHO * G * V * GM;
    printf("box: C44 %.9g, rho g V GM %.9g, relative error %.2e\n", h->linear.roll, C44,
           fabs(h->linear.roll / C44 - 1));
    /* central differences of the exact restoring moment: their truncation
     * (the wall-sided moment is odd in phi) and rounding are near 1e-11 */
    CHECK_NEAR(c, h->linear.roll / C44, 1.0, 1e-8, "small-heel stiffness rho g V GM");
    /* wall-sided formula, exact while deck and bottom stay out of the water:
     * K = -rho g V sin(phi) (GM + BM tan^2(phi) / 2) */
    const double phis[3] = {0.01, 0.05, 0.1};
    for (int i = 0; i < 3; i++) {
        double phi = phis[i];
        /* heel about the waterline's centreline: G at zEq cos(phi) keeps
         * the plane through the same centreline point, so the volume */
        fc_Pose heeled = {{0, 0, h->zEq * cos(phi)}, fc_RotationEB(phi, 0, 0)};
        r = pressure(h, &heeled, &calm, 0);
        double K = -RHO * G * V * sin(phi) * (GM + 0.5 * BM * tan(phi) * tan(phi));
        CHECK_NEAR(c, r.hydrostatic.f[3] / K, 1.0, 1e-9, "wall-sided restoring moment");
    }
    fc_HullDestroy(h);
}

static void testSphere(fc_TestCounts *c)
{
    /* unit sphere, centre 0.3 m under the surface: a cap of height h = 1.3 */
    const double R = 1.0, d = 0.3, hc = R + d;
    const double Vex = PI * hc * hc * (3 * R - hc) / 3;
    const double zex = -d - 3 * (2 * R - hc) * (2 * R - hc) / (4 * (3 * R - hc)); /* centroid of the cap */
    double errV[4], errZ[4];
    const int n[4] = {8, 16, 32, 64};
    for (int k = 0; k < 4; k++) {
        Soup s = {0};
        sphere(&s, (double[3]){0, 0, 0}, R, n[k]);
        fc_Hull *h = geometry(&s, (double[3]){0, 0, 0});
        fc_Pose pose = {{0, 0, -d}, fc_RotationEB(0, 0, 0)};
        double vol, cb[3];
        fc_DisplacedVolume(h, &pose, &vol, cb);
        fc_Waves calm = {0};
        fc_HydroResult r = pressure(h, &pose, &calm, 0);
        /* the pressure integral and the volume integral are different sums */
        CHECK_NEAR(c, r.hydrostatic.f[2] / (RHO * G * vol), 1.0, 1e-12, "buoyancy = rho g (displaced volume)");
        errV[k] = fabs(vol - Vex);
        errZ[k] = fabs(cb[2] - zex);
        printf("sphere %3d bands: volume error %.3e, centre of buoyancy error %.3e m\n", n[k], errV[k], errZ[k]);
        fc_HullDestroy(h);
    }
    for (int k = 1; k < 4; k++) {
        double rv = errV[k - 1] / errV[k], rz = errZ[k - 1] / errZ[k];
        CHECK_TRUE(c, rv > 3.5 && rv < 4.5, "volume converges at second order (ratio %g)", rv);
        CHECK_TRUE(c, rz > 3.0 && rz < 5.0, "centre of buoyancy converges at second order (ratio %g)", rz);
    }
}

static double submerged(fc_Hull *h, const fc_Pose *pose)
{
    double vol, cb[3];
    fc_DisplacedVolume(h, pose, &vol, cb);
    fc_Waves calm = {0};
    fc_HydroResult r = pressure(h, pose, &calm, 0);
    /* both integrals must agree in every case of the clipping: the
     * buoyancy, in the earth frame, is rho g V upwards */
    double fE[3];
    fc_MatVec(&pose->R, r.hydrostatic.f, fE);
    if (fabs(fE[2] - RHO * G * vol) > 1e-9 * RHO * G * (fabs(vol) + 1e-6)) return NAN;
    if (fabs(fE[0]) > 1e-9 * RHO * G || fabs(fE[1]) > 1e-9 * RHO * G) return NAN;
    return vol;
}

static void testClipping(fc_TestCounts *c)
{
    fc_Pose at0 = {{0, 0, 0}, fc_RotationEB(0, 0, 0)};
    /* apex-down tetrahedron, horizontal base 0.5 m up, apex 0.5 m down: one
     * wet vertex per side face; the wet part is similar with ratio 1/2 */
    const double down[4][3] = {{0, 0, -0.5}, {1, 0, 0.5}, {-0.5, 0.8, 0.5}, {-0.5, -0.8, 0.5}};
    const double up[4][3] = {{0, 0, 0.5}, {1, 0, -0.5}, {-0.5, 0.8, -0.5}, {-0.5, -0.8, -0.5}};
    double Vt = tetraVolume(down);
    Soup s = {0};
    tetra(&s, down);
    fc_Hull *h = geometry(&s, (double[3]){0, 0, 0});
    CHECK_NEAR(c, submerged(h, &at0) / (Vt / 8), 1.0, 1e-12, "1 wet vertex per face (apex down)");
    fc_Pose baseOn = {{0, 0, -0.5}, fc_RotationEB(0, 0, 0)}; /* base exactly on the surface */
    CHECK_NEAR(c, submerged(h, &baseOn) / Vt, 1.0, 1e-12, "a face on the surface");
    fc_HullDestroy(h);
    tetra(&s, up);
    h = geometry(&s, (double[3]){0, 0, 0});
    CHECK_NEAR(c, submerged(h, &at0) / (Vt * 7 / 8), 1.0, 1e-12, "2 wet vertices per face (apex up)");
    fc_Pose apexOn = {{0, 0, -0.5}, fc_RotationEB(0, 0, 0)}; /* apex exactly on the surface */
    CHECK_NEAR(c, submerged(h, &apexOn) / Vt, 1.0, 1e-12, "a vertex on the surface");
    fc_Pose dry = {{0, 0, 0.5}, fc_RotationEB(0, 0, 0)}; /* base on the surface, all above */
    CHECK_NEAR(c, submerged(h, &dry), 0.0, 0.0, "0 wet vertices");
    fc_Pose deep = {{0, 0, -3}, fc_RotationEB(0, 0, 0)};
    CHECK_NEAR(c, submerged(h, &deep) / Vt, 1.0, 1e-12, "3 wet vertices");
    fc_HullDestroy(h);
    /* an edge on the surface: the edge (0,0,0)-(1,0,0) at z = 0, the rest below */
    const double edge[4][3] = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, -1}, {0.5, -1, -0.7}};
    tetra(&s, edge);
    h = geometry(&s, (double[3]){0, 0, 0});
    CHECK_NEAR(c, submerged(h, &at0) / tetraVolume(edge), 1.0, 1e-12, "an edge on the surface");
    fc_HullDestroy(h);
    /* a cube rotated 45 deg about x with its top edge on the surface */
    box(&s, (double[3]){-0.5, -0.5, -0.5}, (double[3]){0.5, 0.5, 0.5}, 3);
    h = geometry(&s, (double[3]){0, 0, 0});
    fc_Pose diamond = {{0, 0, -sqrt(0.5)}, fc_RotationEB(PI / 4, 0, 0)};
    CHECK_NEAR(c, submerged(h, &diamond), 1.0, 1e-12, "a cube with an edge on the surface");
    fc_Pose half = {{0, 0, 0}, fc_RotationEB(PI / 4, 0, 0)};
    CHECK_NEAR(c, submerged(h, &half), 0.5, 1e-12, "the same cube half immersed");
    fc_HullDestroy(h);
}

/* The default configuration and its hull (NULL, with a failed check, if it
 * cannot be built). */
static fc_Hull *defaultHull(fc_TestCounts *c, fc_Config *cfg)
{
    char err[1024];
    CHECK_TRUE(c, fc_ConfigLoad(FC_TEST_CONFIG, cfg, err, sizeof err) == FC_OK, "%s", err);
    fc_Hull *h = fc_HullCreate(cfg, err, sizeof err);
    CHECK_TRUE(c, h != NULL, "default hull: %s", err);
    return h;
}

static void testYacht(fc_TestCounts *c)
{
    fc_Config cfg;
    fc_Hull *h = defaultHull(c, &cfg);
    if (!h) return;
    double draft = -(h->zEq + h->mesh.lo[2]);
    printf("yacht: equilibrium draft %.4f m (design %.2f m), trim %.4f deg, heel %.2g deg, S_w0 %.2f m2\n", draft,
           cfg.draft, h->pitchEq * 180 / PI, h->rollEq * 180 / PI, h->wettedRest);
    printf("yacht: C33 %.4g N/m, C44 %.4g N.m/rad, C55 %.4g N.m/rad, C35 %.4g N/rad; Awp %.2f m2, GM_T %.1f m, GM_L %.1f m\n",
           h->linear.heave, h->linear.roll, h->linear.pitch, h->linear.heavePitch, h->waterplaneArea, h->gmT, h->gmL);
    CHECK_NEAR(c, draft, cfg.draft, 0.005, "equilibrium draft = T within 5 mm");
    /* alike to the single-precision rounding of the STL's vertices */
    CHECK_NEAR(c, h->wettedRestShell[0], h->wettedRestShell[1], 1e-5 * h->wettedRest, "demihulls wet alike");

    /* linear and nonlinear restoring forces of gravity + hydrostatics */
    fc_MassProperties mp = fc_MassCompose(cfg.component, FC_COMPONENT_COUNT);
    const double W = mp.mass * G;
    fc_Waves calm = {0};
    const double offsets[3][3] = {{0.02, 0, 0}, {0, 1.0 * PI / 180, 0}, {0, 0, 0.3 * PI / 180}};
    const char *what[3] = {"heave 2 cm", "roll 1 deg", "pitch 0.3 deg"};
    const int component[3] = {2, 3, 4};
    for (int i = 0; i < 3; i++) {
        double eta[6] = {0, 0, h->zEq + offsets[i][0], h->rollEq + offsets[i][1], h->pitchEq + offsets[i][2], 0};
        double nu[6] = {0};
        fc_Kinematics k = {eta, nu, fc_RotationEB(eta[3], eta[4], eta[5]), 0};
        fc_Pose pose = {{0, 0, eta[2]}, k.R};
        fc_HydroResult r = pressure(h, &pose, &calm, 0);
        fc_Wrench grav = fc_Gravity(mp.mass, &cfg.env, &k);
        fc_Wrench lin = fc_HydrostaticsLinear(&h->linear, W, h->zEq, &k);
        double nl = r.hydrostatic.f[component[i]] + grav.f[component[i]];
        double li = lin.f[component[i]] + grav.f[component[i]];
        printf("yacht %-14s restoring: nonlinear %.6g, linear %.6g (%.2f %%)\n", what[i], nl, li,
               100 * fabs(li / nl - 1));
        CHECK_NEAR(c, li / nl, 1.0, 0.02, what[i]);
    }
    fc_HullDestroy(h);
}

/* -V grad p at (0, 0, z) for the deep-water Stokes wave with Wheeler
 * stretching, written out by hand: p = rho (a w^2 / k) e^{k z'} cos th
 * - 1/2 rho a^2 w^2 e^{2 k z'}, z' = z - eta(x), eta = a cos th
 * + 1/2 k a^2 cos 2th, th = k x - w t + phase. */
static void predictedForce(double a, double k, double om, double z, double th, double V, double F[3])
{
    double eta = a * cos(th) + 0.5 * k * a * a * cos(2 * th);
    double etax = -k * a * sin(th) - k * k * a * a * sin(2 * th);
    double e1 = exp(k * (z - eta)), e2 = e1 * e1;
    double dpdz = RHO * a * om * om * e1 * cos(th) - RHO * k * a * a * om * om * e2;
    double dpdx = -RHO * a * om * om * e1 * sin(th) + dpdz * -etax;
    F[0] = -V * dpdx;
    F[1] = 0.0;
    F[2] = -V * dpdz;
}

static void testFroudeKrylov(fc_TestCounts *c)
{
    /* 1 m cube, centre 10 m down, in a deep-water wave of 100 m and 1 m:
     * small against the wave, so F = -V grad p at its centre */
    const double lambda = 100, H = 1, depth = 10, V = 1.0;
    Soup s = {0};
    box(&s, (double[3]){-0.5, -0.5, -0.5}, (double[3]){0.5, 0.5, 0.5}, 4);
    fc_Hull *h = geometry(&s, (double[3]){0, 0, 0});
    fc_Waves w;
    CHECK_TRUE(c, fc_WavesInit(&w, H, lambda, 0.0, PI / 2, 0.0, G), "wave");
    const double a = H / 2, k = 2 * PI / lambda, om = sqrt(G * k);
    fc_Pose pose = {{0, 0, -depth}, fc_RotationEB(0, 0, 0)};
    const double phases[4] = {PI / 2, 0.0, 1.0, -2.0};
    for (int i = 0; i < 4; i++) {
        double t = (PI / 2 - phases[i]) / om; /* the phase at x = 0 */
        fc_HydroResult r = pressure(h, &pose, &w, t);
        double F[3];
        predictedForce(a, k, om, -depth, phases[i], V, F);
        double scale = RHO * V * a * om * om * exp(-k * depth); /* rho V |du/dt| */
        printf("Froude-Krylov on a submerged cube, phase %5.2f: (%.5g, %.3g, %.5g) N, predicted (%.5g, 0, %.5g) N\n",
               phases[i], r.froudeKrylov.f[0], r.froudeKrylov.f[1], r.froudeKrylov.f[2], F[0], F[2]);
        CHECK_NEAR(c, r.froudeKrylov.f[0] / scale, F[0] / scale, 2e-3, "FK surge force = -V dp/dx");
        CHECK_NEAR(c, r.froudeKrylov.f[1] / scale, 0.0, 1e-9, "no sway force in a head wave");
        CHECK_NEAR(c, r.froudeKrylov.f[2] / scale, F[2] / scale, 2e-3, "FK heave force = -V dp/dz");
        CHECK_NEAR(c, r.hydrostatic.f[2] / (RHO * G * V), 1.0, 1e-12, "buoyancy unchanged by the wave");
    }
    fc_HullDestroy(h);
}

/* ------------------------------------------ facet by facet, for reference */

typedef struct {
    double F[6], Q[6], wetted, shell[FC_MAX_SHELLS];
} RefSums;

/* the midpoint-of-edges rule on the wet sub-triangle (a, b, c), earth
 * elevation za.. and wave pressure qa.. at its corners */
static void refTriangle(const double *a, const double *b, const double *c, const double z[3], const double q[3],
                        const double n[3], int shell, double rho, RefSums *r)
{
    double ab[3], ac[3], x[3];
    for (int i = 0; i < 3; i++) ab[i] = b[i] - a[i], ac[i] = c[i] - a[i];
    fc_Cross(ab, ac, x);
    const double A = 0.5 * sqrt(fc_Dot(x, x));
    r->wetted += A;
    r->shell[shell] += A;
    const double *pt[3][2] = {{a, b}, {b, c}, {c, a}};
    for (int e = 0; e < 3; e++) {
        const int i = e, j = (e + 1) % 3;
        double m[3], dF[3], dM[3];
        for (int k = 0; k < 3; k++) m[k] = 0.5 * (pt[e][0][k] + pt[e][1][k]);
        const double ph = -rho * G * 0.5 * (z[i] + z[j]), pq = 0.5 * (q[i] + q[j]);
        for (int k = 0; k < 3; k++) dF[k] = -ph * A / 3 * n[k];
        fc_Cross(m, dF, dM);
        for (int k = 0; k < 3; k++) r->F[k] += dF[k], r->F[3 + k] += dM[k];
        for (int k = 0; k < 3; k++) dF[k] = -pq * A / 3 * n[k];
        fc_Cross(m, dF, dM);
        for (int k = 0; k < 3; k++) r->Q[k] += dF[k], r->Q[3 + k] += dM[k];
    }
}

/* Every facet clipped where the depth below the wave (scalar waves.c
 * functions at its vertices, linear along the edges) changes sign. */
static RefSums reference(const fc_Hull *h, const fc_Pose *pose, const fc_Waves *w, double t)
{
    RefSums r;
    memset(&r, 0, sizeof r);
    const fc_Mesh *m = &h->mesh;
    for (int f = 0; f < m->ntri; f++) {
        double v[3][3], z[3], q[3], s[3], n[3], ab[3], ac[3], x[3];
        for (int c = 0; c < 3; c++) {
            double e[3], eta = 0, p = 0;
            memcpy(v[c], m->vert[m->tri[f][c]], sizeof v[c]);
            fc_MatVec(&pose->R, v[c], e);
            for (int i = 0; i < 3; i++) e[i] += pose->X[i];
            if (w->active) fc_WaveSurfaceAndPressure(w, RHO, e[0], e[1], e[2], t, &eta, &p);
            z[c] = e[2], q[c] = p, s[c] = e[2] - eta;
        }
        for (int i = 0; i < 3; i++) ab[i] = v[1][i] - v[0][i], ac[i] = v[2][i] - v[0][i];
        fc_Cross(ab, ac, x);
        for (int i = 0; i < 3; i++) n[i] = x[i] / sqrt(fc_Dot(x, x));
        const int wet = (s[0] < 0) + (s[1] < 0) + (s[2] < 0), sh = m->shell[f];
        if (wet == 0) continue;
        if (wet == 3) {
            refTriangle(v[0], v[1], v[2], z, q, n, sh, RHO, &r);
            continue;
        }
        int a = 0;
        for (int i = 0; i < 3; i++)
            if ((s[i] < 0) == (wet == 1)) a = i;
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        const double cb = s[a] / (s[a] - s[b]), cc = s[a] / (s[a] - s[c]);
        double pb[3], pc[3];
        for (int i = 0; i < 3; i++) pb[i] = v[a][i] + cb * (v[b][i] - v[a][i]), pc[i] = v[a][i] + cc * (v[c][i] - v[a][i]);
        const double zb = z[a] + cb * (z[b] - z[a]), zc = z[a] + cc * (z[c] - z[a]);
        const double qb = q[a] + cb * (q[b] - q[a]), qc = q[a] + cc * (q[c] - q[a]);
        if (wet == 1) {
            refTriangle(v[a], pb, pc, (double[3]){z[a], zb, zc}, (double[3]){q[a], qb, qc}, n, sh, RHO, &r);
        } else {
            refTriangle(pb, v[b], v[c], (double[3]){zb, z[b], z[c]}, (double[3]){qb, q[b], q[c]}, n, sh, RHO, &r);
            refTriangle(pb, v[c], pc, (double[3]){zb, z[c], zc}, (double[3]){qb, q[c], qc}, n, sh, RHO, &r);
        }
    }
    return r;
}

/* The hierarchy with its closed forms, the wave bounds and the kernels
 * against every facet clipped by itself, over poses from afloat to awash,
 * in calm water, the paper's wave, a steep short one across the hulls and
 * a wave in shallow water; and the two builds of the kernels bit for bit. */
static void testAgainstFacetByFacet(fc_TestCounts *c)
{
    fc_Config cfg;
    fc_Hull *h = defaultHull(c, &cfg);
    if (!h) return;
    fc_Waves w[5];
    char err[256];
    w[0] = (fc_Waves){0};
    CHECK_TRUE(c, fc_WavesInit(&w[1], 0.538, 13.45, 0.785398, 0.3, 0.0, G), "paper's wave");
    CHECK_TRUE(c, fc_WavesInit(&w[2], 0.4, 4.0, 1.7, -1.0, 0.0, G), "steep short wave");
    CHECK_TRUE(c, fc_WavesInit(&w[3], 0.3, 20.0, -2.5, 2.0, 3.0, G), "shallow-water wave");
    CHECK_TRUE(c, fc_WavesIrregular(&w[4], 0.6, 3.5, 3.3, 30, 7, 0.6, 0.0, G, err, sizeof err), "JONSWAP sea: %s", err);
    const char *name[5] = {"calm", "paper's wave", "short steep wave", "shallow water", "JONSWAP sea"};
    fc_HydroWorkspace *ws = fc_HydroWorkspaceCreate(h), *ws2 = fc_HydroWorkspaceCreate(h);
    const double scale = RHO * G * h->volume, mscale = scale * 13.45;
    unsigned seed = 12345;
    for (int k = 0; k < 5; k++) {
        double worst = 0.0, worstArea = 0.0;
        int identical = 1;
        for (int i = 0; i < 200; i++) {
            double u[6];
            for (int j = 0; j < 6; j++) u[j] = ((seed = seed * 1103515245u + 12345u) >> 8) / 16777216.0 - 0.5;
            const double big = i % 4 == 0 ? 10.0 : 1.0; /* a quarter of the poses far from afloat */
            fc_Pose pose = {{400.0 * u[0], 300.0 * u[1], h->zEq + 0.2 * big * u[2]},
                            fc_RotationEB(0.1 * big * u[3], h->pitchEq + 0.05 * big * u[4], 6.3 * u[5])};
            const double t = 37.0 * (u[0] + u[5] + 1.0);
            fc_HydroResult r;
            fc_HydrostaticsNonlinear(h, &pose, &w[k], RHO, G, t, true, ws, &r);
            RefSums ref = reference(h, &pose, &w[k], t);
            for (int j = 0; j < 6; j++) {
                const double sc = j < 3 ? scale : mscale;
                worst = fmax(worst, fabs(r.hydrostatic.f[j] - ref.F[j]) / sc);
                worst = fmax(worst, fabs(r.froudeKrylov.f[j] - ref.Q[j]) / sc);
            }
            worstArea = fmax(worstArea, fabs(r.wetted - ref.wetted) / h->wettedRest);
            for (int s = 0; s < h->mesh.nshell; s++)
                worstArea = fmax(worstArea, fabs(r.wettedShell[s] - ref.shell[s]) / h->wettedRest);
            if (fc_HydroKernelFor() == FC_KERNEL_AVX2) {
                fc_HydroResult r2;
                fc_HydrostaticsKernel(FC_KERNEL_BASELINE, h, &pose, &w[k], RHO, G, t, true, ws2, &r2);
                identical &= memcmp(&r, &r2, sizeof r) == 0;
            }
        }
        printf("%-16s: pruned and vectorised against facet by facet, 200 poses: wrench %.2e, wetted surface %.2e "
               "(relative)\n",
               name[k], worst, worstArea);
        CHECK_TRUE(c, worst < 1e-12, "%s: the wrenches agree with the facet-by-facet integration (%.3g)", name[k], worst);
        CHECK_TRUE(c, worstArea < 1e-12, "%s: the wetted surfaces agree (%.3g)", name[k], worstArea);
        if (fc_HydroKernelFor() == FC_KERNEL_AVX2)
            CHECK_TRUE(c, identical, "%s: the AVX2 and baseline kernels agree bit for bit", name[k]);
    }
    if (fc_HydroKernelFor() != FC_KERNEL_AVX2) printf("(no AVX2 here: the baseline kernels alone)\n");
    fc_HydroWorkspaceDestroy(ws2);
    fc_HydroWorkspaceDestroy(ws);
    fc_HullDestroy(h);
}

int main(void)
{
    fc_TestCounts c = {0};
    testBox(&c);
    testSphere(&c);
    testClipping(&c);
    testYacht(&c);
    testFroudeKrylov(&c);
    testAgainstFacetByFacet(&c);
    return fc_TestFinish(&c);
}
