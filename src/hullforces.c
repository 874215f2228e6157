/* foilcat: hull hydrodynamic forces per demihull (H 19-22, docs/model.md#hull-forces).
 *
 * The Delft 372 derivatives (docs/data.md#delft-372) belong to a hull three times deeper
 * for its length than the yacht's (T/L 0.150/3.00 = 0.050 against
 * 0.22/13.45 = 0.016). For slender hulls the lateral force and the Munk
 * moment go as T^2 (slender-body theory: Y_v ~ -pi rho U T^2 / 2 per hull),
 * so their Prime-2 values, normalised by L T, go as T/L: every derivative
 * here (X_vv, Y_v, Y_vvv, Y_r, N_v, N_vvv, N_r) is multiplied by
 * s = (T/L)_yacht / (T/L)_Delft 372 = 0.327 for the default yacht. (Taken
 * over unscaled, they make the shallow yacht turn in about 1.1 L, its bare
 * hull dominated by a Munk moment three times too large.)
 *
 * For demihull j (0 starboard, 1 port) at its reference point r_j (body
 * frame), with the local velocity (u_j, v_j) = (u, v) + (omega x r_j) and
 * U_j = |(u_j, v_j)|, the scaled Prime-2 derivatives of the whole catamaran
 * made dimensional at U_j and halved (q0 = 1/2 * 1/2 rho L T):
 *   X_j = -C_T,s(Fn_j) 1/2 rho S_j u_j |u_j| + q0 1/2 X_vv v_j^2        (H 19)
 *   Y_j = q0 (Y_v U_j v_j + 1/6 Y_vvv v_j^3 / U_j) + q0 L Y_r U_j r     (H 20)
 *   N_j = q0 L (N_v U_j v_j + 1/6 N_vvv v_j^3 / U_j) + q0 L^2 N_r U_j r (H 21)
 * (Prime-2: v' = v / U, r' = r L / U, Y = 1/2 rho U^2 L T Y', N = 1/2 rho
 * U^2 L^2 T N'), the resistance from the tank table at Fn_j = |u_j| / sqrt(g L)
 * taken to full scale at the demihull's own Reynolds number (resistance.c),
 * on its S_j = S_w0,j, each weighted by S_w,j / S_w0,j (H 22).
 * The force acts at r_j; N_j adds to its moment about G. */
#include "fc_internal.h"

fc_Wrench fc_HullForces(const fc_Config *cfg, const double g[3], const double wettedRest[2],
                        const double wettedRatio[2], const fc_Kinematics *k)
{
    const fc_HullForcesConfig *hf = &cfg->hullForces;
    const double rho = cfg->env.waterDensity, L = cfg->length, T = cfg->draft;
    const double slender = (T / L) / (hf->modelDraft / hf->modelLength);
    const double q0 = 0.5 * 0.5 * rho * L * T * slender;
    const double *nu = k->nu, *omega = k->nu + 3, r = nu[5];
    fc_Wrench w = {{0}};
    for (int j = 0; j < 2; j++) {
        if (!(wettedRatio[j] > 0.0)) continue; /* a flying hull (H 22) */
        const double rj[3] = {hf->refX - g[0], (j ? 0.5 : -0.5) * hf->spacing - g[1], hf->refZ - g[2]};
        double wr[3];
        fc_Cross(omega, rj, wr);
        double uj = nu[0] + wr[0], vj = nu[1] + wr[1], Uj = hypot(uj, vj);
        double fn = fabs(uj) / sqrt(cfg->env.gravity * L);
        double ct = fc_ShipResistanceCoefficient(hf, cfg->env.gravity, L, cfg->env.waterViscosity, fn);
        double X = -ct * 0.5 * rho * wettedRest[j] * uj * fabs(uj) +
                   q0 * 0.5 * hf->Xvv * vj * vj; /* q0 carries the slenderness scale */
        double cubic = Uj > 1e-9 ? vj * vj * vj / Uj : 0.0;
        double Y = q0 * (hf->Yv * Uj * vj + hf->Yvvv * cubic / 6.0);
        double N = q0 * L * (hf->Nv * Uj * vj + hf->Nvvv * cubic / 6.0);
        if (hf->yawTerms) {
            Y += q0 * L * hf->Yr * Uj * r;
            N += q0 * L * L * hf->Nr * Uj * r;
        }
        const double F[3] = {wettedRatio[j] * X, wettedRatio[j] * Y, 0.0};
        double M[3];
        fc_Cross(rj, F, M);
        for (int i = 0; i < 3; i++) w.f[i] += F[i], w.f[3 + i] += M[i];
        w.f[5] += wettedRatio[j] * N;
    }
    return w;
}
