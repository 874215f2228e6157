/* foilcat: building the hull (mesh in body coordinates, bounding-volume
 * hierarchy with surface integrals) and what follows from it at static
 * equilibrium (docs/model.md#hydrostatics): the equilibrium pose (bisection in heave, then
 * KINSOL in heave, roll and pitch), the linear stiffness (central
 * differences of the exact generalised restoring forces) and S_w0. */
#include <stdlib.h>
#include <string.h>

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "hull.h"

/* Facets per leaf: at most this many, and a multiple of 4 but in the last
 * leaf, so that the kernels take a leaf four facets at a time. */
#define LEAF_SIZE 16

static const double SPLIT_WEIGHT[3] = {0.05, 0.05, 1.0};

/* ------------------------------------------------------------ hierarchy */

typedef fc_SortItem SortItem;

static bool itemLess(const SortItem *a, const SortItem *b)
{
    return a->key < b->key || (a->key == b->key && a->tri < b->tri); /* a total order: deterministic */
}

static void swapItems(SortItem *a, SortItem *b)
{
    SortItem t = *a;
    *a = *b;
    *b = t;
}

/* The median of medians of a[lo .. hi] moved to a[at]: the median of each
 * group of five, these medians to the front, then the median of those
 * (selected with the same worst case). At least 3/10 of the items are on
 * either side of it, so that a partition about it leaves at most 7/10. */
static void medianOfMedians(SortItem *a, int lo, int hi, int at, long *work)
{
    int g = 0;
    for (int s = lo; s <= hi; s += 5) {
        const int e = s + 4 <= hi ? s + 4 : hi;
        for (int i = s + 1; i <= e; i++) /* insertion sort of the group */
            for (int j = i; j > s && itemLess(&a[j], &a[j - 1]); j--) swapItems(&a[j], &a[j - 1]);
        swapItems(&a[lo + g++], &a[s + (e - s) / 2]);
    }
    fc_HullSelect(a + lo, g, g / 2, true, work);
    swapItems(&a[lo + g / 2], &a[at]);
}

void fc_HullSelect(SortItem *a, int n, int k, bool medians, long *work)
{
    int lo = 0, hi = n - 1, checked = n, rounds = 0;
    while (hi > lo) {
        if (work) *work += hi - lo + 1;
        const int mid = lo + (hi - lo) / 2;
        if (!medians) { /* the median of three */
            if (itemLess(&a[mid], &a[lo])) swapItems(&a[mid], &a[lo]);
            if (itemLess(&a[hi], &a[lo])) swapItems(&a[hi], &a[lo]);
            if (itemLess(&a[hi], &a[mid])) swapItems(&a[hi], &a[mid]);
        } else {
            medianOfMedians(a, lo, hi, mid, work);
        }
        const SortItem pivot = a[mid];
        int i = lo, j = hi;
        while (i <= j) {
            while (itemLess(&a[i], &pivot)) i++;
            while (itemLess(&pivot, &a[j])) j--;
            if (i <= j) swapItems(&a[i++], &a[j--]);
        }
        /* a[lo .. j] <= pivot <= a[i .. hi], a[j + 1 .. i - 1] == pivot */
        if (k <= j)
            hi = j;
        else if (k >= i)
            lo = i;
        else
            return;
        /* every two rounds of median of three must leave at most 3/4 of the
         * range (so that they add up to at most 8 n); if not, medians of
         * medians from then on (at most 10 n more) */
        if (!medians && ++rounds % 2 == 0) {
            const int size = hi - lo + 1;
            medians = 4L * size > 3L * checked;
            checked = size;
        }
    }
}

/* Unit outward normal, area and edge midpoints (m[j] joins vertices j and
 * j + 1) of facet j of the mesh; returns the area. */
static double facetGeometry(const fc_Mesh *mesh, int j, double n[3], double m[3][3])
{
    const int *ix = mesh->tri[j];
    const double *a = mesh->vert[ix[0]], *b = mesh->vert[ix[1]], *c = mesh->vert[ix[2]];
    double ab[3], ac[3], x[3];
    for (int i = 0; i < 3; i++) ab[i] = b[i] - a[i], ac[i] = c[i] - a[i];
    fc_Cross(ab, ac, x);
    const double len = sqrt(fc_Dot(x, x));
    for (int i = 0; i < 3; i++) {
        n[i] = len > 0.0 ? x[i] / len : 0.0;
        m[0][i] = 0.5 * (a[i] + b[i]);
        m[1][i] = 0.5 * (b[i] + c[i]);
        m[2][i] = 0.5 * (c[i] + a[i]);
    }
    return 0.5 * len;
}

static void triangleIntegrals(const fc_Hull *h, int t, fc_SurfaceIntegrals *si)
{
    memset(si, 0, sizeof *si);
    const int *ix = h->mesh.tri[t];
    const double *a = h->mesh.vert[ix[0]], *b = h->mesh.vert[ix[1]], *c = h->mesh.vert[ix[2]];
    double n[3], m[3][3], rbar[3];
    const double A = facetGeometry(&h->mesh, t, n, m);
    for (int i = 0; i < 3; i++) rbar[i] = (a[i] + b[i] + c[i]) / 3.0;
    double Q[3][3] = {{0}}; /* integral r r^T dA, exact by the midpoint rule */
    for (int q = 0; q < 3; q++)
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) Q[i][j] += A / 3.0 * m[q][i] * m[q][j];
    const double N[3][3] = {{0, -n[2], n[1]}, {n[2], 0, -n[0]}, {-n[1], n[0], 0}}; /* [n]x */
    double rxn[3];
    fc_Cross(rbar, n, rxn);
    for (int i = 0; i < 3; i++) {
        si->S1[i] = n[i] * A;
        si->T1[i] = A * rxn[i];
        for (int j = 0; j < 3; j++) {
            si->S2[i][j] = n[i] * A * rbar[j];
            double s = 0.0;
            for (int l = 0; l < 3; l++) s += N[i][l] * Q[l][j];
            si->P[i][j] = -s;
        }
    }
    si->area = A;
}

static void addIntegralsTo(fc_SurfaceIntegrals *acc, const fc_SurfaceIntegrals *si)
{
    for (int i = 0; i < 3; i++) {
        acc->S1[i] += si->S1[i];
        acc->T1[i] += si->T1[i];
        for (int j = 0; j < 3; j++) acc->S2[i][j] += si->S2[i][j], acc->P[i][j] += si->P[i][j];
    }
    acc->area += si->area;
}

/* Builds node `self` over items[first .. first + count); `axis` is its
 * parent's split axis, which orders a leaf's facets. */
static void buildNode(fc_Hull *h, SortItem *items, double (*centroid)[3], int self, int first, int count, int axis)
{
    fc_BvhNode *nd = &h->node[self];
    nd->first = first;
    nd->count = count;
    nd->child = -1;
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    double clo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, chi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (int j = first; j < first + count; j++) {
        int t = items[j].tri;
        for (int c = 0; c < 3; c++) {
            const double *v = h->mesh.vert[h->mesh.tri[t][c]];
            for (int i = 0; i < 3; i++) lo[i] = fmin(lo[i], v[i]), hi[i] = fmax(hi[i], v[i]);
        }
        for (int i = 0; i < 3; i++) clo[i] = fmin(clo[i], centroid[t][i]), chi[i] = fmax(chi[i], centroid[t][i]);
    }
    /* centre and half-extents whose box holds [lo, hi] exactly */
    for (int i = 0; i < 3; i++) {
        double c = 0.5 * (lo[i] + hi[i]), e = 0.5 * (hi[i] - lo[i]);
        while (c - e > lo[i] || c + e < hi[i]) e = nextafter(e, HUGE_VAL);
        nd->c[i] = c;
        nd->h[i] = e;
    }
    if (count <= LEAF_SIZE) {
        for (int j = first; j < first + count; j++) items[j].key = centroid[items[j].tri][axis];
        for (int j = first + 1; j < first + count; j++) /* insertion sort of a few */
            for (int i = j; i > first && itemLess(&items[i], &items[i - 1]); i--) swapItems(&items[i], &items[i - 1]);
        return;
    }
    /* Split across the direction in which the box matters most: a node costs
     * a descent when its extent along the earth vertical straddles the
     * surface, and that extent is dz + |theta| dx + |phi| dy for pitch theta
     * and roll phi; SPLIT_WEIGHT stands for the small angles of a floating
     * yacht. Slabs thin in z keep fully wet and fully dry groups apart. The
     * first child takes the multiple of 4 nearest to half the facets. */
    double best = -1.0;
    for (int i = 0; i < 3; i++) {
        double e = (chi[i] - clo[i]) * SPLIT_WEIGHT[i];
        if (e > best) best = e, axis = i;
    }
    for (int j = first; j < first + count; j++) items[j].key = centroid[items[j].tri][axis];
    const int half = (count + 4) / 8 * 4;
    fc_HullSelect(items + first, count, half, false, NULL);
    const int left = h->nnode;
    h->nnode += 2;
    nd->child = left;
    buildNode(h, items, centroid, left, first, half, axis);
    buildNode(h, items, centroid, left + 1, first + half, count - half, axis);
}

/* Facets into leaf order, vertices numbered by first use in that order. */
static bool reorderMesh(fc_Hull *h, const SortItem *items)
{
    fc_Mesh *m = &h->mesh;
    const int nt = m->ntri, nv = m->nvert;
    int(*tri)[3] = malloc((size_t)nt * sizeof *tri);
    int *shell = malloc((size_t)nt * sizeof *shell), *map = malloc((size_t)nv * sizeof *map);
    double(*vert)[3] = malloc((size_t)nv * sizeof *vert);
    bool ok = tri && shell && map && vert;
    if (ok) {
        for (int i = 0; i < nv; i++) map[i] = -1;
        int next = 0;
        for (int j = 0; j < nt; j++) {
            const int t = items[j].tri;
            shell[j] = m->shell[t];
            for (int c = 0; c < 3; c++) {
                int v = m->tri[t][c];
                if (map[v] < 0) map[v] = next++;
                tri[j][c] = map[v];
            }
        }
        for (int i = 0; i < nv; i++)
            if (map[i] < 0) map[i] = next++; /* used by no facet */
        for (int i = 0; i < nv; i++) memcpy(vert[map[i]], m->vert[i], sizeof vert[0]);
        free(m->tri), free(m->shell), free(m->vert);
        m->tri = tri, m->shell = shell, m->vert = vert;
        tri = NULL, shell = NULL, vert = NULL;
    }
    free(map), free(vert), free(shell), free(tri);
    return ok;
}

static int compareInt(const void *a, const void *b)
{
    const int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

/* Each node's own vertices and each leaf's borrowed ones (hull.h).
 * Vertices are numbered by first use in leaf order, so a leaf's own ones
 * are those above all earlier leaves', and its borrowed ones those below. */
static bool vertexRanges(fc_Hull *h)
{
    const fc_Mesh *m = &h->mesh;
    int *leafAt = malloc((size_t)m->ntri * sizeof *leafAt);
    if (!leafAt) return false;
    for (int k = 0; k < h->nnode; k++)
        if (h->node[k].child < 0) leafAt[h->node[k].first] = k;
    int next = 0;
    for (int j = 0; j < m->ntri; j += h->node[leafAt[j]].count) { /* leaves in leaf order */
        fc_BvhNode *nd = &h->node[leafAt[j]];
        nd->vfirst = next;
        for (int jj = nd->first; jj < nd->first + nd->count; jj++)
            for (int c = 0; c < 3; c++)
                if (m->tri[jj][c] >= next) next = m->tri[jj][c] + 1;
        nd->vcount = next - nd->vfirst;
    }
    /* each leaf's borrowed vertices: those its facets use below its own */
    h->borrowed = malloc((3 * (size_t)m->ntri + 1) * sizeof *h->borrowed);
    h->borrowedStart = calloc((size_t)h->nnode + 1, sizeof *h->borrowedStart);
    if (!h->borrowed || !h->borrowedStart) {
        free(leafAt);
        return false;
    }
    int *count = h->borrowedStart + 1, nb = 0; /* count[k]: node k's, summed below */
    for (int j = 0; j < m->ntri; j += h->node[leafAt[j]].count) { /* the leaves' lists, in leaf order */
        const int k = leafAt[j], b0 = nb;
        const fc_BvhNode *nd = &h->node[k];
        for (int jj = nd->first; jj < nd->first + nd->count; jj++)
            for (int c = 0; c < 3; c++)
                if (m->tri[jj][c] < nd->vfirst) h->borrowed[nb++] = m->tri[jj][c];
        qsort(h->borrowed + b0, (size_t)(nb - b0), sizeof *h->borrowed, compareInt);
        int u = b0;
        for (int i = b0; i < nb; i++)
            if (u == b0 || h->borrowed[i] != h->borrowed[u - 1]) h->borrowed[u++] = h->borrowed[i];
        nb = u;
        count[k] = nb - b0;
    }
    /* the lists lie in leaf order; node numbers are not in leaf order: move
     * each leaf's list to where the start array puts it */
    int *sorted = malloc(((size_t)nb + 1) * sizeof *sorted);
    if (!sorted) {
        free(leafAt);
        return false;
    }
    for (int k = 0; k < h->nnode; k++) h->borrowedStart[k + 1] += h->borrowedStart[k];
    for (int j = 0, at = 0; j < m->ntri; j += h->node[leafAt[j]].count) {
        const int k = leafAt[j], n = h->borrowedStart[k + 1] - h->borrowedStart[k];
        memcpy(sorted + h->borrowedStart[k], h->borrowed + at, (size_t)n * sizeof *sorted);
        at += n;
    }
    free(h->borrowed);
    h->borrowed = sorted;
    free(leafAt);
    /* children come after their parent: ranges bottom-up */
    for (int k = h->nnode - 1; k >= 0; k--) {
        fc_BvhNode *nd = &h->node[k];
        if (nd->child >= 0) {
            nd->vfirst = h->node[nd->child].vfirst;
            nd->vcount = h->node[nd->child].vcount + h->node[nd->child + 1].vcount;
        }
    }
    return true;
}

/* The kernels' arrays (hull.h), in one allocation. */
static bool kernelArrays(fc_Hull *h)
{
    const fc_Mesh *m = &h->mesh;
    const int np = h->nfacetPad = (m->ntri + 3) / 4 * 4, nv = h->nvertPad = (m->nvert + 3) / 4 * 4 + 8;
    const size_t nd = 23 * (size_t)np + 9 * (size_t)nv;
    h->block = calloc(1, nd * sizeof(double) + 3 * (size_t)np * sizeof(int));
    if (!h->block) return false;
    double *d = h->block;
    fc_FacetArrays *f = &h->f;
    fc_VertexArrays *va = &h->v;
    for (int c = 0; c < 3; c++) f->x[c] = d, f->y[c] = d + np, f->z[c] = d + 2 * np, d += 3 * np;
    for (int i = 0; i < 3; i++) f->an3[i] = d, d += np;
    for (int c = 0; c < 3; c++)
        for (int i = 0; i < 3; i++) f->V[c][i] = d, d += np;
    f->area = d, d += np;
    f->shell = d, d += np;
    va->x = d, va->y = d + nv, va->z = d + 2 * nv, d += 3 * nv;
    for (int i = 0; i < 3; i++) va->W[i] = d, va->U[i] = d + 3 * nv, d += nv;
    d += 3 * nv;
    int *ip = (int *)d;
    for (int c = 0; c < 3; c++) f->vi[c] = ip, ip += np;

    for (int v = 0; v < m->nvert; v++) va->x[v] = m->vert[v][0], va->y[v] = m->vert[v][1], va->z[v] = m->vert[v][2];
    for (int j = 0; j < m->ntri; j++) {
        const int *ix = m->tri[j];
        double n[3], mid[3][3];
        const double A = facetGeometry(m, j, n, mid);
        for (int i = 0; i < 3; i++) f->an3[i][j] = A / 3.0 * n[i];
        f->area[j] = A;
        f->shell[j] = m->shell[j];
        for (int cc = 0; cc < 3; cc++) {
            const double *p = m->vert[ix[cc]];
            f->x[cc][j] = p[0], f->y[cc][j] = p[1], f->z[cc][j] = p[2];
            f->vi[cc][j] = ix[cc];
            /* midpoint cc joins vertices cc and cc + 1: vertex cc touches midpoints cc and cc - 1 */
            double msum[3], V[3];
            for (int i = 0; i < 3; i++) msum[i] = (A / 6.0) * (mid[cc][i] + mid[(cc + 2) % 3][i]);
            fc_Cross(msum, n, V);
            for (int i = 0; i < 3; i++) {
                f->V[cc][i][j] = V[i];
                va->W[i][ix[cc]] += f->an3[i][j];
                va->U[i][ix[cc]] += V[i];
            }
        }
    }
    return true;
}

static bool buildHierarchy(fc_Hull *h)
{
    const int nt = h->mesh.ntri, ns = h->mesh.nshell;
    SortItem *items = malloc((size_t)nt * sizeof *items);
    double(*centroid)[3] = malloc((size_t)nt * sizeof *centroid);
    h->node = calloc((size_t)(2 * nt + 1), sizeof *h->node);
    bool ok = items && centroid && h->node;
    if (ok) {
        for (int t = 0; t < nt; t++) {
            items[t].tri = t;
            for (int i = 0; i < 3; i++)
                centroid[t][i] = (h->mesh.vert[h->mesh.tri[t][0]][i] + h->mesh.vert[h->mesh.tri[t][1]][i] +
                                  h->mesh.vert[h->mesh.tri[t][2]][i]) / 3.0;
        }
        h->nnode = 1;
        buildNode(h, items, centroid, 0, 0, nt, 0);
        ok = reorderMesh(h, items) && vertexRanges(h) && kernelArrays(h);
    }
    if (ok) {
        h->integral = calloc((size_t)h->nnode, sizeof *h->integral);
        h->shellArea = calloc((size_t)h->nnode * (size_t)ns, sizeof *h->shellArea);
        ok = h->integral && h->shellArea;
    }
    if (ok) {
        /* children are always created after their parent: sum bottom-up */
        for (int k = h->nnode - 1; k >= 0; k--) {
            fc_BvhNode *nd = &h->node[k];
            if (nd->child < 0) {
                nd->shell = h->mesh.shell[nd->first];
                for (int j = nd->first; j < nd->first + nd->count; j++) {
                    fc_SurfaceIntegrals si;
                    triangleIntegrals(h, j, &si);
                    addIntegralsTo(&h->integral[k], &si);
                    h->shellArea[k * ns + h->mesh.shell[j]] += si.area;
                    if (h->mesh.shell[j] != nd->shell) nd->shell = -1;
                }
            } else {
                const int a = nd->child, b = nd->child + 1;
                nd->shell = h->node[a].shell == h->node[b].shell ? h->node[a].shell : -1;
                for (int c = a; c <= b; c++) {
                    addIntegralsTo(&h->integral[k], &h->integral[c]);
                    for (int s = 0; s < ns; s++) h->shellArea[k * ns + s] += h->shellArea[c * ns + s];
                }
            }
        }
    }
    free(centroid);
    free(items);
    return ok;
}

/* ------------------------------------------------------------ workspace */

fc_HydroWorkspace *fc_HydroWorkspaceCreate(const fc_Hull *hull)
{
    fc_HydroWorkspace *ws = calloc(1, sizeof *ws);
    if (!ws) return NULL;
    ws->nvert = hull->nvertPad;
    ws->stamp = calloc((size_t)ws->nvert, sizeof *ws->stamp);
    ws->eta = calloc((size_t)ws->nvert, sizeof *ws->eta);
    ws->q = calloc((size_t)ws->nvert, sizeof *ws->q);
    ws->listSize = 5 * (hull->nnode + 4);
    ws->list = malloc((size_t)ws->listSize * sizeof *ws->list);
    if (!ws->stamp || !ws->eta || !ws->q || !ws->list) {
        fc_HydroWorkspaceDestroy(ws);
        return NULL;
    }
    return ws;
}

void fc_HydroWorkspaceDestroy(fc_HydroWorkspace *ws)
{
    if (!ws) return;
    free(ws->list);
    free(ws->q);
    free(ws->eta);
    free(ws->stamp);
    free(ws);
}

/* ------------------------------------------------------------ equilibrium */

typedef struct {
    const fc_Hull *hull;
    fc_HydroWorkspace *ws;
    fc_Waves calm;
    double rho, g, mass, length;
} Statics;

/* Generalised restoring forces Q = (F_z in E, Q_phi, Q_theta) of gravity and
 * hydrostatics at (z, phi, theta), psi = 0, conjugate to (z, phi, theta):
 * the body moments are tau = T^T (Q_phi, Q_theta, Q_psi). */
static void generalisedForces(Statics *st, double z, double phi, double theta, double Q[3], double *wetted,
                              double *wettedShell)
{
    fc_Pose pose = {{0.0, 0.0, z}, fc_RotationEB(phi, theta, 0.0)};
    fc_HydroResult r;
    fc_HydrostaticsNonlinear(st->hull, &pose, &st->calm, st->rho, st->g, 0.0, false, st->ws, &r);
    double fE[3];
    fc_MatVec(&pose.R, r.hydrostatic.f, fE);
    Q[0] = fE[2] - st->mass * st->g;
    Q[1] = r.hydrostatic.f[3];
    Q[2] = (r.hydrostatic.f[4] - sin(phi) * tan(theta) * Q[1]) / cos(phi);
    if (wetted) *wetted = r.wetted;
    if (wettedShell) memcpy(wettedShell, r.wettedShell, sizeof r.wettedShell);
}

static int kinResidual(N_Vector u, N_Vector f, void *user)
{
    Statics *st = user;
    const double *x = N_VGetArrayPointer(u);
    double *r = N_VGetArrayPointer(f), Q[3];
    if (!(fabs(x[1]) < 1.2 && fabs(x[2]) < 1.2)) return 1; /* recoverable: outside the sensible range */
    generalisedForces(st, x[0], x[1], x[2], Q, NULL, NULL);
    const double W = st->mass * st->g, WL = W * st->length;
    r[0] = Q[0] / W;
    r[1] = Q[1] / WL;
    r[2] = Q[2] / WL;
    return 0;
}

static void kinErr(int code, const char *module, const char *function, char *msg, void *user)
{
    (void)code, (void)module, (void)function, (void)msg, (void)user; /* reported through the return flag */
}

#define CHECK_KIN(call, what)                                                                  \
    do {                                                                                       \
        int flag_ = (call);                                                                    \
        if (flag_ < 0) {                                                                       \
            fc_SetError(err, errSize, "%s: equilibrium: %s failed (%d)", name, what, flag_);  \
            goto done;                                                                         \
        }                                                                                      \
    } while (0)

static bool solveEquilibrium(Statics *st, const char *name, double x[3], char *err, size_t errSize)
{
    /* 1. heave alone by bisection: buoyancy falls monotonically with z from
     *    the fully submerged box top to the dry box bottom */
    const fc_Mesh *m = &st->hull->mesh;
    double lo = -m->hi[2] - 1e-9, hi = -m->lo[2] + 1e-9, Q[3];
    generalisedForces(st, lo, 0.0, 0.0, Q, NULL, NULL);
    if (!(Q[0] > 0.0)) {
        fc_SetError(err, errSize, "%s: the hull cannot float this mass: fully submerged it displaces %.6g kg, the yacht weighs %.6g kg",
                    name, (Q[0] + st->mass * st->g) / st->g, st->mass);
        return false;
    }
    for (int it = 0; it < 200 && hi - lo > 1e-15 * fmax(1.0, fabs(hi)); it++) {
        double mid = 0.5 * (lo + hi);
        generalisedForces(st, mid, 0.0, 0.0, Q, NULL, NULL);
        if (Q[0] > 0.0)
            lo = mid;
        else
            hi = mid;
    }
    x[0] = 0.5 * (lo + hi);
    x[1] = x[2] = 0.0;

    /* 2. heave, roll and pitch together (KINSOL, Newton with line search) */
    bool ok = false;
    SUNContext ctx = NULL;
    N_Vector u = NULL, scale = NULL;
    SUNMatrix J = NULL;
    SUNLinearSolver LS = NULL;
    void *mem = NULL;
    CHECK_KIN(SUNContext_Create(NULL, &ctx), "SUNContext_Create");
    u = N_VNew_Serial(3, ctx);
    scale = N_VNew_Serial(3, ctx);
    J = SUNDenseMatrix(3, 3, ctx);
    if (!u || !scale || !J) {
        fc_SetError(err, errSize, "%s: equilibrium: out of memory", name);
        goto done;
    }
    LS = SUNLinSol_Dense(u, J, ctx);
    mem = KINCreate(ctx);
    if (!LS || !mem) {
        fc_SetError(err, errSize, "%s: equilibrium: out of memory", name);
        goto done;
    }
    memcpy(N_VGetArrayPointer(u), x, 3 * sizeof(double));
    N_VConst(1.0, scale);
    CHECK_KIN(KINSetErrHandlerFn(mem, kinErr, NULL), "KINSetErrHandlerFn");
    CHECK_KIN(KINInit(mem, kinResidual, u), "KINInit");
    CHECK_KIN(KINSetUserData(mem, st), "KINSetUserData");
    CHECK_KIN(KINSetLinearSolver(mem, LS, J), "KINSetLinearSolver");
    CHECK_KIN(KINSetFuncNormTol(mem, 1e-13), "KINSetFuncNormTol");
    CHECK_KIN(KINSetScaledStepTol(mem, 1e-15), "KINSetScaledStepTol");
    CHECK_KIN(KINSetNumMaxIters(mem, 100), "KINSetNumMaxIters");
    CHECK_KIN(KINSetMaxSetupCalls(mem, 1), "KINSetMaxSetupCalls"); /* fresh Jacobian each iteration */
    int flag = KINSol(mem, u, KIN_LINESEARCH, scale, scale);
    if (flag < 0) {
        fc_SetError(err, errSize, "%s: no static equilibrium found in heave, roll and pitch (KINSol %d)", name, flag);
        goto done;
    }
    memcpy(x, N_VGetArrayPointer(u), 3 * sizeof(double));
    ok = true;
done:
    /* reverse order of creation */
    if (mem) KINFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (J) SUNMatDestroy(J);
    if (scale) N_VDestroy(scale);
    if (u) N_VDestroy(u);
    if (ctx) SUNContext_Free(&ctx);
    return ok;
}

/* C = -dQ/dq at equilibrium by central differences; the exact restoring
 * forces are smooth there, so the O(delta^2) error is far below rounding of
 * the physics that matters. */
static void stiffness(Statics *st, const double x[3], fc_LinearHydrostatics *c)
{
    const double delta[3] = {1e-5 * st->length, 1e-6, 1e-6};
    double C[3][3];
    for (int j = 0; j < 3; j++) {
        double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]}, Qp[3], Qm[3];
        xp[j] += delta[j];
        xm[j] -= delta[j];
        generalisedForces(st, xp[0], xp[1], xp[2], Qp, NULL, NULL);
        generalisedForces(st, xm[0], xm[1], xm[2], Qm, NULL, NULL);
        for (int i = 0; i < 3; i++) C[i][j] = -(Qp[i] - Qm[i]) / (2.0 * delta[j]);
    }
    c->heave = C[0][0];
    c->roll = C[1][1];
    c->pitch = C[2][2];
    c->heavePitch = 0.5 * (C[0][2] + C[2][0]); /* symmetric for a conservative field */
    c->equilibriumPitch = x[2];
}

/* ------------------------------------------------------------ creation */

void fc_HullDestroy(fc_Hull *h)
{
    if (!h) return;
    /* reverse order of creation */
    free(h->shellArea);
    free(h->integral);
    free(h->block);
    free(h->borrowed);
    free(h->borrowedStart);
    free(h->node);
    fc_MeshFree(&h->mesh);
    free(h);
}

fc_Hull *fc_HullBuild(fc_Mesh *mesh, const double g[3], const char *name, char *err, size_t errSize)
{
    fc_Hull *h = calloc(1, sizeof *h);
    if (!h) {
        fc_MeshFree(mesh);
        fc_SetError(err, errSize, "%s: out of memory", name);
        return NULL;
    }
    h->mesh = *mesh;
    memset(mesh, 0, sizeof *mesh);
    if (h->mesh.nshell > FC_MAX_SHELLS) {
        fc_SetError(err, errSize, "%s: %d closed shells, at most %d are supported", name, h->mesh.nshell,
                    FC_MAX_SHELLS);
        goto fail;
    }
    memcpy(h->g, g, sizeof h->g);
    /* body coordinates: origin at G */
    for (int i = 0; i < h->mesh.nvert; i++)
        for (int j = 0; j < 3; j++) h->mesh.vert[i][j] -= g[j];
    for (int j = 0; j < 3; j++) h->mesh.lo[j] -= g[j], h->mesh.hi[j] -= g[j];
    h->kernel = fc_HydroKernelFor();
    if (!buildHierarchy(h)) {
        fc_SetError(err, errSize, "%s: out of memory", name);
        goto fail;
    }
    return h;
fail:
    fc_HullDestroy(h);
    return NULL;
}

/* Appended to a refusal of the floating hull: a mesh whose length or width
 * is far from <dimensions> (in millimetres, say) is the likely cause. */
static void dimensionHint(const fc_Hull *h, const fc_Config *cfg, char *err, size_t errSize)
{
    const double dims[2] = {cfg->length, cfg->width};
    const char *const dimName[2] = {"length", "width"};
    size_t used = strlen(err);
    for (int k = 0; k < 2 && used + 1 < errSize; k++) {
        const double extent = h->mesh.hi[k] - h->mesh.lo[k];
        if (!(fabs(extent - dims[k]) > FC_DIMENSION_TOLERANCE * dims[k])) continue;
        snprintf(err + used, errSize - used,
                 " (the mesh's %s is %.6g m, but <dimensions/%s> says %.6g m: is the mesh in metres?)", dimName[k],
                 extent, dimName[k], dims[k]);
        return;
    }
}

fc_Hull *fc_HullFromMesh(fc_Mesh *mesh, const fc_Config *cfg, char *err, size_t errSize)
{
    const char *name = cfg->meshFile[0] ? cfg->meshFile : "hull mesh";
    fc_MassProperties mp = fc_MassCompose(cfg->component, FC_COMPONENT_COUNT);
    fc_Hull *h = fc_HullBuild(mesh, mp.cg, name, err, errSize);
    if (!h) return NULL;
    fc_HydroWorkspace *ws = fc_HydroWorkspaceCreate(h);
    if (!ws) {
        fc_SetError(err, errSize, "%s: out of memory", name);
        goto fail;
    }
    Statics st = {h, ws, {0}, cfg->env.waterDensity, cfg->env.gravity, mp.mass, cfg->length};
    double x[3];
    if (!solveEquilibrium(&st, name, x, err, errSize)) {
        dimensionHint(h, cfg, err, errSize);
        goto fail;
    }
    h->zEq = x[0];
    h->rollEq = x[1];
    h->pitchEq = x[2];
    stiffness(&st, x, &h->linear);
    double Q[3];
    generalisedForces(&st, x[0], x[1], x[2], Q, &h->wettedRest, h->wettedRestShell);
    const double rg = cfg->env.waterDensity * cfg->env.gravity;
    h->volume = mp.mass / cfg->env.waterDensity;
    h->waterplaneArea = h->linear.heave / rg;
    h->gmT = h->linear.roll / (rg * h->volume);
    h->gmL = h->linear.pitch / (rg * h->volume);
    if (!(h->wettedRest > 0.0) || !(h->linear.heave > 0.0) || !(h->linear.roll > 0.0) || !(h->linear.pitch > 0.0)) {
        fc_SetError(err, errSize, "%s: the floating hull is not statically stable (C33 %g, C44 %g, C55 %g)", name,
                    h->linear.heave, h->linear.roll, h->linear.pitch);
        dimensionHint(h, cfg, err, errSize);
        goto fail;
    }
    fc_HydroWorkspaceDestroy(ws);
    return h;
fail:
    fc_HydroWorkspaceDestroy(ws);
    fc_HullDestroy(h);
    return NULL;
}

/* the values before the mesh in a source */
#define SOURCE_VALUES 7

fc_Status fc_HullSourceRead(const fc_Config *cfg, fc_HullSource *src, char *err, size_t errSize)
{
    memset(src, 0, sizeof *src);
    if (!cfg->meshFile[0]) {
        fc_SetError(err, errSize, "no mesh file given");
        return FC_ERROR;
    }
    size_t size = 0;
    char *mesh = fc_ReadFile(cfg->meshFile, "mesh", FC_MESH_MAX_BYTES, &size, err, errSize);
    if (!mesh) return FC_ERROR;
    const size_t head = SOURCE_VALUES * sizeof(double);
    src->bytes = malloc(head + size);
    if (!src->bytes) {
        free(mesh);
        fc_SetError(err, errSize, "%s: out of memory", cfg->meshFile);
        return FC_ERROR;
    }
    const fc_MassProperties mp = fc_MassCompose(cfg->component, FC_COMPONENT_COUNT);
    const double v[SOURCE_VALUES] = {mp.cg[0], mp.cg[1], mp.cg[2], mp.mass, cfg->env.waterDensity,
                                     cfg->env.gravity, cfg->length};
    memcpy(src->bytes, v, head);
    memcpy(src->bytes + head, mesh, size);
    src->size = head + size;
    free(mesh);
    return FC_OK;
}

void fc_HullSourceFree(fc_HullSource *src)
{
    free(src->bytes);
    memset(src, 0, sizeof *src);
}

fc_Hull *fc_HullFromSource(const fc_Config *cfg, const fc_HullSource *src, char *err, size_t errSize)
{
    const size_t head = SOURCE_VALUES * sizeof(double);
    fc_Mesh mesh;
    if (fc_MeshLoadSTLMemory(cfg->meshFile, src->bytes + head, src->size - head, &mesh, err, errSize) != FC_OK)
        return NULL;
    return fc_HullFromMesh(&mesh, cfg, err, errSize);
}

fc_Hull *fc_HullCreate(const fc_Config *cfg, char *err, size_t errSize)
{
    fc_HullSource src;
    if (fc_HullSourceRead(cfg, &src, err, errSize) != FC_OK) return NULL;
    fc_Hull *h = fc_HullFromSource(cfg, &src, err, errSize);
    fc_HullSourceFree(&src);
    return h;
}

void fc_HullDescribe(const fc_Hull *h, fc_HullInfo *info)
{
    *info = (fc_HullInfo){h->mesh.ntri, h->mesh.nshell, h->mesh.degenerate, -(h->zEq + h->mesh.lo[2]), h->zEq,
                          h->rollEq, h->pitchEq, h->wettedRest, h->volume, h->linear, h->gmT, h->gmL,
                          {h->mesh.hi[0] - h->mesh.lo[0], h->mesh.hi[1] - h->mesh.lo[1], h->mesh.hi[2] - h->mesh.lo[2]}};
}
