#define _GNU_SOURCE /* MSG_NOSIGNAL */
#include "image_wire.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>

/* A sane bound on what an image message may claim (OIIO's own checks come first). */
#define WIRE_MAX_FLOATS ((uint64_t)1 << 32)

int hfr_wire_send(int fd, const void *data, size_t bytes)
{
    const char *p = data;
    while (bytes > 0) {
        /* MSG_NOSIGNAL: a helper that died is an error here, not a SIGPIPE for hfr */
        ssize_t n = send(fd, p, bytes, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return 0;
        p += n;
        bytes -= (size_t)n;
    }
    return 1;
}

int hfr_wire_recv(int fd, void *data, size_t bytes)
{
    char *p = data;
    while (bytes > 0) {
        ssize_t n = recv(fd, p, bytes, 0);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return 0;
        p += n;
        bytes -= (size_t)n;
    }
    return 1;
}

int hfr_wire_send_u32(int fd, uint32_t v) { return hfr_wire_send(fd, &v, sizeof v); }
int hfr_wire_recv_u32(int fd, uint32_t *v) { return hfr_wire_recv(fd, v, sizeof *v); }

int hfr_wire_send_str(int fd, const char *s)
{
    size_t n = strlen(s);
    return n <= UINT32_MAX && hfr_wire_send_u32(fd, (uint32_t)n) && hfr_wire_send(fd, s, n);
}

int hfr_wire_recv_str(int fd, char *buf, size_t cap)
{
    uint32_t n;
    if (!hfr_wire_recv_u32(fd, &n) || (size_t)n >= cap || !hfr_wire_recv(fd, buf, n))
        return 0;
    buf[n] = '\0';
    return 1;
}

static uint64_t float_count(const HfrImage *img)
{
    return (uint64_t)img->width * (uint64_t)img->height * (uint64_t)img->channels;
}

int hfr_wire_send_image(int fd, const HfrImage *img)
{
    return hfr_wire_send_u32(fd, (uint32_t)img->width) && hfr_wire_send_u32(fd, (uint32_t)img->height) &&
           hfr_wire_send_u32(fd, (uint32_t)img->channels) &&
           hfr_wire_send(fd, img->pixels, (size_t)float_count(img) * sizeof(float));
}

int hfr_wire_recv_image(int fd, HfrImage *img)
{
    uint32_t d[3];
    memset(img, 0, sizeof *img);
    for (int i = 0; i < 3; i++)
        if (!hfr_wire_recv_u32(fd, &d[i]) || d[i] == 0 || d[i] > INT32_MAX)
            return 0;
    HfrImage in = {(int)d[0], (int)d[1], (int)d[2], NULL};
    uint64_t count = float_count(&in);
    if (count > WIRE_MAX_FLOATS || !(in.pixels = malloc((size_t)count * sizeof(float))))
        return 0;
    if (!hfr_wire_recv(fd, in.pixels, (size_t)count * sizeof(float))) {
        free(in.pixels);
        return 0;
    }
    *img = in;
    return 1;
}
