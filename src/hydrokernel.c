/* foilcat: the kernels of the nonlinear hydrostatics and Froude-Krylov
 * integration (H 12-17, 39-40; docs/model.md#hydrostatics, docs/model.md#waves), four facets, vertices
 * or nodes at a time (simd.h).
 *
 * This file is compiled once for the x86-64 baseline (FC_ISA _baseline)
 * and once more for AVX2 (hydrokernel_avx2.c); hydrostatics.c calls the
 * build hull->kernel names. Both give the same bits.
 *
 * Calm water: the hierarchy is walked from the root; a node wholly below
 * the surface adds its closed-form integrals, one wholly above nothing, a
 * leaf the surface crosses is integrated facet by facet.
 *
 * Waves: 1. the nodes are settled four at a time (depth first, in leaf
 * order) against the bounds of the wave elevation over their horizontal
 * extent (fc_WavesElevationBounds): dry (nothing), wet (its wetted surface
 * in closed form) or, for a leaf, crossed; 2. the wave at the own vertices
 * of every wet node and crossed leaf (hull.h), once per vertex: elevation
 * and dynamic pressure q, and for the wet ones the hydrostatic and
 * Froude-Krylov forces of their whole facets, -sum p_v W_v and -sum p_v U_v
 * (exact: the midpoint rule regrouped by vertex), then the wave at the
 * crossed leaves' borrowed vertices (hull.h) that belong to dry leaves; 3.
 * the facets of the crossed leaves: the wetted surface, and for each facet
 * the surface cuts the force of its wet part less what its wet vertices
 * gave.
 *
 * A facet the surface cuts: its odd vertex A (the one wet vertex, or the
 * one dry vertex) and the points P1, P2 where the depth, linear along the
 * edges AB and AC, is zero (A + c (B - A), c = s_A / (s_A - s_B)) bound the
 * corner triangle (A, P1, P2), of area c1 c2 A_t. For a linear pressure p
 * with values p_A, p_P1, p_P2 at its corners (interpolated along the edges
 * like the depth) the corner gives exactly
 *   F = -(A_c / 3) (sum p) n,  M = -(A_c / 12) (sum p_i r_i + sum p sum r) x n,
 * and the wet part is the corner (one wet vertex) or the whole facet less
 * the corner (two); the wet vertices gave -p_i (A_t / 3) n and -p_i V_i. */
#include <stdbool.h>
#include <string.h>

#include "hull.h"
#include "simd.h"

#ifndef FC_ISA
#define FC_ISA _baseline
#endif
#define FC_PASTE2(a, b) a##b
#define FC_PASTE(a, b) FC_PASTE2(a, b)
#define KERNEL(name) FC_PASTE(name, FC_ISA)

#define INLINE static inline __attribute__((always_inline))

/* the wave's constants of one evaluation, as vectors, for points given in
 * a frame F (the body frame, or the earth frame): the phase
 * th = P . r + P0 and the earth elevation z_E = Zc . r + Z0 of a point r in F */
typedef struct {
    fc_v4 P[3], P0, Zc[3], Z0;
    fc_v4 k, a, eta2, C1, C2;  /* deep water: q = E (C1 cos th - C2 E), E = e^{k (z_E - eta)} */
    fc_v4 om, rho, depth, amp1, kp, op; /* finite depth: a omega / (k sinh kd), 2 k phi2, 2 omega phi2 */
    fc_v4 cosMu, sinMu, omt, phase, curv, etaMin, etaMax; /* the bounds (earth frame) */
    bool deep;
    /* an irregular sea (n > 0 components, waves.h): the distance along mu
     * s = S . r + S0, component j's a_j e^{i th_j} = C_j e^{i k0 s} (e^{i dk s})^j
     * with C_j = a_j e^{i (phase_j - omega_j t)}, and e^{k_j z'} = e^{k0 z'} (e^{dk z'})^j */
    int n, nlow;
    fc_v4 S[3], S0, k0, dk, rg, curvLow, ampHigh;
    double Cr[FC_WAVES_MAX_COMPONENTS], Ci[FC_WAVES_MAX_COMPONENTS], omj[FC_WAVES_MAX_COMPONENTS];
} WaveK;

/* everything one evaluation needs */
typedef struct {
    const fc_Hull *h;
    fc_HydroWorkspace *ws;
    const fc_Waves *w;
    double R[3][3], X[3], Z, rho, rg, t;
    bool waves, fk;
    WaveK wk;
    fc_v4 Rv[3][3], Ra[3][3], Xv[3]; /* R_EB, |R_EB|, X as vectors */
} Eval;

/* The constants of waves w at time t for points in the frame given by R
 * and X (r_E = R r + X; NULL: the earth frame). */
static void waveConstants(const fc_Waves *w, double rho, double t, const double (*R)[3], const double *X, WaveK *k)
{
    memset(k, 0, sizeof *k);
    const double sh = w->deep ? 0.0 : sinh(w->k * w->depth), omt = w->omega * t;
    static const double I[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, O[3] = {0, 0, 0};
    if (!R) R = I, X = O;
    for (int j = 0; j < 3; j++) {
        k->P[j] = fc_set1(w->k * (w->cosMu * R[0][j] + w->sinMu * R[1][j]));
        k->Zc[j] = fc_set1(R[2][j]);
    }
    k->P0 = fc_set1((w->k * (w->cosMu * X[0] + w->sinMu * X[1]) - omt) + w->phase);
    k->Z0 = fc_set1(X[2]);
    k->k = fc_set1(w->k), k->a = fc_set1(w->a), k->eta2 = fc_set1(w->eta2);
    k->C1 = fc_set1(rho * w->a * w->omega * w->omega / w->k);
    k->C2 = fc_set1(0.5 * rho * (w->a * w->omega) * (w->a * w->omega));
    k->om = fc_set1(w->omega), k->rho = fc_set1(rho), k->depth = fc_set1(w->depth);
    k->amp1 = fc_set1(w->deep ? 0.0 : w->a * w->omega / (w->k * sh));
    k->kp = fc_set1(2.0 * w->k * w->phi2), k->op = fc_set1(2.0 * w->omega * w->phi2);
    k->cosMu = fc_set1(w->cosMu), k->sinMu = fc_set1(w->sinMu), k->omt = fc_set1(omt), k->phase = fc_set1(w->phase);
    k->curv = fc_set1(0.5 * w->curvature), k->etaMin = fc_set1(w->etaMin), k->etaMax = fc_set1(w->etaMax);
    k->deep = w->deep;
    k->n = w->ncomp;
    if (k->n > 0) {
        for (int j = 0; j < 3; j++) k->S[j] = fc_set1(w->cosMu * R[0][j] + w->sinMu * R[1][j]);
        k->S0 = fc_set1(w->cosMu * X[0] + w->sinMu * X[1]);
        k->k0 = fc_set1(w->k0), k->dk = fc_set1(w->dk), k->rg = fc_set1(rho * w->g);
        k->nlow = w->nlow, k->curvLow = fc_set1(0.5 * w->curvLow), k->ampHigh = fc_set1(w->ampHigh);
        for (int j = 0; j < k->n; j += 4) { /* the kernels' sine and cosine: the same bits on every machine */
            fc_v4 ps, s, c;
            for (int l = 0; l < 4; l++) {
                const int i = j + l < k->n ? j + l : k->n - 1;
                ps[l] = w->cph[i] - w->com[i] * t;
            }
            fc_sincos(ps, &s, &c);
            for (int l = 0; l < 4 && j + l < k->n; l++) {
                k->Cr[j + l] = w->ca[j + l] * c[l];
                k->Ci[j + l] = w->ca[j + l] * s[l];
                k->omj[j + l] = w->com[j + l];
            }
        }
    }
}

/* The elevation and its derivative along mu at distances s of an irregular
 * sea; cr, ci (when not NULL) receive a_j cos th_j and a_j sin th_j. Two
 * recurrences (even and odd components, each stepping by e^{2 i dk s}) and
 * two sums each, so that the chains of dependent operations are half as
 * long. */
INLINE void irregularEta(const WaveK *w, fc_v4 s, fc_v4 *eta, fc_v4 *slope, fc_v4 *cr, fc_v4 *ci, fc_v4 *etaLow,
                         fc_v4 *slopeLow)
{
    fc_v4 sb, cb, sd, cd;
    fc_sincos(w->k0 * s, &sb, &cb);
    fc_sincos(w->dk * s, &sd, &cd);
    fc_v4 c0 = cb, s0 = sb, c1 = cb * cd - sb * sd, s1 = sb * cd + cb * sd;
    const fc_v4 c2 = cd * cd - sd * sd, s2 = fc_set1(2.0) * sd * cd, zero = fc_set1(0.0);
    fc_v4 el0 = zero, el1 = zero, sl0 = zero, sl1 = zero, k0 = w->k0, k1 = w->k0 + w->dk;
    fc_v4 eL0 = zero, eL1 = zero, gL0 = zero, gL1 = zero; /* the components below nlow */
    const fc_v4 dk2 = fc_set1(2.0) * w->dk;
    for (int j = 0; j < w->n; j += 2) {
        const fc_v4 Cr0 = fc_set1(w->Cr[j]), Ci0 = fc_set1(w->Ci[j]);
        const fc_v4 r0 = Cr0 * c0 - Ci0 * s0, i0 = Cr0 * s0 + Ci0 * c0;
        el0 += r0;
        if (cr) cr[j] = r0, ci[j] = i0;
        if (slope) {
            const fc_v4 g0 = k0 * i0;
            sl0 -= g0, k0 += dk2;
            if (j < w->nlow) eL0 += r0, gL0 -= g0;
        }
        if (j + 1 < w->n) {
            const fc_v4 Cr1 = fc_set1(w->Cr[j + 1]), Ci1 = fc_set1(w->Ci[j + 1]);
            const fc_v4 r1 = Cr1 * c1 - Ci1 * s1, i1 = Cr1 * s1 + Ci1 * c1;
            el1 += r1;
            if (cr) cr[j + 1] = r1, ci[j + 1] = i1;
            if (slope) {
                const fc_v4 g1 = k1 * i1;
                sl1 -= g1, k1 += dk2;
                if (j + 1 < w->nlow) eL1 += r1, gL1 -= g1;
            }
        }
        const fc_v4 n0 = c0 * c2 - s0 * s2, m0 = s0 * c2 + c0 * s2, n1 = c1 * c2 - s1 * s2, m1 = s1 * c2 + c1 * s2;
        c0 = n0, s0 = m0, c1 = n1, s1 = m1;
    }
    *eta = el0 + el1;
    if (slope) *slope = sl0 + sl1;
    if (etaLow) *etaLow = eL0 + eL1, *slopeLow = gL0 + gL1;
}

/* The elevation and dynamic pressure of an irregular sea at points of
 * earth elevation z and distance s along mu (waves.h). */
INLINE void irregularAt(const WaveK *w, fc_v4 s, fc_v4 z, fc_v4 *eta, fc_v4 *q)
{
    fc_v4 cr[FC_WAVES_MAX_COMPONENTS + 1], ci[FC_WAVES_MAX_COMPONENTS + 1], el;
    irregularEta(w, s, &el, NULL, cr, ci, NULL, NULL);
    *eta = el;
    const fc_v4 zs = z - el, zero = fc_set1(0.0); /* Wheeler */
    const fc_v4 Er = fc_exp(w->dk * zs), Er2 = Er * Er;
    fc_v4 E0 = fc_exp(w->k0 * zs), E1 = E0 * Er;
    fc_v4 h0 = zero, h1 = zero, v0 = zero, v1 = zero, p0 = zero, p1 = zero;
    cr[w->n] = ci[w->n] = zero; /* an odd count's last pair */
    for (int j = 0; j < w->n; j += 2) {
        const fc_v4 om0 = fc_set1(w->omj[j]), om1 = fc_set1(j + 1 < w->n ? w->omj[j + 1] : 0.0);
        const fc_v4 e0 = E0 * cr[j], e1 = E1 * cr[j + 1];
        h0 += om0 * e0, h1 += om1 * e1;
        v0 += om0 * (E0 * ci[j]), v1 += om1 * (E1 * ci[j + 1]);
        p0 += e0, p1 += e1;
        E0 *= Er2, E1 *= Er2;
    }
    const fc_v4 hor = h0 + h1, ver = v0 + v1, pt = p0 + p1;
    *q = w->rg * pt - fc_set1(0.5) * w->rho * (hor * hor + ver * ver);
}

/* what one evaluation sums: vector partial sums (lane by lane) of the
 * facets' and vertices' contributions, scalar sums of the nodes' */
typedef struct {
    fc_v4 hs[6], fk[6];
    double node[6];
    double wetted, shell[FC_MAX_SHELLS];
} Acc;

/* ------------------------------------------------------------ the wave */

/* Elevation, dynamic pressure and earth elevation at four points r of the
 * frame of w: the same quantities as fc_WaveSurfaceAndPressure (waves.c),
 * with the kernels' sin, cos and exp; in deep water regrouped as
 * q = rho (a omega^2 / k) E cos th - rho (a omega)^2 E^2 / 2 (cos^2 + sin^2 = 1). */
INLINE void waveAt(const WaveK *w, fc_v4 rx, fc_v4 ry, fc_v4 rz, fc_v4 *zE, fc_v4 *eta, fc_v4 *q)
{
    fc_v4 th = (w->P[0] * rx + w->P[1] * ry + w->P[2] * rz) + w->P0;
    fc_v4 z = (w->Zc[0] * rx + w->Zc[1] * ry + w->Zc[2] * rz) + w->Z0;
    *zE = z;
    if (w->n > 0) {
        irregularAt(w, (w->S[0] * rx + w->S[1] * ry + w->S[2] * rz) + w->S0, z, eta, q);
        return;
    }
    fc_v4 s1, c1;
    fc_sincos(th, &s1, &c1);
    fc_v4 c2 = c1 * c1 - s1 * s1;
    fc_v4 el = w->a * c1 + w->eta2 * c2;
    *eta = el;
    const fc_v4 k = w->k;
    if (w->deep) {
        fc_v4 E = fc_exp(k * (z - el)); /* Wheeler: the surface maps to z' = 0 */
        *q = E * (w->C1 * c1 - w->C2 * E);
        return;
    }
    const fc_v4 d = w->depth, one = fc_set1(1.0), half = fc_set1(0.5), om = w->om, rho = w->rho;
    fc_v4 s2 = fc_set1(2.0) * s1 * c1;
    fc_v4 zs = d * (z - el) / (d + el);
    fc_v4 kz = k * (zs + d);
    fc_v4 E = fc_exp(kz), E2 = fc_exp(fc_set1(2.0) * kz);
    fc_v4 ch = half * (E + one / E), shz = half * (E - one / E);
    fc_v4 ch2 = half * (E2 + one / E2), sh2 = half * (E2 - one / E2);
    fc_v4 hor = k * w->amp1 * ch * c1 + w->kp * ch2 * c2;
    fc_v4 ver = k * w->amp1 * shz * s1 + w->kp * sh2 * s2;
    fc_v4 dt = -om * w->amp1 * ch * c1 - w->op * ch2 * c2;
    *q = -rho * dt - half * rho * (hor * hor + ver * ver);
}

/* Bounds of the elevation over four horizontal boxes (waves.h). */
INLINE void waveBounds(const WaveK *w, fc_v4 cx, fc_v4 cy, fc_v4 ex, fc_v4 ey, fc_v4 *lo, fc_v4 *hi)
{
    const fc_v4 k = w->k, a = w->a, e2 = w->eta2, cm = w->cosMu, sm = w->sinMu;
    fc_v4 el, dth; /* the elevation at the centre, d eta / d (distance along mu) */
    const fc_v4 margin = fc_set1(1e-9);
    if (w->n > 0) {
        fc_v4 elL, dthL;
        irregularEta(w, cx * cm + cy * sm, &el, &dth, NULL, NULL, &elL, &dthL);
        /* the tighter of the Taylor bound of all components and that of the
         * long ones plus the amplitudes of the short ones (waves.h) */
        const fc_v4 r2 = ex * ex + ey * ey;
        const fc_v4 lin = fc_abs(dth * cm) * ex + fc_abs(dth * sm) * ey, quad = w->curv * r2;
        const fc_v4 linL = fc_abs(dthL * cm) * ex + fc_abs(dthL * sm) * ey, quadL = w->curvLow * r2 + w->ampHigh;
        const fc_v4 lo1 = el - lin - quad, hi1 = el + lin + quad, lo2 = elL - linL - quadL, hi2 = elL + linL + quadL;
        *lo = fc_max(fc_max(lo1, lo2), w->etaMin) - margin;
        *hi = fc_min(fc_min(hi1, hi2), w->etaMax) + margin;
        return;
    } else {
        fc_v4 th = (k * (cx * cm + cy * sm) - w->omt) + w->phase;
        fc_v4 s1, c1;
        fc_sincos(th, &s1, &c1);
        fc_v4 s2 = fc_set1(2.0) * s1 * c1, c2 = c1 * c1 - s1 * s1;
        el = a * c1 + e2 * c2;
        dth = k * (-a * s1 - fc_set1(2.0) * e2 * s2);
    }
    fc_v4 lin = fc_abs(dth * cm) * ex + fc_abs(dth * sm) * ey;
    fc_v4 quad = w->curv * (ex * ex + ey * ey);
    *lo = fc_max(el - lin - quad, w->etaMin) - margin;
    *hi = fc_min(el + lin + quad, w->etaMax) + margin;
}

/* ------------------------------------------------------------ vertices */

/* The wave at vertices v0 .. v1 - 1 (four at a time; the arrays are padded
 * so the last four may run past v1: their values are right, and so are
 * their stamps, but only those below v1 are summed), and the hydrostatic
 * and Froude-Krylov forces of the wet ones' whole facets. */
static void vertexRange(const Eval *e, int v0, int v1, Acc *acc)
{
    const fc_VertexArrays *va = &e->h->v;
    fc_HydroWorkspace *ws = e->ws;
    double *wsEta = ws->eta, *wsQ = ws->q;
    unsigned *wsStamp = ws->stamp;
    const unsigned stamp[4] = {ws->stampNow, ws->stampNow, ws->stampNow, ws->stampNow};
    const fc_v4 lane = {0.0, 1.0, 2.0, 3.0};
    const WaveK *wk = &e->wk;
    const bool fk = e->fk;
    const fc_v4 nrg = fc_set1(-e->rg);
    fc_v4 F[6], H[6];
    for (int i = 0; i < 6; i++) F[i] = H[i] = fc_set1(0.0);
    for (int v = v0; v < v1; v += 4) {
        fc_v4 z, eta, q;
        waveAt(wk, fc_ld(va->x + v), fc_ld(va->y + v), fc_ld(va->z + v), &z, &eta, &q);
        fc_st(wsEta + v, eta);
        fc_st(wsQ + v, q);
        memcpy(wsStamp + v, stamp, sizeof stamp);
        fc_v4i wet = fc_lt(z - eta, fc_set1(0.0)) & fc_lt(lane, fc_set1((double)(v1 - v)));
        if (!fc_any(wet)) continue;
        fc_v4 pw = fc_and(wet, nrg * z), qw = fc_and(wet, q); /* (H 15) and the wave's [Pa] */
        for (int i = 0; i < 3; i++) {
            const fc_v4 W = fc_ld(va->W[i] + v), U = fc_ld(va->U[i] + v);
            H[i] -= pw * W;
            H[3 + i] -= pw * U;
            if (fk) F[i] -= qw * W, F[3 + i] -= qw * U;
        }
    }
    for (int i = 0; i < 6; i++) acc->fk[i] += F[i], acc->hs[i] += H[i];
}

/* The wave at n vertices not computed yet in this evaluation (the
 * borrowed vertices of crossed leaves that belong to leaves not visited:
 * wholly dry ones). */
static void missingVertices(const Eval *e, const int *idx, int n)
{
    const fc_Hull *h = e->h;
    fc_HydroWorkspace *ws = e->ws;
    for (int i = 0; i < n; i += 4) {
        const int m = n - i < 4 ? n - i : 4;
        int v[4];
        for (int l = 0; l < 4; l++) v[l] = idx[i + (l < m ? l : m - 1)];
        const double *vx = h->v.x, *vy = h->v.y, *vz = h->v.z;
        fc_v4 z, ev, qv;
        waveAt(&e->wk, (fc_v4){vx[v[0]], vx[v[1]], vx[v[2]], vx[v[3]]}, (fc_v4){vy[v[0]], vy[v[1]], vy[v[2]], vy[v[3]]},
               (fc_v4){vz[v[0]], vz[v[1]], vz[v[2]], vz[v[3]]}, &z, &ev, &qv);
        for (int l = 0; l < m; l++) ws->eta[v[l]] = ev[l], ws->q[v[l]] = qv[l], ws->stamp[v[l]] = ws->stampNow;
    }
}

/* -------------------------------------------------------------- facets */

static inline fc_v4 pick(fc_v4i o0, fc_v4i o1, fc_v4 a0, fc_v4 a1, fc_v4 a2)
{
    return fc_sel(o0, a0, fc_sel(o1, a1, a2));
}

/* Facets first .. first + count - 1 of a leaf the surface may cross, in
 * calm water (waves false: the depth is z_E) or in waves (with or without
 * Froude-Krylov): an inline body for each, so neither carries the other's
 * code. */
INLINE void facetRangeIn(const Eval *e, int first, int count, int shell, Acc *acc, fc_v4 *hsSum, fc_v4 *fkSum,
                         const bool waves, const bool wantFK)
{
    const fc_Hull *h = e->h;
    const fc_FacetArrays *f = &h->f;
    const double(*R)[3] = (const double(*)[3])e->R;
    const fc_v4 k0 = fc_set1(R[2][0]), k1 = fc_set1(R[2][1]), k2 = fc_set1(R[2][2]), Z = fc_set1(e->X[2]);
    const fc_v4 zero = fc_set1(0.0), nrg = fc_set1(-e->rg);
    fc_v4 wettedLeaf = zero, hs[6], fk[6];
    for (int i = 0; i < 6; i++) hs[i] = fk[i] = zero;
    /* in waves every vertex a facet uses was computed in this evaluation
     * (own or borrowed: walkWaves), but for the last leaf's padding facets,
     * whose vertex numbers are 0: their three vertices are one, so they are
     * never cut, and their zero area and moments add nothing whatever the
     * values read */
    const double *wsEta = e->ws->eta, *wsQ = e->ws->q;
    for (int j = first; j < first + count; j += 4) {
        fc_v4 x[3], y[3], z[3], zE[3], s[3], eta[3], q[3];
        fc_v4i wet[3];
        for (int c = 0; c < 3; c++) {
            x[c] = fc_ld(f->x[c] + j), y[c] = fc_ld(f->y[c] + j), z[c] = fc_ld(f->z[c] + j);
            zE[c] = (k0 * x[c] + k1 * y[c] + k2 * z[c]) + Z;
            if (waves) {
                eta[c] = fc_gather(wsEta, f->vi[c] + j);
                s[c] = zE[c] - eta[c];
            } else {
                eta[c] = zero;
                s[c] = zE[c];
            }
            wet[c] = fc_lt(s[c], zero);
        }
        const fc_v4i anyWet = wet[0] | wet[1] | wet[2], allWet = wet[0] & wet[1] & wet[2];
        if (!fc_any(anyWet)) continue;
        fc_v4 p[3], an3[3];
        for (int c = 0; c < 3; c++) p[c] = nrg * zE[c]; /* (H 15) [Pa] */
        for (int i = 0; i < 3; i++) an3[i] = fc_ld(f->an3[i] + j);
        const fc_v4 area = fc_ld(f->area + j);
        /* two or three wet vertices: the whole facet (less the corner, below);
         * in waves the whole facets' pressure came with their vertices */
        fc_v4i whole = (wet[0] & wet[1]) | (wet[0] & wet[2]) | (wet[1] & wet[2]);
        if (!waves) {
            const fc_v4 sp = p[0] + p[1] + p[2];
            for (int i = 0; i < 3; i++) {
                hs[i] -= fc_and(whole, sp * an3[i]);
                hs[3 + i] -= fc_and(whole, p[0] * fc_ld(f->V[0][i] + j) + p[1] * fc_ld(f->V[1][i] + j) +
                                                    p[2] * fc_ld(f->V[2][i] + j));
            }
        }
        fc_v4 wa = fc_and(whole, area);
        fc_v4i cut = anyWet & ~allWet;
        if (fc_any(cut)) {
            fc_v4i isTwo = whole & ~allWet;
            fc_v4i o0 = wet[0] ^ isTwo, o1 = wet[1] ^ isTwo; /* the odd vertex */
            const fc_v4i neg = isTwo; /* +corner for one wet vertex, -corner for two */
            fc_v4 xA = pick(o0, o1, x[0], x[1], x[2]), xB = pick(o0, o1, x[1], x[2], x[0]),
                  xC = pick(o0, o1, x[2], x[0], x[1]);
            fc_v4 yA = pick(o0, o1, y[0], y[1], y[2]), yB = pick(o0, o1, y[1], y[2], y[0]),
                  yC = pick(o0, o1, y[2], y[0], y[1]);
            fc_v4 zA = pick(o0, o1, z[0], z[1], z[2]), zB = pick(o0, o1, z[1], z[2], z[0]),
                  zC = pick(o0, o1, z[2], z[0], z[1]);
            /* lanes not cut get depths that keep the arithmetic finite */
            fc_v4 sA = fc_sel(cut, pick(o0, o1, s[0], s[1], s[2]), fc_set1(-1.0));
            fc_v4 sB = fc_sel(cut, pick(o0, o1, s[1], s[2], s[0]), fc_set1(1.0));
            fc_v4 sC = fc_sel(cut, pick(o0, o1, s[2], s[0], s[1]), fc_set1(1.0));
            fc_v4 c1 = sA / (sA - sB), c2 = sA / (sA - sC);
            fc_v4 fr = c1 * c2; /* the corner's share of the area */
            wa += fc_negate(neg, fc_and(cut, fr * area));
            if (!waves) {
                /* calm water: the pressure -rho g z_E is zero at the crossings, so the
                 * corner's sum p_i r_i + sum p sum r is p_A (4 A + c1 (B - A) + c2 (C - A)) */
                const fc_v4 four = fc_set1(4.0);
                fc_v4 wx = four * xA + c1 * (xB - xA) + c2 * (xC - xA), wy = four * yA + c1 * (yB - yA) + c2 * (yC - yA),
                      wz = four * zA + c1 * (zB - zA) + c2 * (zC - zA);
                fc_v4 fp = fr * (nrg * sA);
                fc_v4 fF = fc_negate(neg, fc_and(cut, fp)), fM = fc_negate(neg, fc_and(cut, fc_set1(0.25) * fp));
                hs[0] -= fF * an3[0];
                hs[1] -= fF * an3[1];
                hs[2] -= fF * an3[2];
                hs[3] -= fM * (wy * an3[2] - wz * an3[1]);
                hs[4] -= fM * (wz * an3[0] - wx * an3[2]);
                hs[5] -= fM * (wx * an3[1] - wy * an3[0]);
            } else {
                /* waves: the wet part less what the wet vertices gave, corner + p_A
                 * (an3, V_A) signed as above, for the hydrostatic pressure and (when
                 * asked) the wave's, each linear along the edges */
                fc_v4 x1 = xA + c1 * (xB - xA), y1 = yA + c1 * (yB - yA), z1 = zA + c1 * (zB - zA);
                fc_v4 x2 = xA + c2 * (xC - xA), y2 = yA + c2 * (yC - yA), z2 = zA + c2 * (zC - zA);
                fc_v4 Sx = xA + x1 + x2, Sy = yA + y1 + y2, Sz = zA + z1 + z2;
                fc_v4 fM = fc_negate(neg, fc_and(cut, fc_set1(0.25) * fr));
                fc_v4 VA[3];
                for (int i = 0; i < 3; i++)
                    VA[i] = pick(o0, o1, fc_ld(f->V[0][i] + j), fc_ld(f->V[1][i] + j), fc_ld(f->V[2][i] + j));
                for (int k = 0; k < (wantFK ? 2 : 1); k++) {
                    if (k == 1)
                        for (int c = 0; c < 3; c++) q[c] = fc_gather(wsQ, f->vi[c] + j);
                    const fc_v4 *pv = k == 0 ? p : q;
                    fc_v4 *sum = k == 0 ? hs : fk;
                    fc_v4 pA = pick(o0, o1, pv[0], pv[1], pv[2]), pB = pick(o0, o1, pv[1], pv[2], pv[0]),
                          pC = pick(o0, o1, pv[2], pv[0], pv[1]);
                    fc_v4 p1 = pA + c1 * (pB - pA), p2 = pA + c2 * (pC - pA), Sp = pA + p1 + p2;
                    fc_v4 ux = pA * xA + p1 * x1 + p2 * x2 + Sp * Sx, uy = pA * yA + p1 * y1 + p2 * y2 + Sp * Sy,
                          uz = pA * zA + p1 * z1 + p2 * z2 + Sp * Sz;
                    fc_v4 gF = fc_negate(neg, fc_and(cut, pA - fr * Sp)), gp = fc_negate(neg, fc_and(cut, pA));
                    for (int i = 0; i < 3; i++) sum[i] += gF * an3[i];
                    sum[3] += gp * VA[0] - fM * (uy * an3[2] - uz * an3[1]);
                    sum[4] += gp * VA[1] - fM * (uz * an3[0] - ux * an3[2]);
                    sum[5] += gp * VA[2] - fM * (ux * an3[1] - uy * an3[0]);
                }
            }
        }
        if (shell >= 0) {
            wettedLeaf += wa;
        } else {
            double a4[4];
            fc_st(a4, wa);
            for (int l = 0; l < 4 && j + l < h->nfacetPad; l++) {
                acc->wetted += a4[l];
                acc->shell[(int)f->shell[j + l]] += a4[l];
            }
        }
    }
    if (shell >= 0) {
        double a = fc_hsum(wettedLeaf);
        acc->wetted += a;
        acc->shell[shell] += a;
    }
    for (int i = 0; i < 6; i++) {
        hsSum[i] += hs[i];
        if (waves) fkSum[i] += fk[i]; /* calm water: no dynamic pressure, fk stays zero */
    }
}

INLINE void facetRangeCalm(const Eval *e, int first, int count, int shell, Acc *acc, fc_v4 *hsSum)
{
    facetRangeIn(e, first, count, shell, acc, hsSum, NULL, false, false);
}

/* The crossed leaves in waves, one after the other (their sums added to
 * acc's in that order, as leaf by leaf; kept in locals between leaves). */
INLINE void crossedLeavesIn(const Eval *e, const int *leaves, int n, Acc *acc, const bool wantFK)
{
    fc_v4 hs[6], fk[6];
    for (int i = 0; i < 6; i++) hs[i] = acc->hs[i], fk[i] = acc->fk[i];
    for (int i = 0; i < n; i++) {
        const fc_BvhNode *nd = &e->h->node[leaves[i]];
        facetRangeIn(e, nd->first, nd->count, nd->shell, acc, hs, fk, true, wantFK);
    }
    for (int i = 0; i < 6; i++) acc->hs[i] = hs[i], acc->fk[i] = fk[i];
}

static void crossedLeaves(const Eval *e, const int *leaves, int n, Acc *acc)
{
    if (e->fk)
        crossedLeavesIn(e, leaves, n, acc, true);
    else
        crossedLeavesIn(e, leaves, n, acc, false);
}

/* --------------------------------------------------------------- nodes */

/* a node wholly under the surface: its wetted surface and, in calm water,
 * its closed-form hydrostatic integrals (in waves the pressure comes with
 * its vertices) */
static void wetNode(const Eval *e, int node, Acc *acc)
{
    const fc_SurfaceIntegrals *si = &e->h->integral[node];
    const double k[3] = {e->R[2][0], e->R[2][1], e->R[2][2]};
    for (int i = 0; i < 3 && !e->waves; i++) {
        acc->node[i] += e->rg * (e->Z * si->S1[i] + fc_Dot(si->S2[i], k));
        acc->node[3 + i] += e->rg * (e->Z * si->T1[i] + fc_Dot(si->P[i], k));
    }
    acc->wetted += si->area;
    const int ns = e->h->mesh.nshell;
    for (int s = 0; s < ns; s++) acc->shell[s] += e->h->shellArea[node * ns + s];
}

static void walkCalm(const Eval *e, Acc *acc)
{
    const fc_Hull *h = e->h;
    int *stack = e->ws->list, top = 0;
    const double k[3] = {e->R[2][0], e->R[2][1], e->R[2][2]}, ka[3] = {fabs(k[0]), fabs(k[1]), fabs(k[2])};
    fc_v4 hs[6]; /* the leaves' sums, added in the order they come (kept in locals between leaves) */
    for (int i = 0; i < 6; i++) hs[i] = acc->hs[i];
    stack[top++] = 0;
    while (top > 0) {
        const int node = stack[--top];
        const fc_BvhNode *nd = &h->node[node];
        const double zc = (k[0] * nd->c[0] + k[1] * nd->c[1] + k[2] * nd->c[2]) + e->Z;
        const double ez = ka[0] * nd->h[0] + ka[1] * nd->h[1] + ka[2] * nd->h[2];
        if (zc - ez >= 0.0) continue; /* dry */
        if (zc + ez < 0.0) {          /* wet */
            wetNode(e, node, acc);
            continue;
        }
        if (nd->child < 0) {
            facetRangeCalm(e, nd->first, nd->count, nd->shell, acc, hs);
        } else {
            stack[top++] = nd->child + 1;
            stack[top++] = nd->child;
        }
    }
    for (int i = 0; i < 6; i++) acc->hs[i] = hs[i];
}

/* What the wave bounds make of a node. */
enum { NODE_DRY, NODE_WET, NODE_CROSSED, NODE_OPEN };

/* Settles n = 2 or 4 nodes against the wave bounds. */
static void settle(const Eval *e, const int id[4], int n, int kind[4])
{
    const fc_Hull *h = e->h;
    const fc_BvhNode *a = &h->node[id[0]], *b = &h->node[id[1]], *c = &h->node[id[n > 2 ? 2 : 1]],
                     *d = &h->node[id[n > 3 ? 3 : 1]];
    const fc_v4 c0 = {a->c[0], b->c[0], c->c[0], d->c[0]}, c1 = {a->c[1], b->c[1], c->c[1], d->c[1]},
                c2 = {a->c[2], b->c[2], c->c[2], d->c[2]};
    const fc_v4 h0 = {a->h[0], b->h[0], c->h[0], d->h[0]}, h1 = {a->h[1], b->h[1], c->h[1], d->h[1]},
                h2 = {a->h[2], b->h[2], c->h[2], d->h[2]};
    fc_v4 ctr[3], ext[3];
    for (int i = 0; i < 3; i++) {
        ctr[i] = (e->Rv[i][0] * c0 + e->Rv[i][1] * c1 + e->Rv[i][2] * c2) + e->Xv[i];
        ext[i] = e->Ra[i][0] * h0 + e->Ra[i][1] * h1 + e->Ra[i][2] * h2;
    }
    const fc_v4 zlo = ctr[2] - ext[2], zhi = ctr[2] + ext[2], margin = fc_set1(1e-9);
    /* above the highest crest or below the lowest trough: settled without the
     * wave's phase (the same decision as with it: the bounds lie within) */
    fc_v4i dry = fc_le(e->wk.etaMax + margin, zlo), wet = fc_lt(zhi, e->wk.etaMin - margin);
    if ((fc_bits(dry | wet) & ((1 << n) - 1)) != (1 << n) - 1) {
        fc_v4 lo, hi;
        waveBounds(&e->wk, ctr[0], ctr[1], ext[0], ext[1], &lo, &hi);
        dry = fc_le(hi, zlo), wet = fc_lt(zhi, lo);
    }
    for (int l = 0; l < n; l++)
        kind[l] = dry[l] ? NODE_DRY : wet[l] ? NODE_WET : h->node[id[l]].child < 0 ? NODE_CROSSED : NODE_OPEN;
}

/* Depth first in leaf order: the wet nodes' closed forms as they come, and
 * their own vertices and the crossed leaves' in runs; then the wave at
 * those vertices and the crossed leaves' facets. */
static void walkWaves(const Eval *e, Acc *acc)
{
    const fc_Hull *h = e->h;
    /* list: the stack (2 entries per node), the crossed leaves, the runs of
     * their and the wet nodes' own vertices (2 entries each) */
    int *stack = e->ws->list, *leaves = stack + 2 * (h->nnode + 4), *runs = leaves + h->nnode + 4;
    int top = 0, nleaf = 0, nrun = 0;
    if (h->node[0].child < 0) { /* a single leaf */
        leaves[nleaf++] = 0;
        runs[0] = h->node[0].vfirst, runs[1] = h->node[0].vfirst + h->node[0].vcount, nrun = 1;
    } else {
        stack[top++] = 0;
        stack[top++] = NODE_OPEN;
    }
    while (top > 0) {
        const int kind = stack[--top], node = stack[--top];
        if (kind == NODE_OPEN) {
            /* this node's children, and the next one's when it is open too:
             * four settled at once, pushed back so that leaf order holds */
            int id[4], k4[4], n = 2;
            id[0] = h->node[node].child, id[1] = id[0] + 1;
            if (top > 0 && stack[top - 1] == NODE_OPEN) {
                id[2] = h->node[stack[top - 2]].child, id[3] = id[2] + 1, n = 4;
                top -= 2;
            }
            settle(e, id, n, k4);
            for (int l = n - 1; l >= 0; l--)
                if (k4[l] != NODE_DRY) stack[top++] = id[l], stack[top++] = k4[l];
            continue;
        }
        const fc_BvhNode *nd = &h->node[node];
        if (nrun > 0 && runs[2 * nrun - 1] == nd->vfirst)
            runs[2 * nrun - 1] += nd->vcount;
        else
            runs[2 * nrun] = nd->vfirst, runs[2 * nrun + 1] = nd->vfirst + nd->vcount, nrun++;
        if (kind == NODE_WET) wetNode(e, node, acc);
        else leaves[nleaf++] = node;
    }
    for (int i = 0; i < nrun; i++) vertexRange(e, runs[2 * i], runs[2 * i + 1], acc);
    /* the crossed leaves' borrowed vertices that no visited node owns */
    const unsigned now = e->ws->stampNow;
    unsigned *stamp = e->ws->stamp;
    int pending[64], np = 0;
    for (int i = 0; i < nleaf; i++) {
        for (int b = h->borrowedStart[leaves[i]]; b < h->borrowedStart[leaves[i] + 1]; b++) {
            const int v = h->borrowed[b];
            if (stamp[v] == now) continue;
            stamp[v] = now;
            pending[np++] = v;
            if (np == 64) missingVertices(e, pending, np), np = 0;
        }
    }
    if (np > 0) missingVertices(e, pending, np);
    crossedLeaves(e, leaves, nleaf, acc);
}

/* ---------------------------------------------------------- the entries */

void KERNEL(fc_HydroEval)(const fc_Hull *hull, const fc_Pose *pose, const fc_Waves *waves, double rho, double g,
                          double t, bool wantFK, fc_HydroWorkspace *ws, fc_HydroResult *out);
void KERNEL(fc_HydroEval)(const fc_Hull *hull, const fc_Pose *pose, const fc_Waves *waves, double rho, double g,
                          double t, bool wantFK, fc_HydroWorkspace *ws, fc_HydroResult *out)
{
    Eval e;
    memset(&e, 0, sizeof e);
    e.h = hull;
    e.ws = ws;
    e.w = waves;
    memcpy(e.R, pose->R.m, sizeof e.R);
    memcpy(e.X, pose->X, sizeof e.X);
    e.Z = pose->X[2];
    e.rho = rho;
    e.rg = rho * g;
    e.t = t;
    e.waves = waves->active;
    e.fk = wantFK && waves->active;
    Acc acc;
    memset(&acc, 0, sizeof acc);
    if (e.waves) {
        waveConstants(waves, rho, t, (const double(*)[3])e.R, e.X, &e.wk);
        for (int i = 0; i < 3; i++) {
            e.Xv[i] = fc_set1(e.X[i]);
            for (int j = 0; j < 3; j++) e.Rv[i][j] = fc_set1(e.R[i][j]), e.Ra[i][j] = fc_set1(fabs(e.R[i][j]));
        }
        if (++ws->stampNow == 0) { /* wrapped: clear the stamps */
            memset(ws->stamp, 0, (size_t)ws->nvert * sizeof *ws->stamp);
            ws->stampNow = 1;
        }
        walkWaves(&e, &acc);
    } else {
        walkCalm(&e, &acc);
    }
    memset(out, 0, sizeof *out);
    for (int i = 0; i < 6; i++) {
        out->hydrostatic.f[i] = acc.node[i] + fc_hsum(acc.hs[i]);
        out->froudeKrylov.f[i] = fc_hsum(acc.fk[i]);
    }
    out->wetted = acc.wetted;
    memcpy(out->wettedShell, acc.shell, sizeof out->wettedShell);
}

void KERNEL(fc_WavesBatch)(const fc_Waves *w, double rho, double t, int n, const double *x, const double *y,
                           const double *z, double *eta, double *pressure);
void KERNEL(fc_WavesBatch)(const fc_Waves *w, double rho, double t, int n, const double *x, const double *y,
                           const double *z, double *eta, double *pressure)
{
    if (!w->active) {
        for (int i = 0; i < n; i++) eta[i] = pressure[i] = 0.0;
        return;
    }
    WaveK wk;
    waveConstants(w, rho, t, NULL, NULL, &wk);
    int i = 0;
    for (; i + 8 <= n; i += 8) { /* two vectors at a time */
        fc_v4 e0, q0, e1, q1, z0, z1;
        waveAt(&wk, fc_ld(x + i), fc_ld(y + i), fc_ld(z + i), &z0, &e0, &q0);
        waveAt(&wk, fc_ld(x + i + 4), fc_ld(y + i + 4), fc_ld(z + i + 4), &z1, &e1, &q1);
        fc_st(eta + i, e0), fc_st(pressure + i, q0), fc_st(eta + i + 4, e1), fc_st(pressure + i + 4, q1);
    }
    for (; i < n; i += 4) {
        const int m = n - i < 4 ? n - i : 4;
        int j[4];
        for (int l = 0; l < 4; l++) j[l] = i + (l < m ? l : m - 1);
        fc_v4 ev, qv, zv;
        waveAt(&wk, (fc_v4){x[j[0]], x[j[1]], x[j[2]], x[j[3]]}, (fc_v4){y[j[0]], y[j[1]], y[j[2]], y[j[3]]},
               (fc_v4){z[j[0]], z[j[1]], z[j[2]], z[j[3]]}, &zv, &ev, &qv);
        for (int l = 0; l < m; l++) eta[i + l] = ev[l], pressure[i + l] = qv[l];
    }
}

void KERNEL(fc_WavesBounds)(const fc_Waves *w, double t, int n, const double *cx, const double *cy,
                            const double *ex, const double *ey, double *lo, double *hi);
void KERNEL(fc_WavesBounds)(const fc_Waves *w, double t, int n, const double *cx, const double *cy,
                            const double *ex, const double *ey, double *lo, double *hi)
{
    WaveK wk;
    waveConstants(w, 1.0, t, NULL, NULL, &wk);
    for (int i = 0; i < n; i += 4) {
        double b[4][4], r[2][4];
        const int m = n - i < 4 ? n - i : 4;
        for (int l = 0; l < 4; l++) {
            int j = i + (l < m ? l : m - 1);
            b[0][l] = cx[j], b[1][l] = cy[j], b[2][l] = ex[j], b[3][l] = ey[j];
        }
        fc_v4 lv, hv;
        waveBounds(&wk, fc_ld(b[0]), fc_ld(b[1]), fc_ld(b[2]), fc_ld(b[3]), &lv, &hv);
        fc_st(r[0], lv);
        fc_st(r[1], hv);
        for (int l = 0; l < m; l++) lo[i + l] = r[0][l], hi[i + l] = r[1][l];
    }
}

/* The benchmark's streaming pass (fc_HydroStream, hull.h): every facet, four
 * at a time, as if wholly wet. */
void KERNEL(fc_HydroStream)(const fc_Hull *hull, const fc_Pose *pose, double rg, double F[6]);
void KERNEL(fc_HydroStream)(const fc_Hull *hull, const fc_Pose *pose, double rg, double F[6])
{
    const fc_FacetArrays *f = &hull->f;
    const fc_v4 k0 = fc_set1(pose->R.m[2][0]), k1 = fc_set1(pose->R.m[2][1]), k2 = fc_set1(pose->R.m[2][2]),
                Z = fc_set1(pose->X[2]), nrg = fc_set1(-rg);
    fc_v4 acc[6];
    for (int i = 0; i < 6; i++) acc[i] = fc_set1(0.0);
    for (int j = 0; j < hull->nfacetPad; j += 4) {
        fc_v4 p[3];
        for (int c = 0; c < 3; c++)
            p[c] = nrg * ((k0 * fc_ld(f->x[c] + j) + k1 * fc_ld(f->y[c] + j) + k2 * fc_ld(f->z[c] + j)) + Z);
        const fc_v4 sp = p[0] + p[1] + p[2];
        for (int i = 0; i < 3; i++) {
            acc[i] -= sp * fc_ld(f->an3[i] + j);
            acc[3 + i] -= p[0] * fc_ld(f->V[0][i] + j) + p[1] * fc_ld(f->V[1][i] + j) + p[2] * fc_ld(f->V[2][i] + j);
        }
    }
    for (int i = 0; i < 6; i++) F[i] = fc_hsum(acc[i]);
}
