# Fuzz harnesses (docs/hardening.md). With -DHFR_FUZZ=ON (the `fuzz` preset, clang): libFuzzer
# binaries fuzz_scene and fuzz_texture. In every other build: plain runners that replay each
# committed corpus file and regression input once, as host tests.
set(_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
set(_fuzz_libs_scene hfr_io)
set(_fuzz_libs_texture hfr_core) # the pyramid builder lives in hfr_core; it brings hfr_io

foreach(h scene texture)
  if(HFR_FUZZ)
    add_executable(fuzz_${h} ${_fuzz_dir}/fuzz_${h}.c ${_fuzz_dir}/fuzz_util.c)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    set(_runner fuzz_${h})
  else()
    add_executable(fuzz_${h}_replay ${_fuzz_dir}/fuzz_${h}.c ${_fuzz_dir}/fuzz_util.c
                                    ${_fuzz_dir}/replay_main.c)
    set(_runner fuzz_${h}_replay)
  endif()
  target_link_libraries(${_runner} PRIVATE ${_fuzz_libs_${h}})
  target_include_directories(${_runner} PRIVATE ${_fuzz_dir})
  if(NOT HFR_FUZZ)
    add_test(NAME fuzz_${h}_replay
             COMMAND ${_runner} ${_fuzz_dir}/corpus/${h} ${_fuzz_dir}/regressions/${h})
    set_tests_properties(fuzz_${h}_replay PROPERTIES LABELS host
      ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}/tmp")
  endif()
endforeach()
