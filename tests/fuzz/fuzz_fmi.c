/* foilcat fuzz target: FMI call sequences decoded from the input, on the FMI
 * layer (fmu/fmu.c) and the model linked statically into the target.
 *
 * The input is read as a program: a first byte chooses the arguments of
 * fmi2Instantiate (valid, or one of the invalid kinds, which must return
 * NULL), then each following byte picks an fmi2 call and the next bytes its
 * arguments: value references from the valid range of the right type, of
 * another type or out of range; values from the variable's start/min/max,
 * just outside its range, 0, NaN, Inf, huge, denormal, or raw bytes; step
 * sizes and communication points valid or not; FMU states saved, restored,
 * freed, serialized and deserialized from bytes mutated by the input; Reset,
 * Terminate, the status and unsupported functions, calls on a NULL instance.
 * The sequence always ends with the FMU states freed and fmi2FreeInstance, so
 * the leak checker sees anything the FMU forgot.
 *
 * Cost is bounded: at most FUZZ_MAX_INPUT bytes, MAX_OPS calls, MAX_STEPS
 * fmi2DoStep calls and MAX_SIM_TIME simulated seconds per input, MAX_LOADS
 * configuration loads (each one reads yacht.xml and builds the hull).
 *
 * Properties checked besides "no crash, no leak, no undefined behaviour":
 * every function returns a valid fmi2Status; an invalid fmi2Instantiate
 * returns NULL; calls on a NULL instance return fmi2Error; every logger call
 * has a non-NULL instance name, category and message; a successful
 * fmi2GetReal returns finite values; a successful fmi2GetString returns a
 * NUL-terminated string. */
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fc_guid.h"
#include "fmi2Functions.h"
#include "fuzz_check.h"

#define FUZZ_MAX_INPUT 4096
#define MAX_OPS 96
#define MAX_STEPS 12
#define MAX_SIM_TIME 0.5 /* [s] */
#define MAX_LOADS 2
#define NSLOT 2

#ifndef FC_FUZZ_RESOURCES
#error "FC_FUZZ_RESOURCES: the resources folder (yacht.xml, hull.stl)"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* ------------------------------------------------------------ variables */

#define FC_NOLIMIT HUGE_VAL
typedef enum { T_REAL, T_INTEGER, T_BOOLEAN, T_STRING } VarType;
typedef struct {
    VarType type;
    double start, min, max;
} Var;

static const Var VARS[] = {
#define LOWER(min) ((min) == FC_NOLIMIT ? -FC_NOLIMIT : (min))
#define FC_REAL(id, name, c, v, i, start, min, max, unit, desc, bind) {T_REAL, start, LOWER(min), max},
#define FC_INTEGER(id, name, c, v, i, start, min, max, desc, bind) {T_INTEGER, start, LOWER(min), max},
#define FC_BOOLEAN(id, name, c, v, i, start, desc, bind) {T_BOOLEAN, start, 0, 1},
#define FC_STRING(id, name, c, v, i, start, desc, bind) {T_STRING, 0, 0, 0},
#include "variables.def"
#undef FC_REAL
#undef FC_INTEGER
#undef FC_BOOLEAN
#undef FC_STRING
#undef LOWER
};
#define NVAR ((uint32_t)(sizeof VARS / sizeof VARS[0]))

/* ------------------------------------------------------------ the input */

typedef struct {
    const uint8_t *p;
    size_t n, pos;
} Input;

static unsigned u8(Input *in)
{
    return in->pos < in->n ? in->p[in->pos++] : 0u;
}

static uint32_t u32(Input *in)
{
    uint32_t v = 0;
    for (int k = 0; k < 4; k++) v = v << 8 | u8(in);
    return v;
}

static double rawDouble(Input *in)
{
    uint64_t u = 0;
    for (int k = 0; k < 8; k++) u = u << 8 | u8(in);
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

/* a double drawn around a variable's range, or a special value */
static double pickReal(Input *in, const Var *v)
{
    double lo = isfinite(v->min) ? v->min : -1e3, hi = isfinite(v->max) ? v->max : 1e3;
    switch (u8(in) % 16) {
    case 0: return v->start;
    case 1: return lo;
    case 2: return hi;
    case 3: return lo + (hi - lo) * (u8(in) / 255.0);
    case 4: return lo + (hi - lo) * (u8(in) / 255.0);
    case 5: return NAN;
    case 6: return INFINITY;
    case 7: return -INFINITY;
    case 8: return DBL_MAX;
    case 9: return -DBL_MAX;
    case 10: return DBL_MIN / 4.0; /* denormal */
    case 11: return rawDouble(in);
    case 12: return nextafter(lo, -INFINITY);
    case 13: return nextafter(hi, INFINITY);
    case 14: return -0.0;
    default: return v->start + (u8(in) - 128) * 1e-3;
    }
}

static fmi2Integer pickInteger(Input *in, const Var *v)
{
    double lo = isfinite(v->min) ? v->min : -1000, hi = isfinite(v->max) ? v->max : 1000;
    switch (u8(in) % 8) {
    case 0: return (fmi2Integer)v->start;
    case 1: return (fmi2Integer)lo;
    case 2: return (fmi2Integer)hi;
    case 3: return (fmi2Integer)lo - 1;
    case 4: return (fmi2Integer)hi + 1;
    case 5: return INT32_MIN;
    case 6: return INT32_MAX;
    default: return (fmi2Integer)u32(in);
    }
}

/* a value reference: mostly one of `type`, sometimes any, sometimes unknown */
static fmi2ValueReference pickRef(Input *in, VarType type)
{
    unsigned b = u8(in);
    if (b < 0xe0) {
        uint32_t start = u8(in) % NVAR;
        for (uint32_t k = 0; k < NVAR; k++) {
            uint32_t vr = (start + k) % NVAR;
            if (VARS[vr].type == type) return vr;
        }
        return start;
    }
    if (b < 0xf0) return u8(in) % NVAR;
    static const fmi2ValueReference bad[] = {NVAR, NVAR + 1, 0x7fffffffu, 0x80000000u, 0xffffffffu};
    return bad[b % (sizeof bad / sizeof bad[0])];
}

/* ------------------------------------------------------------ callbacks */

typedef struct {
    long calls;
} Env;

static void logger(fmi2ComponentEnvironment env, fmi2String instanceName, fmi2Status status, fmi2String category,
                   fmi2String message, ...)
{
    FUZZ_CHECK(env != NULL);
    FUZZ_CHECK(instanceName != NULL && category != NULL && message != NULL);
    FUZZ_CHECK(status >= fmi2OK && status <= fmi2Pending);
    char buf[4096];
    va_list ap;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap); /* reads every argument the format names */
    va_end(ap);
    ((Env *)env)->calls++;
}

static void *allocateMemory(size_t n, size_t size)
{
    return calloc(n, size);
}

static void freeMemory(void *p)
{
    free(p);
}

static fmi2Status checked(fmi2Status s)
{
    FUZZ_CHECK(s >= fmi2OK && s <= fmi2Pending);
    return s;
}

/* ------------------------------------------------------------ the program */

typedef struct {
    fmi2Component c;
    Input in;
    fmi2FMUstate slot[NSLOT];
    double slotTime[NSLOT];
    double time; /* the FMU's time as far as the harness can tell */
    int steps, loads;
    double simulated;
    char longName[5000];
} Run;

static const char *pickString(Run *r)
{
    static const char *const names[] = {"yacht.xml", "missing.xml", "", "/nonexistent/yacht.xml", "hull.stl",
                                        FC_FUZZ_RESOURCES "/yacht.xml", "../resources/yacht.xml", "yacht.xml/"};
    unsigned b = u8(&r->in);
    if (b == 0xff) return NULL;
    if (b == 0xfe) return r->longName;
    return names[b % (sizeof names / sizeof names[0])];
}

static bool costlyName(const char *s)
{
    return s && (strcmp(s, "yacht.xml") == 0 || strcmp(s, FC_FUZZ_RESOURCES "/yacht.xml") == 0 ||
                 strcmp(s, "../resources/yacht.xml") == 0);
}

static void opSetupExperiment(Run *r)
{
    static const double tol[] = {1e-4, 1e-6, 1e-8, 0.0, -1e-4, 1.0, NAN, INFINITY};
    static const double start[] = {0.0, 1.0, -1.0, 100.0, 1e9, NAN, INFINITY, -0.0};
    static const double stop[] = {1.0, 0.5, 0.0, -1.0, 1e-3, NAN, INFINITY, 10.0};
    unsigned b = u8(&r->in);
    double t0 = start[(b >> 2) % 8];
    double t1 = t0 + stop[(b >> 5) % 8];
    double tl = tol[u8(&r->in) % 8];
    if (checked(fmi2SetupExperiment(r->c, b & 1, tl, t0, (b >> 1) & 1, t1)) == fmi2OK) r->time = t0;
}

static void opSetReal(Run *r)
{
    fmi2ValueReference vr[3];
    fmi2Real v[3];
    size_t n = u8(&r->in) % 4;
    for (size_t k = 0; k < n; k++) {
        vr[k] = pickRef(&r->in, T_REAL);
        v[k] = pickReal(&r->in, vr[k] < NVAR ? &VARS[vr[k]] : &VARS[0]);
    }
    bool null = u8(&r->in) == 0xff;
    checked(fmi2SetReal(r->c, null ? NULL : vr, n, null ? NULL : v));
}

static void opGetReal(Run *r)
{
    fmi2ValueReference vr[3];
    fmi2Real v[3];
    size_t n = u8(&r->in) % 4;
    for (size_t k = 0; k < n; k++) vr[k] = pickRef(&r->in, T_REAL);
    bool null = u8(&r->in) == 0xff;
    if (checked(fmi2GetReal(r->c, null ? NULL : vr, n, null ? NULL : v)) == fmi2OK)
        for (size_t k = 0; k < n; k++) FUZZ_CHECK(isfinite(v[k]));
}

static void opSetInteger(Run *r)
{
    fmi2ValueReference vr[3];
    fmi2Integer v[3];
    size_t n = u8(&r->in) % 4;
    for (size_t k = 0; k < n; k++) {
        vr[k] = pickRef(&r->in, T_INTEGER);
        v[k] = pickInteger(&r->in, vr[k] < NVAR ? &VARS[vr[k]] : &VARS[0]);
    }
    bool null = u8(&r->in) == 0xff;
    checked(fmi2SetInteger(r->c, null ? NULL : vr, n, null ? NULL : v));
}

static void opGetInteger(Run *r)
{
    fmi2ValueReference vr[3];
    fmi2Integer v[3];
    size_t n = u8(&r->in) % 4;
    for (size_t k = 0; k < n; k++) vr[k] = pickRef(&r->in, T_INTEGER);
    bool null = u8(&r->in) == 0xff;
    checked(fmi2GetInteger(r->c, null ? NULL : vr, n, null ? NULL : v));
}

static void opSetBoolean(Run *r)
{
    static const fmi2Boolean values[] = {fmi2False, fmi2True, 2, -1};
    fmi2ValueReference vr[3];
    fmi2Boolean v[3];
    size_t n = u8(&r->in) % 4;
    for (size_t k = 0; k < n; k++) {
        vr[k] = pickRef(&r->in, T_BOOLEAN);
        v[k] = values[u8(&r->in) % 4];
    }
    bool null = u8(&r->in) == 0xff;
    checked(fmi2SetBoolean(r->c, null ? NULL : vr, n, null ? NULL : v));
}

static void opGetBoolean(Run *r)
{
    fmi2ValueReference vr[3];
    fmi2Boolean v[3];
    size_t n = u8(&r->in) % 4;
    for (size_t k = 0; k < n; k++) vr[k] = pickRef(&r->in, T_BOOLEAN);
    bool null = u8(&r->in) == 0xff;
    if (checked(fmi2GetBoolean(r->c, null ? NULL : vr, n, null ? NULL : v)) == fmi2OK)
        for (size_t k = 0; k < n; k++) FUZZ_CHECK(v[k] == fmi2False || v[k] == fmi2True);
}

static void opSetString(Run *r)
{
    fmi2ValueReference vr[2];
    fmi2String v[2];
    size_t n = u8(&r->in) % 3;
    int costly = 0;
    for (size_t k = 0; k < n; k++) {
        vr[k] = pickRef(&r->in, T_STRING);
        v[k] = pickString(r);
        costly += costlyName(v[k]);
    }
    if (r->loads + costly > MAX_LOADS) return;
    r->loads += costly;
    bool null = u8(&r->in) == 0xff;
    checked(fmi2SetString(r->c, null ? NULL : vr, n, null ? NULL : v));
}

static void opGetString(Run *r)
{
    fmi2ValueReference vr[2];
    fmi2String v[2];
    size_t n = u8(&r->in) % 3;
    for (size_t k = 0; k < n; k++) vr[k] = pickRef(&r->in, T_STRING);
    bool null = u8(&r->in) == 0xff;
    if (checked(fmi2GetString(r->c, null ? NULL : vr, n, null ? NULL : v)) == fmi2OK)
        for (size_t k = 0; k < n; k++) FUZZ_CHECK(v[k] != NULL && memchr(v[k], '\0', 4097) != NULL);
}

static void opDoStep(Run *r)
{
    static const double hs[] = {1e-3, 0.01, 0.02, 0.05, 0.1, 0.25, 1e-300, 0.0, -0.01, NAN, INFINITY, -INFINITY};
    static const double offset[] = {0.0, 0.0, 0.0, 0.0, 1e-12, -0.01, 1.0, NAN};
    unsigned b = u8(&r->in);
    double h = hs[b % (sizeof hs / sizeof hs[0])];
    double t = r->time + offset[(b >> 4) % 8];
    if (r->steps >= MAX_STEPS) return;
    if (h > 0.0 && isfinite(h)) {
        if (r->simulated + h > MAX_SIM_TIME) return;
        r->simulated += h;
    }
    r->steps++;
    if (checked(fmi2DoStep(r->c, t, h, (b >> 7) & 1)) == fmi2OK) r->time = t + h;
}

static void opGetState(Run *r)
{
    unsigned k = u8(&r->in) % (NSLOT + 1);
    if (k == NSLOT) {
        checked(fmi2GetFMUstate(r->c, NULL));
        return;
    }
    if (checked(fmi2GetFMUstate(r->c, &r->slot[k])) == fmi2OK) r->slotTime[k] = r->time;
}

static void opSetState(Run *r)
{
    unsigned k = u8(&r->in) % (NSLOT + 1);
    if (k == NSLOT) {
        checked(fmi2SetFMUstate(r->c, NULL));
        return;
    }
    if (!r->slot[k]) return; /* a NULL state: the case above */
    if (r->loads >= MAX_LOADS + 2) return; /* it may reload the configuration */
    r->loads++;
    if (checked(fmi2SetFMUstate(r->c, r->slot[k])) == fmi2OK) r->time = r->slotTime[k];
}

static void opFreeState(Run *r)
{
    unsigned k = u8(&r->in) % (NSLOT + 1);
    checked(fmi2FreeFMUstate(r->c, k == NSLOT ? NULL : &r->slot[k]));
}

/* serialize a slot, mutate the bytes as the input says, deserialize into a slot */
static void opSerialize(Run *r)
{
    unsigned b = u8(&r->in);
    unsigned from = b % NSLOT, to = (b >> 1) % NSLOT;
    size_t size = 0;
    if (checked(fmi2SerializedFMUstateSize(r->c, r->slot[from], (b & 4) ? NULL : &size)) != fmi2OK) return;
    if (size > (1u << 20)) return;
    size_t extra = 8;
    fmi2Byte *buf = calloc(size + extra, 1);
    FUZZ_CHECK(buf != NULL);
    size_t wsize = (b & 8) ? size - (size > 0) : size;
    fmi2Status s = checked(fmi2SerializeFMUstate(r->c, r->slot[from], (b & 16) ? NULL : buf, wsize));
    if (s == fmi2OK) {
        unsigned nmut = u8(&r->in) % 5;
        for (unsigned k = 0; k < nmut; k++) {
            size_t hi = u8(&r->in);
            size_t pos = (hi << 8 | u8(&r->in)) % (size + extra);
            unsigned op = u8(&r->in);
            if ((op & 3) == 3) /* 8 raw bytes from the input: a whole double or counter */
                for (size_t j = 0; j < 8 && pos + j < size + extra; j++) buf[pos + j] = (fmi2Byte)u8(&r->in);
            else if (op & 1)
                buf[pos] = (fmi2Byte)(op >> 1);
            else
                buf[pos] ^= (fmi2Byte)(1u << (op >> 1) % 8);
        }
        static const int delta[] = {0, 0, 0, 0, -1, 1, -24, 8};
        size_t dsize = size + (size_t)(long)delta[(b >> 5) % 8];
        if ((long)size + delta[(b >> 5) % 8] < 0) dsize = 0;
        if (r->loads < MAX_LOADS + 2) {
            r->loads++;
            if (checked(fmi2DeSerializeFMUstate(r->c, buf, dsize, &r->slot[to])) == fmi2OK)
                r->slotTime[to] = r->slotTime[from];
        }
    }
    free(buf);
}

static void opStatus(Run *r)
{
    unsigned b = u8(&r->in);
    fmi2StatusKind kind = (fmi2StatusKind)((b >> 3) % 5);
    bool null = (b >> 6) & 1;
    fmi2Status st;
    fmi2Real rv;
    fmi2Integer iv;
    fmi2Boolean bv;
    fmi2String sv;
    switch (b % 5) {
    case 0: checked(fmi2GetStatus(r->c, kind, null ? NULL : &st)); break;
    case 1: checked(fmi2GetRealStatus(r->c, kind, null ? NULL : &rv)); break;
    case 2: checked(fmi2GetIntegerStatus(r->c, kind, null ? NULL : &iv)); break;
    case 3: checked(fmi2GetBooleanStatus(r->c, kind, null ? NULL : &bv)); break;
    default: checked(fmi2GetStringStatus(r->c, kind, null ? NULL : &sv)); break;
    }
}

static void opUnsupported(Run *r)
{
    fmi2ValueReference vr[2];
    vr[0] = pickRef(&r->in, T_REAL); /* one at a time: the order of reading the input is fixed */
    vr[1] = pickRef(&r->in, T_REAL);
    fmi2Integer order[2] = {1, 2};
    fmi2Real v[2] = {0.0, 1.0}, dv[2] = {1.0, 0.0};
    switch (u8(&r->in) % 4) {
    case 0: checked(fmi2CancelStep(r->c)); break;
    case 1: checked(fmi2SetRealInputDerivatives(r->c, vr, 2, order, v)); break;
    case 2: checked(fmi2GetRealOutputDerivatives(r->c, vr, 2, order, v)); break;
    default: checked(fmi2GetDirectionalDerivative(r->c, vr, 1, vr + 1, 1, dv, v)); break;
    }
}

static void opDebugLogging(Run *r)
{
    static const char *const cats[] = {"logStatusWarning", "logStatusDiscard", "logStatusError", "logStatusFatal",
                                       "logAll", "logNothing", NULL};
    unsigned b = u8(&r->in);
    fmi2String list[3];
    size_t n = (b >> 1) % 4;
    for (size_t k = 0; k < n && k < 3; k++) list[k] = cats[u8(&r->in) % 7];
    if (n == 3 && (b >> 3) & 1) {
        checked(fmi2SetDebugLogging(r->c, b & 1, 2, NULL)); /* NULL list */
        return;
    }
    checked(fmi2SetDebugLogging(r->c, b & 1, n > 3 ? 3 : n, list));
}

/* every instance function on a NULL instance refuses */
static void opNullInstance(Run *r)
{
    fmi2ValueReference vr = 0;
    fmi2Real rv = 0;
    fmi2Integer iv = 0;
    fmi2Boolean bv = 0;
    fmi2String sv = "yacht.xml";
    fmi2FMUstate state = NULL;
    fmi2Status s = fmi2OK;
    switch (u8(&r->in) % 12) {
    case 0: s = fmi2SetupExperiment(NULL, 0, 0, 0, 0, 0); break;
    case 1: s = fmi2EnterInitializationMode(NULL); break;
    case 2: s = fmi2ExitInitializationMode(NULL); break;
    case 3: s = fmi2DoStep(NULL, 0, 0.01, 0); break;
    case 4: s = fmi2GetReal(NULL, &vr, 1, &rv); break;
    case 5: s = fmi2SetInteger(NULL, &vr, 1, &iv); break;
    case 6: s = fmi2GetBoolean(NULL, &vr, 1, &bv); break;
    case 7: s = fmi2SetString(NULL, &vr, 1, &sv); break;
    case 8: s = fmi2GetFMUstate(NULL, &state); break;
    case 9: s = fmi2Reset(NULL); break;
    case 10: s = fmi2Terminate(NULL); break;
    default: s = fmi2SetDebugLogging(NULL, 1, 0, NULL); break;
    }
    FUZZ_CHECK(s == fmi2Error);
    FUZZ_CHECK(state == NULL);
    fmi2FreeInstance(NULL);
}

/* invalid fmi2Instantiate arguments: each must give NULL */
static void badInstantiate(unsigned kind, const fmi2CallbackFunctions *cb, const char *uri)
{
    fmi2Component c = NULL;
    switch (kind % 8) {
    case 0: c = fmi2Instantiate(NULL, fmi2CoSimulation, FC_GUID, uri, cb, 0, 0); break;
    case 1: c = fmi2Instantiate("", fmi2CoSimulation, FC_GUID, uri, cb, 0, 0); break;
    case 2: c = fmi2Instantiate("fuzz", fmi2ModelExchange, FC_GUID, uri, cb, 0, 0); break;
    case 3: c = fmi2Instantiate("fuzz", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}", uri, cb, 0, 0); break;
    case 4: c = fmi2Instantiate("fuzz", fmi2CoSimulation, NULL, uri, cb, 0, 0); break;
    case 5: c = fmi2Instantiate("fuzz", fmi2CoSimulation, FC_GUID, "http://example.org/r", cb, 0, 1); break;
    case 6: c = fmi2Instantiate("fuzz", fmi2CoSimulation, FC_GUID, "file:///nonexistent/resources", cb, 0, 1); break;
    default: c = fmi2Instantiate("fuzz", fmi2CoSimulation, FC_GUID, uri, NULL, 0, 0); break;
    }
    FUZZ_CHECK(c == NULL);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > FUZZ_MAX_INPUT) return 0;
    FUZZ_NO_XML_STDERR();
    Run run;
    Run *r = &run;
    memset(r, 0, sizeof *r);
    memset(r->longName, 'a', sizeof r->longName - 1);
    r->in = (Input){data, size, 0};
    Env env = {0};
    fmi2CallbackFunctions cb = {logger, allocateMemory, freeMemory, NULL, &env};
    const char *uri = "file://" FC_FUZZ_RESOURCES;

    unsigned head = u8(&r->in);
    if (head >= 0xc0) badInstantiate(head, &cb, uri); /* then a valid one */
    fmi2CallbackFunctions quiet = {NULL, allocateMemory, freeMemory, NULL, &env};
    r->c = fmi2Instantiate("fuzz", fmi2CoSimulation, FC_GUID, (head & 2) ? uri : "file://" FC_FUZZ_RESOURCES "/",
                           (head & 4) ? &quiet : &cb, fmi2False, head & 1);
    FUZZ_CHECK(r->c != NULL);
    r->loads = 1;

    for (int op = 0; op < MAX_OPS && r->in.pos < r->in.n; op++) {
        switch (u8(&r->in) % 22) {
        case 0: opSetupExperiment(r); break;
        case 1: checked(fmi2EnterInitializationMode(r->c)); break;
        case 2: checked(fmi2ExitInitializationMode(r->c)); break;
        case 3: opSetReal(r); break;
        case 4: opGetReal(r); break;
        case 5: opSetInteger(r); break;
        case 6: opGetInteger(r); break;
        case 7: opSetBoolean(r); break;
        case 8: opGetBoolean(r); break;
        case 9: opSetString(r); break;
        case 10: opGetString(r); break;
        case 11:
        case 12: opDoStep(r); break;
        case 13: opGetState(r); break;
        case 14: opSetState(r); break;
        case 15: opFreeState(r); break;
        case 16: opSerialize(r); break;
        case 17:
            if (checked(fmi2Reset(r->c)) == fmi2OK) r->time = 0.0;
            break;
        case 18: checked(fmi2Terminate(r->c)); break;
        case 19: opStatus(r); break;
        case 20: opUnsupported(r); break;
        default:
            if (u8(&r->in) & 1)
                opNullInstance(r);
            else
                opDebugLogging(r);
            break;
        }
    }

    /* the importer frees its FMU states (after a reset if the FMU refuses in its current state), then the instance */
    for (int k = 0; k < NSLOT; k++)
        if (r->slot[k] && checked(fmi2FreeFMUstate(r->c, &r->slot[k])) != fmi2OK) {
            FUZZ_CHECK(checked(fmi2Reset(r->c)) == fmi2OK);
            FUZZ_CHECK(checked(fmi2FreeFMUstate(r->c, &r->slot[k])) == fmi2OK);
        }
    fmi2FreeInstance(r->c);
    r->c = NULL;
    return 0;
}
