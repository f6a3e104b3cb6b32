# libFuzzer target over the depth-frame decoder and the pipeline entry. Included from the root
# when KITTWIN_FUZZ is ON; needs clang. The vision and common sources are compiled into the target
# again with coverage instrumentation, so libFuzzer sees inside them.
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
#     -DKITTWIN_FUZZ=ON -DKITTWIN_BUILD_TESTS=OFF -DKITTWIN_BUILD_BENCHMARKS=OFF
#   cmake --build build-fuzz --target vision_frame_fuzz vision_depth_fuzz
#   build-fuzz/fuzz/vision_frame_fuzz -max_total_time=60 fuzz/corpus
#   build-fuzz/fuzz/vision_depth_fuzz -max_total_time=60 -max_len=20000
option(KITTWIN_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "KITTWIN_FUZZ needs clang (libFuzzer): fuzz targets skipped")
  return()
endif()
file(GLOB _fuzz_vision_sources ${PROJECT_SOURCE_DIR}/src/vision/*.cc ${PROJECT_SOURCE_DIR}/src/common/*.cc)
function(kittwin_add_fuzzer name)
  add_executable(${name} ${name}.cc ${_fuzz_vision_sources})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${OpenCV_LIBS} Eigen3::Eigen nlohmann_json::nlohmann_json)
endfunction()
# PNG + camera.json decoding, then the pipeline.
kittwin_add_fuzzer(vision_frame_fuzz)
# Raw depth frames (size, intrinsics, pose from the first bytes) straight into the pipeline.
kittwin_add_fuzzer(vision_depth_fuzz)
