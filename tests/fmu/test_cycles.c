/* Load, instantiate, simulate, free and unload the FMU again and again, as
 * an importer that runs many studies in one process does: every cycle opens
 * the .fmu (unzip, parse, dlopen), runs 1 s, terminates, frees the instance
 * and closes (dlclose, temp dir removed). Every cycle's folder is gone after
 * it, and the process holds as many file descriptors after the last cycle
 * as after the first (Linux: /proc/self/fd). Run by ctest 10 times under
 * valgrind (when installed: no error and no leak) and 100 times without.
 *
 *   test_cycles FoilingCatamaran.fmu [cycles, default 100] */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "ft.h"

/* the process's open file descriptors (-1 where /proc is not there) */
static int openDescriptors(void)
{
    DIR *d = opendir("/proc/self/fd");
    if (!d) return -1;
    int n = 0;
    for (struct dirent *e; (e = readdir(d)) != NULL;) n += e->d_name[0] != '.';
    closedir(d);
    return n;
}

int main(int argc, char **argv)
{
    if (argc < 2) ft_fatal("usage: test_cycles FoilingCatamaran.fmu [cycles]");
    int cycles = argc > 2 ? atoi(argv[2]) : 100;
    fc_TestCounts t;
    fc_TestBegin(&t, "test_cycles");
    int fdsFirst = -1;
    for (int k = 0; k < cycles; k++) {
        fcm_fmu *fmu = ft_open(argv[1]);
        char dir[4096];
        snprintf(dir, sizeof dir, "%s", fmu->dir);
        ft_inst *in = ft_new(fmu, "cycle", fmi2CoSimulation, NULL, NULL, 0);
        CHECK_TRUE(&t, in->c != NULL, "cycle %d: fmi2Instantiate refused", k);
        if (in->c && ft_init(&t, in, 1.0) == 0) {
            fmi2ValueReference z = ft_vr(fmu, "position.z", FCM_REAL);
            double rec[20];
            ft_run_steps(&t, in, 0.0, 0.05, 20, &z, 1, rec);
            FT_STATUS(&t, fmu->fmi.Terminate(in->c), fmi2OK, "fmi2Terminate");
        }
        struct stat st;
        CHECK_TRUE(&t, stat(dir, &st) == 0, "cycle %d: the FMU's folder %s is not there while it is open", k,
                   dir);
        ft_free(&t, in);
        fcm_close(fmu);
        CHECK_TRUE(&t, stat(dir, &st) != 0, "cycle %d: %s is still there after fcm_close", k, dir);
        const int fds = openDescriptors();
        if (k == 0) fdsFirst = fds;
        else if (k == cycles - 1)
            CHECK_TRUE(&t, fds == fdsFirst, "%d open file descriptors after cycle 1, %d after cycle %d", fdsFirst,
                       fds, cycles);
    }
    printf("%d load-instantiate-simulate-free-unload cycles\n", cycles);
    return fc_TestFinish(&t);
}
