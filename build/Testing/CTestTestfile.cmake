# CMake generated Testfile for 
# Source directory: /work/main/Testing
# Build directory: /work/main/build/Testing
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build/Testing/fcrCoreTests[1]_include.cmake")
