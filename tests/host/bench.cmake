# hfr bench: the fit, median, sweep, scaling series and targets without a device (host tier),
# and `hfr bench --quick` as a whole command (a smoke test: JSON keys and the markdown, no
# timing asserts). Registered here so tests/cli/tests.cmake stays the CLI tier's own list.
hfr_add_c_test(test_bench host hfr_core host/test_bench.c)
hfr_add_cli_test(cli_bench cli_bench.sh)
# The bench's Embree peer for exact: a flat field's closed-form depths and exact's hits; without
# Embree in the build, the bench's "not available" line.
hfr_add_c_test(test_bench_embree host hfr_core host/test_bench_embree.c)
