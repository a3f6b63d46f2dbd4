find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the core library (no VTK), one file per core file.
add_executable(fcrCoreTests
  Core/TestClusterCostTerms.cxx
  Core/TestClusterMoments.cxx
  Core/TestDualGraph.cxx
  Core/TestFaceClusterBuilder.cxx
  Core/TestFaceClusterTree.cxx
  Core/TestOrientedBox.cxx)
target_link_libraries(fcrCoreTests PRIVATE fcrCore GTest::gtest_main)
gtest_discover_tests(fcrCoreTests DISCOVERY_TIMEOUT 60)
