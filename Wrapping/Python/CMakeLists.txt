# The pure-Python part of the package `fcr`, laid beside the wrapped module in the build tree and
# installed beside it.
set(fcr_python_files
  fcr/__init__.py
  fcr/__main__.py
  fcr/cli.py
  fcr/files.py
  fcr/gltf.py
  fcr/materials.py
  fcr/messages.py
  fcr/metrics.py
  fcr/progress.py
  fcr/rendering.py
  fcr/scenes.py)
set(fcr_python_outputs)
foreach (file IN LISTS fcr_python_files)
  add_custom_command(
    OUTPUT "${CMAKE_BINARY_DIR}/${FCR_PYTHON_SITE_DIR}/${file}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/${file}" "${CMAKE_BINARY_DIR}/${FCR_PYTHON_SITE_DIR}/${file}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${file}")
  list(APPEND fcr_python_outputs "${CMAKE_BINARY_DIR}/${FCR_PYTHON_SITE_DIR}/${file}")
endforeach ()
add_custom_target(fcr_python_package ALL DEPENDS ${fcr_python_outputs})
install(FILES ${fcr_python_files} DESTINATION "${FCR_PYTHON_SITE_DIR}/fcr")
