/* make_glb.c - make_glb IN.gltf OUT.glb [BIN] [--cut N]: packs a .gltf's JSON, as it
 * is, into a GLB container (glTF 2.0 "Binary glTF Layout": 12-byte header
 * "glTF", version 2, total length; a JSON chunk padded with spaces; an
 * optional BIN chunk padded with zeros). With BIN, that file becomes the BIN
 * chunk and the JSON's "uri" naming it (by its base name) is removed, so
 * buffer 0 is the chunk. --cut N writes only the first N bytes (a truncated
 * GLB, for the error tests). For the tools' tests and the fuzzer's seeds (the
 * test data has no .glb file). Exit status 1 on any failure. */
#define _POSIX_C_SOURCE 200809L /* truncate */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static unsigned char *slurp(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    unsigned char *d = NULL;
    long n;
    if (!f)
        return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 &&
        (d = malloc((size_t)n + 1)) != NULL && fread(d, 1, (size_t)n, f) != (size_t)n) {
        free(d);
        d = NULL;
    }
    if (d) {
        d[n] = 0;
        *size = (size_t)n;
    }
    fclose(f);
    return d;
}

static void put32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)(v >> 16);
    p[3] = (unsigned char)(v >> 24);
}

/* Removes `"uri" : "NAME" ,` (any blanks) from json; returns 0 when absent. */
static int drop_uri(char *json, size_t *len, const char *name)
{
    char quoted[512];
    char *at, *start, *end;
    snprintf(quoted, sizeof quoted, "\"%s\"", name);
    at = strstr(json, quoted);
    if (!at)
        return 0;
    start = at;
    while (start > json && start[-1] != '{' && start[-1] != ',')
        start--; /* back over `"uri" :` to the member's start */
    end = at + strlen(quoted);
    while (*end == ' ' || *end == '\t' || *end == '\r' || *end == '\n')
        end++;
    if (*end == ',')
        end++;
    else if (start > json && start[-1] == ',')
        start--; /* the last member: take the comma before it */
    memmove(start, end, strlen(end) + 1);
    *len = strlen(json);
    return 1;
}

int main(int argc, char **argv)
{
    size_t jlen = 0, blen = 0, total, jpad, bpad = 0;
    unsigned char *json, *bin = NULL, head[12], chunk[8];
    FILE *out;
    int ok;
    long cut = -1;
    if (argc >= 5 && strcmp(argv[argc - 2], "--cut") == 0) {
        cut = strtol(argv[argc - 1], NULL, 10);
        argc -= 2;
    }
    if (argc != 3 && argc != 4) {
        fprintf(stderr, "usage: make_glb IN.gltf OUT.glb [BIN] [--cut N]\n");
        return 1;
    }
    json = slurp(argv[1], &jlen);
    if (!json) {
        fprintf(stderr, "make_glb: cannot read %s\n", argv[1]);
        return 1;
    }
    if (argc == 4) {
        const char *base = strrchr(argv[3], '/');
        bin = slurp(argv[3], &blen);
        if (!bin || !drop_uri((char *)json, &jlen, base ? base + 1 : argv[3])) {
            fprintf(stderr, "make_glb: cannot read %s or find its uri in %s\n", argv[3],
                    argv[1]);
            return 1;
        }
        bpad = (4 - blen % 4) % 4;
    }
    jpad = (4 - jlen % 4) % 4;
    total = 12 + 8 + jlen + jpad + (bin ? 8 + blen + bpad : 0);
    memcpy(head, "glTF", 4);
    put32(head + 4, 2);
    put32(head + 8, (uint32_t)total);
    out = fopen(argv[2], "wb");
    ok = out != NULL && fwrite(head, 1, 12, out) == 12;
    put32(chunk, (uint32_t)(jlen + jpad));
    memcpy(chunk + 4, "JSON", 4);
    ok = ok && fwrite(chunk, 1, 8, out) == 8 && fwrite(json, 1, jlen, out) == jlen &&
         fwrite("   ", 1, jpad, out) == jpad;
    if (bin) {
        static const unsigned char zeros[3] = {0, 0, 0};
        put32(chunk, (uint32_t)(blen + bpad));
        memcpy(chunk + 4, "BIN\0", 4);
        ok = ok && fwrite(chunk, 1, 8, out) == 8 && fwrite(bin, 1, blen, out) == blen &&
             fwrite(zeros, 1, bpad, out) == bpad;
    }
    if (out && fclose(out) != 0)
        ok = 0;
    if (ok && cut >= 0 && truncate(argv[2], (off_t)cut) != 0)
        ok = 0;
    free(json);
    free(bin);
    if (!ok) {
        fprintf(stderr, "make_glb: cannot write %s\n", argv[2]);
        return 1;
    }
    return 0;
}
