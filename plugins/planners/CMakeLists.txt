add_subdirectory(direct)
add_subdirectory(mader)
