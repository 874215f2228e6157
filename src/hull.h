/* foilcat: the hull as the hydrostatics see it (docs/model.md#hydrostatics, docs/model.md#waves): the
 * checked mesh in body coordinates (origin at G), a bounding-volume
 * hierarchy whose nodes carry the surface integrals that give the exact
 * hydrostatic wrench of a fully submerged group in closed form, and what
 * follows from the mesh at static equilibrium: the equilibrium pose, the
 * linear stiffness, the wetted surface S_w0.
 *
 * A hull is read-only after creation: models in several threads may share
 * one, each with its own fc_HydroWorkspace. */
#ifndef FC_HULL_H
#define FC_HULL_H

#include "fc_internal.h"
#include "mesh.h"
#include "waves.h"

#define FC_MAX_SHELLS 8

/* Sums over a group of triangles (body coordinates r, outward unit normal n,
 * area A, edge midpoints m): with k the earth z axis in B and Z the
 * elevation of G, the hydrostatic wrench of the group when fully wet is
 *   F = rho g (Z S1 + S2 k),  M = rho g (Z T1 + P k),
 * from p = -rho g (Z + k . r) and dF = -p n dA, dM = r x dF. */
typedef struct {
    double S1[3];    /* sum n A [m^2] */
    double S2[3][3]; /* sum n_i A rbar_j [m^3] */
    double T1[3];    /* sum A rbar x n [m^3] */
    double P[3][3];  /* sum -[n]x Q, Q = integral r r^T dA [m^4] */
    double area;     /* [m^2] */
} fc_SurfaceIntegrals;

/* A node of the hierarchy. Facets are stored in leaf order, so a node's
 * facets are one range; every node but the last leaf starts and ends on a
 * multiple of 4 (the kernels take facets four at a time). Vertices are
 * numbered in the order the facets in leaf order first use them, so the
 * vertices a node's facets use first (its own: used by no facet before it)
 * are one range too. */
typedef struct {
    double c[3], h[3];   /* centre and half-extents of the box of its vertices, body frame [m] */
    int child;           /* first child (the second is child + 1), or -1 for a leaf */
    int first, count;    /* its facets: first .. first + count - 1 */
    int vfirst, vcount;  /* its own vertices: vfirst .. vfirst + vcount - 1 */
    int shell;           /* the shell of all its facets, or -1 when they are of several */
} fc_BvhNode;

/* Per facet in leaf order, structure of arrays, nfacetPad entries (the
 * padding facets have zero area at the origin and add nothing):
 * for a facet with linear pressure p_c at its vertices, the midpoint rule
 * gives F = -(A / 3) n sum p_c and M = -sum p_c V_c, with
 * V_c = (A / 6) (m_c + m_c') x n (m_c, m_c' the midpoints of the edges at
 * vertex c). */
typedef struct {
    double *x[3], *y[3], *z[3]; /* vertex c, body frame [m] */
    int *vi[3];                 /* its vertex number */
    double *an3[3];             /* (A / 3) n [m^2] */
    double *V[3][3];            /* V[c][i]: component i of V_c [m^3] */
    double *area;               /* A [m^2] */
    double *shell;              /* its shell (as a double, for the kernels' comparisons) */
} fc_FacetArrays;

/* Per vertex, nvertPad entries: body coordinates and the sums over the
 * facets that use the vertex of (A / 3) n and of its V_c: for a pressure
 * known at the vertices, the whole facets' F and M are -sum_v p_v W_v and
 * -sum_v p_v U_v over the vertices. */
typedef struct {
    double *x, *y, *z;  /* [m] */
    double *W[3];       /* [m^2] */
    double *U[3];       /* [m^3] */
} fc_VertexArrays;

/* The selection behind the hierarchy's median splits: reorders a[0 .. n)
 * so that a[k] (k < n) is the item of rank k in the order of (key, tri)
 * and a[0 .. k) the items before it, in some order. Median-of-three
 * quickselect while every two rounds leave at most 3/4 of the range, then
 * (or from the start, with medians true) medians of medians: O(n) in the
 * worst case (src/hull.c; exposed for the tests). work (or NULL) gets the
 * sizes of the ranges partitioned added, the measure of the cost that the
 * tests bound. */
typedef struct {
    double key;
    int tri;
} fc_SortItem;

void fc_HullSelect(fc_SortItem *a, int n, int k, bool medians, long *work);

/* Which kernels evaluate the hull: chosen once per hull from the processor
 * (fc_HydroKernelFor), the same results bit for bit either way. */
typedef enum { FC_KERNEL_BASELINE, FC_KERNEL_AVX2 } fc_HydroKernel;

struct fc_Hull {
    fc_Mesh mesh;          /* body coordinates (yacht frame minus G); triangles in leaf order,
                              vertices numbered by first use in that order */
    double g[3];           /* G in the yacht frame [m] */
    int nfacetPad;         /* ntri rounded up to a multiple of 4 */
    int nvertPad;          /* nvert rounded up to a multiple of 4, plus 8: the eight vertices from
                              any vertex on stay in the arrays */
    fc_FacetArrays f;
    fc_VertexArrays v;
    fc_BvhNode *node;      /* node 0 is the root; children come after their parent */
    int *borrowed;         /* the vertices node k's facets use that are own vertices of earlier
                              leaves (a leaf's borrowed vertices; none for an inner node):
                              borrowed[borrowedStart[k] .. borrowedStart[k + 1] - 1], ascending */
    int *borrowedStart;    /* nnode + 1 entries */
    fc_SurfaceIntegrals *integral; /* per node */
    double *shellArea;     /* per node and shell: node * nshell + shell [m^2] */
    int nnode;
    fc_HydroKernel kernel;
    void *block;           /* the one allocation behind f and v */

    /* static equilibrium (docs/model.md#hydrostatics), solved at creation */
    double zEq, rollEq, pitchEq; /* pose of G [m, rad] */
    fc_LinearHydrostatics linear; /* stiffness at equilibrium */
    double volume;          /* displaced volume at equilibrium [m^3] */
    double waterplaneArea;  /* C33 / (rho g) [m^2] */
    double gmT, gmL;        /* metacentric heights C44 / (rho g V), C55 / (rho g V) [m] */
    double wettedRest;      /* S_w0 [m^2] */
    double wettedRestShell[FC_MAX_SHELLS];
};

/* The geometry alone: the mesh (taken over: the hull frees it, also on
 * failure) moved to body coordinates about g (yacht frame) and its
 * hierarchy; no equilibrium (zEq and the stiffness stay zero). */
fc_Hull *fc_HullBuild(fc_Mesh *mesh, const double g[3], const char *name, char *err, size_t errSize);

/* Geometry and statics from a mesh already loaded (taken over). */
fc_Hull *fc_HullFromMesh(fc_Mesh *mesh, const fc_Config *cfg, char *err, size_t errSize);

/* Scratch memory of one model: the wave at the vertices (kept for the
 * evaluation that computed it, the stamp) and the traversal's node lists. */
typedef struct {
    int nvert;
    unsigned stampNow;
    unsigned *stamp;  /* the evaluation a vertex's entries belong to */
    double *eta;      /* wave elevation at the vertex [m] */
    double *q;        /* dynamic wave pressure at the vertex [Pa] */
    int *list;        /* 5 (nnode + 4) node or vertex numbers */
    int listSize;
} fc_HydroWorkspace;

fc_HydroWorkspace *fc_HydroWorkspaceCreate(const fc_Hull *hull);
void fc_HydroWorkspaceDestroy(fc_HydroWorkspace *ws);

/* Where the body is: earth position of G and R_EB. */
typedef struct {
    double X[3];
    fc_Mat3 R;
} fc_Pose;

typedef struct {
    fc_Wrench hydrostatic;  /* -rho g z_E over the wetted surface (H 12-17, 39) */
    fc_Wrench froudeKrylov; /* the incident wave's dynamic pressure (H 39-40) */
    double wetted;          /* S_w [m^2] */
    double wettedShell[FC_MAX_SHELLS];
} fc_HydroResult;

/* Integrates the pressure over the instantaneous wetted surface: each
 * triangle is clipped exactly at the free surface (the wave elevation at its
 * vertices, linear along the edges) and the pressure, linear between the
 * points where it is known, is integrated exactly over the wet part.
 * Groups of facets wholly wet or wholly dry are settled by one box test
 * against the calm surface, or in waves against the bounds of the wave's
 * elevation over the group's horizontal extent (fc_WavesElevationBounds);
 * only the groups the surface may cross are taken facet by facet. In calm
 * water a wet group adds the closed-form integrals of its hydrostatic
 * pressure; in waves the pressures of whole wet facets are summed by vertex
 * (the wave is needed at every wet vertex anyway: computed once per vertex
 * and evaluation). Froude-Krylov only when wantFK and the waves are
 * active: the dynamic pressure of the incident wave at each wet vertex,
 * linear in between. The kernels take four facets or vertices at a time;
 * hull->kernel says which build of them runs (the results are the same bit
 * for bit). */
void fc_HydrostaticsNonlinear(const fc_Hull *hull, const fc_Pose *pose, const fc_Waves *waves, double rho, double g,
                              double t, bool wantFK, fc_HydroWorkspace *ws, fc_HydroResult *out);

/* The same with the kernels of one build (for the tests and the benchmark;
 * FC_KERNEL_AVX2 only where fc_HydroKernelFor allows it). */
void fc_HydrostaticsKernel(fc_HydroKernel kernel, const fc_Hull *hull, const fc_Pose *pose, const fc_Waves *waves,
                           double rho, double g, double t, bool wantFK, fc_HydroWorkspace *ws, fc_HydroResult *out);

/* The best build of the kernels this processor runs (AVX2 when the
 * processor and the operating system support it and this build has it). */
fc_HydroKernel fc_HydroKernelFor(void);

/* For the benchmark's lower bound: one pass over every facet of the hull,
 * four at a time, the depth of its vertices and its whole-facet pressure
 * sums as if it were wet (F: their wrench at rho g = rg). */
void fc_HydroStream(fc_HydroKernel kernel, const fc_Hull *hull, const fc_Pose *pose, double rg, double F[6]);

/* The wave elevation and dynamic pressure at n points (earth frame) as the
 * hull integration computes them (fc_WaveSurfaceAndPressure to the last
 * bits of its sine, cosine and exponential), four at a time. */
void fc_WavesBatch(fc_HydroKernel kernel, const fc_Waves *w, double rho, double t, int n, const double *x,
                   const double *y, const double *z, double *eta, double *pressure);

/* Volume and centroid (earth frame) of the water displaced below the calm
 * surface z_E = 0, by exact clipping of every facet: the centre of buoyancy.
 * A check on the hydrostatics, not on any hot path. */
void fc_DisplacedVolume(const fc_Hull *hull, const fc_Pose *pose, double *volume, double centroid[3]);


#endif
