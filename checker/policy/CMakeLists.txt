# The policy checker: conflicts, overrides, findings, semantic diff and their reports, over Z3.
# It depends on logic/ only, so `pdbt check` and `pdbt diff` need neither bt/ nor mc/.
# Only src/solver.cpp includes z3++.h.
file(GLOB PDBT_POLICY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pdbt_library(policy SOURCES ${PDBT_POLICY_SOURCES} DEPS pdbt::logic
             PRIVATE_DEPS pdbt_z3 nlohmann_json::nlohmann_json)
