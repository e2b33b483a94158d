/* One worker thread per CPU, pinned (thread i on CPU i), for PoCL's pthread device and for the
 * native renderer's OpenMP team. Unpinned, the scheduler of this project's shared 2-core VM now
 * and then ran both of a launch's workers on one core: a march at ~1.5x its time on one
 * thread's worth of CPU (bench/simd_notes.md, "Pinned workers"). Applied only where the user has
 * not chosen (POCL_AFFINITY; OMP_PROC_BIND, OMP_PLACES, GOMP_CPU_AFFINITY unset) and where it is
 * safe: the process may run on every online CPU, numbered 0..N-1 (PoCL pins worker i to CPU i
 * and aborts where the call fails, e.g. in a container confined to other CPUs, or where
 * $POCL_MAX_PTHREAD_COUNT asks for more threads than there are CPUs). */
#ifndef HFR_CPU_AFFINITY_H
#define HFR_CPU_AFFINITY_H

/* Sets POCL_AFFINITY=1 for this process where the rules above allow; call before the first
 * OpenCL call (PoCL reads it when it starts its threads). Returns 1 if it set it. */
int hfr_cpu_affinity_pin_pocl(void);
/* Pins OpenMP thread i to CPU i for a native frame's parallel loops where the rules above
 * allow: the team's other threads once per process (libgomp keeps them), the calling thread,
 * which is the team's thread 0, until hfr_cpu_affinity_openmp_end. Returns the number of
 * threads pinned, 0 if none. */
int hfr_cpu_affinity_openmp_begin(void);
/* Gives the calling thread back the CPUs it had before hfr_cpu_affinity_openmp_begin: left on
 * CPU 0, it confined what it did and started afterwards, the bench's child `hfr render`
 * included, to one CPU. No-op without a matching begin. */
void hfr_cpu_affinity_openmp_end(void);

#endif
