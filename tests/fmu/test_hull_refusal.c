/* The FMU refuses a bad hull mesh instead of running with it: fmi2Instantiate
 * returns NULL, naming the mesh file and the problem, when the default
 * configuration's mesh is broken (empty, truncated binary, open, flipped, in
 * millimetres: its message points at the units);
 * and fmi2SetString of `config` to a configuration with a broken mesh is an
 * fmi2Error that keeps the previous configuration, with which the instance
 * still initialises and runs. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "ft.h"

static void copyFile(const char *from, const char *to)
{
    FILE *in = fopen(from, "rb"), *out = fopen(to, "wb");
    if (!in || !out) ft_fatal("cannot copy '%s' to '%s': %s", from, to, strerror(errno));
    char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, in)) > 0)
        if (fwrite(buf, 1, n, out) != n) ft_fatal("cannot write '%s'", to);
    fclose(in);
    fclose(out);
}

static void writeText(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (!f || fputs(text, f) < 0) ft_fatal("cannot write '%s'", path);
    fclose(f);
}

/* a file of `size` bytes with the beginning of `from` */
static void writePrefix(const char *from, const char *to, long size)
{
    FILE *in = fopen(from, "rb"), *out = fopen(to, "wb");
    if (!in || !out) ft_fatal("cannot copy '%s'", from);
    for (long i = 0; i < size; i++) {
        int ch = fgetc(in);
        if (ch == EOF) break;
        fputc(ch, out);
    }
    fclose(in);
    fclose(out);
}

/* a binary STL with every coordinate times `factor` (a mesh in other units) */
static void writeScaled(const char *from, const char *to, float factor)
{
    FILE *in = fopen(from, "rb"), *out = fopen(to, "wb");
    if (!in || !out) ft_fatal("cannot copy '%s'", from);
    unsigned char head[84], facet[50];
    if (fread(head, 1, sizeof head, in) != sizeof head) ft_fatal("'%s' is not a binary STL", from);
    fwrite(head, 1, sizeof head, out);
    while (fread(facet, 1, sizeof facet, in) == sizeof facet) {
        for (int k = 3; k < 12; k++) { /* the three vertices after the normal, little-endian floats */
            float v;
            memcpy(&v, facet + 4 * k, sizeof v);
            v *= factor;
            memcpy(facet + 4 * k, &v, sizeof v);
        }
        fwrite(facet, 1, sizeof facet, out);
    }
    fclose(in);
    fclose(out);
}

/* one outward-facing triangle: every edge open */
static const char *OPEN_STL = "solid open\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                              "   vertex 0 1 0\n  endloop\n endfacet\nendsolid open\n";

/* a tetrahedron with every facet turned inward */
static const char *FLIPPED_STL =
    "solid flipped\n"
    " facet normal 0 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\n"
    " facet normal 0 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 0 1\n   vertex 1 0 0\n  endloop\n endfacet\n"
    " facet normal 0 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 1 0\n   vertex 0 0 1\n  endloop\n endfacet\n"
    " facet normal 0 0 0\n  outer loop\n   vertex 1 0 0\n   vertex 0 0 1\n   vertex 0 1 0\n  endloop\n endfacet\n"
    "endsolid flipped\n";

typedef struct {
    const char *what;
    const char *problem; /* expected in the message */
} BadMesh;

int main(int argc, char **argv)
{
    if (argc != 2) ft_fatal("usage: test_hull_refusal FoilingCatamaran.fmu");
    fc_TestCounts t;
    fc_TestBegin(&t, "test_hull_refusal");
    fcm_fmu *fmu = ft_open(argv[1]);
    char err[512];
    char *dir = fcm_make_temp_dir("foilcat-hull-", err, sizeof err);
    if (!dir) ft_fatal("%s", err);
    char res[4096], good[4096], goodCfg[4096], stl[4200], cfg[4200], uri[4300];
    snprintf(res, sizeof res, "%s/resources", dir);
    snprintf(good, sizeof good, "%s/resources/hull.stl", fmu->dir);
    snprintf(goodCfg, sizeof goodCfg, "%s/resources/yacht.xml", fmu->dir);
    if (mkdir(res, 0700) != 0) ft_fatal("mkdir '%s': %s", res, strerror(errno));
    snprintf(stl, sizeof stl, "%s/hull.stl", res);
    snprintf(cfg, sizeof cfg, "%s/yacht.xml", res);
    snprintf(uri, sizeof uri, "file://%s/", res);
    copyFile(goodCfg, cfg);

    const BadMesh cases[] = {
        {"empty", "empty"},
        {"truncated", "truncated"},
        {"open", "open edge"},
        {"flipped", "flipped"},
        /* the shipped hull in millimetres: no equilibrium, and the message says why */
        {"millimetres", "the mesh's length is 13450 m, but <dimensions/length> says 13.45 m: is the mesh in metres?"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        fc_TestCase(&t, cases[i].what);
        if (strcmp(cases[i].what, "empty") == 0) writeText(stl, "");
        if (strcmp(cases[i].what, "truncated") == 0) writePrefix(good, stl, 84 + 50 * 10 + 7);
        if (strcmp(cases[i].what, "open") == 0) writeText(stl, OPEN_STL);
        if (strcmp(cases[i].what, "flipped") == 0) writeText(stl, FLIPPED_STL);
        if (strcmp(cases[i].what, "millimetres") == 0) writeScaled(good, stl, 1000.0f);

        /* the default configuration's mesh is broken: no instance */
        ft_inst *in = ft_new(fmu, "bad-mesh", fmi2CoSimulation, NULL, uri, 0);
        CHECK_TRUE(&t, in->c == NULL, "fmi2Instantiate accepted a %s hull mesh", cases[i].what);
        CHECK_TRUE(&t, ft_log_contains(&in->log, "hull.stl") && ft_log_contains(&in->log, cases[i].problem),
                 "the message names hull.stl and '%s': %s", cases[i].problem, in->log.text);
        ft_free(&t, in);

        /* a good instance refuses to switch to it and keeps its configuration */
        in = ft_new(fmu, "good", fmi2CoSimulation, NULL, NULL, 0);
        if (!in->c) ft_fatal("the FMU's own resources were refused: %s", in->log.text);
        fmi2ValueReference vr = ft_vr(fmu, "config", FCM_STRING);
        fmi2String value = cfg;
        FT_STATUS(&t, fmu->fmi.SetString(in->c, &vr, 1, &value), fmi2Error, "fmi2SetString(config, bad mesh)");
        CHECK_TRUE(&t, ft_log_contains(&in->log, "hull.stl"), "the refusal names hull.stl: %s", in->log.text);
        if (ft_init(&t, in, 1.0) == 0) {
            fmi2String now = NULL;
            FT_STATUS(&t, fmu->fmi.GetString(in->c, &vr, 1, &now), fmi2OK, "fmi2GetString(config)");
            CHECK_TRUE(&t, now && strcmp(now, "yacht.xml") == 0, "config kept: '%s'", now ? now : "(null)");
            fmi2ValueReference z = ft_vr(fmu, "position.z", FCM_REAL);
            double rec[10];
            if (ft_run_steps(&t, in, 0.0, 0.1, 10, &z, 1, rec) == 0)
                CHECK_TRUE(&t, rec[9] > 1.0 && rec[9] < 3.0, "the kept yacht floats (z of G %g m)", rec[9]);
        }
        ft_free(&t, in);
    }
    if (fcm_remove_tree(dir, err, sizeof err) != 0) ft_fatal("%s", err);
    free(dir);
    fcm_close(fmu);
    return fc_TestFinish(&t);
}
