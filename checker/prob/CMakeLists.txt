# Probabilistic model checking of a mission: the DTMC / MDP over the explicit engine's state
# space, graph pre-computation, exact (Eigen) and interval-iteration solvers, Monte Carlo
# cross-check, reports. Depends on mc/ (and through it bt/, logic/) and on Eigen (headers only).
file(GLOB PDBT_PROB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pdbt_library(prob SOURCES ${PDBT_PROB_SOURCES} DEPS pdbt::mc nlohmann_json::nlohmann_json
             PRIVATE_DEPS Eigen3::Eigen)
