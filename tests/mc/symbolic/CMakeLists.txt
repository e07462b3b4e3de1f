# The symbolic engines (BMC, k-induction): the tick encoding cross-checked against
# bt::Executor, and the engines against a brute-force reference on generated missions.
# The tick probe is a private header of mc/ (checker/mc/src/symbolic_probe.hpp), for tests only.
file(GLOB PDBT_SYMBOLIC_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pdbt_test(pdbt_symbolic_tests SOURCES ${PDBT_SYMBOLIC_TESTS} DEPS pdbt::mc)
target_include_directories(pdbt_symbolic_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                       ${PDBT_SOURCE_DIR}/checker/mc/src)
