# libFuzzer harnesses: every fuzz/NAME_fuzz.cpp becomes the target NAME_fuzz (fuzz/README.md).
# The libraries carry the coverage instrumentation (cmake/Warnings.cmake); the harnesses add
# libFuzzer's main. Each harness links the lowest layer that has its format, so the parsers' own
# harnesses are built (and fuzzing) long before the mission layer is.
set(PDBT_FUZZ_LAYER_world_fuzz pdbt::sim)
set(PDBT_FUZZ_LAYER_campaign_fuzz pdbt::sim)
# The mission harness compiles the mission layer's loader (mission_file.cpp, which needs only bt
# and sim) instead of linking pdbt::mission: that library would bring policy/, mc/ and Z3 into the
# fuzz build, about 50 more files to compile for no code the harness reaches.
set(PDBT_FUZZ_LAYER_mission_fuzz pdbt::sim)
file(GLOB PDBT_FUZZERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source ${PDBT_FUZZERS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  pdbt_target_defaults(${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(${name} PRIVATE PDBT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE pdbt::logic pdbt::bt ${PDBT_FUZZ_LAYER_${name}})
endforeach()
target_sources(mission_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/mission/src/mission_file.cpp)
target_include_directories(mission_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/mission/include)
