# Probabilistic model checking (pdbt::prob): graph pre-computation and solvers on hand-built
# chains, the model construction against a brute-force reference on generated missions, and
# the Monte Carlo cross-check. The generators are the symbolic engines' (tests/mc/symbolic).
file(GLOB PDBT_PROB_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pdbt_test(prob_tests SOURCES ${PDBT_PROB_TESTS} ${PDBT_SOURCE_DIR}/tests/mc/symbolic/random_models.cpp
          DEPS pdbt::prob)
target_include_directories(prob_tests PRIVATE ${PDBT_SOURCE_DIR}/tests/mc/symbolic)
