# Test tiers: label "host" (plain C, no OpenCL), "opencl" (PoCL CPU device via the shared
# fixture in tests/opencl/cl_fixture.h), "cli" (whole commands through tests/cli/*.sh).
function(hfr_add_c_test name label lib)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${lib})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label}
    ENVIRONMENT "HFR_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/kernel-cache;HFR_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data;HFR_TEST_SOURCE=${CMAKE_CURRENT_SOURCE_DIR};HFR_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp")
endfunction()

function(hfr_add_cli_test name script)
  add_test(NAME ${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script} $<TARGET_FILE:hfr>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/${name})
  set_tests_properties(${name} PROPERTIES LABELS cli
    ENVIRONMENT "HFR_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/kernel-cache")
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

# The rooms of host/ include each other one way only, by room, and CMake lists every source
# (docs/architecture.md).
add_test(NAME room_deps COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/room_deps.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(room_deps PROPERTIES LABELS host)
include(host/tests.cmake)
include(opencl/tests.cmake)
include(cli/tests.cmake)
# Kernels under Oclgrind (label oclgrind) and the fuzz harnesses (docs/hardening.md).
include(oclgrind/tests.cmake)
# The corpus and regression replays run in every build; HFR_FUZZ=ON builds libFuzzer binaries.
option(HFR_FUZZ_TESTS "Build the fuzz harnesses (replay runners, or libFuzzer with HFR_FUZZ)" ON)
if(HFR_FUZZ_TESTS OR HFR_FUZZ)
  include(fuzz/tests.cmake)
endif()
include(valgrind/tests.cmake)
