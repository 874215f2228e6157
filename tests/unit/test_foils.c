/* The foils as strips of the lifting-surface model (docs/model.md#lifting-surfaces): one
 * strip of each kind in a uniform flow, deep under the surface, against a
 * hand calculation of its lift's direction and size: the L-foil tip and the
 * T-foil lift upwards with a positive angle, the V-foils up and inboard, the
 * L-foil shaft gives a side force against drift like a daggerboard. */
#include "check.h"
#include "fc_internal.h"
#include "liftingsurface.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static fc_Config cfg;

static fc_Model *build(int foils)
{
    fc_ModelDef d = fc_DefaultModelDef();
    d.foils = foils;
    d.hydrostatics = FC_HYDROSTATICS_LINEAR;
    cfg.linear = (fc_LinearHydrostatics){1e5, 1e6, 1e6, 0, 0};
    cfg.wettedSurfaceRest = 20;
    fc_Inputs in = fc_DefaultInputs();
    char err[512];
    fc_Model *m = fc_ModelCreate(&cfg, NULL, &d, &in, 0, err, sizeof err);
    if (!m) {
        fprintf(stderr, "%s\n", err);
        exit(2);
    }
    return m;
}

/* one surface in a uniform flow from ahead at 10 m/s, G 20 m down */
static fc_Wrench flow(const fc_Surface *s, double angle, double v)
{
    double eta[6] = {0, 0, -20, 0, 0, 0}, nu[6] = {10, v, 0, 0, 0, 0};
    fc_Kinematics k = {eta, nu, fc_RotationEB(0, 0, 0), 0};
    fc_Waves calm = {0};
    fc_Environment env = {1025, 1.225, 9.81, 0, 1.1892e-6};
    return fc_SurfaceWrench(s, angle, &k, &calm, &env, NULL);
}

int main(void)
{
    fc_TestCounts c = {0};
    char err[512];
    if (fc_ConfigLoad(FC_TEST_CONFIG, &cfg, err, sizeof err) != FC_OK) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    const fc_FoilConfig *f = &cfg.foil;
    const double q = 0.5 * 1025 * 100; /* [Pa] */

    fc_Model *mL = build(FC_FOILS_L);
    int n;
    const fc_Surface *L = fc_ModelSurfaces(mL, 2, &n);
    CHECK_TRUE(&c, n == 4, "L-foils: a shaft and a tip per hull (%d surfaces)", n);
    for (int j = 0; j < 2; j++) {
        /* tip at 5 deg: lift q A C_L(5 deg) straight up, on both hulls */
        const fc_Surface *tip = &L[2 * j + 1];
        double A = f->tipSpan * f->tipChord, AR = f->tipSpan / f->tipChord;
        fc_Wrench w = flow(tip, 5 * DEG, 0.0);
        double lift = q * A * fc_LiftCoefficient(&f->section, AR, 5 * DEG);
        printf("L tip %d at 5 deg: Z %.1f N (hand %.1f), Y %.2g N\n", j, w.f[2], lift, w.f[1]);
        CHECK_NEAR(&c, w.f[2], lift, 1e-4 * lift, "L tip lift up = q A C_L");
        CHECK_NEAR(&c, w.f[1], 0.0, 1e-6 * lift, "L tip: no side force");
        /* shaft: drift to port (v > 0) -> side force to starboard; none without drift */
        const fc_Surface *shaft = &L[2 * j];
        CHECK_NEAR(&c, flow(shaft, 0.0, 0.0).f[1], 0.0, 1e-9, "shaft: no side force without drift");
        fc_Wrench ws = flow(shaft, 0.0, 0.5);
        double beta = atan2(0.5, 10.0), U2 = 100.25;
        double side = 0.5 * 1025 * U2 * f->shaftLength * f->shaftChord *
                      fc_LiftCoefficient(&f->section, f->shaftLength / f->shaftChord, beta);
        /* the lift is normal to the flow, so its y component is side cos(beta) */
        CHECK_TRUE(&c, ws.f[1] < 0.0, "shaft: side force against the drift");
        CHECK_NEAR(&c, -ws.f[1] / (side * cos(beta)), 1.0, 0.02, "shaft side force = q A C_L(beta) (drag aside)");
        /* with the drag: the strip moves along d = (cos beta, sin beta) through
         * the water at U^2 = 10^2 + 0.5^2; lift L = q A C_L(beta) normal to d
         * towards starboard, (sin beta, -cos beta), drag D = q A C_D(beta)
         * along -d, q = 1/2 rho U^2 (the relative flow, not the surge alone);
         * 20 m down the free-surface factor on the lift is 1 to 1e-5 */
        double Ls = side, Ds = 0.5 * 1025 * U2 * f->shaftLength * f->shaftChord *
                               fc_DragCoefficient(&f->section, f->shaftLength / f->shaftChord, beta);
        CHECK_NEAR(&c, ws.f[1], -Ls * cos(beta) - Ds * sin(beta), 1e-4 * Ls,
                   "shaft in drift: Y = -(L cos beta + D sin beta), q of the relative flow");
        CHECK_NEAR(&c, ws.f[0], Ls * sin(beta) - Ds * cos(beta), 1e-4 * Ls,
                   "shaft in drift: X = L sin beta - D cos beta");
        CHECK_NEAR(&c, ws.f[2], 0.0, 1e-9, "shaft: no vertical force");
    }
    const fc_Surface *T = fc_ModelSurfaces(mL, 1, &n);
    CHECK_TRUE(&c, n == 2, "T-foils on both rudders");
    {
        double A = f->tfoilSpan * f->tfoilChord, AR = f->tfoilSpan / f->tfoilChord;
        fc_Wrench w = flow(&T[0], 2 * DEG, 0.0);
        double lift = q * A * fc_LiftCoefficient(&f->section, AR, 2 * DEG);
        CHECK_NEAR(&c, w.f[2], lift, 1e-4 * lift, "T-foil at 2 deg: lift up = q A C_L");
        CHECK_TRUE(&c, w.f[4] > 0.0, "T-foil lift at the stern: bow-down pitch moment (M > 0)");
    }
    fc_ModelDestroy(mL);

    fc_Model *mV = build(FC_FOILS_V);
    const fc_Surface *V = fc_ModelSurfaces(mV, 2, &n);
    CHECK_TRUE(&c, n == 2, "V-foils: one per hull");
    for (int j = 0; j < 2; j++) {
        double A = f->vSpan * f->vChord, AR = f->vSpan / f->vChord;
        fc_Wrench w = flow(&V[j], 5 * DEG, 0.0);
        double lift = q * A * fc_LiftCoefficient(&f->section, AR, 5 * DEG);
        double inboard = j ? -1.0 : 1.0; /* port foil lifts towards -y */
        printf("V %d at 5 deg: Y %.1f Z %.1f N (hand |L| %.1f)\n", j, w.f[1], w.f[2], lift);
        CHECK_NEAR(&c, hypot(w.f[1], w.f[2]), lift, 1e-4 * lift, "V lift = q A C_L");
        CHECK_NEAR(&c, w.f[2], lift * cos(f->vDihedral), 1e-4 * lift, "V lift tilted by the dihedral: up");
        CHECK_NEAR(&c, w.f[1], inboard * lift * sin(f->vDihedral), 1e-4 * lift, "V lift: inboard");
    }
    {
        /* the rake turns the whole V about the body's y axis (model.c): of a
         * rotation theta about y, the part along the span (theta cos(dihedral))
         * turns the section, the rest sweeps the foil; so the lift per rake is
         * cos(dihedral) of the lift per angle of the section about its span,
         * to first order. Central differences at +-0.5 deg about the
         * incidence, flow 10 m/s from ahead. */
        const double pitchAxis[3] = {0, -1, 0}, h = 0.5 * DEG;
        fc_Surface up = fc_SurfaceTurned(&V[1], pitchAxis, h), down = fc_SurfaceTurned(&V[1], pitchAxis, -h);
        double dLy = hypot(flow(&up, f->incidence, 0).f[1], flow(&up, f->incidence, 0).f[2]) -
                     hypot(flow(&down, f->incidence, 0).f[1], flow(&down, f->incidence, 0).f[2]);
        double dLs = hypot(flow(&V[1], f->incidence + h, 0).f[1], flow(&V[1], f->incidence + h, 0).f[2]) -
                     hypot(flow(&V[1], f->incidence - h, 0).f[1], flow(&V[1], f->incidence - h, 0).f[2]);
        printf("V rake at 10 m/s, per deg: lift %.1f N about y, %.1f N about the span (ratio %.4f, cos 45 deg "
               "%.4f); vertical lift %.1f against %.1f N\n",
               dLy / (2 * h / DEG), dLs / (2 * h / DEG), dLy / dLs, cos(f->vDihedral),
               (flow(&up, f->incidence, 0).f[2] - flow(&down, f->incidence, 0).f[2]) / (2 * h / DEG),
               (flow(&V[1], f->incidence + h, 0).f[2] - flow(&V[1], f->incidence - h, 0).f[2]) / (2 * h / DEG));
        CHECK_NEAR(&c, dLy / dLs, cos(f->vDihedral), 2e-3, "V rake about y: cos(dihedral) of the section's lift slope");
        /* the span (0, -cos G, -sin G) of the port V turned by h about -y: its
         * lower end forward by sin G sin h, its y untouched */
        CHECK_NEAR(&c, up.span[0], sin(f->vDihedral) * sin(h), 1e-15,
                   "V rake about y: a positive rake swings the foil's lower end forward");
        CHECK_NEAR(&c, up.span[1], V[1].span[1], 1e-15, "V rake about y: the span's y unchanged");
    }
    fc_ModelDestroy(mV);
    return fc_TestFinish(&c);
}
