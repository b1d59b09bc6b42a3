# libFuzzer targets, one per parser of user files: the data set (landsite_fuzz_dataset), the stereo
# calibration in its three kinds (landsite_fuzz_calibration) and the poses of a descent
# (landsite_fuzz_poses), PCD and PLY clouds (landsite_fuzz_cloud), a UVC camera's VideoStreaming
# descriptors as `landsite devices` reads them (landsite_fuzz_uvc_descriptors). Configure with
# CXX=clang++ and LANDSITE_BUILD_FUZZERS=ON (scripts/fuzz.sh does it in build-fuzz, builds them
# all and runs each in turn). The libraries under test are instrumented too when CMAKE_CXX_FLAGS
# carries -fsanitize=fuzzer-no-link and LANDSITE_SANITIZE=ON, as the script sets; OpenCV, a
# system library, is not, so its parser gives the fuzzer no coverage to steer by and its own
# faults show only where they reach landsite's code.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LANDSITE_BUILD_FUZZERS needs clang++ (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ or run scripts/fuzz.sh")
endif()

set(LANDSITE_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)

# landsite_add_fuzzer(NAME SOURCE LIBS ...)
function(landsite_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE ${LANDSITE_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${LANDSITE_FUZZ_FLAGS})
endfunction()

landsite_add_fuzzer(landsite_fuzz_dataset DataSetFuzz.cpp landsite_io)
landsite_add_fuzzer(landsite_fuzz_calibration CalibrationFuzz.cpp landsite_stereo opencv_core)
landsite_add_fuzzer(landsite_fuzz_poses PosesFuzz.cpp landsite_io)
landsite_add_fuzzer(landsite_fuzz_cloud CloudFuzz.cpp landsite_io)
landsite_add_fuzzer(landsite_fuzz_uvc_descriptors UvcDescriptorsFuzz.cpp landsite_capture)
