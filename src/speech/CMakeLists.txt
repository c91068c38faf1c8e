# speech: speech audio (espeak-ng) and letter timing from speech (synthesizer events, Praat
# TextGrids, Audacity labels), and the lip-sync lead of the picture over the sound.
yuz_add_module(speech
  SOURCES
    spoken_text.cpp
    phone_labels.cpp
    letter_alignment.cpp
    wav_file.cpp
    espeak_synthesizer.cpp
    textgrid.cpp
    audacity_labels.cpp
    timing_file.cpp
    lip_sync.cpp
    script_words.cpp
  DEPS yuz::core yuz::script fmt::fmt espeak-ng::espeak-ng)
