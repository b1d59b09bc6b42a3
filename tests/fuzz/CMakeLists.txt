# libFuzzer targets. Configure with CXX=clang++ and LANDSITE_BUILD_FUZZERS=ON (scripts/fuzz.sh does
# it in build-fuzz). The libraries under test are instrumented too when CMAKE_CXX_FLAGS carries
# -fsanitize=fuzzer-no-link and LANDSITE_SANITIZE=ON, as the script sets.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LANDSITE_BUILD_FUZZERS needs clang++ (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ or run scripts/fuzz.sh")
endif()

set(LANDSITE_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)

add_executable(landsite_fuzz_dataset DataSetFuzz.cpp)
target_link_libraries(landsite_fuzz_dataset PRIVATE landsite_io)
target_compile_options(landsite_fuzz_dataset PRIVATE ${LANDSITE_FUZZ_FLAGS})
target_link_options(landsite_fuzz_dataset PRIVATE ${LANDSITE_FUZZ_FLAGS})
