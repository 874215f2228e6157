/* The mesh check of overlapping and nested shells (src/stl.c, step 7): two
 * closed shells that share a volume would count it twice in the buoyancy.
 * Refused: two cubes overlapping by half, a cube inside another (also one
 * that touches the outer wall from inside), two bars crossing like a plus
 * sign (no vertex of one inside the other: only crossing facets show it).
 * Accepted: cubes apart, cubes touching face to face or along an edge, two
 * parallel slabs turned 45 degrees (their bounding boxes overlap, their
 * volumes do not), the shipped hull. And the bound on the check's work: two shells of long
 * facets side by side in x are refused with a message, not checked for
 * minutes. */
#include <time.h>

#include "check.h"
#include "fc_internal.h"
#include "mesh.h"

#define MAXV 200000
#define MAXT 400000

typedef struct {
    double (*v)[3];
    int (*t)[3];
    int nv, nt;
} Arrays;

/* counter-clockwise seen from outside, on the unit cube's corners */
static const int CUBE_T[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                  {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};

/* the box [0, sx] x [0, sy] x [0, sz] turned by `angle` about z, then moved by (dx, dy, dz) */
static void addBox(Arrays *a, double sx, double sy, double sz, double angle, double dx, double dy, double dz)
{
    const double corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const double c = cos(angle), s = sin(angle);
    int base = a->nv;
    for (int i = 0; i < 8; i++) {
        double x = corner[i][0] * sx, y = corner[i][1] * sy, z = corner[i][2] * sz;
        a->v[a->nv][0] = c * x - s * y + dx;
        a->v[a->nv][1] = s * x + c * y + dy;
        a->v[a->nv][2] = z + dz;
        a->nv++;
    }
    for (int t = 0; t < 12; t++) {
        for (int k = 0; k < 3; k++) a->t[a->nt][k] = base + CUBE_T[t][k];
        a->nt++;
    }
}

/* a bar [0, len] x [0, 1] x [0, 1] whose four long faces are cut into n strips
 * along the perimeter (every strip a pair of facets as long as the bar),
 * each end closed by a fan from its centre; turned and moved as addBox */
static void addStripBar(Arrays *a, double len, int n, double angle, double dx, double dy)
{
    const double c = cos(angle), s = sin(angle);
    int base = a->nv, np = 4 * n;
    for (int end = 0; end < 2; end++) {
        for (int i = 0; i < np; i++) {
            int side = i / n;
            double f = (double)(i % n) / n, y, z;
            switch (side) {
            case 0: y = f, z = 0.0; break;
            case 1: y = 1.0, z = f; break;
            case 2: y = 1.0 - f, z = 1.0; break;
            default: y = 0.0, z = 1.0 - f; break;
            }
            double x = end * len;
            a->v[a->nv][0] = c * x - s * y + dx;
            a->v[a->nv][1] = s * x + c * y + dy;
            a->v[a->nv][2] = z;
            a->nv++;
        }
    }
    for (int end = 0; end < 2; end++) {
        double x = end * len;
        a->v[a->nv][0] = c * x - s * 0.5 + dx;
        a->v[a->nv][1] = s * x + c * 0.5 + dy;
        a->v[a->nv][2] = 0.5;
        a->nv++;
    }
    int centre0 = base + 2 * np, centre1 = centre0 + 1;
    for (int i = 0; i < np; i++) {
        int j = (i + 1) % np;
        int a0 = base + i, a1 = base + j, b0 = base + np + i, b1 = base + np + j;
        /* the perimeter runs counter-clockwise about +x: outward normals */
        a->t[a->nt][0] = a0, a->t[a->nt][1] = b1, a->t[a->nt][2] = b0, a->nt++;
        a->t[a->nt][0] = a0, a->t[a->nt][1] = a1, a->t[a->nt][2] = b1, a->nt++;
        a->t[a->nt][0] = centre0, a->t[a->nt][1] = a1, a->t[a->nt][2] = a0, a->nt++;
        a->t[a->nt][0] = centre1, a->t[a->nt][1] = b0, a->t[a->nt][2] = b1, a->nt++;
    }
}

static fc_Status load(const Arrays *a, const char *name, char *err, size_t errSize, fc_Mesh *m)
{
    return fc_MeshFromArrays(name, (const double(*)[3])a->v, a->nv, (const int(*)[3])a->t, a->nt, m, err, errSize);
}

static void expect(fc_TestCounts *c, Arrays *a, const char *name, const char *fragment)
{
    char err[FC_MESSAGE_MAX] = "";
    fc_Mesh m;
    fc_Status st = load(a, name, err, sizeof err, &m);
    if (fragment) {
        CHECK_TRUE(c, st == FC_ERROR && strstr(err, fragment) && strstr(err, name),
                   "%s: refused naming '%s': %s", name, fragment, st == FC_OK ? "(accepted)" : err);
        printf("  %s: %s\n", name, err);
    } else {
        CHECK_TRUE(c, st == FC_OK, "%s: accepted: %s", name, err);
        if (st == FC_OK) {
            printf("  %s: accepted, %d shells, volume %.6g m3\n", name, m.nshell, m.volume);
            fc_MeshFree(&m);
        }
    }
    a->nv = a->nt = 0;
}

int main(void)
{
    fc_TestCounts c = {0};
    Arrays a = {malloc(MAXV * sizeof *a.v), malloc(MAXT * sizeof *a.t), 0, 0};
    if (!a.v || !a.t) return 2;

    addBox(&a, 1, 1, 1, 0, 0, 0, 0);
    addBox(&a, 1, 1, 1, 0, 0.5, 0.5, 0.5);
    expect(&c, &a, "cubes overlapping by half", "overlapping shells");

    addBox(&a, 3, 3, 3, 0, 0, 0, 0);
    addBox(&a, 1, 1, 1, 0, 1, 1, 1);
    expect(&c, &a, "a cube inside a cube", "nested shells");

    addBox(&a, 3, 3, 3, 0, 0, 0, 0);
    addBox(&a, 1, 1, 1, 0, 0, 1, 1); /* on the inner side of the wall x = 0 */
    expect(&c, &a, "a cube inside a cube, touching its wall", "nested shells");

    /* a plus sign: no corner of one bar lies inside the other */
    addBox(&a, 4, 0.5, 0.5, 0, -2, -0.25, 0);
    addBox(&a, 0.5, 4, 0.3, 0, -0.25, -2, 0.1);
    expect(&c, &a, "two bars crossing", "overlapping shells");

    addBox(&a, 1, 1, 1, 0, 0, 0, 0);
    addBox(&a, 1, 1, 1, 0, 2, 0, 0);
    expect(&c, &a, "cubes apart", NULL);

    /* face to face: the smaller face lies inside the larger one, no vertex shared */
    addBox(&a, 1, 1, 1, 0, 0, 0, 0);
    addBox(&a, 1, 0.6, 0.6, 0, 1, 0.2, 0.2);
    expect(&c, &a, "cubes touching face to face", NULL);

    /* a cube turned 45 degrees with one vertical edge on an edge of the other
     * (A's edge passes through B's corners: the crossing is on B's edges,
     * and just beside it is outside B) */
    addBox(&a, 1, 1, 1, 0, 0, 0, 0);
    addBox(&a, 1, 1, 0.5, -0.7853981633974483, 1, 1, 0.25);
    expect(&c, &a, "a turned cube touching another along an edge", NULL);

    /* two slabs 4 m x 0.1 m turned 45 degrees, 0.3 m apart across their length */
    const double d = 0.3 / sqrt(2.0);
    addBox(&a, 4, 0.1, 1, 0.7853981633974483, 0, 0, 0);
    addBox(&a, 4, 0.1, 1, 0.7853981633974483, d, -d, 0);
    expect(&c, &a, "parallel slabs turned 45 degrees", NULL);

    /* the same slabs pushed into each other */
    addBox(&a, 4, 0.1, 1, 0.7853981633974483, 0, 0, 0);
    addBox(&a, 4, 0.1, 1, 0.7853981633974483, 0.03, -0.03, 0);
    expect(&c, &a, "slabs turned 45 degrees, overlapping", "overlapping shells");

    /* the shipped hull: two demihulls apart */
    {
        char err[FC_MESSAGE_MAX] = "", path[4096];
        snprintf(path, sizeof path, "%s", FC_TEST_CONFIG);
        strcpy(strrchr(path, '/') + 1, "hull.stl");
        fc_Mesh m;
        clock_t t0 = clock();
        fc_Status st = fc_MeshLoadSTL(path, &m, err, sizeof err);
        double ms = 1e3 * (double)(clock() - t0) / CLOCKS_PER_SEC;
        CHECK_TRUE(&c, st == FC_OK && m.nshell == 2, "the shipped hull: %s", err);
        if (st == FC_OK) {
            printf("  the shipped hull: accepted, %d shells, read and checked in %.1f ms (not asserted)\n", m.nshell,
                   ms);
            fc_MeshFree(&m);
        }
    }

    /* bars of 24000 facets as long as the bar, turned, side by side: beyond
     * the bound on the pairs of facets looked at */
    addStripBar(&a, 100.0, 3000, 0.3, 0.0, 0.0);
    {
        char err[FC_MESSAGE_MAX] = "";
        fc_Mesh m;
        CHECK_TRUE(&c, load(&a, "one strip bar", err, sizeof err, &m) == FC_OK, "a strip bar alone is a closed shell: %s",
                   err);
        if (m.ntri > 0) fc_MeshFree(&m);
        a.nv = a.nt = 0;
    }
#ifndef FC_TEST_ASAN
    addStripBar(&a, 100.0, 3000, 0.3, 0.0, 0.0);
    addStripBar(&a, 100.0, 3000, 0.3, 0.0, 1.5);
    clock_t t0 = clock();
    expect(&c, &a, "two bars of long facets side by side", "cannot be checked for overlaps in a bounded time");
    printf("  (refused after %.2f s of CPU, not asserted)\n", (double)(clock() - t0) / CLOCKS_PER_SEC);
#else
    /* under AddressSanitizer the bound's 2e8 steps take minutes: the same
     * sweep on bars ten times smaller, within the bound, checked whole */
    addStripBar(&a, 100.0, 300, 0.3, 0.0, 0.0);
    addStripBar(&a, 100.0, 300, 0.3, 0.0, 1.5);
    expect(&c, &a, "two bars of long facets side by side, within the bound", NULL);
#endif

    free(a.v);
    free(a.t);
    return fc_TestFinish(&c);
}
