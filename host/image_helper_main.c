/* hfr-image: the process that runs OpenImageIO for hfr (image_io_client.c). OpenImageIO brings
 * some 260 libraries, about 120 MB resident once loaded, and a loaded OpenImageIO cannot be
 * unloaded (its C++ unique symbols pin it): hfr keeps it out of the process that holds a frame
 * by asking this helper to decode textures and write PNGs. A decoder that crashes on a bad
 * file takes down the helper, not the render: hfr reports it as an error naming the file.
 *
 * It serves requests on the socket at fd HFR_WIRE_FD (image_wire.h) until hfr closes it. Not
 * meant to be run by hand. */
#define _POSIX_C_SOURCE 200809L
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "error.h"
#include "file_util.h"
#include "image_io.h"
#include "image_wire.h"
#include "proc_memory.h"

/* As in tests/host/test_image_io.c: OpenImageIO 2.4's PNG reader loses 31 bytes per truncated
 * PNG inside a libpng callback. ASan builds read these hooks (elsewhere they are unused); the
 * slow unwinder lets the suppression see OIIO's frames through libstdc++. */
const char *__asan_default_options(void);
const char *__asan_default_options(void) { return "fast_unwind_on_malloc=0"; }
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void) { return "leak:PNGInput::PngReadCallback\n"; }

static int reply(int fd, const HfrError *err)
{
    return hfr_wire_send_u32(fd, (uint32_t)err->status) && hfr_wire_send_str(fd, err->message);
}

static int serve_load(int fd)
{
    char path[4096];
    uint32_t kind;
    if (!hfr_wire_recv_str(fd, path, sizeof path) || !hfr_wire_recv_u32(fd, &kind))
        return 0;
    HfrError err;
    hfr_error_clear(&err);
    HfrImage img;
    hfr_image_load(path, kind == HFR_IMAGE_COLOR ? HFR_IMAGE_COLOR : HFR_IMAGE_DATA, &img, &err);
    int ok = reply(fd, &err) && (err.status != HFR_OK || hfr_wire_send_image(fd, &img));
    hfr_image_free(&img);
    return ok;
}

/* The rows of the PNG being written, asked of hfr band by band. */
typedef struct Rows {
    int fd, width, channels, broken;
} Rows;

static int ask_rows(void *user, int y, int rows, float *dst)
{
    Rows *r = user;
    size_t floats = (size_t)rows * (size_t)r->width * (size_t)r->channels;
    r->broken = !hfr_wire_send_u32(r->fd, HFR_WIRE_ROWS) || !hfr_wire_send_u32(r->fd, (uint32_t)y) ||
                !hfr_wire_send_u32(r->fd, (uint32_t)rows) || !hfr_wire_recv(r->fd, dst, floats * sizeof(float));
    return !r->broken;
}

static int serve_png(int fd)
{
    char path[4096];
    uint32_t width, height, channels, bits, srgb;
    if (!hfr_wire_recv_str(fd, path, sizeof path) || !hfr_wire_recv_u32(fd, &width) ||
        !hfr_wire_recv_u32(fd, &height) || !hfr_wire_recv_u32(fd, &channels) ||
        !hfr_wire_recv_u32(fd, &bits) || !hfr_wire_recv_u32(fd, &srgb) || width > INT32_MAX ||
        height > INT32_MAX || channels > 4)
        return 0;
    HfrError err;
    hfr_error_clear(&err);
    Rows rows = {fd, (int)width, (int)channels, 0};
    hfr_image_write_png_rows(path, (int)width, (int)height, (int)channels, (int)bits, (int)srgb,
                             ask_rows, &rows, &err);
    return !rows.broken && hfr_wire_send_u32(fd, HFR_WIRE_DONE) && reply(fd, &err);
}

static int serve_text(int fd)
{
    uint32_t x, y, size;
    char text[1024];
    float rgb[3];
    HfrImage img;
    if (!hfr_wire_recv_u32(fd, &x) || !hfr_wire_recv_u32(fd, &y) || !hfr_wire_recv_u32(fd, &size) ||
        !hfr_wire_recv_str(fd, text, sizeof text) || !hfr_wire_recv(fd, rgb, sizeof rgb) ||
        !hfr_wire_recv_image(fd, &img))
        return 0;
    HfrError err;
    hfr_error_clear(&err);
    hfr_image_draw_text(&img, (int)x, (int)y, (int)size, text, rgb, &err);
    int ok = reply(fd, &err) && (err.status != HFR_OK || hfr_wire_send_image(fd, &img));
    hfr_image_free(&img);
    return ok;
}

/* Its own VmHWM: wait4's ru_maxrss would also count hfr's memory, which the helper shared
 * between posix_spawn's clone and its exec. */
static int serve_peak(int fd)
{
    HfrProcMemory m;
    uint32_t kb = hfr_proc_memory_read(&m) && m.peak_kb > 0 ? (uint32_t)m.peak_kb : 0u;
    return hfr_wire_send_u32(fd, kb);
}

/* An interrupted write removes its temp file, as hfr's own writes do. */
static void on_signal(int sig)
{
    hfr_file_remove_tracked_temps();
    signal(sig, SIG_DFL);
    raise(sig);
}

int main(void)
{
    struct stat st;
    if (fstat(HFR_WIRE_FD, &st) != 0 || !S_ISSOCK(st.st_mode)) {
        fputs("hfr-image: the image helper of hfr, started by it; not a command\n", stderr);
        return 2;
    }
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    uint32_t op;
    while (hfr_wire_recv_u32(HFR_WIRE_FD, &op)) {
        int ok = op == HFR_WIRE_LOAD ? serve_load(HFR_WIRE_FD)
               : op == HFR_WIRE_PNG  ? serve_png(HFR_WIRE_FD)
               : op == HFR_WIRE_TEXT ? serve_text(HFR_WIRE_FD)
               : op == HFR_WIRE_PEAK ? serve_peak(HFR_WIRE_FD) : 0;
        if (!ok)
            return 1; /* a broken request or hfr gone: hfr reports what it was waiting for */
    }
    return 0; /* hfr closed the socket: done */
}
