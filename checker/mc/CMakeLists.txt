# Model checking of a mission: the abstract model, the explicit and symbolic (Z3) engines, the
# Promela export and the conformance of concrete runs to the model. Depends on bt/ (and logic/).
# Only src/symbolic_encoder.hpp includes z3++.h; the public headers never do.
file(GLOB PDBT_MC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pdbt_library(mc SOURCES ${PDBT_MC_SOURCES} DEPS pdbt::logic pdbt::bt
             PRIVATE_DEPS pdbt_z3 nlohmann_json::nlohmann_json)
