configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/version.h @ONLY)
include(${PROJECT_SOURCE_DIR}/cmake/EmbedKernels.cmake)

# hfr_base: plain C with no OpenCL and no OpenImageIO (errors, files, EXR, scenes, memory).
add_library(hfr_base STATIC
  error.c
  clock.c
  file_util.c
  exr_io.c
  proc_memory.c
  scene.c
  scene_override.c
  scene_checks.c
  scene_fields.c
  scene_messages.c
  scene_describe.c
)
target_include_directories(hfr_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/kernels
                           ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(hfr_base PUBLIC PkgConfig::OPENEXR PkgConfig::CJSON PkgConfig::XXHASH ${MATH_LIBRARY})

# image_io.h's OpenImageIO half, in process (hfr, the tests and the fuzzers alike): the one
# C++ file, kept out of hfr_base so that the plain-C tiers build without OpenImageIO.
add_library(hfr_image_oiio STATIC image_io_oiio.cpp image_png.c)
target_link_libraries(hfr_image_oiio PUBLIC hfr_base PkgConfig::OIIO)

# hfr_io: hfr_base with images in process; the host test tier links it.
add_library(hfr_io INTERFACE)
target_link_libraries(hfr_io INTERFACE hfr_base hfr_image_oiio)

add_library(hfr_core_base STATIC
  cl_errors.c
  cl_runtime.c
  cl_build.c
  cl_launch.c
  render_params.c
  program_cache.c
  derived_map_cache.c
  derived_maps.c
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
  cli_args.c
  cmd_render.c
  cmd_devices.c
  cmd_grid.c
  native_render.c
  cpu_affinity.c
)
target_include_directories(hfr_core_base PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/kernels
  ${PROJECT_BINARY_DIR}/generated)
target_compile_definitions(hfr_core_base PUBLIC CL_TARGET_OPENCL_VERSION=120)
target_link_libraries(hfr_core_base PUBLIC hfr_base OpenCL::OpenCL OpenMP::OpenMP_C)
# hfr_core: the whole library, images included; hfr and the tests link it.
add_library(hfr_core INTERFACE)
target_link_libraries(hfr_core INTERFACE hfr_core_base hfr_image_oiio)

include(gen.cmake)
include(bench.cmake OPTIONAL)
include(tess.cmake OPTIONAL)
include(compare.cmake OPTIONAL)
include(report.cmake OPTIONAL)
include(exact.cmake OPTIONAL)

add_executable(hfr main.c)
target_link_libraries(hfr PRIVATE hfr_core)
