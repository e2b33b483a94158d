/* Pixels per work-item of the SIMD march (march_simd.cl): shared by the kernel and the host,
 * which sizes the launch with it. The host builds the packet kernels with
 * -DHFR_SIMD_LANES=<the device's float vector width>: 16 fills an AVX-512 register of floats,
 * 8 an AVX2 one (host/cl/simd_width.c; bench/simd_notes.md has the measurements). The default
 * is what a build without the option (the tests' own programs) gets. */
#ifndef HFR_MARCH_SIMD_LANES_H
#define HFR_MARCH_SIMD_LANES_H

#ifndef HFR_SIMD_LANES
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
/* 1: the linear searches refill finished lanes (packet/hfr_march_refill.h); 0: each block is
 * a packet that runs until its last lane is done. The hits are the same. Off by default: refill
 * raises the lanes' utilisation (0.79-0.92 -> 0.85-0.93 on the bench's scenes) but its state
 * machine and extra set-ups cost more than the idle lanes did (pom 32 march +30-70 % CPU time,
 * bench/simd_notes.md, "Lane refill"); the bench builds both. */
#ifndef HFR_SIMD_REFILL
#define HFR_SIMD_REFILL 0
#endif
/* Blocks a work-item of the packet march takes with lane refill, side by side in a row: its
 * queue of pixels, shared by its lanes. One work-item per work-group (HFR_SIMD_GROUP_BLOCKS /
 * this) keeps a work-group's pixels as without. Not overridable: the host sizes the launch with
 * it (HfrFrameBuffers.simd_item_blocks). Without refill, and in the shade kernel, a work-item
 * takes one block. */
#define HFR_SIMD_QUEUE_BLOCKS 8
#define HFR_SIMD_ITEM_BLOCKS (HFR_SIMD_REFILL ? HFR_SIMD_QUEUE_BLOCKS : 1)
/* Refill when at least this many lanes are idle (or none has work): each refill computes a
 * packet's rays, so refilling for every finished lane costs more set-ups than it saves samples
 * (bench/simd_notes.md, "Lane refill": a quarter of the lanes, 0.91-0.94 busy, took the same
 * CPU time as half, 0.85-0.88). */
#ifndef HFR_SIMD_REFILL_LANES
#define HFR_SIMD_REFILL_LANES (HFR_SIMD_LANES / 4)
#endif
/* Slots of the lane counters of a -DHFR_COUNT_LANES build: a work-item adds its counts into slot
 * (its linear id mod this), three uints each (issued and useful lane-iterations, packet
 * set-ups), so no slot's sum overflows and the atomics rarely meet. The host sums them
 * (host/render/lane_counts.c). */
#define HFR_LANE_COUNT_SLOTS 4096

#endif
