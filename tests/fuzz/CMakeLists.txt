# libFuzzer targets (clang, BDLC_FUZZ=ON): deploy/fuzz.sh builds and runs them.
add_executable(scene_parser_fuzzer scene_parser_fuzzer.cc)
target_link_libraries(scene_parser_fuzzer PRIVATE bdlc::renderer)
target_link_options(scene_parser_fuzzer PRIVATE -fsanitize=fuzzer)
add_executable(bitmap_decoder_fuzzer bitmap_decoder_fuzzer.cc)
target_compile_definitions(bitmap_decoder_fuzzer PRIVATE BDLC_BITMAP_FUZZER_MAIN)
target_link_libraries(bitmap_decoder_fuzzer PRIVATE bdlc::renderer)
target_link_options(bitmap_decoder_fuzzer PRIVATE -fsanitize=fuzzer)
