# The libFuzzer target for the hierarchy decoding, a project of its own so that it can be built
# with clang (-fsanitize=fuzzer,address,undefined) while the rest builds with the system compiler.
# It compiles only the core files the decoding needs (and oneTBB for ParallelFor): no VTK, no
# Embree, no OpenMesh.
#   cmake -S Testing/Fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
cmake_minimum_required(VERSION 3.16)
project(FaceClusterRadiosityFuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif ()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
set(core_dir "${CMAKE_CURRENT_SOURCE_DIR}/../../Filters/Core")
add_executable(FuzzHierarchyDecoding
  FuzzHierarchyDecoding.cxx
  "${core_dir}/FaceClusterTree.cxx"
  "${core_dir}/FaceClusterTreeDecoding.cxx"
  "${core_dir}/OrientedBox.cxx"
  "${core_dir}/ParallelFor.cxx"
  "${core_dir}/TriangleMesh.cxx")
find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED DOC "the xxHash header (Debian: libxxhash-dev)")
target_include_directories(FuzzHierarchyDecoding PRIVATE "${core_dir}" "${XXHASH_INCLUDE_DIR}")
target_link_libraries(FuzzHierarchyDecoding PRIVATE Eigen3::Eigen TBB::tbb)
set(fuzz_flags -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_compile_options(FuzzHierarchyDecoding PRIVATE ${fuzz_flags})
target_link_options(FuzzHierarchyDecoding PRIVATE ${fuzz_flags})
