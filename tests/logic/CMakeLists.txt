# All logic tests (parser, evaluator, Drools import, ...) in one binary.
file(GLOB PDBT_LOGIC_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pdbt_test(pdbt_logic_tests SOURCES ${PDBT_LOGIC_TESTS} DEPS pdbt::logic)
