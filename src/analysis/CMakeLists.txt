add_subdirectory(sweep)
