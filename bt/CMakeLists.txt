# The behavior-tree layer: tree model, BT.CPP XML/JSON loaders, the policy-gated executor,
# missions and traces. Depends only on logic/, tinyxml2 and nlohmann-json.
file(GLOB PDBT_BT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pdbt_library(bt SOURCES ${PDBT_BT_SOURCES}
             DEPS pdbt::logic nlohmann_json::nlohmann_json
             PRIVATE_DEPS tinyxml2::tinyxml2)
