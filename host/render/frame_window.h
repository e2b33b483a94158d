/* A frame's window (`hfr render --crop`): which of the scene's pixels a render computes. The
 * image is the window; the camera still spans the whole frame (HfrCameraParams), so every
 * pixel of a crop is the same pixel of the full render, bit for bit. */
#ifndef HFR_FRAME_WINDOW_H
#define HFR_FRAME_WINDOW_H

#include "base/error.h"
#include "render/frame.h"

/* "x0,y0,x1,y1": four integers, nothing else (the bounds are checked against the frame later,
 * once the scene is loaded). The errors name --crop. */
HfrStatus hfr_frame_window_parse(const char *text, HfrCrop *crop, HfrError *err);
/* 0 <= x0 < x1 <= frame_width and 0 <= y0 < y1 <= frame_height, the frame being the scene's
 * (the errors name it); a zero crop (none) passes. */
HfrStatus hfr_frame_window_check(const HfrCrop *crop, const char *scene_path, int frame_width,
                                 int frame_height, HfrError *err);
/* The frame's size, window and origin: the crop's, or the whole frame's when there is none. */
void hfr_frame_window_set(HfrFrame *frame, int frame_width, int frame_height, const HfrCrop *crop);
/* The image's size: the crop's, or the whole frame's. */
void hfr_frame_window_size(int frame_width, int frame_height, const HfrCrop *crop, int *width,
                           int *height);

#endif
