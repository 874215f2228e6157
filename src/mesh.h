/* foilcat: closed triangle meshes of the hull (docs/model.md#hydrostatics).
 *
 * Coordinates in metres in the yacht frame: x from the transom forward, y from
 * the centreplane to port, z from the calm waterline at rest up (the frame of
 * the mass components in yacht.xml). Triangles are counter-clockwise seen
 * from outside, so (v1 - v0) x (v2 - v0) is the outward normal. */
#ifndef FC_MESH_H
#define FC_MESH_H

#include <stddef.h>

#include "foilcat/foilcat.h"

typedef struct {
    int nvert;
    double (*vert)[3];  /* nvert welded vertices */
    int ntri;
    int (*tri)[3];      /* ntri triangles, indices into vert */
    int *shell;         /* ntri: closed shell (connected component) of each triangle */
    int nshell;         /* number of closed shells, e.g. 2 demihulls */
    int degenerate;     /* facets dropped at load (zero area or repeated vertex) */
    double volume;      /* enclosed volume [m^3], > 0 */
    double lo[3], hi[3]; /* bounding box [m] */
} fc_Mesh;

/* Reads an STL file (ASCII or binary, detected from the content), welds
 * coincident vertices, drops degenerate facets (counted in mesh->degenerate),
 * and checks that every shell is closed (each edge shared by exactly two
 * triangles), consistently oriented (each edge used once in each direction)
 * and that the enclosed volume is positive (outward normals). On failure
 * returns FC_ERROR with a message naming the file and the problem (empty
 * file, truncated binary, NaN or Inf vertex, open edge with its vertices,
 * inconsistent orientation, flipped shell) and leaves *mesh zeroed. */
fc_Status fc_MeshLoadSTL(const char *path, fc_Mesh *mesh, char *err, size_t errSize);

/* The same on `size` bytes in memory (copied; no terminator needed); `name`
 * stands for the file in messages. fc_MeshLoadSTL reads the file and shares
 * the reader; the fuzz target calls this directly. */
fc_Status fc_MeshLoadSTLMemory(const char *name, const void *data, size_t size, fc_Mesh *mesh, char *err,
                               size_t errSize);

/* Builds a mesh from arrays (copied) and runs the same checks. `name` names
 * the source in messages. */
fc_Status fc_MeshFromArrays(const char *name, const double (*vert)[3], int nvert, const int (*tri)[3], int ntri,
                            fc_Mesh *mesh, char *err, size_t errSize);

/* Writes a binary STL (for the hull generator and tests). */
fc_Status fc_MeshWriteSTL(const char *path, const fc_Mesh *mesh, const char *header, char *err, size_t errSize);

void fc_MeshFree(fc_Mesh *mesh);

#endif
