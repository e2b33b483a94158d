# Tessellation: the dicing and stitching on the host, the rasterizer against a host reference,
# the whole path against the exact reference, and the command line (docs/tessellation.md).
hfr_add_c_test(test_tess_mesh host hfr_core host/test_tess_mesh.c)
hfr_add_c_test(test_raster opencl hfr_core opencl/test_raster.c)
hfr_add_c_test(test_tess_render opencl hfr_core opencl/test_tess_render.c)
hfr_add_cli_test(cli_tess cli_tess.sh)
hfr_add_cli_test(cli_tess_scenes cli_tess_scenes.sh)
