/* foilcat: composite mass properties of hull + wing + crew (docs/model.md#rigid-body, the
 * exact form of the paper's crew mass at G_crew, (H 11)). */
#include "fc_internal.h"

fc_MassProperties fc_MassCompose(const fc_MassComponent *components, int n)
{
    fc_MassProperties mp = {0};
    for (int i = 0; i < n; i++) {
        mp.mass += components[i].mass;
        for (int a = 0; a < 3; a++) mp.cg[a] += components[i].mass * components[i].cg[a];
    }
    if (!(mp.mass > 0.0)) return mp;
    for (int a = 0; a < 3; a++) mp.cg[a] /= mp.mass;

    /* Parallel-axis theorem (Huygens) about the composite G, with d the
     * component's CoG relative to G:
     * Ixx += m (dy^2 + dz^2), Iyy += m (dx^2 + dz^2), Izz += m (dx^2 + dy^2),
     * Ixz += m dx dz, Ixy += m dx dy, Iyz += m dy dz (products of inertia,
     * entering I_G with a minus sign). */
    for (int i = 0; i < n; i++) {
        const fc_MassComponent *c = &components[i];
        double dx = c->cg[0] - mp.cg[0], dy = c->cg[1] - mp.cg[1], dz = c->cg[2] - mp.cg[2];
        mp.inertia[0] += c->inertia[0] + c->mass * (dy * dy + dz * dz);
        mp.inertia[1] += c->inertia[1] + c->mass * (dx * dx + dz * dz);
        mp.inertia[2] += c->inertia[2] + c->mass * (dx * dx + dy * dy);
        mp.inertia[3] += c->inertia[3] + c->mass * dx * dz;
        mp.inertia[4] += c->mass * dx * dy;
        mp.inertia[5] += c->mass * dy * dz;
    }
    return mp;
}
