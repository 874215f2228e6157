/* foilcat: one co-simulation run (see sim.h). */
#include "fmi_os.h"
#include "numbers.h" /* fc_ReadNumber */
#include "outfile.h"
#include "sim.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>


/* ------------------------------------------------------------------------ */
/* assignments */

/* 0, or -1 for text that is not a value of v's type; for a Real, *why
 * says what the text is instead (numbers.h) */
static int fcm_parse_value(const fcm_variable *v, const char *text, double *real, int *integer,
                           fc_NumberStatus *why)
{
    char *end = NULL;
    switch (v->type) {
    case FCM_REAL: { /* decimal notation and finite, as the files' numbers */
        fc_NumberFormat number;
        fc_NumberFormatCurrent(&number);
        *why = fc_ReadNumber(&number, text, strlen(text), real);
        return *why == FC_NUMBER_OK ? 0 : -1;
    }
    case FCM_INTEGER: {
        errno = 0;
        long l = strtol(text, &end, 10);
        if (end == text || *end != '\0' || errno == ERANGE || l < INT_MIN || l > INT_MAX)
            return -1;
        *integer = (int)l;
        return 0;
    }
    case FCM_BOOLEAN:
        if (strcmp(text, "true") == 0 || strcmp(text, "1") == 0) *integer = 1;
        else if (strcmp(text, "false") == 0 || strcmp(text, "0") == 0) *integer = 0;
        else return -1;
        return 0;
    case FCM_STRING: return 0;
    }
    return -1;
}

int fcm_assign_set(fcm_assignments *a, const fcm_fmu *fmu, const char *name,
                   const char *value, char *err, size_t errlen)
{
    const fcm_variable *v = fcm_find(fmu, name);
    if (v == NULL) {
        char hint[512];
        fcm_suggest(fmu, name, hint, sizeof hint);
        fcm_seterr(err, errlen, "unknown variable '%s' (not in modelDescription.xml of '%s')%s",
                   name, fmu->path, hint);
        return -1;
    }
    double real = 0.0;
    int integer = 0;
    fc_NumberStatus why = FC_NUMBER_OK;
    if (fcm_parse_value(v, value, &real, &integer, &why) != 0) {
        fcm_seterr(err, errlen, "value '%s' for variable '%s' is not a valid %s%s%s%s", value, name,
                   fcm_type_name(v->type), v->type == FCM_BOOLEAN ? " (true, false, 1 or 0)" : "",
                   v->type == FCM_REAL ? ": it " : "", v->type == FCM_REAL ? fc_NumberProblem(why) : "");
        return -1;
    }
    char *text = strdup(value);
    if (text == NULL) {
        fcm_seterr(err, errlen, "out of memory setting '%s'", name);
        return -1;
    }
    fcm_assign *slot = NULL;
    for (size_t i = 0; i < a->n; i++)
        if (a->items[i].var == v) slot = &a->items[i];
    if (slot == NULL) {
        if (a->n == a->cap) {
            size_t cap = a->cap ? 2 * a->cap : 16;
            fcm_assign *items = realloc(a->items, cap * sizeof *items);
            if (items == NULL) {
                free(text);
                fcm_seterr(err, errlen, "out of memory setting '%s'", name);
                return -1;
            }
            a->items = items;
            a->cap = cap;
        }
        slot = &a->items[a->n++];
    } else {
        free(slot->text);
    }
    slot->var = v;
    slot->text = text;
    slot->real = real;
    slot->integer = integer;
    return 0;
}

int fcm_assign_parse(fcm_assignments *a, const fcm_fmu *fmu, const char *spec, char *err,
                     size_t errlen)
{
    const char *eq = strchr(spec, '=');
    if (eq == NULL || eq == spec) {
        fcm_seterr(err, errlen, "--set expects NAME=VALUE, got '%s'", spec);
        return -1;
    }
    size_t n = (size_t)(eq - spec);
    char *name = malloc(n + 1);
    if (name == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        return -1;
    }
    memcpy(name, spec, n);
    name[n] = '\0';
    int rc = fcm_assign_set(a, fmu, name, eq + 1, err, errlen);
    free(name);
    return rc;
}

const char *fcm_assign_get(const fcm_assignments *a, const char *name)
{
    for (size_t i = 0; i < a->n; i++)
        if (strcmp(a->items[i].var->name, name) == 0) return a->items[i].text;
    return NULL;
}

void fcm_assign_free(fcm_assignments *a)
{
    for (size_t i = a->n; i-- > 0;) free(a->items[i].text);
    free(a->items);
    a->items = NULL;
    a->n = a->cap = 0;
}

/* ------------------------------------------------------------------------ */
/* logger */

typedef struct {
    int debug;
    char last[768]; /* last message with status >= fmi2Warning, on one line */
} fcm_log_env;

static void fcm_logger(fmi2ComponentEnvironment env, fmi2String instanceName,
                       fmi2Status status, fmi2String category, fmi2String message, ...)
{
    fcm_log_env *e = env;
    (void)instanceName;
    char buf[4096];
    if (message == NULL) {
        buf[0] = '\0';
    } else {
        va_list ap;
        va_start(ap, message);
        (void)vsnprintf(buf, sizeof buf, message, ap);
        va_end(ap);
    }
    for (char *p = buf; *p != '\0'; p++) /* one line per message on stderr */
        if (*p == '\n' || *p == '\r') *p = ' ';
    if (e == NULL || e->debug || status >= fmi2Warning)
        fprintf(stderr, "[%s] %s\n", category ? category : "(no category)", buf);
    if (e != NULL && status >= fmi2Warning) {
        size_t n = strlen(buf);
        if (n >= sizeof e->last) n = sizeof e->last - 1;
        memcpy(e->last, buf, n);
        e->last[n] = '\0';
    }
}

/* ------------------------------------------------------------------------ */
/* run */

void fcm_series_free(fcm_series *s)
{
    free(s->data);
    free(s->time);
    free(s->cols);
    memset(s, 0, sizeof *s);
}

const double *fcm_series_column(const fcm_series *s, const char *name)
{
    for (size_t c = 0; c < s->n_cols; c++)
        if (strcmp(s->cols[c]->name, name) == 0) return s->data + c * s->cap_rows;
    return NULL;
}

static double fcm_now(void)
{
#ifdef _WIN32
    /* msvcrt's clock() is the wall time since the process started */
    return (double)clock() / CLOCKS_PER_SEC;
#else
    struct timespec ts;
    if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0) return NAN;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
#endif
}

/* v is recorded: an output (not a String) that cfg->record names, if any */
static int fcm_recorded(const fcm_run_config *cfg, const fcm_variable *v)
{
    if (v->causality != FCM_CAUSALITY_OUTPUT || v->type == FCM_STRING) return 0;
    if (cfg->record == NULL) return 1;
    for (size_t i = 0; cfg->record[i] != NULL; i++)
        if (strcmp(cfg->record[i], v->name) == 0) return 1;
    return 0;
}

/* Output value references grouped by type, with the column each goes to. */
typedef struct {
    fmi2ValueReference *vr;
    size_t *col;
    size_t n;
} fcm_vr_group;

typedef struct {
    const fcm_fmu *fmu;
    fmi2Component c;
    fcm_vr_group real, integer, boolean;
    double *rbuf;
    fmi2Integer *ibuf;
    fmi2Boolean *bbuf;
} fcm_recorder;

static int fcm_record(fcm_recorder *r, fcm_series *s, double t, char *err, size_t errlen,
                      const fcm_log_env *log)
{
    size_t row = s->n_rows;
    const fcm_fmi2 *f = &r->fmu->fmi;
    fmi2Status st;
    if (r->real.n > 0) {
        st = f->GetReal(r->c, r->real.vr, r->real.n, r->rbuf);
        if (st > fmi2Warning) {
            fcm_seterr(err, errlen, "fmi2GetReal of the %zu Real outputs returned %s at t=%.9g%s%s",
                       r->real.n, fcm_status_name(st), t, log->last[0] ? ": " : "", log->last);
            return -1;
        }
        for (size_t k = 0; k < r->real.n; k++) s->data[r->real.col[k] * s->cap_rows + row] = r->rbuf[k];
    }
    if (r->integer.n > 0) {
        st = f->GetInteger(r->c, r->integer.vr, r->integer.n, r->ibuf);
        if (st > fmi2Warning) {
            fcm_seterr(err, errlen,
                       "fmi2GetInteger of the %zu Integer outputs returned %s at t=%.9g%s%s",
                       r->integer.n, fcm_status_name(st), t, log->last[0] ? ": " : "", log->last);
            return -1;
        }
        for (size_t k = 0; k < r->integer.n; k++)
            s->data[r->integer.col[k] * s->cap_rows + row] = (double)r->ibuf[k];
    }
    if (r->boolean.n > 0) {
        st = f->GetBoolean(r->c, r->boolean.vr, r->boolean.n, r->bbuf);
        if (st > fmi2Warning) {
            fcm_seterr(err, errlen,
                       "fmi2GetBoolean of the %zu Boolean outputs returned %s at t=%.9g%s%s",
                       r->boolean.n, fcm_status_name(st), t, log->last[0] ? ": " : "", log->last);
            return -1;
        }
        for (size_t k = 0; k < r->boolean.n; k++)
            s->data[r->boolean.col[k] * s->cap_rows + row] = r->bbuf[k] ? 1.0 : 0.0;
    }
    s->time[row] = t;
    s->n_rows = row + 1;
    return 0;
}

static int fcm_apply(const fcm_fmu *fmu, fmi2Component c, const fcm_assign *a, double t,
                     const fcm_log_env *log, char *err, size_t errlen)
{
    const fcm_fmi2 *f = &fmu->fmi;
    fmi2ValueReference vr = a->var->vr;
    fmi2Status st = fmi2Error;
    const char *fn = "";
    switch (a->var->type) {
    case FCM_REAL:
        fn = "fmi2SetReal";
        st = f->SetReal(c, &vr, 1, &a->real);
        break;
    case FCM_INTEGER:
        fn = "fmi2SetInteger";
        st = f->SetInteger(c, &vr, 1, &a->integer);
        break;
    case FCM_BOOLEAN: {
        fn = "fmi2SetBoolean";
        fmi2Boolean b = a->integer ? fmi2True : fmi2False;
        st = f->SetBoolean(c, &vr, 1, &b);
        break;
    }
    case FCM_STRING: {
        fn = "fmi2SetString";
        fmi2String s = a->text;
        st = f->SetString(c, &vr, 1, &s);
        break;
    }
    }
    if (st > fmi2Warning) {
        fcm_seterr(err, errlen, "%s of '%s' = %s returned %s at t=%.9g (before initialisation)%s%s",
                   fn, a->var->name, a->text, fcm_status_name(st), t, log->last[0] ? ": " : "",
                   log->last);
        return -1;
    }
    return 0;
}

static int fcm_group_alloc(fcm_vr_group *g, size_t n)
{
    g->n = 0;
    g->vr = malloc((n ? n : 1) * sizeof *g->vr);
    g->col = malloc((n ? n : 1) * sizeof *g->col);
    return (g->vr == NULL || g->col == NULL) ? -1 : 0;
}

static void fcm_group_free(fcm_vr_group *g)
{
    free(g->col);
    free(g->vr);
}

/* fmi2DoStep from t to t1; 0, or -1 with the reason (and the FMU's last
 * successful time when it discarded the step) */
static int fcm_step(const fcm_fmi2 *f, fmi2Component c, double t, double t1, const fcm_log_env *log,
                    char *err, size_t errlen)
{
    fmi2Status st = f->DoStep(c, t, t1 - t, fmi2True);
    if (st <= fmi2Warning) return 0;
    fmi2Real last = NAN;
    if (st == fmi2Discard && f->GetRealStatus(c, fmi2LastSuccessfulTime, &last) <= fmi2Warning)
        fcm_seterr(err, errlen,
                   "fmi2DoStep returned %s at t=%.9g (h=%.9g; last successful time %.9g)%s%s",
                   fcm_status_name(st), t, t1 - t, last, log->last[0] ? ": " : "", log->last);
    else
        fcm_seterr(err, errlen, "fmi2DoStep returned %s at t=%.9g (h=%.9g)%s%s",
                   fcm_status_name(st), t, t1 - t, log->last[0] ? ": " : "", log->last);
    return -1;
}

/* The watched step again from its FMU state, from t to t1: its row replaces
 * the series' last one. 0, or -1 with the reason. */
static int fcm_retry(fcm_recorder *rec, fcm_series *s, fmi2FMUstate snap, double t, double t1,
                     const fcm_log_env *log, char *err, size_t errlen)
{
    const fcm_fmi2 *f = &rec->fmu->fmi;
    fmi2Status st = f->SetFMUstate(rec->c, snap);
    if (st > fmi2Warning) {
        fcm_seterr(err, errlen, "fmi2SetFMUstate returned %s at t=%.9g%s%s", fcm_status_name(st), t,
                   log->last[0] ? ": " : "", log->last);
        return -1;
    }
    if (fcm_step(f, rec->c, t, t1, log, err, errlen) != 0) return -1;
    s->n_rows--;
    return fcm_record(rec, s, t1, err, errlen, log);
}

int fcm_run(const fcm_fmu *fmu, const fcm_run_config *cfg, fcm_series *out, char *err,
            size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (!(isfinite(cfg->start) && isfinite(cfg->stop) && cfg->stop > cfg->start)) {
        fcm_seterr(err, errlen, "stop time %g must be finite and after start time %g",
                   cfg->stop, cfg->start);
        return -1;
    }
    if (!(isfinite(cfg->step) && cfg->step > 0.0)) {
        fcm_seterr(err, errlen, "communication step %g must be finite and positive", cfg->step);
        return -1;
    }
    double steps_d = ceil((cfg->stop - cfg->start) / cfg->step - 1e-9);
    if (steps_d < 1.0) steps_d = 1.0;
    const double max_steps = 1e8;
    if (steps_d > max_steps) {
        fcm_seterr(err, errlen,
                   "too many communication steps: %.6g steps of %g s from t = %g to %g s, over the limit of %g "
                   "(a longer step or an earlier stop time)",
                   steps_d, cfg->step, cfg->start, cfg->stop, max_steps);
        return -1;
    }
    size_t nsteps = (size_t)steps_d;
    const fcm_fmi2 *f = &fmu->fmi;

    int rc = -1;
    fcm_series s;
    memset(&s, 0, sizeof s);
    fcm_recorder rec;
    memset(&rec, 0, sizeof rec);
    fmi2ValueReference *ctl_vr = NULL;
    double *ctl_values = NULL;
    rec.fmu = fmu;
    fcm_log_env log;
    memset(&log, 0, sizeof log);
    log.debug = cfg->debug_log;

    size_t n_out = 0;
    for (size_t i = 0; i < fmu->n_variables; i++)
        if (fcm_recorded(cfg, &fmu->variables[i])) n_out++;
    s.cap_rows = nsteps + 1 + (cfg->control != NULL ? cfg->control->max_events : 0);
    s.cols = malloc((n_out ? n_out : 1) * sizeof *s.cols);
    s.time = malloc(s.cap_rows * sizeof *s.time);
    s.data = malloc((n_out ? n_out : 1) * s.cap_rows * sizeof *s.data);
    if (s.cols == NULL || s.time == NULL || s.data == NULL || fcm_group_alloc(&rec.real, n_out) ||
        fcm_group_alloc(&rec.integer, n_out) || fcm_group_alloc(&rec.boolean, n_out)) {
        fcm_seterr(err, errlen, "out of memory for %zu outputs x %zu rows", n_out, s.cap_rows);
        goto free_buffers;
    }
    for (size_t i = 0; i < fmu->n_variables; i++) {
        const fcm_variable *v = &fmu->variables[i];
        if (!fcm_recorded(cfg, v)) continue;
        fcm_vr_group *g = v->type == FCM_REAL ? &rec.real
                          : v->type == FCM_INTEGER ? &rec.integer : &rec.boolean;
        g->vr[g->n] = v->vr;
        g->col[g->n] = s.n_cols;
        g->n++;
        s.cols[s.n_cols++] = v;
    }
    rec.rbuf = malloc((rec.real.n ? rec.real.n : 1) * sizeof *rec.rbuf);
    rec.ibuf = malloc((rec.integer.n ? rec.integer.n : 1) * sizeof *rec.ibuf);
    rec.bbuf = malloc((rec.boolean.n ? rec.boolean.n : 1) * sizeof *rec.bbuf);
    if (rec.rbuf == NULL || rec.ibuf == NULL || rec.bbuf == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        goto free_buffers;
    }

    const fcm_controller *ctl = cfg->control;
    if (ctl != NULL) {
        ctl_vr = malloc((ctl->n_inputs ? ctl->n_inputs : 1) * sizeof *ctl_vr);
        ctl_values = malloc((ctl->n_inputs ? ctl->n_inputs : 1) * sizeof *ctl_values);
        if (ctl_vr == NULL || ctl_values == NULL) {
            fcm_seterr(err, errlen, "out of memory");
            goto free_buffers;
        }
        for (size_t j = 0; j < ctl->n_inputs; j++) {
            const fcm_variable *v = fcm_find(fmu, ctl->inputs[j]);
            int settable = v != NULL && (v->causality == FCM_CAUSALITY_INPUT ||
                                         (v->causality == FCM_CAUSALITY_PARAMETER &&
                                          v->variability == FCM_VARIABILITY_TUNABLE));
            if (!settable || v->type != FCM_REAL) {
                fcm_seterr(err, errlen, "the FMU has no Real input or tunable parameter '%s'",
                           ctl->inputs[j]);
                goto free_buffers;
            }
            ctl_vr[j] = v->vr;
        }
    }

    const fmi2CallbackFunctions callbacks = {fcm_logger, calloc, free, NULL, &log};
    fmi2Component c = f->Instantiate("foilcat", fmi2CoSimulation, fmu->guid, fmu->resource_uri,
                                     &callbacks, fmi2False,
                                     cfg->debug_log ? fmi2True : fmi2False);
    if (c == NULL) {
        fcm_seterr(err, errlen, "fmi2Instantiate of '%s' failed%s%s", fmu->path,
                   log.last[0] ? ": " : "", log.last);
        goto free_buffers;
    }
    rec.c = c;
    fmi2Status st;
    fmi2FMUstate snap = NULL; /* the state before a watched step */
#define FCM_CHECK(call, fname, t)                                                          \
    do {                                                                                   \
        st = (call);                                                                       \
        if (st > fmi2Warning) {                                                            \
            fcm_seterr(err, errlen, "%s returned %s at t=%.9g%s%s", fname,                 \
                       fcm_status_name(st), (double)(t), log.last[0] ? ": " : "", log.last); \
            goto free_instance;                                                            \
        }                                                                                  \
    } while (0)

    if (cfg->debug_log) {
        FCM_CHECK(f->SetDebugLogging(c, fmi2True, 0, NULL), "fmi2SetDebugLogging", cfg->start);
    }
    FCM_CHECK(f->SetupExperiment(c, fmi2False, 0.0, cfg->start, fmi2True, cfg->stop),
              "fmi2SetupExperiment", cfg->start);
    if (cfg->assign != NULL)
        for (size_t i = 0; i < cfg->assign->n; i++)
            if (fcm_apply(fmu, c, &cfg->assign->items[i], cfg->start, &log, err, errlen) != 0)
                goto free_instance;
    double wall0 = fcm_now(), cpu0 = fcm_os_cpu_seconds();
    FCM_CHECK(f->EnterInitializationMode(c), "fmi2EnterInitializationMode", cfg->start);
    FCM_CHECK(f->ExitInitializationMode(c), "fmi2ExitInitializationMode", cfg->start);
    if (fcm_record(&rec, &s, cfg->start, err, errlen, &log) != 0) goto free_instance;
    double t_end = cfg->stop;
    const int locate = ctl != NULL && ctl->watch != NULL && ctl->event != NULL &&
                       ctl->max_events > 0 && fmu->can_get_set_state && fmu->can_variable_step;
    size_t events = 0;
    double tk = cfg->start;
    for (size_t k = 0; k < nsteps;) {
        double tk1 = (k + 1 == nsteps) ? cfg->stop : cfg->start + (double)(k + 1) * cfg->step;
        if (cfg->interrupt != NULL && *cfg->interrupt != 0) {
            fcm_seterr(err, errlen, "interrupted at t=%.9g of %.9g s", tk, cfg->stop);
            goto free_instance;
        }
        int watched = 0;
        double g0 = 0.0;
        if (ctl != NULL) {
            int stop = 0;
            for (size_t j = 0; j < ctl->n_inputs; j++) ctl_values[j] = NAN;
            if (ctl->at_point(ctl->user, &s, ctl_values, &stop, err, errlen) != 0)
                goto free_instance;
            if (stop) {
                t_end = tk;
                break;
            }
            for (size_t j = 0; j < ctl->n_inputs; j++) {
                if (isnan(ctl_values[j])) continue;
                st = f->SetReal(c, &ctl_vr[j], 1, &ctl_values[j]);
                if (st > fmi2Warning) {
                    fcm_seterr(err, errlen, "fmi2SetReal of '%s' = %.9g returned %s at t=%.9g%s%s",
                               ctl->inputs[j], ctl_values[j], fcm_status_name(st), tk,
                               log.last[0] ? ": " : "", log.last);
                    goto free_instance;
                }
            }
            if (locate && events < ctl->max_events && ctl->watch(ctl->user, &s)) {
                g0 = ctl->event(ctl->user, &s);
                watched = g0 < 0.0;
                if (watched) FCM_CHECK(f->GetFMUstate(c, &snap), "fmi2GetFMUstate", tk);
            }
        }
        if (fcm_step(f, c, tk, tk1, &log, err, errlen) != 0) goto free_instance;
        if (fcm_record(&rec, &s, tk1, err, errlen, &log) != 0) goto free_instance;
        double g1 = watched ? ctl->event(ctl->user, &s) : 0.0;
        if (!(watched && g1 > ctl->event_tol)) {
            tk = tk1;
            k++;
            continue;
        }
        /* the event is in (tk, tk1]: regula falsi from the state at tk,
         * keeping the bracket [a, b] with event(a) < 0 <= event(b) = fb;
         * ga and gb are the values the Illinois variant halves */
        double a = tk, ga = g0, b = tk1, gb = g1, fb = g1;
        const double eps = 1e-9 * fmax(1.0, fabs(tk1)); /* no try closer to an end */
        int at_b = 1, side = 0;
        for (int it = 0; it < 60 && fb > ctl->event_tol; it++) {
            if (!(b - a > 2.0 * eps)) break;
            double t = b - gb * (b - a) / (gb - ga);
            if (!(t > a && t < b)) t = 0.5 * (a + b);
            t = fmin(fmax(t, a + eps), b - eps);
            if (fcm_retry(&rec, &s, snap, tk, t, &log, err, errlen) != 0) goto free_instance;
            double g = ctl->event(ctl->user, &s);
            if (g >= 0.0) {
                b = t, gb = fb = g, at_b = 1;
                if (side == 1) ga *= 0.5;
                side = 1;
            } else {
                a = t, ga = g, at_b = 0;
                if (side == -1) gb *= 0.5;
                side = -1;
            }
        }
        /* the last try fell short: back to the bracket's end past the event */
        if (!at_b && fcm_retry(&rec, &s, snap, tk, b, &log, err, errlen) != 0) goto free_instance;
        events++;
        tk = b;
        if (b == tk1) k++;
    }
    s.wall_time = fcm_now() - wall0;
    s.cpu_time = fcm_os_cpu_seconds() - cpu0;
    if (snap != NULL) {
        FCM_CHECK(f->FreeFMUstate(c, &snap), "fmi2FreeFMUstate", t_end);
        snap = NULL;
    }
    FCM_CHECK(f->Terminate(c), "fmi2Terminate", t_end);
#undef FCM_CHECK
    rc = 0;
free_instance:
    if (snap != NULL) f->FreeFMUstate(c, &snap);
    f->FreeInstance(c);
free_buffers:
    free(ctl_values);
    free(ctl_vr);
    free(rec.bbuf);
    free(rec.ibuf);
    free(rec.rbuf);
    fcm_group_free(&rec.boolean);
    fcm_group_free(&rec.integer);
    fcm_group_free(&rec.real);
    if (rc == 0) *out = s;
    else fcm_series_free(&s);
    return rc;
}

int fcm_series_write_csv(const fcm_series *s, const char *path,
                         const volatile sig_atomic_t *interrupt, char *err, size_t errlen)
{
    fcm_outfile o;
    if (fcm_outfile_open(&o, path, err, errlen) != 0) return -1;
    FILE *f = o.f;
    fputs("time", f);
    for (size_t c = 0; c < s->n_cols; c++) fprintf(f, ",%s", s->cols[c]->name);
    fputc('\n', f);
    for (size_t r = 0; r < s->n_rows && !fcm_outfile_failed(&o); r++) {
        if (interrupt != NULL && *interrupt != 0) {
            fcm_outfile_discard(&o);
            fcm_seterr(err, errlen, "interrupted while writing '%s' (row %zu of %zu): its "
                       "temporary file removed, '%s' left as it was", path, r, s->n_rows, path);
            return -1;
        }
        fprintf(f, "%.17g", s->time[r]);
        for (size_t c = 0; c < s->n_cols; c++) fprintf(f, ",%.17g", s->data[c * s->cap_rows + r]);
        fputc('\n', f);
    }
    if (interrupt != NULL && *interrupt != 0) { /* the last moment: before the rename */
        fcm_outfile_discard(&o);
        fcm_seterr(err, errlen, "interrupted while writing '%s': its temporary file removed, "
                   "'%s' left as it was", path, path);
        return -1;
    }
    return fcm_outfile_commit(&o, err, errlen);
}
