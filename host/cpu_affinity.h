/* One worker thread per CPU, pinned (thread i on CPU i), for PoCL's pthread device and for the
 * native renderer's OpenMP team. Unpinned, the scheduler of this project's shared 2-core VM now
 * and then ran both of a launch's workers on one core: a march at ~1.5x its time on one
 * thread's worth of CPU (bench/simd_notes.md, "Pinned workers"). Applied only where the user has
 * not chosen (POCL_AFFINITY; OMP_PROC_BIND, OMP_PLACES, GOMP_CPU_AFFINITY unset) and where it is
 * safe: the process may run on every online CPU, numbered 0..N-1 (PoCL pins worker i to CPU i
 * and aborts where the call fails, e.g. in a container confined to other CPUs). */
#ifndef HFR_CPU_AFFINITY_H
#define HFR_CPU_AFFINITY_H

/* Sets POCL_AFFINITY=1 for this process where the rules above allow; call before the first
 * OpenCL call (PoCL reads it when it starts its threads). Returns 1 if it set it. */
int hfr_cpu_affinity_pin_pocl(void);
/* Pins OpenMP thread i to CPU i (once per process) where the rules above allow. Returns the
 * number of threads pinned, 0 if none. */
int hfr_cpu_affinity_pin_openmp(void);

#endif
