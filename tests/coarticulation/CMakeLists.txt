yuz_add_test(coarticulation SOURCES coarticulation_test.cpp DEPS yuz::timeline yuz::database)
