# Host tier: plain C against hfr_io / shared headers, no OpenCL.
include(host/image_io.cmake)
include(host/scene.cmake)
include(host/core.cmake)
include(host/exact.cmake)
include(host/report.cmake)
include(host/bench.cmake)
hfr_add_c_test(test_progress host hfr_core host/test_progress.c)
