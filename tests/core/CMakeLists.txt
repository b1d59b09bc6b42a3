landsite_add_test(landsite_core_tests
  SOURCES
    MemoryBudget_test.cpp
    RasterDisc_test.cpp
    Units_test.cpp
  LIBS landsite_core)
