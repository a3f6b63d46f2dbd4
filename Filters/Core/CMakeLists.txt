# fcrCore: the algorithms of the paper without VTK types (after TTK's base/vtk split).
# The VTK filters are thin layers over it; the GoogleTests exercise it directly.
add_library(fcrCore STATIC
  ClusterCostTerms.cxx
  ClusterMoments.cxx
  DualGraph.cxx
  EmbreeRayCaster.cxx
  FaceClusterBuilder.cxx
  FaceClusterTree.cxx
  FaceClusterTreeDecoding.cxx
  LinkEstimator.cxx
  OrientedBox.cxx
  PointTriangleFormFactor.cxx
  RadiositySolver.cxx
  TransportElements.cxx
  TriangleMesh.cxx
  VertexRadiosity.cxx
  VolumeClusterTree.cxx)
target_include_directories(fcrCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
find_package(Threads REQUIRED)
find_package(embree 3 REQUIRED)
target_link_libraries(fcrCore PUBLIC Eigen3::Eigen PRIVATE OpenMeshCore embree Threads::Threads)
set_target_properties(fcrCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
