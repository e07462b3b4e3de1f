# The `pdbt` program. Each subcommand lives in its own src/cmd_*.cpp and registers itself, so
# layers can add commands without touching main.cpp. Everything but main.cpp is an OBJECT
# library, so the registrations are always linked and tests can link the CLI's code too.
file(GLOB PDBT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM PDBT_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(pdbt_cli_objects OBJECT ${PDBT_CLI_SOURCES})
target_include_directories(pdbt_cli_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pdbt_cli_objects PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json
                                              Threads::Threads)
foreach(layer logic bt checker sim)
  if(TARGET pdbt_${layer})
    target_link_libraries(pdbt_cli_objects PUBLIC pdbt::${layer})
  endif()
endforeach()
pdbt_target_defaults(pdbt_cli_objects)

add_executable(pdbt ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
target_link_libraries(pdbt PRIVATE pdbt_cli_objects)
pdbt_target_defaults(pdbt)
# The program ends up at build/pdbt.
set_target_properties(pdbt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
