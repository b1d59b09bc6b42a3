find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_library(landsite_io STATIC
  AtomicFile.cpp
  DataSetReader.cpp
  DataSetWriter.cpp
  DepthScene.cpp
  ImageCodec.cpp
  InputFile.cpp
  InputText.cpp
  OutputSet.cpp
  PointCloudFile.cpp
  PosesFile.cpp
  VerticalFile.cpp)
target_link_libraries(landsite_io PUBLIC landsite_core PRIVATE PkgConfig::STB)
# fast_float is header-only and the quickest float parser we have; std::from_chars is the fallback.
if(TARGET FastFloat::fast_float)
  target_link_libraries(landsite_io PRIVATE FastFloat::fast_float)
  target_compile_definitions(landsite_io PRIVATE LANDSITE_HAVE_FAST_FLOAT=1)
endif()

# PCD and PLY are decoded by Open3D, whose hundred shared libraries would slow every command's start:
# it lives in a module beside the landsite executable, opened with the first such file (Open3dCloud.h).
find_package(Open3D CONFIG QUIET)
if(Open3D_FOUND)
  add_library(landsite_open3d MODULE Open3dCloudModule.cpp)
  target_include_directories(landsite_open3d PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(landsite_open3d PRIVATE Open3D::Open3D)
  set_target_properties(landsite_open3d PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} PREFIX "lib")
  install(TARGETS landsite_open3d LIBRARY DESTINATION ${LANDSITE_INSTALL_MODULEDIR})
  add_dependencies(landsite_io landsite_open3d)
else()
  message(WARNING "Open3D not found (Debian: libopen3d-dev): PCD and PLY files will not be read")
endif()
