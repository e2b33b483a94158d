# Sources of `hfr gen` (procedural assets).
target_sources(hfr_core PRIVATE cmd_gen.c)
