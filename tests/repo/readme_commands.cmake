# The README's two Quick start commands, their pdbt steps run in order on a copy of the checkout:
# the main command (`build/pdbt mission ...`, exit 1 on the bundled mission, its last line saying
# why), then the repository checks of the test command (Repo.ReadmeFolderMapMatchesTree) on the
# tree the main command left behind. The build itself is this build (PDBT).
file(READ ${SOURCE_DIR}/README.md readme)
string(REGEX MATCHALL "\n(bash scripts/setup.sh[^\n]*)" commands "${readme}")
list(LENGTH commands count)
if(NOT count EQUAL 2)
  message(FATAL_ERROR "README.md has ${count} setup commands in its Quick start, expected 2")
endif()
list(GET commands 0 main_command)
list(GET commands 1 test_command)
if(NOT test_command MATCHES "--tests" OR main_command MATCHES "--tests")
  message(FATAL_ERROR "README.md: the main command must come first, then the test command")
endif()
string(REGEX MATCH "build/pdbt [^&\n]*" pdbt_step "${main_command}")
if(NOT pdbt_step)
  message(FATAL_ERROR "README.md's main command runs no build/pdbt step:${main_command}")
endif()

# A copy of the checkout (its tracked top-level entries; no build folders) with this build's pdbt.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/build)
file(GLOB entries RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/*)
foreach(entry ${entries})
  if(NOT entry MATCHES "^(build.*|out|\\..*)$")
    file(COPY ${SOURCE_DIR}/${entry} DESTINATION ${OUT})
  endif()
endforeach()
file(COPY ${SOURCE_DIR}/.gitignore DESTINATION ${OUT})
file(CREATE_LINK ${PDBT} ${OUT}/build/pdbt SYMBOLIC)

separate_arguments(step UNIX_COMMAND "${pdbt_step}")
execute_process(COMMAND ${step} WORKING_DIRECTORY ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "'${pdbt_step}' exited ${rc}, expected 1 (the bundled finding)\n${out}${err}")
endif()
if(NOT out MATCHES "verdict: violated \\(exit 1\\)[^\n]*\n$")
  message(FATAL_ERROR "the main command's last line does not say why it exits 1:\n${out}")
endif()
if(NOT EXISTS ${OUT}/out/house_search/report.html)
  message(FATAL_ERROR "the main command wrote no report into the copy")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${OUT} -P ${SCRIPTS}/readme_folders.cmake
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "after the main command, the repository check fails:\n${out}${err}")
endif()
file(REMOVE_RECURSE ${OUT})
