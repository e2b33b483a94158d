# hfr compare: host-tier tests (metrics maths, plan, results files), the metrics kernel and
# the reference's self-consistency on the device, and whole-command CLI tests (tessellation
# included: cli_compare_tess).
hfr_add_c_test(test_compare_metrics host hfr_core host/test_compare_metrics.c)
hfr_add_c_test(test_compare_plan host hfr_core host/test_compare_plan.c)
hfr_add_c_test(test_compare_results host hfr_core host/test_compare_results.c)
hfr_add_c_test(test_compare_images host hfr_core host/test_compare_images.c)
hfr_add_c_test(test_compare_lock host hfr_core host/test_compare_lock.c)
hfr_add_c_test(test_path_relative host hfr_core host/test_path_relative.c)
hfr_add_c_test(test_compare_kernel opencl hfr_core opencl/test_compare_kernel.c)
hfr_add_cli_test(cli_compare cli_compare.sh)
hfr_add_cli_test(cli_compare_resume cli_compare_resume.sh)
hfr_add_cli_test(cli_compare_tess cli_compare_tess.sh)
hfr_add_cli_test(cli_compare_folder cli_compare_folder.sh)
