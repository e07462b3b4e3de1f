file(GLOB PDBT_LOGIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# nlohmann-json is public: json_document.hpp, every layer's JSON reader, exposes its values.
pdbt_library(logic SOURCES ${PDBT_LOGIC_SOURCES} DEPS nlohmann_json::nlohmann_json)
