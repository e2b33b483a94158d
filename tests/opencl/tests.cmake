# OpenCL tier: kernels on the PoCL CPU device through the fixture in cl_fixture.h.
hfr_add_c_test(test_struct_layout opencl hfr_core opencl/test_struct_layout.c)
hfr_add_c_test(test_cl_runtime opencl hfr_core opencl/test_cl_runtime.c)
hfr_add_c_test(test_program_cache opencl hfr_core opencl/test_program_cache.c)
hfr_add_c_test(test_primary_kernel opencl hfr_core opencl/test_primary_kernel.c)
hfr_add_c_test(test_shade_kernel opencl hfr_core opencl/test_shade_kernel.c)
hfr_add_c_test(test_render_exr opencl hfr_core opencl/test_render_exr.c)
include(opencl/gen.cmake OPTIONAL)
include(opencl/exact.cmake OPTIONAL)
