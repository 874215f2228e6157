/* foilcat: metrics of time series (see metrics.h). */
#include "metrics.h"

#include <math.h>
#include <stdlib.h>

static const double fcm_two_pi = 6.283185307179586476925286766559;

double fcm_mean(const double *t, const double *y, size_t n)
{
    if (n == 0) return NAN;
    if (n == 1) return y[0];
    double span = t[n - 1] - t[0];
    if (!(span > 0.0)) return y[0];
    double sum = 0.0;
    for (size_t i = 1; i < n; i++) sum += 0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]);
    return sum / span;
}

double fcm_interp(const double *t, const double *y, size_t n, double tq)
{
    if (n == 0) return NAN;
    if (tq <= t[0]) return y[0];
    if (tq >= t[n - 1]) return y[n - 1];
    size_t lo = 0, hi = n - 1; /* t[lo] <= tq < t[hi] */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (t[mid] <= tq) lo = mid;
        else hi = mid;
    }
    double f = (tq - t[lo]) / (t[hi] - t[lo]);
    return y[lo] + f * (y[hi] - y[lo]);
}

double fcm_mean_between(const double *t, const double *y, size_t n, double ta, double tb)
{
    if (n == 0) return NAN;
    if (ta < t[0]) ta = t[0];
    if (tb > t[n - 1]) tb = t[n - 1];
    if (!(tb > ta)) return NAN;
    double sum = 0.0;
    double tp = ta, yp = fcm_interp(t, y, n, ta);
    for (size_t i = 0; i < n; i++) {
        if (t[i] <= ta) continue;
        if (t[i] >= tb) break;
        sum += 0.5 * (y[i] + yp) * (t[i] - tp);
        tp = t[i];
        yp = y[i];
    }
    double yb = fcm_interp(t, y, n, tb);
    sum += 0.5 * (yb + yp) * (tb - tp);
    return sum / (tb - ta);
}

size_t fcm_crossings(const double *t, const double *y, size_t n, double level,
                     double hysteresis, double *times, int *dirs, size_t max)
{
    if (hysteresis < 0.0) hysteresis = -hysteresis;
    size_t count = 0;
    int state = 0;       /* confirmed side: +1 above level + h, -1 below level - h */
    size_t change = 0;   /* the last raw sign change is between change-1 and change */
    int have_change = 0;
    for (size_t i = 0; i < n; i++) {
        double d = y[i] - level;
        if (i > 0 && ((y[i - 1] - level) < 0.0) != (d < 0.0)) {
            change = i;
            have_change = 1;
        }
        int side = d > hysteresis ? 1 : (d < -hysteresis ? -1 : 0);
        if (side == 0) continue;
        if (state != 0 && side != state && have_change) {
            double d0 = y[change - 1] - level, d1 = y[change] - level;
            double f = d0 / (d0 - d1);
            if (count < max) {
                times[count] = t[change - 1] + f * (t[change] - t[change - 1]);
                if (dirs != NULL) dirs[count] = side;
            }
            count++;
        }
        state = side;
    }
    return count;
}

void fcm_parabolic_peak(const double *t, const double *y, size_t n, size_t i, double *tp,
                        double *yp)
{
    *tp = t[i];
    *yp = y[i];
    if (i == 0 || i + 1 >= n) return;
    /* y = a (x - x1)^2 + b (x - x1) + y1 with x - x1 relative to the middle sample */
    double h0 = t[i - 1] - t[i], h2 = t[i + 1] - t[i];
    double d0 = y[i - 1] - y[i], d2 = y[i + 1] - y[i];
    double den = h0 * h2 * (h0 - h2);
    if (den == 0.0) return;
    double a = (d0 * h2 - d2 * h0) / den;
    double b = (d2 * h0 * h0 - d0 * h2 * h2) / den;
    if (a == 0.0) return;
    double x = -b / (2.0 * a);
    if (!(x >= h0 && x <= h2)) return; /* vertex outside the three samples */
    *tp = t[i] + x;
    *yp = y[i] + a * x * x + b * x;
}

size_t fcm_peaks(const double *t, const double *y, size_t n, double level,
                 const double *crossings, size_t n_crossings, double *peak_t, double *peak_y,
                 size_t max)
{
    size_t count = 0;
    size_t i = 0;
    for (size_t k = 0; k + 1 < n_crossings; k++) {
        double ta = crossings[k], tb = crossings[k + 1];
        while (i < n && t[i] <= ta) i++;
        size_t best = n;
        double best_abs = -1.0;
        for (size_t j = i; j < n && t[j] < tb; j++) {
            double a = fabs(y[j] - level);
            if (a > best_abs) {
                best_abs = a;
                best = j;
            }
        }
        if (best == n) continue;
        double tp, yp;
        fcm_parabolic_peak(t, y, n, best, &tp, &yp);
        if (count < max) {
            peak_t[count] = tp;
            peak_y[count] = yp - level;
        }
        count++;
    }
    return count;
}

double fcm_period(const double *crossings, size_t n_crossings)
{
    if (n_crossings < 3) return NAN;
    size_t k = (n_crossings - 1) / 2;
    double p0 = (crossings[2 * k] - crossings[0]) / (double)k;
    if (n_crossings < 4) return p0;
    /* the cycles between crossings of the other direction too: an error in
     * the level moves up- and down-crossings in opposite senses, so the
     * average of the two cancels it to first order */
    size_t k1 = (n_crossings - 2) / 2;
    double p1 = (crossings[2 * k1 + 1] - crossings[1]) / (double)k1;
    return 0.5 * (p0 + p1);
}

double fcm_log_decrement(const double *peak_y, size_t n_peaks)
{
    if (n_peaks < 2) return NAN;
    if (n_peaks == 2) {
        if (peak_y[0] == 0.0 || peak_y[1] == 0.0) return NAN;
        return 2.0 * log(fabs(peak_y[0] / peak_y[1]));
    }
    double sum = 0.0;
    size_t m = 0;
    for (size_t k = 0; k + 2 < n_peaks; k++) {
        if (peak_y[k] == 0.0 || peak_y[k + 2] == 0.0) return NAN;
        sum += log(fabs(peak_y[k] / peak_y[k + 2]));
        m++;
    }
    return sum / (double)m;
}

double fcm_damping_ratio(double log_decrement)
{
    if (!isfinite(log_decrement)) return NAN;
    return log_decrement / sqrt(fcm_two_pi * fcm_two_pi + log_decrement * log_decrement);
}

/* Amplitude of the first extremum of y - level: the largest |y - level|
 * before the first crossing (the whole record if there is none). */
static double fcm_first_amplitude(const double *t, const double *y, size_t n, double level,
                                  const double *crossings, size_t n_crossings)
{
    double tend = n_crossings > 0 ? crossings[0] : t[n - 1];
    size_t best = 0;
    for (size_t j = 0; j < n && t[j] <= tend; j++)
        if (fabs(y[j] - level) > fabs(y[best] - level)) best = j;
    double tp, yp;
    fcm_parabolic_peak(t, y, n, best, &tp, &yp);
    return fabs(yp - level);
}

int fcm_decay_analyse(const double *t, const double *y, size_t n, fcm_decay_result *r)
{
    r->equilibrium = r->amplitude = r->period = r->natural_frequency = NAN;
    r->log_decrement = r->damping_ratio = NAN;
    r->n_crossings = r->n_peaks = 0;
    if (n < 3) return -1;
    double *cross = malloc(n * sizeof *cross);
    double *pt = malloc(n * sizeof *pt);
    double *py = malloc(n * sizeof *py);
    if (cross == NULL || pt == NULL || py == NULL) {
        free(py);
        free(pt);
        free(cross);
        return -1;
    }
    double t0 = t[0], t1 = t[n - 1];
    double tq = t1 - 0.25 * (t1 - t0);
    double level = fcm_mean_between(t, y, n, tq, t1);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t j = 0; j < n; j++)
        if (t[j] >= tq) {
            if (y[j] < lo) lo = y[j];
            if (y[j] > hi) hi = y[j];
        }
    double amp0 = 0.0;
    for (size_t j = 0; j < n; j++)
        if (fabs(y[j] - level) > amp0) amp0 = fabs(y[j] - level);
    double hyst = 0.002 * amp0;
    size_t nc = fcm_crossings(t, y, n, level, hyst, cross, NULL, n);

    /* Still oscillating in the last quarter (range above 1 % of the initial
     * amplitude): the mean there depends on where the record stops, so take
     * the mean over the whole cycles that lie in the second half instead. A
     * settled record keeps the mean of its last quarter (whole-cycle means
     * of a strongly damped motion are biased by the decay). */
    if (hi - lo > 0.01 * amp0 && nc >= 3) {
        double tmid = 0.5 * (t0 + t1);
        size_t last = nc - 1, first = last;
        while (first >= 2 && cross[first - 2] >= tmid) first -= 2;
        if (first < last) {
            double m = fcm_mean_between(t, y, n, cross[first], cross[last]);
            if (isfinite(m)) level = m;
        }
        amp0 = 0.0;
        for (size_t j = 0; j < n; j++)
            if (fabs(y[j] - level) > amp0) amp0 = fabs(y[j] - level);
        hyst = 0.002 * amp0;
        nc = fcm_crossings(t, y, n, level, hyst, cross, NULL, n);
    }
    r->equilibrium = level;
    r->n_crossings = nc;
    r->amplitude = fcm_first_amplitude(t, y, n, level, cross, nc);
    r->period = fcm_period(cross, nc);
    if (isfinite(r->period) && r->period > 0.0) r->natural_frequency = fcm_two_pi / r->period;
    size_t np = fcm_peaks(t, y, n, level, cross, nc, pt, py, n);
    r->n_peaks = np;
    r->log_decrement = fcm_log_decrement(py, np);
    r->damping_ratio = fcm_damping_ratio(r->log_decrement);
    free(py);
    free(pt);
    free(cross);
    return 0;
}
