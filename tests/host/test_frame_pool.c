/* The frame pool (host/base/frame_pool.c): a given array comes back for the same size and an
 * alignment it meets, never for another size; what it cannot keep is freed (ASan/LSan see
 * leaks and double frees); drain empties it. */
#include <stdint.h>
#include <stdlib.h>

#include "base/frame_pool.h"
#include "test_util.h"

static void test_reuse_by_size(void)
{
    void *a = hfr_frame_pool_take(1 << 20, 64);
    CHECK(a != NULL && (uintptr_t)a % 4096 == 0); /* page-aligned whatever was asked */
    hfr_frame_pool_give(a, 1 << 20);
    void *b = hfr_frame_pool_take(1 << 21, 64); /* another size: a new array */
    CHECK(b != NULL && b != a);
    void *c = hfr_frame_pool_take(1 << 20, 4096); /* the same size: the kept one */
    CHECK(c == a);
    void *d = hfr_frame_pool_take(1 << 20, 64); /* already taken: a new one */
    CHECK(d != NULL && d != a);
    hfr_frame_pool_give(b, 1 << 21);
    hfr_frame_pool_give(c, 1 << 20);
    hfr_frame_pool_give(d, 1 << 20);
    hfr_frame_pool_give(NULL, 1 << 20); /* ignored */
    hfr_frame_pool_drain(); /* frees b, c, d: LSan would report them otherwise */
}

static void test_alignment_and_overflow(void)
{
    /* a malloc'd array (as tests build frames) is not handed out for a page-aligned request */
    char *m = malloc(4096);
    CHECK(m != NULL);
    hfr_frame_pool_give(m, 4096);
    void *p = hfr_frame_pool_take(4096, 4096);
    CHECK(p != NULL && (uintptr_t)p % 4096 == 0);
    CHECK(p != (void *)m || (uintptr_t)m % 4096 == 0);
    hfr_frame_pool_give(p, 4096);
    /* more arrays than slots: the pool frees what it cannot keep (LSan checks) */
    for (int i = 0; i < 10; i++)
        hfr_frame_pool_give(hfr_frame_pool_take(8192 + 64 * (size_t)i, 64), 8192 + 64 * (size_t)i);
    hfr_frame_pool_drain();
}

int main(void)
{
    test_reuse_by_size();
    test_alignment_and_overflow();
    return test_report("test_frame_pool");
}
