add_subdirectory(common)
add_subdirectory(direct)
add_subdirectory(mader)
add_subdirectory(ego)
