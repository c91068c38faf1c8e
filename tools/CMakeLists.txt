add_subdirectory(headgen)
