yuz_add_test(timeline
  SOURCES interpolation_test.cpp letter_times_test.cpp timeline_test.cpp chapter8_test.cpp
    rest_tongue_test.cpp
  DEPS yuz::timeline)
