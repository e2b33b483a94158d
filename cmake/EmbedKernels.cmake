# Embeds every kernel file and shared header into a generated C file at build time.
# The host assembles programs from this table (or from HFR_KERNEL_DIR on disk),
# inlining #include "..." lines and writing #line markers so build logs name real files.
file(GLOB_RECURSE HFR_KERNEL_FILES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/kernels/*.cl ${PROJECT_SOURCE_DIR}/kernels/*.h)
list(SORT HFR_KERNEL_FILES)
set(HFR_KERNEL_SOURCES_C ${PROJECT_BINARY_DIR}/generated/kernel_sources.c)
add_custom_command(
  OUTPUT ${HFR_KERNEL_SOURCES_C}
  COMMAND ${CMAKE_COMMAND} -DOUT=${HFR_KERNEL_SOURCES_C}
          -DROOT=${PROJECT_SOURCE_DIR}/kernels "-DFILES=${HFR_KERNEL_FILES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_kernels_script.cmake
  DEPENDS ${HFR_KERNEL_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_kernels_script.cmake
  COMMENT "Embedding OpenCL kernel sources"
  VERBATIM)
