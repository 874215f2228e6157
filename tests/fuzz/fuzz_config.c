/* foilcat fuzz target: the configuration loader (src/config.c) on arbitrary
 * bytes, through fc_ConfigLoadMemory (the reader behind fc_ConfigLoad).
 *
 * Properties checked besides "no crash, no leak, no undefined behaviour":
 * a refusal carries a message naming the source; an accepted configuration
 * passes fc_ConfigValidate again and has the invariants the model relies on
 * (finite resistance table of 2..FC_MAX_TABLE increasing points, whole
 * positive strip counts, the mesh path taken from the configuration's folder). */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "fc_internal.h"
#include "fuzz_check.h"

#define NAME "fuzzdir/yacht.xml"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const char dummy = '\0';
    if (size > (1u << 20)) return 0; /* bounded cost per input */
    FUZZ_NO_XML_STDERR();
    char err[FC_MESSAGE_MAX];
    err[0] = '\0';
    fc_Config *cfg = calloc(1, sizeof *cfg);
    if (!cfg) return 0;
    fc_Status st = fc_ConfigLoadMemory(NAME, size ? (const char *)data : &dummy, size, cfg, err, sizeof err);
    FUZZ_CHECK(memchr(err, '\0', sizeof err) != NULL);
    if (getenv("FUZZ_VERBOSE")) fprintf(stderr, "%s\n", st == FC_OK ? "accepted" : err);
    if (st != FC_OK) {
        FUZZ_CHECK(strncmp(err, NAME, strlen(NAME)) == 0);
    } else {
        const fc_HullForcesConfig *hf = &cfg->hullForces;
        FUZZ_CHECK(fc_ConfigValidate(cfg, err, sizeof err) == FC_OK);
        FUZZ_CHECK(strcmp(cfg->source, NAME) == 0);
        FUZZ_CHECK(hf->nResistance >= 2 && hf->nResistance <= FC_MAX_TABLE);
        for (int i = 0; i < hf->nResistance; i++) {
            FUZZ_CHECK(isfinite(hf->resistanceFn[i]) && hf->resistanceFn[i] > 0.0);
            FUZZ_CHECK(isfinite(hf->resistanceCT[i]) && hf->resistanceCT[i] >= 0.0);
            FUZZ_CHECK(i == 0 || hf->resistanceFn[i] > hf->resistanceFn[i - 1]);
        }
        FUZZ_CHECK(cfg->rudder.strips >= 1 && cfg->rudder.strips == cfg->rudder.stripsValue);
        FUZZ_CHECK(cfg->foil.strips >= 1 && cfg->foil.strips == cfg->foil.stripsValue);
        FUZZ_CHECK(cfg->meshFile[0] == '/' || strncmp(cfg->meshFile, "fuzzdir/", 8) == 0);
        FUZZ_CHECK(memchr(cfg->meshFile, '\0', sizeof cfg->meshFile) != NULL);
    }
    free(cfg);
    return 0;
}
