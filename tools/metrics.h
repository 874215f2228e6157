/* foilcat: metrics of time series (library fcm_metrics).
 *
 * Pure functions on arrays of samples (t[i], y[i]), i = 0..n-1, t strictly
 * increasing. Everything that locates an event between samples interpolates:
 * crossings linearly between the two samples around the sign change, extrema
 * by the parabola through the extreme sample and its two neighbours. Nothing
 * is ever "the first sample past the threshold". Results that cannot be
 * determined (too few cycles, too few samples) are NaN. */
#ifndef FCM_METRICS_H
#define FCM_METRICS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Time average of y over [t[0], t[n-1]] (trapezoidal rule). n == 1 gives y[0];
 * n == 0 gives NaN. */
double fcm_mean(const double *t, const double *y, size_t n);

/* Time average of y over [ta, tb] (clipped to the record), with y linearly
 * interpolated at the ends. NaN if the interval is empty. */
double fcm_mean_between(const double *t, const double *y, size_t n, double ta, double tb);

/* y linearly interpolated at time tq (clamped to the ends of the record). */
double fcm_interp(const double *t, const double *y, size_t n, double tq);

/* Crossings of `level` by y. A crossing counts once y has gone beyond
 * level +- hysteresis on the other side (so noise around the level does not
 * make extra crossings); its time is interpolated linearly between the two
 * samples of the last sign change of y - level before that. Writes up to
 * `max` times (and directions +1 upward, -1 downward, if dirs is not NULL);
 * returns the number of crossings found (may exceed max). */
size_t fcm_crossings(const double *t, const double *y, size_t n, double level,
                     double hysteresis, double *times, int *dirs, size_t max);

/* Vertex of the parabola through samples i-1, i, i+1 (0 < i < n-1), for
 * non-uniform spacing too. If the three points are collinear or i is at an
 * end, returns the sample itself. */
void fcm_parabolic_peak(const double *t, const double *y, size_t n, size_t i, double *tp,
                        double *yp);

/* The extremum of y - level between each pair of successive crossing times
 * (the largest |y - level| sample, refined by fcm_parabolic_peak). Writes up
 * to `max` peak times and values y - level; returns the number found. */
size_t fcm_peaks(const double *t, const double *y, size_t n, double level,
                 const double *crossings, size_t n_crossings, double *peak_t, double *peak_y,
                 size_t max);

/* Period as the mean over full cycles: from crossing 0 to crossing 2K,
 * K = floor((n_crossings - 1) / 2), averaged with the same from crossing 1
 * (the other direction) when there are 4 crossings or more, which cancels
 * a small error of the level to first order. NaN with fewer than 3. */
double fcm_period(const double *crossings, size_t n_crossings);

/* Logarithmic decrement per full cycle from successive peaks (alternating
 * sign, values relative to the equilibrium): the mean of ln|p_k / p_(k+2)|,
 * or 2 ln|p_0 / p_1| with only two peaks. NaN with fewer than two peaks. */
double fcm_log_decrement(const double *peak_y, size_t n_peaks);

/* Damping ratio from the logarithmic decrement: delta / sqrt(4 pi^2 + delta^2). */
double fcm_damping_ratio(double log_decrement);

typedef struct {
    double equilibrium;       /* final mean the oscillation is measured from */
    double amplitude;         /* |y - equilibrium| at the first extremum */
    double period;            /* s, mean over full cycles */
    double natural_frequency; /* damped, rad/s: 2 pi / period */
    double log_decrement;     /* per cycle */
    double damping_ratio;
    size_t n_crossings, n_peaks;
} fcm_decay_result;

/* Free decay analysis of y(t): the equilibrium is the mean over the last
 * quarter of the record; if the signal still oscillates there (range above
 * 1 % of the initial amplitude), the mean over the whole cycles lying in
 * the second half instead. Crossings of it with a hysteresis of 0.2 % of the
 * initial amplitude; period, log decrement and damping ratio as above.
 * Returns 0, or -1 if out of memory or n < 3. */
int fcm_decay_analyse(const double *t, const double *y, size_t n, fcm_decay_result *r);

#ifdef __cplusplus
}
#endif

#endif
