/* tool_json.c - see tool_json.h. */
#include "tool_json.h"

#include <math.h>
#include <string.h>

void tool_json_init(tool_json *j, FILE *out)
{
    memset(j, 0, sizeof *j);
    j->out = out;
}

/* The length of the UTF-8 sequence at s (n bytes left), or 0 when it is
 * not one (overlong forms, surrogates and values past U+10FFFF included). */
static size_t utf8_length(const unsigned char *s, size_t n)
{
    size_t len, i;
    unsigned long cp;
    if (s[0] < 0x80)
        return 1;
    if (s[0] >= 0xc2 && s[0] <= 0xdf)
        len = 2, cp = s[0] & 0x1fu;
    else if (s[0] >= 0xe0 && s[0] <= 0xef)
        len = 3, cp = s[0] & 0x0fu;
    else if (s[0] >= 0xf0 && s[0] <= 0xf4)
        len = 4, cp = s[0] & 0x07u;
    else
        return 0;
    if (n < len)
        return 0;
    for (i = 1; i < len; i++) {
        if ((s[i] & 0xc0) != 0x80)
            return 0;
        cp = cp << 6 | (s[i] & 0x3fu);
    }
    if ((len == 3 && (cp < 0x800 || (cp >= 0xd800 && cp <= 0xdfff))) ||
        (len == 4 && (cp < 0x10000 || cp > 0x10ffff)))
        return 0;
    return len;
}

void tool_json_write_string(FILE *out, const char *s, size_t n)
{
    const unsigned char *p = (const unsigned char *)s;
    size_t i = 0;
    fputc('"', out);
    while (i < n) {
        unsigned char c = p[i];
        size_t len;
        if (c == '"' || c == '\\') {
            fputc('\\', out);
            fputc(c, out);
            i++;
        } else if (c < 0x20) {
            static const char short_forms[] = "\b\f\n\r\t";
            static const char letters[] = "bfnrt";
            const char *at = c ? strchr(short_forms, c) : NULL;
            if (at)
                fprintf(out, "\\%c", letters[at - short_forms]);
            else
                fprintf(out, "\\u%04x", c);
            i++;
        } else if ((len = utf8_length(p + i, n - i)) > 0) {
            fwrite(p + i, 1, len, out);
            i += len;
        } else {
            fputs("\\ufffd", out);
            i++;
        }
    }
    fputc('"', out);
}

/* The comma, newline and indentation before an item, then its key. */
static void item(tool_json *j, const char *key)
{
    int level = j->depth < TOOL_JSON_MAX_DEPTH ? j->depth : TOOL_JSON_MAX_DEPTH - 1;
    if (j->depth > 0) {
        if (j->has_items[level])
            fputc(',', j->out);
        j->has_items[level] = 1;
        fprintf(j->out, "\n%*s", 2 * level, "");
    }
    if (key) {
        tool_json_write_string(j->out, key, strlen(key));
        fputs(": ", j->out);
    }
}

void tool_json_open(tool_json *j, const char *key, char bracket)
{
    item(j, key);
    fputc(bracket, j->out);
    j->depth++;
    if (j->depth < TOOL_JSON_MAX_DEPTH)
        j->has_items[j->depth] = 0;
}

void tool_json_close(tool_json *j, char bracket)
{
    int level = j->depth < TOOL_JSON_MAX_DEPTH ? j->depth : TOOL_JSON_MAX_DEPTH - 1;
    int had = j->has_items[level];
    j->depth--;
    if (had && j->depth < TOOL_JSON_MAX_DEPTH - 1)
        fprintf(j->out, "\n%*s", 2 * j->depth, "");
    fputc(bracket, j->out);
    if (j->depth == 0)
        fputc('\n', j->out);
}

void tool_json_string_n(tool_json *j, const char *key, const char *s, size_t n)
{
    item(j, key);
    tool_json_write_string(j->out, s, n);
}

void tool_json_string(tool_json *j, const char *key, const char *s)
{
    tool_json_string_n(j, key, s, strlen(s));
}

void tool_json_int(tool_json *j, const char *key, long v)
{
    item(j, key);
    fprintf(j->out, "%ld", v);
}

void tool_json_number(tool_json *j, const char *key, double v)
{
    item(j, key);
    if (isfinite(v))
        fprintf(j->out, "%.9g", v);
    else
        fputs("null", j->out);
}

void tool_json_bool(tool_json *j, const char *key, int v)
{
    item(j, key);
    fputs(v ? "true" : "false", j->out);
}
