yuz_add_test(script
  SOURCES
    utf8_test.cpp
    letters_test.cpp
    turkish_numbers_test.cpp
    tokenizer_test.cpp
    parser_test.cpp
    levels_test.cpp
    utterance_test.cpp
  DEPS yuz::script)
