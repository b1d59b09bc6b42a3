# The evaluation layer: scores analyses of synthetic scenes against their ground truth, and the
# suite of scenes `landsite evaluate` runs (synth's presets and the sim rig through the stereo
# pipeline). No OpenGL.
add_library(landsite_evaluation STATIC
  CellTruth.cpp
  EvaluationSuite.cpp
  GroundTruthMap.cpp
  PalletSlope.cpp
  RigTruth.cpp
  SceneScore.cpp
  Table7.cpp)
target_include_directories(landsite_evaluation PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(landsite_evaluation
  PUBLIC landsite_analysis landsite_capture landsite_stereo landsite_synth landsite_core Eigen3::Eigen)
