/* XXH64 (Yann Collet's xxHash, 64-bit variant), for keys over large buffers: the derived-map
 * cache hashes every texel of a height map on each load, where byte-wise FNV-1a would cost
 * about as much as building the max-mipmap (docs/decisions.md, "Derived maps"). Not a
 * defence against crafted input. */
#ifndef HFR_HASH64_H
#define HFR_HASH64_H

#include <stddef.h>
#include <stdint.h>

/* The XXH64 digest of size bytes at data with the given seed (equal to the reference
 * implementation's XXH64(data, size, seed)). */
uint64_t hfr_hash64(const void *data, size_t size, uint64_t seed);

#endif
