include(GoogleTest)

# Shared test helpers (chi-square, scene snippets).
add_library(bdlc_test_support support/chi_square.cc support/bsdf_cases.cc support/temp_dir.cc)
target_link_libraries(bdlc_test_support PUBLIC bdlc::renderer GTest::gtest)

# bdlc_test(NAME SOURCES... [LABELS label...]): one gtest executable; its
# tests are registered individually with ctest and carry the labels
# (`slow` marks tests that developers may skip with `ctest --preset fast`).
function(bdlc_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE bdlc_test_support GTest::gtest_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    BDLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BDLC_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    BDLC_BINARY="$<TARGET_FILE:bdlc>")
  set(labels ${ARG_LABELS})
  if(NOT labels)
    set(labels fast)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

bdlc_test(bsdf_test SOURCES renderer/materials/bsdf_test.cc)
bdlc_test(layering_test SOURCES renderer/layering_test.cc)
bdlc_test(albedo_test SOURCES renderer/materials/albedo_test.cc)
target_sources(bdlc_test_support PRIVATE support/test_scenes.cc support/hard_cases.cc)
target_compile_definitions(bdlc_test_support PUBLIC BDLC_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
                           PRIVATE BDLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bdlc_test(warp_test SOURCES renderer/sampling/warp_test.cc)
bdlc_test(equiangular_test SOURCES renderer/sampling/equiangular_test.cc)
bdlc_test(phase_function_test SOURCES renderer/media/phase_function_test.cc)
bdlc_test(homogeneous_medium_test SOURCES renderer/media/homogeneous_medium_test.cc)
bdlc_test(voxel_grid_test SOURCES renderer/media/voxel_grid_test.cc)
bdlc_test(grid_volume_test SOURCES renderer/media/grid_volume_test.cc)
bdlc_test(heterogeneous_medium_test SOURCES renderer/media/heterogeneous_medium_test.cc)
bdlc_test(fiber_phase_test SOURCES renderer/media/fiber_phase_test.cc)
bdlc_test(sggx_phase_test SOURCES renderer/media/sggx_phase_test.cc)
bdlc_test(diffusion_profile_test SOURCES renderer/subsurface/diffusion_profile_test.cc)
bdlc_test(path_tracer_test SOURCES renderer/integrators/path_tracer_test.cc LABELS slow)
bdlc_test(volume_path_tracer_test SOURCES renderer/integrators/volume_path_tracer_test.cc)
bdlc_test(scene_loader_test SOURCES renderer/scene/scene_loader_test.cc)
bdlc_test(shading_normal_test SOURCES renderer/scene/shading_normal_test.cc)
bdlc_test(medium_loading_test SOURCES renderer/scene/medium_loading_test.cc)
bdlc_test(loading_semantics_test SOURCES renderer/scene/loading_semantics_test.cc LIBS ZLIB::ZLIB)
bdlc_test(corpus_replay_test SOURCES fuzz/corpus_replay_test.cc fuzz/scene_parser_fuzzer.cc
          fuzz/bitmap_decoder_fuzzer.cc fuzz/vol_decoder_fuzzer.cc)
bdlc_test(image_test SOURCES renderer/image/image_test.cc LIBS PkgConfig::STB)
bdlc_test(mip_map_test SOURCES renderer/textures/mip_map_test.cc)
bdlc_test(mask_test SOURCES renderer/geometry/mask_test.cc LIBS PkgConfig::STB)
bdlc_test(bitmap_texture_test SOURCES renderer/textures/bitmap_texture_test.cc LIBS PkgConfig::STB)
bdlc_test(adaptation_test SOURCES renderer/image/adaptation_test.cc)
bdlc_test(robustness_test SOURCES renderer/geometry/robustness_test.cc)
bdlc_test(cli_test SOURCES coordinator/cli_test.cc support/bdlc_process.cc
          LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_test bdlc)
bdlc_test(bench_test SOURCES coordinator/bench_test.cc support/bdlc_process.cc
          LIBS nlohmann_json::nlohmann_json)
add_dependencies(bench_test bdlc)
bdlc_test(report_screenshot_test SOURCES coordinator/report_screenshot_test.cc support/bdlc_process.cc
          LIBS nlohmann_json::nlohmann_json PkgConfig::STB LABELS slow)
target_compile_definitions(report_screenshot_test PRIVATE BDLC_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(report_screenshot_test bdlc)
bdlc_test(bench_tradeoff_test SOURCES coordinator/bench_tradeoff_test.cc LIBS bdlc::coordinator)
bdlc_test(sweep_progress_test SOURCES coordinator/sweep_progress_test.cc LIBS bdlc::coordinator)
bdlc_test(tile_scheduler_test SOURCES coordinator/tile_scheduler_test.cc LIBS bdlc::coordinator)
bdlc_test(journal_test SOURCES coordinator/journal_test.cc LIBS bdlc::coordinator)
bdlc_test(workers_test SOURCES coordinator/workers_test.cc support/bdlc_process.cc
          LIBS nlohmann_json::nlohmann_json)
add_dependencies(workers_test bdlc bdlc-worker)
bdlc_test(worker_faults_test SOURCES coordinator/worker_faults_test.cc support/bdlc_process.cc
          LIBS nlohmann_json::nlohmann_json LABELS slow)
add_dependencies(worker_faults_test bdlc bdlc-worker)
bdlc_test(resume_test SOURCES coordinator/resume_test.cc support/bdlc_process.cc
          LIBS bdlc::coordinator nlohmann_json::nlohmann_json LABELS slow)
add_dependencies(resume_test bdlc bdlc-worker)
bdlc_test(wire_faults_test SOURCES coordinator/wire_faults_test.cc support/bdlc_process.cc
          LIBS bdlc::proto nlohmann_json::nlohmann_json)
add_dependencies(wire_faults_test bdlc bdlc-worker)
bdlc_test(frame_broadcast_test SOURCES coordinator/frame_broadcast_test.cc support/bdlc_process.cc
          LIBS nlohmann_json::nlohmann_json)
add_dependencies(frame_broadcast_test bdlc bdlc-worker)
bdlc_test(tls_test SOURCES coordinator/tls_test.cc support/bdlc_process.cc)
add_dependencies(tls_test bdlc bdlc-worker)
bdlc_test(slurm_test SOURCES deploy/slurm_test.cc support/bdlc_process.cc
          LIBS bdlc::coordinator nlohmann_json::nlohmann_json LABELS slow)
add_dependencies(slurm_test bdlc bdlc-worker)
bdlc_test(k8s_manifests_test SOURCES deploy/k8s_manifests_test.cc support/bdlc_process.cc
          LIBS yaml-cpp bdlc::proto)
bdlc_test(hard_lighting_test SOURCES coordinator/hard_lighting_test.cc support/bdlc_process.cc
          LIBS nlohmann_json::nlohmann_json LABELS slow)
add_dependencies(hard_lighting_test bdlc)
bdlc_test(wire_test SOURCES proto/wire_test.cc LIBS bdlc::proto)
bdlc_test(frame_transfer_test SOURCES proto/frame_transfer_test.cc LIBS bdlc::proto)

if(BDLC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(render_bench benchmarks/render_bench.cc)
  target_link_libraries(render_bench PRIVATE bdlc_test_support benchmark::benchmark TBB::tbb)
  target_compile_definitions(render_bench PRIVATE BDLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(lease_rate_bench benchmarks/lease_rate_bench.cc support/bdlc_process.cc)
  target_link_libraries(lease_rate_bench PRIVATE bdlc_test_support bdlc::proto benchmark::benchmark
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(lease_rate_bench PRIVATE BDLC_BINARY="$<TARGET_FILE:bdlc>")
  add_dependencies(lease_rate_bench bdlc)
endif()
bdlc_test(reference_image_test SOURCES renderer/integrators/reference_image_test.cc LABELS slow)
bdlc_test(light_test SOURCES renderer/lights/light_test.cc)
bdlc_test(daylight_test SOURCES renderer/lights/daylight_test.cc)
bdlc_test(camera_test SOURCES renderer/camera/camera_test.cc)
bdlc_test(vpl_test SOURCES renderer/vpl/vpl_test.cc)
bdlc_test(bidir_weights_test SOURCES renderer/vpl/bidir_weights_test.cc)
bdlc_test(vpl_frame_test SOURCES renderer/frame/vpl_frame_test.cc)
bdlc_test(light_data_blob_test SOURCES renderer/frame/light_data_blob_test.cc)
bdlc_test(scene_bundle_test SOURCES renderer/frame/scene_bundle_test.cc)
bdlc_test(frame_data_test SOURCES renderer/frame/frame_data_test.cc)
bdlc_test(light_tree_test SOURCES renderer/lightcuts/light_tree_test.cc)
bdlc_test(cone_bound_test SOURCES renderer/materials/cone_bound_test.cc)
bdlc_test(cone_test SOURCES renderer/materials/cone_test.cc)
bdlc_test(lobe_bound_test SOURCES renderer/materials/lobe_bound_test.cc)
bdlc_test(cube_map_bound_test SOURCES renderer/lightcuts/cube_map_bound_test.cc)
bdlc_test(gather_tree_test SOURCES renderer/lightcuts/gather_tree_test.cc)
bdlc_test(packed_unit_test SOURCES renderer/core/packed_unit_test.cc)
bdlc_test(lightcut_test SOURCES renderer/lightcuts/lightcut_test.cc LIBS PkgConfig::STB)
bdlc_test(vpl_lightcuts_test SOURCES renderer/integrators/vpl_lightcuts_test.cc)
bdlc_test(bdlc_test SOURCES renderer/integrators/bdlc_test.cc)
bdlc_test(bdlc_media_test SOURCES renderer/integrators/bdlc_media_test.cc)
bdlc_test(bdpt_test SOURCES renderer/integrators/bdpt_test.cc)
