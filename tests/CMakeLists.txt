# One test folder per layer, each owned by that layer; gtest_discover_tests names each test.
include(GoogleTest)
set(PDBT_SOURCE_DIR ${PROJECT_SOURCE_DIR})
set(PDBT_CORPUS_DIR ${PROJECT_SOURCE_DIR}/../shared/corpus)
# A sanitized Debug build runs several times slower: its time limits scale with it.
set(PDBT_TEST_TIMEOUT_SCALE 1)
if(PDBT_SANITIZE)
  set(PDBT_TEST_TIMEOUT_SCALE 5)
endif()

# pdbt_test(NAME SOURCES... DEPS ...): one gtest executable, tests discovered by name.
function(pdbt_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} ${PDBT_SOURCE_DIR}/tests/allow_source_tree.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PDBT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE PDBT_SOURCE_DIR="${PDBT_SOURCE_DIR}"
                                             PDBT_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                             PDBT_CORPUS_DIR="${PDBT_CORPUS_DIR}")
  pdbt_target_defaults(${name})
  # The program first: a build stopped half-way still leaves a usable build/pdbt.
  add_dependencies(${name} pdbt)
  math(EXPR timeout "300 * ${PDBT_TEST_TIMEOUT_SCALE}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${timeout})
endfunction()

# Every sub-folder with a CMakeLists.txt is a test suite, named after the library it tests.
file(GLOB PDBT_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${PDBT_TEST_DIRS})
  get_filename_component(sub ${dir} NAME)
  if(NOT EXISTS ${dir}/CMakeLists.txt)
    continue()
  endif()
  add_subdirectory(${sub})
endforeach()
