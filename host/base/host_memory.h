/* How much memory this host can give hfr now, for the frame budget's default
 * (render/frame_budget.h; docs/decisions.md, "Memory budget"). */
#ifndef HFR_HOST_MEMORY_H
#define HFR_HOST_MEMORY_H

/* Bytes that can be allocated without swapping or the OOM killer: MemAvailable of
 * /proc/meminfo, lowered to the headroom of a cgroup v2 limit (memory.max - memory.current)
 * where one is set; the physical memory where /proc/meminfo cannot be read. *source names
 * which ("MemAvailable", "the cgroup's memory.max", "physical memory"). 0 when none is known. */
unsigned long long hfr_host_memory_available(const char **source);

#endif
