# Tests: one GoogleTest binary per module (tests/<module>/), run by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# ../shared beside the checkout holds the reference data some tests read (never copied here).
get_filename_component(YUZ_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

# yuz_add_test(NAME SOURCES ... DEPS ...)
function(yuz_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(test_${name} ${T_SOURCES})
  target_link_libraries(test_${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main yuz::warnings)
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(test_${name} PRIVATE
    YUZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    YUZ_SHARED_DIR="${YUZ_SHARED_DIR}"
    YUZ_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output"
    YUZ_EXECUTABLE="$<TARGET_FILE:yuz>")
  add_dependencies(test_${name} yuz)
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 120
    PROPERTIES ENVIRONMENT "YUZ_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endfunction()

foreach(module IN LISTS YUZ_MODULES ITEMS coarticulation golden cli render_cli heads farm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
