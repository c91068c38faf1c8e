# timeline: an utterance and its letter times -> keyframes, inbetweens (7.6) and blinks on
# integer time -> the face state at any tick.
yuz_add_module(timeline
  SOURCES
    interpolation.cpp
    letter_times.cpp
    pose_keys.cpp
    blinks.cpp
    timeline.cpp
    coarticulation.cpp
    speech_letter_times.cpp
    auto_behaviour.cpp
  DEPS yuz::core yuz::state yuz::script yuz::database yuz::speech fmt::fmt)
