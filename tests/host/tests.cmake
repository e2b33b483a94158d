# Host tier: plain C against hfr_io / shared headers, no OpenCL.
include(host/image_io.cmake OPTIONAL)
include(host/scene.cmake OPTIONAL)
include(host/core.cmake OPTIONAL)
include(host/exact.cmake OPTIONAL)
include(host/report.cmake OPTIONAL)
include(host/bench.cmake OPTIONAL)
