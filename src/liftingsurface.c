/* foilcat: the lifting-surface strip model (docs/model.md#lifting-surfaces, H 23-29). */
#include "liftingsurface.h"

#define PI 3.14159265358979323846
#define STALL_SHARPNESS 100.0 /* [1/rad]: the blend goes from 0.1 to 0.9 over +-1.3 deg */

double fc_LiftSlope(const fc_Section *s, double AR)
{
    double x = s->liftSlope / (PI * AR);
    if (AR >= 4.0) return s->liftSlope / (1.0 + x);   /* Prandtl */
    return s->liftSlope / (sqrt(1.0 + x * x) + x);    /* Helmbold */
}

/* weight of the stalled (flat-plate) model at alpha [0..1] */
static double stalled(const fc_Section *s, double alpha)
{
    double a = fabs(alpha);
    return 1.0 / (1.0 + exp(-STALL_SHARPNESS * (a - s->stallAngle)));
}

double fc_LiftCoefficient(const fc_Section *s, double AR, double alpha)
{
    double w = stalled(s, alpha), sa = sin(alpha);
    double attached = fc_LiftSlope(s, AR) * alpha;
    double plate = 2.0 * sa * cos(alpha); /* C_N cos alpha, C_N = 2 sin alpha normal to the plate */
    return (1.0 - w) * attached + w * plate;
}

double fc_DragCoefficient(const fc_Section *s, double AR, double alpha)
{
    double w = stalled(s, alpha), sa = sin(alpha);
    double cl = fc_LiftSlope(s, AR) * alpha;
    return s->cd0 + (1.0 - w) * cl * cl / (PI * s->oswald * AR) + w * 2.0 * sa * sa;
}

double fc_FreeSurfaceFactor(double h, double c, double U, double g)
{
    if (!(h > 0.0)) return 0.5; /* at the surface (only reached through the limit) */
    double r = h / c, r2 = 16.0 * r * r;
    double fInf = (1.0 + r2) / (2.0 + r2);
    double f0 = fmin(1.0 + 1.0 / r2, 2.0);
    double fn = U / sqrt(g * h), fnHigh = 10.0 / sqrt(r);
    double x = fmin(fn / fnHigh, 1.0);
    double s = x * x * (3.0 - 2.0 * x); /* smoothstep: C1 at both ends */
    return f0 + (fInf - f0) * s;
}

/* v rotated about the unit axis a by angle (Rodrigues) */
static void rotate(const double v[3], const double a[3], double angle, double out[3])
{
    double c = cos(angle), s = sin(angle), axv[3];
    fc_Cross(a, v, axv);
    double d = fc_Dot(a, v) * (1.0 - c);
    for (int i = 0; i < 3; i++) out[i] = v[i] * c + axv[i] * s + a[i] * d;
}

fc_Surface fc_SurfaceTurned(const fc_Surface *s, const double axis[3], double angle)
{
    fc_Surface t = *s;
    rotate(s->span, axis, angle, t.span);
    rotate(s->axis, axis, angle, t.axis);
    rotate(s->chord, axis, angle, t.chord);
    return t;
}

fc_Wrench fc_SurfaceWrench(const fc_Surface *s, double angle, const fc_Kinematics *k, const fc_Waves *waves,
                           const fc_Environment *env, double *wet)
{
    fc_Wrench w = {{0}};
    const double *nu = k->nu, *omega = k->nu + 3;
    const double ds = s->length / s->strips, area = ds * s->chordLength;
    const double AR = s->length / s->chordLength;
    double chord[3];
    rotate(s->chord, s->axis, angle, chord);
    double wetTotal = 0.0;
    for (int i = 0; i < s->strips; i++) {
        double r[3], ends[2][3], depth[2];
        for (int j = 0; j < 3; j++) {
            r[j] = s->root[j] + s->span[j] * (i + 0.5) * ds;
            ends[0][j] = s->root[j] + s->span[j] * i * ds;
            ends[1][j] = s->root[j] + s->span[j] * (i + 1) * ds;
        }
        /* submergence h = eta(x, y) - z of the strip's ends and centre */
        for (int e = 0; e < 2; e++) {
            double p[3];
            fc_MatVec(&k->R, ends[e], p);
            depth[e] = fc_WaveElevation(waves, k->eta[0] + p[0], k->eta[1] + p[1], k->t) - (k->eta[2] + p[2]);
        }
        double fraction;
        if (depth[0] >= 0.0 && depth[1] >= 0.0)
            fraction = 1.0;
        else if (depth[0] <= 0.0 && depth[1] <= 0.0)
            fraction = 0.0;
        else
            fraction = fmax(depth[0], depth[1]) / fabs(depth[0] - depth[1]);
        wetTotal += fraction;
        if (fraction <= 0.0) continue;
        double pE[3];
        fc_MatVec(&k->R, r, pE);
        for (int j = 0; j < 3; j++) pE[j] += k->eta[j];
        /* relative water velocity V = v_water - (v + omega x r), normal to the span */
        double vw[3] = {0, 0, 0}, vwB[3], wr[3], V[3];
        fc_WaveVelocity(waves, pE[0], pE[1], pE[2], k->t, vw);
        fc_MatTVec(&k->R, vw, vwB);
        fc_Cross(omega, r, wr);
        for (int j = 0; j < 3; j++) V[j] = vwB[j] - (nu[j] + wr[j]);
        double along = fc_Dot(V, s->span);
        for (int j = 0; j < 3; j++) V[j] -= along * s->span[j];
        double U = sqrt(fc_Dot(V, V));
        if (!(U > 1e-9)) continue;
        double d[3] = {-V[0] / U, -V[1] / U, -V[2] / U}; /* the strip's motion through the water */
        double dxc[3], lift[3];
        fc_Cross(d, chord, dxc);
        double alpha = atan2(fc_Dot(dxc, s->axis), fc_Dot(d, chord));
        fc_Cross(s->axis, d, lift); /* unit: axis is normal to d */
        double h = 0.5 * (depth[0] + depth[1]);
        double f = fc_FreeSurfaceFactor(fmax(h, 1e-6), s->chordLength, U, env->gravity);
        double q = 0.5 * env->waterDensity * U * U * area * fraction; /* (H 23-24) [N] */
        double L = q * f * fc_LiftCoefficient(&s->section, AR, alpha), D = q * fc_DragCoefficient(&s->section, AR, alpha);
        double F[3], M[3];
        for (int j = 0; j < 3; j++) F[j] = L * lift[j] - D * d[j];
        fc_Cross(r, F, M);
        for (int j = 0; j < 3; j++) w.f[j] += F[j], w.f[3 + j] += M[j];
    }
    if (wet) *wet = wetTotal / s->strips;
    return w;
}
