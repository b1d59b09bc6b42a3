landsite_add_test(landsite_evaluation_tests
  SOURCES
    CellTruth_test.cpp
    EvaluationSuite_test.cpp
    GroundTruthMap_test.cpp
    PalletSlope_test.cpp
    SceneScore_test.cpp
    Table7_test.cpp
  LIBS landsite_evaluation)

