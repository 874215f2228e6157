/* foilcat: rigid-body equations at G (H 1-6, docs/model.md#rigid-body):
 * M nu_dot + C(nu) nu = tau, M = M_RB + M_A. */
#include "fc_internal.h"

static bool invert3(const fc_Mat3 *A, fc_Mat3 *inv)
{
    const double(*a)[3] = (const double(*)[3])A->m;
    double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    if (!(fabs(det) > 0.0) || !isfinite(det)) return false;
    double d = 1.0 / det;
    inv->m[0][0] = c00 * d;
    inv->m[1][0] = c01 * d;
    inv->m[2][0] = c02 * d;
    inv->m[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * d;
    inv->m[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * d;
    inv->m[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * d;
    inv->m[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * d;
    inv->m[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * d;
    inv->m[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * d;
    return true;
}

bool fc_RigidBodyInit(fc_RigidBody *rb, const fc_MassProperties *mp, const double added[6])
{
    double Ix = mp->inertia[0], Iy = mp->inertia[1], Iz = mp->inertia[2], Ixz = mp->inertia[3];
    double Ixy = mp->inertia[4], Iyz = mp->inertia[5];
    /* I_G = [[Ix, -Ixy, -Ixz], [-Ixy, Iy, -Iyz], [-Ixz, -Iyz, Iz]]: (H 4-6) for a
     * yacht symmetric about its centreplane (Ixy = Iyz = 0), the full tensor
     * when the crew sits on one hull */
    fc_Mat3 I = {{{Ix, -Ixy, -Ixz}, {-Ixy, Iy, -Iyz}, {-Ixz, -Iyz, Iz}}};
    rb->mass = mp->mass;
    rb->inertia = I;
    for (int i = 0; i < 6; i++) rb->added[i] = added ? added[i] : 0.0;
    for (int i = 0; i < 3; i++) rb->translational[i] = mp->mass + rb->added[i];
    rb->rotational = I;
    for (int i = 0; i < 3; i++) rb->rotational.m[i][i] += rb->added[3 + i];
    /* positive definite: the leading principal minors are positive (Sylvester) */
    double(*r)[3] = rb->rotational.m;
    if (!(rb->translational[0] > 0 && rb->translational[1] > 0 && rb->translational[2] > 0))
        return false;
    double minor2 = r[0][0] * r[1][1] - r[0][1] * r[1][0];
    double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                 r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
    if (!(r[0][0] > 0 && minor2 > 0 && det > 0)) return false;
    return invert3(&rb->rotational, &rb->rotationalInverse);
}

/* C(nu) nu = C_RB(nu) nu + C_A(nu) nu at G, with v1 = (u, v, w), v2 = (p, q, r):
 * rigid body: (m v2 x v1, v2 x I v2);
 * diagonal added mass (Fossen's C_A, skew-symmetric, energy-conserving):
 * (v2 x A11 v1, v1 x A11 v1 + v2 x A22 v2). */
static void coriolis(const fc_RigidBody *rb, const double nu[6], double c[6])
{
    const double *v1 = nu, *v2 = nu + 3;
    double mv1[3], Iv2[3], t[3];
    for (int i = 0; i < 3; i++) mv1[i] = rb->translational[i] * v1[i];
    fc_Cross(v2, mv1, c); /* (m + A) v1 in the rotating frame */
    fc_MatVec(&rb->rotational, v2, Iv2);
    fc_Cross(v2, Iv2, c + 3);
    double a1[3] = {rb->added[0] * v1[0], rb->added[1] * v1[1], rb->added[2] * v1[2]};
    fc_Cross(v1, a1, t); /* Munk moment */
    for (int i = 0; i < 3; i++) c[3 + i] += t[i];
}

void fc_RigidBodyAcceleration(const fc_RigidBody *rb, const double nu[6], const fc_Wrench *tau,
                              double nuDot[6])
{
    double c[6];
    coriolis(rb, nu, c);
    for (int i = 0; i < 3; i++) nuDot[i] = (tau->f[i] - c[i]) / rb->translational[i];
    double rhs[3] = {tau->f[3] - c[3], tau->f[4] - c[4], tau->f[5] - c[5]};
    fc_MatVec(&rb->rotationalInverse, rhs, nuDot + 3);
}

double fc_RigidBodyCoriolisSurge(const fc_RigidBody *rb, const double nu[6])
{
    double c[6];
    coriolis(rb, nu, c);
    return c[0];
}

double fc_RigidBodyKineticEnergy(const fc_RigidBody *rb, const double nu[6])
{
    double e = 0.0, Iw[3];
    for (int i = 0; i < 3; i++) e += rb->translational[i] * nu[i] * nu[i];
    fc_MatVec(&rb->rotational, nu + 3, Iw);
    e += fc_Dot(nu + 3, Iw);
    return 0.5 * e;
}
