landsite_add_test(landsite_io_tests
  SOURCES DataSet_test.cpp AtomicFile_test.cpp
  LIBS landsite_io)
