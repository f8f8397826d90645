# ssl_proto: the league's protocol messages (ssl-vision, tracker, game controller, grSim,
# ssl-simulation-protocol), compiled by protoc at build time. Code includes them as
# "proto/<name>.pb.h" (lib/protocol only). Static and position-independent: it links into lib/protocol (and so libssltool.so), and a
# tool that needs only the messages (a fuzzer, say) can link ssl_proto alone.
set(SSL_PROTO_FILES
  ssl_vision_detection.proto
  ssl_vision_geometry.proto
  ssl_vision_wrapper.proto
  ssl_vision_geometry_legacy.proto
  ssl_vision_wrapper_legacy.proto
  ssl_gc_common.proto
  ssl_gc_geometry.proto
  ssl_gc_game_event.proto
  ssl_gc_referee_message.proto
  ssl_vision_detection_tracked.proto
  ssl_vision_wrapper_tracked.proto
  grSim_Commands.proto
  grSim_Replacement.proto
  grSim_Packet.proto
  grSim_Robotstatus.proto
  ssl_simulation_error.proto
  ssl_simulation_robot_control.proto
  ssl_simulation_robot_feedback.proto
  ssl_simulation_config.proto
  ssl_simulation_control.proto
  ssl_simulation_synchronous.proto)

add_library(ssl_proto STATIC ${SSL_PROTO_FILES})
add_library(ssl::proto ALIAS ssl_proto)
set_target_properties(ssl_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The .proto files import each other by bare name, as the league's do, so protoc's root is this
# directory and the generated files go to generated/proto/: "proto/x.pb.h" resolves through
# generated/, and the generated code's own '#include "y.pb.h"' through generated/proto/.
# google/protobuf/any.proto comes from libprotobuf-dev.
set(SSL_PROTO_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${SSL_PROTO_GEN_DIR}/proto)
protobuf_generate(TARGET ssl_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} ${Protobuf_INCLUDE_DIRS}
  PROTOC_OUT_DIR ${SSL_PROTO_GEN_DIR}/proto)

# SYSTEM: the generated headers are not ours, so our warning flags (-Wshadow, -Wconversion ...)
# must not fire on them where our code includes them. Nor does ssl_warnings apply to this target.
target_include_directories(ssl_proto SYSTEM PUBLIC ${SSL_PROTO_GEN_DIR} ${SSL_PROTO_GEN_DIR}/proto)
target_link_libraries(ssl_proto PUBLIC protobuf::libprotobuf)
target_compile_features(ssl_proto PUBLIC cxx_std_20)
