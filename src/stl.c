/* foilcat: closed triangle meshes of the hull (docs/model.md#hydrostatics): STL reading
 * (ASCII and binary), vertex welding, checks at load, binary STL writing.
 *
 * Coordinates in metres. The facet normals stored in an STL file are ignored:
 * the vertex order defines the orientation, counter-clockwise seen from
 * outside ((v1 - v0) x (v2 - v0) outward).
 *
 * Pipeline (fc_MeshLoadSTL and fc_MeshFromArrays share it from step 2):
 *   1. read a triangle soup (9 coordinates per facet) from the file (an
 *      ASCII file's numbers in decimal notation only, numbers.h: hexadecimal
 *      notation, inf and nan refused at their line);
 *   2. reject NaN or Inf coordinates (a binary file's; facet number in the
 *      message);
 *   3. weld vertices with exactly equal coordinates (sort: O(n log n));
 *   4. drop degenerate facets (a repeated vertex after welding, or zero area)
 *      and count them; drop the vertices no facet uses any more;
 *   5. sort the edges: each must be shared by exactly two triangles (closed,
 *      manifold) which use it in opposite directions (consistent orientation);
 *   6. shells = connected components over shared edges; each must enclose a
 *      positive signed volume (outward normals);
 *   7. no two shells may overlap or nest (their common volume would count
 *      twice in the buoyancy): shells whose bounding boxes meet are tested
 *      for facets that cross (a sweep over x of the facets in the boxes'
 *      common part) and, when one box holds the other, for a point of one
 *      inside the other (its winding number). Shells that only touch pass.
 *
 * Shell numbering: shells are sorted by the y of the centre of their bounding
 * box (then x, then z), so for a catamaran shell 0 is the starboard demihull
 * (y < 0) and shell 1 the port one (y > 0).
 *
 * No global or static mutable state; on every failure everything allocated
 * here is freed and the output mesh is left zeroed. */
#include <errno.h>
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fc_internal.h"
#include "mesh.h"

_Static_assert(sizeof(float) == 4, "binary STL needs 32-bit IEEE floats");

/* Largest number of facets accepted: keeps 3 n and the byte counts in range. */
#define FC_STL_MAX_FACETS (INT_MAX / 4)

/* A facet whose doubled area is below this fraction of its longest squared
 * edge is taken as zero-area (collinear vertices). */
#define FC_DEGENERATE_RATIO 1e-12

/* Largest coordinate accepted [m]: volumes of much larger meshes overflow (a
 * tetrahedron of 1e103 m was accepted with an infinite volume; found by the
 * mesh checks of the STL fuzz target on hand-made inputs). */
#define FC_STL_MAX_COORD 1e9

/* ------------------------------------------------------------ small helpers */

/* Triangle soup: 9 coordinates [m] per facet, v0 v1 v2. */
typedef struct {
    double *xyz;
    int n, cap; /* facets held, facets allocated */
} Soup;

static bool soupPush(Soup *s, const double v[9])
{
    if (s->n == s->cap) {
        if (s->cap >= FC_STL_MAX_FACETS) return false;
        int cap = s->cap ? (s->cap > FC_STL_MAX_FACETS / 2 ? FC_STL_MAX_FACETS : 2 * s->cap) : 1024;
        double *p = realloc(s->xyz, (size_t)cap * 9 * sizeof *p);
        if (!p) return false;
        s->xyz = p;
        s->cap = cap;
    }
    memcpy(s->xyz + (size_t)s->n * 9, v, 9 * sizeof *v);
    s->n++;
    return true;
}

static double dist2(const double a[3], const double b[3])
{
    double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
    return d0 * d0 + d1 * d1 + d2 * d2;
}

/* (b - a) x (c - a): twice the area times the unit normal */
static void triNormal(const double a[3], const double b[3], const double c[3], double n[3])
{
    double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    fc_Cross(e1, e2, n);
}

/* ------------------------------------------------------------ welding */

typedef struct {
    double c[3];
    int id; /* corner index 3 f + k in the soup */
} Corner;

static int cmpCorner(const void *pa, const void *pb)
{
    const Corner *a = pa, *b = pb;
    for (int k = 0; k < 3; k++) {
        if (a->c[k] < b->c[k]) return -1;
        if (a->c[k] > b->c[k]) return 1;
    }
    return (a->id > b->id) - (a->id < b->id); /* deterministic order of equal points */
}

/* ------------------------------------------------------------ edges */

typedef struct {
    int lo, hi; /* vertex indices, lo < hi */
    int tri;    /* triangle using the edge */
    int fwd;    /* 1 if the triangle runs lo -> hi */
} Edge;

static int cmpEdge(const void *pa, const void *pb)
{
    const Edge *a = pa, *b = pb;
    if (a->lo != b->lo) return (a->lo > b->lo) - (a->lo < b->lo);
    if (a->hi != b->hi) return (a->hi > b->hi) - (a->hi < b->hi);
    return (a->tri > b->tri) - (a->tri < b->tri);
}

static int ufFind(int *parent, int i)
{
    while (parent[i] != i) {
        parent[i] = parent[parent[i]]; /* path halving */
        i = parent[i];
    }
    return i;
}

static void ufUnion(int *parent, int a, int b)
{
    a = ufFind(parent, a);
    b = ufFind(parent, b);
    if (a == b) return;
    if (a < b)
        parent[b] = a; /* the root is the shell's lowest triangle index */
    else
        parent[a] = b;
}

/* Per-shell data for ordering and the volume check. */
typedef struct {
    int first;        /* lowest triangle index */
    int count;        /* triangles */
    double lo[3], hi[3];
    double volume;    /* signed [m^3] */
    int label;        /* provisional label */
    int placed;       /* triangles placed in step 7's list by shell */
} ShellInfo;

static int cmpShell(const void *pa, const void *pb)
{
    const ShellInfo *a = pa, *b = pb;
    static const int order[3] = {1, 0, 2}; /* y, then x, then z */
    for (int i = 0; i < 3; i++) {
        int k = order[i];
        double ca = 0.5 * (a->lo[k] + a->hi[k]), cb = 0.5 * (b->lo[k] + b->hi[k]);
        if (ca < cb) return -1;
        if (ca > cb) return 1;
    }
    return (a->first > b->first) - (a->first < b->first);
}

/* ------------------------------------------------------------ overlaps */

/* Distances below FC_OVERLAP_TOLERANCE times the mesh's diagonal count as
 * touching, not crossing: the rounding of single-precision STL coordinates
 * (about 1e-7 relative) stays below it. */
#define FC_OVERLAP_TOLERANCE 1e-6

/* Bounds on the work of step 7 whatever the file (about a second): at most
 * FC_STL_MAX_SHELLS shells (the model uses two; fc_HullBuild takes at most
 * FC_MAX_SHELLS), and at most FC_OVERLAP_MAX_WORK units of work, a facet
 * pair looked at in the sweep counting 1 and an exact crossing test 64 (its
 * cost, roughly, and a winding number 64 per facet of its shell). Two
 * fine hull shells whose boxes meet need a few hundred pairs per facet;
 * only facets both long in x and many come near the bound, and such a mesh
 * is refused with a message. */
#define FC_STL_MAX_SHELLS 1000
#define FC_OVERLAP_MAX_WORK 200000000L

typedef struct {
    double lo[3], hi[3];
    int tri;
    int side; /* 0: the first shell of the pair, 1: the second */
} TriBox;

static int cmpTriBox(const void *pa, const void *pb)
{
    const TriBox *a = pa, *b = pb;
    if (a->lo[0] != b->lo[0]) return (a->lo[0] > b->lo[0]) - (a->lo[0] < b->lo[0]);
    return (a->tri > b->tri) - (a->tri < b->tri);
}

/* Where the segment pq passes through triangle t: 0 nowhere (or only within
 * eps of its plane at an end), 1 through its inside (farther than eps from
 * its edges), 2 within eps of an edge (the point may be where two facets of
 * the shell meet; checkPair decides). *x receives the point. */
static int segmentCrosses(const double p[3], const double q[3], const double *t[3], double eps, double x[3])
{
    double n[3];
    triNormal(t[0], t[1], t[2], n);
    double nn = sqrt(fc_Dot(n, n));
    if (!(nn > 0.0)) return 0;
    double dp[3] = {p[0] - t[0][0], p[1] - t[0][1], p[2] - t[0][2]};
    double dq[3] = {q[0] - t[0][0], q[1] - t[0][1], q[2] - t[0][2]};
    double sp = fc_Dot(n, dp) / nn, sq = fc_Dot(n, dq) / nn;
    if (!((sp > eps && sq < -eps) || (sp < -eps && sq > eps))) return 0;
    double f = sp / (sp - sq);
    for (int k = 0; k < 3; k++) x[k] = p[k] + f * (q[k] - p[k]);
    int where = 1;
    for (int k = 0; k < 3; k++) {
        const double *a = t[k], *b = t[(k + 1) % 3];
        double e[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, d[3] = {x[0] - a[0], x[1] - a[1], x[2] - a[2]}, c[3];
        fc_Cross(e, d, c);
        /* distance of x from the edge's line, positive inside */
        double dist = fc_Dot(c, n) / nn / sqrt(fc_Dot(e, e));
        if (!(dist > -eps)) return 0;
        if (!(dist > eps)) where = 2;
    }
    return where;
}

/* How triangles a and b cross (an edge of one through the other), as
 * segmentCrosses: 1 as soon as one edge passes through the inside of the
 * other triangle, else 2 if one passes near an edge of it (the first such:
 * the point in x, the edge in pq, the triangle it passes in *crossed). */
static int trianglesCross(const fc_Mesh *m, int ta, int tb, double eps, double x[3], double pq[2][3], int *crossed)
{
    const double *v[2][3] = {{m->vert[m->tri[ta][0]], m->vert[m->tri[ta][1]], m->vert[m->tri[ta][2]]},
                             {m->vert[m->tri[tb][0]], m->vert[m->tri[tb][1]], m->vert[m->tri[tb][2]]}};
    const int tri[2] = {ta, tb};
    int result = 0;
    for (int side = 0; side < 2; side++)
        for (int k = 0; k < 3; k++) {
            const double *p = v[side][k], *q = v[side][(k + 1) % 3];
            double y[3];
            int r = segmentCrosses(p, q, v[!side], eps, y);
            if (r == 0 || (r == 2 && result == 2)) continue;
            memcpy(x, y, sizeof y);
            memcpy(pq[0], p, sizeof pq[0]);
            memcpy(pq[1], q, sizeof pq[1]);
            *crossed = tri[!side];
            if (r == 1) return 1;
            result = 2;
        }
    return result;
}

/* |winding number| about p of the closed shell made of the triangles
 * tris[0 .. ntris): 1 inside, 0 outside (the solid angles of its facets seen
 * from p, over 4 pi) */
static double windingNumber(const fc_Mesh *m, const int *tris, int ntris, const double p[3])
{
    double sum = 0.0;
    for (int i = 0; i < ntris; i++) {
        const int t = tris[i];
        double v[3][3], l[3];
        for (int k = 0; k < 3; k++) {
            for (int c = 0; c < 3; c++) v[k][c] = m->vert[m->tri[t][k]][c] - p[c];
            l[k] = sqrt(fc_Dot(v[k], v[k]));
        }
        double cr[3];
        fc_Cross(v[1], v[2], cr);
        double num = fc_Dot(v[0], cr);
        double den = l[0] * l[1] * l[2] + fc_Dot(v[0], v[1]) * l[2] + fc_Dot(v[0], v[2]) * l[1] +
                     fc_Dot(v[1], v[2]) * l[0];
        sum += 2.0 * atan2(num, den);
    }
    return fabs(sum) / (4.0 * 3.14159265358979323846);
}

static bool boxesMeet(const double alo[3], const double ahi[3], const double blo[3], const double bhi[3], double eps)
{
    for (int k = 0; k < 3; k++)
        if (ahi[k] < blo[k] + eps || bhi[k] < alo[k] + eps) return false;
    return true;
}

static bool boxInside(const double alo[3], const double ahi[3], const double blo[3], const double bhi[3], double eps)
{
    for (int k = 0; k < 3; k++)
        if (alo[k] < blo[k] - eps || ahi[k] > bhi[k] + eps) return false;
    return true;
}

static void describeShell(const ShellInfo *si, const int *facetOf, char *out, size_t size)
{
    snprintf(out, size, "the closed shell of %d facets (from facet %d, bounding box x %.6g..%.6g, y %.6g..%.6g, "
             "z %.6g..%.6g m)", si->count, facetOf[si->first], si->lo[0], si->hi[0], si->lo[1], si->hi[1],
             si->lo[2], si->hi[2]);
}

/* Step 7 on shells a and b (provisional labels); byShell[start[s] ..
 * start[s + 1]) are the triangles of shell s; *work counts the work. */
static fc_Status checkPair(const char *name, const fc_Mesh *m, const int *shellOf, const ShellInfo *info, int a, int b,
                           const int *byShell, const int *start, const int *facetOf, double eps, long *work,
                           char *err, size_t errSize)
{
    const ShellInfo *sa = &info[a], *sb = &info[b];
    if (!boxesMeet(sa->lo, sa->hi, sb->lo, sb->hi, eps)) return FC_OK;
    char da[200], db[200];
    describeShell(sa, facetOf, da, sizeof da);
    describeShell(sb, facetOf, db, sizeof db);

    /* crossing facets, among those in the boxes' common part */
    double lo[3], hi[3];
    for (int k = 0; k < 3; k++) {
        lo[k] = fmax(sa->lo[k], sb->lo[k]) - eps;
        hi[k] = fmin(sa->hi[k], sb->hi[k]) + eps;
    }
    size_t n = 0, nact[2] = {0, 0};
    TriBox *box = malloc(((size_t)sa->count + (size_t)sb->count) * sizeof *box);
    int *act = malloc(((size_t)sa->count + (size_t)sb->count) * sizeof *act);
    if (!box || !act) {
        free(box);
        free(act);
        fc_SetError(err, errSize, "%s: out of memory checking the shells for overlaps", name);
        return FC_ERROR;
    }
    for (int pass = 0; pass < 2; pass++)
    for (int i = start[pass ? b : a]; i < start[(pass ? b : a) + 1]; i++) {
        int t = byShell[i];
        TriBox tb = {{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}, t, pass};
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 3; c++) {
                tb.lo[c] = fmin(tb.lo[c], m->vert[m->tri[t][k]][c]);
                tb.hi[c] = fmax(tb.hi[c], m->vert[m->tri[t][k]][c]);
            }
        if (boxesMeet(tb.lo, tb.hi, lo, hi, 0.0)) box[n++] = tb;
    }
    qsort(box, n, sizeof *box, cmpTriBox);
    /* act[0 ..]: active boxes of shell a from the front, of shell b from the back */
    size_t cap = (size_t)sa->count + (size_t)sb->count;
    int found = -1, foundWith = -1;
    double x[3] = {0, 0, 0};
    for (size_t i = 0; i < n && found < 0 && *work <= FC_OVERLAP_MAX_WORK; i++) {
        const TriBox *cur = &box[i];
        int other = !cur->side;
        size_t *no = &nact[other];
        *work += (long)*no;
        for (size_t j = 0; j < *no && found < 0 && *work <= FC_OVERLAP_MAX_WORK;) {
            size_t slot = other == 0 ? j : cap - 1 - j;
            const TriBox *o = &box[act[slot]];
            if (o->hi[0] < cur->lo[0] - eps) { /* behind the sweep: drop it */
                size_t last = other == 0 ? *no - 1 : cap - *no;
                act[slot] = act[last];
                (*no)--;
                continue;
            }
            if (boxesMeet(cur->lo, cur->hi, o->lo, o->hi, 0.0)) {
                *work += 64;
                double pq[2][3];
                int crossed = -1;
                int r = trianglesCross(m, cur->tri, o->tri, eps, x, pq, &crossed);
                if (r == 2) {
                    /* through an edge of the crossed facet: the segment enters
                     * that facet's shell if a point just before or after the
                     * crossing lies inside it */
                    int sh = shellOf[crossed];
                    double d[3] = {pq[1][0] - pq[0][0], pq[1][1] - pq[0][1], pq[1][2] - pq[0][2]};
                    double len = sqrt(fc_Dot(d, d)), delta = fmax(1e-3, 4.0 * eps / len);
                    double fx = sqrt(dist2(x, pq[0])) / len; /* where on the segment, 0 to 1 */
                    for (int side = -1; side <= 1 && r == 2; side += 2) {
                        double step = fmin(delta, 0.5 * (side < 0 ? fx : 1.0 - fx)), y[3];
                        for (int k = 0; k < 3; k++) y[k] = x[k] + side * step * d[k];
                        *work += 64L * (start[sh + 1] - start[sh]);
                        if (windingNumber(m, byShell + start[sh], start[sh + 1] - start[sh], y) > 0.75) r = 1;
                    }
                }
                if (r == 1) {
                    found = cur->tri;
                    foundWith = o->tri;
                }
            }
            j++;
        }
        size_t mine = cur->side == 0 ? nact[0] : cap - 1 - nact[1];
        act[mine] = (int)i;
        nact[cur->side]++;
    }
    free(box);
    free(act);
    if (found < 0 && *work > FC_OVERLAP_MAX_WORK) {
        fc_SetError(err, errSize,
                    "%s: %s and %s cannot be checked for overlaps in a bounded time: too many of their facets lie "
                    "side by side (facets far longer than a hull mesh has)",
                    name, da, db);
        return FC_ERROR;
    }
    if (found >= 0) {
        fc_SetError(err, errSize,
                    "%s: overlapping shells: facet %d crosses facet %d near (%.6g, %.6g, %.6g); %s and %s share a "
                    "volume, which would count twice in the buoyancy: make them one closed shell or move them apart",
                    name, facetOf[found], facetOf[foundWith], x[0], x[1], x[2], shellOf[found] == a ? da : db,
                    shellOf[found] == a ? db : da);
        return FC_ERROR;
    }

    /* no facets cross: one shell is inside the other, or they are apart.
     * A few points on the inner candidate's surface (facet centroids): one
     * that lies in the other shell's inside decides. */
    for (int pass = 0; pass < 2; pass++) {
        int in = pass ? b : a, out = pass ? a : b;
        const ShellInfo *si = &info[in], *so = &info[out];
        if (!boxInside(si->lo, si->hi, so->lo, so->hi, eps)) continue;
        const int want[3] = {0, si->count / 3, 2 * si->count / 3};
        for (int k = 0; k < 3; k++) {
            int t = byShell[start[in] + want[k]];
            double c[3];
            for (int j = 0; j < 3; j++)
                c[j] = (m->vert[m->tri[t][0]][j] + m->vert[m->tri[t][1]][j] + m->vert[m->tri[t][2]][j]) / 3.0;
            *work += 64L * so->count;
            if (windingNumber(m, byShell + start[out], so->count, c) > 0.75) {
                fc_SetError(err, errSize,
                            "%s: nested shells: %s lies inside %s, so its volume would count twice in the buoyancy "
                            "(a shell for a cavity would need inward normals, which are refused): remove the inner "
                            "shell",
                            name, pass ? db : da, pass ? da : db);
                return FC_ERROR;
            }
        }
    }
    return FC_OK;
}

/* ------------------------------------------------------------ the checks */

/* Each step of buildMesh returns FC_OK, or FC_ERROR with the reason in err;
 * what it allocated into the mesh is freed by buildMesh (fc_MeshFree). */

static fc_Status outOfMemory(const char *name, int nfacet, char *err, size_t errSize)
{
    fc_SetError(err, errSize, "%s: out of memory for a mesh of %d facets", name, nfacet);
    return FC_ERROR;
}

/* 3. weld: corners with exactly equal coordinates become one vertex. vid[c]
 * is the welded vertex of corner c (3 f + k); m->vert holds the nweld welded
 * coordinates in sorted order. */
static fc_Status weldVertices(const char *name, const double *xyz, int nfacet, int *vid, fc_Mesh *m,
                              int *nweldOut, char *err, size_t errSize)
{
    size_t nc = (size_t)nfacet * 3;
    Corner *corner = malloc(nc * sizeof *corner);
    if (!corner) return outOfMemory(name, nfacet, err, errSize);
    for (size_t i = 0; i < nc; i++) {
        memcpy(corner[i].c, xyz + 3 * i, sizeof corner[i].c);
        corner[i].id = (int)i;
    }
    qsort(corner, nc, sizeof *corner, cmpCorner);
    int nweld = 0;
    for (size_t i = 0; i < nc; i++) {
        if (i > 0 && (corner[i].c[0] != corner[i - 1].c[0] || corner[i].c[1] != corner[i - 1].c[1] ||
                      corner[i].c[2] != corner[i - 1].c[2]))
            nweld++;
        vid[corner[i].id] = nweld;
    }
    nweld++;
    /* the welded coordinates: first corner of each group, in sorted order */
    double(*wv)[3] = malloc((size_t)nweld * sizeof *wv);
    if (!wv) {
        free(corner);
        return outOfMemory(name, nfacet, err, errSize);
    }
    m->vert = wv;
    for (size_t i = 0; i < nc; i++) memcpy(wv[vid[corner[i].id]], corner[i].c, sizeof wv[0]);
    free(corner);
    *nweldOut = nweld;
    return FC_OK;
}

/* 4. drop the degenerate facets (a repeated vertex after welding, or zero
 * area) and count them in m->degenerate, then the vertices no facet uses any
 * more; set the bounding box. facetOf[t] is the 1-based soup facet of kept
 * triangle t. */
static fc_Status dropDegenerate(const char *name, const int *vid, int nfacet, int nweld, fc_Mesh *m,
                                int *facetOf, char *err, size_t errSize)
{
    double(*wv)[3] = m->vert;
    m->tri = malloc((size_t)nfacet * sizeof *m->tri);
    if (!m->tri) return outOfMemory(name, nfacet, err, errSize);
    for (int f = 0; f < nfacet; f++) {
        int a = vid[3 * f], b = vid[3 * f + 1], c = vid[3 * f + 2];
        bool degenerate = a == b || b == c || a == c;
        if (!degenerate) {
            double n[3];
            triNormal(wv[a], wv[b], wv[c], n);
            double e2 = fmax(dist2(wv[a], wv[b]), fmax(dist2(wv[b], wv[c]), dist2(wv[c], wv[a])));
            degenerate = sqrt(fc_Dot(n, n)) <= FC_DEGENERATE_RATIO * e2;
        }
        if (degenerate) {
            m->degenerate++;
            continue;
        }
        m->tri[m->ntri][0] = a;
        m->tri[m->ntri][1] = b;
        m->tri[m->ntri][2] = c;
        facetOf[m->ntri] = f + 1;
        m->ntri++;
    }
    if (m->ntri == 0) {
        fc_SetError(err, errSize, "%s: no facets left after dropping %d degenerate facets", name, m->degenerate);
        return FC_ERROR;
    }
    /* keep only the vertices still used, in their sorted order */
    int *remap = malloc((size_t)nweld * sizeof *remap);
    if (!remap) return outOfMemory(name, nfacet, err, errSize);
    for (int i = 0; i < nweld; i++) remap[i] = -1;
    for (int t = 0; t < m->ntri; t++)
        for (int k = 0; k < 3; k++) remap[m->tri[t][k]] = 0;
    for (int i = 0; i < nweld; i++)
        if (remap[i] == 0) {
            if (m->nvert != i) memcpy(wv[m->nvert], wv[i], sizeof wv[0]);
            remap[i] = m->nvert++;
        }
    for (int t = 0; t < m->ntri; t++)
        for (int k = 0; k < 3; k++) m->tri[t][k] = remap[m->tri[t][k]];
    free(remap);
    if (m->nvert < nweld) {
        double(*p)[3] = realloc(m->vert, (size_t)m->nvert * sizeof *p);
        if (p) m->vert = p;
    }
    if (m->ntri < nfacet) {
        int(*p)[3] = realloc(m->tri, (size_t)m->ntri * sizeof *p);
        if (p) m->tri = p;
    }
    for (int k = 0; k < 3; k++) {
        m->lo[k] = m->vert[0][k];
        m->hi[k] = m->vert[0][k];
    }
    for (int i = 1; i < m->nvert; i++)
        for (int k = 0; k < 3; k++) {
            m->lo[k] = fmin(m->lo[k], m->vert[i][k]);
            m->hi[k] = fmax(m->hi[k], m->vert[i][k]);
        }
    return FC_OK;
}

/* 5. edges: each must be shared by exactly two triangles (closed, manifold)
 * which use it in opposite directions (consistent orientation). Joins the
 * triangles across their shared edges in the union-find forest `parent`. */
static fc_Status checkEdges(const char *name, const fc_Mesh *m, const int *facetOf, int nfacet, int *parent,
                            char *err, size_t errSize)
{
    size_t ne = (size_t)m->ntri * 3;
    Edge *edge = malloc(ne * sizeof *edge);
    if (!edge) return outOfMemory(name, nfacet, err, errSize);
    for (int t = 0; t < m->ntri; t++) {
        parent[t] = t;
        for (int k = 0; k < 3; k++) {
            int a = m->tri[t][k], b = m->tri[t][(k + 1) % 3];
            Edge *e = &edge[3 * (size_t)t + (size_t)k];
            e->lo = a < b ? a : b;
            e->hi = a < b ? b : a;
            e->tri = t;
            e->fwd = a < b;
        }
    }
    qsort(edge, ne, sizeof *edge, cmpEdge);
    size_t nopen = 0, nmulti = 0, nmisor = 0;
    size_t firstOpen = 0, firstMulti = 0, firstMisor = 0;
    int multiCount = 0;
    for (size_t i = 0; i < ne;) {
        size_t j = i + 1;
        while (j < ne && edge[j].lo == edge[i].lo && edge[j].hi == edge[i].hi) j++;
        size_t run = j - i;
        if (run == 1) {
            if (nopen++ == 0) firstOpen = i;
        } else if (run > 2) {
            if (nmulti++ == 0) {
                firstMulti = i;
                multiCount = (int)run;
            }
        } else if (edge[i].fwd == edge[i + 1].fwd) {
            if (nmisor++ == 0) firstMisor = i;
        } else {
            ufUnion(parent, edge[i].tri, edge[i + 1].tri);
        }
        i = j;
    }
    fc_Status status = FC_OK;
    if (nopen > 0) {
        const Edge *e = &edge[firstOpen];
        const double *a = m->vert[e->lo], *b = m->vert[e->hi];
        fc_SetError(err, errSize,
                    "%s: open edge (the mesh is not closed): the edge from (%.9g, %.9g, %.9g) to (%.9g, %.9g, %.9g) "
                    "of facet %d belongs to no other facet (%zu open edges in all)",
                    name, a[0], a[1], a[2], b[0], b[1], b[2], facetOf[e->tri], nopen);
        status = FC_ERROR;
    } else if (nmulti > 0) {
        const Edge *e = &edge[firstMulti];
        const double *a = m->vert[e->lo], *b = m->vert[e->hi];
        fc_SetError(err, errSize,
                    "%s: non-manifold edge: the edge from (%.9g, %.9g, %.9g) to (%.9g, %.9g, %.9g) is shared by %d "
                    "facets (%d, %d, ...), not 2 (%zu such edges in all)",
                    name, a[0], a[1], a[2], b[0], b[1], b[2], multiCount, facetOf[e[0].tri], facetOf[e[1].tri],
                    nmulti);
        status = FC_ERROR;
    } else if (nmisor > 0) {
        const Edge *e = &edge[firstMisor];
        const double *a = m->vert[e->lo], *b = m->vert[e->hi];
        fc_SetError(err, errSize,
                    "%s: inconsistent orientation: facets %d and %d both run the edge from (%.9g, %.9g, %.9g) to "
                    "(%.9g, %.9g, %.9g) in the same direction (a flipped facet; %zu such edges in all)",
                    name, facetOf[e[0].tri], facetOf[e[1].tri], a[0], a[1], a[2], b[0], b[1], b[2], nmisor);
        status = FC_ERROR;
    }
    free(edge);
    return status;
}

/* 7. no two shells may overlap or nest (see the head of the file): the
 * triangles listed by shell, then each pair of shells checked (checkPair,
 * provisional labels). */
static fc_Status checkOverlaps(const char *name, const fc_Mesh *m, const int *shellOf, ShellInfo *info, int nshell,
                               const int *facetOf, int nfacet, double diag, char *err, size_t errSize)
{
    if (nshell < 2) return FC_OK;
    if (nshell > FC_STL_MAX_SHELLS) {
        fc_SetError(err, errSize, "%s: %d closed shells, more than the %d a mesh may have", name, nshell,
                    FC_STL_MAX_SHELLS);
        return FC_ERROR;
    }
    /* the triangles by shell: byShell[start[s] .. start[s + 1]) */
    int *byShell = malloc((size_t)m->ntri * sizeof *byShell);
    int *start = calloc((size_t)nshell + 1, sizeof *start);
    fc_Status status = FC_OK;
    if (!byShell || !start) {
        status = outOfMemory(name, nfacet, err, errSize);
    } else {
        for (int t = 0; t < m->ntri; t++) start[shellOf[t] + 1]++;
        for (int k = 0; k < nshell; k++) start[k + 1] += start[k];
        for (int t = 0; t < m->ntri; t++) byShell[start[shellOf[t]] + info[shellOf[t]].placed++] = t;
        long work = 0;
        for (int a = 0; a < nshell && status == FC_OK; a++)
            for (int b = a + 1; b < nshell && status == FC_OK; b++)
                status = checkPair(name, m, shellOf, info, a, b, byShell, start, facetOf, FC_OVERLAP_TOLERANCE * diag,
                                   &work, err, errSize);
    }
    free(byShell);
    free(start);
    return status;
}

/* 6. shells: the connected components of `parent`; each must enclose a
 * positive signed volume (outward normals). Sets m->volume and numbers the
 * shells by position into m->shell (see the head of the file). `parent` is
 * reused as scratch. */
static fc_Status labelShells(const char *name, fc_Mesh *m, const int *facetOf, int nfacet, int *parent,
                             char *err, size_t errSize)
{
    fc_Status status = FC_ERROR;
    ShellInfo *info = NULL;
    /* roots are each shell's lowest triangle, so visiting the triangles in
     * order meets each root first at the root itself */
    int *shellOf = malloc((size_t)m->ntri * sizeof *shellOf);
    if (!shellOf) return outOfMemory(name, nfacet, err, errSize);
    int nshell = 0;
    for (int t = 0; t < m->ntri; t++) {
        int r = ufFind(parent, t);
        shellOf[t] = r == t ? nshell++ : shellOf[r];
    }
    info = calloc((size_t)nshell, sizeof *info);
    if (!info) {
        outOfMemory(name, nfacet, err, errSize);
        goto done;
    }
    for (int s = 0; s < nshell; s++) {
        info[s].first = -1;
        info[s].label = s;
        for (int k = 0; k < 3; k++) {
            info[s].lo[k] = INFINITY;
            info[s].hi[k] = -INFINITY;
        }
    }
    /* signed volume about the centre of the bounding box (translation
     * invariant for a closed shell; the offset keeps the rounding small) */
    double ref[3] = {0.5 * (m->lo[0] + m->hi[0]), 0.5 * (m->lo[1] + m->hi[1]), 0.5 * (m->lo[2] + m->hi[2])};
    for (int t = 0; t < m->ntri; t++) {
        ShellInfo *si = &info[shellOf[t]];
        if (si->first < 0) si->first = t;
        si->count++;
        double p[3][3];
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 3; c++) {
                double x = m->vert[m->tri[t][k]][c];
                si->lo[c] = fmin(si->lo[c], x);
                si->hi[c] = fmax(si->hi[c], x);
                p[k][c] = x - ref[c];
            }
        double cr[3];
        fc_Cross(p[1], p[2], cr);
        si->volume += fc_Dot(p[0], cr) / 6.0;
    }
    double diag = sqrt(dist2(m->lo, m->hi));
    double tiny = 1e-12 * diag * diag * diag; /* [m^3] */
    for (int s = 0; s < nshell; s++) {
        const ShellInfo *si = &info[s];
        if (!(si->volume > tiny)) { /* flipped, empty, or NaN */
            fc_SetError(err, errSize,
                        "%s: %s: the closed shell of %d facets (from facet %d, bounding box x %.6g..%.6g, "
                        "y %.6g..%.6g, z %.6g..%.6g m) has signed volume %.6g m^3%s",
                        name, si->volume < -tiny ? "flipped shell" : "empty shell", si->count,
                        facetOf[si->first], si->lo[0], si->hi[0], si->lo[1], si->hi[1], si->lo[2], si->hi[2],
                        si->volume,
                        si->volume < -tiny ? ": inward normals (the vertex order is clockwise seen from outside)"
                                           : ": it encloses no volume");
            goto done;
        }
        m->volume += si->volume;
    }
    if (!isfinite(m->volume)) { /* unreachable with coordinates within FC_STL_MAX_COORD; kept as a guard */
        fc_SetError(err, errSize, "%s: the enclosed volume overflows", name);
        goto done;
    }
    if (checkOverlaps(name, m, shellOf, info, nshell, facetOf, nfacet, diag, err, errSize) != FC_OK) goto done;
    /* number the shells by position (see the head of the file) */
    qsort(info, (size_t)nshell, sizeof *info, cmpShell);
    int *newLabel = parent; /* reuse: nshell <= ntri */
    for (int s = 0; s < nshell; s++) newLabel[info[s].label] = s;
    for (int t = 0; t < m->ntri; t++) shellOf[t] = newLabel[shellOf[t]];
    m->shell = shellOf;
    shellOf = NULL;
    m->nshell = nshell;
    status = FC_OK;
done:
    free(shellOf);
    free(info);
    return status;
}

/* Builds *mesh from a finite triangle soup: steps 3 to 7 of the head of the
 * file, one function each (7 within labelShells, on the provisional shells). `name` names the source in messages; facet
 * numbers in messages are 1-based soup indices. */
static fc_Status buildMesh(const char *name, const double *xyz, int nfacet, fc_Mesh *mesh, char *err,
                           size_t errSize)
{
    fc_Status status = FC_ERROR;
    int *vid = NULL, *facetOf = NULL, *parent = NULL;
    fc_Mesh m;
    memset(&m, 0, sizeof m);
    if (nfacet <= 0) {
        fc_SetError(err, errSize, "%s: no facets", name);
        goto done;
    }
    int nweld = 0;
    vid = malloc((size_t)nfacet * 3 * sizeof *vid);
    facetOf = malloc((size_t)nfacet * sizeof *facetOf);
    parent = malloc((size_t)nfacet * sizeof *parent);
    if (!vid || !facetOf || !parent) {
        outOfMemory(name, nfacet, err, errSize);
        goto done;
    }
    if (weldVertices(name, xyz, nfacet, vid, &m, &nweld, err, errSize) != FC_OK ||
        dropDegenerate(name, vid, nfacet, nweld, &m, facetOf, err, errSize) != FC_OK ||
        checkEdges(name, &m, facetOf, nfacet, parent, err, errSize) != FC_OK ||
        labelShells(name, &m, facetOf, nfacet, parent, err, errSize) != FC_OK)
        goto done;
    *mesh = m;
    status = FC_OK;
done:
    if (status != FC_OK) fc_MeshFree(&m);
    free(vid);
    free(facetOf);
    free(parent);
    return status;
}

static fc_Status checkFinite(const char *name, const double *xyz, int nfacet, char *err, size_t errSize)
{
    for (int f = 0; f < nfacet; f++)
        for (int k = 0; k < 9; k++) {
            double x = xyz[9 * (size_t)f + (size_t)k];
            if (!isfinite(x)) {
                fc_SetError(err, errSize, "%s: facet %d: vertex %d has a NaN or Inf coordinate (%g)", name, f + 1,
                            k / 3 + 1, x);
                return FC_ERROR;
            }
            if (fabs(x) > FC_STL_MAX_COORD) {
                fc_SetError(err, errSize, "%s: facet %d: vertex %d has a coordinate of %g m, beyond +-%g m", name,
                            f + 1, k / 3 + 1, x, FC_STL_MAX_COORD);
                return FC_ERROR;
            }
        }
    return FC_OK;
}

/* ------------------------------------------------------------ reading */


static uint32_t le32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static float leFloat(const unsigned char *p)
{
    uint32_t u = le32(p);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

static fc_Status readBinary(const char *path, const unsigned char *buf, uint32_t count, Soup *soup, char *err,
                            size_t errSize)
{
    if (count > FC_STL_MAX_FACETS) {
        fc_SetError(err, errSize, "%s: binary STL with %lu facets: too many (at most %d)", path,
                    (unsigned long)count, FC_STL_MAX_FACETS);
        return FC_ERROR;
    }
    soup->xyz = malloc(((size_t)count > 0 ? (size_t)count : 1) * 9 * sizeof *soup->xyz);
    if (!soup->xyz) {
        fc_SetError(err, errSize, "%s: out of memory for %lu facets", path, (unsigned long)count);
        return FC_ERROR;
    }
    soup->cap = (int)count;
    for (uint32_t f = 0; f < count; f++) {
        const unsigned char *p = buf + 84 + 50 * (size_t)f + 12; /* skip the stored normal */
        double *v = soup->xyz + 9 * (size_t)f;
        for (int k = 0; k < 9; k++) v[k] = (double)leFloat(p + 4 * k);
    }
    soup->n = (int)count;
    return FC_OK;
}

/* ASCII tokens: runs of non-space characters, with line numbers. */
typedef struct {
    const char *p, *end;
    long line;
    const char *tok;
    size_t len;
    long tokLine;
    fc_NumberFormat num; /* numbers in the C notation whatever the locale */
} Lexer;

static bool lexNext(Lexer *lx)
{
    while (lx->p < lx->end && (*lx->p == ' ' || *lx->p == '\t' || *lx->p == '\r' || *lx->p == '\n' ||
                               *lx->p == '\f' || *lx->p == '\v')) {
        if (*lx->p == '\n') lx->line++;
        lx->p++;
    }
    lx->tokLine = lx->line;
    if (lx->p >= lx->end) {
        lx->tok = NULL;
        lx->len = 0;
        return false;
    }
    lx->tok = lx->p;
    while (lx->p < lx->end && !(*lx->p == ' ' || *lx->p == '\t' || *lx->p == '\r' || *lx->p == '\n' ||
                                *lx->p == '\f' || *lx->p == '\v'))
        lx->p++;
    lx->len = (size_t)(lx->p - lx->tok);
    return true;
}

/* the rest of the current line (a solid's name) */
static void lexSkipLine(Lexer *lx)
{
    while (lx->p < lx->end && *lx->p != '\n') lx->p++;
}

static bool isKeyword(const Lexer *lx, const char *kw)
{
    size_t n = strlen(kw);
    if (!lx->tok || lx->len != n) return false;
    for (size_t i = 0; i < n; i++) {
        char c = lx->tok[i];
        if (c >= 'A' && c <= 'Z') c = (char)(c - 'A' + 'a');
        if (c != kw[i]) return false;
    }
    return true;
}

/* The file's words are never quoted in a message (the file named as a mesh
 * may be any readable file, /etc/passwd say): a keyword is named from this
 * list, anything else by its kind and length. */
static const char *const KEYWORDS[] = {"solid", "facet", "normal", "outer", "loop", "vertex", "endloop", "endfacet",
                                       "endsolid"};

/* What a token that is not a number in decimal notation but looks like one
 * is (numbers.h), named by its kind, never quoted; NULL for any other word. */
static const char *refusedNumber(const Lexer *lx, fc_NumberStatus status)
{
    switch (status) {
    case FC_NUMBER_HEXADECIMAL:
        return "a number in hexadecimal notation (numbers are read in decimal notation only)";
    case FC_NUMBER_NONFINITE: {
        const char first = lx->tok[lx->tok[0] == '+' || lx->tok[0] == '-' ? 1 : 0];
        return first == 'n' || first == 'N' ? "'nan', not a finite number" : "'inf', not a finite number";
    }
    case FC_NUMBER_RANGE:
        return "a number beyond the range of a double";
    case FC_NUMBER_TOO_LONG:
        return "a number too long (more than " FC_NUMBER_MAX_TEXT " characters)";
    default:
        return NULL;
    }
}

static void asciiError(const char *path, const Lexer *lx, const char *expected, char *err, size_t errSize)
{
    const char *keyword = NULL;
    for (size_t i = 0; lx->tok && !keyword && i < sizeof KEYWORDS / sizeof KEYWORDS[0]; i++)
        if (isKeyword(lx, KEYWORDS[i])) keyword = KEYWORDS[i];
    double v = 0.0;
    const fc_NumberStatus number = lx->tok ? fc_ReadNumber(&lx->num, lx->tok, lx->len, &v) : FC_NUMBER_MALFORMED;
    const char *refused = lx->tok ? refusedNumber(lx, number) : NULL;
    if (keyword)
        fc_SetError(err, errSize, "%s:%ld: malformed ASCII STL: expected %s, found the keyword '%s'", path,
                    lx->tokLine, expected, keyword);
    else if (number == FC_NUMBER_OK)
        fc_SetError(err, errSize, "%s:%ld: malformed ASCII STL: expected %s, found a number", path, lx->tokLine,
                    expected);
    else if (refused)
        fc_SetError(err, errSize, "%s:%ld: malformed ASCII STL: expected %s, found %s", path, lx->tokLine, expected,
                    refused);
    else if (lx->tok)
        fc_SetError(err, errSize, "%s:%ld: malformed ASCII STL: expected %s, found a word of %lu bytes that is not "
                    "an STL keyword", path, lx->tokLine, expected, (unsigned long)lx->len);
    else
        fc_SetError(err, errSize, "%s:%ld: malformed ASCII STL: expected %s, found the end of the file", path,
                    lx->tokLine, expected);
}

static bool expectKeyword(const char *path, Lexer *lx, const char *kw, char *err, size_t errSize)
{
    lexNext(lx);
    if (isKeyword(lx, kw)) return true;
    char what[32];
    snprintf(what, sizeof what, "'%s'", kw);
    asciiError(path, lx, what, err, errSize);
    return false;
}

/* A number; `ignored` (a facet normal, which the mesh recomputes) also
 * takes inf and nan, which some writers put on degenerate facets. */
static bool expectNumber(const char *path, Lexer *lx, double *v, bool ignored, char *err, size_t errSize)
{
    lexNext(lx);
    if (lx->tok) {
        const fc_NumberStatus read = fc_ReadNumber(&lx->num, lx->tok, lx->len, v);
        if (read == FC_NUMBER_OK || (ignored && read == FC_NUMBER_NONFINITE)) return true;
    }
    asciiError(path, lx, "a number", err, errSize);
    return false;
}

static fc_Status readAscii(const char *path, const char *buf, size_t size, Soup *soup, char *err, size_t errSize)
{
    Lexer lx = {buf, buf + size, 1, NULL, 0, 1, {".", 1}};
    fc_NumberFormatCurrent(&lx.num);
    lexNext(&lx);
    if (!isKeyword(&lx, "solid")) {
        asciiError(path, &lx, "'solid' (or a binary STL of 84 + 50 n bytes)", err, errSize);
        return FC_ERROR;
    }
    lexSkipLine(&lx);
    for (;;) {
        lexNext(&lx);
        if (isKeyword(&lx, "endsolid")) {
            lexSkipLine(&lx);
            if (!lexNext(&lx)) break; /* end of file */
            if (isKeyword(&lx, "solid")) {
                lexSkipLine(&lx);
                continue;
            }
            asciiError(path, &lx, "'solid' or the end of the file after 'endsolid'", err, errSize);
            return FC_ERROR;
        }
        if (!isKeyword(&lx, "facet")) {
            asciiError(path, &lx, "'facet' or 'endsolid'", err, errSize);
            return FC_ERROR;
        }
        double normal, v[9];
        if (!expectKeyword(path, &lx, "normal", err, errSize)) return FC_ERROR;
        for (int k = 0; k < 3; k++)
            if (!expectNumber(path, &lx, &normal, true, err, errSize)) return FC_ERROR; /* ignored */
        if (!expectKeyword(path, &lx, "outer", err, errSize) || !expectKeyword(path, &lx, "loop", err, errSize))
            return FC_ERROR;
        for (int k = 0; k < 3; k++) {
            if (!expectKeyword(path, &lx, "vertex", err, errSize)) return FC_ERROR;
            for (int c = 0; c < 3; c++)
                if (!expectNumber(path, &lx, &v[3 * k + c], false, err, errSize)) return FC_ERROR;
        }
        if (!expectKeyword(path, &lx, "endloop", err, errSize) || !expectKeyword(path, &lx, "endfacet", err, errSize))
            return FC_ERROR;
        if (!soupPush(soup, v)) {
            fc_SetError(err, errSize, "%s:%ld: out of memory (or over %d facets) reading the mesh", path, lx.line,
                        FC_STL_MAX_FACETS);
            return FC_ERROR;
        }
    }
    return FC_OK;
}

static fc_Status loadBuffer(const char *path, const char *buf, size_t size, fc_Mesh *mesh, char *err,
                            size_t errSize);

fc_Status fc_MeshLoadSTL(const char *path, fc_Mesh *mesh, char *err, size_t errSize)
{
    if (!mesh) {
        fc_SetError(err, errSize, "fc_MeshLoadSTL: no mesh to fill");
        return FC_ERROR;
    }
    memset(mesh, 0, sizeof *mesh);
    if (!path || !path[0]) {
        fc_SetError(err, errSize, "no mesh file given");
        return FC_ERROR;
    }
    size_t size = 0;
    char *buf = fc_ReadFile(path, "mesh", FC_MESH_MAX_BYTES, &size, err, errSize);
    if (!buf) return FC_ERROR;
    fc_Status st = loadBuffer(path, buf, size, mesh, err, errSize);
    free(buf);
    return st;
}

fc_Status fc_MeshLoadSTLMemory(const char *name, const void *data, size_t size, fc_Mesh *mesh, char *err,
                               size_t errSize)
{
    if (!mesh) {
        fc_SetError(err, errSize, "fc_MeshLoadSTLMemory: no mesh to fill");
        return FC_ERROR;
    }
    memset(mesh, 0, sizeof *mesh);
    if (!name || !name[0]) name = "mesh";
    if (!data && size > 0) {
        fc_SetError(err, errSize, "%s: no data", name);
        return FC_ERROR;
    }
    /* loadBuffer reads a buffer followed by a NUL, as fc_ReadFile gives it */
    char *buf = malloc(size + 1);
    if (!buf) {
        fc_SetError(err, errSize, "%s: out of memory for %zu bytes", name, size);
        return FC_ERROR;
    }
    if (size > 0) memcpy(buf, data, size);
    buf[size] = '\0';
    fc_Status st = loadBuffer(name, buf, size, mesh, err, errSize);
    free(buf);
    return st;
}

/* Reads `size` bytes at buf (followed by a NUL) into *mesh (zeroed on entry). */
static fc_Status loadBuffer(const char *path, const char *buf, size_t size, fc_Mesh *mesh, char *err, size_t errSize)
{
    Soup soup = {NULL, 0, 0};
    fc_Status st = FC_ERROR;
    const unsigned char *ub = (const unsigned char *)buf;

    /* text: no NUL or control bytes other than white space */
    bool text = true, blank = true;
    for (size_t i = 0; i < size && text; i++) {
        unsigned char c = ub[i];
        if (c == 0 || (c < 32 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') || c == 127)
            text = false;
        if (c > 32) blank = false;
    }
    uint64_t count = size >= 84 ? le32(ub + 80) : 0;
    if (size == 0 || (text && blank)) {
        fc_SetError(err, errSize, "%s: empty file (%zu bytes%s)", path, size, size ? ", all white space" : "");
    } else if (size >= 84 && (uint64_t)size == 84 + 50 * count) {
        st = readBinary(path, ub, (uint32_t)count, &soup, err, errSize);
    } else if (text) {
        st = readAscii(path, buf, size, &soup, err, errSize);
    } else if (size < 84) {
        fc_SetError(err, errSize, "%s: truncated binary STL: %zu bytes, shorter than the 84-byte header", path, size);
    } else {
        fc_SetError(err, errSize,
                    "%s: truncated binary STL: the header gives %llu facets (84 + 50 x %llu = %llu bytes) but the "
                    "file has %zu bytes",
                    path, (unsigned long long)count, (unsigned long long)count,
                    (unsigned long long)(84 + 50 * count), size);
    }
    if (st == FC_OK) st = checkFinite(path, soup.xyz, soup.n, err, errSize);
    if (st == FC_OK) st = buildMesh(path, soup.xyz, soup.n, mesh, err, errSize);
    free(soup.xyz);
    return st;
}

fc_Status fc_MeshFromArrays(const char *name, const double (*vert)[3], int nvert, const int (*tri)[3], int ntri,
                            fc_Mesh *mesh, char *err, size_t errSize)
{
    if (!mesh) {
        fc_SetError(err, errSize, "fc_MeshFromArrays: no mesh to fill");
        return FC_ERROR;
    }
    memset(mesh, 0, sizeof *mesh);
    if (!name) name = "mesh";
    if (ntri <= 0 || !tri) {
        fc_SetError(err, errSize, "%s: no facets", name);
        return FC_ERROR;
    }
    if (nvert <= 0 || !vert || ntri > FC_STL_MAX_FACETS) {
        fc_SetError(err, errSize, "%s: %d vertices and %d facets: not a mesh", name, nvert, ntri);
        return FC_ERROR;
    }
    for (int t = 0; t < ntri; t++)
        for (int k = 0; k < 3; k++)
            if (tri[t][k] < 0 || tri[t][k] >= nvert) {
                fc_SetError(err, errSize, "%s: facet %d: vertex index %d outside 0..%d", name, t + 1, tri[t][k],
                            nvert - 1);
                return FC_ERROR;
            }
    double *xyz = malloc((size_t)ntri * 9 * sizeof *xyz);
    if (!xyz) {
        fc_SetError(err, errSize, "%s: out of memory for %d facets", name, ntri);
        return FC_ERROR;
    }
    for (int t = 0; t < ntri; t++)
        for (int k = 0; k < 3; k++) memcpy(xyz + 9 * (size_t)t + 3 * (size_t)k, vert[tri[t][k]], 3 * sizeof *xyz);
    fc_Status st = checkFinite(name, xyz, ntri, err, errSize);
    if (st == FC_OK) st = buildMesh(name, xyz, ntri, mesh, err, errSize);
    free(xyz);
    return st;
}

/* ------------------------------------------------------------ writing */

static void putLe32(unsigned char *p, uint32_t u)
{
    p[0] = (unsigned char)(u & 0xffu);
    p[1] = (unsigned char)(u >> 8 & 0xffu);
    p[2] = (unsigned char)(u >> 16 & 0xffu);
    p[3] = (unsigned char)(u >> 24 & 0xffu);
}

static void putFloat(unsigned char *p, double v)
{
    float f = (float)v;
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    putLe32(p, u);
}

fc_Status fc_MeshWriteSTL(const char *path, const fc_Mesh *mesh, const char *header, char *err, size_t errSize)
{
    if (!path || !path[0] || !mesh || mesh->ntri < 0 || (mesh->ntri > 0 && (!mesh->tri || !mesh->vert))) {
        fc_SetError(err, errSize, "fc_MeshWriteSTL: no file or no mesh");
        return FC_ERROR;
    }
    FILE *f = fc_OpenFile(path, "wb");
    if (!f) {
        fc_SetError(err, errSize, "%s: cannot create the mesh file: %s", path, strerror(errno));
        return FC_ERROR;
    }
    unsigned char head[84];
    memset(head, 0, sizeof head);
    if (header) {
        size_t n = strlen(header);
        memcpy(head, header, n > 80 ? 80 : n);
    }
    putLe32(head + 80, (uint32_t)mesh->ntri);
    bool ok = fwrite(head, 1, sizeof head, f) == sizeof head;
    for (int t = 0; ok && t < mesh->ntri; t++) {
        unsigned char rec[50];
        const double *v[3];
        for (int k = 0; k < 3; k++) v[k] = mesh->vert[mesh->tri[t][k]];
        double n[3];
        triNormal(v[0], v[1], v[2], n);
        double len = sqrt(fc_Dot(n, n));
        for (int c = 0; c < 3; c++) putFloat(rec + 4 * c, len > 0 ? n[c] / len : 0.0);
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 3; c++) putFloat(rec + 12 + 12 * k + 4 * c, v[k][c]);
        rec[48] = rec[49] = 0; /* attribute byte count */
        ok = fwrite(rec, 1, sizeof rec, f) == sizeof rec;
    }
    int e = errno;
    if (fclose(f) != 0) ok = false;
    if (!ok) {
        fc_SetError(err, errSize, "%s: cannot write the mesh file: %s", path, strerror(e ? e : errno));
        return FC_ERROR;
    }
    return FC_OK;
}

void fc_MeshFree(fc_Mesh *mesh)
{
    if (!mesh) return;
    free(mesh->vert);
    free(mesh->tri);
    free(mesh->shell);
    memset(mesh, 0, sizeof *mesh);
}
