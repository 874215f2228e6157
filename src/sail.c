/* foilcat: true and apparent wind and the wing sail's wrench (H 33-38,
 * docs/model.md#wind-and-wing-sail), and the wing trim controller (docs/model.md#controllers). */
#include "fc_internal.h"
#include "liftingsurface.h"

#define KAPPA 0.4 /* von Karman constant */

double fc_TrueWindSpeed(double U10, double z)
{
    /* (H 34-37): TWS(z) = (U* / kappa) ln(z / z0), U* = sqrt(K) U10,
     * K = 1e-4 (7.5 + 0.67 U10), z0 = 10 exp(-kappa / sqrt(K)) [m]; at
     * z = 10 m it returns U10. Zero at and below the roughness length. */
    if (!(U10 > 0.0)) return 0.0;
    double K = 1e-4 * (7.5 + 0.67 * U10), sK = sqrt(K);
    double z0 = 10.0 * exp(-KAPPA / sK);
    if (!(z > z0)) return 0.0;
    return sK * U10 / KAPPA * log(z / z0);
}

fc_ApparentWind fc_ApparentWindAt(const double ce[3], const fc_Kinematics *k, double U10, double from)
{
    /* (H 33): V_aw = R_EB^T V_tw(z_ce) - (v + omega x r_ce), in B. The true
     * wind comes from `from` (measured like psi), so the air moves towards
     * from + pi. */
    fc_ApparentWind aw;
    double p[3], wr[3], vE[3], vB[3];
    fc_MatVec(&k->R, ce, p);
    double tws = fc_TrueWindSpeed(U10, k->eta[2] + p[2]);
    vE[0] = -tws * cos(from);
    vE[1] = -tws * sin(from);
    vE[2] = 0.0;
    fc_MatTVec(&k->R, vE, vB);
    fc_Cross(k->nu + 3, ce, wr);
    for (int i = 0; i < 3; i++) aw.v[i] = vB[i] - (k->nu[i] + wr[i]);
    aw.speed = sqrt(fc_Dot(aw.v, aw.v));
    /* the angle the wind comes from, from the bow, positive from port */
    aw.angle = (aw.v[0] == 0.0 && aw.v[1] == 0.0) ? 0.0 : atan2(-aw.v[1], -aw.v[0]);
    return aw;
}

fc_Wrench fc_SailWrench(const fc_SailConfig *s, const double ce[3], double wingAngle, const fc_ApparentWind *aw,
                        double rhoAir, double *alpha)
{
    /* (H 38): 1/2 rho_air V^2 A (C_L, C_D) in the apparent-wind frame at the
     * centre of effort, the flow taken normal to the mast (z_B); the chord
     * turned by the wing angle about the mast (positive: leading edge to
     * port); lift = q A C_L(alpha) z x d, drag along the flow. */
    fc_Wrench w = {{0}};
    if (alpha) *alpha = 0.0;
    double Vn[3] = {aw->v[0], aw->v[1], 0.0};
    double U = hypot(Vn[0], Vn[1]);
    if (!(U > 1e-9)) return w;
    const double d[3] = {-Vn[0] / U, -Vn[1] / U, 0.0}; /* the wing's motion through the air */
    const double c[3] = {cos(wingAngle), sin(wingAngle), 0.0}, z[3] = {0.0, 0.0, 1.0};
    double dxc[3], lift[3];
    fc_Cross(d, c, dxc);
    double a = atan2(dxc[2], fc_Dot(d, c));
    fc_Cross(z, d, lift);
    double AR = s->span * s->span / s->area, q = 0.5 * rhoAir * U * U * s->area;
    double L = q * fc_LiftCoefficient(&s->section, AR, a), D = q * fc_DragCoefficient(&s->section, AR, a);
    double F[3], M[3];
    for (int i = 0; i < 3; i++) F[i] = L * lift[i] - D * d[i];
    fc_Cross(ce, F, M);
    for (int i = 0; i < 3; i++) w.f[i] = F[i], w.f[3 + i] = M[i];
    if (alpha) *alpha = a;
    return w;
}

double fc_WingCommand(const fc_WingControl *wc, const fc_ApparentWind *aw, double u, double uTarget, double phi)
{
    /* the side that drives: s = +1 with the wind from starboard (lift to port) */
    double s = aw->angle < 0.0 ? 1.0 : -1.0;
    double a = wc->angleOfAttack + wc->speedGain * (uTarget - u) + wc->rollGain * s * phi;
    a = a < wc->minAngle ? wc->minAngle : (a > wc->maxAngle ? wc->maxAngle : a);
    /* chord = the motion direction d turned by s alpha about z_B */
    double beta = atan2(aw->v[1], aw->v[0]) + 3.14159265358979323846; /* direction of d */
    double delta = remainder(beta + s * a, 2.0 * 3.14159265358979323846);
    return delta;
}

double fc_WingFeatherCommand(const fc_ApparentWind *aw, double current)
{
    /* zero angle of attack: the chord along the wing's motion through the air
     * d = -V_aw / |V_aw| (the flow normal to the mast), leading edge first, or
     * trailing edge first, both give no lift on the symmetric section; of the
     * two the one nearest the current wing angle, so that the command stays
     * continuous as the apparent wind turns. No apparent wind: hold. */
    if (!(hypot(aw->v[0], aw->v[1]) > 1e-9)) return current;
    double beta = atan2(-aw->v[1], -aw->v[0]); /* direction of d */
    return current + remainder(beta - current, 3.14159265358979323846);
}
