/* foilcat: regular second-order Stokes waves (H 39-40, docs/model.md#waves).
 *
 * Earth frame E (z up, origin on the calm surface). Phase
 * th = k (x cos mu + y sin mu) - omega t + phase, mu the direction the waves
 * travel to. Depth d > 0 finite, or infinite (depth <= 0 or kd > 20, where
 * tanh kd = 1 to double precision). Elevation, orbital velocity and dynamic
 * pressure come from the one velocity potential
 *   Phi = (a omega / k) cosh k(z + d) / sinh kd sin th
 *       + (3/8) a^2 omega cosh 2k(z + d) / sinh^4 kd sin 2th,
 * deep water: Phi = (a omega / k) e^{kz} sin th (the second-order potential
 * vanishes). The kinematics use Wheeler stretching over the whole water
 * column: they are evaluated at z' = d (z - eta) / (d + eta) (deep water:
 * z' = z - eta), so that the free surface z = eta maps to z' = 0 and the
 * linear theory, defined up to z = 0, reaches the crests continuously
 * (stretching only above z = 0 would jump at z = 0). */
#ifndef FC_WAVES_H
#define FC_WAVES_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Irregular seas (docs/model.md#irregular-seas): long-crested, a linear
 * superposition of first-order deep-water components along the same
 * direction mu, component j of amplitude a_j, wavenumber k_j = k0 + j dk
 * (equally spaced), omega_j = sqrt(g k_j) and a random phase:
 *   eta = sum a_j cos th_j,  th_j = k_j (x cos mu + y sin mu) - omega_j t + phase_j,
 *   Phi = sum (a_j omega_j / k_j) e^{k_j z'} sin th_j,  z' = z - eta (Wheeler),
 * so that the dynamic pressure is
 *   q = rho g sum a_j e^{k_j z'} cos th_j - rho / 2 |grad Phi|^2. */
#define FC_WAVES_MAX_COMPONENTS 256

typedef struct {
    bool active;  /* false: calm water, everything below is zero */
    bool deep;
    double a;     /* first-order amplitude H / 2 [m] */
    double k;     /* wave number 2 pi / lambda [rad/m] */
    double omega; /* from omega^2 = g k tanh kd [rad/s] */
    double depth; /* [m], unused when deep */
    double cosMu, sinMu, phase;
    double eta2;  /* second-order elevation coefficient: eta = a cos th + eta2 cos 2th [m] */
    double phi2;  /* second-order potential coefficient (3/8) a^2 omega / sinh^4 kd [m^2/s] */
    double etaMin, etaMax; /* bounds of the elevation over space and time [m] */
    double curvature;      /* bound of |d2 eta / ds2| along any horizontal direction, any time: the sum
                              over the elevation's components of amplitude times wavenumber squared
                              (a k^2 + |eta2| (2k)^2, or sum a_j k_j^2) [1/m] */
    /* an irregular sea (fc_WavesIrregular): ncomp > 0 components replace the
     * regular wave (a, k, omega, eta2 and phase unused) */
    int ncomp;
    double k0, dk;                          /* k_j = k0 + j dk [rad/m] */
    double g;                               /* [m/s^2] */
    double ca[FC_WAVES_MAX_COMPONENTS];     /* a_j [m] */
    double com[FC_WAVES_MAX_COMPONENTS];    /* omega_j [rad/s] */
    double cph[FC_WAVES_MAX_COMPONENTS];    /* phase_j [rad] */
    /* a second bound of the elevation over a box: the components below nlow
     * by Taylor's theorem (their curvature bound curvLow), those above by
     * their amplitudes (ampHigh): the short components' curvature would
     * widen the first bound most (fc_WavesElevationBounds takes the tighter) */
    int nlow;
    double curvLow, ampHigh;
} fc_Waves;

/* The JONSWAP spectrum in the form of DNV-RP-C205 (3.5.5): with
 * omega_p = 2 pi / Tp,
 *   S(omega) = A (5/16) Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega / omega_p)^-4)
 *              gamma^exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)),
 * sigma = 0.07 below the peak and 0.09 above, A = 1 - 0.287 ln gamma
 * (so that m0 = Hs^2 / 16 to within 1-2 % for gamma 1-7) [m^2 s/rad]. */
double fc_Jonswap(double omega, double hs, double tp, double gamma);

/* The discretisation of fc_WavesIrregular: n components whose wavenumbers
 * split [k_lo, k_hi] = [(0.5 omega_p)^2, (3 omega_p)^2] / g into n equal
 * intervals, k_j at their midpoints, omega_j = sqrt(g k_j), a_j = sqrt(2 E_j)
 * with E_j the integral of S(omega) over the interval's frequencies (the
 * midpoint rule on 32 parts): the energy of the interval; the tail above
 * 3 omega_p (about 1 % of m0) is left out. */
void fc_WavesComponents(double hs, double tp, double gamma, int n, double g, double *k0, double *dk, double *a,
                        double *omega);

/* An irregular JONSWAP sea: significant height hs [m] (0: calm water),
 * peak period tp [s], peak enhancement gamma (1-7), n components (1 ..
 * FC_WAVES_MAX_COMPONENTS), their phases drawn from `seed` by splitmix64
 * (the same seed, the same sea, bit for bit), travelling to `direction`
 * [rad], in deep water (depth <= 0, or k d > 20 for every component).
 * False with a message for anything else. */
bool fc_WavesIrregular(fc_Waves *w, double hs, double tp, double gamma, int n, uint64_t seed, double direction,
                       double depth, double g, char *err, size_t errSize);

/* height H [m], length lambda [m], direction mu [rad], phase [rad], depth
 * [m] (<= 0: infinite), g [m/s^2]. A height of 0 gives calm water. Returns
 * false for a non-physical input (negative height, length <= 0, or a wave
 * steeper than the breaking limit H / lambda = 0.142). */
bool fc_WavesInit(fc_Waves *w, double height, double length, double direction, double phase, double depth,
                  double g);

/* Surface elevation eta(x, y, t) [m]. */
double fc_WaveElevation(const fc_Waves *w, double x, double y, double t);

/* Orbital velocity grad Phi at (x, y, z) [m/s] in E, stretched above z = 0;
 * zero above the surface. */
void fc_WaveVelocity(const fc_Waves *w, double x, double y, double z, double t, double v[3]);

/* Dynamic part of the incident pressure, -rho dPhi/dt - 1/2 rho |grad Phi|^2
 * [Pa] (H 40), with the same stretching; the hydrostatic part -rho g z is
 * separate. */
double fc_WaveDynamicPressure(const fc_Waves *w, double rho, double x, double y, double z, double t);

/* The elevation at (x, y) and the dynamic pressure at (x, y, z), sharing
 * the phase: what the hull integration needs at each mesh vertex. Above the
 * surface the stretched pressure is continued (not zeroed), so that its
 * linear interpolation along an edge that crosses the surface gives the
 * surface value at the crossing: the force then varies continuously as
 * vertices emerge and submerge. */
void fc_WaveSurfaceAndPressure(const fc_Waves *w, double rho, double x, double y, double z, double t, double *eta,
                               double *pressure);

/* Bounds of the elevation over the horizontal box |x - cx| <= ex,
 * |y - cy| <= ey at time t, for n boxes: Taylor's theorem about the centre,
 *   eta(c + d) = eta(c) + grad eta(c) . d + r,  |r| <= curvature |d|^2 / 2,
 * so lo = eta(c) - |eta_x| ex - |eta_y| ey - curvature (ex^2 + ey^2) / 2
 * and hi alike, each kept within [etaMin, etaMax] and widened by 1e-9 m
 * against rounding. The elevation is a sum of components (today the first-
 * and second-order terms of the regular wave; irregular seas add more):
 * eta(c) and grad eta(c) are sums over them and `curvature` bounds the sum
 * of their second derivatives, so the bound holds for any number of
 * components. What the hull integration uses to settle groups of facets
 * wholly wet or dry in waves (there four boxes at a time; this is the same
 * computation for the tests). */
void fc_WavesElevationBounds(const fc_Waves *w, double t, int n, const double *cx, const double *cy,
                             const double *ex, const double *ey, double *lo, double *hi);

#endif
