/* image_io.h's OpenImageIO half for hfr itself: each call is a request to the image helper
 * (hfr-image, image_helper_main.c), started on first use beside hfr's own executable (or at
 * $HFR_IMAGE_HELPER) and ended by hfr_image_io_release. The helper's replies carry the very
 * statuses and messages the in-process implementation (image_io_oiio.cpp, which the helper and
 * the tests link) gives. Why a helper: DESIGN.md, "Image I/O in a helper process". */
#define _GNU_SOURCE /* SOCK_CLOEXEC */
#include "image_io.h"

#include <errno.h>
#include <limits.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "image_wire.h"
#include "proc_memory.h"

extern char **environ;

static struct {
    pid_t pid;
    int fd;             /* -1: no helper running */
    long hfr_rss_kb;    /* the most hfr held while this helper ran (sampled after each reply) */
    int kept;           /* it was kept across a release (hfr_image_io_keep) */
} helper = {0, -1, 0, 0};
static int keep_helper;     /* hfr_image_io_keep */
static long peak_beside_kb; /* the most hfr + a helper held together, over the helpers so far */

static void end_at_exit(void);

static void sample_hfr_rss(void)
{
    HfrProcMemory m;
    if (hfr_proc_memory_read(&m) && m.rss_kb > helper.hfr_rss_kb)
        helper.hfr_rss_kb = m.rss_kb;
}

/* $HFR_IMAGE_HELPER, else hfr-image in the folder of hfr's own executable. */
static int helper_path(char *out, size_t cap)
{
    const char *env = getenv("HFR_IMAGE_HELPER");
    if (env && *env)
        return snprintf(out, cap, "%s", env) < (int)cap;
    char self[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0)
        return 0;
    self[n] = '\0';
    char *slash = strrchr(self, '/');
    if (slash)
        *slash = '\0';
    return snprintf(out, cap, "%s/hfr-image", slash ? self : ".") < (int)cap;
}

static HfrStatus helper_start(const char *what, HfrError *err)
{
    if (helper.fd >= 0)
        return HFR_OK;
    char path[PATH_MAX + 16];
    if (!helper_path(path, sizeof path))
        return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: cannot locate the image helper hfr-image", what);
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: image helper: socketpair: %s", what, strerror(errno));
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, sv[1], HFR_WIRE_FD); /* dup2 clears CLOEXEC there */
    char *argv[] = {"hfr-image", NULL};
    pid_t pid;
    int rc = posix_spawn(&pid, path, &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    close(sv[1]);
    if (rc != 0) {
        close(sv[0]);
        return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: cannot start the image helper %s: %s", what,
                             path, strerror(rc));
    }
    helper.pid = pid;
    helper.fd = sv[0];
    helper.hfr_rss_kb = 0;
    sample_hfr_rss();
    static int reaped_at_exit;
    if (!reaped_at_exit)
        reaped_at_exit = atexit(end_at_exit) == 0;
    return HFR_OK;
}

/* Asks a helper that still answers for its peak, closes the socket, reaps it and books
 * hfr's level plus that peak; *how describes its end. */
static void helper_end(int answering, char *how, size_t cap)
{
    uint32_t helper_kb = 0;
    sample_hfr_rss();
    HfrProcMemory m; /* kept across hfr's own work: all of that may have run beside it */
    if (helper.kept && hfr_proc_memory_read(&m) && m.peak_kb > helper.hfr_rss_kb)
        helper.hfr_rss_kb = m.peak_kb;
    if (answering && hfr_wire_send_u32(helper.fd, HFR_WIRE_PEAK))
        hfr_wire_recv_u32(helper.fd, &helper_kb);
    close(helper.fd);
    int status = 0;
    pid_t got;
    while ((got = waitpid(helper.pid, &status, 0)) < 0 && errno == EINTR)
        ;
    if (helper.hfr_rss_kb + (long)helper_kb > peak_beside_kb)
        peak_beside_kb = helper.hfr_rss_kb + (long)helper_kb;
    if (how && got != helper.pid)
        snprintf(how, cap, "was lost");
    else if (how && WIFSIGNALED(status))
        snprintf(how, cap, "was killed by signal %d", WTERMSIG(status));
    else if (how)
        snprintf(how, cap, "exited with status %d", WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    helper.fd = -1;
    helper.pid = 0;
    helper.kept = 0;
}

/* The helper stopped answering (it crashed on a file, or was killed): an error naming the file. */
static HfrStatus helper_lost(const char *what, HfrError *err)
{
    char how[64];
    helper_end(0, how, sizeof how);
    return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: the image helper (hfr-image) %s before answering",
                         what, how);
}

/* Reads the reply's status and message into err; 0 when the helper is gone. */
static int recv_reply(HfrError *err)
{
    uint32_t status;
    HfrError got;
    if (!hfr_wire_recv_u32(helper.fd, &status) || !hfr_wire_recv_str(helper.fd, got.message, sizeof got.message))
        return 0;
    if (status != HFR_OK)
        hfr_error_set(err, (HfrStatus)status, "%s", got.message);
    return 1;
}

HfrStatus hfr_image_load(const char *path, HfrImageKind kind, HfrImage *out, HfrError *err)
{
    memset(out, 0, sizeof *out);
    if (helper_start(path, err) != HFR_OK)
        return err->status;
    if (!hfr_wire_send_u32(helper.fd, HFR_WIRE_LOAD) || !hfr_wire_send_str(helper.fd, path) ||
        !hfr_wire_send_u32(helper.fd, (uint32_t)kind) || !recv_reply(err))
        return helper_lost(path, err);
    if (err->status == HFR_OK && !hfr_wire_recv_image(helper.fd, out))
        return helper_lost(path, err);
    sample_hfr_rss();
    return err->status;
}

/* The helper checks the arguments (image_png.h) and asks for the rows band by band
 * (image_wire.h): neither process holds a second copy of the image. The whole-image writers
 * on top of this are image_png.c's. */
HfrStatus hfr_image_write_png_rows(const char *path, int width, int height, int channels,
                                   int bits, int srgb, HfrImageFillRows fill, void *user,
                                   HfrError *err)
{
    if (helper_start(path, err) != HFR_OK)
        return err->status;
    if (!hfr_wire_send_u32(helper.fd, HFR_WIRE_PNG) || !hfr_wire_send_str(helper.fd, path) ||
        !hfr_wire_send_u32(helper.fd, (uint32_t)width) || !hfr_wire_send_u32(helper.fd, (uint32_t)height) ||
        !hfr_wire_send_u32(helper.fd, (uint32_t)channels) || !hfr_wire_send_u32(helper.fd, (uint32_t)bits) ||
        !hfr_wire_send_u32(helper.fd, (uint32_t)srgb))
        return helper_lost(path, err);
    float *band = NULL;
    uint32_t ask = HFR_WIRE_DONE, y, rows, held = 0;
    size_t row = (size_t)(width > 0 ? width : 0) * (size_t)(channels > 0 ? channels : 0);
    int ok;
    while ((ok = hfr_wire_recv_u32(helper.fd, &ask)) && ask == HFR_WIRE_ROWS) {
        ok = hfr_wire_recv_u32(helper.fd, &y) && hfr_wire_recv_u32(helper.fd, &rows) &&
             (uint64_t)y + rows <= (uint64_t)(height > 0 ? height : 0);
        if (ok && rows > held) {
            free(band);
            held = (band = malloc(row * rows * sizeof(float))) ? rows : 0;
        }
        ok = ok && rows <= held && fill(user, (int)y, (int)rows, band) &&
             hfr_wire_send(helper.fd, band, row * rows * sizeof(float));
        if (!ok)
            break;
    }
    free(band);
    if (!ok || ask != HFR_WIRE_DONE || !recv_reply(err))
        return helper_lost(path, err);
    sample_hfr_rss();
    return err->status;
}

HfrStatus hfr_image_draw_text(HfrImage *img, int x, int y, int size, const char *text,
                              const float rgb[3], HfrError *err)
{
    if (!img || !img->pixels || img->width <= 0 || img->height <= 0 || img->channels <= 0)
        return hfr_error_set(err, HFR_ERR_INPUT, "label: no image to draw on");
    if (helper_start("label", err) != HFR_OK)
        return err->status;
    HfrImage drawn;
    if (!hfr_wire_send_u32(helper.fd, HFR_WIRE_TEXT) || !hfr_wire_send_u32(helper.fd, (uint32_t)x) ||
        !hfr_wire_send_u32(helper.fd, (uint32_t)y) || !hfr_wire_send_u32(helper.fd, (uint32_t)size) ||
        !hfr_wire_send_str(helper.fd, text) || !hfr_wire_send(helper.fd, rgb, 3 * sizeof(float)) ||
        !hfr_wire_send_image(helper.fd, img) || !recv_reply(err))
        return helper_lost("label", err);
    if (err->status != HFR_OK)
        return err->status;
    if (!hfr_wire_recv_image(helper.fd, &drawn))
        return helper_lost("label", err);
    if (drawn.width == img->width && drawn.height == img->height && drawn.channels == img->channels)
        memcpy(img->pixels, drawn.pixels,
               (size_t)img->width * (size_t)img->height * (size_t)img->channels * sizeof(float));
    hfr_image_free(&drawn);
    sample_hfr_rss();
    return HFR_OK;
}

/* At exit whatever the keep setting: the helper is reaped and its peak booked. */
static void end_at_exit(void)
{
    keep_helper = 0;
    hfr_image_io_release();
}

void hfr_image_io_release(void)
{
    if (helper.fd >= 0 && keep_helper)
        helper.kept = 1;
    else if (helper.fd >= 0)
        helper_end(1, NULL, 0);
}

void hfr_image_io_keep(int keep) { keep_helper = keep != 0; }

void hfr_image_io_prepare(void)
{
    HfrError ignored;
    hfr_error_clear(&ignored);
    helper_start("image helper", &ignored);
}

long hfr_image_io_peak_beside_kb(void) { return peak_beside_kb; }
