find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the core library (no VTK), one file per core file.
add_executable(fcrCoreTests
  Core/TestAnalyticFormFactors.cxx
  Core/TestClusterCostTerms.cxx
  Core/TestClusterMoments.cxx
  Core/TestDualGraph.cxx
  Core/TestEmbreeRayCaster.cxx
  Core/TestFaceClusterBuilder.cxx
  Core/TestFaceClusterTree.cxx
  Core/TestFaceClusterTreeDecoding.cxx
  Core/TestOrientedBox.cxx
  Core/TestPointTriangleFormFactor.cxx
  Core/TestRadiositySolver.cxx
  Core/TestVertexRadiosity.cxx)
target_link_libraries(fcrCoreTests PRIVATE fcrCore GTest::gtest_main)
target_compile_definitions(fcrCoreTests PRIVATE "FCR_TESTING_DATA_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/Data\"")
gtest_discover_tests(fcrCoreTests DISCOVERY_TIMEOUT 60)

# VTK Python: Debian's /usr/bin/python3 imports the package fcr from the build tree.
set(fcr_python_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}/Python"
  "FCR_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "FCR_BINARY_DIR=${CMAKE_BINARY_DIR}")
foreach (test IN ITEMS TestHierarchyPipeline TestHierarchyBadInput TestHierarchyFiles TestSolverPipeline TestSolverBadInput TestRadiosityToPoints
    TestCommandLine
    TestClusterImage)
  add_test(NAME Python.${test}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/${test}.py"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Python.${test} PROPERTIES ENVIRONMENT "${fcr_python_env}" TIMEOUT 300)
endforeach ()

# ParaView: pvbatch loads the plugin and runs the proxies (building its scene with Python/meshes.py).
add_test(NAME ParaView.TestPluginProxy
  COMMAND ParaView::pvbatch --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/TestPluginProxy.py"
    "$<TARGET_FILE:FaceClusterRadiosity>" "${CMAKE_SOURCE_DIR}/Data/bunny.vtp")
set_tests_properties(ParaView.TestPluginProxy PROPERTIES
  TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}/Python"
  # ParaView's own drivers fail a test on these lines; so do we.
  FAIL_REGULAR_EXPRESSION "ERROR: ;ERR\\|;DeprecationWarning;Traceback")

# ParaView: bad input reaches the output window (caught there by the script) and passes through.
add_test(NAME ParaView.TestBadInputProxy
  COMMAND ParaView::pvbatch --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/TestBadInputProxy.py" "$<TARGET_FILE:FaceClusterRadiosity>")
set_tests_properties(ParaView.TestBadInputProxy PROPERTIES
  TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}/Python"
  FAIL_REGULAR_EXPRESSION "ERROR: ;ERR\\|;DeprecationWarning;Traceback")

# ParaView: the whole pipeline written as a pvpython script, no filter updated before the next.
add_test(NAME ParaView.TestScriptPipeline
  COMMAND ParaView::pvbatch --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/TestScriptPipeline.py"
    "$<TARGET_FILE:FaceClusterRadiosity>" "${CMAKE_SOURCE_DIR}/Data/cornell_box.vtp")
set_tests_properties(ParaView.TestScriptPipeline PROPERTIES
  TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  FAIL_REGULAR_EXPRESSION "ERROR: ;ERR\\|;DeprecationWarning;Traceback")

# The hierarchy benchmark (run by hand, see Documentation/hierarchy-benchmark.md), and a small
# smoke run of it so it cannot rot.
add_executable(BenchmarkHierarchy Benchmarks/BenchmarkHierarchy.cxx)
target_link_libraries(BenchmarkHierarchy PRIVATE FaceClusterRadiosity::Filters VTK::FiltersCore VTK::CommonCore
  VTK::CommonDataModel)
add_test(NAME Benchmark.HierarchySmoke COMMAND BenchmarkHierarchy --faces 20000,80000 --runs 1)
set_tests_properties(Benchmark.HierarchySmoke PROPERTIES TIMEOUT 300)

# The solver benchmark (run by hand, see Documentation/solver-benchmark.md), and its smoke run.
add_executable(BenchmarkSolver Benchmarks/BenchmarkSolver.cxx "${CMAKE_SOURCE_DIR}/Filters/vtkPolyDataTriangles.cxx")
target_include_directories(BenchmarkSolver PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core" "${CMAKE_SOURCE_DIR}/Filters")
target_compile_definitions(BenchmarkSolver PRIVATE "FCR_DATA_DIR=\"${CMAKE_SOURCE_DIR}/Data\"")
target_link_libraries(BenchmarkSolver PRIVATE fcrCore VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
add_test(NAME Benchmark.SolverSmoke COMMAND BenchmarkSolver --faces 20000 --runs 1)
set_tests_properties(Benchmark.SolverSmoke PROPERTIES TIMEOUT 300)

# The hierarchy decoding under libFuzzer: Testing/Fuzz is a project of its own built with clang
# (the core's decoding files only), then fuzzed for a bounded time from the committed seeds.
# New inputs go to the build tree; a crash writes its input there and fails the test.
find_program(FCR_CLANGXX NAMES clang++ clang++-14)
if (FCR_CLANGXX)
  set(fcr_fuzz_dir "${CMAKE_CURRENT_BINARY_DIR}/Fuzz")
  add_test(NAME Fuzz.BuildHierarchyDecoding
    COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz" "${fcr_fuzz_dir}"
      --build-generator "${CMAKE_GENERATOR}" --build-noclean
      --build-options "-DCMAKE_CXX_COMPILER=${FCR_CLANGXX}" "-DEigen3_DIR=${Eigen3_DIR}")
  set_tests_properties(Fuzz.BuildHierarchyDecoding PROPERTIES FIXTURES_SETUP fcr_fuzzer TIMEOUT 600)
  file(MAKE_DIRECTORY "${fcr_fuzz_dir}/corpus")
  add_test(NAME Fuzz.HierarchyDecoding
    COMMAND "${fcr_fuzz_dir}/FuzzHierarchyDecoding" -max_total_time=20 -timeout=10 -rss_limit_mb=2048
      -print_final_stats=1 "-artifact_prefix=${fcr_fuzz_dir}/" "${fcr_fuzz_dir}/corpus"
      "${CMAKE_CURRENT_SOURCE_DIR}/Data/HierarchyFuzz/corpus" "${CMAKE_CURRENT_SOURCE_DIR}/Data/HierarchyFuzz/regressions")
  set_tests_properties(Fuzz.HierarchyDecoding PROPERTIES FIXTURES_REQUIRED fcr_fuzzer TIMEOUT 120)
endif ()
