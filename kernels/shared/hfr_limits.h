/* Limits that bound every kernel loop, so no input can hang a device. The host validates
 * scene parameters against the same numbers. */
#ifndef HFR_LIMITS_H
#define HFR_LIMITS_H

#define HFR_MAX_LINEAR_STEPS 1024 /* linear search samples per ray */
#define HFR_MAX_REFINE_STEPS 32   /* secant / binary estimates */
#define HFR_MAX_SHADOW_STEPS 1024 /* samples along a shadow ray */

#endif
