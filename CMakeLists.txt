cmake_minimum_required(VERSION 3.16)
# C as well as CXX: VTK's FindHDF5, loaded through ParaView's config, runs a C try_compile.
project(FaceClusterRadiosity VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
# A ParaView plugin is only a loadable .so when libraries are shared.
set(BUILD_SHARED_LIBS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(FCR_BUILD_TESTING "Build the tests and benchmarks" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer over the project's own code (ParaView's and
# VTK's libraries stay uninstrumented). Meant for the core and its GoogleTests
# (Utilities/run-sanitizer-tests.sh); see Documentation/bad-input.md for running more under it.
option(FCR_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if (FCR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()

find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc FiltersCore FiltersModeling ImagingHybrid
  IOXML IOImage RenderingCore RenderingOpenGL2 InteractionStyle TestingRendering)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
include(CMake/FaceClusterRadiosityInstall.cmake)

# The core library: the algorithms of the paper, no VTK types.
add_subdirectory(Filters/Core)

# vtk_module_build adds the folder holding vtk.module as a subdirectory with the same relative
# binary folder, which collides with the root's own when vtk.module sits at the top. Scan a copy.
configure_file(vtk.module "${CMAKE_BINARY_DIR}/module/vtk.module" COPYONLY)
file(WRITE "${CMAKE_BINARY_DIR}/module/CMakeLists.txt"
  "include(\"${CMAKE_SOURCE_DIR}/Filters/FaceClusterRadiosityFilters.cmake\")\n")
vtk_module_scan(
  MODULE_FILES "${CMAKE_BINARY_DIR}/module/vtk.module"
  REQUEST_MODULES FaceClusterRadiosity::Filters
  PROVIDES_MODULES fcr_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${fcr_modules}
  INSTALL_EXPORT FaceClusterRadiosity
  INSTALL_HEADERS OFF)

# VTK Python: the package `fcr` (wrapped classes plus the pure-Python command line).
vtk_module_wrap_python(
  MODULES ${fcr_modules}
  TARGET FaceClusterRadiosity::Python
  PYTHON_PACKAGE fcr
  MODULE_DESTINATION "${FCR_PYTHON_SITE_DIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_EXPORT FaceClusterRadiosityPython
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)
# Tests and scripts import the package from build/python (a folder in builds made before this link).
if (IS_DIRECTORY "${CMAKE_BINARY_DIR}/python" AND NOT IS_SYMLINK "${CMAKE_BINARY_DIR}/python")
  file(REMOVE_RECURSE "${CMAKE_BINARY_DIR}/python")
endif ()
file(CREATE_LINK "${FCR_PYTHON_SITE_DIR}" "${CMAKE_BINARY_DIR}/python" SYMBOLIC)
add_subdirectory(Wrapping/Python)

# ParaView plugin FaceClusterRadiosity.
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS fcr_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS ${fcr_plugins}
  AUTOLOAD FaceClusterRadiosity
  LIBRARY_SUBDIRECTORY "${FCR_PARAVIEW_PLUGIN_SUBDIR}")
fcr_install_paraview_autoload_link(FaceClusterRadiosity)

if (FCR_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
