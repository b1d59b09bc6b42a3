landsite_add_test(landsite_cli_tests
  SOURCES AnalyzeCommand_test.cpp ConvertCommand_test.cpp RenderCommand_test.cpp StereoCommand_test.cpp
  LIBS landsite_io nlohmann_json::nlohmann_json)
add_dependencies(landsite_cli_tests landsite)
landsite_add_test(landsite_sequence_cli_tests
  SOURCES SequenceCommand_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(landsite_sequence_cli_tests landsite)
# The evaluate command, one test file for each of its files.
landsite_add_test(landsite_evaluate_cli_tests
  SOURCES EvaluateCommand_test.cpp EvaluateSuite_test.cpp EvaluateTable7_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(landsite_evaluate_cli_tests landsite)
