/* tool_json.h - a small streaming JSON writer for m3g-info --json: it keeps
 * the commas and indentation right and escapes every string (RFC 8259:
 * quote, backslash and control characters escaped; bytes that are not
 * UTF-8 become U+FFFD, so the output is valid UTF-8 whatever a file holds).
 * Tools only. */
#ifndef M3G_TOOL_JSON_H
#define M3G_TOOL_JSON_H

#include <stddef.h>
#include <stdio.h>

/* Deeper nesting than this is written flat (never invalid, just unindented). */
#define TOOL_JSON_MAX_DEPTH 256

typedef struct tool_json {
    FILE *out;
    int depth;
    unsigned char has_items[TOOL_JSON_MAX_DEPTH]; /* per open level: an item written */
} tool_json;

void tool_json_init(tool_json *j, FILE *out);

/* Every value call takes the member's key inside an object, NULL inside an
 * array or at the top. open/close take '{' / '}' or '[' / ']'. */
void tool_json_open(tool_json *j, const char *key, char bracket);
void tool_json_close(tool_json *j, char bracket);
void tool_json_string(tool_json *j, const char *key, const char *s);
void tool_json_string_n(tool_json *j, const char *key, const char *s, size_t n);
void tool_json_int(tool_json *j, const char *key, long v);
/* Not finite: null (JSON has no NaN or infinity). */
void tool_json_number(tool_json *j, const char *key, double v);
void tool_json_bool(tool_json *j, const char *key, int v);

/* s[0..n) as a JSON string literal, quotes included. */
void tool_json_write_string(FILE *out, const char *s, size_t n);

#endif
