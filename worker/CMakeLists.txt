# The `bdlc-worker` executable: joins a coordinator, renders leased tiles.
add_executable(bdlc-worker main.cc frame_source.cc peer_server.cc)
target_link_libraries(bdlc-worker PRIVATE bdlc::renderer bdlc::proto CLI11::CLI11 spdlog::spdlog TBB::tbb)
