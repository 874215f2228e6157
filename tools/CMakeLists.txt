# tools/: one folder per product (the Python package analysis/ is installed
# into .venv by tools/setup.sh and has no CMake part).
add_subdirectory(fmi_import)  # the FMI importer library, fcm_import
add_subdirectory(master)      # the C master, foilcat
add_subdirectory(hullgen)     # the demihull mesh generator, fc_hullgen
