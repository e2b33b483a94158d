/* A growing text in memory, written with printf formats: the bench's markdown is built this
 * way. A failed allocation or format marks the text failed; later writes do nothing. */
#ifndef HFR_TEXT_BUFFER_H
#define HFR_TEXT_BUFFER_H

#include <stddef.h>

typedef struct HfrText {
    char *data;
    size_t len, cap;
    int failed;
} HfrText;

void hfr_text_put(HfrText *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* The text (the caller frees it), or NULL when any write failed (the text is freed). */
char *hfr_text_take(HfrText *t);

#endif
