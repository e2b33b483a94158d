# OpenCL tier: the exact intersector on the device agrees with the host (compiler parity).
hfr_add_c_test(test_exact_kernel opencl hfr_core opencl/test_exact_kernel.c)
