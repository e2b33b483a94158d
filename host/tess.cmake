# Sources of the tessellation technique: planning, the tessellate / raster / resolve stages,
# and the frame orchestration (docs/tessellation.md).
target_sources(hfr_core_base PRIVATE tess_plan.c tess_kernels.c tess_render.c stage_tessellate.c
                                stage_raster.c stage_resolve.c)
