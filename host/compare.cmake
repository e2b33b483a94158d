# Sources of `hfr compare` (the accuracy study's engine, docs/compare.md).
target_sources(hfr_core_base PRIVATE cmd_compare.c compare_args.c compare_plan.c compare_metrics.c
                                compare_results.c compare_images.c)
# Shipped patterns (--maps sine) are looked up here unless $HFR_ASSET_DIR says otherwise.
set_source_files_properties(compare_args.c PROPERTIES
  COMPILE_DEFINITIONS "HFR_COMPARE_ASSET_DIR=\"${PROJECT_SOURCE_DIR}/assets\"")
