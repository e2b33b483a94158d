# OpenCL tier: kernels on the PoCL CPU device through the fixture in cl_fixture.h.
hfr_add_c_test(test_struct_layout opencl hfr_core opencl/test_struct_layout.c)
hfr_add_c_test(test_cl_runtime opencl hfr_core opencl/test_cl_runtime.c)
hfr_add_c_test(test_program_cache opencl hfr_core opencl/test_program_cache.c)
hfr_add_c_test(test_primary_kernel opencl hfr_core opencl/test_primary_kernel.c)
hfr_add_c_test(test_shade_kernel opencl hfr_core opencl/test_shade_kernel.c)
hfr_add_c_test(test_render_exr opencl hfr_core opencl/test_render_exr.c)
hfr_add_c_test(test_texture_cache opencl hfr_core opencl/test_texture_cache.c)
include(opencl/gen.cmake)
include(opencl/exact.cmake)
hfr_add_c_test(test_march_parity opencl hfr_core opencl/test_march_parity.c)
hfr_add_c_test(test_flat_offset opencl hfr_core opencl/test_flat_offset.c)
hfr_add_c_test(test_silhouette opencl hfr_core opencl/test_silhouette.c)
include(opencl/compare.cmake)
include(opencl/tess.cmake)
include(opencl/simd.cmake)
# The bench's naive pom baseline (kernels/baseline/pom_naive.cl): a flat field's known answer,
# and hfr's pom hits pixel for pixel.
hfr_add_c_test(test_pom_naive opencl hfr_core opencl/test_pom_naive.c)
