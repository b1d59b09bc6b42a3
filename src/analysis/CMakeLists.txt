add_library(landsite_analysis STATIC
  AnalysisOptions.cpp
  GridBinning.cpp
  PlaneFit.cpp
  CellMetrics.cpp
  CellVerdict.cpp
  PinholeModel.cpp
  GroundFrame.cpp
  DistanceTransform.cpp
  GroundMap.cpp
  ElevationMap.cpp
  FootprintMap.cpp
  LandingSites.cpp
  NearestMiss.cpp
  GridAnalysis.cpp
  GroundMemory.cpp)
target_include_directories(landsite_analysis PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(landsite_analysis PUBLIC landsite_core Eigen3::Eigen Threads::Threads)
