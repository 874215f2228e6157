/* foilcat: regular second-order Stokes waves (H 39-40, docs/model.md#waves). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include "simd.h"
#include "waves.h"

#define PI 3.14159265358979323846
#define DEEP_KD 20.0

bool fc_WavesInit(fc_Waves *w, double height, double length, double direction, double phase, double depth,
                  double g)
{
    *w = (fc_Waves){0};
    if (!(height >= 0.0) || !(length > 0.0) || !isfinite(height) || !isfinite(length) || !isfinite(direction) ||
        !isfinite(phase) || !(g > 0.0))
        return false;
    if (height / length > 0.142) return false; /* Miche's limit in deep water */
    if (height == 0.0) return true;
    w->active = true;
    w->a = 0.5 * height;
    w->k = 2.0 * PI / length;
    w->cosMu = cos(direction);
    w->sinMu = sin(direction);
    w->phase = phase;
    double kd = depth > 0.0 ? w->k * depth : INFINITY;
    w->deep = !(kd < DEEP_KD);
    if (w->deep) {
        /* omega^2 = g k; eta = a cos th + 1/2 k a^2 cos 2th */
        w->omega = sqrt(g * w->k);
        w->eta2 = 0.5 * w->k * w->a * w->a;
        w->phi2 = 0.0;
    } else {
        /* omega^2 = g k tanh kd;
         * eta2 = (k a^2 / 4) cosh kd (2 + cosh 2kd) / sinh^3 kd */
        w->depth = depth;
        w->omega = sqrt(g * w->k * tanh(kd));
        double s = sinh(kd);
        w->eta2 = 0.25 * w->k * w->a * w->a * cosh(kd) * (2.0 + cosh(2.0 * kd)) / (s * s * s);
        w->phi2 = 0.375 * w->a * w->a * w->omega / (s * s * s * s);
    }
    /* |a cos th + eta2 cos 2th| is at most a + |eta2| */
    w->etaMax = w->a + fabs(w->eta2);
    w->etaMin = -w->etaMax;
    w->curvature = w->a * w->k * w->k + fabs(w->eta2) * 4.0 * w->k * w->k;
    return true;
}

/* ------------------------------------------------------- irregular seas */

double fc_Jonswap(double omega, double hs, double tp, double gamma)
{
    if (!(omega > 0.0)) return 0.0;
    const double wp = 2.0 * PI / tp, r = wp / omega, r4 = r * r * r * r;
    const double pm = 0.3125 * hs * hs * wp * wp * wp * wp / (omega * omega * omega * omega * omega) * exp(-1.25 * r4);
    const double sigma = omega <= wp ? 0.07 : 0.09, x = (omega - wp) / (sigma * wp);
    return (1.0 - 0.287 * log(gamma)) * pm * pow(gamma, exp(-0.5 * x * x));
}

void fc_WavesComponents(double hs, double tp, double gamma, int n, double g, double *k0, double *dk, double *a,
                        double *omega)
{
    const double wp = 2.0 * PI / tp, klo = 0.25 * wp * wp / g, khi = 9.0 * wp * wp / g;
    *dk = (khi - klo) / n;
    *k0 = klo + 0.5 * *dk;
    for (int j = 0; j < n; j++) {
        omega[j] = sqrt(g * (*k0 + j * *dk));
        /* the energy of the interval: the spectrum over its frequencies, midpoint rule on 32 parts */
        const double w0 = sqrt(g * (klo + j * *dk)), w1 = sqrt(g * (klo + (j + 1) * *dk)), h = (w1 - w0) / 32;
        double e = 0.0;
        for (int i = 0; i < 32; i++) e += fc_Jonswap(w0 + (i + 0.5) * h, hs, tp, gamma);
        a[j] = sqrt(2.0 * e * h);
    }
}

/* splitmix64 (Steele, Lea and Flood 2014): the state advances by a fixed odd
 * constant, the output is a bijective mix of it */
static uint64_t splitmix64(uint64_t *state)
{
    uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

bool fc_WavesIrregular(fc_Waves *w, double hs, double tp, double gamma, int n, uint64_t seed, double direction,
                       double depth, double g, char *err, size_t errSize)
{
    *w = (fc_Waves){0};
    if (!(hs >= 0.0) || !isfinite(hs) || !(tp > 0.0) || !isfinite(tp) || !(gamma >= 1.0 && gamma <= 7.0) ||
        !isfinite(direction) || !(g > 0.0) || n < 1 || n > FC_WAVES_MAX_COMPONENTS) {
        snprintf(err, errSize,
                 "waves: a JONSWAP sea needs waves.significantHeight >= 0, waves.peakPeriod > 0, waves.gamma in "
                 "1..7 and 1..%d waves.components (got %g m, %g s, %g, %d)",
                 FC_WAVES_MAX_COMPONENTS, hs, tp, gamma, n);
        return false;
    }
    if (hs == 0.0) return true;
    w->active = true;
    w->deep = true;
    w->g = g;
    w->ncomp = n;
    w->cosMu = cos(direction);
    w->sinMu = sin(direction);
    fc_WavesComponents(hs, tp, gamma, n, g, &w->k0, &w->dk, w->ca, w->com);
    if (depth > 0.0 && !(w->k0 * depth > DEEP_KD)) {
        snprintf(err, errSize,
                 "waves: irregular seas are modelled in deep water (k d > %g for every component): water depth %g m "
                 "is too shallow for a peak period of %g s (use environment/waterDepth 0, or at least %g m)",
                 DEEP_KD, depth, tp, DEEP_KD / w->k0);
        *w = (fc_Waves){0};
        return false;
    }
    uint64_t state = seed;
    double sum = 0.0, curv = 0.0;
    for (int j = 0; j < n; j++) {
        w->cph[j] = 2.0 * PI * (double)(splitmix64(&state) >> 11) * 0x1p-53;
        sum += w->ca[j];
        curv += w->ca[j] * (w->k0 + j * w->dk) * (w->k0 + j * w->dk);
    }
    w->etaMax = sum;
    w->etaMin = -sum;
    w->curvature = curv;
    /* the split of the second bound: the least width for boxes of half-diagonal
     * 0.5 m, about the size of the hierarchy's leaves on the default hull */
    double best = HUGE_VAL, low = 0.0, high = sum;
    for (int j = 0; j <= n; j++) {
        const double width = 0.5 * low * 0.25 + high;
        if (width < best) best = width, w->nlow = j, w->curvLow = low, w->ampHigh = high;
        if (j < n) {
            const double k = w->k0 + j * w->dk;
            low += w->ca[j] * k * k, high -= w->ca[j];
        }
    }
    if (w->ampHigh < 0.0) w->ampHigh = 0.0;
    return true;
}

/* a_j cos th_j and a_j sin th_j of the components at (x, y, t), four
 * components at a time with the kernels' sine and cosine (simd.h: the same
 * bits on every platform); the padding lanes up to a multiple of 4 are zero */
static void irregularPhases(const fc_Waves *w, double x, double y, double t, double *ac, double *as)
{
    const double s = x * w->cosMu + y * w->sinMu;
    for (int j = 0; j < w->ncomp; j += 4) {
        fc_v4 th, a;
        for (int l = 0; l < 4; l++) {
            const int i = j + l < w->ncomp ? j + l : w->ncomp - 1;
            th[l] = (w->k0 + i * w->dk) * s - w->com[i] * t + w->cph[i];
            a[l] = j + l < w->ncomp ? w->ca[i] : 0.0;
        }
        fc_v4 sn, cs;
        fc_sincos(th, &sn, &cs);
        fc_st(ac + j, a * cs);
        fc_st(as + j, a * sn);
    }
}

static double irregularElevation(const fc_Waves *w, double x, double y, double t)
{
    double ac[FC_WAVES_MAX_COMPONENTS + 4], as[FC_WAVES_MAX_COMPONENTS + 4], eta = 0.0;
    irregularPhases(w, x, y, t, ac, as);
    for (int j = 0; j < w->ncomp; j++) eta += ac[j];
    return eta;
}

/* ---------------------------------------------------------- regular waves */

static double theta(const fc_Waves *w, double x, double y, double t)
{
    return w->k * (x * w->cosMu + y * w->sinMu) - w->omega * t + w->phase;
}

double fc_WaveElevation(const fc_Waves *w, double x, double y, double t)
{
    if (!w->active) return 0.0;
    if (w->ncomp > 0) return irregularElevation(w, x, y, t);
    double th = theta(w, x, y, t);
    return w->a * cos(th) + w->eta2 * cos(2.0 * th);
}

/* Derivatives of Phi at the stretched depth: dPhi/dth (per unit th, for
 * the horizontal velocity k dPhi/dth along mu), dPhi/dz and dPhi/dt. */
typedef struct {
    double horizontal, vertical, dt;
} Kinematics;

/* false above the surface, unless `extend`: then the stretched field is
 * continued above it (z' > 0). */
static bool kinematics(const fc_Waves *w, double x, double y, double z, double t, Kinematics *out, double *etaOut,
                       bool extend)
{
    if (w->ncomp > 0) { /* deep water, every component stretched by the whole elevation */
        double ac[FC_WAVES_MAX_COMPONENTS + 4], as[FC_WAVES_MAX_COMPONENTS + 4], eta = 0.0;
        irregularPhases(w, x, y, t, ac, as);
        for (int j = 0; j < w->ncomp; j++) eta += ac[j];
        if (etaOut) *etaOut = eta;
        if (z > eta && !extend) return false;
        const double zs = z - eta;
        fc_v4 hor = fc_set1(0.0), ver = fc_set1(0.0), pc = fc_set1(0.0);
        for (int j = 0; j < w->ncomp; j += 4) {
            fc_v4 kz, om;
            for (int l = 0; l < 4; l++) {
                const int i = j + l < w->ncomp ? j + l : w->ncomp - 1;
                kz[l] = (w->k0 + i * w->dk) * zs;
                om[l] = w->com[i];
            }
            const fc_v4 e = fc_exp(kz), c = e * fc_ld(ac + j), sn = e * fc_ld(as + j); /* the padding: zero */
            hor += om * c;
            ver += om * sn;
            pc += c;
        }
        out->horizontal = fc_hsum(hor), out->vertical = fc_hsum(ver);
        out->dt = -w->g * fc_hsum(pc); /* -sum a omega^2 / k e^{k z'} cos th, omega^2 = g k */
        return true;
    }
    double th = theta(w, x, y, t);
    double s1 = sin(th), c1 = cos(th);
    double s2 = 2.0 * s1 * c1, c2 = c1 * c1 - s1 * s1; /* sin 2th, cos 2th */
    double eta = w->a * c1 + w->eta2 * c2;
    if (etaOut) *etaOut = eta;
    if (z > eta && !extend) return false;
    const double k = w->k, om = w->omega, a = w->a;
    if (w->deep) {
        double zs = z - eta; /* Wheeler: the surface maps to z' = 0 */
        double e = exp(k * zs);
        double amp = a * om / k * e;
        out->horizontal = k * amp * c1;     /* dPhi/dx along mu */
        out->vertical = k * amp * s1;       /* dPhi/dz */
        out->dt = -om * amp * c1;           /* dPhi/dt */
    } else {
        const double d = w->depth;
        double zs = d * (z - eta) / (d + eta);
        double kz = k * (zs + d), sh = sinh(k * d);
        double amp1 = a * om / (k * sh);
        out->horizontal = k * amp1 * cosh(kz) * c1 + 2.0 * k * w->phi2 * cosh(2.0 * kz) * c2;
        out->vertical = k * amp1 * sinh(kz) * s1 + 2.0 * k * w->phi2 * sinh(2.0 * kz) * s2;
        out->dt = -om * amp1 * cosh(kz) * c1 - 2.0 * om * w->phi2 * cosh(2.0 * kz) * c2;
    }
    return true;
}

void fc_WaveVelocity(const fc_Waves *w, double x, double y, double z, double t, double v[3])
{
    Kinematics kin;
    if (!w->active || !kinematics(w, x, y, z, t, &kin, NULL, false)) {
        v[0] = v[1] = v[2] = 0.0;
        return;
    }
    v[0] = kin.horizontal * w->cosMu;
    v[1] = kin.horizontal * w->sinMu;
    v[2] = kin.vertical;
}

static double dynamicPressure(double rho, const Kinematics *kin)
{
    /* (H 40) without its hydrostatic term [Pa] */
    return -rho * kin->dt - 0.5 * rho * (kin->horizontal * kin->horizontal + kin->vertical * kin->vertical);
}

double fc_WaveDynamicPressure(const fc_Waves *w, double rho, double x, double y, double z, double t)
{
    Kinematics kin;
    if (!w->active || !kinematics(w, x, y, z, t, &kin, NULL, false)) return 0.0;
    return dynamicPressure(rho, &kin);
}

void fc_WaveSurfaceAndPressure(const fc_Waves *w, double rho, double x, double y, double z, double t, double *eta,
                               double *pressure)
{
    Kinematics kin;
    *eta = 0.0;
    *pressure = 0.0;
    if (w->active && kinematics(w, x, y, z, t, &kin, eta, true)) *pressure = dynamicPressure(rho, &kin);
}
