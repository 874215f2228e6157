/* Maneuvering physics of the bare hull with twin rudders (docs/model.md#hull-forces, docs/model.md#lifting-surfaces, docs/model.md#controllers):
 * sign conventions (positive rudder turns the bow to port, drift makes a
 * hull side force that opposes it, the rudders' lift is to starboard for a
 * positive angle), port and starboard turns mirror each other, the
 * resistance table is the tank data scaled at equal Fn, the prescribed-speed
 * thrust holds the speed against the drag and steps it with its time
 * constant (a closed form whatever the drag), and a flying hull stops
 * contributing (H 22). */
#include "check.h"
#include "fc_internal.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static fc_Config cfg;
static fc_Hull *hull;

static fc_Model *model(double speed, int mode)
{
    fc_ModelDef d = fc_DefaultModelDef();
    d.propulsionMode = mode;
    d.initialSpeed = speed;
    fc_Inputs in = fc_DefaultInputs();
    in.speedTarget = speed;
    char err[1024];
    fc_Model *m = fc_ModelCreate(&cfg, hull, &d, &in, 0.0, err, sizeof err);
    if (!m) {
        fprintf(stderr, "%s\n", err);
        exit(2);
    }
    return m;
}

/* turn with rudder delta from t = 10 s for `turn` seconds; returns the
 * outputs at the end */
static fc_Outputs turn(double delta, double speed, double turnTime)
{
    fc_Model *m = model(speed, FC_PROPULSION_CONSTANT_THRUST);
    fc_Inputs in = fc_DefaultInputs();
    in.speedTarget = speed;
    fc_Outputs o;
    for (int i = 1; i <= (int)((10.0 + turnTime) / 0.05 + 0.5); i++) {
        if (i == 201) {
            in.rudderCommand = delta;
            fc_ModelSetInputs(m, &in);
        }
        if (fc_ModelAdvance(m, i * 0.05) != FC_OK) {
            fprintf(stderr, "advance failed\n");
            exit(2);
        }
    }
    fc_ModelOutputs(m, &o);
    fc_ModelDestroy(m);
    return o;
}

int main(void)
{
    fc_TestCounts c = {0};
    char err[1024];
    if (fc_ConfigLoad(FC_TEST_CONFIG, &cfg, err, sizeof err) != FC_OK || !(hull = fc_HullCreate(&cfg, err, sizeof err))) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }

    /* the resistance table: C_T = R_T / (1/2 rho S U^2) of the Delft 372 model */
    double U30 = 0.30 * sqrt(9.81 * 3.0);
    CHECK_NEAR(&c, fc_HullResistanceCoefficient(&cfg.hullForces, 0.30), 12.77 / (0.5 * 1000 * 1.95 * U30 * U30), 1e-12,
               "C_T at Fn 0.30 from 12.77 N");
    double Ua = 0.325 * sqrt(9.81 * 3.0), cta = 12.77 / (0.5 * 1000 * 1.95 * U30 * U30),
           ctb = 16.14 / (0.5 * 1000 * 1.95 * pow(0.35 * sqrt(9.81 * 3.0), 2));
    (void)Ua;
    CHECK_NEAR(&c, fc_HullResistanceCoefficient(&cfg.hullForces, 0.325), 0.5 * (cta + ctb), 1e-12,
               "linear between points");

    /* full scale by the ITTC-1978 method (resistance.c): the ITTC-1957 line
     * 0.075 / (log10 Re - 2)^2 is 0.075 / 25 at Re 1e7; at Fn 0.5 by hand:
     * U_m = 0.5 sqrt(9.81 x 3) = 2.71247 m/s, Re_m = U_m 3 / 1.1386e-6 =
     * 7.14685e6, C_F,m = 3.18303e-3; U_s = 0.5 sqrt(9.81 x 13.45) = 5.74324
     * m/s, Re_s = U_s 13.45 / 1.1892e-6 = 6.49575e7, C_F,s = 2.21981e-3;
     * C_T,m = 52.79 / (1/2 1000 1.95 U_m^2) = 7.35897e-3, so
     * C_T,s = 7.35897e-3 - 1.2 (3.18303e-3 - 2.21981e-3) = 6.20310e-3 */
    CHECK_NEAR(&c, fc_FrictionCoefficientITTC57(1e7), 0.003, 1e-15, "ITTC-1957 line at Re 1e7");
    const fc_HullForcesConfig *hf = &cfg.hullForces;
    double ct50 = fc_ShipResistanceCoefficient(hf, 9.81, 13.45, 1.1892e-6, 0.50);
    CHECK_NEAR(&c, ct50, 6.20310e-3, 2e-8, "ship C_T at Fn 0.5 (hand calculation)");
    CHECK_NEAR(&c, fc_ShipResistanceCoefficient(hf, 9.81, 13.45, 1.1892e-6, 0.05),
               fc_ShipResistanceCoefficient(hf, 9.81, 13.45, 1.1892e-6, 0.18), 0.0, "held below the table");
    {
        /* model and ship at the same Reynolds number: no correction */
        double nuSame = hf->modelViscosity * sqrt(13.45) * hf->waterlineLength / (sqrt(hf->modelLength) * hf->modelLength);
        CHECK_NEAR(&c, fc_ShipResistanceCoefficient(hf, 9.81, 13.45, nuSame, 0.42),
                   fc_HullResistanceCoefficient(hf, 0.42), 1e-15, "equal Reynolds numbers: the model's C_T");
    }

    /* holding 5 m/s against the hull's resistance, the rudders' drag and the windage */
    fc_Model *m = model(5.0, FC_PROPULSION_PRESCRIBED_SPEED);
    fc_ModelAdvance(m, 10.0);
    fc_Outputs o;
    fc_ModelOutputs(m, &o);
    double drag = -(o.wrench[FC_WRENCH_HULL].f[0] + o.wrench[FC_WRENCH_RUDDERS].f[0] + o.wrench[FC_WRENCH_SAIL].f[0]);
    printf("5 m/s: thrust %.2f N, hull %.2f N, rudders %.2f N, wing (windage) %.2f N\n", o.thrust,
           -o.wrench[FC_WRENCH_HULL].f[0], -o.wrench[FC_WRENCH_RUDDERS].f[0], -o.wrench[FC_WRENCH_SAIL].f[0]);
    CHECK_TRUE(&c, o.thrust > 100.0, "sailing takes thrust (%g N)", o.thrust);
    CHECK_TRUE(&c, drag > 100.0, "and the thrust goes into drag: hull, rudders and windage (%g N)", drag);
    CHECK_NEAR(&c, o.nu[0], 5.0, 1e-6, "speed held");
    {
        /* a step of the set point to 5.5 m/s: whatever the drag, the
         * prescribed-speed thrust makes du/dt = (u_target - u) / tau, so
         * u = 5.5 - 0.5 exp(-(t - 10) / tau) (model.md#propulsion) */
        fc_ModelState st;
        fc_ModelGetState(m, &st);
        fc_Inputs in = st.inputs;
        in.speedTarget = 5.5;
        fc_ModelSetInputs(m, &in);
        const double tau = cfg.speedTimeConstant;
        for (int i = 1; i <= 3; i++) {
            fc_ModelAdvance(m, 10.0 + i);
            fc_ModelOutputs(m, &o);
            printf("step response at %d s: u %.9f, closed form %.9f\n", i, o.nu[0], 5.5 - 0.5 * exp(-i / tau));
            CHECK_NEAR(&c, o.nu[0], 5.5 - 0.5 * exp(-i / tau), 2e-4, "prescribed speed: the step response");
        }
    }
    /* to the single-precision rounding of the mesh: 1e-2 N of 1.8 kN of drag */
    CHECK_NEAR(&c, o.wrench[FC_WRENCH_HULL].f[1], 0.0, 1e-2, "no side force sailing straight");

    /* drift to port (v > 0): the hull's side force points to starboard */
    fc_ModelState st;
    fc_ModelGetState(m, &st);
    st.y[7] = 0.5;
    fc_ModelSetState(m, &st);
    fc_ModelOutputs(m, &o);
    printf("drift 5.7 deg to port: hull Y %.1f N, N %.1f N.m\n", o.wrench[FC_WRENCH_HULL].f[1],
           o.wrench[FC_WRENCH_HULL].f[5]);
    CHECK_TRUE(&c, o.wrench[FC_WRENCH_HULL].f[1] < 0.0, "drift makes a side force that opposes it");
    /* positive rudder: lift to starboard at the stern, yaw moment to port */
    st.y[7] = 0.0;
    st.y[12 + FC_ACT_RUDDER] = 5 * DEG;
    fc_ModelSetState(m, &st);
    fc_ModelOutputs(m, &o);
    printf("rudder +5 deg: rudders Y %.1f N, N %.1f N.m\n", o.wrench[FC_WRENCH_RUDDERS].f[1],
           o.wrench[FC_WRENCH_RUDDERS].f[5]);
    CHECK_TRUE(&c, o.wrench[FC_WRENCH_RUDDERS].f[1] < 0.0, "positive rudder: side force to starboard");
    CHECK_TRUE(&c, o.wrench[FC_WRENCH_RUDDERS].f[5] > 0.0, "positive rudder: yaw moment N > 0");
    fc_ModelDestroy(m);

    /* positive rudder turns the bow to port: r > 0; mirrored for negative */
    fc_Outputs port = turn(35 * DEG, 3.44, 30.0), stbd = turn(-35 * DEG, 3.44, 30.0);
    printf("turns at 3.44 m/s, 30 s: port y %.4f, r %.5f, roll %.5f; starboard y %.4f, r %.5f, roll %.5f\n",
           port.eta[1], port.nu[5], port.eta[3], stbd.eta[1], stbd.nu[5], stbd.eta[3]);
    CHECK_TRUE(&c, port.nu[5] > 0.0, "positive rudder gives a positive yaw rate");
    const int mirrored[] = {1, 3, 5}, same[] = {0, 2, 4};
    for (int i = 0; i < 3; i++) {
        double a = port.eta[mirrored[i]], b = -stbd.eta[mirrored[i]];
        CHECK_NEAR(&c, a, b, 0.01 * fabs(a) + 1e-6, "mirror: y, roll, yaw change sign");
        CHECK_NEAR(&c, port.eta[same[i]], stbd.eta[same[i]], 0.01 * fabs(port.eta[same[i]]) + 1e-6,
                   "mirror: x, heave, pitch equal");
    }
    CHECK_NEAR(&c, port.nu[5], -stbd.nu[5], 0.01 * fabs(port.nu[5]), "mirror: yaw rate");
    CHECK_NEAR(&c, port.speed, stbd.speed, 0.01 * port.speed, "mirror: speed");

    /* the control laws (H 30-32) by hand with the gains of yacht.xml: heading
     * K 4, T_D 0.005 s at psi 0.1, psi_c 0.15, r 0.2 rad/s: delta = -4 (-0.05)
     * - 4 0.005 0.2 = 0.196 rad; ride height K 2 rad/m, T_D 2.5e-4 s at z 1.0,
     * z_c 1.1 m, pitched 0.05 rad bow down at u 10, w 0.4 m/s: the earth-frame
     * z_dot = -sin(0.05) 10 + cos(0.05) 0.4 = -0.1002918 m/s, rake = 0.2 -
     * 5e-4 (-0.1002918) = 0.2000501458 rad; T-foil K 4, T_D 2.5e-3 s at theta
     * 0.05, theta_c 0.04, q 0.1 rad/s: -0.04 - 0.001 = -0.041 rad; psi_c 2:
     * delta 7.596 rad, saturated at 35 deg. The actuator near its command: da/dt -> (c - a) / T with
     * T = 0.05 s (1e-4 rad off: 2e-3 rad/s); far from it the rate, 30 deg/s */
    {
        fc_ControllerSwitches sw = {true, true, true};
        fc_Inputs ci = fc_DefaultInputs();
        ci.headingTarget = 0.15;
        ci.trimTarget = 0.04;
        const double etaC[6] = {0, 0, 1.0, 0, 0.05, 0.1}, nuC[6] = {10, 0, 0.4, 0, 0.1, 0.2};
        const fc_Mat3 Rc = fc_RotationEB(0, 0.05, 0.1);
        double cmd[FC_ACT_COUNT];
        fc_ActuatorCommands(&cfg, &sw, &ci, etaC, nuC, &Rc, 1.1, cmd);
        CHECK_NEAR(&c, cmd[FC_ACT_RUDDER], 0.196, 1e-12, "autopilot: delta = -K (psi - psi_c) - K T_D r (hand)");
        CHECK_NEAR(&c, cmd[FC_ACT_RAKE], 0.2000501458, 1e-9,
                   "ride height: alpha = -K (z - z_c) - K T_D z_dot, z_dot in the earth frame (hand)");
        CHECK_NEAR(&c, cmd[FC_ACT_TFOIL], -0.041, 1e-12, "T-foil: alpha = -K (theta - theta_c) - K T_D q (hand)");
        ci.headingTarget = 2.0;
        fc_ActuatorCommands(&cfg, &sw, &ci, etaC, nuC, &Rc, 1.1, cmd);
        CHECK_NEAR(&c, cmd[FC_ACT_RUDDER], 35 * DEG, 1e-12, "autopilot: 7.596 rad saturated at 35 deg");
        const fc_Actuator *ra = &cfg.actuator[FC_ACT_RUDDER];
        CHECK_NEAR(&c, fc_ActuatorRate(ra, 0.1 + 1e-4, 0.1), 2e-3, 2e-8, "actuator near its command: (c - a) / 0.05 s");
        CHECK_NEAR(&c, fc_ActuatorRate(ra, -1.0, 0.1), -30 * DEG, 1e-9, "actuator far from its command: the rate");
    }

    /* the heading autopilot (H 30) brings the bow to its set point, and the
     * rudder never moves faster than its rate limit (30 deg/s) */
    {
        fc_ModelDef d = fc_DefaultModelDef();
        d.rudderAutopilot = true;
        d.initialSpeed = 5.0;
        fc_Inputs in = fc_DefaultInputs();
        in.speedTarget = 5.0;
        in.headingTarget = 30 * DEG;
        fc_Model *ap = fc_ModelCreate(&cfg, hull, &d, &in, 0.0, err, sizeof err);
        CHECK_TRUE(&c, ap != NULL, "%s", err);
        fc_Outputs oa;
        fc_ModelOutputs(ap, &oa); /* the rudder starts at its saturated command */
        double prev = oa.rudder, fastest = 0.0;
        for (int i = 1; i <= 1200; i++) {
            fc_ModelAdvance(ap, i * 0.05);
            fc_ModelOutputs(ap, &oa);
            fastest = fmax(fastest, fabs(oa.rudder - prev) / 0.05);
            prev = oa.rudder;
        }
        printf("autopilot to 30 deg: heading %.3f deg after 60 s, rudder %.3f deg, fastest rudder %.2f deg/s\n",
               oa.eta[5] / DEG, oa.rudder / DEG, fastest / DEG);
        CHECK_NEAR(&c, oa.eta[5] / DEG, 30.0, 0.5, "the autopilot holds the set heading");
        CHECK_TRUE(&c, fastest <= 30 * DEG * 1.0001, "rudder rate within 30 deg/s (%g deg/s)", fastest / DEG);
        CHECK_TRUE(&c, fastest > 20 * DEG, "the rudder did move fast at the start (%g deg/s)", fastest / DEG);
        fc_ModelDestroy(ap);
    }

    /* the hull's lateral force and yaw moment by hand (H 20-21, docs/model.md#hull-forces,
     * the derivatives of resources/yacht.xml): slenderness s = (0.22 / 13.45)
     * / (0.15 / 3.00) = 0.327138, q0 = 1/4 rho L T s = 1/4 1025 0.22^2 / 0.05
     * = 248.05 kg/m; G at (15505.5, 0, 4522.5) / 2370 m, so each demihull's
     * reference point is 6.54 - 6.542405 = -0.002405 m along x and -0.11 -
     * 1.908228 = -2.018228 m along z from G.
     * Pure sway u = 5, v = 0.5 m/s, U = sqrt(25.25): per hull Y = q0 (Y_v U v
     * + Y_vvv v^3 / (6 U)) = -371.863 N, N = q0 L (N_v U v + N_vvv v^3 /
     * (6 U)) = -2258.036 N.m; both hulls: Y = -743.726248 N, N = 2 N_j +
     * (-0.002405) Y = -4514.282708 N.m, K = 2.018228 Y = -1501.009025 N.m.
     * Pure yaw u = 5 m/s, r = 0.1 rad/s (no resistance: S_w0 0): the hulls at
     * y = -+3.841788 m see u = 5 +- 0.384179 and v = r (-0.002405); with
     * Y_r, N_r: Y = -292.243116 N (2 q0 L Y_r u r = -292.591 of it), N =
     * -638.855170 N.m (2 q0 L^2 N_r u r = -641.682 of it) */
    {
        double etaH[6] = {0, 0, 0, 0, 0, 0}, sway[6] = {5, 0.5, 0, 0, 0, 0}, yaw[6] = {5, 0, 0, 0, 0, 0.1};
        fc_MassProperties mpH = fc_MassCompose(cfg.component, FC_COMPONENT_COUNT);
        const double restH[2] = {10, 10}, dryRest[2] = {0, 0}, wetBoth[2] = {1, 1};
        fc_Kinematics ks = {etaH, sway, fc_RotationEB(0, 0, 0), 0}, ky = {etaH, yaw, fc_RotationEB(0, 0, 0), 0};
        fc_Wrench ws = fc_HullForces(&cfg, mpH.cg, restH, wetBoth, &ks);
        fc_Wrench wy = fc_HullForces(&cfg, mpH.cg, dryRest, wetBoth, &ky);
        printf("hull in sway 0.5 m/s at 5 m/s: Y %.6f N, K %.6f, N %.6f N.m (hand -743.726248, -1501.009025, "
               "-4514.282708); yaw 0.1 rad/s: Y %.6f N, N %.6f N.m (hand -292.243116, -638.855170)\n",
               ws.f[1], ws.f[3], ws.f[5], wy.f[1], wy.f[5]);
        CHECK_NEAR(&c, ws.f[1], -743.726248, 1e-5, "hull side force in sway (Y_v, Y_vvv; hand)");
        CHECK_NEAR(&c, ws.f[5], -4514.282708, 1e-5, "hull yaw moment in sway (N_v, N_vvv; hand)");
        CHECK_NEAR(&c, ws.f[3], -1501.009025, 1e-5, "hull roll moment in sway: the side force below G (hand)");
        CHECK_NEAR(&c, wy.f[1], -292.243116, 1e-5, "hull side force in yaw (Y_r; hand)");
        CHECK_NEAR(&c, wy.f[5], -638.855170, 1e-5, "hull yaw moment in yaw (N_r; hand)");
    }

    /* a flying hull stops contributing (H 22) */
    double eta[6] = {0, 0, 2, 0, 0, 0}, nu[6] = {5, 0.3, 0, 0, 0, 0.1};
    fc_Kinematics k = {eta, nu, fc_RotationEB(0, 0, 0), 0};
    fc_MassProperties mp = fc_MassCompose(cfg.component, FC_COMPONENT_COUNT);
    const double rest[2] = {10, 10}, both[2] = {1, 1}, portOnly[2] = {0, 1}, none[2] = {0, 0};
    fc_Wrench wb = fc_HullForces(&cfg, mp.cg, rest, both, &k), wp = fc_HullForces(&cfg, mp.cg, rest, portOnly, &k),
              wn = fc_HullForces(&cfg, mp.cg, rest, none, &k);
    CHECK_TRUE(&c, fabs(wp.f[1]) < fabs(wb.f[1]) && fabs(wp.f[1]) > 0, "one hull flying: less side force");
    for (int i = 0; i < 6; i++) CHECK_NEAR(&c, wn.f[i], 0.0, 0.0, "both hulls flying: no hull force");
    fc_HullDestroy(hull);
    return fc_TestFinish(&c);
}
