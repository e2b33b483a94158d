/* PNGs as data: URIs, and the sorted listing of a folder's PNGs. */
#define _POSIX_C_SOURCE 200809L
#include "study/report_embed.h"

#include <dirent.h>
#include <stdlib.h>
#include <string.h>

#include "base/file_util.h"

void hfr_report_embed_base64(HfrReportText *t, const unsigned char *data, size_t size)
{
    static const char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    char chunk[4 * 1024];
    size_t used = 0;
    for (size_t i = 0; i < size; i += 3) {
        unsigned v = (unsigned)data[i] << 16;
        if (i + 1 < size)
            v |= (unsigned)data[i + 1] << 8;
        if (i + 2 < size)
            v |= data[i + 2];
        chunk[used++] = alphabet[(v >> 18) & 63];
        chunk[used++] = alphabet[(v >> 12) & 63];
        chunk[used++] = i + 1 < size ? alphabet[(v >> 6) & 63] : '=';
        chunk[used++] = i + 2 < size ? alphabet[v & 63] : '=';
        if (used == sizeof chunk) {
            hfr_report_text_append_n(t, chunk, used);
            used = 0;
        }
    }
    hfr_report_text_append_n(t, chunk, used);
}

/* The width its IHDR chunk declares (big-endian, right after the signature and the chunk's
 * length and type); 0 when the file is too short to hold one. */
static int png_width(const unsigned char *data, size_t size)
{
    if (size < 24 || memcmp(data + 12, "IHDR", 4) != 0)
        return 0;
    unsigned long w = (unsigned long)data[16] << 24 | (unsigned long)data[17] << 16 |
                      (unsigned long)data[18] << 8 | data[19];
    return w < 1000000 ? (int)w : 0;
}

HfrStatus hfr_report_embed_png(HfrReportText *t, const char *path, int *width, HfrError *err)
{
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    char *data = NULL;
    size_t size = 0;
    if (hfr_file_read_all(path, &data, &size, err) != HFR_OK)
        return err->status;
    if (size < sizeof signature || memcmp(data, signature, sizeof signature) != 0) {
        free(data);
        return hfr_error_set(err, HFR_ERR_INPUT, "%s: not a PNG file", path);
    }
    *width = png_width((const unsigned char *)data, size);
    hfr_report_text_append(t, "data:image/png;base64,");
    hfr_report_embed_base64(t, (const unsigned char *)data, size);
    free(data);
    return HFR_OK;
}

static int compare_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static int add_name(HfrReportFiles *files, int *cap, const char *name)
{
    if (files->count == *cap) {
        int grown_cap = *cap ? 2 * *cap : 16;
        char **grown = realloc(files->names, (size_t)grown_cap * sizeof *grown);
        if (!grown)
            return 0;
        files->names = grown;
        *cap = grown_cap;
    }
    char *copy = strdup(name);
    if (!copy)
        return 0;
    files->names[files->count++] = copy;
    return 1;
}

HfrStatus hfr_report_embed_list(const char *dir, HfrReportFiles *files, HfrError *err)
{
    memset(files, 0, sizeof *files);
    DIR *d = opendir(dir);
    if (!d)
        return HFR_OK;
    int cap = 0;
    for (struct dirent *e; (e = readdir(d)) != NULL;) {
        if (e->d_name[0] == '.' || !hfr_file_has_extension(e->d_name, ".png"))
            continue; /* hidden names include our own temp files */
        if (!add_name(files, &cap, e->d_name)) {
            closedir(d);
            hfr_report_embed_list_free(files);
            return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: out of host memory", dir);
        }
    }
    closedir(d);
    if (files->count > 1)
        qsort(files->names, (size_t)files->count, sizeof *files->names, compare_names);
    return HFR_OK;
}

void hfr_report_embed_list_free(HfrReportFiles *files)
{
    for (int i = 0; i < files->count; i++)
        free(files->names[i]);
    free(files->names);
    memset(files, 0, sizeof *files);
}
