# The `bdlc` front-door executable.
add_library(bdlc_coordinator
  progress_bar.cc
  render_command.cc
  compare_command.cc
)
add_library(bdlc::coordinator ALIAS bdlc_coordinator)
target_link_libraries(bdlc_coordinator
  PUBLIC bdlc::renderer
  PRIVATE nlohmann_json::nlohmann_json)

add_executable(bdlc main.cc)
target_link_libraries(bdlc PRIVATE bdlc::coordinator CLI11::CLI11 spdlog::spdlog)
