landsite_add_test(landsite_evaluation_tests
  SOURCES
    CellTruth_test.cpp
    EvaluationSuite_test.cpp
    GroundTruthMap_test.cpp
    PalletSlope_test.cpp
    SceneScore_test.cpp
    Table7_test.cpp
  LIBS landsite_evaluation)

# The landsite executable's evaluate command, run as a script would.
landsite_add_test(landsite_evaluate_command_tests
  SOURCES EvaluateCommand_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(landsite_evaluate_command_tests landsite)
