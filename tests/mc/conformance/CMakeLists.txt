# Conformance of concrete runs to the abstract model (pdbt/mc/conformance.hpp): scripted runs
# of bt/ and simulated runs of sim/ checked against the model of their mission.
pdbt_test(conformance_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/conformance_test.cpp
          DEPS pdbt::mc pdbt::sim)
