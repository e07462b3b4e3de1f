# Policy checker tests (unit, differential against brute force, diff, reports) in one binary.
# random_sets / brute_force are shared helpers for solver-vs-enumeration tests; the numeric
# differential test asks Z3 directly (pdbt_z3) as its second, independent encoding.
file(GLOB PDBT_POLICY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pdbt_test(pdbt_policy_tests SOURCES ${PDBT_POLICY_TESTS} DEPS pdbt::policy nlohmann_json::nlohmann_json pdbt_z3)
target_include_directories(pdbt_policy_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
