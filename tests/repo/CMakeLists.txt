# Tests of the repository itself.

# Every public header compiles on its own: one generated translation unit per header.
set(header_sources "")
foreach(folder logic bt checker/policy checker/mc checker/prob sim mission)
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${folder}/include/*.hpp)
  foreach(header ${headers})
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/${folder}/include ${header})
    string(REPLACE "/" "_" stem ${rel})
    set(tu ${CMAKE_CURRENT_BINARY_DIR}/standalone/${stem}.cpp)
    file(CONFIGURE OUTPUT ${tu} CONTENT "#include \"${rel}\"\n#include \"${rel}\"  // and guarded\n")
    list(APPEND header_sources ${tu})
  endforeach()
endforeach()
if(header_sources)
  add_library(pdbt_standalone_headers OBJECT ${header_sources})
  target_link_libraries(pdbt_standalone_headers PRIVATE pdbt::policy pdbt::mc pdbt::prob pdbt::mission)
  pdbt_target_defaults(pdbt_standalone_headers)
  # Only whether each header compiles matters: no optimisation, no debug info.
  target_compile_options(pdbt_standalone_headers PRIVATE -O0 -g0)
endif()

# The README's folder map names every top-level folder, and only folders that exist.
add_test(NAME Repo.ReadmeFolderMapMatchesTree
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_folders.cmake)

# The README's main command, then the test command's repository checks, in that order.
add_test(NAME Repo.ReadmeCommandsPassInOrder
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPDBT=$<TARGET_FILE:pdbt>
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/readme_copy
                 -DSCRIPTS=${CMAKE_CURRENT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.cmake)

# Every configure preset still configures (the Release/bench one included).
add_test(NAME Repo.EveryPresetConfigures
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/preset_configure -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/presets_configure.cmake)
