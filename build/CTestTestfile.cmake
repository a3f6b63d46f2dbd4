# CMake generated Testfile for 
# Source directory: /work/main
# Build directory: /work/main/build
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
subdirs("Filters/Core")
subdirs("build/module")
subdirs("Wrapping/Python")
subdirs("Plugin")
subdirs("Testing")
