/* Composite mass properties against a hand calculation (parallel-axis theorem). */
#include "check.h"
#include "fc_internal.h"

int main(void)
{
    fc_TestCounts c = {0};
    /* A: 2 kg at (0, 0, 0) with its own inertia (1, 2, 3, Ixz 0.5);
     * B: 1 kg point mass at (3, 0, 3); C: 1 kg point mass at (1, 2, -1).
     * By hand: m = 4; G = ((0 + 3 + 1) / 4, (0 + 0 + 2) / 4, (0 + 3 - 1) / 4)
     * = (1, 0.5, 0.5). Offsets from G: A (-1, -0.5, -0.5), B (2, -0.5, 2.5),
     * C (0, 1.5, -1.5).
     * Ixx = 1 + 2 (0.25 + 0.25) + 1 (0.25 + 6.25) + 1 (2.25 + 2.25) = 13
     * Iyy = 2 + 2 (1 + 0.25) + 1 (4 + 6.25) + 1 (0 + 2.25) = 17
     * Izz = 3 + 2 (1 + 0.25) + 1 (4 + 0.25) + 1 (0 + 2.25) = 12
     * Ixz = 0.5 + 2 (-1)(-0.5) + 1 (2)(2.5) + 1 (0)(-1.5) = 6.5 */
    fc_MassComponent parts[3] = {
        {2.0, {0, 0, 0}, {1, 2, 3, 0.5}},
        {1.0, {3, 0, 3}, {0, 0, 0, 0}},
        {1.0, {1, 2, -1}, {0, 0, 0, 0}},
    };
    fc_MassProperties mp = fc_MassCompose(parts, 3);
    CHECK_NEAR(&c, mp.mass, 4.0, 1e-15, "mass");
    CHECK_NEAR(&c, mp.cg[0], 1.0, 1e-15, "xG");
    CHECK_NEAR(&c, mp.cg[1], 0.5, 1e-15, "yG");
    CHECK_NEAR(&c, mp.cg[2], 0.5, 1e-15, "zG");
    CHECK_NEAR(&c, mp.inertia[0], 13.0, 1e-13, "Ixx");
    CHECK_NEAR(&c, mp.inertia[1], 17.0, 1e-13, "Iyy");
    CHECK_NEAR(&c, mp.inertia[2], 12.0, 1e-13, "Izz");
    CHECK_NEAR(&c, mp.inertia[3], 6.5, 1e-13, "Ixz");
    /* Ixy = 2 (-1)(-0.5) + 1 (2)(-0.5) + 1 (0)(1.5) = 0;
     * Iyz = 2 (-0.5)(-0.5) + 1 (-0.5)(2.5) + 1 (1.5)(-1.5) = -3 */
    CHECK_NEAR(&c, mp.inertia[4], 0.0, 1e-13, "Ixy");
    CHECK_NEAR(&c, mp.inertia[5], -3.0, 1e-13, "Iyz");

    /* The paper's yacht (Table 2 with the estimated positions of docs/data.md#estimates):
     * m = 1400 + 445 + 525 = 2370 kg;
     * xG = (1400 x 6.47 + 445 x 8.0 + 525 x 5.5) / 2370 = 15505.5 / 2370;
     * zG = (1400 x 0.35 + 445 x 8.0 + 525 x 0.9) / 2370 = 4522.5 / 2370. */
    fc_MassComponent yacht[3] = {
        {1400, {6.47, 0, 0.35}, {39.7e3, 27.7e3, 66.9e3, 0}},
        {445, {8.0, 0, 8.0}, {17.1e3, 17.1e3, 334, 0}},
        {525, {5.5, 0, 0.9}, {0, 0, 0, 0}},
    };
    mp = fc_MassCompose(yacht, 3);
    CHECK_NEAR(&c, mp.mass, 2370.0, 1e-12, "yacht mass");
    CHECK_NEAR(&c, mp.cg[0], 15505.5 / 2370.0, 1e-12, "yacht xG");
    CHECK_NEAR(&c, mp.cg[2], 4522.5 / 2370.0, 1e-12, "yacht zG");

    /* the crew on the starboard hull (crew.side = -1, y = -3.8417875 m):
     * yG = 525 x -3.8417875 / 2370 = -0.851029 m; about G, with
     * sum m x y = 525 x 5.5 x -3.8417875 = -11093.161 and
     * sum m y z = 525 x -3.8417875 x 0.9 = -1815.245:
     * Ixy = -11093.161 - 2370 xG yG = 2102.467 kg m2,
     * Iyz = -1815.245 - 2370 yG zG = 2033.534 kg m2, and Ixx and Izz grow by
     * sum m y^2 - 2370 yG^2 = 7748.6 - 1716.5 = 6032.18 kg m2 */
    fc_MassProperties centre = mp;
    yacht[2].cg[1] = -3.8417875;
    mp = fc_MassCompose(yacht, 3);
    CHECK_NEAR(&c, mp.cg[1], -525.0 * 3.8417875 / 2370.0, 1e-12, "crew to starboard: yG");
    CHECK_NEAR(&c, mp.inertia[4], 2102.4668, 1e-3, "crew to starboard: Ixy");
    CHECK_NEAR(&c, mp.inertia[5], 2033.5335, 1e-3, "crew to starboard: Iyz");
    CHECK_NEAR(&c, mp.inertia[0] - centre.inertia[0], 6032.1760, 1e-3, "crew to starboard: Ixx grows");
    CHECK_NEAR(&c, mp.inertia[2] - centre.inertia[2], 6032.1760, 1e-3, "crew to starboard: Izz grows");
    CHECK_NEAR(&c, mp.inertia[1], centre.inertia[1], 1e-9, "crew to starboard: Iyy unchanged");

    /* the rigid body refuses an inertia that is not positive definite */
    fc_MassProperties bad = {1.0, {0, 0, 0}, {1.0, 1.0, 1.0, 2.0}}; /* Ix Iz < Ixz^2 */
    fc_RigidBody rb;
    CHECK_TRUE(&c, !fc_RigidBodyInit(&rb, &bad, NULL), "indefinite inertia refused");
    /* ... also through its products Ixy, Iyz: diagonal 1, Ixy = Iyz = 0.8 gives
     * det = 1 - 2 (0.64) = -0.28 */
    fc_MassProperties badProducts = {1.0, {0, 0, 0}, {1.0, 1.0, 1.0, 0.0, 0.8, 0.8}};
    CHECK_TRUE(&c, !fc_RigidBodyInit(&rb, &badProducts, NULL), "indefinite inertia (products) refused");
    /* the products enter I_G with a minus sign: I_G (1, 0, 0) = (Ix, -Ixy, -Ixz) */
    fc_MassProperties products = {1.0, {0, 0, 0}, {3.0, 4.0, 5.0, 0.5, 0.25, 0.125}};
    CHECK_TRUE(&c, fc_RigidBodyInit(&rb, &products, NULL), "positive definite with products");
    CHECK_NEAR(&c, rb.inertia.m[1][0], -0.25, 0.0, "I_G: -Ixy");
    CHECK_NEAR(&c, rb.inertia.m[2][1], -0.125, 0.0, "I_G: -Iyz");
    CHECK_NEAR(&c, rb.inertia.m[0][2], -0.5, 0.0, "I_G: -Ixz");
    return fc_TestFinish(&c);
}
