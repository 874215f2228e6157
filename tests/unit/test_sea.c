/* Irregular seas (waves.h, docs/model.md#irregular-seas) against what is
 * known independently: the Pierson-Moskowitz spectrum's moments in closed
 * form (m_n = (5/16) Hs^2 omega_p^4 (1/4) (5/4 omega_p^4)^((n-4)/4)
 * Gamma((4-n)/4), so m0 = Hs^2 / 16), the JONSWAP normalisation of DNV-RP-
 * C205 (m0 = Hs^2 / 16 to 1-2 %), a long record's significant height
 * 4 sqrt(m0), one component against the regular linear wave (elevation,
 * kinematics, and the hull's Froude-Krylov force through the kernels' other
 * path), the elevation bounds, and the seed: the same sea bit for bit, another
 * seed another sea. */
#include <stdint.h>

#include "check.h"
#include "hull.h"
#include "waves.h"

#define PI 3.14159265358979323846
#define G 9.81
#define RHO 1025.0

/* int_0^inf omega^n S(omega) d omega by the midpoint rule on a fine grid
 * (the spectrum vanishes faster than any power below omega_p / 4) */
static double moment(double hs, double tp, double gamma, int n)
{
    const double wp = 2 * PI / tp, lo = 0.2 * wp, hi = 200.0 * wp;
    const int steps = 2000000;
    const double h = (hi - lo) / steps;
    double s = 0.0;
    for (int i = 0; i < steps; i++) {
        const double w = lo + (i + 0.5) * h;
        s += pow(w, n) * fc_Jonswap(w, hs, tp, gamma);
    }
    return s * h;
}

static double discreteMoment(const fc_Waves *w, int n)
{
    double s = 0.0;
    for (int j = 0; j < w->ncomp; j++) s += 0.5 * w->ca[j] * w->ca[j] * pow(w->com[j], n);
    return s;
}

int main(void)
{
    fc_TestCounts c = {0};
    char err[512];
    const double hs = 0.6, tp = 3.5, wp = 2 * PI / tp;

    /* Pierson-Moskowitz (gamma = 1): the formula's moments in closed form */
    const double pmScale = 0.3125 * hs * hs * wp * wp * wp * wp * 0.25;
    const double m0pm = pmScale * pow(1.25 * pow(wp, 4), -1.0) * tgamma(1.0),
                 m1pm = pmScale * pow(1.25 * pow(wp, 4), -0.75) * tgamma(0.75);
    CHECK_NEAR(&c, m0pm, hs * hs / 16, 1e-15, "PM: m0 = Hs^2 / 16 in closed form");
    CHECK_NEAR(&c, moment(hs, tp, 1.0, 0) / m0pm, 1.0, 1e-6, "PM spectrum: m0 of the formula");
    CHECK_NEAR(&c, moment(hs, tp, 1.0, 1) / m1pm, 1.0, 1e-6, "PM spectrum: m1 of the formula");
    /* JONSWAP: DNV's normalisation A = 1 - 0.287 ln gamma keeps m0 near Hs^2 / 16 */
    const double gammas[3] = {1.0, 3.3, 7.0};
    for (int i = 0; i < 3; i++) {
        const double m0 = moment(hs, tp, gammas[i], 0);
        printf("JONSWAP gamma %.1f: m0 = %.6g m^2 against Hs^2/16 = %.6g\n", gammas[i], m0, hs * hs / 16);
        CHECK_NEAR(&c, m0 / (hs * hs / 16), 1.0, 0.02, "JONSWAP: m0 = Hs^2 / 16 to 1-2 % (DNV's approximate A)");
    }

    /* the discretised spectrum against the formula's moments */
    fc_Waves w, w2, w3;
    const int ns[3] = {30, 100, 256};
    for (int i = 0; i < 3; i++) {
        CHECK_TRUE(&c, fc_WavesIrregular(&w, hs, tp, 3.3, ns[i], 7, 0.3, 0.0, G, err, sizeof err), "sea: %s", err);
        const double m0 = moment(hs, tp, 3.3, 0), m1 = moment(hs, tp, 3.3, 1);
        const double d0 = discreteMoment(&w, 0), d1 = discreteMoment(&w, 1);
        printf("%3d components: m0 %.6g (formula %.6g), T1 = 2 pi m0 / m1 %.5g s (formula %.5g s)\n", ns[i], d0, m0,
               2 * PI * d0 / d1, 2 * PI * m0 / m1);
        CHECK_NEAR(&c, d0 / m0, 1.0, 0.02, "discretised m0 against the formula's (the tail above 3 omega_p left out)");
        CHECK_NEAR(&c, (d0 / d1) / (m0 / m1), 1.0, 0.04, "discretised mean period T1 against the formula's");
        for (int j = 0; j < w.ncomp; j++)
            CHECK_NEAR(&c, w.com[j] * w.com[j], G * (w.k0 + j * w.dk), 1e-9 * G * w.k0, "deep-water dispersion");
    }

    /* a long record at a point: Hs = 4 sqrt(m0) */
    CHECK_TRUE(&c, fc_WavesIrregular(&w, hs, tp, 3.3, 30, 11, 0.3, 0.0, G, err, sizeof err), "sea: %s", err);
    double s1 = 0, s2 = 0;
    const int n = 3 * 3600 * 10;
    for (int i = 0; i < n; i++) {
        const double e = fc_WaveElevation(&w, 3.0, -2.0, 0.1 * i);
        s1 += e, s2 += e * e;
    }
    const double var = s2 / n - (s1 / n) * (s1 / n);
    printf("3 h record: 4 std(eta) = %.4f m, 4 sqrt(m0) = %.4f m, Hs = %.2f m\n", 4 * sqrt(var),
           4 * sqrt(discreteMoment(&w, 0)), hs);
    CHECK_NEAR(&c, sqrt(var / discreteMoment(&w, 0)), 1.0, 0.02, "a long record's 4 std(eta) = 4 sqrt(m0)");
    CHECK_NEAR(&c, 4 * sqrt(var) / hs, 1.0, 0.04, "a long record's significant height = Hs within a few %");

    /* the seed: the same sea bit for bit, another seed another sea */
    CHECK_TRUE(&c, fc_WavesIrregular(&w2, hs, tp, 3.3, 30, 11, 0.3, 0.0, G, err, sizeof err), "sea: %s", err);
    CHECK_TRUE(&c, memcmp(&w, &w2, sizeof w) == 0, "the same seed, the same sea bit for bit");
    CHECK_TRUE(&c, fc_WavesIrregular(&w3, hs, tp, 3.3, 30, 12, 0.3, 0.0, G, err, sizeof err), "sea: %s", err);
    int same = 0;
    for (int j = 0; j < 30; j++) same += w3.cph[j] == w.cph[j];
    CHECK_TRUE(&c, same == 0, "another seed, other phases (%d equal)", same);
    CHECK_TRUE(&c, fc_WaveElevation(&w3, 3.0, -2.0, 50.0) != fc_WaveElevation(&w, 3.0, -2.0, 50.0), "another sea");

    /* one component against the regular wave without its second-order terms */
    fc_Waves reg, one = {0};
    CHECK_TRUE(&c, fc_WavesInit(&reg, 0.4, 13.45, 0.785398, 0.7, 0.0, G), "regular wave");
    reg.eta2 = 0.0; /* the linear wave (deep water: no second-order potential) */
    reg.etaMax = reg.a, reg.etaMin = -reg.a, reg.curvature = reg.a * reg.k * reg.k;
    one.active = one.deep = true;
    one.ncomp = 1, one.g = G, one.k0 = reg.k, one.dk = 0.3;
    one.cosMu = reg.cosMu, one.sinMu = reg.sinMu;
    one.ca[0] = reg.a, one.com[0] = reg.omega, one.cph[0] = reg.phase;
    one.etaMax = reg.a, one.etaMin = -reg.a, one.curvature = reg.a * reg.k * reg.k;
    one.nlow = 1, one.curvLow = one.curvature, one.ampHigh = 0.0;
    double worst = 0;
    for (int i = 0; i < 100; i++) {
        const double x = 0.7 * i - 30, y = 0.3 * i, z = -0.01 * i, t = 0.37 * i;
        double v1[3], v2[3];
        fc_WaveVelocity(&reg, x, y, z, t, v1);
        fc_WaveVelocity(&one, x, y, z, t, v2);
        worst = fmax(worst, fabs(fc_WaveElevation(&reg, x, y, t) - fc_WaveElevation(&one, x, y, t)) / reg.a);
        for (int j = 0; j < 3; j++) worst = fmax(worst, fabs(v1[j] - v2[j]) / (reg.a * reg.omega));
        worst = fmax(worst, fabs(fc_WaveDynamicPressure(&reg, RHO, x, y, z, t) -
                                 fc_WaveDynamicPressure(&one, RHO, x, y, z, t)) / (RHO * G * reg.a));
    }
    CHECK_NEAR(&c, worst, 0.0, 1e-12, "one component: the regular linear wave's elevation, velocity, pressure");
    fc_Config cfg;
    CHECK_TRUE(&c, fc_ConfigLoad(FC_TEST_CONFIG, &cfg, err, sizeof err) == FC_OK, "%s", err);
    fc_Hull *h = fc_HullCreate(&cfg, err, sizeof err);
    CHECK_TRUE(&c, h != NULL, "default hull: %s", err);
    if (h) {
        fc_HydroWorkspace *ws = fc_HydroWorkspaceCreate(h);
        double worstF = 0;
        for (int i = 0; i < 40; i++) {
            fc_Pose pose = {{1.3 * i, -0.4 * i, h->zEq + 0.02 * sin(i)}, fc_RotationEB(0.03 * cos(i), h->pitchEq, 0.2 * i)};
            fc_HydroResult r1, r2;
            fc_HydrostaticsNonlinear(h, &pose, &reg, RHO, G, 0.5 * i, true, ws, &r1);
            fc_HydrostaticsNonlinear(h, &pose, &one, RHO, G, 0.5 * i, true, ws, &r2);
            for (int j = 0; j < 6; j++) {
                const double sc = RHO * G * h->volume * (j < 3 ? 1.0 : 13.45);
                worstF = fmax(worstF, fabs(r1.froudeKrylov.f[j] - r2.froudeKrylov.f[j]) / sc);
                worstF = fmax(worstF, fabs(r1.hydrostatic.f[j] - r2.hydrostatic.f[j]) / sc);
            }
        }
        printf("one component through the hull kernels: wrench within %.2e of the regular wave's\n", worstF);
        CHECK_NEAR(&c, worstF, 0.0, 1e-12, "one component: the hull's wrench of the regular linear wave");
        fc_HydroWorkspaceDestroy(ws);
        fc_HullDestroy(h);
    }

    /* the elevation bounds over boxes hold for the sum of components */
    CHECK_TRUE(&c, fc_WavesIrregular(&w, 1.0, 3.0, 3.3, 60, 3, 1.1, 0.0, G, err, sizeof err), "sea: %s", err);
    unsigned seed = 99;
    int outside = 0;
    for (int i = 0; i < 300; i++) {
        double u[5];
        for (int j = 0; j < 5; j++) u[j] = ((seed = seed * 1103515245u + 12345u) >> 8) / 16777216.0;
        double cx = 100 * u[0] - 50, cy = 100 * u[1] - 50, ex = 2 * u[2], ey = 2 * u[3], t = 100 * u[4], lo, hi;
        fc_WavesElevationBounds(&w, t, 1, &cx, &cy, &ex, &ey, &lo, &hi);
        for (int ix = 0; ix <= 8; ix++)
            for (int iy = 0; iy <= 8; iy++) {
                const double e = fc_WaveElevation(&w, cx + ex * (ix / 4.0 - 1), cy + ey * (iy / 4.0 - 1), t);
                outside += !(e >= lo && e <= hi);
            }
    }
    CHECK_TRUE(&c, outside == 0, "the elevation bounds hold for an irregular sea (%d outside)", outside);

    /* what is refused */
    CHECK_TRUE(&c, !fc_WavesIrregular(&w, hs, tp, 3.3, 30, 1, 0.0, 20.0, G, err, sizeof err),
               "a JONSWAP sea in 20 m of water is refused (deep water only)");
    printf("refused: %s\n", err);
    CHECK_TRUE(&c, !fc_WavesIrregular(&w, hs, tp, 0.5, 30, 1, 0.0, 0.0, G, err, sizeof err), "gamma < 1 refused");
    CHECK_TRUE(&c, !fc_WavesIrregular(&w, hs, tp, 3.3, 0, 1, 0.0, 0.0, G, err, sizeof err), "no components refused");
    CHECK_TRUE(&c, fc_WavesIrregular(&w, 0.0, tp, 3.3, 30, 1, 0.0, 0.0, G, err, sizeof err) && !w.active,
               "Hs = 0 is calm water");
    return fc_TestFinish(&c);
}
