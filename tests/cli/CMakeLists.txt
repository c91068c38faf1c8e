yuz_add_test(cli
  SOURCES cli_test.cpp bad_input_test.cpp
  DEPS yuz::core nlohmann_json::nlohmann_json)
