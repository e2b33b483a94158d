/* The textures of a context's last frame, kept on the device for the next frame that uses the
 * same files (same paths, sizes and modification times), with each derived map a frame made of
 * them under the parameters it was made with (a max-mipmap per address mode and height
 * convention; derived_maps.h). Loading and decoding a 1024^2 scene's maps and
 * building its pyramid costs ~60-80 ms per frame, which `hfr compare` and `hfr grid` otherwise
 * pay for every configuration of one map. The device buffers are held by reference; nothing is
 * copied, so a single render's memory does not change. */
#ifndef HFR_TEXTURE_CACHE_H
#define HFR_TEXTURE_CACHE_H

#include "cl/cl_runtime.h"
#include "render/derived_maps.h"
#include "scene/scene.h"
#include "render/stages.h"
#include "render/textures.h"

/* The scene's texture identity into key (0 when a map cannot be stat'ed: no caching then,
 * loading reports the error). */
int hfr_texture_cache_key(const HfrScene *scene, char *key, size_t size);
/* 1 and the kept textures' sizes and flags (no host pixels, no derived maps) with retained
 * buffers in b->height, albedo, normal, when the context holds textures of this key. */
int hfr_texture_cache_get(HfrClContext *ctx, const char *key, HfrTextures *meta, HfrFrameBuffers *b);
/* Keeps the frame's texture buffers (retained) and their sizes and flags under key. */
void hfr_texture_cache_put(HfrClContext *ctx, const char *key, const HfrTextures *meta,
                           const HfrFrameBuffers *b);
/* 1 and a retained buffer in *mem when the kept textures of this key hold map id made with
 * these parameters. */
int hfr_texture_cache_get_derived(HfrClContext *ctx, const char *key, HfrDerivedMapId id,
                                  const int32_t params[HFR_DERIVED_PARAMS], cl_mem *mem);
/* Keeps mem (retained) as map id with these parameters beside the kept textures of this key
 * (replacing the one it held); nothing when the context keeps other textures. */
void hfr_texture_cache_put_derived(HfrClContext *ctx, const char *key, HfrDerivedMapId id,
                                   const int32_t params[HFR_DERIVED_PARAMS], cl_mem mem);
/* Releases what the context kept. */
void hfr_texture_cache_forget(HfrClContext *ctx);

#endif
