/* fc_hullgen: writes a binary STL of the two closed demihulls of the yacht of
 * Horel (2019) (docs/model.md#hydrostatics, docs/data.md#the-yacht).
 *
 *   fc_hullgen [--facets N] [--out FILE] [--config yacht.xml]
 *
 * Coordinates [m] in the yacht frame: x from the transom (x = 0) to the bow
 * (x = LOA), y to port, z up from the calm waterline at rest.
 *
 * The demihull (estimates: the paper gives only LOA, overall width and draft):
 *   - sections: below the waterline a polygon through m + 1 points of the
 *     semi-ellipse of half-beam h(x) and depth d(x) (keel, m - 1 bilge points
 *     at equal parametric angles, the waterline point), above it vertical
 *     sides up to a flat deck at z = DECK_Z; the first and last points lie on
 *     the centreline and the waterline, so the polygon's area is a_m h d with
 *     a_m the exact area of the unit polygon, below the ellipse's pi / 2;
 *   - plan: h(x) = b / 2 (1 - u^2), u = (x - xm) / (L - xm) forward of the
 *     maximum section xm, so that the waterline closes in a fine entry at a
 *     plumb stem at x = L; aft h(x) = b / 2 (1 - (1 - TRANSOM_BEAM) u^2),
 *     u = (xm - x) / xm, down to a flat transom at x = 0;
 *   - depth: d(x) = T at xm, falling the same way to STEM_DEPTH T at the bow
 *     and TRANSOM_DEPTH T at the transom.
 *
 * The generator chooses xm so that the centre of buoyancy's x equals the x of
 * the composite centre of gravity (the boat floats level), and the waterline
 * beam b so that the displaced volume of both hulls below z = 0 equals the
 * total mass over the water density (both from the configuration). Both
 * conditions are solved on the parametric shape: the volume is the integral
 * of the exact section areas over x (Gauss-Legendre, exact for these
 * polynomials), independent of the mesh. The demihull centrelines are
 * W - b apart so that the outer waterlines span the overall width W.
 *
 * The mesh then samples that shape: stations uniformly spaced on each side of
 * xm (xm is a station), sections with the same points, a stem line at x = L,
 * a fan over the transom from its point on the waterline. Every facet lies on
 * one side of z = 0, so the submerged volume of the mesh is a plain sum over
 * its facets below the waterline (divergence theorem, no clipping), printed
 * next to the parametric one.
 *
 * Triangles are counter-clockwise seen from outside; the starboard demihull
 * (y < 0) is written first. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "foilcat/foilcat.h"
#include "mesh.h"

#ifndef FC_DEFAULT_CONFIG
#define FC_DEFAULT_CONFIG "resources/yacht.xml"
#endif

#define PI 3.14159265358979323846

/* shape estimates, see the head of the file */
#define DECK_Z 0.6         /* deck (sheer) height above the waterline [m] */
#define TRANSOM_BEAM 0.55  /* transom waterline half-beam over the maximum [-] */
#define TRANSOM_DEPTH 0.30 /* transom depth over the draft [-] */
#define STEM_DEPTH 0.45    /* depth of the foot of the stem over the draft [-] */

#define FACETS_MIN 1000
#define FACETS_MAX 100000
#define FACETS_DEFAULT 4000

typedef struct {
    double L;  /* length overall [m] */
    double W;  /* overall width [m] */
    double T;  /* draft at the maximum section [m] */
    double b;  /* waterline beam of a demihull [m] */
    double xm; /* x of the maximum section [m] */
    int m;     /* segments of the quarter section, keel to waterline */
    double aq; /* area of the unit quarter polygon (half-beam 1, depth 1) [-] */
} Hull;

/* point j = 0..m of the unit quarter section: (lateral, vertical) */
static void quarterPoint(int m, int j, double *s, double *z)
{
    double th = 0.5 * PI * j / m;
    *s = j == m ? 1.0 : sin(th);
    *z = j == m ? 0.0 : -cos(th);
}

static double quarterArea(int m)
{
    double a = 0.0;
    for (int j = 0; j < m; j++) {
        double s0, z0, s1, z1;
        quarterPoint(m, j, &s0, &z0);
        quarterPoint(m, j + 1, &s1, &z1);
        a += 0.5 * (s0 * z1 - z0 * s1); /* fan from the origin, counter-clockwise */
    }
    return a;
}

/* half-beam h(x) and depth d(x) [m] */
static void sectionSize(const Hull *H, double x, double *h, double *d)
{
    double fb, fd;
    if (x >= H->xm) {
        double u = (x - H->xm) / (H->L - H->xm);
        fb = 1.0 - u * u;
        fd = 1.0 - (1.0 - STEM_DEPTH) * u * u;
    } else {
        double u = (H->xm - x) / H->xm;
        fb = 1.0 - (1.0 - TRANSOM_BEAM) * u * u;
        fd = 1.0 - (1.0 - TRANSOM_DEPTH) * u * u;
    }
    *h = 0.5 * H->b * fb;
    *d = H->T * fd;
}

/* Parametric volumes of ONE demihull: below z = 0 [m^3], its first moment
 * about x = 0 [m^4], and the volume above z = 0 up to the deck [m^3].
 * 3-point Gauss-Legendre on [0, xm] and [xm, L]: the section areas are
 * polynomials of degree 4 (times x: 5) on each piece, so this is exact. */
static void parametricVolume(const Hull *H, double *vsub, double *mx, double *vtop)
{
    static const double gx[3] = {-0.77459666924148337704, 0.0, 0.77459666924148337704};
    static const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    double lim[3] = {0.0, H->xm, H->L};
    *vsub = *mx = *vtop = 0.0;
    for (int p = 0; p < 2; p++) {
        double c = 0.5 * (lim[p] + lim[p + 1]), r = 0.5 * (lim[p + 1] - lim[p]);
        for (int g = 0; g < 3; g++) {
            double x = c + r * gx[g], h, d;
            sectionSize(H, x, &h, &d);
            double a = 2.0 * H->aq * h * d; /* both sides */
            *vsub += r * gw[g] * a;
            *mx += r * gw[g] * a * x;
            *vtop += r * gw[g] * 2.0 * h * DECK_Z;
        }
    }
}

static double lcb(Hull *H, double xm)
{
    H->xm = xm;
    double v, mx, top;
    parametricVolume(H, &v, &mx, &top);
    return mx / v;
}

/* Chooses xm (bisection on the centre of buoyancy) then b (secant on the
 * volume of both hulls). Returns false if the target is out of reach. */
static bool solveShape(Hull *H, double volumeTarget, double xTarget)
{
    double lo = 0.25 * H->L, hi = 0.75 * H->L;
    H->b = 1.0; /* the centre of buoyancy does not depend on b */
    double flo = lcb(H, lo) - xTarget, fhi = lcb(H, hi) - xTarget;
    if (flo * fhi > 0.0) return false;
    for (int it = 0; it < 200 && hi - lo > 1e-13 * H->L; it++) {
        double mid = 0.5 * (lo + hi), f = lcb(H, mid) - xTarget;
        if ((f < 0.0) == (flo < 0.0)) {
            lo = mid;
            flo = f;
        } else {
            hi = mid;
        }
    }
    H->xm = 0.5 * (lo + hi);
    double b0 = 0.5, b1 = 1.0, v, mx, top;
    H->b = b0;
    parametricVolume(H, &v, &mx, &top);
    double f0 = 2.0 * v - volumeTarget;
    for (int it = 0; it < 50; it++) {
        H->b = b1;
        parametricVolume(H, &v, &mx, &top);
        double f1 = 2.0 * v - volumeTarget;
        if (fabs(f1) <= 1e-14 * volumeTarget || f1 == f0) break;
        double b2 = b1 - f1 * (b1 - b0) / (f1 - f0);
        b0 = b1;
        f0 = f1;
        b1 = b2;
    }
    H->b = b1;
    return H->b > 0.0 && H->b < H->W;
}

/* ---------------------------------------------------------------- mesh */

typedef struct {
    double (*v)[3];
    int nv, capv;
    int (*t)[3];
    int nt, capt;
} Builder;

static int addVertex(Builder *B, double x, double y, double z)
{
    if (B->nv == B->capv) return -1;
    B->v[B->nv][0] = x;
    B->v[B->nv][1] = y;
    B->v[B->nv][2] = z;
    return B->nv++;
}

static bool addTri(Builder *B, int a, int b, int c)
{
    if (a == b || b == c || a == c) return true; /* collapsed at the stem */
    if (B->nt == B->capt) return false;
    B->t[B->nt][0] = a;
    B->t[B->nt][1] = b;
    B->t[B->nt][2] = c;
    B->nt++;
    return true;
}

/* The port demihull as the exact mirror image of the starboard one (y -> -y,
 * each triangle's order reversed to keep it counter-clockwise from outside):
 * the same quads cut along mirrored diagonals, so that the two hulls, and so
 * every force on them, mirror to the last bit. */
static bool mirrorDemihull(Builder *B)
{
    int nv = B->nv, nt = B->nt;
    if (2 * nv > B->capv || 2 * nt > B->capt) return false;
    for (int i = 0; i < nv; i++) {
        B->v[nv + i][0] = B->v[i][0];
        B->v[nv + i][1] = -B->v[i][1];
        B->v[nv + i][2] = B->v[i][2];
    }
    for (int t = 0; t < nt; t++) {
        B->t[nt + t][0] = nv + B->t[t][0];
        B->t[nt + t][1] = nv + B->t[t][2];
        B->t[nt + t][2] = nv + B->t[t][1];
    }
    B->nv = 2 * nv;
    B->nt = 2 * nt;
    return true;
}

/* One demihull centred on y = yc. ns stations (the last one the stem),
 * np = 2 m + 3 points per section loop. */
static bool buildDemihull(Builder *B, const Hull *H, double yc, int n1, int n2)
{
    int m = H->m, np = 2 * m + 3, ns = n1 + n2; /* stations 0..ns, ns = stem */
    int base = B->nv;
    /* loop order seen from ahead (from +x, y to the left... here y port):
     * keel, starboard bilge up to the waterline, starboard deck corner, port
     * deck corner, port waterline down to the keel: counter-clockwise in the
     * (y, z) plane seen from +x, so that the sides sweep outward. */
    for (int i = 0; i < ns; i++) {
        double x = i <= n1 ? H->xm * i / n1 : H->xm + (H->L - H->xm) * (i - n1) / n2;
        double h, d;
        sectionSize(H, x, &h, &d);
        if (addVertex(B, x, yc, -d) < 0) return false; /* keel, k = 0 */
        for (int j = 1; j <= m; j++) {                 /* starboard, k = j */
            double s, z;
            quarterPoint(m, j, &s, &z);
            if (addVertex(B, x, yc - h * s, d * z) < 0) return false;
        }
        if (addVertex(B, x, yc - h, DECK_Z) < 0) return false; /* k = m + 1 */
        if (addVertex(B, x, yc + h, DECK_Z) < 0) return false; /* k = m + 2 */
        for (int j = m; j >= 1; j--) {                          /* port, k = 2 m + 3 - j */
            double s, z;
            quarterPoint(m, j, &s, &z);
            if (addVertex(B, x, yc + h * s, d * z) < 0) return false;
        }
    }
    /* the stem at x = L: m + 1 points from its foot to the waterline, the top */
    int stem = B->nv;
    double hL, dL;
    sectionSize(H, H->L, &hL, &dL);
    for (int j = 0; j <= m; j++) {
        double s, z;
        quarterPoint(m, j, &s, &z);
        if (addVertex(B, H->L, yc, dL * z) < 0) return false;
    }
    if (addVertex(B, H->L, yc, DECK_Z) < 0) return false;
    int stemMap[2 * 64 + 3];
    for (int k = 0; k < np; k++) {
        int j;
        if (k == 0) j = 0;
        else if (k <= m) j = k;
        else if (k <= m + 2) j = m + 1; /* deck corners -> top */
        else j = 2 * m + 3 - k;
        stemMap[k] = stem + j;
    }
    int transomCentre = addVertex(B, 0.0, yc, 0.0);
    if (transomCentre < 0) return false;

#define V(i, k) (base + (i) * np + (k))
    for (int i = 0; i < ns; i++)
        for (int k = 0; k < np; k++) {
            int k1 = (k + 1) % np;
            int a = V(i, k), b = V(i, k1);
            int c = i + 1 < ns ? V(i + 1, k1) : stemMap[k1];
            int d = i + 1 < ns ? V(i + 1, k) : stemMap[k];
            if (!addTri(B, a, c, b) || !addTri(B, a, d, c)) return false;
        }
    for (int k = 0; k < np; k++)
        if (!addTri(B, transomCentre, V(0, k), V(0, (k + 1) % np))) return false;
#undef V
    return true;
}

/* Submerged volume [m^3], its x moment [m^4], waterplane area [m^2] and
 * wetted area [m^2] of a closed mesh whose facets all lie on one side of
 * z = 0 (divergence theorem with F = (0, 0, z) and (0, 0, x z); the
 * waterplane contributes nothing since z = 0 there). */
static void meshBelowWater(const fc_Mesh *M, double *v, double *mx, double *awp, double *sw)
{
    *v = *mx = *awp = *sw = 0.0;
    for (int t = 0; t < M->ntri; t++) {
        const double *p0 = M->vert[M->tri[t][0]], *p1 = M->vert[M->tri[t][1]], *p2 = M->vert[M->tri[t][2]];
        if (p0[2] > 0.0 || p1[2] > 0.0 || p2[2] > 0.0) continue;
        double e1[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
        double e2[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
        double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
        double nz = 0.5 * n[2]; /* n_z dS [m^2] */
        *v += nz * (p0[2] + p1[2] + p2[2]) / 3.0;
        /* x z is quadratic: the edge-midpoint rule is exact */
        double q = 0.0;
        const double *p[3] = {p0, p1, p2};
        for (int k = 0; k < 3; k++) {
            const double *a = p[k], *b = p[(k + 1) % 3];
            q += 0.25 * (a[0] + b[0]) * (a[2] + b[2]);
        }
        *mx += nz * q / 3.0;
        *awp -= nz;
        *sw += 0.5 * sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    }
}

static void usage(FILE *f)
{
    fprintf(f,
            "usage: fc_hullgen [--facets N] [--out FILE] [--config yacht.xml]\n"
            "  --facets N   about N facets in all, %d..%d (default %d)\n"
            "  --out FILE   binary STL to write (default hull.stl)\n"
            "  --config F   yacht configuration: length, width, draft, masses, water density\n"
            "               (default %s)\n",
            FACETS_MIN, FACETS_MAX, FACETS_DEFAULT, FC_DEFAULT_CONFIG);
}

int main(int argc, char **argv)
{
    long facets = FACETS_DEFAULT;
    const char *out = "hull.stl", *config = FC_DEFAULT_CONFIG;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return 0;
        }
        if (i + 1 >= argc) {
            fprintf(stderr, "fc_hullgen: '%s' needs a value or is unknown\n", argv[i]);
            usage(stderr);
            return 2;
        }
        if (strcmp(argv[i], "--facets") == 0) {
            char *end = NULL;
            errno = 0;
            facets = strtol(argv[++i], &end, 10);
            if (errno || *end || facets < FACETS_MIN || facets > FACETS_MAX) {
                fprintf(stderr, "fc_hullgen: --facets '%s': expected an integer in %d..%d\n", argv[i], FACETS_MIN,
                        FACETS_MAX);
                return 2;
            }
        } else if (strcmp(argv[i], "--out") == 0) {
            out = argv[++i];
        } else if (strcmp(argv[i], "--config") == 0) {
            config = argv[++i];
        } else {
            fprintf(stderr, "fc_hullgen: unknown option '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
    }

    char err[FC_MESSAGE_MAX];
    fc_Config cfg;
    if (fc_ConfigLoad(config, &cfg, err, sizeof err) != FC_OK) {
        fprintf(stderr, "fc_hullgen: %s\n", err);
        return 1;
    }
    fc_MassProperties mp = fc_MassCompose(cfg.component, FC_COMPONENT_COUNT);
    double volumeTarget = mp.mass / cfg.env.waterDensity; /* both hulls [m^3] */

    /* density: m segments per quarter section, ns stations; per demihull
     * 2 np ns + np - 1 facets with np = 2 m + 3 */
    Hull H = {cfg.length, cfg.width, cfg.draft, 0.0, 0.0, 0, 0.0};
    H.m = (int)lround(sqrt((double)facets / 110.0));
    if (H.m < 2) H.m = 2;
    if (H.m > 64) H.m = 64;
    H.aq = quarterArea(H.m);
    int np = 2 * H.m + 3;
    int ns = (int)lround((0.5 * (double)facets - np + 1) / (2.0 * np));
    if (ns < 6) ns = 6;

    if (!solveShape(&H, volumeTarget, mp.cg[0])) {
        fprintf(stderr,
                "fc_hullgen: %s: no demihull of this family displaces %.6g m^3 with its centre of buoyancy at "
                "x = %.6g m (LOA %.6g m, width %.6g m, draft %.6g m)\n",
                config, volumeTarget, mp.cg[0], H.L, H.W, H.T);
        return 1;
    }
    int n1 = (int)lround(ns * H.xm / H.L);
    if (n1 < 2) n1 = 2;
    if (n1 > ns - 2) n1 = ns - 2;
    int n2 = ns - n1;
    double spacing = H.W - H.b;

    Builder B = {0};
    B.capv = 2 * (ns * np + H.m + 3);
    B.capt = 2 * (2 * np * ns + np);
    B.v = malloc((size_t)B.capv * sizeof *B.v);
    B.t = malloc((size_t)B.capt * sizeof *B.t);
    int rc = 1;
    fc_Mesh mesh = {0}, back = {0};
    if (!B.v || !B.t) {
        fprintf(stderr, "fc_hullgen: out of memory\n");
        goto done;
    }
    if (!buildDemihull(&B, &H, -0.5 * spacing, n1, n2) || !mirrorDemihull(&B)) {
        fprintf(stderr, "fc_hullgen: internal error: mesh arrays too small\n");
        goto done;
    }
    if (fc_MeshFromArrays("fc_hullgen mesh", (const double(*)[3])B.v, B.nv, (const int(*)[3])B.t, B.nt, &mesh, err,
                          sizeof err) != FC_OK) {
        fprintf(stderr, "fc_hullgen: %s\n", err);
        goto done;
    }
    char header[81];
    snprintf(header, sizeof header, "foilcat fc_hullgen: 2 demihulls, LOA %.2f m, beam %.4f m, spacing %.4f m", H.L,
             H.b, spacing);
    if (fc_MeshWriteSTL(out, &mesh, header, err, sizeof err) != FC_OK) {
        fprintf(stderr, "fc_hullgen: %s\n", err);
        goto done;
    }
    /* read back what was written (single-precision coordinates) */
    if (fc_MeshLoadSTL(out, &back, err, sizeof err) != FC_OK) {
        fprintf(stderr, "fc_hullgen: the mesh written does not read back: %s\n", err);
        goto done;
    }
    double vsub, mx, vtop;
    parametricVolume(&H, &vsub, &mx, &vtop);
    double mv, mmx, awp, sw;
    meshBelowWater(&back, &mv, &mmx, &awp, &sw);
    printf("fc_hullgen: %s (from %s)\n", out, config);
    printf("  target: mass %.6g kg / water %.6g kg/m3 = %.6f m3; composite CoG x = %.6f m\n", mp.mass,
           cfg.env.waterDensity, volumeTarget, mp.cg[0]);
    printf("  chosen: waterline beam b = %.6f m, maximum section at x = %.6f m, draft %.4f m\n", H.b, H.xm, H.T);
    printf("          centreline spacing W - b = %.6f m (demihull centrelines at y = +-%.6f m)\n", spacing,
           0.5 * spacing);
    printf("  mesh: %d facets (%d segments per quarter section, %d stations per hull), %d vertices, %d shells\n",
           back.ntri, H.m, ns + 1, back.nvert, back.nshell);
    printf("  submerged volume, both hulls: parametric %.6f m3, mesh %.6f m3 (%+.2e relative)\n", 2.0 * vsub, mv,
           mv / (2.0 * vsub) - 1.0);
    printf("  centre of buoyancy x: parametric %.6f m, mesh %.6f m\n", mx / vsub, mmx / mv);
    printf("  closed volume to the deck z = %.2f m: parametric %.6f m3, mesh %.6f m3 (%+.2e relative)\n", DECK_Z,
           2.0 * (vsub + vtop), back.volume, back.volume / (2.0 * (vsub + vtop)) - 1.0);
    printf("  mesh at rest: waterplane area %.4f m2, wetted surface %.4f m2 (both hulls)\n", awp, sw);
    printf("  bounding box: x %.4f..%.4f, y %.4f..%.4f, z %.4f..%.4f m\n", back.lo[0], back.hi[0], back.lo[1],
           back.hi[1], back.lo[2], back.hi[2]);
    rc = 0;
done:
    fc_MeshFree(&mesh);
    fc_MeshFree(&back);
    free(B.v);
    free(B.t);
    return rc;
}
