/* foilcat: the `run` scenario: inputs from a CSV file (inputs.h for the file and
 * the interpolation). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "metrics.h"
#include "scenario.h"

int fcm_run_prepare(fcm_context *ctx, char *err, size_t errlen)
{
    const char *path = fcm_extra_value(ctx->opt, "--inputs");
    if (path == NULL) {
        fcm_seterr(err, errlen, "run needs --inputs FILE.csv (a header time,NAME,... of FMU "
                   "inputs, then rows)");
        return -1;
    }
    fcm_inputs *in = ctx->inputs;
    if (fcm_inputs_read(path, in, err, errlen) != 0) return -1;
    for (size_t c = 0; c < in->n_cols; c++) {
        const char *name = in->names[c];
        const fcm_variable *v = fcm_find(ctx->fmu, name);
        if (v == NULL) {
            char hint[512];
            fcm_suggest(ctx->fmu, name, hint, sizeof hint);
            fcm_seterr(err, errlen,
                       "%s:%zu: column %zu (%s): unknown variable (not in "
                       "modelDescription.xml of '%s')%s",
                       path, in->header_line, c + 2, name, ctx->fmu->path, hint);
            return -1;
        }
        int tunable = v->causality == FCM_CAUSALITY_PARAMETER &&
                      v->variability == FCM_VARIABILITY_TUNABLE;
        if (v->causality != FCM_CAUSALITY_INPUT && !tunable) {
            if (v->causality == FCM_CAUSALITY_PARAMETER)
                fcm_seterr(err, errlen,
                           "%s:%zu: column %zu (%s): a fixed parameter, not an input (set it "
                           "once with --set %s=VALUE)",
                           path, in->header_line, c + 2, name, name);
            else
                fcm_seterr(err, errlen, "%s:%zu: column %zu (%s): causality %s, not an input", path,
                           in->header_line, c + 2, name, fcm_causality_name(v->causality));
            return -1;
        }
        if (v->type != FCM_REAL) {
            fcm_seterr(err, errlen, "%s:%zu: column %zu (%s): an input of type %s, the "
                       "CSV gives Real signals", path, in->header_line, c + 2, name, fcm_type_name(v->type));
            return -1;
        }
        for (size_t r = 0; r < in->n_rows; r++) {
            double x = in->values[r * in->n_cols + c];
            if ((v->has_min && x < v->min) || (v->has_max && x > v->max)) {
                fcm_seterr(err, errlen,
                           "%s:%zu: column %zu (%s): %.17g is outside the variable's range "
                           "[%.17g, %.17g] (%s)",
                           path, in->line[r], c + 2, name, x, v->has_min ? v->min : -INFINITY,
                           v->has_max ? v->max : INFINITY, v->unit ? v->unit : "no unit");
                return -1;
            }
        }
    }
    if (ctx->opt->stop_time == NULL) {
        ctx->stop = in->time[in->n_rows - 1];
        if (!(ctx->stop > 0.0)) {
            fcm_seterr(err, errlen, "%s:%zu: the last row is at time %g, the run starts at 0: "
                       "give --stop-time", path, in->line[in->n_rows - 1], ctx->stop);
            return -1;
        }
    }
    return 0;
}

typedef struct {
    const fcm_inputs *in;
    double tol;
} fcm_run_inputs_state;

static int fcm_run_at_point(void *user, const fcm_series *s, double *values, int *stop,
                            char *err, size_t errlen)
{
    const fcm_run_inputs_state *st = user;
    (void)stop;
    (void)err;
    (void)errlen;
    fcm_inputs_at(st->in, s->time[s->n_rows - 1], st->tol, values);
    return 0;
}

int fcm_run_run(fcm_context *ctx, fcm_report *rep, char *err, size_t errlen)
{
    const fcm_inputs *in = ctx->inputs;
    double tol = 1e-6 * ctx->step;
    double *v0 = malloc(in->n_cols * sizeof *v0);
    double *psi_r = NULL;
    if (v0 == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        return -1;
    }
    /* the values at the start are also the start values, before the
     * initialisation, as an importer sets inputs there */
    fcm_inputs_at(in, 0.0, tol, v0);
    for (size_t c = 0; c < in->n_cols; c++) {
        if (fcm_user_sets(ctx->opt, in->names[c])) {
            fcm_seterr(err, errlen, "%s is both a column of %s and --set: give it in one place",
                       in->names[c], in->path);
            free(v0);
            return -1;
        }
        if (fcm_set_number(ctx, in->names[c], v0[c], err, errlen) != 0) {
            free(v0);
            return -1;
        }
    }
    free(v0);
    fcm_run_inputs_state st = {in, tol};
    fcm_controller ctl = {(const char *const *)in->names, in->n_cols, fcm_run_at_point, &st, NULL, NULL, 0.0, 0};
    fcm_series s;
    if (fcm_run_default(ctx, &ctl, &s, err, errlen) != 0) return -1;
    size_t n = s.n_rows;
    const double *t = s.time;
    double duration = t[n - 1] - t[0];
    /* what any co-simulation FMU has: the inputs, the rows, the end, the cost */
    FCM_ADD(rep, NULL, "inputs", "", (double)in->n_cols, 1);
    FCM_ADD(rep, NULL, "rows", "", (double)in->n_rows, 1);
    FCM_ADD(rep, NULL, "outputs", "", (double)s.n_cols, 1);
    FCM_ADD(rep, NULL, "time_final", "s", t[n - 1], 0);
    /* and when the FMU is the yacht's, its motion */
    const double *x = fcm_series_column(&s, "position.x");
    const double *y = fcm_series_column(&s, "position.y");
    const double *z = fcm_series_column(&s, "position.z");
    const double *roll = fcm_series_column(&s, "attitude.roll");
    const double *pitch = fcm_series_column(&s, "attitude.pitch");
    const double *yaw = fcm_series_column(&s, "attitude.yaw");
    const double *speed = fcm_series_column(&s, "speed");
    const double *rudder = fcm_series_column(&s, "rudder.angle");
    if (!(x && y && z && roll && pitch && yaw && speed && rudder)) goto cost;
    psi_r = malloc(n * sizeof *psi_r);
    if (psi_r == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        goto fail;
    }
    fcm_relative_heading_deg(yaw, n, 0, psi_r);
    double roll_max = 0.0, pitch_max = 0.0, rudder_max = 0.0, z_min = z[0], z_max = z[0];
    for (size_t i = 0; i < n; i++) {
        if (fabs(roll[i]) > roll_max) roll_max = fabs(roll[i]);
        if (fabs(pitch[i]) > pitch_max) pitch_max = fabs(pitch[i]);
        if (fabs(rudder[i]) > rudder_max) rudder_max = fabs(rudder[i]);
        if (z[i] < z_min) z_min = z[i];
        if (z[i] > z_max) z_max = z[i];
    }
    FCM_ADD(rep, NULL, "x_final", "m", x[n - 1], 0);
    FCM_ADD(rep, NULL, "y_final", "m", y[n - 1], 0);
    FCM_ADD(rep, NULL, "heave_final", "m", z[n - 1], 0);
    FCM_ADD(rep, NULL, "heading_final", "deg (attitude.yaw)", yaw[n - 1] / FCM_DEG, 0);
    FCM_ADD(rep, NULL, "heading_change", "deg (unwrapped, from t = 0)", psi_r[n - 1], 0);
    FCM_ADD(rep, NULL, "speed_final", "m/s", speed[n - 1], 0);
    FCM_ADD(rep, NULL, "speed_mean", "m/s", fcm_mean(t, speed, n), 0);
    FCM_ADD(rep, NULL, "distance", "m (sailed, integral of speed)",
            fcm_mean(t, speed, n) * duration, 0);
    FCM_ADD(rep, NULL, "roll_max", "deg (max |roll|)", roll_max / FCM_DEG, 0);
    FCM_ADD(rep, NULL, "pitch_max", "deg (max |pitch|)", pitch_max / FCM_DEG, 0);
    FCM_ADD(rep, NULL, "heave_min", "m", z_min, 0);
    FCM_ADD(rep, NULL, "heave_max", "m", z_max, 0);
    FCM_ADD(rep, NULL, "rudder_max", "deg (max |rudder.angle|)", rudder_max / FCM_DEG, 0);
    FCM_ADD(rep, NULL, "rudder_final", "deg (rudder.angle)", rudder[n - 1] / FCM_DEG, 0);
cost:
    FCM_ADD(rep, NULL, "wall_time", "s", s.wall_time, 0);
    FCM_ADD(rep, NULL, "real_time_factor", "", duration / s.wall_time, 0);
    free(psi_r);
    fcm_series_free(&s);
    return 0;
fail:
    free(psi_r);
    fcm_series_free(&s);
    return -1;
}

