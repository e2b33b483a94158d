#define _POSIX_C_SOURCE 200809L /* lstat */
#include "study/compare_images.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "io/image_io.h"

void hfr_compare_images_ramp(float t, float rgb[3])
{
    /* viridis (matplotlib) at 0, 1/8, ..., 1: perceptually uniform, readable in grey */
    static const unsigned stops[9] = {0x440154, 0x482878, 0x3E4A89, 0x31688E, 0x26828E,
                                      0x1F9E89, 0x35B779, 0x6DCD59, 0xFDE725};
    t = t > 0.0f ? (t < 1.0f ? t : 1.0f) : 0.0f; /* NaN becomes 0 */
    float x = t * 8.0f;
    int i = (int)x < 7 ? (int)x : 7;
    float f = x - (float)i;
    for (int c = 0; c < 3; c++) {
        int shift = 16 - 8 * c;
        float a = (float)((stops[i] >> shift) & 0xFF) / 255.0f;
        float b = (float)((stops[i + 1] >> shift) & 0xFF) / 255.0f;
        rgb[c] = a + (b - a) * f;
    }
}

double hfr_compare_images_scale(double p99_uv) { return p99_uv > 1.0 ? p99_uv : 1.0; }

static void path_for(const char *dir, const char *key, const char *suffix, char *out, size_t size)
{
    char slug[1100];
    hfr_compare_images_slug(key, slug, sizeof slug);
    snprintf(out, size, "%s/%s_%s", dir, slug, suffix);
}

static HfrStatus new_image(int w, int h, int channels, HfrImage *img, HfrError *err)
{
    *img = (HfrImage){w, h, channels, calloc((size_t)w * (size_t)h * (size_t)channels, sizeof(float))};
    if (!img->pixels)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "compare: out of host memory");
    return HFR_OK;
}

static HfrStatus write_render(const char *path, const HfrFrame *f, HfrError *err)
{
    HfrImage img;
    size_t n = (size_t)f->width * (size_t)f->height;
    if (new_image(f->width, f->height, 3, &img, err) != HFR_OK)
        return err->status;
    for (size_t i = 0; i < n; i++)
        for (int c = 0; c < 3; c++)
            img.pixels[3 * i + (size_t)c] = f->rgba[4 * i + (size_t)c];
    hfr_image_write_png(path, &img, 8, 1, err);
    hfr_image_free(&img);
    return err->status;
}

static HfrStatus write_error_exr(const char *path, const char *key, int w, int h,
                                 const HfrPixelError *px, double p99_uv, HfrError *err)
{
    size_t n = (size_t)w * (size_t)h;
    float *data = malloc(n * sizeof *data);
    if (!data)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "compare: out of host memory");
    for (size_t i = 0; i < n; i++)
        data[i] = px[i].uv_texels; /* 0 where not both hit (the kernel's convention) */
    HfrExrChannel ch = {"error.Y", data};
    /* the p99 sets the heat map's colour bar (max(1, p99)): hfr report says where it clips */
    HfrExrAttr attrs[3] = {{"hfr.config", HFR_EXR_ATTR_STRING, key, 0.0f},
                           {"hfr.errorUnits", HFR_EXR_ATTR_STRING, "texels (hit uv)", 0.0f},
                           {"hfr.p99Texels", HFR_EXR_ATTR_FLOAT, NULL, (float)p99_uv}};
    hfr_exr_write(path, w, h, &ch, 1, attrs, 3, err);
    free(data);
    return err->status;
}

static void set_rgb(HfrImage *img, int x, int y, const float rgb[3])
{
    float *p = img->pixels + 3 * ((size_t)y * (size_t)img->width + (size_t)x);
    p[0] = rgb[0], p[1] = rgb[1], p[2] = rgb[2];
}

/* The map: ramp over [0, scale] texels where both hit, silhouette colour where one does,
 * black where neither. */
static void paint_heat(HfrImage *img, int w, int h, const HfrPixelError *px, double scale)
{
    const float silhouette[3] = HFR_COMPARE_SILHOUETTE_RGB, black[3] = {0, 0, 0};
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const HfrPixelError *e = &px[(size_t)y * (size_t)w + (size_t)x];
            float rgb[3];
            if (e->flags & HFR_METRICS_BOTH_HIT)
                hfr_compare_images_ramp((float)(e->uv_texels / scale), rgb);
            set_rgb(img, x, y, (e->flags & HFR_METRICS_BOTH_HIT) ? rgb
                               : (e->flags & HFR_METRICS_ONE_HIT) ? silhouette : black);
        }
}

typedef struct Legend {
    int x0, width, text_size, bar_top, bar_bottom;
} Legend;

/* A strip right of the map: "texels" on top, a vertical bar (top = scale), three values. */
static Legend legend_layout(int w, int h)
{
    Legend l;
    l.text_size = h / 10 < 9 ? 9 : (h / 10 > 16 ? 16 : h / 10);
    l.x0 = w;
    l.width = 5 * l.text_size + 16;
    l.bar_top = 2 * l.text_size + 2; /* below the title, room for the top value's label */
    l.bar_bottom = h - l.text_size / 2 - 2;
    return l;
}

static void paint_bar(HfrImage *img, const Legend *l)
{
    for (int y = l->bar_top; y <= l->bar_bottom; y++) {
        float rgb[3];
        hfr_compare_images_ramp((float)(l->bar_bottom - y) / (float)(l->bar_bottom - l->bar_top), rgb);
        for (int x = l->x0 + 4; x < l->x0 + 12; x++)
            set_rgb(img, x, y, rgb);
    }
}

static HfrStatus label_bar(HfrImage *img, const Legend *l, double scale, HfrError *err)
{
    const float white[3] = {1.0f, 1.0f, 1.0f};
    const double values[3] = {scale, 0.5 * scale, 0.0};
    const int ys[3] = {l->bar_top, (l->bar_top + l->bar_bottom) / 2, l->bar_bottom};
    if (hfr_image_draw_text(img, l->x0 + 3, 2, l->text_size, "texels", white, err) != HFR_OK)
        return err->status;
    for (int i = 0; i < 3; i++) {
        char text[32];
        snprintf(text, sizeof text, "%.3g", values[i]);
        if (hfr_image_draw_text(img, l->x0 + 15, ys[i] - l->text_size / 2, l->text_size, text,
                                white, err) != HFR_OK)
            return err->status;
    }
    return HFR_OK;
}

static HfrStatus write_error_png(const char *path, int w, int h, const HfrPixelError *px,
                                 double p99_uv, HfrError *err)
{
    Legend l = legend_layout(w, h);
    HfrImage img;
    double scale = hfr_compare_images_scale(p99_uv);
    if (new_image(w + l.width, h, 3, &img, err) != HFR_OK)
        return err->status;
    paint_heat(&img, w, h, px, scale);
    if (l.bar_bottom > l.bar_top)
        paint_bar(&img, &l);
    if (label_bar(&img, &l, scale, err) == HFR_OK)
        hfr_image_write_png(path, &img, 8, 0, err); /* the ramp is display-encoded already */
    hfr_image_free(&img);
    return err->status;
}

static HfrStatus write_layer_png(const char *path, int w, int h, const HfrPixelError *px, HfrError *err)
{
    HfrImage img;
    size_t n = (size_t)w * (size_t)h;
    if (new_image(w, h, 1, &img, err) != HFR_OK)
        return err->status;
    for (size_t i = 0; i < n; i++)
        img.pixels[i] = (px[i].flags & HFR_METRICS_LAYER) ? 1.0f : 0.0f;
    hfr_image_write_png(path, &img, 8, 0, err);
    hfr_image_free(&img);
    return err->status;
}

HfrStatus hfr_compare_images_write(const char *dir, const char *key, const HfrFrame *frame,
                                   const HfrPixelError *px, double p99_uv, HfrError *err)
{
    char path[4400];
    int w = frame->width, h = frame->height;
    path_for(dir, key, "render.png", path, sizeof path);
    if (write_render(path, frame, err) != HFR_OK)
        return err->status;
    path_for(dir, key, "error.exr", path, sizeof path);
    if (write_error_exr(path, key, w, h, px, p99_uv, err) != HFR_OK)
        return err->status;
    path_for(dir, key, "error.png", path, sizeof path);
    if (write_error_png(path, w, h, px, p99_uv, err) != HFR_OK)
        return err->status;
    path_for(dir, key, "layer.png", path, sizeof path);
    return write_layer_png(path, w, h, px, err);
}

/* The four names hfr_compare_images_write uses, checked before anything is rendered: what is
 * there must be nothing or a regular file, since a link would be written through (perhaps out
 * of the results folder) and anything else replaced by a regular file. */
HfrStatus hfr_compare_images_check(const char *dir, const char *key, HfrError *err)
{
    static const char *const suffixes[] = {"render.png", "error.exr", "error.png", "layer.png"};
    char path[4400];
    for (int i = 0; i < 4; i++) {
        struct stat st;
        path_for(dir, key, suffixes[i], path, sizeof path);
        if (lstat(path, &st) == 0 && !S_ISREG(st.st_mode))
            return hfr_error_set(err, HFR_ERR_IO,
                                 "%s: %s, not a regular file: hfr compare writes only regular files "
                                 "in its results folder", path,
                                 S_ISLNK(st.st_mode) ? "a symbolic link" : S_ISDIR(st.st_mode) ? "a folder" : "a special file");
    }
    return HFR_OK;
}

int hfr_compare_images_complete(const char *dir, const char *key)
{
    static const char *const pngs[3] = {"render.png", "error.png", "layer.png"};
    char path[4400];
    long long w, h;
    for (int i = 0; i < 3; i++) {
        path_for(dir, key, pngs[i], path, sizeof path);
        if (!hfr_image_png_complete(path))
            return 0;
    }
    /* the EXR writer always reported its failures: a readable header is enough */
    path_for(dir, key, "error.exr", path, sizeof path);
    return hfr_exr_declared_size(path, &w, &h) == 1;
}
