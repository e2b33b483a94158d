# Sources of `hfr bench` (bench/README.md): sweep, timing, fits, memory, environment, report.
target_sources(hfr_core_base PRIVATE cmd_bench.c bench_cases.c bench_run.c bench_fit.c bench_memory.c
                                bench_markdown.c
                                bench_env.c bench_scaling.c bench_targets.c bench_report.c)

# The build record in results.json: build type, compiler and the C flags this build used.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _hfr_bench_config)
get_directory_property(_hfr_bench_options COMPILE_OPTIONS)
string(REPLACE ";" " " _hfr_bench_options "${_hfr_bench_options}")
set(HFR_BENCH_C_FLAGS "${CMAKE_C_FLAGS} ${CMAKE_C_FLAGS_${_hfr_bench_config}} ${_hfr_bench_options}")
string(STRIP "${HFR_BENCH_C_FLAGS}" HFR_BENCH_C_FLAGS)
string(REPLACE "\\" "\\\\" HFR_BENCH_C_FLAGS "${HFR_BENCH_C_FLAGS}")
string(REPLACE "\"" "\\\"" HFR_BENCH_C_FLAGS "${HFR_BENCH_C_FLAGS}")
set(HFR_BENCH_BUILD_TYPE "${CMAKE_BUILD_TYPE}")
if(NOT HFR_BENCH_BUILD_TYPE)
  set(HFR_BENCH_BUILD_TYPE "none")
endif()
# The default scene and `git rev-parse` are looked up here when not run from the source root.
set(HFR_BENCH_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/bench_build.h.in
               ${PROJECT_BINARY_DIR}/generated/bench_build.h @ONLY)
