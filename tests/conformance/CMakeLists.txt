# Conformance of concrete runs to the abstract model (checker/conformance.hpp): scripted runs
# of bt/ and simulated runs of sim/ checked against the model of their mission.
if(NOT TARGET pdbt_checker OR NOT TARGET pdbt_sim)
  return()
endif()
pdbt_test(conformance_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/conformance_test.cpp
          DEPS pdbt::checker pdbt::sim)
# The CLI's glue (cli/src/sim_replay.hpp, sim_conformance.hpp), linked from the CLI's objects.
if(TARGET pdbt_cli_objects)
  pdbt_test(conformance_cli_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli_glue_test.cpp
            DEPS pdbt_cli_objects)
endif()
