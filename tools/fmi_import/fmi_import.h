/* foilcat: a small FMI 2.0 co-simulation importer (library fcm_import).
 *
 * fcm_open() does what any importer does with a .fmu: unzips it with libzip
 * into a fresh temporary directory, reads modelDescription.xml with libxml2,
 * dlopen()s binaries/linux64/<modelIdentifier>.so (RTLD_LOCAL | RTLD_NOW), or
 * on Windows LoadLibrary()s binaries/win64/<modelIdentifier>.dll (fmi_os.h),
 * and resolves the 34 fmi2 functions. fcm_close() undoes all of it, in reverse
 * order, and removes the temporary directory.
 *
 * No global mutable state: several FMUs may be open at once, in any threads.
 * Every failing function fills a caller-supplied error buffer with one line
 * that names the file, element or variable concerned. */
#ifndef FCM_FMI_IMPORT_H
#define FCM_FMI_IMPORT_H

#include <stddef.h>

#include "fmi2FunctionTypes.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Size of the error buffers the functions below fill. */
#define FCM_ERRLEN 1024

typedef enum { FCM_REAL, FCM_INTEGER, FCM_BOOLEAN, FCM_STRING } fcm_type;

typedef enum {
    FCM_CAUSALITY_PARAMETER,
    FCM_CAUSALITY_CALCULATED_PARAMETER,
    FCM_CAUSALITY_INPUT,
    FCM_CAUSALITY_OUTPUT,
    FCM_CAUSALITY_LOCAL,
    FCM_CAUSALITY_INDEPENDENT
} fcm_causality;

typedef enum {
    FCM_VARIABILITY_CONSTANT,
    FCM_VARIABILITY_FIXED,
    FCM_VARIABILITY_TUNABLE,
    FCM_VARIABILITY_DISCRETE,
    FCM_VARIABILITY_CONTINUOUS
} fcm_variability;

/* One ScalarVariable of modelDescription.xml. */
typedef struct {
    char *name;
    char *description; /* NULL when absent */
    char *unit;        /* NULL when absent */
    fmi2ValueReference vr;
    fcm_type type;
    fcm_causality causality;
    fcm_variability variability;
    int has_start;
    double start_real;  /* Real */
    int start_int;      /* Integer and Boolean */
    char *start_string; /* String; NULL when absent */
    int has_min, has_max;
    double min, max; /* Real and Integer */
} fcm_variable;

/* The 34 fmi2 functions every FMI 2.0 co-simulation binary exports. */
#define FCM_FMI2_FUNCTIONS(X)                                                           \
    X(GetTypesPlatform) X(GetVersion) X(SetDebugLogging) X(Instantiate) X(FreeInstance) \
    X(SetupExperiment) X(EnterInitializationMode) X(ExitInitializationMode)             \
    X(Terminate) X(Reset) X(GetReal) X(GetInteger) X(GetBoolean) X(GetString)           \
    X(SetReal) X(SetInteger) X(SetBoolean) X(SetString) X(GetFMUstate) X(SetFMUstate)   \
    X(FreeFMUstate) X(SerializedFMUstateSize) X(SerializeFMUstate)                      \
    X(DeSerializeFMUstate) X(GetDirectionalDerivative) X(SetRealInputDerivatives)       \
    X(GetRealOutputDerivatives) X(DoStep) X(CancelStep) X(GetStatus) X(GetRealStatus)   \
    X(GetIntegerStatus) X(GetBooleanStatus) X(GetStringStatus)

typedef struct {
#define FCM_DECLARE_FUNCTION(n) fmi2##n##TYPE *n;
    FCM_FMI2_FUNCTIONS(FCM_DECLARE_FUNCTION)
#undef FCM_DECLARE_FUNCTION
} fcm_fmi2;

/* An opened FMU. All members are read-only for the user. */
typedef struct {
    char *path;             /* the .fmu given to fcm_open */
    char *dir;              /* temporary directory it was unpacked into */
    char *fmi_version;      /* fmiModelDescription/@fmiVersion */
    char *model_name;       /* fmiModelDescription/@modelName */
    char *guid;             /* fmiModelDescription/@guid */
    char *model_identifier; /* CoSimulation/@modelIdentifier */
    char *binary;           /* absolute path of the shared library */
    char *resource_uri;     /* file:// URI of resources/, with a trailing slash */
    int can_get_set_state;  /* CoSimulation/@canGetAndSetFMUstate */
    int can_serialize;      /* CoSimulation/@canSerializeFMUstate */
    int can_variable_step;  /* CoSimulation/@canHandleVariableCommunicationStepSize */
    int has_default_experiment;
    double default_start, default_stop, default_step, default_tolerance; /* NaN if absent */
    size_t n_variables;
    fcm_variable *variables; /* in document order */
    void *handle;            /* dlopen handle */
    fcm_fmi2 fmi;            /* resolved functions */
} fcm_fmu;

/* Open `path`. On success returns 0 and *out; on failure returns -1, *out is
 * NULL, `err` holds the reason and nothing is left behind. */
int fcm_open(const char *path, fcm_fmu **out, char *err, size_t errlen);

/* Close an FMU opened by fcm_open (NULL does nothing). The caller must have
 * freed every instance first. */
void fcm_close(fcm_fmu *fmu);

/* The variable called `name`, or NULL. */
const fcm_variable *fcm_find(const fcm_fmu *fmu, const char *name);

/* For a name the FMU does not have: "; did you mean 'a', 'b' or 'c'?", its
 * variables closest to `name` (edit distance, case-insensitive, a swap of
 * two neighbours one edit; at most max(2, length / 3) edits; up to three,
 * the closest first), into buf; ""
 * when none is close. */
void fcm_suggest(const fcm_fmu *fmu, const char *name, char *buf, size_t len);

/* The same among any `count` names (a command's scenarios, say), in their
 * order among equals. */
void fcm_suggest_among(const char *name, const char *const *names, size_t count, char *buf, size_t len);

/* The value reference of `name`, which must have type `type`. Returns 0, or
 * -1 with a reason naming the variable. */
int fcm_vr(const fcm_fmu *fmu, const char *name, fcm_type type, fmi2ValueReference *vr,
           char *err, size_t errlen);

const char *fcm_status_name(fmi2Status status);
const char *fcm_type_name(fcm_type type);
const char *fcm_causality_name(fcm_causality causality);

/* Remove a directory tree (files, links, subdirectories; links are not
 * followed). Returns 0, or -1 with a reason naming the path. */
int fcm_remove_tree(const char *path, char *err, size_t errlen);

/* Create a fresh directory $TMPDIR/<prefix>XXXXXX (mkdtemp). Returns a
 * malloc'ed path, or NULL with a reason. */
char *fcm_make_temp_dir(const char *prefix, char *err, size_t errlen);

/* vsnprintf into err (if err is not NULL): the tools' error messages. */
void fcm_seterr(char *err, size_t errlen, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#ifdef __cplusplus
}
#endif

#endif
