# Tests of pdbt::sim; one file per feature.
file(GLOB PDBT_SIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pdbt_test(sim_tests SOURCES ${PDBT_SIM_TEST_SOURCES} DEPS pdbt::sim)
