# Runs `pdbt mission` on a copy of the house search whose only probabilistic property has a
# threshold below its probability (0.77 > 0.5): the probabilistic step is violated, the property
# is named in the verdict line, and the exit code is 1. With `--samples`: the house search's
# Monte Carlo runs draw from the conditioned distribution (only 3.4e-7 of independent draws
# satisfy its ontology, docs/verification.md), and the step reports their estimate beside the
# exact answer. Called by ctest with -DPDBT=<pdbt> -DSOURCE_DIR=<repository>
# -DOUT=<folder>.
file(MAKE_DIRECTORY ${OUT})
foreach(file policies.policy tree.xml world.json)
  file(COPY ${SOURCE_DIR}/specs/house_search/${file} DESTINATION ${OUT})
endforeach()
file(READ ${SOURCE_DIR}/specs/house_search/mission.json mission)
string(JSON count LENGTH "${mission}" properties)
math(EXPR last "${count} - 1")
set(kept "[]")
set(n 0)
foreach(i RANGE ${last})
  string(JSON property GET "${mission}" properties ${i})
  string(JSON of ERROR_VARIABLE not_violation GET "${property}" probability_of)
  string(JSON ticks ERROR_VARIABLE not_ticks GET "${property}" expected_ticks)
  string(JSON reach ERROR_VARIABLE not_reach GET "${property}" probability)
  if(NOT not_violation)
    string(JSON property SET "${property}" at_most 0.5)
  elseif(NOT not_ticks OR NOT not_reach)
    continue()  # only the thresholded property: a smaller model
  endif()
  string(JSON kept SET "${kept}" ${n} "${property}")
  math(EXPR n "${n} + 1")
endforeach()
string(JSON mission SET "${mission}" properties "${kept}")
file(WRITE ${OUT}/mission.json "${mission}")

execute_process(COMMAND ${PDBT} mission ${OUT}/mission.json --runs 1 --samples 2 --out ${OUT}/report
                RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT exit_code EQUAL 1)
  message(FATAL_ERROR "exit ${exit_code}, expected 1\n${out}\n${err}")
endif()
if(NOT out MATCHES "probabilistic checking violated")
  message(FATAL_ERROR "the probabilistic step is not violated:\n${out}")
endif()
if(NOT out MATCHES "violated \\(above 0.5\\)")
  message(FATAL_ERROR "the summary does not give the threshold:\n${out}")
endif()
if(NOT out MATCHES "verdict: violated \\(exit 1\\): [^\n]*probabilistic checking violated[^\n]*move-duty-undone")
  message(FATAL_ERROR "the verdict line does not name the probabilistic property:\n${out}")
endif()
file(READ ${OUT}/report/report.json report)
string(JSON runs ERROR_VARIABLE no_estimate GET "${report}" probabilistic properties 0 monte_carlo runs)
if(no_estimate OR NOT runs EQUAL 2)
  message(FATAL_ERROR "the property has no Monte Carlo estimate of 2 runs: ${no_estimate}")
endif()
