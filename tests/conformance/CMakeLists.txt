# Conformance of concrete runs to the abstract model (checker/conformance.hpp): scripted runs
# of bt/ and simulated runs of sim/ checked against the model of their mission.
if(NOT TARGET pdbt_checker OR NOT TARGET pdbt_sim)
  return()
endif()
file(GLOB PDBT_CONFORMANCE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pdbt_test(conformance_tests SOURCES ${PDBT_CONFORMANCE_TEST_SOURCES}
          DEPS pdbt::checker pdbt::sim)
