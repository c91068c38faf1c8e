# core: locations and errors, integer time, hashing, atomic file writes, data paths, a
# monotone curve through measured points.
yuz_add_module(core
  SOURCES file_loc.cpp error.cpp hash.cpp atomic_file.cpp data_paths.cpp subprocess.cpp
          monotone_cubic.cpp
  DEPS glm::glm fmt::fmt)
target_compile_definitions(yuz_core PRIVATE YUZ_DEFAULT_DATA_DIR="${YUZ_DATA_DIR}")
