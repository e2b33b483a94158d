/* Multi-channel EXR read through OpenEXRCore's C API: the channels as planar floats looked up
 * by name (OpenEXR keeps them sorted), string and float attributes, and the declared size for
 * the memory budget before anything is decoded. */
#define _POSIX_C_SOURCE 200809L
#include "io/image_io.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/file_util.h"
#include "io/exr_common.h"

static char *copy_bytes(const char *s, size_t n)
{
    char *d = malloc(n + 1);
    if (d) {
        memcpy(d, s, n);
        d[n] = '\0';
    }
    return d;
}

static char *copy_string(const char *s)
{
    return copy_bytes(s, strlen(s));
}

static HfrStatus check_layout(exr_context_t ctxt, const char *path, exr_attr_box2i_t *dw,
                              HfrError *err)
{
    int parts = 0;
    exr_storage_t storage;
    if (hfr_exr_check(exr_get_count(ctxt, &parts), path, "counting parts", err) ||
        hfr_exr_check(exr_get_storage(ctxt, 0, &storage), path, "reading storage type", err) ||
        hfr_exr_check(exr_get_data_window(ctxt, 0, dw), path, "reading data window", err))
        return err->status;
    if (storage != EXR_STORAGE_SCANLINE)
        return hfr_error_set(err, HFR_ERR_INPUT,
                             "%s: only flat scanline EXR files are supported (not tiled or deep)",
                             path);
    int64_t w = (int64_t)dw->max.x - dw->min.x + 1, h = (int64_t)dw->max.y - dw->min.y + 1;
    if (w <= 0 || h <= 0 || w * h > ((int64_t)1 << 34))
        return hfr_error_set(err, HFR_ERR_INPUT, "%s: bad EXR data window %lldx%lld", path,
                             (long long)w, (long long)h);
    return HFR_OK;
}

static HfrStatus read_channel_list(exr_context_t ctxt, const char *path, HfrExrImage *out,
                                   HfrError *err)
{
    const exr_attr_chlist_t *chlist = NULL;
    if (hfr_exr_check(exr_get_channels(ctxt, 0, &chlist), path, "reading channel list", err))
        return err->status;
    int n = chlist->num_channels;
    size_t pixels = (size_t)out->width * (size_t)out->height;
    out->channel_names = calloc((size_t)n + 1, sizeof *out->channel_names);
    out->channel_data = calloc((size_t)n + 1, sizeof *out->channel_data);
    if (!out->channel_names || !out->channel_data)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: out of memory", path);
    for (int i = 0; i < n; i++) {
        const exr_attr_chlist_entry_t *e = &chlist->entries[i];
        if (e->x_sampling != 1 || e->y_sampling != 1)
            return hfr_error_set(err, HFR_ERR_INPUT, "%s: channel %s is subsampled (%dx%d)",
                                 path, e->name.str, e->x_sampling, e->y_sampling);
        out->channel_names[i] = copy_string(e->name.str);
        out->channel_data[i] = malloc(pixels * sizeof(float));
        out->channel_count = i + 1;
        if (!out->channel_names[i] || !out->channel_data[i])
            return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: out of memory", path);
    }
    return HFR_OK;
}

static float *output_for(const HfrExrImage *img, const char *name)
{
    for (int i = 0; i < img->channel_count; i++)
        if (strcmp(img->channel_names[i], name) == 0)
            return img->channel_data[i];
    return NULL;
}

/* Points each decoder channel at its rows of our planar float arrays; the default routines
 * convert half and uint samples to float on the way. */
static HfrStatus bind_decode_channels(exr_decode_pipeline_t *dec, const char *path, int row,
                                      const HfrExrImage *out, HfrError *err)
{
    for (int c = 0; c < dec->channel_count; c++) {
        exr_coding_channel_info_t *ch = &dec->channels[c];
        float *dst = output_for(out, ch->channel_name);
        if (!dst)
            return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: decoder channel %s unknown", path,
                                 ch->channel_name);
        ch->user_bytes_per_element = (int16_t)sizeof(float);
        ch->user_data_type = EXR_PIXEL_FLOAT;
        ch->user_pixel_stride = (int32_t)sizeof(float);
        ch->user_line_stride = (int32_t)(sizeof(float) * (size_t)out->width);
        ch->decode_to_ptr = (uint8_t *)(dst + (size_t)row * (size_t)out->width);
    }
    return HFR_OK;
}

static HfrStatus read_chunk(exr_context_t ctxt, const char *path, int y, int min_y,
                            const HfrExrImage *out, HfrError *err)
{
    exr_chunk_info_t cinfo;
    exr_decode_pipeline_t dec = EXR_DECODE_PIPELINE_INITIALIZER;
    HfrStatus st = hfr_exr_check(exr_read_scanline_chunk_info(ctxt, 0, y, &cinfo), path,
                         "truncated or corrupt scanline chunk", err);
    if (st)
        return st;
    st = hfr_exr_check(exr_decoding_initialize(ctxt, 0, &cinfo, &dec), path, "starting decoder", err);
    if (st)
        goto done;
    st = bind_decode_channels(&dec, path, cinfo.start_y - min_y, out, err);
    if (st)
        goto done;
    st = hfr_exr_check(exr_decoding_choose_default_routines(ctxt, 0, &dec), path, "choosing decoder",
               err);
    if (st)
        goto done;
    st = hfr_exr_check(exr_decoding_run(ctxt, 0, &dec), path, "truncated or corrupt pixel data", err);
done:
    exr_decoding_destroy(ctxt, &dec);
    return st;
}

static HfrStatus read_pixels(exr_context_t ctxt, const char *path, const exr_attr_box2i_t *dw,
                             const HfrExrImage *out, HfrError *err)
{
    int32_t lines = 0;
    if (hfr_exr_check(exr_get_scanlines_per_chunk(ctxt, 0, &lines), path, "querying chunk size", err))
        return err->status;
    for (int64_t y = dw->min.y; y <= dw->max.y; y += lines)
        if (read_chunk(ctxt, path, (int)y, dw->min.y, out, err))
            return err->status;
    return HFR_OK;
}

/* Strings verbatim, numbers with %.9g (round-trips a float), anything else by its type name. */
static char *attr_text(const exr_attribute_t *a)
{
    char buf[64];
    switch (a->type) {
    case EXR_ATTR_STRING:
        return a->string->str ? copy_bytes(a->string->str, (size_t)a->string->length)
                              : copy_string("");
    case EXR_ATTR_FLOAT:
        snprintf(buf, sizeof buf, "%.9g", (double)a->f);
        break;
    case EXR_ATTR_DOUBLE:
        snprintf(buf, sizeof buf, "%.17g", a->d);
        break;
    case EXR_ATTR_INT:
        snprintf(buf, sizeof buf, "%d", (int)a->i);
        break;
    default:
        snprintf(buf, sizeof buf, "<%s>", a->type_name ? a->type_name : "unknown");
        break;
    }
    return copy_string(buf);
}

static HfrStatus read_attributes(exr_context_t ctxt, const char *path, HfrExrImage *out,
                                 HfrError *err)
{
    int32_t n = 0;
    if (hfr_exr_check(exr_get_attribute_count(ctxt, 0, &n), path, "counting attributes", err))
        return err->status;
    out->attr_names = calloc((size_t)n + 1, sizeof *out->attr_names);
    out->attr_values = calloc((size_t)n + 1, sizeof *out->attr_values);
    if (!out->attr_names || !out->attr_values)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: out of memory", path);
    for (int32_t i = 0; i < n; i++) {
        const exr_attribute_t *a = NULL;
        if (hfr_exr_check(exr_get_attribute_by_index(ctxt, 0, EXR_ATTR_LIST_FILE_ORDER, i, &a), path,
                  "reading attribute", err))
            return err->status;
        out->attr_names[i] = copy_string(a->name);
        out->attr_values[i] = attr_text(a);
        out->attr_count = i + 1;
        if (!out->attr_names[i] || !out->attr_values[i])
            return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: out of memory", path);
    }
    return HFR_OK;
}

HfrStatus hfr_exr_read(const char *path, HfrExrImage *out, HfrError *err)
{
    memset(out, 0, sizeof *out);
    if (!hfr_file_exists(path))
        return hfr_error_set(err, HFR_ERR_IO, "%s: cannot open: no such file", path);
    exr_context_initializer_t init = hfr_exr_initializer();
    exr_context_t ctxt = NULL;
    exr_attr_box2i_t dw;
    HfrStatus st = hfr_exr_check(exr_start_read(&ctxt, path, &init), path, "not a readable EXR file", err);
    if (st)
        goto done;
    st = check_layout(ctxt, path, &dw, err);
    if (st)
        goto done;
    out->width = dw.max.x - dw.min.x + 1;
    out->height = dw.max.y - dw.min.y + 1;
    st = read_channel_list(ctxt, path, out, err);
    if (st)
        goto done;
    st = read_attributes(ctxt, path, out, err);
    if (st)
        goto done;
    st = read_pixels(ctxt, path, &dw, out, err);
done:
    if (ctxt)
        exr_finish(&ctxt);
    if (st)
        hfr_exr_free(out);
    return st;
}

int hfr_exr_declared_size(const char *path, long long *width, long long *height)
{
    static const unsigned char magic[4] = {0x76, 0x2f, 0x31, 0x01};
    unsigned char head[4];
    FILE *f = fopen(path, "rb");
    size_t got = f ? fread(head, 1, sizeof head, f) : 0;
    if (f)
        fclose(f);
    if (got != sizeof head || memcmp(head, magic, sizeof magic) != 0)
        return 0;
    exr_context_initializer_t init = hfr_exr_initializer();
    exr_context_t ctxt = NULL;
    exr_attr_box2i_t dw;
    int ok = exr_start_read(&ctxt, path, &init) == EXR_ERR_SUCCESS &&
             exr_get_data_window(ctxt, 0, &dw) == EXR_ERR_SUCCESS;
    if (ctxt)
        exr_finish(&ctxt);
    if (!ok)
        return 0;
    *width = (long long)dw.max.x - dw.min.x + 1;
    *height = (long long)dw.max.y - dw.min.y + 1;
    return 1;
}

const float *hfr_exr_channel(const HfrExrImage *img, const char *name)
{
    return output_for(img, name);
}

const char *hfr_exr_attr(const HfrExrImage *img, const char *name)
{
    for (int i = 0; i < img->attr_count; i++)
        if (strcmp(img->attr_names[i], name) == 0)
            return img->attr_values[i];
    return NULL;
}

void hfr_exr_free(HfrExrImage *img)
{
    if (!img)
        return;
    for (int i = 0; i < img->channel_count; i++) {
        free(img->channel_names[i]);
        free(img->channel_data[i]);
    }
    for (int i = 0; i < img->attr_count; i++) {
        free(img->attr_names[i]);
        free(img->attr_values[i]);
    }
    free(img->channel_names);
    free(img->channel_data);
    free(img->attr_names);
    free(img->attr_values);
    memset(img, 0, sizeof *img);
}
