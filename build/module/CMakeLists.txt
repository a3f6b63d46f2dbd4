include("/work/main/Filters/FaceClusterRadiosityFilters.cmake")
