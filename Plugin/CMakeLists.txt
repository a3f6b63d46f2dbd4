paraview_add_plugin(FaceClusterRadiosity
  VERSION "${PROJECT_VERSION}"
  MODULES FaceClusterRadiosity::Filters
  SERVER_MANAGER_XML FaceClusterRadiosity.xml RadiositySceneSource.xml)
