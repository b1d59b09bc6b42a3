# Synthetic scenes with ground truth: core only (no OpenGL, no OpenCV); nlohmann-json formats the
# ground-truth file.
add_library(landsite_synth STATIC
  ConvexSolid.cpp
  GroundTruth.cpp
  GroundTruthFiles.cpp
  SceneCaster.cpp
  SceneLayout.cpp
  StereoCamera.cpp
  SurfaceLabel.cpp
  SurfaceTexture.cpp
  SynthSpec.cpp
  SyntheticScene.cpp)
target_include_directories(landsite_synth PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(landsite_synth PUBLIC landsite_core nlohmann_json::nlohmann_json)
