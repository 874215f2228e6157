/* foilcat: calm-water resistance coefficient of the hull, the Delft 372 tank
 * data taken to full scale by the ITTC-1978 method (docs/model.md#hull-forces;
 * H 19 is the term it fills).
 *
 * The tank table gives the model's total resistance R_T,m at Froude numbers
 * Fn = U / sqrt(g L), turned on load into C_T,m = R_T,m / (1/2 rho_m S_m U_m^2)
 * (config.c). At equal Fn the wave-making part C_T - (1 + k) C_F is the same
 * for model and ship (Froude's hypothesis, ITTC-1978); the friction part is
 * not, because the Reynolds numbers differ by an order of magnitude:
 *   C_T,ship(Fn) = C_T,m(Fn) - (1 + k) (C_F(Re_m) - C_F(Re_s))
 * with the ITTC-1957 model-ship correlation line
 *   C_F(Re) = 0.075 / (log10 Re - 2)^2,
 * Re_m = Fn sqrt(g L_m) L_m / nu_m (the model's waterline length, the tank's
 * fresh water) and Re_s = U L_s / nu_s (the yacht's waterline length, sea
 * water), 1 + k the form factor. No roughness or air allowance: the yacht's
 * faired hull is taken as hydraulically smooth and its windage is the wing's
 * own wrench. Below and above the table's Froude numbers C_T,m is held at
 * its end values, and the friction correction with it (evaluated at the end
 * point's Fn and the matching ship speed), so that the ship's C_T is held
 * there as well: R grows as U^2 beyond the table. */
#include "fc_internal.h"

double fc_FrictionCoefficientITTC57(double re)
{
    /* the correlation line is meant for turbulent flow, Re of 1e5 and more;
     * below it is held at its value there, away from its pole at Re = 100 */
    double l = log10(fmax(re, 1e5)) - 2.0;
    return 0.075 / (l * l);
}

/* the table's C_T,m at fn, and the Froude number it was read at (fn held
 * within the table's range) */
static double modelCoefficient(const fc_HullForcesConfig *hf, double fn, double *fnTable)
{
    const int n = hf->nResistance;
    if (fn <= hf->resistanceFn[0]) {
        *fnTable = hf->resistanceFn[0];
        return hf->resistanceCT[0];
    }
    if (fn >= hf->resistanceFn[n - 1]) {
        *fnTable = hf->resistanceFn[n - 1];
        return hf->resistanceCT[n - 1];
    }
    int i = 1;
    while (hf->resistanceFn[i] < fn) i++;
    double s = (fn - hf->resistanceFn[i - 1]) / (hf->resistanceFn[i] - hf->resistanceFn[i - 1]);
    *fnTable = fn;
    return hf->resistanceCT[i - 1] + s * (hf->resistanceCT[i] - hf->resistanceCT[i - 1]);
}

double fc_HullResistanceCoefficient(const fc_HullForcesConfig *hf, double fn)
{
    double fnTable;
    return modelCoefficient(hf, fn, &fnTable);
}

double fc_ShipResistanceCoefficient(const fc_HullForcesConfig *hf, double gravity, double length,
                                    double viscosity, double fn)
{
    double fnTable;
    double ctModel = modelCoefficient(hf, fn, &fnTable);
    double Lm = hf->modelLength;
    double reModel = fnTable * sqrt(gravity * Lm) * Lm / hf->modelViscosity;
    double reShip = fnTable * sqrt(gravity * length) * hf->waterlineLength / viscosity;
    return ctModel - hf->formFactor * (fc_FrictionCoefficientITTC57(reModel) - fc_FrictionCoefficientITTC57(reShip));
}
