/* foilcat: metric reports (see report.h). */
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int fcm_report_add(fcm_report *r, const char *group, const char *key, const char *unit,
                   double value, int integer)
{
    if (r->n == r->cap) {
        size_t cap = r->cap ? 2 * r->cap : 16;
        fcm_metric *items = realloc(r->items, cap * sizeof *items);
        if (items == NULL) return -1;
        r->items = items;
        r->cap = cap;
    }
    fcm_metric *m = &r->items[r->n++];
    m->group = group;
    m->key = key;
    m->unit = unit ? unit : "";
    m->value = value;
    m->integer = integer;
    m->text = NULL;
    return 0;
}

const char *fcm_report_own(fcm_report *r, const char *s)
{
    if (r->n_owned == r->cap_owned) {
        size_t cap = r->cap_owned ? 2 * r->cap_owned : 16;
        char **owned = realloc(r->owned, cap * sizeof *owned);
        if (owned == NULL) return NULL;
        r->owned = owned;
        r->cap_owned = cap;
    }
    size_t len = strlen(s);
    char *copy = malloc(len + 1);
    if (copy == NULL) return NULL;
    memcpy(copy, s, len + 1);
    r->owned[r->n_owned++] = copy;
    return copy;
}

int fcm_report_add_text(fcm_report *r, const char *group, const char *key, const char *text)
{
    const char *copy = fcm_report_own(r, text);
    if (copy == NULL || fcm_report_add(r, group, key, "", NAN, 0) != 0) return -1;
    r->items[r->n - 1].text = copy;
    return 0;
}

void fcm_report_free(fcm_report *r)
{
    for (size_t i = r->n_owned; i-- > 0;) free(r->owned[i]);
    free(r->owned);
    free(r->items);
    r->items = NULL;
    r->owned = NULL;
    r->n = r->cap = r->n_owned = r->cap_owned = 0;
}

static void fcm_json_string(const char *s, FILE *out)
{
    fputc('"', out);
    for (; *s != '\0'; s++) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\') fprintf(out, "\\%c", ch);
        else if (ch < 0x20) fprintf(out, "\\u%04x", ch);
        else fputc(ch, out);
    }
    fputc('"', out);
}

static void fcm_json_value(const fcm_metric *m, FILE *out)
{
    if (m->text != NULL) fcm_json_string(m->text, out);
    else if (m->integer == FCM_BOOLEAN_VALUE) fputs(m->value != 0.0 ? "true" : "false", out);
    else if (!isfinite(m->value)) fputs("null", out);
    else if (m->integer) fprintf(out, "%.0f", m->value);
    else fprintf(out, "%.17g", m->value);
}

static int fcm_same_group(const char *a, const char *b)
{
    if (a == NULL || b == NULL) return a == b;
    return strcmp(a, b) == 0;
}

/* {"LIST": [{group's metrics}, ...]}: every group one object */
static void fcm_report_json_list(const fcm_report *r, FILE *out)
{
    fputc('{', out);
    fcm_json_string(r->list, out);
    fputs(": [", out);
    for (size_t i = 0; i < r->n;) {
        const char *g = r->items[i].group;
        fputs(i == 0 ? "{" : ", {", out);
        for (size_t k = i; i < r->n && fcm_same_group(r->items[i].group, g); i++) {
            if (i != k) fputs(", ", out);
            fcm_json_string(r->items[i].key, out);
            fputs(": ", out);
            fcm_json_value(&r->items[i], out);
        }
        fputc('}', out);
    }
    fputs("]}\n", out);
}

void fcm_report_json(const fcm_report *r, FILE *out)
{
    if (r->list != NULL) {
        fcm_report_json_list(r, out);
        return;
    }
    fputc('{', out);
    const char *open = NULL;
    int in_group = 0, first_top = 1, first_in = 1;
    for (size_t i = 0; i < r->n; i++) {
        const fcm_metric *m = &r->items[i];
        if (in_group && !fcm_same_group(open, m->group)) {
            fputc('}', out);
            in_group = 0;
        }
        if (m->group != NULL && !in_group) {
            if (!first_top) fputs(", ", out);
            first_top = 0;
            fcm_json_string(m->group, out);
            fputs(": {", out);
            open = m->group;
            in_group = 1;
            first_in = 1;
        }
        if (in_group) {
            if (!first_in) fputs(", ", out);
            first_in = 0;
        } else {
            if (!first_top) fputs(", ", out);
            first_top = 0;
        }
        fcm_json_string(m->key, out);
        fputs(": ", out);
        fcm_json_value(m, out);
    }
    if (in_group) fputc('}', out);
    fputs("}\n", out);
}

static void fcm_table_value(const fcm_metric *m, char *buf, size_t len)
{
    if (m->text != NULL) snprintf(buf, len, "%s", m->text);
    else if (m->integer == FCM_BOOLEAN_VALUE) snprintf(buf, len, "%s", m->value != 0.0 ? "yes" : "no");
    else if (!isfinite(m->value)) snprintf(buf, len, "n/a");
    else if (m->integer) snprintf(buf, len, "%.0f", m->value);
    else snprintf(buf, len, "%.6g", m->value);
}

void fcm_report_table(const fcm_report *r, const char *title, FILE *out)
{
    if (title != NULL) fprintf(out, "%s\n", title);
    int grouped = 0;
    for (size_t i = 0; i < r->n; i++)
        if (r->items[i].group != NULL) grouped = 1;
    char buf[64];
    if (!grouped) {
        int width = 20; /* the longest key, at least 20 */
        for (size_t i = 0; i < r->n; i++) {
            size_t len = strlen(r->items[i].key);
            if (len > (size_t)width && len < 64) width = (int)len;
        }
        for (size_t i = 0; i < r->n; i++) {
            fcm_table_value(&r->items[i], buf, sizeof buf);
            fprintf(out, "  %-*s %14s %s\n", width, r->items[i].key, buf, r->items[i].unit);
        }
        return;
    }
    /* rows: the groups; columns: their keys, headed again where a group's
     * keys differ from those above it */
    int gw = 14;
    for (size_t i = 0; i < r->n; i++) {
        size_t len = r->items[i].group ? strlen(r->items[i].group) : 0;
        if (len > (size_t)gw && len < 64) gw = (int)len;
    }
    size_t head = r->n; /* first item of the group whose keys head the columns */
    for (size_t i = 0; i < r->n;) {
        const char *g = r->items[i].group;
        int same = head < r->n;
        for (size_t a = head, b = i; same; a++, b++) {
            int ina = a < r->n && fcm_same_group(r->items[a].group, r->items[head].group);
            int inb = b < r->n && fcm_same_group(r->items[b].group, g);
            if (!ina || !inb) {
                same = ina == inb;
                break;
            }
            same = strcmp(r->items[a].key, r->items[b].key) == 0;
        }
        if (!same) {
            head = i;
            fprintf(out, "  %-*s", gw, "");
            for (size_t k = i; k < r->n && fcm_same_group(r->items[k].group, g); k++)
                fprintf(out, " %16s", r->items[k].key);
            fputc('\n', out);
            fprintf(out, "  %-*s", gw, "");
            for (size_t k = i; k < r->n && fcm_same_group(r->items[k].group, g); k++) {
                char unit[40];
                snprintf(unit, sizeof unit, "[%s]", r->items[k].unit[0] ? r->items[k].unit : "-");
                fprintf(out, " %16s", unit);
            }
            fputc('\n', out);
        }
        fprintf(out, "  %-*s", gw, g ? g : "");
        for (; i < r->n && fcm_same_group(r->items[i].group, g); i++) {
            fcm_table_value(&r->items[i], buf, sizeof buf);
            fprintf(out, " %16s", buf);
        }
        fputc('\n', out);
    }
}
