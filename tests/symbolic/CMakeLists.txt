if(NOT TARGET pdbt_checker OR NOT TARGET pdbt_bt)
  return()
endif()
# The symbolic engines (BMC, k-induction): the tick encoding cross-checked against
# bt::Executor, and the engines against a brute-force reference on generated missions.
file(GLOB PDBT_SYMBOLIC_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pdbt_test(pdbt_symbolic_tests SOURCES ${PDBT_SYMBOLIC_TESTS} DEPS pdbt::checker pdbt::bt)
target_include_directories(pdbt_symbolic_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
