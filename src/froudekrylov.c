/* foilcat: the Froude-Krylov wrench of the incident waves (H 39-40,
 * model.md 3.8): the dynamic part of the undisturbed wave pressure,
 * -rho dPhi/dt - 1/2 rho |grad Phi|^2, integrated over the instantaneous
 * wetted surface. The immersion pass of hydrostatics.c calls this at each
 * quadrature point, so both wrenches share one clipping of the mesh. */
#include "hull.h"

void fc_FroudeKrylovAccumulate(const fc_Waves *waves, double rho, const fc_Pose *pose, double t, const double r[3],
                               const double nWeight[3], fc_Wrench *acc)
{
    /* r: quadrature point in B [m]; nWeight: outward normal times the
     * point's share of the area [m^2]; dF = -p n dA [N], dM = r x dF [N.m] */
    double e[3];
    fc_MatVec(&pose->R, r, e);
    double p = fc_WaveDynamicPressure(waves, rho, pose->X[0] + e[0], pose->X[1] + e[1], pose->X[2] + e[2], t);
    double dF[3] = {-p * nWeight[0], -p * nWeight[1], -p * nWeight[2]}, dM[3];
    fc_Cross(r, dF, dM);
    for (int i = 0; i < 3; i++) {
        acc->f[i] += dF[i];
        acc->f[3 + i] += dM[i];
    }
}
