yuz_add_test(speech
  SOURCES
    phone_labels_test.cpp
    letter_alignment_test.cpp
    espeak_synthesizer_test.cpp
    textgrid_test.cpp
    audacity_labels_test.cpp
    timing_file_test.cpp
    lip_sync_test.cpp
    script_words_test.cpp
  DEPS yuz::speech yuz::script)
