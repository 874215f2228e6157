/* Unit tests of the STL reader and mesh checks (src/stl.c, mesh.h): exact
 * volumes of a unit cube read from arrays, ASCII and binary; the committed
 * hull; every load failure with its message; a 100k-facet sphere (timed,
 * not asserted); the hierarchy's selection (fc_HullSelect, hull.h) against
 * a sort, with and without its medians of medians. The bad files are
 * written here, in the working directory. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "check.h"
#include "hull.h"
#include "mesh.h"

#define PI 3.14159265358979323846

static const double CUBE_V[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                    {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
/* counter-clockwise seen from outside */
static const int CUBE_T[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                  {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};

/* A soup of up to 64 facets, 9 coordinates each. */
typedef struct {
    double v[64][9];
    int n;
} Soup;

static void soupAdd(Soup *s, const double a[3], const double b[3], const double c[3])
{
    memcpy(&s->v[s->n][0], a, 3 * sizeof(double));
    memcpy(&s->v[s->n][3], b, 3 * sizeof(double));
    memcpy(&s->v[s->n][6], c, 3 * sizeof(double));
    s->n++;
}

/* the unit cube translated by (dx, dy, dz); flip: facet index to reverse, -1
 * none, -2 all */
static void soupCube(Soup *s, double dx, double dy, double dz, int flip)
{
    for (int t = 0; t < 12; t++) {
        double p[3][3];
        for (int k = 0; k < 3; k++) {
            const double *q = CUBE_V[CUBE_T[t][k]];
            p[k][0] = q[0] + dx;
            p[k][1] = q[1] + dy;
            p[k][2] = q[2] + dz;
        }
        if (flip == t || flip == -2)
            soupAdd(s, p[0], p[2], p[1]);
        else
            soupAdd(s, p[0], p[1], p[2]);
    }
}

static void writeBytes(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        exit(2);
    }
    if (n && fwrite(data, 1, n, f) != n) exit(2);
    fclose(f);
}

/* ASCII with irregular spacing and case; normals are junk (ignored) */
static void writeAscii(const char *path, const Soup *s)
{
    FILE *f = fopen(path, "w");
    if (!f) exit(2);
    fprintf(f, "solid test cube\n");
    for (int t = 0; t < s->n; t++) {
        fprintf(f, t % 2 ? "  FACET   normal 0 0 0\n\tOuter Loop\n" : "facet normal 1e3 -5 7\n  outer loop\n");
        for (int k = 0; k < 3; k++)
            fprintf(f, t % 3 ? "    vertex %.17g %.17g %.17g\n" : "\t VERTEX\t%.17g  %.17g   %.17g \r\n", s->v[t][3 * k],
                    s->v[t][3 * k + 1], s->v[t][3 * k + 2]);
        fprintf(f, "  endloop\n endfacet\n");
    }
    fprintf(f, "endsolid test cube\n");
    fclose(f);
}

static void put32(unsigned char *p, uint32_t u)
{
    for (int i = 0; i < 4; i++) p[i] = (unsigned char)(u >> (8 * i) & 0xff);
}

/* binary, header beginning with "solid" (allowed), `count` stored in the
 * header, the file cut short by `cut` bytes */
static void writeBinary(const char *path, const Soup *s, uint32_t count, size_t cut)
{
    static unsigned char buf[84 + 50 * 64];
    memset(buf, 0, sizeof buf);
    memcpy(buf, "solid but binary", 16);
    put32(buf + 80, count);
    for (int t = 0; t < s->n; t++)
        for (int k = 0; k < 9; k++) {
            float f = (float)s->v[t][k];
            uint32_t u;
            memcpy(&u, &f, 4);
            put32(buf + 84 + 50 * t + 12 + 4 * k, u);
        }
    writeBytes(path, buf, 84 + 50 * (size_t)s->n - cut);
}

static bool zeroed(const fc_Mesh *m)
{
    return m->ntri == 0 && m->nvert == 0 && !m->vert && !m->tri && !m->shell && m->volume == 0.0;
}

static bool sameMesh(const fc_Mesh *a, const fc_Mesh *b)
{
    return a->nvert == b->nvert && a->ntri == b->ntri && a->nshell == b->nshell &&
           memcmp(a->vert, b->vert, (size_t)a->nvert * sizeof a->vert[0]) == 0 &&
           memcmp(a->tri, b->tri, (size_t)a->ntri * sizeof a->tri[0]) == 0 && a->volume == b->volume;
}

/* Loads `path`, expects failure with both words in the message. */
static void expectFailure(fc_TestCounts *c, const char *path, const char *word1, const char *word2)
{
    fc_Mesh m;
    char err[FC_MESSAGE_MAX] = "";
    fc_Status st = fc_MeshLoadSTL(path, &m, err, sizeof err);
    CHECK_TRUE(c, st == FC_ERROR, "%s loaded", path);
    CHECK_TRUE(c, zeroed(&m), "%s: mesh not zeroed after failure", path);
    CHECK_TRUE(c, strstr(err, path) != NULL, "message does not name the file: %s", err);
    CHECK_TRUE(c, strstr(err, word1) != NULL, "message lacks '%s': %s", word1, err);
    CHECK_TRUE(c, !word2 || strstr(err, word2) != NULL, "message lacks '%s': %s", word2 ? word2 : "", err);
    printf("  %-24s -> %s\n", path, err);
    fc_MeshFree(&m);
}

/* Writes `text` to `path`, then expects its failure as expectFailure does. */
static void expectTextFailure(fc_TestCounts *c, const char *path, const char *text, const char *word1,
                              const char *word2)
{
    writeBytes(path, text, strlen(text));
    expectFailure(c, path, word1, word2);
}

static double seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void testCube(fc_TestCounts *c)
{
    char err[FC_MESSAGE_MAX];
    fc_Mesh a, b, d, e;
    CHECK_TRUE(c, fc_MeshFromArrays("cube", CUBE_V, 8, CUBE_T, 12, &a, err, sizeof err) == FC_OK, "%s", err);
    CHECK_NEAR(c, a.volume, 1.0, 1e-15, "cube volume");
    CHECK_TRUE(c, a.nvert == 8 && a.ntri == 12 && a.nshell == 1 && a.degenerate == 0, "cube counts %d %d %d %d",
               a.nvert, a.ntri, a.nshell, a.degenerate);
    CHECK_TRUE(c, a.lo[0] == 0 && a.lo[1] == 0 && a.lo[2] == 0 && a.hi[0] == 1 && a.hi[1] == 1 && a.hi[2] == 1,
               "cube bounding box");
    for (int t = 0; t < a.ntri; t++) CHECK_TRUE(c, a.shell[t] == 0, "shell of triangle %d", t);

    Soup s = {.n = 0};
    soupCube(&s, 0, 0, 0, -1);
    writeAscii("mesh_cube_ascii.stl", &s);
    writeBinary("mesh_cube_binary.stl", &s, 12, 0);
    CHECK_TRUE(c, fc_MeshLoadSTL("mesh_cube_ascii.stl", &b, err, sizeof err) == FC_OK, "%s", err);
    CHECK_TRUE(c, fc_MeshLoadSTL("mesh_cube_binary.stl", &d, err, sizeof err) == FC_OK, "%s", err);
    CHECK_TRUE(c, sameMesh(&a, &b), "ASCII cube differs from the arrays");
    /* every form of decimal notation: signs, a point without digits on one
     * side, exponents in either case (the unit cube's 0 and 1) */
    {
        static const char *const forms[2][6] = {{"0", "+0", ".0", "0.", "0.e5", "+0.0E-3"},
                                                {"1", "+1.", "1.000", "10e-1", ".1E1", "1e+0"}};
        FILE *f = fopen("mesh_cube_forms.stl", "w");
        if (!f) exit(2);
        fprintf(f, "solid forms\n");
        int k = 0;
        for (int t = 0; t < s.n; t++) {
            /* the normals, ignored, may be inf or nan (some writers put them on degenerate facets) */
            fprintf(f, t % 3 ? "facet normal 0 0 0\nouter loop\n" : "facet normal nan -NaN -inf\nouter loop\n");
            for (int j = 0; j < 3; j++, k++)
                fprintf(f, "vertex %s %s %s\n", forms[s.v[t][3 * j] != 0.0][k % 6],
                        forms[s.v[t][3 * j + 1] != 0.0][(k + 1) % 6], forms[s.v[t][3 * j + 2] != 0.0][(k + 2) % 6]);
            fprintf(f, "endloop\nendfacet\n");
        }
        fprintf(f, "endsolid forms\n");
        fclose(f);
        fc_Mesh forms2;
        CHECK_TRUE(c, fc_MeshLoadSTL("mesh_cube_forms.stl", &forms2, err, sizeof err) == FC_OK, "%s", err);
        CHECK_TRUE(c, sameMesh(&a, &forms2), "the cube in every decimal form differs from the arrays");
        fc_MeshFree(&forms2);
    }
    CHECK_TRUE(c, sameMesh(&a, &d), "binary cube differs from the arrays");
    CHECK_TRUE(c, fc_MeshWriteSTL("mesh_cube_written.stl", &a, "foilcat test cube", err, sizeof err) == FC_OK,
               "%s", err);
    CHECK_TRUE(c, fc_MeshLoadSTL("mesh_cube_written.stl", &e, err, sizeof err) == FC_OK, "%s", err);
    CHECK_TRUE(c, sameMesh(&a, &e), "written cube differs");
    fc_MeshFree(&a);
    fc_MeshFree(&b);
    fc_MeshFree(&d);
    fc_MeshFree(&e);
    CHECK_TRUE(c, zeroed(&a), "fc_MeshFree zeroes");
    fc_MeshFree(&a); /* twice is harmless */
    fc_MeshFree(NULL);

    /* a cube with duplicated corner vertices welds to 8 */
    double v[36][3];
    int t[12][3];
    for (int i = 0; i < 12; i++)
        for (int k = 0; k < 3; k++) {
            memcpy(v[3 * i + k], CUBE_V[CUBE_T[i][k]], sizeof v[0]);
            t[i][k] = 3 * i + k;
        }
    CHECK_TRUE(c, fc_MeshFromArrays("soup", (const double(*)[3])v, 36, (const int(*)[3])t, 12, &a, err, sizeof err) ==
                      FC_OK,
               "%s", err);
    CHECK_TRUE(c, a.nvert == 8 && a.volume == 1.0, "welded soup: %d vertices, volume %g", a.nvert, a.volume);
    fc_MeshFree(&a);

    /* translated far from the origin: the volume stays exact */
    s.n = 0;
    soupCube(&s, 1000.0, -2000.0, 3000.0, -1);
    writeBinary("mesh_cube_far.stl", &s, 12, 0);
    CHECK_TRUE(c, fc_MeshLoadSTL("mesh_cube_far.stl", &a, err, sizeof err) == FC_OK, "%s", err);
    CHECK_NEAR(c, a.volume, 1.0, 1e-12, "translated cube volume");
    fc_MeshFree(&a);
}

static void testShells(fc_TestCounts *c)
{
    char err[FC_MESSAGE_MAX];
    fc_Mesh m;
    Soup s = {.n = 0};
    soupCube(&s, 0, 5, 0, -1);  /* port, written first */
    soupCube(&s, 0, -5, 0, -1); /* starboard */
    writeBinary("mesh_two_cubes.stl", &s, (uint32_t)s.n, 0);
    CHECK_TRUE(c, fc_MeshLoadSTL("mesh_two_cubes.stl", &m, err, sizeof err) == FC_OK, "%s", err);
    CHECK_TRUE(c, m.nshell == 2, "two cubes: %d shells", m.nshell);
    CHECK_NEAR(c, m.volume, 2.0, 1e-14, "two cubes volume");
    bool ok = true;
    for (int t = 0; t < m.ntri; t++) {
        double y = m.vert[m.tri[t][0]][1];
        ok = ok && m.shell[t] == (y > 0 ? 1 : 0);
    }
    CHECK_TRUE(c, ok, "shell 0 must be the one at y < 0, shell 1 at y > 0");
    fc_MeshFree(&m);
}

static void testDegenerate(fc_TestCounts *c)
{
    char err[FC_MESSAGE_MAX];
    fc_Mesh m;
    Soup s = {.n = 0};
    soupCube(&s, 0, 0, 0, -1);
    const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, mid[3] = {0.5, 0, 0}, top[3] = {1, 1, 1};
    soupAdd(&s, a, b, a);   /* repeated vertex */
    soupAdd(&s, a, mid, b); /* collinear: zero area, on a cube edge */
    soupAdd(&s, top, top, top);
    writeAscii("mesh_degenerate.stl", &s);
    CHECK_TRUE(c, fc_MeshLoadSTL("mesh_degenerate.stl", &m, err, sizeof err) == FC_OK, "%s", err);
    CHECK_TRUE(c, m.degenerate == 3, "degenerate facets counted: %d", m.degenerate);
    CHECK_TRUE(c, m.ntri == 12 && m.nvert == 8, "degenerate dropped: %d facets, %d vertices", m.ntri, m.nvert);
    CHECK_NEAR(c, m.volume, 1.0, 1e-15, "cube with degenerate facets: volume");
    fc_MeshFree(&m);

    s.n = 0;
    soupAdd(&s, a, b, a);
    soupAdd(&s, a, mid, b);
    writeBinary("mesh_all_degenerate.stl", &s, 2, 0);
    expectFailure(c, "mesh_all_degenerate.stl", "no facets left", "2 degenerate");
}

static void testFailures(fc_TestCounts *c)
{
    char err[FC_MESSAGE_MAX];
    Soup s = {.n = 0};

    writeBytes("mesh_empty.stl", "", 0);
    expectFailure(c, "mesh_empty.stl", "empty", NULL);
    writeBytes("mesh_blank.stl", " \n\t\n", 4);
    expectFailure(c, "mesh_blank.stl", "empty", NULL);

    soupCube(&s, 0, 0, 0, -1);
    writeBinary("mesh_truncated.stl", &s, 12, 7);
    expectFailure(c, "mesh_truncated.stl", "truncated binary", "12 facets");
    writeBinary("mesh_overcount.stl", &s, 13, 0);
    expectFailure(c, "mesh_overcount.stl", "truncated binary", "13 facets");
    const unsigned char shortBin[20] = {0x80, 0, 1, 2};
    writeBytes("mesh_short.stl", shortBin, sizeof shortBin);
    expectFailure(c, "mesh_short.stl", "truncated binary", NULL);

    const char *bad = "solid x\n"
                      "facet normal 0 0 1\n"
                      "  outer loop\n"
                      "    vertex 0 0 0\n"
                      "    vertex 1 0\n" /* line 5: a coordinate missing, seen at line 6 */
                      "    vertex 0 1 0\n"
                      "  endloop\n"
                      "endfacet\n"
                      "endsolid x\n";
    expectTextFailure(c, "mesh_malformed.stl", bad, "mesh_malformed.stl:6:", "malformed ASCII");
    const char *bad2 = "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n"
                       " endloop\nendfacet\nendsolid x\ngarbage\n";
    expectTextFailure(c, "mesh_trailing.stl", bad2, "mesh_trailing.stl:10:", "malformed ASCII");
    const char *bad3 = "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0x\n";
    expectTextFailure(c, "mesh_badnumber.stl", bad3, "mesh_badnumber.stl:4:", "a number");
    const char *notstl = "hello world\n";
    expectTextFailure(c, "mesh_notstl.stl", notstl, "mesh_notstl.stl:1:", "'solid'");
    const char *none = "solid nothing\nendsolid nothing\n";
    expectTextFailure(c, "mesh_nofacets.stl", none, "no facets", NULL);

    /* numbers in decimal notation only (src/numbers/numbers.h): strtod would read
     * C's hexadecimal notation, inf and nan; each is refused at its line,
     * named by its kind, never quoted (the ignored normals take inf and nan,
     * not hexadecimal notation) */
    const char *hexVertex = "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 0x1p0 0 0\n";
    expectTextFailure(c, "mesh_hex.stl", hexVertex,
                      "mesh_hex.stl:5: malformed ASCII STL: expected a number, found a number in hexadecimal notation",
                      NULL);
    const char *hexNormal = "solid x\nfacet normal 0x1p0 0 1\n outer loop\n";
    expectTextFailure(c, "mesh_hexnormal.stl", hexNormal, "mesh_hexnormal.stl:2:",
                      "found a number in hexadecimal notation");
    const char *beyond =
        "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1e999 0\n";
    expectTextFailure(c, "mesh_beyond.stl", beyond, "mesh_beyond.stl:6:",
                      "found a number beyond the range of a double");
    {
        fc_Mesh m;
        char err[FC_MESSAGE_MAX] = "";
        fc_MeshLoadSTL("mesh_hex.stl", &m, err, sizeof err);
        CHECK_TRUE(c, strstr(err, "0x1p0") == NULL, "the file's text is not quoted: %s", err);
        fc_MeshFree(&m);
    }
    Soup n = s;
    n.v[2][4] = NAN; /* facet 3, vertex 2: line 19 of writeAscii's file, 7 lines a facet */
    writeAscii("mesh_nan.stl", &n);
    expectFailure(c, "mesh_nan.stl", "mesh_nan.stl:19:", "found 'nan', not a finite number");
    n = s;
    n.v[1][8] = INFINITY; /* facet 2, vertex 3 */
    writeBinary("mesh_inf.stl", &n, 12, 0);
    expectFailure(c, "mesh_inf.stl", "facet 2", "NaN or Inf");

    Soup o = s;
    o.n = 11; /* the last facet (1,6,5) missing */
    writeBinary("mesh_open.stl", &o, 11, 0);
    expectFailure(c, "mesh_open.stl", "open edge", "(1, 0, 1)");

    Soup nm = {.n = 0};
    soupCube(&nm, 0, 0, 0, -1);
    soupCube(&nm, 1, 1, 0, -1); /* shares the edge (1,1,0)-(1,1,1) only */
    writeBinary("mesh_nonmanifold.stl", &nm, (uint32_t)nm.n, 0);
    expectFailure(c, "mesh_nonmanifold.stl", "non-manifold", "(1, 1, 0)");

    Soup fl = {.n = 0};
    soupCube(&fl, 0, 0, 0, 4);
    writeAscii("mesh_oneflipped.stl", &fl);
    expectFailure(c, "mesh_oneflipped.stl", "inconsistent orientation", "facet");

    Soup inv = {.n = 0};
    soupCube(&inv, 0, 3, 0, -1); /* a good shell and an inverted one */
    soupCube(&inv, 0, 0, 0, -2);
    writeBinary("mesh_inverted.stl", &inv, (uint32_t)inv.n, 0);
    expectFailure(c, "mesh_inverted.stl", "flipped shell", "inward normals");

    expectFailure(c, "mesh_does_not_exist.stl", "cannot open", NULL);

    fc_Mesh m;
    const int badTri[1][3] = {{0, 1, 9}};
    CHECK_TRUE(c, fc_MeshFromArrays("arrays", CUBE_V, 8, badTri, 1, &m, err, sizeof err) == FC_ERROR,
               "index out of range accepted");
    CHECK_TRUE(c, zeroed(&m) && strstr(err, "arrays") && strstr(err, "index 9"), "%s", err);
    CHECK_TRUE(c, fc_MeshFromArrays("arrays", CUBE_V, 8, CUBE_T, 0, &m, err, sizeof err) == FC_ERROR,
               "no triangles accepted");
    CHECK_TRUE(c, zeroed(&m) && strstr(err, "no facets"), "%s", err);
    const int flipped[12][3] = {{0, 1, 2}, {0, 2, 3}, {4, 6, 5}, {4, 7, 6}, {0, 5, 1}, {0, 4, 5},
                                {3, 6, 7}, {3, 2, 6}, {0, 7, 4}, {0, 3, 7}, {1, 6, 2}, {1, 5, 6}};
    CHECK_TRUE(c, fc_MeshFromArrays("inverted cube", CUBE_V, 8, flipped, 12, &m, err, sizeof err) == FC_ERROR,
               "inverted cube accepted");
    CHECK_TRUE(c, zeroed(&m) && strstr(err, "inverted cube") && strstr(err, "inward normals"), "%s", err);
    CHECK_TRUE(c, fc_MeshWriteSTL("/nonexistent-dir/x.stl", &m, NULL, err, sizeof err) == FC_ERROR, "write");
}

static void testHull(fc_TestCounts *c)
{
    /* resources/hull.stl next to the configuration */
    char path[1024];
    snprintf(path, sizeof path, "%s", FC_TEST_CONFIG);
    char *slash = strrchr(path, '/');
    snprintf(slash ? slash + 1 : path, sizeof path - (size_t)(slash ? slash + 1 - path : 0), "hull.stl");
    char err[FC_MESSAGE_MAX];
    fc_Mesh m;
    CHECK_TRUE(c, fc_MeshLoadSTL(path, &m, err, sizeof err) == FC_OK, "%s", err);
    printf("  %s: %d facets, %d vertices, %d shells, %d degenerate, volume %.6f m3, box x %.3f..%.3f y %.3f..%.3f "
           "z %.3f..%.3f m\n",
           path, m.ntri, m.nvert, m.nshell, m.degenerate, m.volume, m.lo[0], m.hi[0], m.lo[1], m.hi[1], m.lo[2],
           m.hi[2]);
    CHECK_TRUE(c, m.nshell == 2, "hull: %d shells", m.nshell);
    CHECK_TRUE(c, m.degenerate == 0, "hull: %d degenerate", m.degenerate);
    CHECK_TRUE(c, m.ntri > 3000 && m.ntri < 5000, "hull: %d facets", m.ntri);
    /* plausible: more than the 2.31 m3 displaced, less than two boxes of
     * LOA x 1 m x (0.22 + 0.6) m */
    CHECK_TRUE(c, m.volume > 2.31 && m.volume < 2 * 13.45 * 1.0 * 0.82, "hull volume %g", m.volume);
    CHECK_NEAR(c, m.lo[0], 0.0, 1e-6, "transom at x = 0");
    CHECK_NEAR(c, m.hi[0], 13.45, 1e-5, "bow at x = LOA");
    CHECK_NEAR(c, m.hi[1] - m.lo[1], 8.47, 1e-5, "outer waterlines span the overall width");
    CHECK_NEAR(c, m.lo[2], -0.22, 1e-6, "draft");
    /* per-shell volume and side */
    double v[2] = {0, 0}, ymean[2] = {0, 0};
    int n[2] = {0, 0};
    for (int t = 0; t < m.ntri; t++) {
        int s = m.shell[t];
        if (s < 0 || s > 1) continue;
        const double *p0 = m.vert[m.tri[t][0]], *p1 = m.vert[m.tri[t][1]], *p2 = m.vert[m.tri[t][2]];
        double q0[3] = {p0[0], p0[1] - (s ? 3.8 : -3.8), p0[2]}, q1[3] = {p1[0], p1[1] - (s ? 3.8 : -3.8), p1[2]},
               q2[3] = {p2[0], p2[1] - (s ? 3.8 : -3.8), p2[2]};
        v[s] += (q0[0] * (q1[1] * q2[2] - q1[2] * q2[1]) - q0[1] * (q1[0] * q2[2] - q1[2] * q2[0]) +
                 q0[2] * (q1[0] * q2[1] - q1[1] * q2[0])) /
                6.0;
        ymean[s] += p0[1];
        n[s]++;
    }
    CHECK_TRUE(c, n[0] == n[1], "demihulls of %d and %d facets", n[0], n[1]);
    CHECK_TRUE(c, ymean[0] < 0 && ymean[1] > 0, "shell 0 starboard, shell 1 port");
    CHECK_NEAR(c, v[0] + v[1], m.volume, 1e-9 * m.volume, "shell volumes add up");
    CHECK_NEAR(c, v[0], v[1], 1e-6 * m.volume, "equal demihulls");
    fc_MeshFree(&m);
}

/* UV sphere of radius 1: 2 nlon (nlat - 1) facets */
static void testLarge(fc_TestCounts *c)
{
    const int nlat = 201, nlon = 250;
    int nv = 2 + (nlat - 1) * nlon, nt = 2 * nlon * (nlat - 1);
    double(*v)[3] = malloc((size_t)nv * sizeof *v);
    int(*t)[3] = malloc((size_t)nt * sizeof *t);
    if (!v || !t) {
        CHECK_TRUE(c, false, "out of memory");
        free(v);
        free(t);
        return;
    }
    v[0][0] = 0, v[0][1] = 0, v[0][2] = 1;
    for (int i = 1; i < nlat; i++)
        for (int j = 0; j < nlon; j++) {
            double th = PI * i / nlat, ph = 2 * PI * j / nlon;
            double *p = v[1 + (i - 1) * nlon + j];
            p[0] = sin(th) * cos(ph);
            p[1] = sin(th) * sin(ph);
            p[2] = cos(th);
        }
    int south = nv - 1, k = 0;
    v[south][0] = 0, v[south][1] = 0, v[south][2] = -1;
#define R(i, j) (1 + ((i) - 1) * nlon + ((j) % nlon))
    for (int j = 0; j < nlon; j++) {
        t[k][0] = 0, t[k][1] = R(1, j), t[k][2] = R(1, j + 1), k++;
        t[k][0] = south, t[k][1] = R(nlat - 1, j + 1), t[k][2] = R(nlat - 1, j), k++;
        for (int i = 1; i < nlat - 1; i++) {
            t[k][0] = R(i, j), t[k][1] = R(i + 1, j), t[k][2] = R(i + 1, j + 1), k++;
            t[k][0] = R(i, j), t[k][1] = R(i + 1, j + 1), t[k][2] = R(i, j + 1), k++;
        }
    }
#undef R
    char err[FC_MESSAGE_MAX];
    fc_Mesh m, r;
    CHECK_TRUE(c, k == nt, "sphere facets");
    CHECK_TRUE(c, fc_MeshFromArrays("sphere", (const double(*)[3])v, nv, (const int(*)[3])t, nt, &m, err,
                                    sizeof err) == FC_OK,
               "%s", err);
    CHECK_TRUE(c, fc_MeshWriteSTL("mesh_sphere_100k.stl", &m, "sphere", err, sizeof err) == FC_OK, "%s", err);
    double t0 = seconds();
    fc_Status st = fc_MeshLoadSTL("mesh_sphere_100k.stl", &r, err, sizeof err);
    double dt = seconds() - t0;
    CHECK_TRUE(c, st == FC_OK, "%s", err);
    printf("  100k-facet sphere (binary): %d facets, %d vertices loaded and checked in %.3f s\n", r.ntri, r.nvert,
           dt);
    CHECK_TRUE(c, r.ntri == 100000 && r.nshell == 1 && r.degenerate == 0, "sphere: %d facets %d shells", r.ntri,
               r.nshell);
    /* inscribed polyhedron: a little below 4/3 pi */
    CHECK_TRUE(c, r.volume < 4.0 / 3.0 * PI && r.volume > 0.999 * 4.0 / 3.0 * PI, "sphere volume %.9g", r.volume);
    fc_MeshFree(&r);

    /* the same as ASCII */
    FILE *f = fopen("mesh_sphere_100k_ascii.stl", "w");
    if (f) {
        fprintf(f, "solid sphere\n");
        for (int i = 0; i < m.ntri; i++) {
            fprintf(f, "facet normal 0 0 0\n outer loop\n");
            for (int q = 0; q < 3; q++) {
                const double *p = m.vert[m.tri[i][q]];
                fprintf(f, "  vertex %.9g %.9g %.9g\n", p[0], p[1], p[2]);
            }
            fprintf(f, " endloop\nendfacet\n");
        }
        fprintf(f, "endsolid sphere\n");
        fclose(f);
        t0 = seconds();
        st = fc_MeshLoadSTL("mesh_sphere_100k_ascii.stl", &r, err, sizeof err);
        dt = seconds() - t0;
        CHECK_TRUE(c, st == FC_OK && r.ntri == 100000 && r.nshell == 1, "%s", err);
        printf("  100k-facet sphere (ASCII): loaded and checked in %.3f s\n", dt);
        fc_MeshFree(&r);
    }
    fc_MeshFree(&m);
    free(v);
    free(t);
}

static int bySortKey(const void *pa, const void *pb)
{
    const fc_SortItem *a = pa, *b = pb;
    if (a->key != b->key) return a->key < b->key ? -1 : 1;
    return (a->tri > b->tri) - (a->tri < b->tri);
}

/* fc_HullSelect on inputs of every shape a quickselect meets (random, sorted,
 * reversed, one key throughout, organ pipe, few keys), with medians of
 * medians from the start and with median of three first: a[k] must be the
 * item a sort puts at k, the items before it less, the items after it
 * greater, and the items the same. */
static void testSelect(fc_TestCounts *c)
{
    enum { NMAX = 3001 };
    static fc_SortItem a[NMAX], sorted[NMAX], kept[NMAX];
    static const int sizes[] = {1, 2, 3, 4, 5, 6, 7, 11, 24, 25, 26, 97, 640, 3001};
    static const bool mediansTried[] = {true, false};
    unsigned long long rng = 0x9e3779b97f4a7c15ull;
    int bad = 0, runs = 0;
    for (size_t si = 0; si < sizeof sizes / sizeof sizes[0]; si++) {
        const int n = sizes[si];
        for (int shape = 0; shape < 6; shape++) {
            for (int i = 0; i < n; i++) {
                rng = rng * 6364136223846793005ull + 1442695040888963407ull;
                const double r = (double)(rng >> 11) / 9007199254740992.0;
                const double keys[6] = {r, i, n - i, 1.0, i < n / 2 ? i : n - i, (double)((rng >> 20) % 3)};
                kept[i].key = keys[shape];
                kept[i].tri = (int)((i * 7919) % n); /* distinct, not in order */
            }
            memcpy(sorted, kept, (size_t)n * sizeof *sorted);
            qsort(sorted, (size_t)n, sizeof *sorted, bySortKey);
            const int ks[4] = {0, n / 2, n - 1, (int)((rng >> 33) % (unsigned)n)};
            for (size_t ri = 0; ri < sizeof mediansTried / sizeof mediansTried[0]; ri++)
                for (int ki = 0; ki < 4; ki++) {
                    const int k = ks[ki];
                    memcpy(a, kept, (size_t)n * sizeof *a);
                    fc_HullSelect(a, n, k, mediansTried[ri], NULL);
                    bool ok = a[k].key == sorted[k].key && a[k].tri == sorted[k].tri;
                    for (int i = 0; i < n && ok; i++)
                        ok = i < k ? bySortKey(&a[i], &a[k]) < 0 : i > k ? bySortKey(&a[i], &a[k]) > 0 : true;
                    qsort(a, (size_t)n, sizeof *a, bySortKey);
                    ok = ok && memcmp(a, sorted, (size_t)n * sizeof *a) == 0;
                    if (!ok && bad++ < 5)
                        fprintf(stderr, "select: n %d shape %d medians %d k %d wrong\n", n, shape, (int)mediansTried[ri], k);
                    runs++;
                }
        }
    }
    CHECK_TRUE(c, bad == 0 && runs > 0, "fc_HullSelect agrees with a sort in %d runs (%d wrong)", runs, bad);

    /* the work stays linear where a fixed pivot rule is quadratic (a pivot
     * at the range's first item partitions n^2 / 4 on sorted keys): on
     * sorted, reversed, organ-pipe and random keys of 30000 items the
     * ranges partitioned add up to at most 10 n with medians of medians
     * (T(n) = n + T(n / 5) + T(7 n / 10)), and to at most 18 n with median
     * of three first (8 n while every two rounds leave 3/4 of the range,
     * then 10 n); organ pipes defeat the median of three */
    enum { NW = 30000 };
    static fc_SortItem w[NW];
    for (int shape = 0; shape < 4; shape++)
        for (int r = 0; r < 2; r++) {
            for (int i = 0; i < NW; i++) {
                rng = rng * 6364136223846793005ull + 1442695040888963407ull;
                const double keys[4] = {i, NW - i, i < NW / 2 ? i : NW - i, (double)(rng >> 11)};
                w[i].key = keys[shape];
                w[i].tri = i;
            }
            long work = 0;
            fc_HullSelect(w, NW, NW / 2, r == 0, &work);
            CHECK_TRUE(c, work >= NW && work <= (r == 0 ? 10L : 18L) * NW,
                       "fc_HullSelect's work on 30000 keys of shape %d, medians %d: %ld (at most %d n)", shape, r == 0,
                       work, r == 0 ? 10 : 18);
        }
}

int main(void)
{
    fc_TestCounts c = {0};
    testSelect(&c);
    testCube(&c);
    testShells(&c);
    testDegenerate(&c);
    testFailures(&c);
    testHull(&c);
    testLarge(&c);
    return fc_TestFinish(&c);
}
