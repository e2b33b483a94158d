# Host tier tests of the exact intersector (kernels/shared/hfr_exact.h compiled as C) and of
# the max-mipmap builder (host/render/height_pyramid.c).
hfr_add_c_test(test_exact host hfr_core host/test_exact.c)
hfr_add_c_test(test_exact_brute host hfr_core host/test_exact_brute.c)
