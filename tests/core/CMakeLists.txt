yuz_add_test(core SOURCES hash_test.cpp error_test.cpp atomic_file_test.cpp DEPS yuz::core)
