# database: letter postures, expressions and overlays (thesis 7.3, A.4), read strictly.
yuz_add_module(database
  SOURCES
    toml_reader.cpp
    pose.cpp
    database.cpp
    thesis_format.cpp
  DEPS yuz::core yuz::state yuz::script tomlplusplus::tomlplusplus fmt::fmt)
