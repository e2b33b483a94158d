#define _POSIX_C_SOURCE 200809L
#include "base/stderr_capture.h"

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

void hfr_stderr_capture_begin(HfrStderrCapture *c)
{
    c->saved_fd = -1;
    c->file = NULL;
    fflush(stderr);
    FILE *f = tmpfile(); /* unlinked at once: nothing is left behind, whatever happens */
    if (!f)
        return;
    int saved = dup(STDERR_FILENO);
    if (saved < 0 || dup2(fileno(f), STDERR_FILENO) < 0) {
        if (saved >= 0)
            close(saved);
        fclose(f);
        return;
    }
    c->saved_fd = saved;
    c->file = f;
}

static char *read_all(FILE *f)
{
    long size = ftell(f);
    char *text = size >= 0 ? malloc((size_t)size + 1) : NULL;
    if (!text)
        return NULL;
    rewind(f);
    size_t got = fread(text, 1, (size_t)size, f);
    text[got] = '\0';
    return text;
}

char *hfr_stderr_capture_end(HfrStderrCapture *c)
{
    if (c->saved_fd < 0)
        return NULL;
    fflush(stderr);
    dup2(c->saved_fd, STDERR_FILENO);
    close(c->saved_fd);
    FILE *f = c->file;
    /* fd 2 wrote through its own offset, shared with f's descriptor: the end is where it is */
    fseek(f, 0, SEEK_END);
    char *text = read_all(f);
    fclose(f);
    c->saved_fd = -1;
    c->file = NULL;
    return text;
}
