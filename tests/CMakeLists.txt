add_subdirectory(unit)
add_subdirectory(fmu)
add_subdirectory(python)
