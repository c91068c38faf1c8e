# script: tagged Turkish text (thesis 6, 7.1-7.4) -> checked events -> an utterance.
yuz_add_module(script
  SOURCES
    utf8.cpp
    letters.cpp
    turkish_numbers.cpp
    tags.cpp
    tokenizer.cpp
    parser.cpp
    utterance.cpp
  DEPS yuz::core fmt::fmt)
