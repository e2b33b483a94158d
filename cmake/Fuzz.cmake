# -DHFR_FUZZ=ON (the `fuzz` preset): instruments every target for libFuzzer with clang
# (-fsanitize=fuzzer-no-link plus ASan and UBSan), so hfr_io and hfr_core report coverage
# and errors to the harnesses that tests/fuzz/tests.cmake links with -fsanitize=fuzzer.
# Included from the top-level CMakeLists.txt before any target exists. docs/hardening.md.
if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HFR_FUZZ needs clang and clang++ (libFuzzer): configure with the fuzz "
                      "preset or -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
endif()
if(HFR_SANITIZE)
  message(FATAL_ERROR "HFR_FUZZ brings its own sanitizers: leave HFR_SANITIZE off")
endif()
# -fno-sanitize-recover: a UBSan finding must stop the fuzzer like a crash does.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                    -fno-sanitize-recover=undefined -g)
add_link_options(-fsanitize=address,undefined)
add_compile_definitions(HFR_IMAGE_MAX_TEXELS=4194304LL) # textures of at most 2048² texels, so an input declaring a huge image is refused, not allocated
