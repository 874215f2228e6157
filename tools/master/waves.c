/* foilcat: the `waves` scenario: straight-line course keeping in regular waves
 * (docs/maneuvers.md). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "metrics.h"
#include "scenario.h"

/* the paper's wave case (docs/data.md#environment): lambda / L = 1 (L the FMU's
 * yacht.length), H / lambda = 0.04, quartering, 20 kn */
#define FCM_WAVES_STEEPNESS 0.04  /* H / lambda */
#define FCM_WAVES_DIRECTION 45.0  /* deg, travel-to minus the course: quartering */
#define FCM_WAVES_SPEED 10.29     /* m/s, 20 kn */
#define FCM_WAVES_SETTLE 30.0     /* s excluded from the metrics */

typedef struct {
    double length, height, direction_deg, settle;
} fcm_waves_args;

static int fcm_waves_read(const fcm_context *ctx, fcm_waves_args *w, char *err, size_t errlen)
{
    const fcm_options *o = ctx->opt;
    w->length = NAN; /* default: L, read from the FMU in run */
    w->height = NAN; /* default: FCM_WAVES_STEEPNESS lambda */
    w->direction_deg = FCM_WAVES_DIRECTION;
    w->settle = FCM_WAVES_SETTLE;
    if (fcm_checked_option(o, "--wave-length", &w->length, fcm_positive, "must be positive", err, errlen) != 0 ||
        fcm_checked_option(o, "--wave-height", &w->height, fcm_not_negative, "must not be negative", err,
                           errlen) != 0 ||
        fcm_checked_option(o, "--wave-direction", &w->direction_deg, fcm_direction_range,
                           "must be within -360..360 deg", err, errlen) != 0 ||
        fcm_checked_option(o, "--settle", &w->settle, fcm_not_negative, "must not be negative", err, errlen) != 0)
        return -1;
    return 0;
}

int fcm_waves_prepare(fcm_context *ctx, char *err, size_t errlen)
{
    fcm_waves_args w;
    if (fcm_waves_read(ctx, &w, err, errlen) != 0) return -1;
    if (!(ctx->stop > w.settle)) {
        fcm_seterr(err, errlen, "--stop-time %g must be after the settling time %g s (--settle)",
                   ctx->stop, w.settle);
        return -1;
    }
    /* the common set-up; --foils, --speed and --set come after. The wave
     * direction and the autopilot's heading follow initial.heading in run. */
    if (fcm_set_number(ctx, "initial.speed", FCM_WAVES_SPEED, err, errlen) != 0) return -1;
    if (fcm_set_number(ctx, "autopilot.speed", FCM_WAVES_SPEED, err, errlen) != 0) return -1;
    if (fcm_set_number(ctx, "initial.heading", 0.0, err, errlen) != 0) return -1;
    if (fcm_assign_set(ctx->assign, ctx->fmu, "rudder.autopilot", "true", err, errlen) != 0)
        return -1;
    if (fcm_set_number(ctx, "propulsion.mode", 1, err, errlen) != 0) return -1;
    if (fcm_set_number(ctx, "foils", 0, err, errlen) != 0) return -1;
    if (isfinite(w.length) && fcm_set_number(ctx, "waves.length", w.length, err, errlen) != 0)
        return -1;
    if (isfinite(w.height) && fcm_set_number(ctx, "waves.height", w.height, err, errlen) != 0)
        return -1;
    return 0;
}

/* The defaults that need the FMU: lambda = L (its yacht.length), H = 0.04
 * lambda; an option or a --set of the variable wins. */
static int fcm_waves_defaults(fcm_context *ctx, const fcm_waves_args *w, char *err, size_t errlen)
{
    if (!isfinite(w->length) && !fcm_user_sets(ctx->opt, "waves.length")) {
        static const char *const names[] = {"yacht.length"};
        double length = NAN;
        if (fcm_probe(ctx, names, 1, &length, err, errlen) != 0) return -1;
        if (!(length > 0.0)) {
            fcm_seterr(err, errlen, "the FMU '%s' has no yacht.length for the default wave "
                       "length: give --wave-length", ctx->fmu->path);
            return -1;
        }
        if (fcm_set_number(ctx, "waves.length", length, err, errlen) != 0) return -1;
    }
    if (fcm_assigned_real(ctx, "waves.spectrum") == 1.0) return 0; /* a JONSWAP sea: no regular wave */
    if (!isfinite(w->height) && !fcm_user_sets(ctx->opt, "waves.height"))
        return fcm_set_number(ctx, "waves.height",
                              FCM_WAVES_STEEPNESS * fcm_assigned_real(ctx, "waves.length"), err,
                              errlen);
    return 0;
}

/* Seakeeping statistics in an irregular sea (docs/maneuvers.md#course-keeping-in-waves), over
 * the window [ta, tb]: rms and significant amplitude (2 rms, the mean of the
 * highest third of the amplitudes of a narrow-band Gaussian motion) of heave,
 * roll, pitch and of the vertical acceleration of G (central differences of
 * its earth vertical velocity); the fraction of the time foiling
 * (wettedSurface.ratio < 0.05), hull touch-downs (the ratio rising through
 * 0.05) and foil ventilations (foils.ventilated rising from 0) per minute,
 * where those outputs were recorded; and 4 std of waves.elevation, the
 * significant height the yacht met. */
#define FCM_FOILING_RATIO 0.05
static int fcm_sea_statistics(const fcm_series *s, double ta, double tb, fcm_report *rep, char *err,
                              size_t errlen)
{
    const size_t n = s->n_rows;
    const double *t = s->time;
    static const char *const need[] = {"attitude.roll", "attitude.pitch", "velocity.u", "velocity.v",
                                       "velocity.w", "position.z"};
    const double *c[6];
    for (int i = 0; i < 6; i++)
        if ((c[i] = fcm_column(s, need[i], err, errlen)) == NULL) return -1;
    double *az = malloc((n ? n : 1) * sizeof *az);
    if (az == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        return -1;
    }
    /* earth vertical velocity: the third row of R_EB (ZYX) times (u, v, w) */
    for (size_t i = 0; i < n; i++) {
        const double ph = c[0][i], th = c[1][i];
        az[i] = -sin(th) * c[2][i] + cos(th) * sin(ph) * c[3][i] + cos(th) * cos(ph) * c[4][i];
    }
    double prev = n ? az[0] : 0.0;
    for (size_t i = 0; i < n; i++) {
        const double here = az[i];
        const size_t a = i > 0 ? i - 1 : 0, b = i + 1 < n ? i + 1 : n - 1;
        const double va = a == i - 1 ? prev : here, vb = az[b];
        az[i] = b > a ? (vb - va) / (t[b] - t[a]) : 0.0;
        prev = here;
    }
    static const char *const keys[][2] = {{"heave_significant_amplitude", "m"},
                                          {"roll_significant_amplitude", "deg"},
                                          {"pitch_significant_amplitude", "deg"}};
    const double *mot[3] = {c[5], c[0], c[1]};
    const double scale[3] = {1.0, 57.295779513082320876798154814105, 57.295779513082320876798154814105};
    fcm_oscillation o;
    for (int k = 0; k < 3; k++) {
        (void)fcm_oscillation_between(t, mot[k], n, ta, tb, &o);
        FCM_ADD(rep, NULL, keys[k][0], keys[k][1], 2.0 * o.rms * scale[k], 0);
    }
    (void)fcm_oscillation_between(t, az, n, ta, tb, &o);
    FCM_ADD(rep, NULL, "vertical_acceleration_rms", "m/s^2", o.rms, 0);
    FCM_ADD(rep, NULL, "vertical_acceleration_significant_amplitude", "m/s^2", 2.0 * o.rms, 0);
    const double minutes = (tb - ta) / 60.0;
    const double *ratio = fcm_series_column(s, "wettedSurface.ratio"), *vent = fcm_series_column(s, "foils.ventilated");
    const double *eta = fcm_series_column(s, "waves.elevation");
    double foiling = 0.0, span = 0.0;
    int touch = 0, vents = 0;
    for (size_t i = 1; i < n; i++) {
        if (t[i] <= ta || t[i - 1] >= tb) continue;
        const double dt = t[i] - t[i - 1];
        span += dt;
        if (ratio) {
            foiling += ratio[i] < FCM_FOILING_RATIO ? dt : 0.0;
            touch += ratio[i - 1] < FCM_FOILING_RATIO && ratio[i] >= FCM_FOILING_RATIO;
        }
        if (vent) vents += vent[i - 1] == 0.0 && vent[i] > 0.0;
    }
    if (ratio) {
        FCM_ADD(rep, NULL, "foiling_fraction", "", span > 0.0 ? foiling / span : NAN, 0);
        FCM_ADD(rep, NULL, "touchdowns_per_minute", "1/min", touch / minutes, 0);
    }
    if (vent) FCM_ADD(rep, NULL, "ventilations_per_minute", "1/min", vents / minutes, 0);
    if (eta) {
        (void)fcm_oscillation_between(t, eta, n, ta, tb, &o);
        FCM_ADD(rep, NULL, "wave_significant_height_met", "m (4 std of waves.elevation at G)", 4.0 * o.rms, 0);
    }
    free(az);
    return 0;
fail:
    free(az);
    return -1;
}

typedef struct {
    const char *output; /* FMU output */
    const char *key;    /* JSON prefix */
    const char *unit;
    double scale;       /* SI -> unit */
} fcm_waves_signal;

int fcm_waves_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen)
{
    fcm_waves_args w;
    if (fcm_waves_read(ctx, &w, err, errlen) != 0) return -1;
    if (fcm_waves_defaults(ctx, &w, err, errlen) != 0) return -1;
    double psi0 = fcm_assigned_real(ctx, "initial.heading");
    if (!isfinite(psi0)) psi0 = 0.0;
    if (!fcm_user_sets(ctx->opt, "autopilot.heading") &&
        fcm_set_number(ctx, "autopilot.heading", psi0, err, errlen) != 0)
        return -1;
    if (!fcm_user_sets(ctx->opt, "waves.direction")) {
        /* travel-to direction, measured like psi, brought into (-pi, pi] */
        double mu = remainder(psi0 + w.direction_deg * FCM_DEG, 6.283185307179586476925);
        if (fcm_set_number(ctx, "waves.direction", mu, err, errlen) != 0) return -1;
    }
    double psi_c = fcm_assigned_real(ctx, "autopilot.heading");
    double mu = fcm_assigned_real(ctx, "waves.direction");

    /* in an irregular sea also what the statistics read (the right-hand side's
     * outputs wettedSurface.ratio and foils.ventilated) */
    static const char *const seaOutputs[] = {
        "position.x", "position.y", "position.z", "attitude.roll", "attitude.pitch", "attitude.yaw",
        "velocity.u", "velocity.v", "velocity.w", "rate.p", "rate.q", "rate.r", "speed", "drift",
        "rudder.angle", "foil.rake", "tfoil.angle", "wing.angle", "yacht.length", "environment.gravity",
        "yacht.draft", "position.zRest", "solver.rhsCount", "solver.stepCount", "waves.elevation",
        "wettedSurface.ratio", "foils.ventilated", NULL};
    if (fcm_assigned_real(ctx, "waves.spectrum") == 1.0 && ctx->record != NULL && !ctx->opt->motions_only)
        ctx->record = seaOutputs;
    fcm_series s;
    if (fcm_run_default(ctx, NULL, &s, err, errlen) != 0) return -1;
    double *dev = NULL;
    const double *yaw = fcm_column(&s, "attitude.yaw", err, errlen);
    const double *speed = yaw ? fcm_column(&s, "speed", err, errlen) : NULL;
    if (speed == NULL) goto fail;
    size_t n = s.n_rows;
    const double *t = s.time;
    /* yaw as the heading error psi - psi_c (deg), unwrapped from sample 0 */
    dev = malloc((n ? n : 1) * sizeof *dev);
    if (dev == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        goto fail;
    }
    fcm_relative_heading_deg(yaw, n, 0, dev);
    double off = n ? remainder(yaw[0] - psi_c, 6.283185307179586476925) / FCM_DEG : 0.0;
    for (size_t i = 0; i < n; i++) dev[i] += off;

    double ta = w.settle, tb = t[n - 1];
    const int irregular = fcm_assigned_real(ctx, "waves.spectrum") == 1.0;
    if (irregular) {
        static const char *const sea[][3] = {{"waves.significantHeight", "wave_significant_height", "m"},
                                             {"waves.peakPeriod", "wave_peak_period", "s"},
                                             {"waves.gamma", "wave_gamma", ""},
                                             {"waves.components", "wave_components", ""},
                                             {"waves.seed", "wave_seed", ""}};
        for (size_t i = 0; i < sizeof sea / sizeof sea[0]; i++) { /* those set (the FMU's defaults otherwise) */
            const double v = fcm_assigned_real(ctx, sea[i][0]);
            if (isfinite(v)) FCM_ADD(rep, NULL, sea[i][1], sea[i][2], v, i >= 3);
        }
    } else {
        FCM_ADD(rep, NULL, "wave_length", "m", fcm_assigned_real(ctx, "waves.length"), 0);
        FCM_ADD(rep, NULL, "wave_height", "m", fcm_assigned_real(ctx, "waves.height"), 0);
    }
    FCM_ADD(rep, NULL, "wave_direction", "deg (travel-to, like psi)", mu / FCM_DEG, 0);
    FCM_ADD(rep, NULL, "wave_direction_relative", "deg (travel-to minus the course)",
            remainder(mu - psi_c, 6.283185307179586476925) / FCM_DEG, 0);
    FCM_ADD(rep, NULL, "heading", "deg (autopilot.heading)", psi_c / FCM_DEG, 0);
    FCM_ADD(rep, NULL, "settle", "s", ta, 0);
    fcm_oscillation o;
    (void)fcm_oscillation_between(t, speed, n, ta, tb, &o);
    FCM_ADD(rep, NULL, "samples", "", (double)o.n, 1);
    FCM_ADD(rep, NULL, "speed_mean", "m/s", o.mean, 0);

    static const fcm_waves_signal sig[] = {
        {"attitude.roll", "roll", "deg", 57.295779513082320876798154814105},
        {"attitude.pitch", "pitch", "deg", 57.295779513082320876798154814105},
        {NULL, "yaw", "deg (psi - autopilot.heading)", 1.0},
        {"position.z", "heave", "m", 1.0},
        {"rudder.angle", "rudder", "deg", 57.295779513082320876798154814105},
        {"foil.rake", "rake", "deg", 57.295779513082320876798154814105},
        {"tfoil.angle", "tfoil", "deg", 57.295779513082320876798154814105},
    };
    /* keys: KEY_mean, KEY_amplitude, KEY_rms (string literals, the report
     * keeps pointers) */
    static const char *const keys[][3] = {
        {"roll_mean", "roll_amplitude", "roll_rms"},
        {"pitch_mean", "pitch_amplitude", "pitch_rms"},
        {"yaw_mean", "yaw_amplitude", "yaw_rms"},
        {"heave_mean", "heave_amplitude", "heave_rms"},
        {"rudder_mean", "rudder_amplitude", "rudder_rms"},
        {"rake_mean", "rake_amplitude", "rake_rms"},
        {"tfoil_mean", "tfoil_amplitude", "tfoil_rms"},
    };
    for (size_t k = 0; k < sizeof sig / sizeof sig[0]; k++) {
        const double *y = dev;
        if (sig[k].output != NULL) {
            y = fcm_column(&s, sig[k].output, err, errlen);
            if (y == NULL) goto fail;
        }
        (void)fcm_oscillation_between(t, y, n, ta, tb, &o);
        FCM_ADD(rep, NULL, keys[k][0], sig[k].unit, o.mean * sig[k].scale, 0);
        FCM_ADD(rep, NULL, keys[k][1], sig[k].unit, o.amplitude * sig[k].scale, 0);
        FCM_ADD(rep, NULL, keys[k][2], sig[k].unit, o.rms * sig[k].scale, 0);
    }
    if (irregular && fcm_sea_statistics(&s, ta, tb, rep, err, errlen) != 0) goto fail;
    FCM_ADD(rep, NULL, "wall_time", "s", s.wall_time, 0);
    free(dev);
    fcm_series_free(&s);
    return 0;
fail:
    free(dev);
    fcm_series_free(&s);
    return -1;
}

