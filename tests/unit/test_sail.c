/* Wind and wing sail (docs/model.md#wind-and-wing-sail, H 33-38): the log law against a hand
 * calculation and its reference height; the apparent wind of a boat at rest
 * is the true wind; head to wind at zero wing angle there is no side force;
 * the force grows as the square of the apparent wind; wind from starboard
 * heels the boat to port; a harsh gust capsizes it into FC_DISCARD. */
#include "check.h"
#include "fc_internal.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

int main(void)
{
    fc_TestCounts c = {0};
    /* U10 = 15.43 m/s (30 kn): K = 1e-4 (7.5 + 0.67 x 15.43) = 1.78381e-3,
     * sqrt K = 0.0422352, z0 = 10 exp(-0.4 / 0.0422352) = 7.704e-4 m (open sea,
     * 1e-4..1e-3), U* = sqrt(K) U10 = 0.651689 m/s; TWS(z) = U* / 0.4 ln(z / z0):
     * TWS(2) = 1.629223 x 7.86172 = 12.808, TWS(20) = 1.629223 x 10.16430 = 16.560 */
    const double U10 = 15.43;
    CHECK_NEAR(&c, fc_TrueWindSpeed(U10, 10.0), U10, 1e-12, "log law: TWS at 10 m is the input");
    CHECK_NEAR(&c, fc_TrueWindSpeed(U10, 2.0), 12.808, 2e-3, "log law at 2 m (hand calculation)");
    CHECK_NEAR(&c, fc_TrueWindSpeed(U10, 20.0), 16.560, 2e-3, "log law at 20 m (hand calculation)");
    CHECK_NEAR(&c, fc_TrueWindSpeed(U10, 1e-5), 0.0, 0.0, "no wind below the roughness length");
    CHECK_NEAR(&c, fc_TrueWindSpeed(0.0, 10.0), 0.0, 0.0, "no wind, no wind");

    fc_Config cfg;
    char err[512];
    if (fc_ConfigLoad(FC_TEST_CONFIG, &cfg, err, sizeof err) != FC_OK) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    const double ce[3] = {1.5, 0.0, 8.1}; /* a centre of effort 10 m up with G 1.9 m up */
    double eta[6] = {0, 0, 1.9, 0, 0, 0}, nu[6] = {0, 0, 0, 0, 0, 0};
    fc_Kinematics k = {eta, nu, fc_RotationEB(0, 0, 0), 0};
    /* at rest the apparent wind is the true wind at the centre of effort */
    fc_ApparentWind aw = fc_ApparentWindAt(ce, &k, U10, 0.5);
    double tws = fc_TrueWindSpeed(U10, 10.0);
    CHECK_NEAR(&c, aw.speed, tws, 1e-12, "at rest: apparent speed = true speed at the CE");
    CHECK_NEAR(&c, aw.angle, 0.5, 1e-12, "at rest: apparent angle = true wind angle");
    CHECK_NEAR(&c, aw.v[0], -tws * cos(0.5), 1e-12, "air moves away from where it comes from");

    /* head to wind at zero wing angle: drag only, no side force, no heel */
    nu[0] = 5.0;
    aw = fc_ApparentWindAt(ce, &k, U10, 0.0);
    fc_Wrench w = fc_SailWrench(&cfg.sail, ce, 0.0, &aw, 1.225, NULL);
    CHECK_NEAR(&c, aw.speed, tws + 5.0, 1e-12, "head to wind: apparent = true + boat speed");
    CHECK_NEAR(&c, w.f[1], 0.0, 1e-9, "head to wind, wing at 0: no side force");
    CHECK_NEAR(&c, w.f[3], 0.0, 1e-9, "head to wind, wing at 0: no heel");
    CHECK_TRUE(&c, w.f[0] < 0.0, "head to wind: drag aft");

    /* the force goes as the square of the apparent wind */
    nu[0] = 0.0;
    fc_ApparentWind a1 = fc_ApparentWindAt(ce, &k, 8.0, -60 * DEG), a2 = fc_ApparentWindAt(ce, &k, 16.0, -60 * DEG);
    fc_Wrench w1 = fc_SailWrench(&cfg.sail, ce, -40 * DEG, &a1, 1.225, NULL),
              w2 = fc_SailWrench(&cfg.sail, ce, -40 * DEG, &a2, 1.225, NULL);
    double r = (a2.speed / a1.speed) * (a2.speed / a1.speed);
    printf("apparent wind %.3f and %.3f m/s: side force %.1f and %.1f N (ratio %.4f, speed ratio squared %.4f)\n",
           a1.speed, a2.speed, w1.f[1], w2.f[1], w2.f[1] / w1.f[1], r);
    CHECK_NEAR(&c, w2.f[1] / w1.f[1], r, 1e-9 * r, "force ~ V_aw^2");
    CHECK_TRUE(&c, w1.f[1] > 0.0 && w1.f[3] < 0.0, "wind from starboard: force to port, heeling moment to port");

    /* the wrench by hand (docs/model.md#wind-and-wing-sail, the wing of
     * resources/yacht.xml: A 85 m2, span 21.5 m, section slope 6.2832 /rad,
     * C_D0 0.03, e 0.9, stall 24 deg): at rest, the centre of effort 10 m up
     * (TWS = U10 = 8 m/s), the wind from 60 deg on starboard, the air moving
     * towards (-cos 60, sin 60); the wing at -50 deg, 10 deg from the wing's
     * motion through the air at -60 deg. AR = 21.5^2 / 85 = 5.43824 (Prandtl),
     * a = 6.2832 / (1 + 6.2832 / (pi AR)) = 4.59376 /rad, C_L = a 10 deg =
     * 0.801763, C_D = 0.03 + C_L^2 / (pi 0.9 AR) = 0.0718063, q A = 1/2 1.225
     * 8^2 85 = 3332 N: L = 2671.47 N normal to the wind, forward and to port
     * (sin 60, cos 60), D = 239.259 N along the air's motion: F = (2193.94,
     * 1542.94, 0) N; about G, with the CE at (1.5, 0, 8.1) m from it:
     * K = -8.1 F_y = -12497.8, M = 8.1 F_x = 17770.9, N = 1.5 F_y = 2314.41 N.m */
    {
        const double ARs = 21.5 * 21.5 / 85.0, slope = 6.2832 / (1.0 + 6.2832 / (PI * ARs));
        const double CL = slope * 10 * DEG, CD = 0.03 + CL * CL / (PI * 0.9 * ARs), qA = 0.5 * 1.225 * 64.0 * 85.0;
        const double Lh = qA * CL, Dh = qA * CD, s60 = sqrt(3.0) / 2.0;
        const double F[3] = {s60 * Lh - 0.5 * Dh, 0.5 * Lh + s60 * Dh, 0.0};
        const double M[3] = {-8.1 * F[1], 8.1 * F[0], 1.5 * F[1]};
        fc_ApparentWind ah = fc_ApparentWindAt(ce, &k, 8.0, -60 * DEG);
        double alpha = 0.0;
        fc_Wrench wh = fc_SailWrench(&cfg.sail, ce, -50 * DEG, &ah, 1.225, &alpha);
        printf("wing at -50 deg, wind 8 m/s from -60 deg: F (%.2f, %.2f, %.2f) N (hand %.2f, %.2f, 0), M (%.1f, %.1f, "
               "%.1f) N.m (hand %.1f, %.1f, %.1f)\n",
               wh.f[0], wh.f[1], wh.f[2], F[0], F[1], wh.f[3], wh.f[4], wh.f[5], M[0], M[1], M[2]);
        CHECK_NEAR(&c, alpha / DEG, 10.0, 1e-9, "wing at -50 deg in a wind from -60 deg: 10 deg of angle of attack");
        CHECK_NEAR(&c, CL, 0.801763, 1e-6, "hand calculation: C_L 0.801763");
        for (int i = 0; i < 3; i++) {
            CHECK_NEAR(&c, wh.f[i], F[i], 1e-6 * qA, "sail force = q A (C_L, C_D) in the apparent-wind frame (hand)");
            CHECK_NEAR(&c, wh.f[3 + i], M[i], 1e-5 * qA, "sail moment = r_CE x F about G (hand)");
        }
    }
    /* the apparent wind of the boat's rotation: no wind, roll rate p and yaw
     * rate r: -(omega x r_CE) = (0, 8.1 p - 1.5 r, 0) */
    {
        double nuRot[6] = {0, 0, 0, 0.1, 0, 0.2};
        fc_Kinematics kr = {eta, nuRot, fc_RotationEB(0, 0, 0), 0};
        fc_ApparentWind ar = fc_ApparentWindAt(ce, &kr, 0.0, 0.0);
        CHECK_NEAR(&c, ar.v[0], 0.0, 1e-14, "rotation: no apparent wind along x");
        CHECK_NEAR(&c, ar.v[1], 8.1 * 0.1 - 1.5 * 0.2, 1e-14, "rotation: apparent wind -(omega x r_CE)");
        CHECK_NEAR(&c, ar.v[2], 0.0, 1e-14, "rotation: no apparent wind along z");
    }

    /* wind from starboard heels the boat to port in the model */
    fc_Hull *hull = fc_HullCreate(&cfg, err, sizeof err);
    fc_ModelDef d = fc_DefaultModelDef();
    d.initialSpeed = 5.0;
    fc_Inputs in = fc_DefaultInputs();
    in.speedTarget = 5.0;
    in.windSpeed = 8.0;
    in.windDirection = -90 * DEG; /* from starboard */
    in.wingCommand = -40 * DEG;   /* about 12 deg of angle of attack in this apparent wind (AWA -52 deg) */
    fc_Model *m = fc_ModelCreate(&cfg, hull, &d, &in, 0, err, sizeof err);
    CHECK_TRUE(&c, m != NULL, "%s", err);
    fc_ModelAdvance(m, 10.0);
    fc_Outputs o;
    fc_ModelOutputs(m, &o);
    printf("wind from starboard, 8 m/s: roll %.3f deg, sail Y %.1f N, AWA %.1f deg\n", o.eta[3] / DEG,
           o.wrench[FC_WRENCH_SAIL].f[1], o.apparentWindAngle / DEG);
    CHECK_TRUE(&c, o.eta[3] < 0.0, "wind from starboard heels to port (roll < 0)");
    CHECK_TRUE(&c, o.apparentWindAngle < 0.0, "apparent wind from starboard (angle < 0)");
    fc_ModelDestroy(m);

    /* the feathered wing (wing.feather): zero angle of attack, so no lift,
     * only the section's zero-lift drag along the apparent wind, for the
     * wind from ahead, the beam and astern (the chord then trailing edge
     * first, within the +-90 deg of the actuator) */
    {
        const double from[] = {-20 * DEG, -90 * DEG, 30 * DEG, 170 * DEG};
        for (int j = 0; j < 4; j++) {
            nu[0] = 3.0;
            fc_ApparentWind af = fc_ApparentWindAt(ce, &k, 8.0, from[j]);
            double a = 1.0, wa = fc_WingFeatherCommand(&af, 0.1);
            fc_Wrench wf = fc_SailWrench(&cfg.sail, ce, wa, &af, 1.225, &a);
            double q = 0.5 * 1.225 * af.speed * af.speed * cfg.sail.area;
            /* the force along the apparent wind: F . V / |V| = D = q C_D0 */
            double along = (wf.f[0] * af.v[0] + wf.f[1] * af.v[1]) / hypot(af.v[0], af.v[1]);
            printf("feathered, wind from %.0f deg: wing %.2f deg, alpha %.2e rad, drag %.2f N (q C_D0 %.2f N)\n",
                   from[j] / DEG, wa / DEG, a, along, q * cfg.sail.section.cd0);
            CHECK_NEAR(&c, remainder(a, PI), 0.0, 1e-12, "feathered: zero angle of attack");
            CHECK_TRUE(&c, fabs(wa) <= 90 * DEG + 1e-12, "feathered: within the +-90 deg of the actuator (%g deg)",
                       wa / DEG);
            CHECK_NEAR(&c, along, q * cfg.sail.section.cd0, 1e-9 * q, "feathered: drag q A C_D0 along the wind");
        }
        nu[0] = 0.0;
    }
    {
        /* in a no-wind turn the wing, feathered, follows the relative wind
         * of the turn within its 20 deg/s and carries no side force; held at
         * zero it carries a side force (the windage of the turn) */
        fc_ModelDef dt = fc_DefaultModelDef();
        dt.initialSpeed = 9.0;
        fc_Inputs it = fc_DefaultInputs();
        it.speedTarget = 9.0;
        double sideForce[2], wingAngle[2], fastest = 0.0;
        for (int feather = 0; feather < 2; feather++) {
            dt.wingFeather = feather;
            fc_Model *mt = fc_ModelCreate(&cfg, hull, &dt, &it, 0, err, sizeof err);
            CHECK_TRUE(&c, mt != NULL, "%s", err);
            fc_Inputs turnIn = it;
            turnIn.rudderCommand = 35 * DEG;
            fc_ModelSetInputs(mt, &turnIn);
            fc_Outputs ot;
            fc_ModelOutputs(mt, &ot);
            double prev = ot.wing;
            for (int j = 1; j <= 400; j++) {
                fc_ModelAdvance(mt, j * 0.05);
                fc_ModelOutputs(mt, &ot);
                fastest = fmax(fastest, fabs(ot.wing - prev) / 0.05);
                prev = ot.wing;
            }
            sideForce[feather] = ot.wrench[FC_WRENCH_SAIL].f[1];
            wingAngle[feather] = ot.wing;
            fc_ModelDestroy(mt);
        }
        printf("no-wind turn at 9 m/s, 20 s: wing held at 0: Y %.1f N; feathered at %.2f deg: Y %.1f N; fastest "
               "wing %.2f deg/s\n",
               sideForce[0], wingAngle[1] / DEG, sideForce[1], fastest / DEG);
        CHECK_TRUE(&c, fabs(sideForce[0]) > 1000.0, "wing held at 0 in a turn: a side force (%g N)", sideForce[0]);
        CHECK_TRUE(&c, fabs(wingAngle[1]) > 5 * DEG, "feathered: the wing turned into the relative wind (%g deg)",
                   wingAngle[1] / DEG);
        CHECK_TRUE(&c, fabs(sideForce[1]) < 0.05 * fabs(sideForce[0]),
                   "feathered: no side force but the drag's (%g N)", sideForce[1]);
        CHECK_TRUE(&c, fastest <= 20 * DEG * 1.0001, "feathered: wing rate within 20 deg/s (%g deg/s)", fastest / DEG);
    }

    /* a harsh gust on the beam capsizes the yacht: FC_DISCARD, state kept */
    in.windSpeed = 60.0;
    in.wingCommand = -10 * DEG;
    m = fc_ModelCreate(&cfg, hull, &d, &in, 0, err, sizeof err);
    fc_Status st = FC_OK;
    int i;
    for (i = 1; i <= 400 && st == FC_OK; i++) st = fc_ModelAdvance(m, i * 0.05);
    fc_ModelOutputs(m, &o);
    printf("60 m/s on the beam: %s at t = %.2f s, roll %.1f deg\n", st == FC_DISCARD ? "discard" : "no discard",
           fc_ModelTime(m), o.eta[3] / DEG);
    CHECK_TRUE(&c, st == FC_DISCARD, "capsize ends in FC_DISCARD");
    CHECK_TRUE(&c, isfinite(o.eta[3]) && fabs(o.eta[3]) < 85 * DEG, "the kept state is finite and before the capsize");
    fc_ModelDestroy(m);
    fc_HullDestroy(hull);
    return fc_TestFinish(&c);
}
