configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/version.h @ONLY)
include(${PROJECT_SOURCE_DIR}/cmake/EmbedKernels.cmake)

# hfr_io: plain C/C++ with no OpenCL (errors, files, images, scenes): the host test tier links it.
add_library(hfr_io STATIC
  error.c
  clock.c
  file_util.c
  image_io_oiio.cpp
  exr_io.c
  scene.c
  scene_override.c
  scene_checks.c
  scene_fields.c
  scene_messages.c
  scene_describe.c
)
target_include_directories(hfr_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/kernels
                           ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(hfr_io PUBLIC PkgConfig::OIIO PkgConfig::OPENEXR PkgConfig::CJSON ${MATH_LIBRARY})

add_library(hfr_core STATIC
  cl_errors.c
  cl_runtime.c
  cl_build.c
  cl_launch.c
  render_params.c
  program_cache.c
  kernel_assembly.c
  ${HFR_KERNEL_SOURCES_C}
  render.c
  render_output.c
  stage_primary.c
  stage_march.c
  frame_pool.c
  kernel_variant.c
  stage_shade.c
  texture_cache.c
  textures.c
  progress.c
  proc_memory.c
  cli_args.c
  cmd_render.c
  cmd_devices.c
  cmd_grid.c
  native_render.c
)
target_include_directories(hfr_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/kernels
  ${PROJECT_BINARY_DIR}/generated)
target_compile_definitions(hfr_core PUBLIC CL_TARGET_OPENCL_VERSION=120)
target_link_libraries(hfr_core PUBLIC hfr_io OpenCL::OpenCL OpenMP::OpenMP_C)

include(gen.cmake)
include(bench.cmake OPTIONAL)
include(tess.cmake OPTIONAL)
include(compare.cmake OPTIONAL)
include(report.cmake OPTIONAL)
include(exact.cmake OPTIONAL)

add_executable(hfr main.c)
target_link_libraries(hfr PRIVATE hfr_core)
