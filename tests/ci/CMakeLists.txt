# The CI integration examples (examples/ci, .pre-commit-hooks.yaml) run as documented.
if(NOT EXISTS ${PROJECT_SOURCE_DIR}/cli/src/cmd_check.cpp)
  return()
endif()
add_test(NAME CiExample.WorkflowGateStepsRunLocally
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_workflow_gate.sh $<TARGET_FILE:pdbt>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(CiExample.WorkflowGateStepsRunLocally PROPERTIES TIMEOUT 120)
