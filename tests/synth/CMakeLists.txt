landsite_add_test(landsite_synth_tests
  SOURCES
    ConvexSolid_test.cpp
    GroundTruthFiles_test.cpp
    SceneCaster_test.cpp
    SceneLayout_test.cpp
    SurfaceTexture_test.cpp
    SynthSpec_test.cpp
    SyntheticScene_test.cpp
  LIBS landsite_synth)
