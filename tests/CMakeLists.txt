add_subdirectory(unit)
add_subdirectory(fmu)
add_subdirectory(python)
add_subdirectory(fuzz)
