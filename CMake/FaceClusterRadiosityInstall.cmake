# Where `cmake --install` puts what Debian's ParaView 5.11 and python3 find without any
# environment variable (see README "Install"):
# - the package fcr into <prefix>/lib/python3.X/dist-packages: Debian's site.py puts
#   /usr/local/lib/python3.X/dist-packages on sys.path of python3 and of pvpython;
# - the plugin into <prefix>/lib/paraview-5.11/plugins/FaceClusterRadiosity (paraview_plugin_build),
#   and a symbolic link to that folder into the `plugins` folder beside ParaView's executables
#   (/usr/bin/plugins): paraview, pvpython and pvbatch load every plugin found there on start-up.
#   That folder is ParaView's only start-up search place without environment variables or user
#   settings; it is outside the prefix, so the link can be turned off.
set(FCR_PYTHON_SITE_DIR
  "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Folder under the install prefix for the Python package fcr")
set(FCR_PARAVIEW_PLUGIN_SUBDIR
  "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
option(FCR_INSTALL_PARAVIEW_AUTOLOAD
  "Link the installed plugin into the plugins folder beside ParaView's executables so that ParaView loads it on start-up" ON)
set(FCR_PARAVIEW_AUTOLOAD_DIR ""
  CACHE PATH "Folder ParaView loads plugins from on start-up (empty: <folder of ParaView's pvpython>/plugins)")

# The link is relative, so that a staged install (DESTDIR) points into the staged tree.
function (fcr_install_paraview_autoload_link plugin)
  if (NOT FCR_INSTALL_PARAVIEW_AUTOLOAD)
    return ()
  endif ()
  set(autoload_dir "${FCR_PARAVIEW_AUTOLOAD_DIR}")
  if (autoload_dir STREQUAL "")
    set(autoload_dir "$<TARGET_FILE_DIR:ParaView::pvpython>/plugins")
  endif ()
  set(plugin_dir "${CMAKE_INSTALL_LIBDIR}/${FCR_PARAVIEW_PLUGIN_SUBDIR}/${plugin}")
  install(CODE "
    set(fcr_autoload_dir \"${autoload_dir}\")
    set(fcr_plugin_dir \"\${CMAKE_INSTALL_PREFIX}/${plugin_dir}\")
    file(RELATIVE_PATH fcr_target \"\${fcr_autoload_dir}\" \"\${fcr_plugin_dir}\")
    set(fcr_link \"\$ENV{DESTDIR}\${fcr_autoload_dir}/${plugin}\")
    message(STATUS \"Installing: \${fcr_link} -> \${fcr_target}\")
    file(MAKE_DIRECTORY \"\$ENV{DESTDIR}\${fcr_autoload_dir}\")
    file(CREATE_LINK \"\${fcr_target}\" \"\${fcr_link}\" SYMBOLIC)
    list(APPEND CMAKE_INSTALL_MANIFEST_FILES \"\${fcr_autoload_dir}/${plugin}\")")
endfunction ()

# `cmake --build build --target uninstall`: removes what install_manifest.txt lists.
add_custom_target(uninstall
  COMMAND "${CMAKE_COMMAND}" -DMANIFEST=${CMAKE_BINARY_DIR}/install_manifest.txt
    -P "${CMAKE_CURRENT_LIST_DIR}/Uninstall.cmake"
  COMMENT "Removing the files listed in install_manifest.txt"
  VERBATIM)
