landsite_add_test(landsite_core_tests
  SOURCES
    RasterDisc_test.cpp
    Units_test.cpp
  LIBS landsite_core)
