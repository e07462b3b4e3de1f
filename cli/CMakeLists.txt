# The `pdbt` program. Each subcommand lives in its own src/cmd_*.cpp and registers itself, so
# layers can add commands without touching main.cpp.
file(GLOB PDBT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(pdbt ${PDBT_CLI_SOURCES})
target_include_directories(pdbt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pdbt PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
foreach(layer logic bt checker sim)
  if(TARGET pdbt_${layer})
    target_link_libraries(pdbt PRIVATE pdbt::${layer})
  endif()
endforeach()
pdbt_target_defaults(pdbt)
# The program ends up at build/pdbt.
set_target_properties(pdbt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
