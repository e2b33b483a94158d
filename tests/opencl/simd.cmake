# The SIMD (packet) march and shade for CPU devices: parity with the per-pixel kernels, their lane
# helpers against C, and a bench.
hfr_add_c_test(test_march_simd opencl hfr_core opencl/test_march_simd.c)
hfr_add_c_test(test_shade_simd opencl hfr_core opencl/test_shade_simd.c)
hfr_add_c_test(test_simd_lanes opencl hfr_core opencl/test_simd_lanes.c)
# Not a test: timings (bench/simd_notes.md). Run it from the build folder with
# HFR_TEST_SOURCE=<repo>/tests tests/test_march_simd_bench pom 7
add_executable(test_march_simd_bench opencl/test_march_simd_bench.c)
target_link_libraries(test_march_simd_bench PRIVATE hfr_core)
target_include_directories(test_march_simd_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
hfr_add_c_test(test_technique_dispatch opencl hfr_core opencl/test_technique_dispatch.c)
# Not a test: a scene's stage kernel times over repeated frames in one process
# (bench/shade_notes.md). From the build folder:
# tests/shade_stage_bench ../../assets/scenes/default.json 9 'technique.name="pom"'
add_executable(shade_stage_bench opencl/shade_stage_bench.c)
target_link_libraries(shade_stage_bench PRIVATE hfr_core)
