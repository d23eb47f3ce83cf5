# The `bdlc` front-door executable and the coordinator's side of the wire.
add_library(bdlc_coordinator
  progress_bar.cc
  render_command.cc
  compare_command.cc
  bench_config.cc
  bench_command.cc
  bench_tradeoff.cc
  bench_report.cc
  reference_cache.cc
  sweep_progress.cc
  svg_plot.cc
  tile_scheduler.cc
  frame_service.cc
  local_workers.cc
  frame_assembly.cc
  journal.cc
  serve_frame.cc
  interrupt_signals.cc
  private_dir.cc
  preview.cc
)
add_library(bdlc::coordinator ALIAS bdlc_coordinator)
target_link_libraries(bdlc_coordinator
  PUBLIC bdlc::renderer bdlc::proto
  PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB yaml-cpp OpenSSL::Crypto)
target_compile_definitions(bdlc_coordinator PRIVATE
  BDLC_VERSION="${PROJECT_VERSION}" BDLC_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

add_executable(bdlc main.cc)
target_link_libraries(bdlc PRIVATE bdlc::coordinator CLI11::CLI11 spdlog::spdlog)
