# Whole-command tests: bash scripts run as `bash tests/cli/<script> <hfr> <source root> <scratch>`
# (see hfr_add_cli_test in tests/CMakeLists.txt); tests/cli/lib.sh holds their shared helpers.
hfr_add_cli_test(cli_bad_scenes cli_bad_scenes.sh)
hfr_add_cli_test(cli_outputs cli_outputs.sh)
hfr_add_cli_test(cli_devices cli_devices.sh)
hfr_add_cli_test(cli_kernel_dir cli_kernel_dir.sh)
hfr_add_cli_test(cli_render_default cli_render_default.sh)
hfr_add_cli_test(cli_determinism cli_determinism.sh)
hfr_add_cli_test(cli_grid cli_grid.sh)
hfr_add_cli_test(cli_native cli_native.sh)
hfr_add_cli_test(cli_faults cli_faults.sh)
hfr_add_cli_test(cli_bad_textures cli_bad_textures.sh)
hfr_add_cli_test(cli_derived_maps cli_derived_maps.sh)
hfr_add_cli_test(cli_budget cli_budget.sh)
