yuz_add_test(face
  SOURCES
    synthetic_head.cpp muscle_test.cpp tags_test.cpp jaw_test.cpp eye_test.cpp blink_test.cpp
    tongue_test.cpp teeth_test.cpp loader_test.cpp pose_test.cpp cli_test.cpp default_head_test.cpp
    hair_test.cpp complexion_test.cpp
  DEPS yuz::face fmt::fmt)

# Pose time for a ~50k-vertex head; built, never run by ctest.
find_package(benchmark REQUIRED)
add_executable(bench_pose pose_benchmark.cpp synthetic_head.cpp)
target_link_libraries(bench_pose PRIVATE yuz::face fmt::fmt benchmark::benchmark yuz::warnings)
target_include_directories(bench_pose PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_pose PRIVATE YUZ_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output"
  YUZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
