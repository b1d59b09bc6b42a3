# The Debian package: `cpack -G DEB` (or plain `cpack`) in the build folder, after a build, gives
# landsite_VERSION_ARCH.deb holding the install rules' files under /usr. Nothing is packaged by a
# plain build.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME landsite)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "landsite maintainers <maintainers@users.noreply.landsite.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "landing site evaluation for VTOL drones from stereo point clouds")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
  "landsite divides a downward stereo camera's reference image into a grid, fits a plane to each
cell's points, judges slope, unevenness and obstacles, ranks the landing sites, and shows the
result over the camera image and the 3D point cloud (landsite view), or draws it offscreen
without a display (landsite render).")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# As Debian ships binaries: without their symbol tables (a third of landsite's size).
set(CPACK_STRIP_FILES ON)
# dpkg-shlibdeps (dpkg-dev) turns what the binary and module link into Depends. What libepoxy and
# GLFW open with dlopen it cannot see: the GL dispatch libraries (libglvnd's libEGL and libGL) and
# Mesa's drivers, without which `landsite render` finds no EGL display.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl1, libgl1, libgl1-mesa-dri")
include(CPack)
