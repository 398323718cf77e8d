add_subdirectory(eval)
