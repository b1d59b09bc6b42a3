# Acceptance tests of the analysis on synthetic scenes with ground truth (the synth engineer's
# part of tests/analysis, included by its CMakeLists.txt), and the sweep that prints the plane-fit
# table of docs/accuracy.md (run by hand: build/tests/analysis/landsite_fit_accuracy).
if(TARGET landsite_analysis AND TARGET landsite_synth)
  landsite_add_test(landsite_acceptance_tests
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/SceneAcceptance_test.cpp
    LIBS landsite_analysis landsite_synth landsite_evaluation)
  add_executable(landsite_fit_accuracy ${CMAKE_CURRENT_LIST_DIR}/FitAccuracy.cpp)
  target_link_libraries(landsite_fit_accuracy PRIVATE landsite_analysis landsite_synth landsite_evaluation)
endif()
if(TARGET landsite_analysis AND TARGET landsite_synth)
  landsite_add_test(landsite_ground_tests
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/GroundFrame_test.cpp
    LIBS landsite_analysis landsite_synth landsite_evaluation)
endif()
