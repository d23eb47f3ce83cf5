# The wire contract, compiled to C++ messages and gRPC stubs.
set(proto_src ${CMAKE_CURRENT_SOURCE_DIR}/bdlc.proto)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${gen_dir}/proto)
set(gen_srcs
    ${gen_dir}/proto/bdlc.pb.cc ${gen_dir}/proto/bdlc.pb.h
    ${gen_dir}/proto/bdlc.grpc.pb.cc ${gen_dir}/proto/bdlc.grpc.pb.h)
add_custom_command(
  OUTPUT ${gen_srcs}
  COMMAND protobuf::protoc
          --proto_path=${CMAKE_SOURCE_DIR}
          --cpp_out=${gen_dir}
          --grpc_out=${gen_dir}
          --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
          ${proto_src}
  DEPENDS ${proto_src}
  COMMENT "protoc bdlc.proto")
add_library(bdlc_proto ${gen_srcs} token_file.cc bearer_token.cc frame_transfer.cc tls.cc)
add_library(bdlc::proto ALIAS bdlc_proto)
target_include_directories(bdlc_proto PUBLIC ${gen_dir} ${PROJECT_SOURCE_DIR})
target_link_libraries(bdlc_proto PUBLIC protobuf::libprotobuf gRPC::grpc++ bdlc::renderer
                                  PRIVATE PkgConfig::ZSTD)
