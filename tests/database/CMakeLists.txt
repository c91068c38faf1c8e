yuz_add_test(database
  SOURCES database_test.cpp pose_test.cpp thesis_format_test.cpp
  DEPS yuz::database)
