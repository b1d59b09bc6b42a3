add_library(landsite_core STATIC Image.cpp MemoryBudget.cpp Module.cpp)
target_include_directories(landsite_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(landsite_core PUBLIC Eigen3::Eigen)
target_link_libraries(landsite_core PUBLIC ${CMAKE_DL_LIBS})
