# One generated library for every schema. Within a node messages are passed as
# shared pointers; between nodes they travel as Protobuf bytes.
set(COG_PROTOS payloads.proto ports.proto control.proto checkpoint.proto rack.proto)
set(_srcs)
set(_hdrs)
foreach(p ${COG_PROTOS})
  get_filename_component(base ${p} NAME_WE)
  set(out_cc ${PROJECT_BINARY_DIR}/messages/${base}.pb.cc)
  set(out_h ${PROJECT_BINARY_DIR}/messages/${base}.pb.h)
  add_custom_command(OUTPUT ${out_cc} ${out_h}
    COMMAND protobuf::protoc --proto_path=${PROJECT_SOURCE_DIR} --cpp_out=${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/${p}
    DEPENDS ${p} protobuf::protoc
    COMMENT "protoc ${p}")
  list(APPEND _srcs ${out_cc})
  list(APPEND _hdrs ${out_h})
endforeach()
add_library(cog_messages STATIC ${_srcs} ${_hdrs})
target_include_directories(cog_messages PUBLIC ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(cog_messages PUBLIC protobuf::libprotobuf)
target_compile_options(cog_messages PRIVATE -w)
