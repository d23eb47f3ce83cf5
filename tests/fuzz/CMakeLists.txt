# libFuzzer target (clang, BDLC_FUZZ=ON): deploy/fuzz.sh builds and runs it.
add_executable(scene_parser_fuzzer scene_parser_fuzzer.cc)
target_link_libraries(scene_parser_fuzzer PRIVATE bdlc::renderer)
target_link_options(scene_parser_fuzzer PRIVATE -fsanitize=fuzzer)
