#include "render/frame_window.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>

static int has_crop(const HfrCrop *crop) { return crop && crop->x1 > 0; }

/* One decimal integer at *s (a digit or '-' first: strtol would skip spaces), up to the next
 * comma or the end; *s moves past it. */
static int parse_int(const char **s, int last, int *out)
{
    char *end = NULL;
    errno = 0;
    long v = strtol(*s, &end, 10);
    if (end == *s || errno || v < -1000000000L || v > 1000000000L || (last ? *end != '\0' : *end != ','))
        return 0;
    *out = (int)v;
    *s = end + (last ? 0 : 1);
    return 1;
}

/* where: "" before the scene is known, else "SCENE: " (the frame's size is the scene's). */
static HfrStatus check_axis(const HfrCrop *c, const char *where, char axis, int lo, int hi, int size,
                            HfrError *err)
{
    char crop[64];
    snprintf(crop, sizeof crop, "--crop %d,%d,%d,%d", c->x0, c->y0, c->x1, c->y1);
    if (lo < 0)
        return hfr_error_set(err, HFR_ERR_INPUT, "%s%s: %c0 %d is negative", where, crop, axis, lo);
    if (hi <= lo)
        return hfr_error_set(err, HFR_ERR_INPUT, "%s%s: %c1 %d must be greater than %c0 %d", where,
                             crop, axis, hi, axis, lo);
    if (hi > size)
        return hfr_error_set(err, HFR_ERR_INPUT, "%s%s: %c1 %d is past the frame's %s %d (camera.%s)",
                             where, crop, axis, hi, axis == 'x' ? "width" : "height", size,
                             axis == 'x' ? "width" : "height");
    return HFR_OK;
}

HfrStatus hfr_frame_window_parse(const char *text, HfrCrop *crop, HfrError *err)
{
    const char *s = text;
    int v[4];
    for (int i = 0; i < 4; i++)
        if (!(isdigit((unsigned char)*s) || *s == '-') || !parse_int(&s, i == 3, &v[i]))
            return hfr_error_set(err, HFR_ERR_INPUT, "--crop %s: expected x0,y0,x1,y1 (four integers: "
                                 "frame pixels, x1 and y1 exclusive)", text);
    crop->x0 = v[0], crop->y0 = v[1], crop->x1 = v[2], crop->y1 = v[3];
    /* what needs no frame, now: x1 > x0 >= 0 also keeps x1 off 0, which means "no crop" */
    if (check_axis(crop, "", 'x', crop->x0, crop->x1, INT_MAX, err) ||
        check_axis(crop, "", 'y', crop->y0, crop->y1, INT_MAX, err))
        return err->status;
    return HFR_OK;
}

HfrStatus hfr_frame_window_check(const HfrCrop *crop, const char *scene_path, int frame_width,
                                 int frame_height, HfrError *err)
{
    if (!has_crop(crop))
        return HFR_OK;
    char where[4200];
    snprintf(where, sizeof where, "%.4096s: ", scene_path);
    if (check_axis(crop, where, 'x', crop->x0, crop->x1, frame_width, err) ||
        check_axis(crop, where, 'y', crop->y0, crop->y1, frame_height, err))
        return err->status;
    return HFR_OK;
}

void hfr_frame_window_size(int frame_width, int frame_height, const HfrCrop *crop, int *width,
                           int *height)
{
    *width = has_crop(crop) ? crop->x1 - crop->x0 : frame_width;
    *height = has_crop(crop) ? crop->y1 - crop->y0 : frame_height;
}

void hfr_frame_window_set(HfrFrame *frame, int frame_width, int frame_height, const HfrCrop *crop)
{
    frame->frame_width = frame_width;
    frame->frame_height = frame_height;
    frame->origin_x = has_crop(crop) ? crop->x0 : 0;
    frame->origin_y = has_crop(crop) ? crop->y0 : 0;
    hfr_frame_window_size(frame_width, frame_height, crop, &frame->width, &frame->height);
}
