/* Hostile files as configuration or mesh, each refused by the model library
 * with a clear message, without blocking and without expanding anything:
 * - the configuration parser refuses any document type declaration (the
 *   entity amplifications: one 100 kB entity referenced 20,000 times in a
 *   value, 60,000 times, 2,000 times in a `unit` attribute; nested "billion
 *   laughs"; an entity used as a number; external and parameter entities),
 *   an undeclared entity, XInclude, more than 1 MiB; it accepts the
 *   predefined entities, character references and a 900 kB comment;
 * - files that are not regular files, or too large (a FIFO without a writer,
 *   /dev/zero, /dev/urandom, a directory, a sparse 2 GB file), as
 *   configuration and as mesh;
 * - a mesh message never quotes the file (a password-file line as a mesh).
 * Every load runs in a child process under an address-space limit of
 * 200 MiB (not under AddressSanitizer, which reserves terabytes) and a 20 s
 * alarm, so that an expansion fails fast and a blocking open fails the test
 * instead of hanging it. The files are written here, in the working
 * directory, and removed at the end. */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "fc_internal.h"
#include "mesh.h"

#define LIMIT_BYTES (200L << 20)

static char *readAll(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)len + 1);
    if (s && fread(s, 1, (size_t)len, f) != (size_t)len) {
        free(s);
        s = NULL;
    }
    if (s) s[len] = '\0';
    *n = (size_t)len;
    fclose(f);
    return s;
}

static void writeFile(const char *path, const char *head, size_t nhead, const char *tail, size_t ntail)
{
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(head, 1, nhead, f) != nhead || fwrite(tail, 1, ntail, f) != ntail) {
        perror(path);
        exit(2);
    }
    fclose(f);
}

/* the default configuration with `insert` put before the root element and
 * the first `from` replaced by `to` (either may be NULL) */
static void writeVariant(const char *path, const char *base, const char *insert, const char *from, const char *to)
{
    const char *root = strstr(base, "<yacht");
    size_t nb = strlen(base), nins = insert ? strlen(insert) : 0, nto = to ? strlen(to) : 0;
    char *out = malloc(nb + nins + nto + 1);
    size_t head = (size_t)(root - base), n = 0;
    memcpy(out, base, head);
    n = head;
    if (nins > 0) memcpy(out + n, insert, nins);
    n += nins;
    const char *rest = root, *at = from ? strstr(rest, from) : NULL;
    if (at) {
        memcpy(out + n, rest, (size_t)(at - rest));
        n += (size_t)(at - rest);
        if (nto > 0) memcpy(out + n, to, nto);
        n += nto;
        rest = at + strlen(from);
    }
    size_t nr = strlen(rest);
    memcpy(out + n, rest, nr);
    n += nr;
    writeFile(path, out, n, "", 0);
    free(out);
}

/* `count` copies of `unit` */
static char *repeat(const char *unit, size_t count)
{
    size_t n = strlen(unit);
    char *s = malloc(n * count + 1);
    for (size_t i = 0; i < count; i++) memcpy(s + i * n, unit, n);
    s[n * count] = '\0';
    return s;
}

typedef enum { LOAD_CONFIG, LOAD_MESH } LoadKind;

/* Loads `path` in a child under the limits; true if the load failed with
 * every fragment in its message (or succeeded, when fragments is NULL). The
 * child's message is passed back through a pipe. */
static bool loadInChild(fc_TestCounts *c, LoadKind kind, const char *path, const char *const *fragments,
                        const char *absent)
{
    int fd[2];
    if (pipe(fd) != 0) {
        perror("pipe");
        exit(2);
    }
    pid_t pid = fork();
    if (pid < 0) {
        perror("fork");
        exit(2);
    }
    if (pid == 0) {
        close(fd[0]);
#ifndef FC_TEST_ASAN
        struct rlimit rl = {(rlim_t)LIMIT_BYTES, (rlim_t)LIMIT_BYTES};
        setrlimit(RLIMIT_AS, &rl);
#endif
        alarm(20);
        char err[FC_MESSAGE_MAX] = "";
        int ok;
        if (kind == LOAD_CONFIG) {
            fc_Config *cfg = malloc(sizeof *cfg);
            ok = cfg && fc_ConfigLoad(path, cfg, err, sizeof err) == FC_OK;
            free(cfg);
        } else {
            fc_Mesh m;
            ok = fc_MeshLoadSTL(path, &m, err, sizeof err) == FC_OK;
            if (ok) fc_MeshFree(&m);
        }
        char msg[FC_MESSAGE_MAX + 2];
        int n = snprintf(msg, sizeof msg, "%c%s", ok ? '+' : '-', err);
        if (write(fd[1], msg, (size_t)n) != n) _exit(3);
        _exit(0);
    }
    close(fd[1]);
    char msg[FC_MESSAGE_MAX + 2];
    size_t n = 0;
    ssize_t got;
    while (n < sizeof msg - 1 && (got = read(fd[0], msg + n, sizeof msg - 1 - n)) > 0) n += (size_t)got;
    msg[n] = '\0';
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    const char *what = kind == LOAD_CONFIG ? "configuration" : "mesh";
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        CHECK_TRUE(c, false, "%s %s: the child %s %d (blocked, or out of its %ld MiB?)", what, path,
                   WIFSIGNALED(status) ? "died of signal" : "exited with", WIFSIGNALED(status) ? WTERMSIG(status)
                                                                                         : WEXITSTATUS(status),
                   LIMIT_BYTES >> 20);
        return false;
    }
    printf("  %s %s: %s\n", what, path, msg[0] == '+' ? "loaded" : msg + 1);
    if (!fragments) {
        CHECK_TRUE(c, msg[0] == '+', "%s %s is accepted: %s", what, path, msg + 1);
        return msg[0] == '+';
    }
    bool all = msg[0] == '-';
    CHECK_TRUE(c, msg[0] == '-', "%s %s is refused", what, path);
    for (const char *const *f = fragments; *f; f++) {
        bool has = strstr(msg + 1, *f) != NULL;
        CHECK_TRUE(c, has, "%s %s: the message has '%s': %s", what, path, *f, msg + 1);
        all = all && has;
    }
    if (absent) {
        bool clean = strstr(msg + 1, absent) == NULL;
        CHECK_TRUE(c, clean, "%s %s: the message does not quote '%s': %s", what, path, absent, msg + 1);
        all = all && clean;
    }
    return all;
}

static int lineOf(const char *text, const char *what)
{
    const char *at = strstr(text, what);
    int line = 1;
    for (const char *p = text; at && p < at; p++)
        if (*p == '\n') line++;
    return line;
}

int main(void)
{
    fc_TestCounts c = {0};
    size_t nbase = 0;
    char *base = readAll(FC_TEST_CONFIG, &nbase);
    if (!base) {
        perror(FC_TEST_CONFIG);
        return 2;
    }
    /* the mesh of the copies: the shipped one, by absolute path */
    char meshDir[4096];
    snprintf(meshDir, sizeof meshDir, "%s", FC_TEST_CONFIG);
    *strrchr(meshDir, '/') = '\0';
    char meshFrom[64], meshTo[4200];
    snprintf(meshFrom, sizeof meshFrom, "<file>hull.stl</file>");
    snprintf(meshTo, sizeof meshTo, "<file>%s/hull.stl</file>", meshDir);
    char *with = malloc(nbase + sizeof meshTo);
    {
        const char *at = strstr(base, meshFrom);
        if (!at) {
            fprintf(stderr, "no %s in %s\n", meshFrom, FC_TEST_CONFIG);
            return 2;
        }
        size_t head = (size_t)(at - base);
        memcpy(with, base, head);
        strcpy(with + head, meshTo);
        strcat(with, at + strlen(meshFrom));
    }
    free(base);
    base = with;
    const int rootLine = lineOf(base, "<yacht");

    printf("entity amplification and document type declarations (the parser stops at the <!DOCTYPE):\n");
    char line[64];
    snprintf(line, sizeof line, "hostile_amp1.xml:%d:", rootLine);
    const char *doctype[] = {"document type declaration", line, NULL};
    {
        char *big = repeat("x", 100000);
        char *refs = repeat("&big;", 20000);
        size_t ni = strlen(big) + 64;
        char *decl = malloc(ni);
        snprintf(decl, ni, "<!DOCTYPE yacht [<!ENTITY big \"%s\">]>\n", big);
        char *value = malloc(strlen(refs) + 64);
        sprintf(value, "<length unit=\"m\">%s</length>", refs);
        writeVariant("hostile_amp1.xml", base, decl, "<length unit=\"m\">13.45</length>", value);
        free(value);
        free(refs);
        loadInChild(&c, LOAD_CONFIG, "hostile_amp1.xml", doctype, NULL);

        refs = repeat("&big;", 120000);
        value = malloc(strlen(refs) + 64);
        sprintf(value, "<length unit=\"m\">%s</length>", refs);
        writeVariant("hostile_amp2.xml", base, decl, "<length unit=\"m\">13.45</length>", value);
        free(value);
        free(refs);
        snprintf(line, sizeof line, "hostile_amp2.xml:%d:", rootLine);
        loadInChild(&c, LOAD_CONFIG, "hostile_amp2.xml", doctype, NULL);

        refs = repeat("&big;", 2000);
        value = malloc(strlen(refs) + 64);
        sprintf(value, "<length unit=\"%s\">13.45</length>", refs);
        writeVariant("hostile_amp_unit.xml", base, decl, "<length unit=\"m\">13.45</length>", value);
        free(value);
        free(refs);
        free(decl);
        free(big);
        snprintf(line, sizeof line, "hostile_amp_unit.xml:%d:", rootLine);
        loadInChild(&c, LOAD_CONFIG, "hostile_amp_unit.xml", doctype, NULL);
    }
    {
        const char *laughs = "<!DOCTYPE yacht [\n <!ENTITY l0 \"lol\">\n"
                             " <!ENTITY l1 \"&l0;&l0;&l0;&l0;&l0;&l0;&l0;&l0;&l0;&l0;\">\n"
                             " <!ENTITY l2 \"&l1;&l1;&l1;&l1;&l1;&l1;&l1;&l1;&l1;&l1;\">\n"
                             " <!ENTITY l3 \"&l2;&l2;&l2;&l2;&l2;&l2;&l2;&l2;&l2;&l2;\">\n"
                             " <!ENTITY l4 \"&l3;&l3;&l3;&l3;&l3;&l3;&l3;&l3;&l3;&l3;\">\n"
                             " <!ENTITY l5 \"&l4;&l4;&l4;&l4;&l4;&l4;&l4;&l4;&l4;&l4;\">\n"
                             " <!ENTITY l6 \"&l5;&l5;&l5;&l5;&l5;&l5;&l5;&l5;&l5;&l5;\">\n"
                             " <!ENTITY l7 \"&l6;&l6;&l6;&l6;&l6;&l6;&l6;&l6;&l6;&l6;\">\n"
                             " <!ENTITY l8 \"&l7;&l7;&l7;&l7;&l7;&l7;&l7;&l7;&l7;&l7;\">\n"
                             " <!ENTITY l9 \"&l8;&l8;&l8;&l8;&l8;&l8;&l8;&l8;&l8;&l8;\">\n]>\n";
        writeVariant("hostile_laughs.xml", base, laughs, "<length unit=\"m\">13.45</length>",
                     "<length unit=\"m\">&l9;</length>");
        snprintf(line, sizeof line, "hostile_laughs.xml:%d:", rootLine);
        loadInChild(&c, LOAD_CONFIG, "hostile_laughs.xml", doctype, NULL);

        writeVariant("hostile_entity_value.xml", base, "<!DOCTYPE yacht [<!ENTITY x \"4\">]>\n",
                     "<length unit=\"m\">13.45</length>", "<length unit=\"m\">13.&x;5</length>");
        snprintf(line, sizeof line, "hostile_entity_value.xml:%d:", rootLine);
        loadInChild(&c, LOAD_CONFIG, "hostile_entity_value.xml", doctype, NULL);

        writeVariant("hostile_external.xml", base, "<!DOCTYPE yacht SYSTEM \"file:///etc/passwd\">\n", NULL, NULL);
        snprintf(line, sizeof line, "hostile_external.xml:%d:", rootLine);
        loadInChild(&c, LOAD_CONFIG, "hostile_external.xml", doctype, NULL);

        writeVariant("hostile_parameter.xml", base,
                     "<!DOCTYPE yacht [<!ENTITY % p SYSTEM \"file:///etc/passwd\"> %p;]>\n", NULL, NULL);
        snprintf(line, sizeof line, "hostile_parameter.xml:%d:", rootLine);
        loadInChild(&c, LOAD_CONFIG, "hostile_parameter.xml", doctype, NULL);
    }

    printf("entities without a declaration, XInclude, size:\n");
    {
        const char *undeclared[] = {"Entity 'x' not defined", "only the predefined entities", NULL};
        writeVariant("hostile_undeclared.xml", base, NULL, "<length unit=\"m\">13.45</length>",
                     "<length unit=\"m\">1&x;</length>");
        loadInChild(&c, LOAD_CONFIG, "hostile_undeclared.xml", undeclared, NULL);

        /* the predefined entities and character references are fine */
        writeVariant("hostile_predefined.xml", base, NULL, "<length unit=\"m\">13.45</length>",
                     "<length unit=\"&#109;\">&#x31;3.45<!-- &lt;&gt;&amp;&apos;&quot; --></length>");
        if (loadInChild(&c, LOAD_CONFIG, "hostile_predefined.xml", NULL, NULL)) {
            fc_Config cfg;
            char err[FC_MESSAGE_MAX];
            CHECK_TRUE(&c, fc_ConfigLoad("hostile_predefined.xml", &cfg, err, sizeof err) == FC_OK, "%s", err);
            CHECK_NEAR(&c, cfg.length, 13.45, 0.0, "the length through character references");
        }

        const char *xinclude[] = {"<xi:include>", "XInclude is not supported", NULL};
        writeVariant("hostile_xinclude.xml", base, NULL, "<dimensions>",
                     "<dimensions xmlns:xi=\"http://www.w3.org/2001/XInclude\"><xi:include href=\"/etc/passwd\"/>");
        loadInChild(&c, LOAD_CONFIG, "hostile_xinclude.xml", xinclude, NULL);

        /* a comment of 900 kB stays under the limit and is read; 2 MB is not */
        char *comment = repeat("x", 900 * 1024);
        char *text = malloc(strlen(comment) + 32);
        sprintf(text, "<!--%s--><dimensions>", comment);
        writeVariant("hostile_comment_900k.xml", base, NULL, "<dimensions>", text);
        loadInChild(&c, LOAD_CONFIG, "hostile_comment_900k.xml", NULL, NULL);
        free(text);
        free(comment);
        comment = repeat("x", 2 << 20);
        text = malloc(strlen(comment) + 32);
        sprintf(text, "<!--%s--><dimensions>", comment);
        writeVariant("hostile_comment_2m.xml", base, NULL, "<dimensions>", text);
        const char *tooBig[] = {"over the limit of 1048576 bytes (1 MiB) for a configuration", NULL};
        loadInChild(&c, LOAD_CONFIG, "hostile_comment_2m.xml", tooBig, NULL);
        free(text);
        free(comment);

        /* the same bound on a configuration in memory, one byte over */
        char *over = calloc(FC_CONFIG_MAX_BYTES + 1, 1);
        memcpy(over, base, strlen(base));
        fc_Config cfg;
        char err[FC_MESSAGE_MAX] = "";
        CHECK_TRUE(&c, fc_ConfigLoadMemory("memory.xml", over, FC_CONFIG_MAX_BYTES + 1, &cfg, err, sizeof err) ==
                           FC_ERROR && strstr(err, "over the limit of 1048576 bytes"),
                   "in memory, 1 MiB + 1 byte: %s", err);
        CHECK_TRUE(&c, fc_ConfigLoadMemory("memory.xml", over, strlen(base), &cfg, err, sizeof err) == FC_OK,
                   "the same text at its own length: %s", err);
        free(over);
    }

    printf("files that are not regular files, or too large:\n");
    unlink("hostile_fifo");
    if (mkfifo("hostile_fifo", 0600) != 0) {
        perror("mkfifo");
        return 2;
    }
    int sparse = open("hostile_sparse_2g", O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (sparse < 0 || ftruncate(sparse, (off_t)2 << 30) != 0) {
        perror("hostile_sparse_2g");
        return 2;
    }
    close(sparse);
    sparse = open("hostile_sparse_300m.stl", O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (sparse < 0 || ftruncate(sparse, (off_t)300 << 20) != 0) {
        perror("hostile_sparse_300m.stl");
        return 2;
    }
    close(sparse);
    struct {
        const char *path, *fragment;
    } kinds[] = {
        {"hostile_fifo", "a FIFO (named pipe), not a regular file"},
        {"/dev/zero", "a character device, not a regular file"},
        {"/dev/urandom", "a character device, not a regular file"},
        {".", "a directory, not a regular file"},
        {"hostile_sparse_2g", "is 2147483648 bytes, over the limit of"},
    };
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
        const char *f[] = {kinds[i].path, kinds[i].fragment, NULL};
        loadInChild(&c, LOAD_CONFIG, kinds[i].path, f, NULL);
        loadInChild(&c, LOAD_MESH, kinds[i].path, f, NULL);
    }
    const char *mesh300[] = {"is 314572800 bytes, over the limit of 268435456 bytes (256 MiB) for a mesh", NULL};
    loadInChild(&c, LOAD_MESH, "hostile_sparse_300m.stl", mesh300, NULL);

    printf("a mesh message never quotes the file:\n");
    {
        const char *secret = "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n";
        writeFile("hostile_passwd", secret, strlen(secret), "", 0);
        const char *word[] = {"hostile_passwd:1:", "found a word of 31 bytes that is not an STL keyword", NULL};
        loadInChild(&c, LOAD_MESH, "hostile_passwd", word, "root");
        /* a keyword is named from the reader's own list */
        const char *stl = "solid s\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                          "  endloop\n";
        writeFile("hostile_keyword.stl", stl, strlen(stl), "", 0);
        const char *kw[] = {"hostile_keyword.stl:6:", "expected 'vertex', found the keyword 'endloop'", NULL};
        loadInChild(&c, LOAD_MESH, "hostile_keyword.stl", kw, NULL);
        const char *num = "solid s\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   1 0 0\n";
        writeFile("hostile_number.stl", num, strlen(num), "", 0);
        const char *n[] = {"hostile_number.stl:5:", "expected 'vertex', found a number", NULL};
        loadInChild(&c, LOAD_MESH, "hostile_number.stl", n, NULL);
    }

    const char *made[] = {"hostile_amp1.xml", "hostile_amp2.xml", "hostile_amp_unit.xml", "hostile_laughs.xml",
                          "hostile_entity_value.xml", "hostile_external.xml", "hostile_parameter.xml",
                          "hostile_undeclared.xml", "hostile_predefined.xml", "hostile_xinclude.xml",
                          "hostile_comment_900k.xml", "hostile_comment_2m.xml", "hostile_fifo", "hostile_sparse_2g",
                          "hostile_sparse_300m.stl", "hostile_passwd", "hostile_keyword.stl", "hostile_number.stl"};
    for (size_t i = 0; i < sizeof made / sizeof made[0]; i++) unlink(made[i]);
    free(base);
    return fc_TestFinish(&c);
}
