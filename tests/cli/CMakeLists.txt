# Golden tests of the `pdbt` program: run it from the source directory, compare its stdout (or
# stderr) with a file under golden/ and its exit code with the expected one. To refresh a golden
# file after an intended change: PDBT_UPDATE_GOLDEN=1 ctest -R cli.NAME
#
#   pdbt_golden(NAME EXIT code OUTPUT golden/file [STDERR] ARGS arg...)
function(pdbt_golden name)
  cmake_parse_arguments(ARG "STDERR" "EXIT;OUTPUT" "ARGS" ${ARGN})
  string(REPLACE ";" "|" args "${ARG_ARGS}")
  set(stream stdout)
  if(ARG_STDERR)
    set(stream stderr)
  endif()
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DPDBT=$<TARGET_FILE:pdbt> "-DARGS=${args}" -DEXIT=${ARG_EXIT}
                   -DSTREAM=${stream} -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/${ARG_OUTPUT}
                   -DSOURCE_DIR=${PDBT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake
           WORKING_DIRECTORY ${PDBT_SOURCE_DIR})
endfunction()

# pdbt check
pdbt_golden(check.conflict.text EXIT 1 OUTPUT golden/check_conflict.txt ARGS check examples/policies/conflict.policy)
pdbt_golden(check.conflict.json EXIT 1 OUTPUT golden/check_conflict.json ARGS check examples/policies/conflict.policy --format json)
pdbt_golden(check.exclusive.text EXIT 1 OUTPUT golden/check_exclusive.txt ARGS check examples/policies/exclusive.policy)
pdbt_golden(check.consistent.text EXIT 0 OUTPUT golden/check_consistent.txt ARGS check examples/policies/consistent.policy)
pdbt_golden(check.consistent.json EXIT 0 OUTPUT golden/check_consistent.json ARGS check examples/policies/consistent.policy --format json)
pdbt_golden(check.findings.text EXIT 0 OUTPUT golden/check_findings.txt ARGS check examples/policies/findings.policy)
pdbt_golden(check.findings.sarif EXIT 0 OUTPUT golden/check_findings.sarif ARGS check examples/policies/findings.policy --format sarif)
pdbt_golden(check.house_search.text EXIT 0 OUTPUT golden/check_house_search.txt ARGS check specs/house_search/policies.policy)
pdbt_golden(check.house_search.json EXIT 0 OUTPUT golden/check_house_search.json ARGS check specs/house_search/policies.policy --format json)
pdbt_golden(check.numeric.text EXIT 1 OUTPUT golden/check_numeric.txt ARGS check examples/policies/numeric.policy)
pdbt_golden(check.numeric.json EXIT 1 OUTPUT golden/check_numeric.json ARGS check examples/policies/numeric.policy --format json)
pdbt_golden(diff.numeric.text EXIT 1 OUTPUT golden/diff_numeric.txt ARGS diff examples/policies/numeric.policy examples/policies/numeric_revised.policy)
pdbt_golden(diff.numeric.json EXIT 1 OUTPUT golden/diff_numeric.json ARGS diff examples/policies/numeric.policy examples/policies/numeric_revised.policy --format json)
pdbt_golden(check.unit_mismatch EXIT 2 STDERR OUTPUT golden/check_unit_mismatch.txt ARGS check examples/policies/unit_mismatch.policy)
pdbt_golden(check.unknown_name EXIT 2 STDERR OUTPUT golden/check_unknown_name.txt ARGS check examples/policies/unknown_name.policy)
pdbt_golden(check.missing_file EXIT 2 STDERR OUTPUT golden/check_missing_file.txt ARGS check examples/policies/no_such.policy)
pdbt_golden(check.bad_format EXIT 2 STDERR OUTPUT golden/check_bad_format.txt ARGS check examples/policies/conflict.policy --format yaml)
pdbt_golden(check.drl_needs_ontology EXIT 2 STDERR OUTPUT golden/check_drl_needs_ontology.txt ARGS check specs/house_search/rules.drl)

# Every example command line in docs/cli.md exits as the doc says.
add_test(NAME cli.DocExamplesExitAsDocumented
         COMMAND ${CMAKE_COMMAND} -DPDBT=$<TARGET_FILE:pdbt> -DDOC=${PDBT_SOURCE_DIR}/docs/cli.md
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/doc_examples -DTIMEOUT_SCALE=${PDBT_TEST_TIMEOUT_SCALE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_examples.cmake
         WORKING_DIRECTORY ${PDBT_SOURCE_DIR})

# Confinement of named files, no shell, safe output file names (generated inputs, no golden).
add_test(NAME cli.ConfinementAndNoInjection
         COMMAND ${CMAKE_COMMAND} -DPDBT=$<TARGET_FILE:pdbt> -DSRC=${PDBT_SOURCE_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/confinement
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_confinement.cmake)

# check, diff and lint SARIF through Microsoft's validator (skipped, saying so, without it).
add_test(NAME cli.SarifPassesTheMultitoolValidator
         COMMAND ${CMAKE_COMMAND} -DPDBT=$<TARGET_FILE:pdbt> -DSRC=${PDBT_SOURCE_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/sarif
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_sarif_validation.cmake)
set_tests_properties(cli.SarifPassesTheMultitoolValidator PROPERTIES SKIP_REGULAR_EXPRESSION
                                                                     "SKIPPED:")

# pdbt init: golden scaffolds of three corpus trees (when the corpus is there), the refusal to
# replace a file, and the scaffold of every corpus tree that loads verifying without an input
# error (small limits: only "no input error" is asserted).
pdbt_golden(init.refuses_to_replace EXIT 2 STDERR OUTPUT golden/init_refuses_to_replace.txt ARGS init specs/house_search/tree.xml --out specs/house_search/mission.json)

# pdbt verify: probabilistic properties are named on stderr, not silently skipped
pdbt_golden(verify.probabilistic_note EXIT 1 STDERR OUTPUT golden/verify_probabilistic_note.txt ARGS verify examples/probabilistic/mission.json)
# pdbt verify --probabilistic: a violated threshold prints its most likely counterexample
pdbt_golden(verify.probabilistic_counterexample EXIT 1 OUTPUT golden/verify_probabilistic_counterexample.txt ARGS verify examples/probabilistic/mission.json --probabilistic)
if(EXISTS ${PDBT_CORPUS_DIR})
  pdbt_golden(init.nav2_recovery EXIT 0 OUTPUT golden/init_nav2_recovery.json ARGS init ../shared/corpus/nav2/navigate_to_pose_w_replanning_and_recovery.xml --models ../shared/corpus/nav2/nav2_tree_nodes.xml --policies tests/cli/init/nav2_recovery.policy)
  pdbt_golden(init.groot_crossdoor EXIT 0 OUTPUT golden/init_groot_crossdoor.json ARGS init ../shared/corpus/groot/crossdoor_with_subtree.xml --policies tests/cli/init/door.policy)
  pdbt_golden(init.turtlebot3_queue EXIT 0 OUTPUT golden/init_turtlebot3_queue.json ARGS init ../shared/corpus/turtlebot3_behavior_demos/nav_tree_queue.xml)
  # A file with two trees: refused without --main-tree (the error lists them), scaffolded with it.
  pdbt_golden(init.needs_main_tree EXIT 2 STDERR OUTPUT golden/init_needs_main_tree.txt ARGS init ../shared/corpus/btcpp/test_files/log_test.xml)
  pdbt_golden(init.main_tree EXIT 0 OUTPUT golden/init_main_tree.json ARGS init ../shared/corpus/btcpp/test_files/log_test.xml --main-tree Main)
  pdbt_golden(init.unknown_main_tree EXIT 2 STDERR OUTPUT golden/init_unknown_main_tree.txt ARGS init ../shared/corpus/btcpp/test_files/log_test.xml --main-tree Mian)
endif()
add_test(NAME cli.InitScaffoldsOfCorpusTreesVerify
         COMMAND ${CMAKE_COMMAND} -DPDBT=$<TARGET_FILE:pdbt> -DCORPUS=${PDBT_CORPUS_DIR}
                 -DPOLICIES=${CMAKE_CURRENT_SOURCE_DIR}/init/nav2_recovery.policy
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/init_corpus
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_init_corpus.cmake)
set_tests_properties(cli.InitScaffoldsOfCorpusTreesVerify PROPERTIES SKIP_REGULAR_EXPRESSION
                                                                     "SKIPPED:")
