/* foilcat: the operating-system calls of the FMI importer (fcm_import),
 * POSIX or Windows, every path UTF-8 (through the wide API on Windows, so
 * that non-ASCII names work whatever the code page). Each returns 0 or -1
 * with errno set, unless it says otherwise. */
#ifndef FCM_FMI_OS_H
#define FCM_FMI_OS_H

#include <stddef.h>
#include <stdio.h>

/* The platform folder of an FMU's binaries and the extension of its library. */
#ifdef _WIN32
#define FCM_PLATFORM "win64"
#define FCM_LIBRARY_SUFFIX ".dll"
#else
#define FCM_PLATFORM "linux64"
#define FCM_LIBRARY_SUFFIX ".so"
#endif

/* What `path` is; with `follow` 0 a symbolic link (or a Windows reparse
 * point) is reported as a file, not as what it points to. */
typedef enum { FCM_OS_FILE, FCM_OS_DIR, FCM_OS_OTHER } fcm_os_kind;
int fcm_os_stat(const char *path, int follow, fcm_os_kind *kind);

FILE *fcm_os_fopen(const char *path, const char *mode);
int fcm_os_mkdir(const char *path); /* owner-only where the platform has modes */
int fcm_os_unlink(const char *path);
int fcm_os_rmdir(const char *path);

/* A file made for writing ("wb") that did not exist before: O_EXCL, so
 * NULL with errno EEXIST when `path` exists (of any kind); the permissions
 * of fopen (0666 less the umask; Windows: read and write). */
FILE *fcm_os_fopen_new(const char *path);
/* What was written to `f` flushed to the device: fflush, then fsync
 * (Windows: _commit), so that a rename after it never makes a name point to
 * a file whose data are still in the cache when the machine goes down. */
int fcm_os_sync(FILE *f);
/* Renames the file `from` to `to` in one step, replacing a file `to` if
 * there is one: rename (POSIX), MoveFileExW with MOVEFILE_REPLACE_EXISTING
 * and MOVEFILE_WRITE_THROUGH (Windows). Either `to` is the old file or it
 * is the new one, never a part of it. */
int fcm_os_replace(const char *from, const char *to);
/* `path` itself (a malloc'ed copy), or, when it is a symbolic link, the
 * file it leads to (realpath); NULL with errno set when a link cannot be
 * resolved or out of memory. Windows: always a copy. */
char *fcm_os_resolve_link(const char *path);
/* Whether `path` is the file this process has as its standard input,
 * output or error (/dev/stdout, /dev/fd/1, `--out f > f`); Windows: 0. */
int fcm_os_is_std_stream(const char *path);
/* The process's id (for temporary names). */
unsigned long fcm_os_pid(void);

/* The folder of temporary files ($TMPDIR or /tmp; Windows: GetTempPath),
 * malloc'ed, without a trailing separator; NULL if out of memory. */
char *fcm_os_temp_base(void);

/* mkdtemp: the trailing XXXXXX of `templ` replaced, the folder created. */
int fcm_os_mkdtemp(char *templ);

/* An absolute form of `path` with '/' separators (malloc'ed), or NULL. */
char *fcm_os_absolute(const char *path);

/* The entries of a folder, "." and ".." left out. fcm_os_readdir returns
 * NULL at the end (errno 0) or on an error (errno set). */
typedef struct fcm_os_dir fcm_os_dir;
fcm_os_dir *fcm_os_opendir(const char *path);
const char *fcm_os_readdir(fcm_os_dir *d);
int fcm_os_closedir(fcm_os_dir *d);

/* getline: one line of `f` (with its newline) into *line, grown as needed;
 * its length, or -1 at the end of the file or on an error. */
long fcm_os_getline(char **line, size_t *cap, FILE *f);

/* Shared libraries: dlopen (RTLD_LOCAL | RTLD_NOW) or LoadLibrary. On failure
 * NULL with the reason in err. */
void *fcm_os_dlopen(const char *path, char *err, size_t errlen);
void *fcm_os_dlsym(void *handle, const char *name);
void fcm_os_dlclose(void *handle);

/* The CPU time of this process in seconds (all its threads), NAN if the
 * platform does not tell: benchmarks time CPU, not wall time. */
double fcm_os_cpu_seconds(void);

#endif
