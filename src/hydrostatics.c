/* foilcat: hydrostatics (H 12-17, model.md 3.2). This file holds the linear
 * model; the nonlinear mesh integration comes with the hull mesh. */
#include "fc_internal.h"

/* Linear restoring about equilibrium: q = (z, phi, theta), dq = q - q_eq,
 * Q = -C dq with C = [[C33, 0, C35], [0, C44, 0], [C35, 0, C55]] (units N/m,
 * N/rad, N.m/rad). The buoyancy m g + Q_z acts along z_E; the moments are the
 * body-frame moments whose power equals Q . (phi_dot, theta_dot), i.e.
 * tau = T^T (Q_phi, Q_theta, 0) with T the Euler-rate matrix. Together with
 * gravity this derives from V = 1/2 dq^T C dq, so undamped motion conserves
 * energy exactly; at small angles K = -C44 phi and M = -C55 theta - C35 dz. */
fc_Wrench fc_HydrostaticsLinear(const fc_LinearHydrostatics *c, double weight, double zEq,
                                const fc_Kinematics *k)
{
    double dz = k->eta[2] - zEq;
    double phi = k->eta[3], dth = k->eta[4] - c->equilibriumPitch;
    double Qz = -c->heave * dz - c->heavePitch * dth;
    double Qphi = -c->roll * phi;
    double Qtheta = -c->pitch * dth - c->heavePitch * dz;

    fc_Wrench w = {{0}};
    double fE[3] = {0.0, 0.0, weight + Qz};
    fc_MatTVec(&k->R, fE, w.f);

    fc_Mat3 T;
    if (!fc_EulerRateMatrix(phi, k->eta[4], &T)) return w; /* caller reports the singularity */
    double Q[3] = {Qphi, Qtheta, 0.0};
    fc_MatTVec(&T, Q, w.f + 3);
    return w;
}

double fc_HydrostaticsLinearEnergy(const fc_LinearHydrostatics *c, double zEq, const double eta[6])
{
    double dz = eta[2] - zEq, phi = eta[3], dth = eta[4] - c->equilibriumPitch;
    return 0.5 * (c->heave * dz * dz + c->roll * phi * phi + c->pitch * dth * dth) +
           c->heavePitch * dz * dth;
}
