find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_library(landsite_io STATIC
  AtomicFile.cpp
  DataSetReader.cpp
  DataSetWriter.cpp
  ImageCodec.cpp
  InputFile.cpp
  InputText.cpp
  PosesFile.cpp
  VerticalFile.cpp)
target_link_libraries(landsite_io PUBLIC landsite_core PRIVATE PkgConfig::STB)
# fast_float is header-only and the quickest float parser we have; std::from_chars is the fallback.
if(TARGET FastFloat::fast_float)
  target_link_libraries(landsite_io PRIVATE FastFloat::fast_float)
  target_compile_definitions(landsite_io PRIVATE LANDSITE_HAVE_FAST_FLOAT=1)
endif()
