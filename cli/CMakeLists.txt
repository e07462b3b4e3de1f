# The `pdbt` program: argument parsing and printing only. Each subcommand lives in its own
# src/cmd_*.cpp and registers itself (command.hpp). The commands are grouped into OBJECT
# libraries by the layer they need, so the compiler holds each group to its layer: the policy
# commands (check, diff, import) see logic/ and policy/ only, never bt/ or mc/.
add_library(pdbt_cli_core OBJECT src/command.cpp src/help.cpp)
target_include_directories(pdbt_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pdbt_cli_core PUBLIC CLI11::CLI11 Threads::Threads pdbt::logic)
pdbt_target_defaults(pdbt_cli_core)

add_executable(pdbt src/main.cpp)
target_link_libraries(pdbt PRIVATE pdbt_cli_core)
pdbt_target_defaults(pdbt)
# The program ends up at build/pdbt.
set_target_properties(pdbt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# pdbt_commands(NAME SOURCES ... LAYERS ...): a group of subcommands linked into `pdbt`.
function(pdbt_commands name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LAYERS" ${ARGN})
  add_library(${name} OBJECT ${ARG_SOURCES})
  target_link_libraries(${name} PUBLIC pdbt_cli_core ${ARG_LAYERS} nlohmann_json::nlohmann_json)
  pdbt_target_defaults(${name})
  target_link_libraries(pdbt PRIVATE ${name})
endfunction()

pdbt_commands(pdbt_cli_policy SOURCES src/cmd_check.cpp src/cmd_diff.cpp src/cmd_import.cpp
              LAYERS pdbt::policy)
# Every command that reads a mission file loads it through the mission layer, the one that
# knows every layer's sections (mission_file.hpp), so they all sit in the mission group.
pdbt_commands(pdbt_cli_mission SOURCES src/cmd_lint.cpp src/cmd_run.cpp src/cmd_export.cpp
              src/export_promela.cpp src/export_aiger.cpp src/cmd_verify.cpp src/cmd_sim.cpp src/sim_one_run.cpp
              src/sim_campaign.cpp src/cmd_mission.cpp src/cmd_init.cpp src/outcome_exit.cpp src/abandoned_exit.cpp
              src/interrupt.cpp src/verify_probabilistic.cpp LAYERS pdbt::mission pdbt::prob)
