/* The yacht configuration loader: the default file loads with its units
 * converted, and every kind of bad file gives an error that names the file,
 * the line and the element, leaving the caller's configuration untouched. */
#include <unistd.h>

#include "check.h"
#include "fc_internal.h"

static char *readAll(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) {
        free(s);
        s = NULL;
    }
    if (s) s[n] = '\0';
    fclose(f);
    return s;
}

/* text with the first occurrence of `from` replaced by `to` */
static char *replaced(const char *text, const char *from, const char *to)
{
    const char *at = strstr(text, from);
    if (!at) return NULL;
    size_t n = strlen(text) - strlen(from) + strlen(to);
    char *out = malloc(n + 1);
    size_t head = (size_t)(at - text);
    memcpy(out, text, head);
    strcpy(out + head, to);
    strcat(out, at + strlen(from));
    return out;
}

static int lineOf(const char *text, const char *what)
{
    const char *at = strstr(text, what);
    int line = 1;
    for (const char *p = text; p && at && p < at; p++)
        if (*p == '\n') line++;
    return line;
}

/* Loads a mutated copy; expects FC_ERROR with every fragment in the message.
 * `from` and `to` may hold two replacements separated by '|'. */
static void expectError(fc_TestCounts *c, const char *base, const char *from, const char *to,
                        const char *fragments[], int nfrag, bool wantLine)
{
    char f1[256], t1[256];
    const char *f2 = strchr(from, '|'), *t2 = strchr(to, '|');
    snprintf(f1, sizeof f1, "%.*s", f2 ? (int)(f2 - from) : (int)strlen(from), from);
    snprintf(t1, sizeof t1, "%.*s", t2 ? (int)(t2 - to) : (int)strlen(to), to);
    char *text = replaced(base, f1, t1);
    if (text && f2 && t2) {
        char *again = replaced(text, f2 + 1, t2 + 1);
        free(text);
        text = again;
    }
    from = f1;
    to = t1;
    CHECK_TRUE(c, text != NULL, "mutation target '%s' found", from);
    if (!text) return;
    char path[] = "/tmp/foilcat_test_config_XXXXXX";
    int fd = mkstemp(path);
    FILE *f = fdopen(fd, "w");
    fputs(text, f);
    fclose(f);
    fc_Config cfg;
    memset(&cfg, 0x5a, sizeof cfg);
    fc_Config before = cfg;
    char err[1024] = "";
    fc_Status st = fc_ConfigLoad(path, &cfg, err, sizeof err);
    CHECK_TRUE(c, st == FC_ERROR, "'%s' -> '%s' is refused", from, to);
    CHECK_TRUE(c, strstr(err, path) != NULL, "message names the file: %s", err);
    for (int i = 0; i < nfrag; i++)
        CHECK_TRUE(c, strstr(err, fragments[i]) != NULL, "message has '%s': %s", fragments[i], err);
    if (wantLine) {
        char at[64];
        snprintf(at, sizeof at, ":%d:", lineOf(text, to[0] ? to : from));
        CHECK_TRUE(c, strstr(err, at) != NULL, "message has the line %s: %s", at, err);
    }
    CHECK_TRUE(c, memcmp(&cfg, &before, sizeof cfg) == 0, "configuration untouched");
    printf("refused as expected: %s\n", err);
    unlink(path);
    free(text);
}

int main(void)
{
    fc_TestCounts c = {0};
    char err[1024];
    fc_Config cfg;
    CHECK_TRUE(&c, fc_ConfigLoad(FC_TEST_CONFIG, &cfg, err, sizeof err) == FC_OK, "default loads: %s", err);
    CHECK_NEAR(&c, cfg.actuator[FC_ACT_RUDDER].max, 35.0 * 3.14159265358979323846 / 180.0, 1e-15, "deg -> rad");
    CHECK_NEAR(&c, cfg.actuator[FC_ACT_RUDDER].rate, 30.0 * 3.14159265358979323846 / 180.0, 1e-15,
               "deg/s -> rad/s");
    CHECK_NEAR(&c, cfg.component[FC_COMPONENT_HULL].mass, 1400.0, 0.0, "hull mass (Table 2)");
    CHECK_NEAR(&c, cfg.heading.gain, 4.0, 0.0, "heading gain (Table 1)");
    CHECK_TRUE(&c, !cfg.addedMassEnabled && cfg.damping.wettedWeighting, "booleans read");

    char *base = readAll(FC_TEST_CONFIG);
    CHECK_TRUE(&c, base != NULL, "read %s", FC_TEST_CONFIG);
    if (!base) return fc_TestFinish(&c);

    const char *missing[] = {"<environment/gravity>", "missing"};
    expectError(&c, base, "<gravity unit=\"m/s2\">9.81</gravity>", "", missing, 2, false);
    /* a missing element is placed at its group's line, not at <yacht>'s */
    {
        char line[32];
        snprintf(line, sizeof line, ":%d:", lineOf(base, "<environment>"));
        const char *missingAt[] = {"<environment/gravity> is missing", line};
        expectError(&c, base, "<gravity unit=\"m/s2\">9.81</gravity>", "", missingAt, 2, false);
        snprintf(line, sizeof line, ":%d:", lineOf(base, "<rudder>\n    <x unit")); /* the rudder, not its actuator */
        const char *missingRudder[] = {"<rudder/chord> is missing", line};
        expectError(&c, base, "<chord unit=\"m\">0.22</chord>", "", missingRudder, 2, false);
    }
    /* an attribute the reader does not know is refused, not ignored */
    const char *attribute[] = {"<rudder/chord>", "unknown attribute 'scale'"};
    expectError(&c, base, "<chord unit=\"m\">0.22</chord>", "<chord unit=\"m\" scale=\"1000\">0.22</chord>", attribute,
                2, true);
    const char *rowAttribute[] = {"<hullForces/resistance/point>", "unknown attribute 'fm'"};
    expectError(&c, base, "<point fn=", "<point fm=\"0.1\" fn=", rowAttribute, 2, true);
    /* ... and so is any attribute of a group (an element that holds
     * elements), the root's too: a value given as its group's attribute,
     * <rudder chord="0.3">, would otherwise be read from the <chord> element
     * below it with the attribute silently ignored */
    const char *groupAttribute[] = {"element <rudder>: unknown attribute 'chord'", "takes no attributes",
                                    "<rudder/chord> is an element of its own"};
    expectError(&c, base, "<rudder>\n    <x unit", "<rudder chord=\"0.3\">\n    <x unit", groupAttribute, 3, true);
    const char *nestedAttribute[] = {"element <rudder/section>: unknown attribute 'profile'", "takes no attributes"};
    expectError(&c, base, "<section>", "<section profile=\"NACA0012\">", nestedAttribute, 2, true);
    const char *envAttribute[] = {"element <environment>: unknown attribute 'units'"};
    expectError(&c, base, "<environment>", "<environment units=\"SI\">", envAttribute, 1, true);
    const char *tableAttribute[] = {"element <hullForces/resistance>: unknown attribute 'scale'"};
    expectError(&c, base, "<resistance>", "<resistance scale=\"0.5\">", tableAttribute, 1, true);
    const char *rootAttribute[] = {"element <yacht>: unknown attribute 'version'"};
    expectError(&c, base, "<yacht>", "<yacht version=\"2\">", rootAttribute, 1, true);
    const char *nsAttribute[] = {"element <mesh>: unknown attribute 'xml:lang'"};
    expectError(&c, base, "<mesh>", "<mesh xml:lang=\"en\">", nsAttribute, 1, true);

    /* numbers in decimal notation only: C's hexadecimal notation, inf and
     * nan are refused, naming the element and the text (strtod reads them) */
    const char *hex[] = {"<environment/gravity>", "'0x1.39p3' is in hexadecimal notation"};
    expectError(&c, base, "<gravity unit=\"m/s2\">9.81</gravity>", "<gravity unit=\"m/s2\">0x1.39p3</gravity>", hex, 2,
                true);
    const char *infinite[] = {"<rudder/chord>", "'inf' is not a finite number"};
    expectError(&c, base, "<chord unit=\"m\">0.22</chord>", "<chord unit=\"m\">inf</chord>", infinite, 2, true);
    const char *infinity[] = {"<environment/waterDepth>", "'-Infinity' is not a finite number"};
    expectError(&c, base, "<waterDepth unit=\"m\">0</waterDepth>", "<waterDepth unit=\"m\">-Infinity</waterDepth>",
                infinity, 2, true);
    const char *beyond[] = {"<environment/waterDepth>", "'1e999' is beyond the range of a double"};
    expectError(&c, base, "<waterDepth unit=\"m\">0</waterDepth>", "<waterDepth unit=\"m\">1e999</waterDepth>", beyond,
                2, true);
    const char *fnHex[] = {"<hullForces/resistance/point>", "fn '0x1.8p-2' is in hexadecimal notation"};
    expectError(&c, base, "<point fn=\"0.18\"", "<point fn=\"0x1.8p-2\"", fnHex, 2, true);
    const char *fnNan[] = {"<hullForces/resistance/point>", "fn 'NaN' is not a finite number"};
    expectError(&c, base, "<point fn=\"0.24\"", "<point fn=\"NaN\"", fnNan, 2, true);
    const char *fnNegative[] = {"<hullForces/resistance/point>", "fn -0.18 is not a positive Froude number"};
    expectError(&c, base, "<point fn=\"0.18\"", "<point fn=\"-0.18\"", fnNegative, 2, true);
    /* decimal forms are read, and white space around a Froude number is
     * ignored as around a value */
    {
        char *text =
            replaced(base, "<gravity unit=\"m/s2\">9.81</gravity>", "<gravity unit=\"m/s2\">+981e-2</gravity>");
        char *again = text ? replaced(text, "<point fn=\"0.18\"", "<point fn=\" 0.18\t\"") : NULL;
        char *third = again ? replaced(again, "<chord unit=\"m\">0.22</chord>", "<chord unit=\"m\">.22</chord>") : NULL;
        fc_Config mine;
        CHECK_TRUE(&c, third && fc_ConfigLoadMemory("forms.xml", third, strlen(third), &mine, err, sizeof err) == FC_OK,
                   "+981e-2, fn=\" 0.18\\t\" and .22 are read: %s", err);
        if (third) {
            CHECK_TRUE(&c, mine.env.gravity == 9.81 && mine.rudder.chord == 0.22 &&
                               mine.hullForces.resistanceFn[0] == 0.18 &&
                               mine.hullForces.nResistance == cfg.hullForces.nResistance &&
                               mine.hullForces.resistanceCT[0] == cfg.hullForces.resistanceCT[0],
                       "the values of the shipped file's 9.81, 0.22 and fn 0.18");
        }
        free(third);
        free(again);
        free(text);
    }
    /* a fractional count of strips: the element, its line and the value */
    const char *strips[] = {"<rudder/strips>", "8.5 is not a whole number"};
    expectError(&c, base, "<strips unit=\"1\">8</strips>", "<strips unit=\"1\">8.5</strips>", strips, 2, true);
    /* a count out of range reads as a number, without a unit "1" after it */
    const char *count[] = {"<rudder/strips>: 0 is outside [1, 200]"};
    expectError(&c, base, "<strips unit=\"1\">8</strips>", "<strips unit=\"1\">0</strips>", count, 1, true);
    const char *malformed[] = {"cannot read"};
    expectError(&c, base, "</environment>", "", malformed, 1, false);
    const char *range[] = {"<environment/waterDensity>", "outside"};
    expectError(&c, base, "<waterDensity unit=\"kg/m3\">1025</waterDensity>",
                "<waterDensity unit=\"kg/m3\">10</waterDensity>", range, 2, true);
    const char *unknown[] = {"unknown element", "<environment/gravityy>"};
    expectError(&c, base, "<gravity unit=\"m/s2\">9.81</gravity>", "<gravityy unit=\"m/s2\">9.81</gravityy>",
                unknown, 2, true);
    const char *unit[] = {"<environment/gravity>", "m/s2", "\"m/s\""};
    expectError(&c, base, "<gravity unit=\"m/s2\">9.81</gravity>", "<gravity unit=\"m/s\">9.81</gravity>", unit, 3,
                true);
    const char *nounit[] = {"<environment/gravity>", "no unit"};
    expectError(&c, base, "<gravity unit=\"m/s2\">9.81</gravity>", "<gravity>9.81</gravity>", nounit, 2, true);
    const char *notNumber[] = {"<environment/gravity>", "'9.8x1' is not a number"};
    expectError(&c, base, "<gravity unit=\"m/s2\">9.81</gravity>", "<gravity unit=\"m/s2\">9.8x1</gravity>", notNumber,
                2, true);
    const char *nan[] = {"<environment/gravity>", "'nan' is not a finite number"};
    expectError(&c, base, "<gravity unit=\"m/s2\">9.81</gravity>", "<gravity unit=\"m/s2\">nan</gravity>", nan, 2,
                true);
    const char *twice[] = {"<environment/gravity>", "twice"};
    expectError(&c, base, "<gravity unit=\"m/s2\">9.81</gravity>",
                "<gravity unit=\"m/s2\">9.81</gravity><gravity unit=\"m/s2\">9.81</gravity>", twice, 2, true);
    const char *boolean[] = {"<addedMass/enabled>", "true or false"};
    expectError(&c, base, "<enabled>false</enabled>", "<enabled>no</enabled>", boolean, 2, true);
    const char *root[] = {"root element"};
    expectError(&c, base, "<yacht>|</yacht>", "<boat>|</boat>", root, 1, false);
    const char *limits[] = {"<actuators/rudder/min> (0 rad) must be below <actuators/rudder/max> (0 rad)"};
    expectError(&c, base, "<min unit=\"deg\">-35</min>|<max unit=\"deg\">35</max>",
                "<min unit=\"deg\">0</min>|<max unit=\"deg\">0</max>", limits, 1, false);

    /* a value longer than the reader's buffer: refused, not cut (9.81 followed
     * by 5000 zeros would have been read as 9.81 with its tail cut off) */
    {
        char longValue[5100];
        int k = snprintf(longValue, sizeof longValue, "<gravity unit=\"m/s2\">9.81");
        memset(longValue + k, '0', 5000);
        snprintf(longValue + k + 5000, sizeof longValue - (size_t)(k + 5000), "</gravity>");
        char *text = replaced(base, "<gravity unit=\"m/s2\">9.81</gravity>", longValue);
        CHECK_TRUE(&c, text != NULL, "gravity element found");
        if (text) {
            memset(&cfg, 0, sizeof cfg);
            CHECK_TRUE(&c, fc_ConfigLoadMemory("long.xml", text, strlen(text), &cfg, err, sizeof err) == FC_ERROR,
                       "a 5004-character value is refused");
            CHECK_TRUE(&c, strstr(err, "long.xml:18:") != NULL && strstr(err, "<environment/gravity>") != NULL &&
                               strstr(err, "value longer than") != NULL,
                       "the message names the file, the element and the cause: %s", err);
            free(text);
        }
    }

    /* a file that declares another encoding is read as UTF-8; a byte that is
     * not UTF-8 there is refused on one line that says so */
    const char latin[] = "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<yacht>\xb0</yacht>\n";
    memset(&cfg, 0, sizeof cfg);
    CHECK_TRUE(&c, fc_ConfigLoadMemory("latin.xml", latin, sizeof latin - 1, &cfg, err, sizeof err) == FC_ERROR,
               "a Latin-1 byte is refused");
    CHECK_TRUE(&c, strstr(err, "latin.xml:2:") != NULL && strstr(err, "declares ISO-8859-1") != NULL &&
                       strchr(err, '\n') == NULL,
               "one line naming the file and the declared encoding: %s", err);

    /* a UTF-16 file (byte-order mark FF FE, then "<?"): refused with the
     * encoding named, before libxml2 would convert it */
    const char utf16[] = "\xff\xfe<\0?\0x\0m\0l\0";
    memset(&cfg, 0, sizeof cfg);
    CHECK_TRUE(&c, fc_ConfigLoadMemory("utf16.xml", utf16, sizeof utf16 - 1, &cfg, err, sizeof err) == FC_ERROR,
               "a UTF-16 file is refused");
    CHECK_TRUE(&c, strstr(err, "utf16.xml:1:") != NULL && strstr(err, "not UTF-8") != NULL &&
                       strstr(err, "UTF-16") != NULL,
               "the message names the file and the encoding: %s", err);

    memset(&cfg, 0, sizeof cfg);
    CHECK_TRUE(&c, fc_ConfigLoad("/nonexistent/yacht.xml", &cfg, err, sizeof err) == FC_ERROR, "missing file");
    CHECK_TRUE(&c, strstr(err, "/nonexistent/yacht.xml") != NULL, "names the missing file: %s", err);
    free(base);
    return fc_TestFinish(&c);
}
