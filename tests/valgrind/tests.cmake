# valgrind memcheck of a whole render (label valgrind; run by .ci/quickstart test in Release).
find_program(VALGRIND valgrind)
if(VALGRIND AND NOT HFR_SANITIZE AND NOT HFR_FUZZ)
  add_test(NAME valgrind_render
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/valgrind/run.sh $<TARGET_FILE:hfr> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/tmp/valgrind_render)
  set_tests_properties(valgrind_render PROPERTIES LABELS valgrind TIMEOUT 900
    ENVIRONMENT "HFR_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/kernel-cache")
endif()
