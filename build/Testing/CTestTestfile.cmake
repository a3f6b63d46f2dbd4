# CMake generated Testfile for 
# Source directory: /work/main/Testing
# Build directory: /work/main/build/Testing
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build/Testing/fcrCoreTests[1]_include.cmake")
add_test(Python.TestHierarchyPipeline "/usr/bin/python3" "/work/main/Testing/Python/TestHierarchyPipeline.py")
set_tests_properties(Python.TestHierarchyPipeline PROPERTIES  ENVIRONMENT "PYTHONPATH=/work/main/build/python:/work/main/Testing/Python;FCR_SOURCE_DIR=/work/main;FCR_BINARY_DIR=/work/main/build" TIMEOUT "300" WORKING_DIRECTORY "/work/main/build/Testing" _BACKTRACE_TRIPLES "/work/main/Testing/CMakeLists.txt;21;add_test;/work/main/Testing/CMakeLists.txt;0;")
add_test(Python.TestHierarchyBadInput "/usr/bin/python3" "/work/main/Testing/Python/TestHierarchyBadInput.py")
set_tests_properties(Python.TestHierarchyBadInput PROPERTIES  ENVIRONMENT "PYTHONPATH=/work/main/build/python:/work/main/Testing/Python;FCR_SOURCE_DIR=/work/main;FCR_BINARY_DIR=/work/main/build" TIMEOUT "300" WORKING_DIRECTORY "/work/main/build/Testing" _BACKTRACE_TRIPLES "/work/main/Testing/CMakeLists.txt;21;add_test;/work/main/Testing/CMakeLists.txt;0;")
add_test(Python.TestCommandLine "/usr/bin/python3" "/work/main/Testing/Python/TestCommandLine.py")
set_tests_properties(Python.TestCommandLine PROPERTIES  ENVIRONMENT "PYTHONPATH=/work/main/build/python:/work/main/Testing/Python;FCR_SOURCE_DIR=/work/main;FCR_BINARY_DIR=/work/main/build" TIMEOUT "300" WORKING_DIRECTORY "/work/main/build/Testing" _BACKTRACE_TRIPLES "/work/main/Testing/CMakeLists.txt;21;add_test;/work/main/Testing/CMakeLists.txt;0;")
add_test(Python.TestClusterImage "/usr/bin/python3" "/work/main/Testing/Python/TestClusterImage.py")
set_tests_properties(Python.TestClusterImage PROPERTIES  ENVIRONMENT "PYTHONPATH=/work/main/build/python:/work/main/Testing/Python;FCR_SOURCE_DIR=/work/main;FCR_BINARY_DIR=/work/main/build" TIMEOUT "300" WORKING_DIRECTORY "/work/main/build/Testing" _BACKTRACE_TRIPLES "/work/main/Testing/CMakeLists.txt;21;add_test;/work/main/Testing/CMakeLists.txt;0;")
add_test(ParaView.TestPluginProxy "/usr/bin/pvbatch" "--force-offscreen-rendering" "/work/main/Testing/ParaView/TestPluginProxy.py" "/work/main/build/lib/paraview-5.11/plugins/FaceClusterRadiosity/FaceClusterRadiosity.so" "/work/main/Data/bunny.vtp")
set_tests_properties(ParaView.TestPluginProxy PROPERTIES  FAIL_REGULAR_EXPRESSION "ERROR: ;ERR\\|;DeprecationWarning;Traceback" TIMEOUT "300" _BACKTRACE_TRIPLES "/work/main/Testing/CMakeLists.txt;28;add_test;/work/main/Testing/CMakeLists.txt;0;")
