file(GLOB LANDSITE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(landsite ${LANDSITE_CLI_SOURCES})
target_link_libraries(landsite PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
foreach(layer IN ITEMS core io analysis synth report stereo capture evaluation render headless app)
  if(TARGET landsite_${layer})
    target_link_libraries(landsite PRIVATE landsite_${layer})
  endif()
endforeach()
# The landsite binary lands at build/landsite as the README says.
set_target_properties(landsite PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(landsite PRIVATE LANDSITE_VERSION="${PROJECT_VERSION}")
# Every landsite library is static and the rest come from the system's library folders, so the
# installed binary needs no RPATH: CMake drops the build tree's (if any) on install.
install(TARGETS landsite RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
