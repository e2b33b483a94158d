# Sources of `hfr gen` (procedural assets).
target_sources(hfr_core_base PRIVATE cmd_gen.c gen_patterns.c gen_device.c gen_output.c)

# Regenerates the committed assets (textures and docs/gallery) from `hfr gen`/`hfr render`.
add_custom_target(hfr_assets
  COMMAND bash ${PROJECT_SOURCE_DIR}/assets/tools/regenerate_assets.sh $<TARGET_FILE:hfr>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DEPENDS hfr
  COMMENT "Regenerating assets/textures from hfr gen"
  VERBATIM)
