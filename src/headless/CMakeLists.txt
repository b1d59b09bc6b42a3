# The offscreen front end: an EGL context on Mesa's surfaceless platform and a framebuffer object,
# for `landsite render` and the pixel tests. libepoxy loads libEGL at run time.
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
add_library(landsite_headless STATIC OffscreenContext.cpp)
target_include_directories(landsite_headless PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(landsite_headless PUBLIC landsite_core landsite_render PkgConfig::EPOXY)
