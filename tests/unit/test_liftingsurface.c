/* The lifting-surface strip model against its formulas (docs/data.md#lifting-surfaces, docs/model.md#lifting-surfaces
 * 3.5): lift slope by Prandtl and Helmbold, the stall, the drag polar, the
 * free-surface factor's limits and continuity, and one rudder blade in a
 * uniform flow against a hand calculation of the lift's direction and size. */
#include "check.h"
#include "liftingsurface.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

int main(void)
{
    fc_TestCounts c = {0};
    const fc_Section thin = {2 * PI, 15 * DEG, 0.0065, 0.9};
    /* docs/data.md#lifting-surfaces: L-foil tip AR 8 -> 5.03 /rad, V-foil AR 6.5 -> 4.80 /rad (Prandtl) */
    CHECK_NEAR(&c, fc_LiftSlope(&thin, 8.0), 2 * PI * 8 / 10, 1e-12, "Prandtl 2 pi AR / (AR + 2), AR 8");
    CHECK_NEAR(&c, fc_LiftSlope(&thin, 8.0), 5.03, 0.005, "5.03 per rad at AR 8");
    CHECK_NEAR(&c, fc_LiftSlope(&thin, 6.5), 4.80, 0.005, "4.80 per rad at AR 6.5");
    /* Helmbold below AR 4: pi AR / (1 + sqrt(1 + (AR/2)^2)) */
    CHECK_NEAR(&c, fc_LiftSlope(&thin, 2.0), PI * 2 / (1 + sqrt(2.0)), 1e-12, "Helmbold at AR 2");
    CHECK_NEAR(&c, fc_LiftSlope(&thin, 0.01) / (PI * 0.01 / 2), 1.0, 1e-4, "slender-wing limit pi AR / 2");

    /* attached: C_L = a alpha, C_D = C_D0 + C_L^2 / (pi e AR) */
    const fc_Section naca = {0.108 / DEG, 15 * DEG, 0.0065, 0.9};
    const double AR = 1.2 / 0.22, a = fc_LiftSlope(&naca, AR);
    for (double al = -8 * DEG; al <= 8.01 * DEG; al += 2 * DEG) {
        double cl = fc_LiftCoefficient(&naca, AR, al);
        CHECK_NEAR(&c, cl, a * al, 1e-4 * (1 + fabs(a * al)), "C_L = a alpha below the stall");
        CHECK_NEAR(&c, fc_DragCoefficient(&naca, AR, al), 0.0065 + cl * cl / (PI * 0.9 * AR), 1e-4,
                   "drag polar below the stall");
    }
    CHECK_NEAR(&c, fc_DragCoefficient(&naca, AR, 0.0), 0.0065, 1e-9, "C_D0 at zero lift (NACA 0012, Re 1e6)");
    /* the stall: C_L peaks near the stall angle, odd in alpha, flat plate far beyond */
    double best = 0, bestAlpha = 0;
    for (double al = 0; al < 40 * DEG; al += 0.05 * DEG) {
        double cl = fc_LiftCoefficient(&naca, AR, al);
        if (cl > best) best = cl, bestAlpha = al;
    }
    printf("C_L max %.3f at %.2f deg (stall angle 15 deg)\n", best, bestAlpha / DEG);
    CHECK_NEAR(&c, bestAlpha / DEG, 15.0, 2.5, "C_L peaks at the stall angle");
    CHECK_TRUE(&c, fc_LiftCoefficient(&naca, AR, 20 * DEG) < 0.8 * best, "lift falls after the stall");
    CHECK_NEAR(&c, fc_LiftCoefficient(&naca, AR, -12 * DEG), -fc_LiftCoefficient(&naca, AR, 12 * DEG), 1e-15,
               "C_L odd");
    /* deep in the stall a plate's force is the pressure's, normal to it: lift and
     * drag (less the skin friction C_D0) in the ratio cos alpha : sin alpha */
    const double deep[3] = {30 * DEG, 45 * DEG, 60 * DEG};
    for (int i = 0; i < 3; i++) {
        double cl = fc_LiftCoefficient(&naca, AR, deep[i]), cdp = fc_DragCoefficient(&naca, AR, deep[i]) - 0.0065;
        CHECK_NEAR(&c, atan2(cdp, cl), deep[i], 1e-6, "stalled: the force normal to the chord");
    }
    CHECK_NEAR(&c, fc_DragCoefficient(&naca, AR, 90 * DEG), 0.0065 + 2.0, 1e-6, "flat plate C_D 2 at 90 deg");

    /* free surface (H 27-28): f_inf = (1 + 16 r^2) / (2 + 16 r^2), r = h/c */
    const double g = 9.81, ch = 0.2;
    CHECK_NEAR(&c, fc_FreeSurfaceFactor(100.0, ch, 5.0, g), 1.0, 1e-5, "deep down the factor is 1");
    CHECK_NEAR(&c, fc_FreeSurfaceFactor(1e-6, ch, 1e6, g), 0.5, 1e-6, "at the surface, high Froude: 0.5");
    const double r[4] = {0.25, 0.5, 1.0, 2.0}, fInf[4] = {0.67, 0.83, 0.94, 0.985};
    for (int i = 0; i < 4; i++)
        CHECK_NEAR(&c, fc_FreeSurfaceFactor(r[i] * ch, ch, 1e4, g), fInf[i], 0.005, "the f_inf table");
    /* low Froude: f_0 = 1 + 1 / (16 r^2), capped at 2 */
    CHECK_NEAR(&c, fc_FreeSurfaceFactor(0.5 * ch, ch, 1e-9, g), 1.25, 1e-9, "f_0 at h/c = 0.5");
    CHECK_NEAR(&c, fc_FreeSurfaceFactor(0.1 * ch, ch, 1e-9, g), 2.0, 1e-12, "f_0 capped at 2");
    /* continuous in the speed: no jump over a fine sweep */
    double worst = 0, prev = fc_FreeSurfaceFactor(0.3 * ch, ch, 0.0, g);
    for (double U = 0.01; U < 30; U += 0.01) {
        double f = fc_FreeSurfaceFactor(0.3 * ch, ch, U, g);
        worst = fmax(worst, fabs(f - prev));
        prev = f;
    }
    CHECK_TRUE(&c, worst < 2e-3, "continuous blend in Fn_h (largest step %g over dU 0.01)", worst);
    /* the blend by hand at h/c = 0.3 (16 r^2 = 1.44): f_inf = 2.44 / 3.44 =
     * 0.709302, f_0 = 1 + 1 / 1.44 = 1.694444; x = Fn_h sqrt(0.3) / 10, s =
     * x^2 (3 - 2x): x 0.25 -> s 0.15625, f 1.540516; x 0.5 -> f = (f_0 + f_inf)
     * / 2 = 1.201873; x 1 -> f_inf, reached at Fn_h = 10 / sqrt(0.3) = 18.2574 */
    {
        const double hb = 0.3 * ch, xs[3] = {0.25, 0.5, 1.0}, want[3] = {1.540516, 1.201873, 0.709302};
        for (int i = 0; i < 3; i++) {
            const double U = xs[i] * 10.0 / sqrt(0.3) * sqrt(g * hb);
            CHECK_NEAR(&c, fc_FreeSurfaceFactor(hb, ch, U, g), want[i], 1e-6,
                       "the blend f_0 + (f_inf - f_0) s(x) at x = Fn_h sqrt(h/c) / 10 (hand, h/c 0.3)");
        }
    }

    /* one rudder blade: span and turning axis down, chord forward, at G's
     * G 10 m under a calm surface, the root 5 m below G; the boat sails at u = 5 m/s with
     * delta = 5 deg (trailing edge to port). By hand: alpha = 5 deg, lift
     * 1/2 rho U^2 A a alpha to starboard (-y), drag 1/2 rho U^2 A C_D aft. */
    fc_Surface blade = {{0, 0, -5}, {0, 0, -1}, {0, 0, -1}, {1, 0, 0}, 1.2, 0.22, 8, naca};
    double eta[6] = {0, 0, -10, 0, 0, 0}, nu[6] = {5, 0, 0, 0, 0, 0};
    fc_Kinematics k = {eta, nu, fc_RotationEB(0, 0, 0), 0};
    fc_Waves calm = {0};
    fc_Environment env = {1025, 1.225, 9.81, 0, 1.1892e-6};
    double wet;
    fc_Wrench w = fc_SurfaceWrench(&blade, 5 * DEG, &k, &calm, &env, &wet);
    double q = 0.5 * 1025 * 25 * 1.2 * 0.22;
    double L = q * fc_LiftCoefficient(&naca, AR, 5 * DEG), D = q * fc_DragCoefficient(&naca, AR, 5 * DEG);
    printf("rudder blade at 5 deg, 5 m/s: Y %.2f N (hand -%.2f), X %.2f N (hand -%.2f)\n", w.f[1], L, w.f[0], D);
    /* 15 m down the free-surface factor is 1 to 1e-5 */
    CHECK_NEAR(&c, w.f[1], -L, 1e-4 * L, "lift to starboard: -1/2 rho U^2 A C_L");
    CHECK_NEAR(&c, w.f[0], -D, 1e-6 * D, "drag aft");
    CHECK_NEAR(&c, w.f[2], 0.0, 1e-9, "no vertical force from a vertical blade");
    CHECK_NEAR(&c, wet, 1.0, 0.0, "fully wet");
    /* a blade lifted out of the water feels nothing */
    eta[2] = 10.0;
    w = fc_SurfaceWrench(&blade, 5 * DEG, &k, &calm, &env, &wet);
    CHECK_NEAR(&c, w.f[1], 0.0, 0.0, "dry blade");
    CHECK_NEAR(&c, wet, 0.0, 0.0, "dry");
    /* half immersed: the wet fraction of the strips */
    eta[2] = 5.0 + 0.6;
    w = fc_SurfaceWrench(&blade, 5 * DEG, &k, &calm, &env, &wet);
    CHECK_NEAR(&c, wet, 0.5, 1e-12, "half wet");
    return fc_TestFinish(&c);
}
