# core: locations and errors, integer time, hashing, atomic file writes, data paths.
yuz_add_module(core
  SOURCES file_loc.cpp error.cpp hash.cpp atomic_file.cpp data_paths.cpp subprocess.cpp
  DEPS glm::glm fmt::fmt)
target_compile_definitions(yuz_core PRIVATE YUZ_DEFAULT_DATA_DIR="${YUZ_DATA_DIR}")
