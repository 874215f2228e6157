/* foilcat: the yacht configuration (resources/yacht.xml), read with libxml2.
 *
 * The file is a tree of groups whose leaves each hold one value with a `unit`
 * attribute. Every leaf of the schema below is required; an unknown element,
 * a duplicate, an attribute other than a leaf's unit (and a table row's fn),
 * a missing or wrong unit, a number not in decimal notation (numbers.h) or a
 * value out of range is an error naming the file, the line and the element. */
#include <limits.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/encoding.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include "fc_internal.h"

#define DEG (3.14159265358979323846 / 180.0)

typedef enum { LEAF_NUMBER, LEAF_BOOLEAN, LEAF_PATH, LEAF_TABLE } LeafKind;

typedef struct {
    const char *path;  /* below the root <yacht>, '/'-separated */
    LeafKind kind;
    const char *unit;  /* canonical unit of the value stored */
    double min, max;   /* accepted range, in the canonical unit */
    size_t offset;     /* into fc_Config: a double, a bool (LEAF_BOOLEAN) or a char[FC_PATH_MAX] (LEAF_PATH) */
} Leaf;

#define NUM(path, unit, lo, hi, member) {path, LEAF_NUMBER, unit, lo, hi, offsetof(fc_Config, member)}
#define BOOL(path, member) {path, LEAF_BOOLEAN, NULL, 0, 0, offsetof(fc_Config, member)}
#define PATH(path, member) {path, LEAF_PATH, NULL, 0, 0, offsetof(fc_Config, member)}
/* a repeated <point fn="..." unit="...">value</point>: the resistance table */
#define TABLE(path, unit, lo, hi) {path, LEAF_TABLE, unit, lo, hi, 0}
#define COMPONENT(name, id)                                                                    \
    NUM(name "/mass", "kg", 0.0, 1e6, component[id].mass),                                   \
    NUM(name "/x", "m", -100.0, 100.0, component[id].cg[0]),                                 \
    NUM(name "/y", "m", -100.0, 100.0, component[id].cg[1]),                                 \
    NUM(name "/z", "m", -100.0, 100.0, component[id].cg[2]),                                 \
    NUM(name "/Ixx", "kg.m2", 0.0, 1e9, component[id].inertia[0]),                           \
    NUM(name "/Iyy", "kg.m2", 0.0, 1e9, component[id].inertia[1]),                           \
    NUM(name "/Izz", "kg.m2", 0.0, 1e9, component[id].inertia[2]),                           \
    NUM(name "/Ixz", "kg.m2", -1e9, 1e9, component[id].inertia[3])
#define ACTUATOR(name, id)                                                                     \
    NUM("actuators/" name "/min", "rad", -1.5707963267948966, 0.0, actuator[id].min),        \
    NUM("actuators/" name "/max", "rad", 0.0, 1.5707963267948966, actuator[id].max),         \
    NUM("actuators/" name "/rate", "rad/s", 1e-3, 100.0, actuator[id].rate),                 \
    NUM("actuators/" name "/timeConstant", "s", 1e-4, 10.0, actuator[id].timeConstant)
#define GAINS(name, unit, member)                                                              \
    NUM("controllers/" name "/gain", unit, 0.0, 1e4, member.gain),                           \
    NUM("controllers/" name "/derivativeTime", "s", 0.0, 100.0, member.derivativeTime)

static const Leaf SCHEMA[] = {
    NUM("environment/waterDensity", "kg/m3", 900.0, 1100.0, env.waterDensity),
    NUM("environment/airDensity", "kg/m3", 0.5, 2.0, env.airDensity),
    NUM("environment/gravity", "m/s2", 9.0, 10.5, env.gravity),
    NUM("environment/waterDepth", "m", 0.0, 1e5, env.waterDepth),
    NUM("environment/waterViscosity", "m2/s", 1e-7, 1e-4, env.waterViscosity),
    PATH("mesh/file", meshFile),
    NUM("dimensions/length", "m", 1.0, 100.0, length),
    NUM("dimensions/width", "m", 0.1, 100.0, width),
    NUM("dimensions/draft", "m", 0.01, 10.0, draft),
    COMPONENT("hull", FC_COMPONENT_HULL),
    COMPONENT("wing", FC_COMPONENT_WING),
    COMPONENT("crew", FC_COMPONENT_CREW),
    NUM("crew/hikingY", "m", 0.0, 100.0, crewHikingY),
    BOOL("addedMass/enabled", addedMassEnabled),
    NUM("addedMass/surge", "kg", 0.0, 1e7, addedMass[0]),
    NUM("addedMass/sway", "kg", 0.0, 1e7, addedMass[1]),
    NUM("addedMass/heave", "kg", 0.0, 1e7, addedMass[2]),
    NUM("addedMass/roll", "kg.m2", 0.0, 1e9, addedMass[3]),
    NUM("addedMass/pitch", "kg.m2", 0.0, 1e9, addedMass[4]),
    NUM("addedMass/yaw", "kg.m2", 0.0, 1e9, addedMass[5]),
    NUM("damping/heaveRatio", "1", 0.0, 10.0, damping.ratio[0]),
    NUM("damping/rollRatio", "1", 0.0, 10.0, damping.ratio[1]),
    NUM("damping/pitchRatio", "1", 0.0, 10.0, damping.ratio[2]),
    NUM("damping/heaveQuadratic", "N.s2/m2", 0.0, 1e9, damping.quadratic[0]),
    NUM("damping/rollQuadratic", "N.m.s2/rad2", 0.0, 1e12, damping.quadratic[1]),
    NUM("damping/pitchQuadratic", "N.m.s2/rad2", 0.0, 1e12, damping.quadratic[2]),
    BOOL("damping/wettedWeighting", damping.wettedWeighting),
    ACTUATOR("rudder", FC_ACT_RUDDER),
    ACTUATOR("rake", FC_ACT_RAKE),
    ACTUATOR("tfoil", FC_ACT_TFOIL),
    ACTUATOR("wing", FC_ACT_WING),
    GAINS("heading", "rad/rad", heading),
    GAINS("rideHeight", "rad/m", rideHeight),
    GAINS("pitch", "rad/rad", pitch),
    NUM("controllers/rideHeight/setPointRate", "m/s", 1e-4, 100.0, rideHeightRate),
    NUM("propulsion/speedTimeConstant", "s", 1e-3, 1000.0, speedTimeConstant),
    NUM("hullForces/referenceX", "m", -100.0, 100.0, hullForces.refX),
    NUM("hullForces/referenceZ", "m", -10.0, 10.0, hullForces.refZ),
    NUM("hullForces/spacing", "m", 0.0, 100.0, hullForces.spacing),
    NUM("hullForces/Xvv", "1", -100.0, 100.0, hullForces.Xvv),
    NUM("hullForces/Yv", "1", -100.0, 100.0, hullForces.Yv),
    NUM("hullForces/Yvvv", "1", -1000.0, 1000.0, hullForces.Yvvv),
    NUM("hullForces/Nv", "1", -100.0, 100.0, hullForces.Nv),
    NUM("hullForces/Nvvv", "1", -1000.0, 1000.0, hullForces.Nvvv),
    NUM("hullForces/Yr", "1", -100.0, 100.0, hullForces.Yr),
    NUM("hullForces/Nr", "1", -100.0, 100.0, hullForces.Nr),
    BOOL("hullForces/yawTerms", hullForces.yawTerms),
    NUM("hullForces/modelLength", "m", 0.1, 1000.0, hullForces.modelLength),
    NUM("hullForces/modelDraft", "m", 0.001, 100.0, hullForces.modelDraft),
    NUM("hullForces/resistance/modelWettedSurface", "m2", 1e-3, 1e5, hullForces.modelWettedSurface),
    NUM("hullForces/resistance/modelWaterDensity", "kg/m3", 900.0, 1100.0, hullForces.modelWaterDensity),
    NUM("hullForces/resistance/modelViscosity", "m2/s", 1e-7, 1e-4, hullForces.modelViscosity),
    NUM("hullForces/resistance/formFactor", "1", 1.0, 2.0, hullForces.formFactor),
    NUM("hullForces/resistance/waterlineLength", "m", 0.1, 1000.0, hullForces.waterlineLength),
    TABLE("hullForces/resistance/point", "N", 0.0, 1e9),
    NUM("rudder/x", "m", -100.0, 100.0, rudder.x),
    NUM("rudder/y", "m", 0.0, 100.0, rudder.y),
    NUM("rudder/rootZ", "m", -10.0, 10.0, rudder.rootZ),
    NUM("rudder/span", "m", 0.01, 10.0, rudder.span),
    NUM("rudder/chord", "m", 0.01, 10.0, rudder.chord),
    NUM("rudder/strips", "1", 1.0, 200.0, rudder.stripsValue),
    NUM("rudder/section/liftSlope", "1/rad", 0.1, 10.0, rudder.section.liftSlope),
    NUM("rudder/section/stallAngle", "rad", 0.01, 1.0, rudder.section.stallAngle),
    NUM("rudder/section/cd0", "1", 0.0, 1.0, rudder.section.cd0),
    NUM("rudder/section/oswald", "1", 0.1, 1.0, rudder.section.oswald),
    NUM("sail/x", "m", -100.0, 100.0, sail.ce[0]),
    NUM("sail/y", "m", -100.0, 100.0, sail.ce[1]),
    NUM("sail/z", "m", 0.0, 200.0, sail.ce[2]),
    NUM("sail/area", "m2", 0.01, 10000.0, sail.area),
    NUM("sail/span", "m", 0.1, 200.0, sail.span),
    NUM("sail/section/liftSlope", "1/rad", 0.1, 10.0, sail.section.liftSlope),
    NUM("sail/section/stallAngle", "rad", 0.01, 1.0, sail.section.stallAngle),
    NUM("sail/section/cd0", "1", 0.0, 1.0, sail.section.cd0),
    NUM("sail/section/oswald", "1", 0.1, 1.0, sail.section.oswald),
    NUM("controllers/wing/angleOfAttack", "rad", -0.5, 0.5, wingControl.angleOfAttack),
    NUM("controllers/wing/speedGain", "rad.s/m", 0.0, 10.0, wingControl.speedGain),
    NUM("controllers/wing/rollGain", "rad/rad", 0.0, 100.0, wingControl.rollGain),
    NUM("controllers/wing/minAngleOfAttack", "rad", -0.5, 0.5, wingControl.minAngle),
    NUM("controllers/wing/maxAngleOfAttack", "rad", -0.5, 0.8, wingControl.maxAngle),
    NUM("foils/x", "m", -100.0, 100.0, foil.x),
    NUM("foils/y", "m", 0.0, 100.0, foil.y),
    NUM("foils/rootZ", "m", -10.0, 10.0, foil.rootZ),
    NUM("foils/L/shaftLength", "m", 0.01, 10.0, foil.shaftLength),
    NUM("foils/L/shaftChord", "m", 0.01, 10.0, foil.shaftChord),
    NUM("foils/L/tipSpan", "m", 0.01, 10.0, foil.tipSpan),
    NUM("foils/L/tipChord", "m", 0.01, 10.0, foil.tipChord),
    NUM("foils/V/span", "m", 0.01, 10.0, foil.vSpan),
    NUM("foils/V/chord", "m", 0.01, 10.0, foil.vChord),
    NUM("foils/V/dihedral", "rad", 0.0, 1.5, foil.vDihedral),
    NUM("foils/incidence", "rad", -0.3, 0.3, foil.incidence),
    NUM("foils/tfoil/span", "m", 0.01, 10.0, foil.tfoilSpan),
    NUM("foils/tfoil/chord", "m", 0.01, 10.0, foil.tfoilChord),
    NUM("foils/strips", "1", 1.0, 200.0, foil.stripsValue),
    NUM("foils/section/liftSlope", "1/rad", 0.1, 10.0, foil.section.liftSlope),
    NUM("foils/section/stallAngle", "rad", 0.01, 1.0, foil.section.stallAngle),
    NUM("foils/section/cd0", "1", 0.0, 1.0, foil.section.cd0),
    NUM("foils/section/oswald", "1", 0.1, 1.0, foil.section.oswald),
};
#define NLEAF (sizeof SCHEMA / sizeof SCHEMA[0])

/* Other spellings of a unit: value in `unit` times factor = value in `canonical`. */
typedef struct {
    const char *canonical, *unit;
    double factor;
} UnitAlias;

static const UnitAlias ALIASES[] = {
    {"rad", "deg", DEG},
    {"1/rad", "1/deg", 1.0 / DEG},
    {"rad/s", "deg/s", DEG},
    {"rad/rad", "deg/deg", 1.0},
    {"rad.s/m", "deg.s/m", DEG},
    {"kg.m2", "t.m2", 1000.0},
    {"kg", "t", 1000.0},
};

typedef struct {
    const char *file;
    char *err;
    size_t errSize;
    bool seen[NLEAF];
    long line[NLEAF]; /* where each leaf was read, for the checks after the walk */
    fc_Config *cfg;
    double *numberOut; /* where a number goes instead of its member (table rows) */
    fc_NumberFormat num; /* numbers in the C notation whatever the locale */
} LoadCtx;

static const Leaf *findLeaf(const char *path, size_t *index)
{
    for (size_t i = 0; i < NLEAF; i++)
        if (strcmp(SCHEMA[i].path, path) == 0) {
            *index = i;
            return &SCHEMA[i];
        }
    return NULL;
}

/* true if some leaf lives below `path` (so that path names a group) */
static bool isGroup(const char *path)
{
    size_t n = strlen(path);
    for (size_t i = 0; i < NLEAF; i++)
        if (strncmp(SCHEMA[i].path, path, n) == 0 && SCHEMA[i].path[n] == '/') return true;
    return false;
}

static bool hasElementChildren(xmlNode *node)
{
    for (xmlNode *c = node->children; c; c = c->next)
        if (c->type == XML_ELEMENT_NODE) return true;
    return false;
}

static bool isXmlSpace(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

/* s without the XML white space around it: its start, its length in *len */
static const char *trimmed(const char *s, size_t *len)
{
    while (isXmlSpace(*s)) s++;
    size_t n = strlen(s);
    while (n > 0 && isXmlSpace(s[n - 1])) n--;
    *len = n;
    return s;
}

/* The attributes the configuration defines: unit="..." on a value element
 * and, on a row of the resistance table, fn="..."; none on a group (an
 * element that holds elements: <yacht>, <rudder>, <environment>). Any other
 * is a mistake that would otherwise go unread: scale="1000", a misspelt fn,
 * <rudder chord="0.3"> for a <chord> element. `path` names the element as
 * messages do ("" for the root). */
static bool knownAttributes(LoadCtx *ctx, xmlNode *node, const char *path, bool value)
{
    for (xmlAttr *a = node->properties; a; a = a->next) {
        const char *name = (const char *)a->name;
        if (value && a->ns == NULL &&
            (strcmp(name, "unit") == 0 || (ctx->numberOut && strcmp(name, "fn") == 0)))
            continue;
        const char *prefix = a->ns && a->ns->prefix ? (const char *)a->ns->prefix : "";
        const char *colon = prefix[0] ? ":" : "";
        const long line = (long)xmlGetLineNo(node);
        if (value) {
            fc_SetError(ctx->err, ctx->errSize,
                        "%s:%ld: element <%s>: unknown attribute '%s%s%s' (only unit=\"...\"%s)", ctx->file, line,
                        path, prefix, colon, name, ctx->numberOut ? " and fn=\"...\"" : "");
            return false;
        }
        /* a value given as an attribute of its group: say where it belongs */
        char child[256];
        size_t index = 0;
        int n = snprintf(child, sizeof child, "%s%s%s", path, path[0] ? "/" : "", name);
        const bool isChild = !prefix[0] && n > 0 && (size_t)n < sizeof child &&
                             (findLeaf(child, &index) != NULL || isGroup(child));
        fc_SetError(ctx->err, ctx->errSize,
                    "%s:%ld: element <%s>: unknown attribute '%s%s%s' (a group of elements takes no attributes%s%s%s)",
                    ctx->file, line, path[0] ? path : "yacht", prefix, colon, name,
                    isChild ? "; <" : "", isChild ? child : "", isChild ? "> is an element of its own" : "");
        return false;
    }
    return true;
}

static bool parseLeaf(LoadCtx *ctx, xmlNode *node, const Leaf *leaf)
{
    long line = xmlGetLineNo(node);
    if (!knownAttributes(ctx, node, leaf->path, true)) return false;
    xmlChar *text = xmlNodeGetContent(node);
    xmlChar *unit = xmlGetProp(node, (const xmlChar *)"unit");
    bool ok = false;
    size_t len = 0;
    const char *s = trimmed(text ? (const char *)text : "", &len);
    char value[FC_PATH_MAX];
    if (len >= sizeof value) { /* never cut silently: a shorter path or number would be another one */
        fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s>: value longer than %zu characters", ctx->file, line,
                    leaf->path, sizeof value - 1);
        goto done;
    }
    memcpy(value, s, len);
    value[len] = '\0';

    if (leaf->kind == LEAF_PATH) {
        /* a relative path is taken from the configuration file's folder */
        char *dst = (char *)ctx->cfg + leaf->offset;
        const char *slash = strrchr(ctx->file, '/');
        int n;
        if (value[0] == '\0') {
            fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s> is empty", ctx->file, line, leaf->path);
            goto done;
        }
        if (value[0] == '/' || !slash)
            n = snprintf(dst, FC_PATH_MAX, "%s", value);
        else
            n = snprintf(dst, FC_PATH_MAX, "%.*s/%s", (int)(slash - ctx->file), ctx->file, value);
        if (n < 0 || n >= FC_PATH_MAX) {
            fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s>: path too long", ctx->file, line, leaf->path);
            goto done;
        }
        ok = true;
        goto done;
    }
    if (leaf->kind == LEAF_BOOLEAN) {
        bool b;
        if (strcmp(value, "true") == 0)
            b = true;
        else if (strcmp(value, "false") == 0)
            b = false;
        else {
            fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s>: '%s' is not true or false", ctx->file, line,
                        leaf->path, value);
            goto done;
        }
        *(bool *)((char *)ctx->cfg + leaf->offset) = b;
        ok = true;
        goto done;
    }

    double factor = 0.0;
    if (!unit) {
        fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s> has no unit attribute (expected unit=\"%s\")",
                    ctx->file, line, leaf->path, leaf->unit);
        goto done;
    }
    if (strcmp((const char *)unit, leaf->unit) == 0) factor = 1.0;
    for (size_t i = 0; factor == 0.0 && i < sizeof ALIASES / sizeof ALIASES[0]; i++)
        if (strcmp(ALIASES[i].canonical, leaf->unit) == 0 && strcmp(ALIASES[i].unit, (const char *)unit) == 0)
            factor = ALIASES[i].factor;
    if (factor == 0.0) {
        fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s> has unit \"%s\", expected \"%s\"", ctx->file,
                    line, leaf->path, (const char *)unit, leaf->unit);
        goto done;
    }
    double v = 0.0;
    const fc_NumberStatus read = fc_ReadNumber(&ctx->num, value, len, &v);
    if (read != FC_NUMBER_OK) {
        fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s>: '%s' %s", ctx->file, line, leaf->path, value,
                    fc_NumberProblem(read));
        goto done;
    }
    v *= factor;
    if (v < leaf->min || v > leaf->max) {
        const char *u = strcmp(leaf->unit, "1") == 0 ? "" : leaf->unit; /* a count or a ratio: no unit */
        fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s>: %g%s%s is outside [%g, %g]%s%s", ctx->file, line,
                    leaf->path, v, u[0] ? " " : "", u, leaf->min, leaf->max, u[0] ? " " : "", u);
        goto done;
    }
    *(ctx->numberOut ? ctx->numberOut : (double *)((char *)ctx->cfg + leaf->offset)) = v;
    ok = true;
done:
    xmlFree(unit);
    xmlFree(text);
    return ok;
}

/* <point fn="0.30" unit="N">12.77</point>: one row of the resistance table,
 * Froude numbers strictly increasing. */
static bool parseTablePoint(LoadCtx *ctx, xmlNode *node, const Leaf *leaf)
{
    long line = xmlGetLineNo(node);
    fc_HullForcesConfig *hf = &ctx->cfg->hullForces;
    xmlChar *fnText = xmlGetProp(node, (const xmlChar *)"fn");
    bool ok = false;
    double fn = 0.0;
    size_t len = 0;
    const char *s = fnText ? trimmed((const char *)fnText, &len) : NULL;
    const fc_NumberStatus read = s ? fc_ReadNumber(&ctx->num, s, len, &fn) : FC_NUMBER_MALFORMED;
    if (!fnText) {
        fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s> needs a positive Froude number in fn=\"...\"",
                    ctx->file, line, leaf->path);
    } else if (read != FC_NUMBER_OK) {
        fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s>: fn '%.*s' %s", ctx->file, line, leaf->path,
                    (int)len, s, fc_NumberProblem(read));
    } else if (!(fn > 0.0)) {
        fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s>: fn %g is not a positive Froude number", ctx->file,
                    line, leaf->path, fn);
    } else if (hf->nResistance >= FC_MAX_TABLE) {
        fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s>: more than %d points", ctx->file, line, leaf->path,
                    FC_MAX_TABLE);
    } else if (hf->nResistance > 0 && !(fn > hf->resistanceFn[hf->nResistance - 1])) {
        fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s>: fn %g does not increase", ctx->file, line,
                    leaf->path, fn);
    } else {
        Leaf value = *leaf;
        value.kind = LEAF_NUMBER;
        double rt = 0.0;
        ctx->numberOut = &rt;
        ok = parseLeaf(ctx, node, &value);
        ctx->numberOut = NULL;
        if (ok) {
            hf->resistanceFn[hf->nResistance] = fn;
            hf->resistanceCT[hf->nResistance] = rt; /* R_T [N] until converted */
            hf->nResistance++;
        }
    }
    xmlFree(fnText);
    return ok;
}

/* The line of the deepest element of `path` (a/b/c) present below root:
 * where a missing element belongs (its group's line, else the root's). */
static long presentLine(xmlNode *root, const char *path)
{
    xmlNode *at = root;
    const char *p = path;
    for (;;) {
        const char *slash = strchr(p, '/');
        if (!slash) break; /* the last component is the missing element itself */
        size_t n = (size_t)(slash - p);
        xmlNode *child = NULL;
        for (xmlNode *c = at->children; c && !child; c = c->next)
            if (c->type == XML_ELEMENT_NODE && strlen((const char *)c->name) == n &&
                strncmp((const char *)c->name, p, n) == 0)
                child = c;
        if (!child) break;
        at = child;
        p = slash + 1;
    }
    return (long)xmlGetLineNo(at);
}

static bool walk(LoadCtx *ctx, xmlNode *parent, const char *prefix)
{
    for (xmlNode *node = parent->children; node; node = node->next) {
        if (node->type == XML_TEXT_NODE) {
            if (!xmlIsBlankNode(node)) {
                fc_SetError(ctx->err, ctx->errSize, "%s:%ld: unexpected text inside <%s>", ctx->file,
                            (long)xmlGetLineNo(node), prefix[0] ? prefix : "yacht");
                return false;
            }
            continue;
        }
        if (node->type != XML_ELEMENT_NODE) continue; /* comments */
        if (node->ns && node->ns->href &&
            (xmlStrcmp(node->ns->href, (const xmlChar *)"http://www.w3.org/2001/XInclude") == 0 ||
             xmlStrcmp(node->ns->href, (const xmlChar *)"http://www.w3.org/2003/XInclude") == 0)) {
            fc_SetError(ctx->err, ctx->errSize,
                        "%s:%ld: <%s%s%s> inside <%s>: XInclude is not supported (a configuration is one "
                        "self-contained file)",
                        ctx->file, (long)xmlGetLineNo(node), node->ns->prefix ? (const char *)node->ns->prefix : "",
                        node->ns->prefix ? ":" : "", (const char *)node->name, prefix[0] ? prefix : "yacht");
            return false;
        }
        char path[256];
        int n = snprintf(path, sizeof path, "%s%s%s", prefix, prefix[0] ? "/" : "", (const char *)node->name);
        if (n < 0 || (size_t)n >= sizeof path) {
            fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element path too long", ctx->file, (long)xmlGetLineNo(node));
            return false;
        }
        size_t index = 0;
        const Leaf *leaf = findLeaf(path, &index);
        if (leaf && leaf->kind == LEAF_TABLE && !hasElementChildren(node)) {
            ctx->seen[index] = true;
            if (!parseTablePoint(ctx, node, leaf)) return false;
        } else if (leaf && !hasElementChildren(node)) {
            if (ctx->seen[index]) {
                fc_SetError(ctx->err, ctx->errSize, "%s:%ld: element <%s> appears twice", ctx->file,
                            (long)xmlGetLineNo(node), path);
                return false;
            }
            ctx->seen[index] = true;
            ctx->line[index] = (long)xmlGetLineNo(node);
            if (!parseLeaf(ctx, node, leaf)) return false;
        } else if (!leaf && isGroup(path)) {
            if (!knownAttributes(ctx, node, path, false) || !walk(ctx, node, path)) return false;
        } else {
            fc_SetError(ctx->err, ctx->errSize, "%s:%ld: unknown element <%s>", ctx->file, (long)xmlGetLineNo(node),
                        path);
            return false;
        }
    }
    return true;
}

/* The parser's internal-subset handler: records the DOCTYPE's line and stops. */
typedef struct {
    int seen;
    long line;
} DoctypeStop;

static void refuseDoctype(void *ctx, const xmlChar *name, const xmlChar *externalID, const xmlChar *systemID)
{
    (void)name, (void)externalID, (void)systemID;
    xmlParserCtxtPtr parser = ctx;
    DoctypeStop *stop = parser->_private;
    stop->seen = 1;
    stop->line = parser->input ? (long)parser->input->line : 1L;
    xmlStopParser(parser);
}

fc_Status fc_ConfigLoad(const char *path, fc_Config *out, char *err, size_t errSize)
{
    if (!path || !path[0]) {
        fc_SetError(err, errSize, "no configuration file given");
        return FC_ERROR;
    }
    /* The file is read here, not by libxml2's I/O layer, which reports a
     * missing file on stderr. */
    size_t size = 0;
    char *text = fc_ReadFile(path, "configuration", FC_CONFIG_MAX_BYTES, &size, err, errSize);
    if (!text) return FC_ERROR;
    fc_Status status = fc_ConfigLoadMemory(path, text, size, out, err, errSize);
    free(text);
    return status;
}

fc_Status fc_ConfigLoadMemory(const char *path, const char *text, size_t size, fc_Config *out, char *err,
                              size_t errSize)
{
    if (!path || !path[0]) path = "configuration";
    if (!text) {
        fc_SetError(err, errSize, "%s: no configuration text", path);
        return FC_ERROR;
    }
    if (size > FC_CONFIG_MAX_BYTES) { /* bounded before parsing (fc_ConfigLoad's read refuses it already) */
        fc_SetError(err, errSize, "%s: the configuration is %llu bytes, over the limit of %llu bytes (%llu MiB) for a "
                    "configuration", path, (unsigned long long)size, (unsigned long long)FC_CONFIG_MAX_BYTES,
                    (unsigned long long)(FC_CONFIG_MAX_BYTES >> 20));
        return FC_ERROR;
    }
    fc_Config *cfg = calloc(1, sizeof *cfg);
    LoadCtx *ctx = calloc(1, sizeof *ctx);
    xmlParserCtxtPtr parser = xmlNewParserCtxt();
    xmlDocPtr doc = NULL;
    fc_Status status = FC_ERROR;
    if (!cfg || !ctx || !parser) {
        fc_SetError(err, errSize, "%s: out of memory", path);
        goto done;
    }
    ctx->file = path;
    ctx->err = err;
    ctx->errSize = errSize;
    ctx->cfg = cfg;
    fc_NumberFormatCurrent(&ctx->num);

    /* Parse errors stay in the context (NOERROR, NOWARNING): the FMU must
     * not write to the importer's stderr. The file is read as UTF-8 whatever
     * it declares (IGNORE_ENC): libxml2 reports a failed conversion from
     * another encoding on stderr, outside the context (found by fuzzing).
     * A byte-order mark or first bytes of UTF-16/32 or EBCDIC would still
     * make libxml2 convert, so such a file is refused here. (Naming "UTF-8"
     * as the encoding instead crashes libxml2 2.9.14 when an allocation of
     * its encoding switch fails: found by fmu.test_alloc_fail.) */
    const unsigned char *head = (const unsigned char *)text;
    xmlCharEncoding enc = size >= 4 ? xmlDetectCharEncoding(head, 4) : XML_CHAR_ENCODING_NONE;
    if (enc != XML_CHAR_ENCODING_NONE && enc != XML_CHAR_ENCODING_UTF8) {
        fc_SetError(err, errSize, "%s:1: cannot read the configuration: not UTF-8 (its first bytes are %s)", path,
                    xmlGetCharEncodingName(enc) ? xmlGetCharEncodingName(enc) : "another encoding");
        goto done;
    }
    /* No document type declaration at all: the parser stops at its start,
     * before an internal subset could declare an entity (whose expansion in
     * a value or an attribute amplifies a small file into gigabytes) or an
     * external one could be named. Without a DTD, an entity reference other
     * than the five predefined ones is a well-formedness error. */
    DoctypeStop stop = {0, 0};
    parser->_private = &stop;
    parser->sax->internalSubset = refuseDoctype;
    doc = xmlCtxtReadMemory(parser, text, (int)size, path, NULL,
                            XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_IGNORE_ENC);
    if (stop.seen) {
        fc_SetError(err, errSize,
                    "%s:%ld: cannot read the configuration: a document type declaration (<!DOCTYPE ...>) is not "
                    "accepted (no DTD, no entity declarations: a configuration is plain elements and values)",
                    path, stop.line);
        goto done;
    }
    if (!doc) {
        const xmlError *e = xmlCtxtGetLastError(parser);
        if (e && e->message) {
            char msg[512];
            snprintf(msg, sizeof msg, "%s", e->message);
            size_t l = strlen(msg);
            while (l > 0 && (msg[l - 1] == '\n' || msg[l - 1] == ' ')) msg[--l] = '\0';
            for (char *p = msg; *p; p++) /* one line: libxml2 puts the offending bytes on a second */
                if (*p == '\n') *p = ' ';
            /* the declared encoding is ignored (see above): say so when the file names another */
            char declared[32] = "";
            const size_t head = size < 200 ? size : 200; /* the XML declaration; text is not terminated */
            for (size_t i = 0; i + 10 < head; i++) {
                if (memcmp(text + i, "encoding=", 9) != 0 || (text[i + 9] != '"' && text[i + 9] != '\'')) continue;
                size_t k = 0;
                for (size_t j = i + 10; j < head && text[j] != text[i + 9] && k + 1 < sizeof declared; j++)
                    declared[k++] = text[j];
                declared[k] = '\0';
                break;
            }
            if (e->code == XML_ERR_UNDECLARED_ENTITY || e->code == XML_WAR_UNDECLARED_ENTITY)
                fc_SetError(err, errSize,
                            "%s:%d: cannot read the configuration: %s (only the predefined entities &lt; &gt; &amp; "
                            "&apos; &quot; and character references are accepted)",
                            path, e->line, msg);
            else if (declared[0] && xmlStrcasecmp((const xmlChar *)declared, (const xmlChar *)"UTF-8") != 0)
                fc_SetError(err, errSize,
                            "%s:%d: cannot read the configuration: %s (configurations are read as UTF-8; this "
                            "file declares %s)",
                            path, e->line, msg, declared);
            else
                fc_SetError(err, errSize, "%s:%d: cannot read the configuration: %s", path, e->line, msg);
        } else {
            fc_SetError(err, errSize, "%s: cannot read the configuration", path);
        }
        goto done;
    }
    xmlNode *root = xmlDocGetRootElement(doc);
    if (!root || strcmp((const char *)root->name, "yacht") != 0) {
        fc_SetError(err, errSize, "%s:%ld: the root element must be <yacht>", path, root ? (long)xmlGetLineNo(root) : 1L);
        goto done;
    }
    if (!knownAttributes(ctx, root, "", false) || !walk(ctx, root, "")) goto done;
    for (size_t i = 0; i < NLEAF; i++)
        if (!ctx->seen[i]) {
            fc_SetError(err, errSize, "%s:%ld: element <%s> is missing", path, presentLine(root, SCHEMA[i].path),
                        SCHEMA[i].path);
            goto done;
        }
    snprintf(cfg->source, sizeof cfg->source, "%s", path);
    {
        /* R_T of the model [N] -> C_T = R_T / (1/2 rho S U^2), U = Fn sqrt(g L) */
        fc_HullForcesConfig *hf = &cfg->hullForces;
        if (hf->nResistance < 2) {
            fc_SetError(err, errSize, "%s: <hullForces/resistance> needs at least two points", path);
            goto done;
        }
        for (int i = 0; i < hf->nResistance; i++) {
            double U = hf->resistanceFn[i] * sqrt(cfg->env.gravity * hf->modelLength);
            hf->resistanceCT[i] /= 0.5 * hf->modelWaterDensity * hf->modelWettedSurface * U * U;
        }
        cfg->rudder.strips = (int)cfg->rudder.stripsValue;
        cfg->foil.strips = (int)cfg->foil.stripsValue;
        const struct {
            const char *leaf;
            int strips;
            double value;
        } counts[2] = {{"rudder/strips", cfg->rudder.strips, cfg->rudder.stripsValue},
                       {"foils/strips", cfg->foil.strips, cfg->foil.stripsValue}};
        for (int k = 0; k < 2; k++) {
            if ((double)counts[k].strips == counts[k].value) continue;
            size_t index = 0;
            findLeaf(counts[k].leaf, &index);
            fc_SetError(err, errSize, "%s:%ld: element <%s>: %g is not a whole number of strips", path,
                        ctx->line[index], counts[k].leaf, counts[k].value);
            goto done;
        }
    }
    if (fc_ConfigValidate(cfg, err, errSize) != FC_OK) goto done;
    *out = *cfg;
    status = FC_OK;
done:
    if (doc) xmlFreeDoc(doc);
    if (parser) xmlFreeParserCtxt(parser);
    free(ctx);
    free(cfg);
    return status;
}

fc_Status fc_ConfigValidate(const fc_Config *cfg, char *err, size_t errSize)
{
    const char *file = cfg->source[0] ? cfg->source : "configuration";
    fc_MassProperties mp = fc_MassCompose(cfg->component, FC_COMPONENT_COUNT);
    if (!(mp.mass > 0.0)) {
        fc_SetError(err, errSize, "%s: the total mass of hull, wing and crew must be positive", file);
        return FC_ERROR;
    }
    fc_RigidBody rb;
    double none[6] = {0};
    if (!fc_RigidBodyInit(&rb, &mp, cfg->addedMassEnabled ? cfg->addedMass : none)) {
        fc_SetError(err, errSize, "%s: the composite inertia about G is not positive definite", file);
        return FC_ERROR;
    }
    static const char *const actuatorName[FC_ACT_COUNT] = {"rudder", "rake", "tfoil", "wing"};
    for (int i = 0; i < FC_ACT_COUNT; i++)
        if (!(cfg->actuator[i].min < cfg->actuator[i].max)) {
            fc_SetError(err, errSize,
                        "%s: <actuators/%s/min> (%g rad) must be below <actuators/%s/max> (%g rad)", file, actuatorName[i], cfg->actuator[i].min, actuatorName[i], cfg->actuator[i].max);
            return FC_ERROR;
        }
    return FC_OK;
}
