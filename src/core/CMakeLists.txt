add_library(landsite_core STATIC Image.cpp MemoryBudget.cpp Module.cpp)
target_include_directories(landsite_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(landsite_core PUBLIC Eigen3::Eigen)
target_link_libraries(landsite_core PUBLIC ${CMAKE_DL_LIBS})
# Where core/Module.cpp looks for modules: the installed module folder as seen from the installed
# executable's (relative, so that the prefix may be chosen at install time: cmake --install
# --prefix, the package's /usr), and the build folder for the build tree's own programs.
file(RELATIVE_PATH LANDSITE_MODULE_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/landsite)
target_compile_definitions(landsite_core PRIVATE LANDSITE_MODULE_BUILD_DIR="${CMAKE_BINARY_DIR}"
  LANDSITE_MODULE_INSTALL_DIR="${LANDSITE_MODULE_FROM_BINDIR}")
