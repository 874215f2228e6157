/* foilcat: the `polar` scenario: the velocity polar of the yacht under its
 * own controllers (docs/polars.md). For each true wind speed and angle, a
 * fresh instance sails from a start at a fraction of the true wind speed
 * under the wing controller (propulsion.mode 3), the heading autopilot (the
 * heading 0, the wind from -TWA on starboard tack, +TWA on port tack), the
 * ride-height and pitch controllers when it has foils, the crew on the
 * windward hull, until it is steady (the ranges of speed, heel and ride
 * height over the last window below their limits) or the time limit. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "metrics.h"
#include "outfile.h"
#include "scenario.h"

#define FCM_POLAR_MAX 64          /* values per list */
#define FCM_POLAR_WINDOW 10.0     /* s, the window of the steady-state criterion */
#define FCM_POLAR_SETTLE_WINDOWS 3 /* the criterion is tried from 3 windows on */
#define FCM_POLAR_SPEED_RANGE 0.01 /* range of speed over the window / its mean */
#define FCM_POLAR_ROLL_RANGE 0.5  /* deg, range of heel over the window */
#define FCM_POLAR_Z_RANGE 0.02    /* m, range of ride height (position.z) */
#define FCM_POLAR_START 0.667     /* initial.speed = autopilot.speed = 0.667 TWS */
#define FCM_POLAR_FOILING 0.05    /* foiling: wettedSurface.ratio below this */

/* The outputs a point reads, in the order of fcm_polar_mean's columns. */
static const char *const fcm_polar_outputs[] = {
    "speed", "attitude.roll", "drift", "attitude.pitch", "position.z",
    "wettedSurface.ratio", "rudder.angle", "foil.rake", "wing.angle",
    "wind.apparentSpeed", "wind.apparentAngle", "solver.rhsCount", NULL};
enum { P_SPEED, P_ROLL, P_DRIFT, P_PITCH, P_Z, P_WET, P_RUDDER, P_RAKE, P_WING, P_AWS, P_AWA,
       P_N };

typedef struct {
    double window;     /* s */
    size_t n_window;   /* communication intervals in the window */
    double settle;     /* s, first time the criterion is tried */
} fcm_polar_rule;

/* The ranges over the samples [i0, i1] of speed (relative to its mean), heel
 * (deg) and ride height (m); their means in mean[P_*]. */
typedef struct {
    double speed, roll, z;
    double mean[P_N];
} fcm_polar_window;

static void fcm_polar_measure(const double *const *col, size_t i0, size_t i1, fcm_polar_window *w)
{
    double lo[3], hi[3];
    const int which[3] = {P_SPEED, P_ROLL, P_Z};
    for (int k = 0; k < 3; k++) lo[k] = hi[k] = col[which[k]][i0];
    for (int c = 0; c < P_N; c++) w->mean[c] = 0.0;
    for (size_t i = i0; i <= i1; i++) {
        for (int k = 0; k < 3; k++) {
            double v = col[which[k]][i];
            if (v < lo[k]) lo[k] = v;
            if (v > hi[k]) hi[k] = v;
        }
        for (int c = 0; c < P_N; c++) w->mean[c] += col[c][i];
    }
    for (int c = 0; c < P_N; c++) w->mean[c] /= (double)(i1 - i0 + 1);
    w->speed = (hi[0] - lo[0]) / fabs(w->mean[P_SPEED]);
    w->roll = (hi[1] - lo[1]) / FCM_DEG;
    w->z = hi[2] - lo[2];
}

static int fcm_polar_steady(const fcm_polar_window *w)
{
    return w->speed < FCM_POLAR_SPEED_RANGE && w->roll < FCM_POLAR_ROLL_RANGE &&
           w->z < FCM_POLAR_Z_RANGE;
}

typedef struct {
    const fcm_polar_rule *rule;
    const double *col[P_N];
    int have_cols;
} fcm_polar_watch;

static int fcm_polar_columns(const fcm_series *s, const double **col)
{
    for (int c = 0; c < P_N; c++) {
        col[c] = fcm_series_column(s, fcm_polar_outputs[c]);
        if (col[c] == NULL) return -1;
    }
    return 0;
}

/* At every communication point: stop once the last window is steady. */
static int fcm_polar_at_point(void *user, const fcm_series *s, double *values, int *stop,
                              char *err, size_t errlen)
{
    fcm_polar_watch *w = user;
    (void)values;
    if (!w->have_cols) {
        if (fcm_polar_columns(s, w->col) != 0) {
            fcm_seterr(err, errlen, "the FMU lacks an output the polar reads (%s, ...)",
                       fcm_polar_outputs[0]);
            return -1;
        }
        w->have_cols = 1;
    }
    size_t last = s->n_rows - 1;
    if (last < w->rule->n_window || s->time[last] < w->rule->settle - 1e-9) return 0;
    fcm_polar_window win;
    fcm_polar_measure(w->col, last - w->rule->n_window, last, &win);
    *stop = fcm_polar_steady(&win);
    return 0;
}

/* A comma-separated list of finite numbers. */
static int fcm_polar_list(const char *name, const char *text, double *v, size_t *n, double lo,
                          double hi, char *err, size_t errlen)
{
    *n = 0;
    if (text == NULL) {
        fcm_seterr(err, errlen, "polar needs %s LIST (comma-separated, e.g. %s)", name,
                   strcmp(name, "--tws") == 0 ? "10.29,15.43" : "60,90,120,150");
        return -1;
    }
    const char *p = text;
    for (;;) {
        char item[64];
        const char *comma = strchr(p, ',');
        size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (len == 0 || len >= sizeof item) {
            fcm_seterr(err, errlen, "%s expects comma-separated numbers, got '%s'", name, text);
            return -1;
        }
        if (*n == FCM_POLAR_MAX) {
            fcm_seterr(err, errlen, "%s: at most %d values", name, FCM_POLAR_MAX);
            return -1;
        }
        memcpy(item, p, len);
        item[len] = '\0';
        double x = 0.0;
        if (fcm_number(item, name, &x, err, errlen) != 0) return -1;
        if (!(x >= lo && x <= hi)) {
            fcm_seterr(err, errlen, "%s values must be within %g to %g, got '%s'", name, lo, hi,
                       item);
            return -1;
        }
        v[(*n)++] = x;
        if (comma == NULL) break;
        p = comma + 1;
    }
    return 0;
}

int fcm_polar_prepare(fcm_context *ctx, char *err, size_t errlen)
{
    ctx->record = fcm_polar_outputs;
    static const char *const on[] = {"wing.controller", "rudder.autopilot"};
    for (size_t i = 0; i < sizeof on / sizeof on[0]; i++)
        if (fcm_assign_set(ctx->assign, ctx->fmu, on[i], "true", err, errlen) != 0) return -1;
    return fcm_set_number(ctx, "propulsion.mode", 3, err, errlen);
}

/* A point's set-up: the wind, the heading, the crew, the start. */
static int fcm_polar_point_settings(fcm_context *ctx, double tws, double twa_deg, int port,
                                    char *err, size_t errlen)
{
    const fcm_options *o = ctx->opt;
    double psi = fcm_assigned_real(ctx, "initial.heading");
    if (!isfinite(psi)) psi = 0.0;
    if (fcm_set_number(ctx, "wind.speed", tws, err, errlen) != 0) return -1;
    /* where the wind comes from, like psi: psi - TWA on starboard tack (wind
     * from starboard), psi + TWA on port tack; in (-pi, pi] */
    double from = remainder(psi + (port ? 1.0 : -1.0) * twa_deg * FCM_DEG,
                            6.283185307179586476925);
    if (fcm_set_number(ctx, "wind.direction", from, err, errlen) != 0) return -1;
    if (!fcm_user_sets(o, "autopilot.heading") &&
        fcm_set_number(ctx, "autopilot.heading", psi, err, errlen) != 0)
        return -1;
    if (!fcm_user_sets(o, "crew.side") &&
        fcm_set_number(ctx, "crew.side", port ? 1 : -1, err, errlen) != 0)
        return -1;
    if (o->speed == NULL) {
        double u = FCM_POLAR_START * tws;
        if (!fcm_user_sets(o, "initial.speed") &&
            fcm_set_number(ctx, "initial.speed", u, err, errlen) != 0)
            return -1;
        if (!fcm_user_sets(o, "autopilot.speed") &&
            fcm_set_number(ctx, "autopilot.speed", u, err, errlen) != 0)
            return -1;
    }
    return 0;
}

typedef struct {
    double tws, twa, t, cpu;
    int converged, failed;
    fcm_polar_window w;
    char reason[FCM_ERRLEN];
} fcm_polar_point;

static void fcm_polar_reason(const fcm_polar_point *p, const fcm_polar_window *before,
                             double stop, const fcm_polar_rule *rule, char *buf, size_t len)
{
    const fcm_polar_window *w = &p->w;
    if (p->converged) {
        snprintf(buf, len, "steady");
        return;
    }
    /* a window that repeats the one before it (the same means) but does not
     * meet the ranges: a limit cycle; otherwise still changing */
    int cycle = before != NULL &&
                fabs(w->mean[P_SPEED] - before->mean[P_SPEED]) <
                    FCM_POLAR_SPEED_RANGE * fabs(w->mean[P_SPEED]) &&
                fabs(w->mean[P_ROLL] - before->mean[P_ROLL]) / FCM_DEG < FCM_POLAR_ROLL_RANGE &&
                fabs(w->mean[P_Z] - before->mean[P_Z]) < FCM_POLAR_Z_RANGE;
    snprintf(buf, len,
             "time limit %g s, %s: over the last %g s speed range %.3g %% (limit %g), heel "
             "range %.3g deg (limit %g), ride height range %.3g m (limit %g)",
             stop, before == NULL ? "too short for a window" : cycle ? "a limit cycle" : "still changing",
             rule->window, 100.0 * w->speed, 100.0 * FCM_POLAR_SPEED_RANGE, w->roll,
             FCM_POLAR_ROLL_RANGE, w->z, FCM_POLAR_Z_RANGE);
}

static int fcm_polar_sail(fcm_context *ctx, const fcm_polar_rule *rule, fcm_polar_point *p,
                          char *err, size_t errlen)
{
    fcm_polar_watch watch;
    memset(&watch, 0, sizeof watch);
    watch.rule = rule;
    fcm_controller ctl = {NULL, 0, fcm_polar_at_point, &watch, NULL, NULL, 0.0, 0};
    fcm_run_config cfg = {0.0, ctx->stop, ctx->step, ctx->opt->log, ctx->assign, &ctl,
                          fcm_polar_outputs, ctx->interrupt};
    fcm_series s;
    char why[FCM_ERRLEN - 16];
    for (int c = 0; c < P_N; c++) p->w.mean[c] = NAN;
    p->w.speed = p->w.roll = p->w.z = NAN;
    p->t = p->cpu = NAN;
    if (fcm_run(ctx->fmu, &cfg, &s, why, sizeof why) != 0) {
        /* a point the FMU does not finish is a point that did not converge */
        p->failed = 1;
        snprintf(p->reason, sizeof p->reason, "failed: %s", why);
        return 0;
    }
    const double *col[P_N];
    if (fcm_polar_columns(&s, col) != 0) {
        fcm_seterr(err, errlen, "the FMU '%s' lacks an output the polar reads (speed, "
                   "attitude.roll, drift, ..., wind.apparentAngle)", ctx->fmu->path);
        fcm_series_free(&s);
        return -1;
    }
    size_t last = s.n_rows - 1;
    p->t = s.time[last];
    p->cpu = s.cpu_time;
    const double *rhs = fcm_series_column(&s, "solver.rhsCount");
    ctx->rhs_count = rhs != NULL ? rhs[last] : NAN;
    fcm_polar_window before;
    int have_before = 0;
    if (last >= rule->n_window) {
        fcm_polar_measure(col, last - rule->n_window, last, &p->w);
        p->converged = p->t >= rule->settle - 1e-9 && fcm_polar_steady(&p->w);
        if (last >= 2 * rule->n_window) {
            fcm_polar_measure(col, last - 2 * rule->n_window, last - rule->n_window, &before);
            have_before = 1;
        }
    }
    fcm_polar_reason(p, have_before ? &before : NULL, ctx->stop, rule, p->reason,
                     sizeof p->reason);
    fcm_series_free(&s);
    return 0;
}

/* The columns of a point, as JSON keys, table units and --out CSV header. */
typedef struct {
    const char *key, *unit;
    int integer;
} fcm_polar_key;

static const fcm_polar_key fcm_polar_keys[] = {
    {"tws", "m/s", 0}, {"twa", "deg", 0}, {"speed", "m/s", 0}, {"vmg", "m/s", 0},
    {"roll", "deg", 0}, {"leeway", "deg", 0}, {"pitch", "deg", 0}, {"rideHeight", "m", 0},
    {"wettedSurface_ratio", "", 0}, {"foiling", "", FCM_BOOLEAN_VALUE},
    {"rudder", "deg", 0}, {"rake", "deg", 0}, {"wing", "deg", 0},
    {"apparentWindSpeed", "m/s", 0}, {"apparentWindAngle", "deg", 0},
    {"speed_range", "%", 0}, {"roll_range", "deg", 0}, {"rideHeight_range", "m", 0},
    {"time", "s", 0}, {"cpu_time", "s", 0}, {"converged", "", FCM_BOOLEAN_VALUE},
};
#define FCM_POLAR_NKEYS (sizeof fcm_polar_keys / sizeof fcm_polar_keys[0])

static void fcm_polar_values(const fcm_polar_point *p, double *v)
{
    const double *m = p->w.mean;
    const double r2d = 1.0 / FCM_DEG;
    double vals[FCM_POLAR_NKEYS] = {
        p->tws, p->twa, m[P_SPEED], m[P_SPEED] * cos(p->twa * FCM_DEG),
        m[P_ROLL] * r2d, m[P_DRIFT] * r2d, m[P_PITCH] * r2d, m[P_Z],
        m[P_WET], m[P_WET] < FCM_POLAR_FOILING ? 1.0 : 0.0,
        m[P_RUDDER] * r2d, m[P_RAKE] * r2d, m[P_WING] * r2d,
        m[P_AWS], m[P_AWA] * r2d,
        100.0 * p->w.speed, p->w.roll, p->w.z,
        p->t, p->cpu, p->converged ? 1.0 : 0.0,
    };
    memcpy(v, vals, sizeof vals);
}

static int fcm_polar_csv(const char *path, const fcm_polar_point *pts, size_t n, int port,
                         char *err, size_t errlen)
{
    /* under a temporary name, renamed when complete (outfile.h) */
    fcm_outfile o;
    if (fcm_outfile_open(&o, path, err, errlen) != 0) return -1;
    FILE *f = o.f;
    for (size_t k = 0; k < FCM_POLAR_NKEYS; k++) fprintf(f, "%s,", fcm_polar_keys[k].key);
    fputs("tack,reason\n", f); /* the keys of --json, in its order */
    for (size_t i = 0; i < n; i++) {
        double v[FCM_POLAR_NKEYS];
        fcm_polar_values(&pts[i], v);
        for (size_t k = 0; k < FCM_POLAR_NKEYS; k++) {
            if (fcm_polar_keys[k].integer == FCM_BOOLEAN_VALUE)
                fputs(v[k] != 0.0 ? "true," : "false,", f);
            else if (!isfinite(v[k]))
                fputs("nan,", f);
            else
                fprintf(f, "%.17g,", v[k]);
        }
        fputs(port ? "port," : "starboard,", f);
        /* the reason quoted, its quotes doubled (RFC 4180) */
        fputc('"', f);
        for (const char *c = pts[i].reason; *c != '\0'; c++) {
            if (*c == '"') fputc('"', f);
            fputc(*c, f);
        }
        fputs("\"\n", f);
        if (fcm_outfile_failed(&o)) break;
    }
    return fcm_outfile_commit(&o, err, errlen);
}

int fcm_polar_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen)
{
    const fcm_options *o = ctx->opt;
    double tws[FCM_POLAR_MAX], twa[FCM_POLAR_MAX];
    size_t n_tws = 0, n_twa = 0;
    if (fcm_polar_list("--tws", fcm_extra_value(o, "--tws"), tws, &n_tws, 0.0, 60.0, err,
                       errlen) != 0 ||
        fcm_polar_list("--twa", fcm_extra_value(o, "--twa"), twa, &n_twa, 0.0, 180.0, err,
                       errlen) != 0)
        return -1;
    const char *tack = fcm_extra_value(o, "--tack");
    if (tack != NULL && strcmp(tack, "starboard") != 0 && strcmp(tack, "port") != 0) {
        fcm_seterr(err, errlen, "--tack expects starboard or port, got '%s'", tack);
        return -1;
    }
    int port = tack != NULL && strcmp(tack, "port") == 0;
    fcm_polar_rule rule = {FCM_POLAR_WINDOW, 0, 0.0};
    if (fcm_checked_option(o, "--window", &rule.window, fcm_positive, "must be positive", err,
                           errlen) != 0)
        return -1;
    rule.n_window = (size_t)llround(rule.window / ctx->step);
    if (rule.n_window < 2) {
        fcm_seterr(err, errlen, "--window %g s must span at least 2 communication steps of %g s",
                   rule.window, ctx->step);
        return -1;
    }
    rule.settle = FCM_POLAR_SETTLE_WINDOWS * rule.window;
    /* the ride-height and pitch controllers when the yacht has foils */
    double foils = fcm_assigned_real(ctx, "foils");
    if (isfinite(foils) && foils != 0.0) {
        static const char *const on[] = {"foil.controller", "tfoil.controller"};
        for (size_t i = 0; i < 2; i++)
            if (!fcm_user_sets(o, on[i]) &&
                fcm_assign_set(ctx->assign, ctx->fmu, on[i], "true", err, errlen) != 0)
                return -1;
    }

    size_t n = n_tws * n_twa;
    fcm_polar_point *pts = calloc(n, sizeof *pts);
    if (pts == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        return -1;
    }
    rep->list = "points";
    double sim = 0.0, cpu = 0.0;
    for (size_t i = 0; i < n_tws; i++)
        for (size_t j = 0; j < n_twa; j++) {
            fcm_polar_point *p = &pts[i * n_twa + j];
            p->tws = tws[i];
            p->twa = twa[j];
            if (fcm_polar_point_settings(ctx, tws[i], twa[j], port, err, errlen) != 0 ||
                fcm_polar_sail(ctx, &rule, p, err, errlen) != 0)
                goto fail;
            if (isfinite(p->t)) sim += p->t;
            if (isfinite(p->cpu)) cpu += p->cpu;
            char group[64];
            snprintf(group, sizeof group, "%g/%g", tws[i], twa[j]);
            const char *g = fcm_report_own(rep, group);
            if (g == NULL) {
                fcm_seterr(err, errlen, "out of memory");
                goto fail;
            }
            double v[FCM_POLAR_NKEYS];
            fcm_polar_values(p, v);
            for (size_t k = 0; k < FCM_POLAR_NKEYS; k++)
                FCM_ADD(rep, g, fcm_polar_keys[k].key, fcm_polar_keys[k].unit, v[k],
                        fcm_polar_keys[k].integer);
            if (fcm_report_add_text(rep, g, "tack", port ? "port" : "starboard") != 0 ||
                fcm_report_add_text(rep, g, "reason", p->reason) != 0) {
                fcm_seterr(err, errlen, "out of memory");
                goto fail;
            }
        }
    ctx->sim_time = sim;
    ctx->cpu_time = cpu;
    if (o->out != NULL && fcm_polar_csv(o->out, pts, n, port, err, errlen) != 0) goto fail;
    free(pts);
    return 0;
fail:
    free(pts);
    return -1;
}
