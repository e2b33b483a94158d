/* The byte protocol between hfr and its image helper (hfr-image, image_helper_main.c) over a
 * stream socket: native-endian 32-bit words, strings as a length and bytes, images as three
 * dimensions and their floats. The two processes are always the same build on the same host. */
#ifndef HFR_IMAGE_WIRE_H
#define HFR_IMAGE_WIRE_H

#include <stddef.h>
#include <stdint.h>

#include "image_io.h"

enum { HFR_WIRE_FD = 3 }; /* the helper's end of the socket */

typedef enum HfrWireOp {
    HFR_WIRE_LOAD = 1, /* path, kind -> status, message, image */
    HFR_WIRE_PNG = 2,  /* path, width, height, channels, bits, srgb; then the helper asks for
                        * rows (HFR_WIRE_ROWS) until HFR_WIRE_DONE -> status, message */
    HFR_WIRE_TEXT = 3, /* x, y, size, text, rgb, image -> status, message, image */
    HFR_WIRE_PEAK = 4  /* -> the helper's own peak resident set (VmHWM, KiB; 0 unknown) */
} HfrWireOp;

/* What the helper sends while it writes a PNG: a request for rows, or the end. */
typedef enum HfrWireAsk {
    HFR_WIRE_DONE = 0, /* -> status, message follow */
    HFR_WIRE_ROWS = 1  /* y, rows -> rows * width * channels floats */
} HfrWireAsk;

/* Each returns 1 when the whole item went through, 0 on a closed or failed socket. */
int hfr_wire_send(int fd, const void *data, size_t bytes);
int hfr_wire_recv(int fd, void *data, size_t bytes);
int hfr_wire_send_u32(int fd, uint32_t v);
int hfr_wire_recv_u32(int fd, uint32_t *v);
int hfr_wire_send_str(int fd, const char *s);
/* Reads a string into buf (cap bytes with the terminator); longer ones fail. */
int hfr_wire_recv_str(int fd, char *buf, size_t cap);
int hfr_wire_send_image(int fd, const HfrImage *img);
/* Reads an image into a new malloc'd *img (free with hfr_image_free). */
int hfr_wire_recv_image(int fd, HfrImage *img);

#endif
