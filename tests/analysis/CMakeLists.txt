landsite_add_test(landsite_analysis_tests
  SOURCES
    AnalysisOptions_test.cpp
    GridBinning_test.cpp
    PlaneFit_test.cpp
    CellMetrics_test.cpp
    CellVerdict_test.cpp
    DistanceTransform_test.cpp
    LandingSites_test.cpp
    GridAnalysis_test.cpp
    GroundMap_test.cpp
    ElevationMap_test.cpp
    FootprintMap_test.cpp
    NearestMiss_test.cpp
  LIBS landsite_analysis)
landsite_add_test(landsite_ground_memory_tests
  SOURCES GroundMemory_test.cpp
  LIBS landsite_analysis)
include(${CMAKE_CURRENT_SOURCE_DIR}/acceptance.cmake)
