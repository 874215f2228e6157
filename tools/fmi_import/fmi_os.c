/* foilcat: the operating-system calls of the FMI importer (see fmi_os.h). */
#if !defined(_WIN32) && !defined(_XOPEN_SOURCE)
#define _XOPEN_SOURCE 700 /* realpath (an X/Open extension of POSIX) */
#endif
#include "fmi_os.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <fcntl.h>
#include <sys/stat.h>

#ifdef _WIN32
#include <direct.h>
#include <io.h>
#include <windows.h>
#else
#include <dirent.h>
#include <dlfcn.h>
#include <time.h>
#include <unistd.h>
#endif

#ifdef _WIN32
/* UTF-8 <-> UTF-16 (malloc'ed; NULL with errno set) */
static wchar_t *fcm_wide(const char *s)
{
    int n = MultiByteToWideChar(CP_UTF8, MB_ERR_INVALID_CHARS, s, -1, NULL, 0);
    if (n <= 0) {
        errno = EINVAL;
        return NULL;
    }
    wchar_t *w = malloc((size_t)n * sizeof *w);
    if (w == NULL) {
        errno = ENOMEM;
        return NULL;
    }
    MultiByteToWideChar(CP_UTF8, MB_ERR_INVALID_CHARS, s, -1, w, n);
    return w;
}

static char *fcm_utf8(const wchar_t *w)
{
    int n = WideCharToMultiByte(CP_UTF8, 0, w, -1, NULL, 0, NULL, NULL);
    if (n <= 0) {
        errno = EINVAL;
        return NULL;
    }
    char *s = malloc((size_t)n);
    if (s == NULL) {
        errno = ENOMEM;
        return NULL;
    }
    WideCharToMultiByte(CP_UTF8, 0, w, -1, s, n, NULL, NULL);
    return s;
}

static void fcm_forward_slashes(char *s)
{
    for (; *s; s++)
        if (*s == '\\') *s = '/';
}

int fcm_os_stat(const char *path, int follow, fcm_os_kind *kind)
{
    wchar_t *w = fcm_wide(path);
    if (w == NULL) return -1;
    DWORD a = GetFileAttributesW(w);
    free(w);
    if (a == INVALID_FILE_ATTRIBUTES) {
        errno = ENOENT;
        return -1;
    }
    if (!follow && (a & FILE_ATTRIBUTE_REPARSE_POINT))
        *kind = FCM_OS_FILE;
    else
        *kind = (a & FILE_ATTRIBUTE_DIRECTORY) ? FCM_OS_DIR : FCM_OS_FILE;
    return 0;
}

FILE *fcm_os_fopen(const char *path, const char *mode)
{
    wchar_t *w = fcm_wide(path), *m = fcm_wide(mode);
    FILE *f = (w && m) ? _wfopen(w, m) : NULL;
    free(m);
    free(w);
    return f;
}

#define FCM_WIDE_CALL(call)                 \
    wchar_t *w = fcm_wide(path);            \
    if (w == NULL) return -1;               \
    int rc = call(w);                       \
    free(w);                                \
    return rc

int fcm_os_mkdir(const char *path) { FCM_WIDE_CALL(_wmkdir); }
int fcm_os_unlink(const char *path) { FCM_WIDE_CALL(_wunlink); }
int fcm_os_rmdir(const char *path) { FCM_WIDE_CALL(_wrmdir); }

FILE *fcm_os_fopen_new(const char *path)
{
    wchar_t *w = fcm_wide(path);
    if (w == NULL) return NULL;
    int fd = _wopen(w, _O_WRONLY | _O_CREAT | _O_EXCL | _O_BINARY, _S_IREAD | _S_IWRITE);
    free(w);
    if (fd < 0) return NULL;
    FILE *f = _fdopen(fd, "wb");
    if (f == NULL) _close(fd);
    return f;
}

int fcm_os_sync(FILE *f)
{
    if (fflush(f) != 0) return -1;
    return _commit(_fileno(f)) == 0 ? 0 : -1;
}

int fcm_os_replace(const char *from, const char *to)
{
    wchar_t *a = fcm_wide(from), *b = fcm_wide(to);
    BOOL ok = a && b && MoveFileExW(a, b, MOVEFILE_REPLACE_EXISTING | MOVEFILE_WRITE_THROUGH);
    DWORD e = ok ? 0 : GetLastError();
    free(b);
    free(a);
    if (ok) return 0;
    switch (e) {
    case ERROR_FILE_NOT_FOUND:
    case ERROR_PATH_NOT_FOUND: errno = ENOENT; break;
    case ERROR_ACCESS_DENIED:
    case ERROR_SHARING_VIOLATION: errno = EACCES; break;
    case ERROR_DISK_FULL:
    case ERROR_HANDLE_DISK_FULL: errno = ENOSPC; break;
    case 0: break; /* errno set by fcm_wide */
    default: errno = EIO; break;
    }
    return -1;
}

char *fcm_os_resolve_link(const char *path)
{
    char *s = strdup(path);
    if (s == NULL) errno = ENOMEM;
    return s;
}

int fcm_os_is_std_stream(const char *path)
{
    (void)path;
    return 0;
}

unsigned long fcm_os_pid(void) { return (unsigned long)GetCurrentProcessId(); }

char *fcm_os_temp_base(void)
{
    wchar_t w[MAX_PATH + 1];
    DWORD n = GetTempPathW(MAX_PATH + 1, w);
    if (n == 0 || n > MAX_PATH) return NULL;
    while (n > 1 && (w[n - 1] == L'\\' || w[n - 1] == L'/')) w[--n] = L'\0';
    char *s = fcm_utf8(w);
    if (s) fcm_forward_slashes(s);
    return s;
}

int fcm_os_mkdtemp(char *templ)
{
    static const char digits[] = "0123456789abcdefghijklmnopqrstuvwxyz";
    size_t n = strlen(templ);
    if (n < 6 || strcmp(templ + n - 6, "XXXXXX") != 0) {
        errno = EINVAL;
        return -1;
    }
    unsigned long long seed = ((unsigned long long)GetCurrentProcessId() << 32) ^ GetTickCount64();
    for (int attempt = 0; attempt < 1000; attempt++) {
        unsigned long long x = seed + 7919ULL * (unsigned long long)attempt;
        for (int k = 0; k < 6; k++, x /= 36) templ[n - 6 + k] = digits[x % 36];
        if (fcm_os_mkdir(templ) == 0) return 0;
        if (errno != EEXIST) return -1;
    }
    errno = EEXIST;
    return -1;
}

char *fcm_os_absolute(const char *path)
{
    wchar_t *w = fcm_wide(path);
    if (w == NULL) return NULL;
    wchar_t *full = _wfullpath(NULL, w, 0);
    free(w);
    if (full == NULL) return NULL;
    char *s = fcm_utf8(full);
    free(full);
    if (s) fcm_forward_slashes(s);
    return s;
}

struct fcm_os_dir {
    HANDLE h;
    WIN32_FIND_DATAW data;
    int pending; /* data holds an entry not yet returned */
    char *name;
};

fcm_os_dir *fcm_os_opendir(const char *path)
{
    size_t n = strlen(path);
    char *pattern = malloc(n + 3);
    if (pattern == NULL) return NULL;
    memcpy(pattern, path, n);
    memcpy(pattern + n, "/*", 3);
    wchar_t *w = fcm_wide(pattern);
    free(pattern);
    if (w == NULL) return NULL;
    fcm_os_dir *d = calloc(1, sizeof *d);
    if (d == NULL) {
        free(w);
        return NULL;
    }
    d->h = FindFirstFileW(w, &d->data);
    free(w);
    if (d->h == INVALID_HANDLE_VALUE) {
        free(d);
        errno = ENOENT;
        return NULL;
    }
    d->pending = 1;
    return d;
}

const char *fcm_os_readdir(fcm_os_dir *d)
{
    for (;;) {
        if (!d->pending) {
            if (!FindNextFileW(d->h, &d->data)) {
                errno = GetLastError() == ERROR_NO_MORE_FILES ? 0 : EIO;
                return NULL;
            }
        }
        d->pending = 0;
        if (wcscmp(d->data.cFileName, L".") == 0 || wcscmp(d->data.cFileName, L"..") == 0) continue;
        free(d->name);
        d->name = fcm_utf8(d->data.cFileName);
        if (d->name == NULL) return NULL;
        return d->name;
    }
}

int fcm_os_closedir(fcm_os_dir *d)
{
    int rc = FindClose(d->h) ? 0 : -1;
    free(d->name);
    free(d);
    return rc;
}

long fcm_os_getline(char **line, size_t *cap, FILE *f)
{
    size_t n = 0;
    for (;;) {
        if (*line == NULL || n + 2 > *cap) {
            size_t grown = *cap < 128 ? 128 : 2 * *cap;
            char *p = realloc(*line, grown);
            if (p == NULL) {
                errno = ENOMEM;
                return -1;
            }
            *line = p;
            *cap = grown;
        }
        int ch = getc(f);
        if (ch == EOF) break;
        (*line)[n++] = (char)ch;
        if (ch == '\n') break;
    }
    (*line)[n] = '\0';
    return n > 0 ? (long)n : -1;
}

void *fcm_os_dlopen(const char *path, char *err, size_t errlen)
{
    wchar_t *w = fcm_wide(path);
    if (w == NULL) {
        snprintf(err, errlen, "the path is not UTF-8");
        return NULL;
    }
    /* its own folder first for the DLLs it needs */
    HMODULE h = LoadLibraryExW(w, NULL, LOAD_WITH_ALTERED_SEARCH_PATH);
    free(w);
    if (h == NULL) snprintf(err, errlen, "LoadLibrary failed with Windows error %lu", (unsigned long)GetLastError());
    return (void *)h;
}

void *fcm_os_dlsym(void *handle, const char *name)
{
    FARPROC p = GetProcAddress((HMODULE)handle, name);
    void *sym;
    memcpy(&sym, &p, sizeof sym);
    return sym;
}

void fcm_os_dlclose(void *handle)
{
    FreeLibrary((HMODULE)handle);
}

double fcm_os_cpu_seconds(void)
{
    FILETIME created, exited, kernel, user;
    if (!GetProcessTimes(GetCurrentProcess(), &created, &exited, &kernel, &user)) return NAN;
    /* 100 ns units */
    const double k = (double)(((unsigned long long)kernel.dwHighDateTime << 32) | kernel.dwLowDateTime);
    const double u = (double)(((unsigned long long)user.dwHighDateTime << 32) | user.dwLowDateTime);
    return 1e-7 * (k + u);
}

#else /* POSIX */

int fcm_os_stat(const char *path, int follow, fcm_os_kind *kind)
{
    struct stat st;
    if ((follow ? stat(path, &st) : lstat(path, &st)) != 0) return -1;
    *kind = S_ISDIR(st.st_mode) ? FCM_OS_DIR : S_ISREG(st.st_mode) ? FCM_OS_FILE : FCM_OS_OTHER;
    return 0;
}

FILE *fcm_os_fopen(const char *path, const char *mode) { return fopen(path, mode); }
int fcm_os_mkdir(const char *path) { return mkdir(path, 0700); }
int fcm_os_unlink(const char *path) { return unlink(path); }
int fcm_os_rmdir(const char *path) { return rmdir(path); }

FILE *fcm_os_fopen_new(const char *path)
{
    int fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) return NULL;
    FILE *f = fdopen(fd, "wb");
    if (f == NULL) {
        int e = errno;
        close(fd);
        errno = e;
    }
    return f;
}

int fcm_os_sync(FILE *f)
{
    if (fflush(f) != 0) return -1;
    return fsync(fileno(f)) == 0 ? 0 : -1;
}

int fcm_os_replace(const char *from, const char *to) { return rename(from, to); }

char *fcm_os_resolve_link(const char *path)
{
    struct stat st;
    char *s = NULL;
    if (lstat(path, &st) == 0 && S_ISLNK(st.st_mode)) s = realpath(path, NULL);
    else if ((s = strdup(path)) == NULL) errno = ENOMEM;
    return s;
}

int fcm_os_is_std_stream(const char *path)
{
    struct stat st, fd;
    if (stat(path, &st) != 0) return 0;
    for (int i = 0; i <= 2; i++)
        if (fstat(i, &fd) == 0 && fd.st_dev == st.st_dev && fd.st_ino == st.st_ino) return 1;
    return 0;
}

unsigned long fcm_os_pid(void) { return (unsigned long)getpid(); }

char *fcm_os_temp_base(void)
{
    const char *base = getenv("TMPDIR");
    if (base == NULL || base[0] == '\0') base = "/tmp";
    return strdup(base);
}

int fcm_os_mkdtemp(char *templ) { return mkdtemp(templ) ? 0 : -1; }

char *fcm_os_absolute(const char *path)
{
    if (path[0] == '/') return strdup(path);
    size_t cap = 256;
    char *cwd = NULL;
    for (;;) {
        char *p = realloc(cwd, cap);
        if (p == NULL) {
            free(cwd);
            return NULL;
        }
        cwd = p;
        if (getcwd(cwd, cap) != NULL) break;
        if (errno != ERANGE) {
            free(cwd);
            return NULL;
        }
        cap *= 2;
    }
    size_t a = strlen(cwd), b = strlen(path);
    char *s = malloc(a + b + 2);
    if (s != NULL) {
        memcpy(s, cwd, a);
        s[a] = '/';
        memcpy(s + a + 1, path, b + 1);
    }
    free(cwd);
    return s;
}

struct fcm_os_dir {
    DIR *d;
};

fcm_os_dir *fcm_os_opendir(const char *path)
{
    DIR *d = opendir(path);
    if (d == NULL) return NULL;
    fcm_os_dir *od = malloc(sizeof *od);
    if (od == NULL) {
        closedir(d);
        errno = ENOMEM;
        return NULL;
    }
    od->d = d;
    return od;
}

const char *fcm_os_readdir(fcm_os_dir *od)
{
    for (;;) {
        errno = 0;
        struct dirent *e = readdir(od->d);
        if (e == NULL) return NULL;
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) return e->d_name;
    }
}

int fcm_os_closedir(fcm_os_dir *od)
{
    int rc = closedir(od->d);
    free(od);
    return rc;
}

long fcm_os_getline(char **line, size_t *cap, FILE *f)
{
    return (long)getline(line, cap, f);
}

void *fcm_os_dlopen(const char *path, char *err, size_t errlen)
{
    (void)dlerror();
    void *h = dlopen(path, RTLD_LOCAL | RTLD_NOW);
    if (h == NULL) {
        const char *e = dlerror();
        snprintf(err, errlen, "%s", e ? e : "unknown dlopen error");
    }
    return h;
}

void *fcm_os_dlsym(void *handle, const char *name)
{
    (void)dlerror();
    return dlsym(handle, name);
}

void fcm_os_dlclose(void *handle)
{
    (void)dlclose(handle);
}
double fcm_os_cpu_seconds(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) != 0) return NAN;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#endif
