/* foilcat: the metrics a scenario reports, printed as one JSON object or as
 * a readable table. Metrics belong to an optional group (bench: one group per
 * solver); without groups the JSON object is flat; with `list` set the groups
 * are the objects of one JSON array under that key (polar: {"points": [...]}).
 * Non-finite values are printed as JSON null. Keys, units and groups are not
 * copied: pass strings that outlive the report (literals, const tables, or
 * copies the report keeps, fcm_report_own). */
#ifndef FCM_REPORT_H
#define FCM_REPORT_H

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    const char *group; /* NULL: top level */
    const char *key;   /* snake_case JSON name */
    const char *unit;  /* for the table; "" for none */
    double value;
    int integer; /* FCM_REAL_VALUE, FCM_INTEGER_VALUE or FCM_BOOLEAN_VALUE (0: false) */
    const char *text; /* non-NULL: a string value (value unused) */
} fcm_metric;

enum { FCM_REAL_VALUE = 0, FCM_INTEGER_VALUE = 1, FCM_BOOLEAN_VALUE = 2 };

typedef struct {
    fcm_metric *items;
    size_t n, cap;
    const char *list; /* NULL, or the key of the array of groups (JSON) */
    char **owned;     /* the copies of fcm_report_own, freed with the report */
    size_t n_owned, cap_owned;
} fcm_report;

/* Returns 0, or -1 if out of memory. */
int fcm_report_add(fcm_report *r, const char *group, const char *key, const char *unit,
                   double value, int integer);
/* A string value; `text` is copied. Returns 0, or -1 if out of memory. */
int fcm_report_add_text(fcm_report *r, const char *group, const char *key, const char *text);
/* A copy of `s` that lives as long as the report (NULL if out of memory). */
const char *fcm_report_own(fcm_report *r, const char *s);
void fcm_report_json(const fcm_report *r, FILE *out);
void fcm_report_table(const fcm_report *r, const char *title, FILE *out);
void fcm_report_free(fcm_report *r);

#ifdef __cplusplus
}
#endif

#endif
