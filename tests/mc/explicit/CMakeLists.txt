# Model checking: the abstraction per node kind, explicit engine vs a brute-force reference on
# generated models, counterexample replay, the house search's golden counterexamples.
file(GLOB PDBT_MC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pdbt_test(mc_tests SOURCES ${PDBT_MC_TEST_SOURCES}
          ${PDBT_SOURCE_DIR}/tests/mc/symbolic/random_models.cpp DEPS pdbt::mc)
target_include_directories(mc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                            ${PDBT_SOURCE_DIR}/tests/mc/symbolic)
