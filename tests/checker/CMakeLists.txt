# Checker tests (unit, differential against brute force, reports) in one binary; the diff
# engineer's diff*_test.cpp files join it through the glob. random_sets / brute_force are shared
# helpers for solver-vs-enumeration tests.
file(GLOB PDBT_CHECKER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pdbt_test(pdbt_checker_tests SOURCES ${PDBT_CHECKER_TESTS} DEPS pdbt::checker nlohmann_json::nlohmann_json)
target_include_directories(pdbt_checker_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
