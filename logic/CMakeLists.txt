file(GLOB PDBT_LOGIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# nlohmann-json is public: json_document.hpp, every layer's JSON reader, exposes its values.
pdbt_library(logic SOURCES ${PDBT_LOGIC_SOURCES} DEPS nlohmann_json::nlohmann_json)
# SARIF's tool.driver names the version and where the documentation is; a packager points
# PDBT_INFORMATION_URI at the published docs; by default it is the file URI of docs/cli.md.
set(PDBT_INFORMATION_URI "" CACHE STRING "informationUri of pdbt's SARIF logs (an absolute URI)")
set_source_files_properties(
  src/sarif.cpp
  PROPERTIES COMPILE_DEFINITIONS
             "PDBT_VERSION=\"${PROJECT_VERSION}\";PDBT_INFORMATION_URI=\"${PDBT_INFORMATION_URI}\";PDBT_DOCS_FILE=\"${PROJECT_SOURCE_DIR}/docs/cli.md\"")
