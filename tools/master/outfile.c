/* foilcat: output files written under a temporary name (see outfile.h). */
#include "outfile.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "fmi_import.h"
#include "fmi_os.h"

void fcm_outfile_discard(fcm_outfile *o)
{
    if (o->f != NULL) fclose(o->f);
    if (o->tmp != NULL) (void)fcm_os_unlink(o->tmp);
    free(o->tmp);
    free(o->target);
    memset(o, 0, sizeof *o);
}

/* Makes TARGET.tmp-PID (TARGET.tmp-PID-K when a file of that name is left
 * over from an earlier process with the same id) and opens it. */
static int fcm_outfile_make_tmp(fcm_outfile *o, char *err, size_t errlen)
{
    size_t n = strlen(o->target) + 64;
    o->tmp = malloc(n);
    if (o->tmp == NULL) {
        fcm_seterr(err, errlen, "out of memory for the name of '%s'", o->path);
        return -1;
    }
    unsigned long pid = fcm_os_pid();
    for (int k = 0; k < 100; k++) {
        if (k == 0) snprintf(o->tmp, n, "%s.tmp-%lu", o->target, pid);
        else snprintf(o->tmp, n, "%s.tmp-%lu-%d", o->target, pid, k);
        o->f = fcm_os_fopen_new(o->tmp);
        if (o->f != NULL) return 0;
        if (errno != EEXIST) break;
    }
    fcm_seterr(err, errlen, "cannot write '%s': cannot make the temporary file '%s' in its "
               "folder: %s", o->path, o->tmp, strerror(errno));
    free(o->tmp);
    o->tmp = NULL; /* not ours: not to be removed */
    return -1;
}

/* What `path` names: -1 a folder (error set), 1 written in place (a
 * device, a pipe, this process's own standard output or error), 0 a
 * regular file or none yet. */
static int fcm_outfile_kind(const char *path, char *err, size_t errlen)
{
    fcm_os_kind kind;
    if (fcm_os_stat(path, 1, &kind) != 0) return 0;
    if (kind == FCM_OS_DIR) {
        fcm_seterr(err, errlen, "cannot write '%s': it is a folder", path);
        return -1;
    }
    return kind == FCM_OS_OTHER || fcm_os_is_std_stream(path);
}

/* The temporary file of a regular file (or a new one) `path`. */
static int fcm_outfile_open_tmp(fcm_outfile *o, const char *path, char *err, size_t errlen)
{
    o->target = fcm_os_resolve_link(path);
    if (o->target == NULL) {
        fcm_seterr(err, errlen, "cannot write '%s': %s", path,
                   errno == ENOMEM ? "out of memory"
                                   : "a symbolic link to a file that cannot be reached");
        return -1;
    }
    if (fcm_outfile_make_tmp(o, err, errlen) != 0) {
        fcm_outfile_discard(o);
        return -1;
    }
    return 0;
}

int fcm_outfile_open(fcm_outfile *o, const char *path, char *err, size_t errlen)
{
    memset(o, 0, sizeof *o);
    o->path = path;
    int kind = fcm_outfile_kind(path, err, errlen);
    if (kind < 0) return -1;
    if (kind == 0) return fcm_outfile_open_tmp(o, path, err, errlen);
    o->f = fcm_os_fopen(path, "wb");
    if (o->f == NULL) {
        fcm_seterr(err, errlen, "cannot write '%s': %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

int fcm_outfile_check(const char *path, char *err, size_t errlen)
{
    /* in place: not opened now (a pipe's reader would see its end) */
    int kind = fcm_outfile_kind(path, err, errlen);
    if (kind != 0) return kind < 0 ? -1 : 0;
    fcm_outfile o;
    memset(&o, 0, sizeof o);
    o.path = path;
    if (fcm_outfile_open_tmp(&o, path, err, errlen) != 0) return -1;
    fcm_outfile_discard(&o);
    return 0;
}

int fcm_outfile_failed(fcm_outfile *o)
{
    if (o->errnum == 0 && ferror(o->f)) o->errnum = errno != 0 ? errno : EIO;
    return o->errnum != 0;
}

int fcm_outfile_commit(fcm_outfile *o, char *err, size_t errlen)
{
    int e = 0;
    if (fcm_outfile_failed(o)) e = o->errnum;
    else if ((o->tmp != NULL ? fcm_os_sync(o->f) : fflush(o->f)) != 0) e = errno ? errno : EIO;
    FILE *f = o->f;
    o->f = NULL;
    if (fclose(f) != 0 && e == 0) e = errno ? errno : EIO;
    if (e != 0) {
        if (o->tmp != NULL)
            fcm_seterr(err, errlen, "cannot write '%s': %s (its temporary file removed, '%s' "
                       "left as it was)", o->path, strerror(e), o->path);
        else
            fcm_seterr(err, errlen, "cannot write '%s': %s", o->path, strerror(e));
        fcm_outfile_discard(o);
        return -1;
    }
    if (o->tmp != NULL && fcm_os_replace(o->tmp, o->target) != 0) {
        fcm_seterr(err, errlen, "cannot write '%s': renaming '%s' to it failed: %s (the "
                   "temporary file removed)", o->path, o->tmp, strerror(errno));
        fcm_outfile_discard(o);
        return -1;
    }
    free(o->tmp);
    o->tmp = NULL; /* renamed: nothing to remove */
    fcm_outfile_discard(o);
    return 0;
}
