# Every configure preset in CMakePresets.json configures without an error or a CMake warning,
# each into a scratch binary directory (-B overrides the preset's binaryDir), so a preset the
# tests do not build (bench, asan) cannot rot unnoticed.
file(READ ${SOURCE_DIR}/CMakePresets.json presets)
string(JSON count LENGTH "${presets}" configurePresets)
if(count EQUAL 0)
  message(FATAL_ERROR "CMakePresets.json has no configure presets")
endif()
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${presets}" configurePresets ${i} name)
  file(REMOVE_RECURSE ${OUT}/${name})
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} --preset ${name} -B ${OUT}/${name}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "preset '${name}' does not configure (exit ${rc}):\n${out}\n${err}")
  endif()
  if(err MATCHES "CMake Warning" OR out MATCHES "CMake Warning")
    message(FATAL_ERROR "preset '${name}' configures with a warning:\n${err}")
  endif()
  file(REMOVE_RECURSE ${OUT}/${name})
  message(STATUS "preset '${name}' configures")
endforeach()
