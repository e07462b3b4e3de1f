# pdbt::sim — the Box2D simulation of a mission (docs/simulation.md). Depends on bt and logic,
# never on policy/ or mc/.
file(GLOB PDBT_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
set(PDBT_SIM_DEPS pdbt::bt pdbt::logic box2d::box2d nlohmann_json::nlohmann_json)
pdbt_library(sim SOURCES ${PDBT_SIM_SOURCES} DEPS ${PDBT_SIM_DEPS} PRIVATE_DEPS Eigen3::Eigen)
