# The policy checker. Sources are globbed so that later features (diff*.cpp) just add files.
# Only src/solver.cpp includes z3++.h; the public headers never do.
file(GLOB PDBT_CHECKER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pdbt_library(checker SOURCES ${PDBT_CHECKER_SOURCES} DEPS pdbt::logic pdbt::bt PRIVATE_DEPS pdbt_z3 nlohmann_json::nlohmann_json)
