/* foilcat: the master's output files, written so that a failure never leaves
 * a part of one at its name (docs/usage.md#output-files).
 *
 * A file is written under a temporary name in its own folder, NAME.tmp-PID
 * (made with O_EXCL: never someone else's file), flushed to the device, and
 * renamed to NAME when complete (fcm_os_replace: one step, replacing an older
 * file there). Until then an older NAME is untouched; on any failure, or
 * when the run is stopped, the temporary file is removed. Only a process
 * killed outright (SIGKILL, a power loss) can leave NAME.tmp-PID behind, and
 * NAME is then untouched too. A NAME that is a symbolic link stands for the
 * file it leads to (the link stays). A NAME that exists and is neither a
 * regular file nor a folder (a device, a pipe, a terminal), or that is the
 * process's own standard output or error (/dev/stdout, `--out f > f`), is
 * written in place: it cannot be renamed over. */
#ifndef FCM_OUTFILE_H
#define FCM_OUTFILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
    const char *path; /* the name as given (for messages) */
    char *target;     /* the name the file gets: path, or the file its link leads to
                         (NULL when written in place) */
    char *tmp;        /* the temporary name; NULL: written in place */
    FILE *f;          /* where to write */
    int errnum;       /* errno of the first write that failed, 0 while none did */
} fcm_outfile;

/* Before a run: whether `path` can be written at the end of it (not a
 * folder; a new file can be made in its folder: one is made and removed at
 * once). Returns 0, or -1 with a reason naming `path`. */
int fcm_outfile_check(const char *path, char *err, size_t errlen);
/* Opens o->f for `path` (kept by pointer, not copied). Returns 0, or -1
 * with a reason (o then holds nothing). */
int fcm_outfile_open(fcm_outfile *o, const char *path, char *err, size_t errlen);
/* Whether a write to o->f has failed (its errno kept for the message):
 * call it after each row, and stop writing when it says so. */
int fcm_outfile_failed(fcm_outfile *o);
/* Completes the file: flush and sync, close, rename to its name. Returns 0,
 * or -1 with a reason naming the file (the temporary file then removed).
 * Either way o holds nothing after it. */
int fcm_outfile_commit(fcm_outfile *o, char *err, size_t errlen);
/* Drops the file: closed, the temporary file removed, its name untouched. */
void fcm_outfile_discard(fcm_outfile *o);

#endif
