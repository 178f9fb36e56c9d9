# Each sub-folder is one suite with its own CMakeLists.txt.
wimu_add_subdirectories()
