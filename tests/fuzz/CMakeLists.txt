# libFuzzer targets (clang, -DYUZ_BUILD_FUZZERS=ON; the top CMakeLists adds the sanitizer
# flags to every library). .ci/run runs each on its seed corpus in corpus/ and replays
# regressions/, where every input that ever crashed one is kept.
foreach(target script scene)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE yuz::scene yuz::timeline yuz::script)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(fuzz_${target} PRIVATE YUZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
