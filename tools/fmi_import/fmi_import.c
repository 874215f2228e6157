/* foilcat: FMI 2.0 co-simulation importer (see fmi_import.h). */
#include "fmi_import.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>
#include <zip.h>

#include "fmi_os.h"

_Static_assert(sizeof(void *) == sizeof(fmi2DoStepTYPE *),
               "dlsym results must fit a function pointer");

#if defined(__GNUC__)
#define FCM_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define FCM_PRINTF(a, b)
#endif

void fcm_seterr(char *err, size_t errlen, const char *fmt, ...)
{
    if (err == NULL || errlen == 0) return;
    va_list ap;
    va_start(ap, fmt);
    (void)vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

/* malloc'ed concatenation of up to four strings (NULL ends the list early). */
static char *fcm_concat(const char *a, const char *b, const char *c, const char *d)
{
    const char *parts[4] = {a, b, c, d};
    size_t len = 0;
    for (int i = 0; i < 4 && parts[i] != NULL; i++) len += strlen(parts[i]);
    char *s = malloc(len + 1);
    if (s == NULL) return NULL;
    s[0] = '\0';
    size_t at = 0;
    for (int i = 0; i < 4 && parts[i] != NULL; i++) {
        size_t n = strlen(parts[i]);
        memcpy(s + at, parts[i], n);
        at += n;
    }
    s[at] = '\0';
    return s;
}

const char *fcm_status_name(fmi2Status status)
{
    switch (status) {
    case fmi2OK: return "fmi2OK";
    case fmi2Warning: return "fmi2Warning";
    case fmi2Discard: return "fmi2Discard";
    case fmi2Error: return "fmi2Error";
    case fmi2Fatal: return "fmi2Fatal";
    case fmi2Pending: return "fmi2Pending";
    }
    return "(invalid fmi2Status)";
}

const char *fcm_type_name(fcm_type type)
{
    switch (type) {
    case FCM_REAL: return "Real";
    case FCM_INTEGER: return "Integer";
    case FCM_BOOLEAN: return "Boolean";
    case FCM_STRING: return "String";
    }
    return "(invalid type)";
}

const char *fcm_causality_name(fcm_causality causality)
{
    switch (causality) {
    case FCM_CAUSALITY_PARAMETER: return "parameter";
    case FCM_CAUSALITY_CALCULATED_PARAMETER: return "calculatedParameter";
    case FCM_CAUSALITY_INPUT: return "input";
    case FCM_CAUSALITY_OUTPUT: return "output";
    case FCM_CAUSALITY_LOCAL: return "local";
    case FCM_CAUSALITY_INDEPENDENT: return "independent";
    }
    return "(invalid causality)";
}

/* ------------------------------------------------------------------------ */
/* directories */

char *fcm_make_temp_dir(const char *prefix, char *err, size_t errlen)
{
    char *base = fcm_os_temp_base();
    char *templ = base ? fcm_concat(base, "/", prefix, "XXXXXX") : NULL;
    free(base);
    if (templ == NULL) {
        fcm_seterr(err, errlen, "out of memory creating a temporary directory name");
        return NULL;
    }
    if (fcm_os_mkdtemp(templ) != 0) {
        fcm_seterr(err, errlen, "cannot create temporary directory '%s': %s", templ,
                   strerror(errno));
        free(templ);
        return NULL;
    }
    return templ;
}

int fcm_remove_tree(const char *path, char *err, size_t errlen)
{
    fcm_os_kind kind;
    if (fcm_os_stat(path, 0, &kind) != 0) {
        if (errno == ENOENT) return 0;
        fcm_seterr(err, errlen, "cannot stat '%s': %s", path, strerror(errno));
        return -1;
    }
    if (kind != FCM_OS_DIR) {
        if (fcm_os_unlink(path) != 0) {
            fcm_seterr(err, errlen, "cannot remove '%s': %s", path, strerror(errno));
            return -1;
        }
        return 0;
    }
    fcm_os_dir *d = fcm_os_opendir(path);
    if (d == NULL) {
        fcm_seterr(err, errlen, "cannot open directory '%s': %s", path, strerror(errno));
        return -1;
    }
    int rc = 0;
    for (;;) {
        const char *e = fcm_os_readdir(d);
        if (e == NULL) {
            if (errno != 0) {
                fcm_seterr(err, errlen, "cannot read directory '%s': %s", path,
                           strerror(errno));
                rc = -1;
            }
            break;
        }
        char *child = fcm_concat(path, "/", e, NULL);
        if (child == NULL) {
            fcm_seterr(err, errlen, "out of memory removing '%s'", path);
            rc = -1;
            break;
        }
        rc = fcm_remove_tree(child, err, errlen);
        free(child);
        if (rc != 0) break;
    }
    if (fcm_os_closedir(d) != 0 && rc == 0) {
        fcm_seterr(err, errlen, "cannot close directory '%s': %s", path, strerror(errno));
        rc = -1;
    }
    if (rc == 0 && fcm_os_rmdir(path) != 0) {
        fcm_seterr(err, errlen, "cannot remove directory '%s': %s", path, strerror(errno));
        rc = -1;
    }
    return rc;
}

/* mkdir -p for the directories of `rel` below `root` (up to, not including,
 * the last component unless `all` is set). */
static int fcm_make_dirs(const char *root, const char *rel, int all, char *err, size_t errlen)
{
    char *full = fcm_concat(root, "/", rel, NULL);
    if (full == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        return -1;
    }
    size_t start = strlen(root) + 1;
    size_t len = strlen(full);
    int rc = 0;
    for (size_t i = start; i <= len && rc == 0; i++) {
        int at_end = (i == len);
        if (full[i] != '/' && !at_end) continue;
        if (at_end && !all) break;
        char saved = full[i];
        full[i] = '\0';
        if (i > start && fcm_os_mkdir(full) != 0 && errno != EEXIST) {
            fcm_seterr(err, errlen, "cannot create directory '%s': %s", full, strerror(errno));
            rc = -1;
        } else if (i > start) {
            fcm_os_kind kind;
            if (fcm_os_stat(full, 1, &kind) != 0 || kind != FCM_OS_DIR) {
                fcm_seterr(err, errlen, "'%s' exists and is not a directory", full);
                rc = -1;
            }
        }
        full[i] = saved;
    }
    free(full);
    return rc;
}

/* ------------------------------------------------------------------------ */
/* unzip */

static int fcm_entry_name_ok(const char *name)
{
    if (name[0] == '\0' || name[0] == '/') return 0;
    if (strchr(name, '\\') != NULL) return 0;
    const char *p = name;
    while (*p != '\0') {
        const char *slash = strchr(p, '/');
        size_t n = slash ? (size_t)(slash - p) : strlen(p);
        if (n == 2 && p[0] == '.' && p[1] == '.') return 0;
        if (slash == NULL) break;
        p = slash + 1;
    }
    return 1;
}

static int fcm_extract_entry(zip_t *za, zip_uint64_t index, const char *name,
                             const char *fmu_path, const char *dir, char *err, size_t errlen)
{
    size_t nlen = strlen(name);
    if (name[nlen - 1] == '/') return fcm_make_dirs(dir, name, 1, err, errlen);
    if (fcm_make_dirs(dir, name, 0, err, errlen) != 0) return -1;

    char *out_path = fcm_concat(dir, "/", name, NULL);
    if (out_path == NULL) {
        fcm_seterr(err, errlen, "out of memory extracting '%s'", name);
        return -1;
    }
    zip_file_t *zf = zip_fopen_index(za, index, 0);
    if (zf == NULL) {
        fcm_seterr(err, errlen, "cannot read zip entry '%s' of '%s': %s", name, fmu_path,
                   zip_strerror(za));
        free(out_path);
        return -1;
    }
    FILE *f = fcm_os_fopen(out_path, "wb");
    if (f == NULL) {
        fcm_seterr(err, errlen, "cannot create '%s': %s", out_path, strerror(errno));
        zip_fclose(zf);
        free(out_path);
        return -1;
    }
    int rc = 0;
    char buf[65536];
    for (;;) {
        zip_int64_t n = zip_fread(zf, buf, sizeof buf);
        if (n < 0) {
            fcm_seterr(err, errlen, "cannot decompress zip entry '%s' of '%s': %s", name,
                       fmu_path, zip_file_strerror(zf));
            rc = -1;
            break;
        }
        if (n == 0) break;
        if (fwrite(buf, 1, (size_t)n, f) != (size_t)n) {
            fcm_seterr(err, errlen, "cannot write '%s': %s", out_path, strerror(errno));
            rc = -1;
            break;
        }
    }
    if (fclose(f) != 0 && rc == 0) {
        fcm_seterr(err, errlen, "cannot write '%s': %s", out_path, strerror(errno));
        rc = -1;
    }
    if (zip_fclose(zf) != 0 && rc == 0) {
        fcm_seterr(err, errlen, "cannot read zip entry '%s' of '%s' (checksum?)", name,
                   fmu_path);
        rc = -1;
    }
    free(out_path);
    return rc;
}

static int fcm_unzip(const char *fmu_path, const char *dir, char *err, size_t errlen)
{
    int zerr = 0;
    zip_t *za = zip_open(fmu_path, ZIP_RDONLY, &zerr);
    if (za == NULL) {
        zip_error_t ze;
        zip_error_init_with_code(&ze, zerr);
        fcm_seterr(err, errlen, "cannot open FMU '%s' as a zip archive: %s", fmu_path,
                   zip_error_strerror(&ze));
        zip_error_fini(&ze);
        return -1;
    }
    int rc = 0;
    zip_int64_t n = zip_get_num_entries(za, 0);
    if (n <= 0) {
        fcm_seterr(err, errlen, "FMU '%s' is an empty zip archive", fmu_path);
        rc = -1;
    }
    for (zip_int64_t i = 0; i < n && rc == 0; i++) {
        const char *name = zip_get_name(za, (zip_uint64_t)i, ZIP_FL_ENC_GUESS);
        if (name == NULL) {
            fcm_seterr(err, errlen, "cannot read the name of zip entry %lld of '%s': %s",
                       (long long)i, fmu_path, zip_strerror(za));
            rc = -1;
        } else if (!fcm_entry_name_ok(name)) {
            fcm_seterr(err, errlen,
                       "zip entry '%s' of '%s' is not a relative path with forward slashes",
                       name, fmu_path);
            rc = -1;
        } else {
            rc = fcm_extract_entry(za, (zip_uint64_t)i, name, fmu_path, dir, err, errlen);
        }
    }
    zip_discard(za);
    return rc;
}

/* ------------------------------------------------------------------------ */
/* modelDescription.xml */

static char *fcm_attr(xmlNodePtr node, const char *name)
{
    xmlChar *v = xmlGetProp(node, BAD_CAST name);
    if (v == NULL) return NULL;
    char *s = strdup((const char *)v);
    xmlFree(v);
    return s;
}

static int fcm_has_attr(xmlNodePtr node, const char *name)
{
    return xmlHasProp(node, BAD_CAST name) != NULL;
}

static xmlNodePtr fcm_child(xmlNodePtr node, const char *name)
{
    for (xmlNodePtr c = node->children; c != NULL; c = c->next)
        if (c->type == XML_ELEMENT_NODE && xmlStrcmp(c->name, BAD_CAST name) == 0) return c;
    return NULL;
}

static int fcm_parse_double(const char *s, double *v)
{
    if (s == NULL || s[0] == '\0') return -1;
    char *end = NULL;
    errno = 0;
    double d = strtod(s, &end);
    if (errno == ERANGE || end == s) return -1;
    while (*end == ' ') end++;
    if (*end != '\0') return -1;
    *v = d;
    return 0;
}

static int fcm_parse_int(const char *s, long long lo, long long hi, long long *v)
{
    if (s == NULL || s[0] == '\0') return -1;
    char *end = NULL;
    errno = 0;
    long long d = strtoll(s, &end, 10); /* long is 32 bits on Windows */
    if (errno == ERANGE || end == s || *end != '\0' || d < lo || d > hi) return -1;
    *v = d;
    return 0;
}

static int fcm_parse_bool_attr(const char *s, int *v)
{
    if (s == NULL) return -1;
    if (strcmp(s, "true") == 0 || strcmp(s, "1") == 0) *v = 1;
    else if (strcmp(s, "false") == 0 || strcmp(s, "0") == 0) *v = 0;
    else return -1;
    return 0;
}

/* Flag attribute of the CoSimulation element; absent means false. */
static int fcm_flag(xmlNodePtr node, const char *name, int *v, const char *md, char *err,
                    size_t errlen)
{
    *v = 0;
    char *s = fcm_attr(node, name);
    if (s == NULL) return 0;
    int rc = fcm_parse_bool_attr(s, v);
    if (rc != 0)
        fcm_seterr(err, errlen, "%s: CoSimulation/@%s is '%s', not a boolean", md, name, s);
    free(s);
    return rc;
}

static int fcm_experiment_value(xmlNodePtr de, const char *name, double *v, const char *md,
                                char *err, size_t errlen)
{
    *v = NAN;
    char *s = fcm_attr(de, name);
    if (s == NULL) return 0;
    int rc = fcm_parse_double(s, v);
    if (rc != 0)
        fcm_seterr(err, errlen, "%s: DefaultExperiment/@%s is '%s', not a number", md, name,
                   s);
    free(s);
    return rc;
}

static void fcm_free_variable(fcm_variable *v)
{
    free(v->start_string);
    free(v->unit);
    free(v->description);
    free(v->name);
}

static int fcm_parse_causality(const char *s, fcm_causality *c)
{
    static const struct {
        const char *name;
        fcm_causality value;
    } table[] = {
        {"parameter", FCM_CAUSALITY_PARAMETER},
        {"calculatedParameter", FCM_CAUSALITY_CALCULATED_PARAMETER},
        {"input", FCM_CAUSALITY_INPUT},
        {"output", FCM_CAUSALITY_OUTPUT},
        {"local", FCM_CAUSALITY_LOCAL},
        {"independent", FCM_CAUSALITY_INDEPENDENT},
    };
    if (s == NULL) {
        *c = FCM_CAUSALITY_LOCAL;
        return 0;
    }
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        if (strcmp(s, table[i].name) == 0) {
            *c = table[i].value;
            return 0;
        }
    return -1;
}

static int fcm_parse_variability(const char *s, fcm_variability *v)
{
    static const struct {
        const char *name;
        fcm_variability value;
    } table[] = {
        {"constant", FCM_VARIABILITY_CONSTANT}, {"fixed", FCM_VARIABILITY_FIXED},
        {"tunable", FCM_VARIABILITY_TUNABLE},   {"discrete", FCM_VARIABILITY_DISCRETE},
        {"continuous", FCM_VARIABILITY_CONTINUOUS},
    };
    if (s == NULL) {
        *v = FCM_VARIABILITY_CONTINUOUS;
        return 0;
    }
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        if (strcmp(s, table[i].name) == 0) {
            *v = table[i].value;
            return 0;
        }
    return -1;
}

/* Fill `v` from one ScalarVariable element. On failure `v` holds whatever
 * was allocated so far (freed by the caller). */
static int fcm_parse_variable(xmlNodePtr sv, fcm_variable *v, const char *md, char *err,
                              size_t errlen)
{
    long line = xmlGetLineNo(sv);
    v->name = fcm_attr(sv, "name");
    if (v->name == NULL) {
        fcm_seterr(err, errlen, "%s, line %ld: ScalarVariable without a name", md, line);
        return -1;
    }
    v->description = fcm_attr(sv, "description");

    char *s = fcm_attr(sv, "valueReference");
    long long vr = 0;
    int rc = fcm_parse_int(s, 0, UINT_MAX, &vr);
    if (rc != 0)
        fcm_seterr(err, errlen, "%s, line %ld: ScalarVariable '%s': valueReference '%s' is not an "
                   "unsigned integer", md, line, v->name, s ? s : "(missing)");
    free(s);
    if (rc != 0) return -1;
    v->vr = (fmi2ValueReference)vr;

    s = fcm_attr(sv, "causality");
    rc = fcm_parse_causality(s, &v->causality);
    if (rc != 0)
        fcm_seterr(err, errlen, "%s, line %ld: ScalarVariable '%s': unknown causality '%s'", md,
                   line, v->name, s);
    free(s);
    if (rc != 0) return -1;

    s = fcm_attr(sv, "variability");
    rc = fcm_parse_variability(s, &v->variability);
    if (rc != 0)
        fcm_seterr(err, errlen, "%s, line %ld: ScalarVariable '%s': unknown variability '%s'", md,
                   line, v->name, s);
    free(s);
    if (rc != 0) return -1;

    xmlNodePtr t = NULL;
    for (xmlNodePtr c = sv->children; c != NULL && t == NULL; c = c->next) {
        if (c->type != XML_ELEMENT_NODE) continue;
        if (xmlStrcmp(c->name, BAD_CAST "Real") == 0) v->type = FCM_REAL, t = c;
        else if (xmlStrcmp(c->name, BAD_CAST "Integer") == 0) v->type = FCM_INTEGER, t = c;
        else if (xmlStrcmp(c->name, BAD_CAST "Enumeration") == 0) v->type = FCM_INTEGER, t = c;
        else if (xmlStrcmp(c->name, BAD_CAST "Boolean") == 0) v->type = FCM_BOOLEAN, t = c;
        else if (xmlStrcmp(c->name, BAD_CAST "String") == 0) v->type = FCM_STRING, t = c;
    }
    if (t == NULL) {
        fcm_seterr(err, errlen, "%s, line %ld: ScalarVariable '%s' has no Real, Integer, Boolean, "
                   "String or Enumeration element", md, line, v->name);
        return -1;
    }
    v->unit = fcm_attr(t, "unit");

    v->has_start = fcm_has_attr(t, "start");
    if (v->has_start) {
        s = fcm_attr(t, "start");
        if (s == NULL) {
            fcm_seterr(err, errlen, "out of memory reading '%s'", md);
            return -1;
        }
        rc = 0;
        long long iv = 0;
        switch (v->type) {
        case FCM_REAL: rc = fcm_parse_double(s, &v->start_real); break;
        case FCM_INTEGER:
            rc = fcm_parse_int(s, INT_MIN, INT_MAX, &iv);
            v->start_int = (int)iv;
            break;
        case FCM_BOOLEAN: rc = fcm_parse_bool_attr(s, &v->start_int); break;
        case FCM_STRING:
            v->start_string = s;
            s = NULL;
            break;
        }
        if (rc != 0)
            fcm_seterr(err, errlen, "%s, line %ld: ScalarVariable '%s': start '%s' is not a valid %s",
                       md, line, v->name, s, fcm_type_name(v->type));
        free(s);
        if (rc != 0) return -1;
    }
    if (v->type == FCM_REAL || v->type == FCM_INTEGER) {
        const char *lim[2] = {"min", "max"};
        for (int k = 0; k < 2; k++) {
            s = fcm_attr(t, lim[k]);
            if (s == NULL) continue;
            double d = 0.0;
            rc = fcm_parse_double(s, &d);
            if (rc != 0)
                fcm_seterr(err, errlen, "%s, line %ld: ScalarVariable '%s': %s '%s' is not a number",
                           md, line, v->name, lim[k], s);
            free(s);
            if (rc != 0) return -1;
            if (k == 0) v->has_min = 1, v->min = d;
            else v->has_max = 1, v->max = d;
        }
    }
    return 0;
}

static int fcm_parse_model_description(fcm_fmu *fmu, char *err, size_t errlen)
{
    char *file = fcm_concat(fmu->dir, "/modelDescription.xml", NULL, NULL);
    char *md = fcm_concat("modelDescription.xml of '", fmu->path, "'", NULL); /* for messages */
    if (file == NULL || md == NULL) {
        free(md);
        free(file);
        fcm_seterr(err, errlen, "out of memory");
        return -1;
    }
    fcm_os_kind kind;
    if (fcm_os_stat(file, 1, &kind) != 0) {
        fcm_seterr(err, errlen, "FMU '%s' has no modelDescription.xml", fmu->path);
        free(md);
        free(file);
        return -1;
    }
    xmlDocPtr doc = xmlReadFile(file, NULL, XML_PARSE_NONET | XML_PARSE_NOERROR |
                                                XML_PARSE_NOWARNING);
    if (doc == NULL) {
        const xmlError *e = xmlGetLastError();
        char msg[512];
        snprintf(msg, sizeof msg, "%s", (e && e->message) ? e->message : "unknown error");
        size_t n = strlen(msg);
        while (n > 0 && (msg[n - 1] == '\n' || msg[n - 1] == ' ')) msg[--n] = '\0';
        fcm_seterr(err, errlen, "cannot read %s: line %d: %s", md, e ? e->line : 0, msg);
        free(md);
        free(file);
        return -1;
    }
    int rc = -1;
    xmlNodePtr root = xmlDocGetRootElement(doc);
    xmlNodePtr cs = NULL, de = NULL, mv = NULL;
    if (root == NULL || xmlStrcmp(root->name, BAD_CAST "fmiModelDescription") != 0) {
        fcm_seterr(err, errlen, "%s: root element is not fmiModelDescription", md);
        goto done;
    }
    fmu->fmi_version = fcm_attr(root, "fmiVersion");
    fmu->model_name = fcm_attr(root, "modelName");
    fmu->guid = fcm_attr(root, "guid");
    if (fmu->fmi_version == NULL || strncmp(fmu->fmi_version, "2.", 2) != 0) {
        fcm_seterr(err, errlen, "%s: fmiModelDescription/@fmiVersion is '%s', not 2.x", md,
                   fmu->fmi_version ? fmu->fmi_version : "(missing)");
        goto done;
    }
    if (fmu->guid == NULL) {
        fcm_seterr(err, errlen, "%s: fmiModelDescription has no guid", md);
        goto done;
    }
    cs = fcm_child(root, "CoSimulation");
    if (cs == NULL) {
        fcm_seterr(err, errlen, "%s: no CoSimulation element (not a co-simulation FMU)", md);
        goto done;
    }
    fmu->model_identifier = fcm_attr(cs, "modelIdentifier");
    if (fmu->model_identifier == NULL || fmu->model_identifier[0] == '\0' ||
        strchr(fmu->model_identifier, '/') != NULL) {
        fcm_seterr(err, errlen, "%s: CoSimulation/@modelIdentifier is missing or invalid", md);
        goto done;
    }
    if (fcm_flag(cs, "canGetAndSetFMUstate", &fmu->can_get_set_state, md, err, errlen) != 0 ||
        fcm_flag(cs, "canSerializeFMUstate", &fmu->can_serialize, md, err, errlen) != 0 ||
        fcm_flag(cs, "canHandleVariableCommunicationStepSize", &fmu->can_variable_step, md,
                 err, errlen) != 0)
        goto done;

    fmu->default_start = fmu->default_stop = fmu->default_step = fmu->default_tolerance = NAN;
    de = fcm_child(root, "DefaultExperiment");
    if (de != NULL) {
        fmu->has_default_experiment = 1;
        if (fcm_experiment_value(de, "startTime", &fmu->default_start, md, err, errlen) != 0 ||
            fcm_experiment_value(de, "stopTime", &fmu->default_stop, md, err, errlen) != 0 ||
            fcm_experiment_value(de, "stepSize", &fmu->default_step, md, err, errlen) != 0 ||
            fcm_experiment_value(de, "tolerance", &fmu->default_tolerance, md, err, errlen) !=
                0)
            goto done;
    }

    mv = fcm_child(root, "ModelVariables");
    if (mv == NULL) {
        fcm_seterr(err, errlen, "%s: no ModelVariables element", md);
        goto done;
    }
    size_t count = 0;
    for (xmlNodePtr c = mv->children; c != NULL; c = c->next)
        if (c->type == XML_ELEMENT_NODE && xmlStrcmp(c->name, BAD_CAST "ScalarVariable") == 0)
            count++;
    fmu->variables = calloc(count ? count : 1, sizeof *fmu->variables);
    if (fmu->variables == NULL) {
        fcm_seterr(err, errlen, "out of memory reading %s", md);
        goto done;
    }
    for (xmlNodePtr c = mv->children; c != NULL; c = c->next) {
        if (c->type != XML_ELEMENT_NODE || xmlStrcmp(c->name, BAD_CAST "ScalarVariable") != 0)
            continue;
        fcm_variable *v = &fmu->variables[fmu->n_variables++];
        if (fcm_parse_variable(c, v, md, err, errlen) != 0) goto done;
        for (size_t k = 0; k + 1 < fmu->n_variables; k++)
            if (strcmp(fmu->variables[k].name, v->name) == 0) {
                fcm_seterr(err, errlen, "%s, line %ld: ScalarVariable name '%s' appears twice", md,
                           xmlGetLineNo(c), v->name);
                goto done;
            }
    }
    rc = 0;
done:
    xmlFreeDoc(doc);
    free(md);
    free(file);
    return rc;
}

/* ------------------------------------------------------------------------ */
/* resource URI */

static char *fcm_file_uri(const char *abs_dir, const char *suffix)
{
    static const char hex[] = "0123456789ABCDEF";
    size_t n = strlen(abs_dir);
    char *s = malloc(8 + 3 * n + strlen(suffix) + 1);
    if (s == NULL) return NULL;
    size_t at = 0;
    memcpy(s, "file://", 7);
    at = 7;
    /* a Windows drive: file:///C:/... */
    int drive = n >= 2 && abs_dir[1] == ':' && abs_dir[0] != '/';
    if (drive) s[at++] = '/';
    for (size_t i = 0; i < n; i++) {
        unsigned char ch = (unsigned char)abs_dir[i];
        int safe = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                   (ch >= '0' && ch <= '9') || ch == '-' || ch == '_' || ch == '.' ||
                   ch == '~' || ch == '/' || (drive && i == 1);
        if (safe) {
            s[at++] = (char)ch;
        } else {
            s[at++] = '%';
            s[at++] = hex[ch >> 4];
            s[at++] = hex[ch & 15];
        }
    }
    strcpy(s + at, suffix);
    return s;
}

/* ------------------------------------------------------------------------ */
/* binary */

typedef struct {
    const char *symbol;
    size_t offset;
} fcm_symbol;

static const fcm_symbol fcm_symbols[] = {
#define FCM_SYMBOL(n) {"fmi2" #n, offsetof(fcm_fmi2, n)},
    FCM_FMI2_FUNCTIONS(FCM_SYMBOL)
#undef FCM_SYMBOL
};

static int fcm_load_binary(fcm_fmu *fmu, char *err, size_t errlen)
{
    fmu->binary = fcm_concat(fmu->dir, "/binaries/" FCM_PLATFORM "/", fmu->model_identifier,
                             FCM_LIBRARY_SUFFIX);
    if (fmu->binary == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        return -1;
    }
    fcm_os_kind kind;
    if (fcm_os_stat(fmu->binary, 1, &kind) != 0) {
        fcm_seterr(err, errlen, "FMU '%s' has no binaries/" FCM_PLATFORM "/%s" FCM_LIBRARY_SUFFIX,
                   fmu->path, fmu->model_identifier);
        return -1;
    }
    char why[512];
    fmu->handle = fcm_os_dlopen(fmu->binary, why, sizeof why);
    if (fmu->handle == NULL) {
        fcm_seterr(err, errlen, "cannot load binaries/" FCM_PLATFORM "/%s" FCM_LIBRARY_SUFFIX " of '%s': %s",
                   fmu->model_identifier, fmu->path, why);
        return -1;
    }
    for (size_t i = 0; i < sizeof fcm_symbols / sizeof fcm_symbols[0]; i++) {
        void *sym = fcm_os_dlsym(fmu->handle, fcm_symbols[i].symbol);
        if (sym == NULL) {
            fcm_seterr(err, errlen, "binaries/" FCM_PLATFORM "/%s" FCM_LIBRARY_SUFFIX " of '%s' does not export %s",
                       fmu->model_identifier, fmu->path, fcm_symbols[i].symbol);
            return -1;
        }
        memcpy((char *)&fmu->fmi + fcm_symbols[i].offset, &sym, sizeof sym);
    }
    const char *version = fmu->fmi.GetVersion();
    if (version == NULL || strcmp(version, "2.0") != 0) {
        fcm_seterr(err, errlen, "fmi2GetVersion of '%s' returns '%s', expected '%s'",
                   fmu->path, version ? version : "(null)", "2.0");
        return -1;
    }
    const char *platform = fmu->fmi.GetTypesPlatform();
    if (platform == NULL || strcmp(platform, fmi2TypesPlatform) != 0) {
        fcm_seterr(err, errlen, "fmi2GetTypesPlatform of '%s' returns '%s', expected '%s'",
                   fmu->path, platform ? platform : "(null)", fmi2TypesPlatform);
        return -1;
    }
    return 0;
}

/* ------------------------------------------------------------------------ */

void fcm_close(fcm_fmu *fmu)
{
    if (fmu == NULL) return;
    if (fmu->handle != NULL) fcm_os_dlclose(fmu->handle);
    free(fmu->resource_uri);
    free(fmu->binary);
    for (size_t i = fmu->n_variables; i-- > 0;) fcm_free_variable(&fmu->variables[i]);
    free(fmu->variables);
    free(fmu->model_identifier);
    free(fmu->guid);
    free(fmu->model_name);
    free(fmu->fmi_version);
    if (fmu->dir != NULL) {
        char err[FCM_ERRLEN];
        if (fcm_remove_tree(fmu->dir, err, sizeof err) != 0)
            fprintf(stderr, "fcm_close: %s\n", err);
    }
    free(fmu->dir);
    free(fmu->path);
    free(fmu);
}

int fcm_open(const char *path, fcm_fmu **out, char *err, size_t errlen)
{
    *out = NULL;
    if (path == NULL || path[0] == '\0') {
        fcm_seterr(err, errlen, "no FMU path given");
        return -1;
    }
    fcm_os_kind kind;
    if (fcm_os_stat(path, 1, &kind) != 0) {
        fcm_seterr(err, errlen, "cannot open FMU '%s': %s", path, strerror(errno));
        return -1;
    }
    if (kind != FCM_OS_FILE) {
        fcm_seterr(err, errlen, "FMU '%s' is not a regular file", path);
        return -1;
    }
    xmlInitParser();

    fcm_fmu *fmu = calloc(1, sizeof *fmu);
    if (fmu == NULL) {
        fcm_seterr(err, errlen, "out of memory opening '%s'", path);
        return -1;
    }
    fmu->path = strdup(path);
    if (fmu->path == NULL) {
        fcm_seterr(err, errlen, "out of memory opening '%s'", path);
        goto fail;
    }
    fmu->dir = fcm_make_temp_dir("fcm-fmu-", err, errlen);
    if (fmu->dir == NULL) goto fail;
    if (fcm_unzip(path, fmu->dir, err, errlen) != 0) goto fail;
    if (fcm_parse_model_description(fmu, err, errlen) != 0) goto fail;

    char *absdir = fcm_os_absolute(fmu->dir);
    if (absdir == NULL) {
        fcm_seterr(err, errlen, "cannot resolve '%s': %s", fmu->dir, strerror(errno));
        goto fail;
    }
    fmu->resource_uri = fcm_file_uri(absdir, "/resources/");
    free(absdir);
    if (fmu->resource_uri == NULL) {
        fcm_seterr(err, errlen, "out of memory");
        goto fail;
    }
    if (fcm_load_binary(fmu, err, errlen) != 0) goto fail;
    *out = fmu;
    return 0;
fail:
    fcm_close(fmu);
    return -1;
}

const fcm_variable *fcm_find(const fcm_fmu *fmu, const char *name)
{
    if (fmu == NULL || name == NULL) return NULL;
    for (size_t i = 0; i < fmu->n_variables; i++)
        if (strcmp(fmu->variables[i].name, name) == 0) return &fmu->variables[i];
    return NULL;
}

/* The edit distance of a and b, case-insensitive, a transposition of two
 * neighbours counting as one edit (optimal string alignment); `rows` holds
 * 3 (strlen(b) + 1) entries. */
static size_t fcm_distance(const char *a, const char *b, size_t *rows)
{
    size_t nb = strlen(b), na = strlen(a);
    size_t *prev2 = rows, *prev = rows + nb + 1, *cur = rows + 2 * (nb + 1);
    for (size_t j = 0; j <= nb; j++) prev[j] = j;
    for (size_t i = 1; i <= na; i++) {
        cur[0] = i;
        for (size_t j = 1; j <= nb; j++) {
            int ai = tolower((unsigned char)a[i - 1]), bj = tolower((unsigned char)b[j - 1]);
            size_t v = prev[j - 1] + (ai == bj ? 0 : 1);
            if (prev[j] + 1 < v) v = prev[j] + 1;
            if (cur[j - 1] + 1 < v) v = cur[j - 1] + 1;
            if (i > 1 && j > 1 && ai == tolower((unsigned char)b[j - 2]) &&
                tolower((unsigned char)a[i - 2]) == bj && prev2[j - 2] + 1 < v)
                v = prev2[j - 2] + 1;
            cur[j] = v;
        }
        size_t *t = prev2;
        prev2 = prev;
        prev = cur;
        cur = t;
    }
    return prev[nb];
}

void fcm_suggest_among(const char *name, const char *const *names, size_t count, char *buf, size_t len)
{
    if (len > 0) buf[0] = '\0';
    if (name == NULL || names == NULL || len == 0) return;
    size_t limit = strlen(name) / 3 > 2 ? strlen(name) / 3 : 2;
    size_t longest = 0;
    for (size_t i = 0; i < count; i++)
        if (strlen(names[i]) > longest) longest = strlen(names[i]);
    size_t *row = malloc(3 * (longest + 1) * sizeof *row);
    if (row == NULL) return;
    const char *pick[3] = {NULL, NULL, NULL};
    size_t dist[3] = {0, 0, 0}, n = 0;
    for (size_t i = 0; i < count; i++) {
        const char *v = names[i];
        size_t d = fcm_distance(name, v, row);
        if (d > limit) continue;
        /* insert by distance, list order among equals */
        size_t k = n < 3 ? n : 3;
        while (k > 0 && dist[k - 1] > d) k--;
        if (k == 3) continue;
        for (size_t m = (n < 3 ? n : 2); m > k; m--) {
            pick[m] = pick[m - 1];
            dist[m] = dist[m - 1];
        }
        pick[k] = v;
        dist[k] = d;
        if (n < 3) n++;
    }
    free(row);
    if (n == 0) return;
    size_t used = (size_t)snprintf(buf, len, "; did you mean '%s'", pick[0]);
    for (size_t k = 1; k < n && used < len; k++)
        used += (size_t)snprintf(buf + used, len - used, "%s'%s'", k + 1 == n ? " or " : ", ",
                                 pick[k]);
    if (used < len) snprintf(buf + used, len - used, "?");
}

void fcm_suggest(const fcm_fmu *fmu, const char *name, char *buf, size_t len)
{
    if (len > 0) buf[0] = '\0';
    if (fmu == NULL || fmu->n_variables == 0) return;
    const char **names = malloc(fmu->n_variables * sizeof *names);
    if (names == NULL) return;
    for (size_t i = 0; i < fmu->n_variables; i++) names[i] = fmu->variables[i].name;
    fcm_suggest_among(name, names, fmu->n_variables, buf, len);
    free(names);
}

int fcm_vr(const fcm_fmu *fmu, const char *name, fcm_type type, fmi2ValueReference *vr,
           char *err, size_t errlen)
{
    const fcm_variable *v = fcm_find(fmu, name);
    if (v == NULL) {
        char hint[512];
        fcm_suggest(fmu, name, hint, sizeof hint);
        fcm_seterr(err, errlen, "no variable '%s' in modelDescription.xml of '%s'%s", name,
                   fmu ? fmu->path : "(no FMU)", hint);
        return -1;
    }
    if (v->type != type) {
        fcm_seterr(err, errlen, "variable '%s' of '%s' is a %s, not a %s", name, fmu->path,
                   fcm_type_name(v->type), fcm_type_name(type));
        return -1;
    }
    *vr = v->vr;
    return 0;
}
