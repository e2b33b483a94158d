/* Pixels per work-item of the SIMD march (march_simd.cl): shared by the kernel and the host,
 * which sizes the launch with it. 16 fills an AVX-512 register of floats; 8 suits AVX2
 * (bench/simd_notes.md has the measurements). */
#ifndef HFR_MARCH_SIMD_LANES_H
#define HFR_MARCH_SIMD_LANES_H

#ifndef HFR_SIMD_LANES /* overridable with -D for measurements */
#define HFR_SIMD_LANES 16
#endif
/* A packet is a block of HFR_SIMD_COLUMNS x HFR_SIMD_ROWS pixels: a square block's rays stay
 * closer together than a row's, so its lanes finish their searches at more similar steps. */
#ifndef HFR_SIMD_ROWS
#define HFR_SIMD_ROWS 4
#endif
#define HFR_SIMD_COLUMNS (HFR_SIMD_LANES / HFR_SIMD_ROWS)
/* Blocks per work-group of the packet kernels, side by side in a row (host/cl/kernel_variant.c). */
#define HFR_SIMD_GROUP_BLOCKS 8

#endif
