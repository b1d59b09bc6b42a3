landsite_add_test(landsite_synth_tests
  SOURCES
    ConvexSolid_test.cpp
    GroundTruthFiles_test.cpp
    SynthSpec_test.cpp
    SyntheticScene_test.cpp
  LIBS landsite_synth)
# ConvexSolid is the library's private ray caster; its test reaches into src/synth for it.
target_include_directories(landsite_synth_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/synth)
