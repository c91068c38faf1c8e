yuz_add_test(core SOURCES hash_test.cpp error_test.cpp atomic_file_test.cpp monotone_cubic_test.cpp
  DEPS yuz::core)
target_sources(test_core PRIVATE subprocess_test.cpp)
