# The SARIF of `check`, `diff` and `lint`, with inputs named by relative and by absolute paths, is
# accepted by Microsoft's validator (`sarif-multitool validate`: no error, no warning). Skipped,
# saying so, when the validator is not installed (`npm install -g @microsoft/sarif-multitool`, or
# PDBT_SARIF_MULTITOOL=/path/to/sarif-multitool).
if(DEFINED ENV{PDBT_SARIF_MULTITOOL})
  set(validator "$ENV{PDBT_SARIF_MULTITOOL}")
else()
  find_program(validator sarif-multitool)
endif()
if(NOT validator OR NOT EXISTS "${validator}")
  message("SKIPPED: sarif-multitool is not installed; SARIF not validated")
  return()
endif()
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

set(policies examples/policies)
set(house specs/house_search)
set(cases
    "check_rel|check|${policies}/findings.policy|--format|sarif"
    "check_abs|check|${SRC}/${policies}/conflict.policy|--format|sarif"
    "diff_rel|diff|${policies}/conflict.policy|${policies}/consistent.policy|--format|sarif"
    "diff_abs|diff|${SRC}/${policies}/conflict.policy|${SRC}/${policies}/findings.policy|--format|sarif"
    "lint_rel|lint|${house}/tree.xml|--mission|${house}/mission.json|--format|sarif"
    "lint_abs|lint|${SRC}/${house}/tree.xml|--mission|${SRC}/${house}/mission.json|--format|sarif")
foreach(case ${cases})
  string(REPLACE "|" ";" args "${case}")
  list(POP_FRONT args name)
  execute_process(COMMAND ${PDBT} ${args} WORKING_DIRECTORY ${SRC} OUTPUT_FILE ${OUT}/${name}.sarif
                  RESULT_VARIABLE rc)
  if(rc GREATER 1)
    message(FATAL_ERROR "${name}: pdbt exited ${rc}")
  endif()
  file(READ ${OUT}/${name}.sarif sarif)
  if(NOT sarif MATCHES "\"results\": \\[\n")
    message(FATAL_ERROR "${name}: no result to validate in\n${sarif}")
  endif()
  execute_process(COMMAND ${validator} validate ${OUT}/${name}.sarif OUTPUT_VARIABLE report
                  ERROR_VARIABLE report RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR report MATCHES "(error|warning) SARIF[0-9]+" OR NOT report MATCHES
                                                                          "completed successfully")
    message(FATAL_ERROR "${name}: the validator rejects pdbt's SARIF:\n${report}")
  endif()
endforeach()
