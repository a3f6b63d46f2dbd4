# fcrCore: the algorithms of the paper without VTK types (after TTK's base/vtk split).
# The VTK filters are thin layers over it; the GoogleTests exercise it directly.
add_library(fcrCore STATIC
  AdaptiveRayScene.cxx
  ClusterCostTerms.cxx
  ClusterMoments.cxx
  CornellBoxScene.cxx
  CubeSphere.cxx
  DualGraph.cxx
  EmbreeRayCaster.cxx
  EmitterSampler.cxx
  FaceClusterBuilder.cxx
  FaceClusterTree.cxx
  FaceClusterTreeDecoding.cxx
  FormFactorClosure.cxx
  FurnaceSphereScene.cxx
  LinkEstimator.cxx
  MonteCarloReference.cxx
  MuseumScene.cxx
  OrientedBox.cxx
  ParallelFor.cxx
  PebblePileScene.cxx
  PointTriangleFormFactor.cxx
  ProgressiveRadiosity.cxx
  RadiositySolver.cxx
  RefinedVertexRadiosity.cxx
  SceneMesh.cxx
  SingleFaceForest.cxx
  TransportElements.cxx
  TriangleMesh.cxx
  VertexRadiosity.cxx
  VolumeClusterTree.cxx
  "${CMAKE_CURRENT_BINARY_DIR}/generated/CornellBoxData.h")
target_include_directories(fcrCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
  PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
# The published Cornell box is compiled in, so an installed plugin needs no source tree.
add_custom_command(
  OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/generated/CornellBoxData.h"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Utilities/embed_scene_data.py" cornell
    "${CMAKE_SOURCE_DIR}/Data/cornell_box.json" "${CMAKE_CURRENT_BINARY_DIR}/generated/CornellBoxData.h"
  DEPENDS "${CMAKE_SOURCE_DIR}/Utilities/embed_scene_data.py" "${CMAKE_SOURCE_DIR}/Data/cornell_box.json"
  COMMENT "Compiling in the Cornell box data")
find_package(Threads REQUIRED)
find_package(embree 3 REQUIRED)
# oneTBB (libtbb-dev) runs ParallelFor's chunks on the thread pool Embree also builds on.
find_package(TBB REQUIRED)
# xxHash (libxxhash-dev) for the mesh checksum, header-only (XXH_INLINE_ALL): nothing to link.
find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED DOC "the xxHash header (Debian: libxxhash-dev)")
target_include_directories(fcrCore PRIVATE "${XXHASH_INCLUDE_DIR}")
target_link_libraries(fcrCore PUBLIC Eigen3::Eigen PRIVATE OpenMeshCore embree TBB::tbb Threads::Threads)
set_target_properties(fcrCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
