# libFuzzer harnesses: every fuzz/NAME_fuzz.cpp becomes the target NAME_fuzz.
# Configure with clang:  cmake --preset fuzz  (see fuzz/README.md).
file(GLOB PDBT_FUZZERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source ${PDBT_FUZZERS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE pdbt::logic pdbt::bt)
endforeach()
