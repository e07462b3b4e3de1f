# The Promela export: SPIN's verdicts on the exported model equal the explicit engine's on
# generated missions (skipped without spin or gcc); export errors and the house search model.
file(GLOB PDBT_PROMELA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pdbt_test(promela_tests SOURCES ${PDBT_PROMELA_TEST_SOURCES}
          ${PDBT_SOURCE_DIR}/tests/mc/symbolic/random_models.cpp DEPS pdbt::mc)
target_include_directories(promela_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${PDBT_SOURCE_DIR}/tests/mc/symbolic
                                                 ${PDBT_SOURCE_DIR}/tests/mc/explicit)
