# Warnings are errors in our own code; third-party headers come in as SYSTEM includes.
function(pdbt_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror -Wshadow -Wnon-virtual-dtor)
  if(PDBT_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# pdbt_library(NAME layer SOURCES ... DEPS ...): a layer library with public headers in include/.
function(pdbt_library layer)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(pdbt_${layer} STATIC ${ARG_SOURCES})
  add_library(pdbt::${layer} ALIAS pdbt_${layer})
  target_include_directories(pdbt_${layer} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(pdbt_${layer} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  pdbt_target_defaults(pdbt_${layer})
  if(PDBT_SANITIZE)
    target_link_options(pdbt_${layer} INTERFACE -fsanitize=address,undefined)
  endif()
  if(PDBT_BUILD_FUZZ)
    # Coverage feedback and sanitizers inside the libraries, where the parsers are; only the
    # harnesses link libFuzzer's main (fuzz/CMakeLists.txt).
    target_compile_options(pdbt_${layer} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                                 -fno-omit-frame-pointer)
    target_link_options(pdbt_${layer} INTERFACE -fsanitize=address,undefined)
  endif()
endfunction()
