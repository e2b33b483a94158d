# `hfr gen`: pattern invariants and parameter resolution on the host, the generate kernels on
# the PoCL device (determinism across local work sizes, host/device agreement, written files),
# and the command itself (byte-identical reruns, errors leave no files, shipped assets current).
hfr_add_c_test(test_gen_patterns host hfr_core opencl/test_gen_patterns.c)
hfr_add_c_test(test_gen_params host hfr_core opencl/test_gen_params.c)
hfr_add_c_test(test_gen_kernel opencl hfr_core opencl/test_gen_kernel.c)
hfr_add_cli_test(gen_cli gen_cli.sh)
hfr_add_cli_test(gen_assets_current gen_assets.sh)
