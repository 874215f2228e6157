/* foilcat fuzz target: the STL reader and the mesh checks (src/stl.c) on
 * arbitrary bytes, ASCII or binary, through fc_MeshLoadSTLMemory (the reader
 * behind fc_MeshLoadSTL).
 *
 * Properties checked besides "no crash, no leak, no undefined behaviour": a
 * refusal carries a message naming the source and leaves the mesh zeroed; an
 * accepted mesh is what mesh.h promises, checked here independently of the
 * reader: indices in range, no repeated vertex in a triangle, finite vertices
 * inside the bounding box, every directed edge used exactly once and its
 * reverse present (closed, manifold, consistently oriented), shell labels in
 * range and constant across shared edges, a finite positive volume. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "fc_internal.h"
#include "fuzz_check.h"
#include "mesh.h"

#define NAME "fuzz.stl"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct {
    int a, b, tri;
} DirEdge;

static int cmpDirEdge(const void *pa, const void *pb)
{
    const DirEdge *x = pa, *y = pb;
    if (x->a != y->a) return (x->a > y->a) - (x->a < y->a);
    return (x->b > y->b) - (x->b < y->b);
}

static const DirEdge *findEdge(const DirEdge *e, size_t n, int a, int b)
{
    DirEdge key = {a, b, 0};
    return bsearch(&key, e, n, sizeof *e, cmpDirEdge);
}

static void checkMesh(const fc_Mesh *m)
{
    FUZZ_CHECK(m->nvert > 0 && m->ntri > 0 && m->nshell >= 1 && m->nshell <= m->ntri);
    FUZZ_CHECK(m->vert && m->tri && m->shell && m->degenerate >= 0);
    FUZZ_CHECK(isfinite(m->volume) && m->volume > 0.0);
    for (int i = 0; i < m->nvert; i++)
        for (int k = 0; k < 3; k++) {
            FUZZ_CHECK(isfinite(m->vert[i][k]));
            FUZZ_CHECK(m->vert[i][k] >= m->lo[k] && m->vert[i][k] <= m->hi[k]);
        }
    size_t ne = 3 * (size_t)m->ntri;
    DirEdge *e = malloc(ne * sizeof *e);
    FUZZ_CHECK(e != NULL);
    for (int t = 0; t < m->ntri; t++) {
        FUZZ_CHECK(m->shell[t] >= 0 && m->shell[t] < m->nshell);
        for (int k = 0; k < 3; k++) {
            int a = m->tri[t][k], b = m->tri[t][(k + 1) % 3];
            FUZZ_CHECK(a >= 0 && a < m->nvert && a != b);
            e[3 * (size_t)t + (size_t)k] = (DirEdge){a, b, t};
        }
    }
    qsort(e, ne, sizeof *e, cmpDirEdge);
    for (size_t i = 0; i < ne; i++) {
        FUZZ_CHECK(i == 0 || cmpDirEdge(&e[i - 1], &e[i]) != 0); /* each directed edge once */
        const DirEdge *r = findEdge(e, ne, e[i].b, e[i].a);       /* and its reverse present */
        FUZZ_CHECK(r != NULL);
        FUZZ_CHECK(m->shell[r->tri] == m->shell[e[i].tri]);
    }
    free(e);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > (1u << 20)) return 0; /* bounded cost per input */
    char err[FC_MESSAGE_MAX];
    err[0] = '\0';
    fc_Mesh m;
    memset(&m, 0xa5, sizeof m); /* the reader must zero it */
    fc_Status st = fc_MeshLoadSTLMemory(NAME, data, size, &m, err, sizeof err);
    FUZZ_CHECK(memchr(err, '\0', sizeof err) != NULL);
    if (getenv("FUZZ_VERBOSE")) fprintf(stderr, "%s\n", st == FC_OK ? "accepted" : err);
    if (st != FC_OK) {
        FUZZ_CHECK(strncmp(err, NAME, strlen(NAME)) == 0);
        FUZZ_CHECK(m.vert == NULL && m.tri == NULL && m.shell == NULL && m.nvert == 0 && m.ntri == 0);
    } else {
        checkMesh(&m);
    }
    fc_MeshFree(&m);
    return 0;
}
