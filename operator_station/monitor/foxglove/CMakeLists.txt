# handpick_foxglove: the Foxglove live view (`handpick-monitor foxglove`): foxglove.websocket.v1
# over shared/web, fed by shared/telemetry's DDS tap. Pure protocol pieces are unit-tested.
handpick_library(handpick_foxglove NO_UNITY
  SOURCES
    base64.cc
    channel_registry.cc
    client_subscriptions.cc
    foxglove_bridge.cc
    foxglove_cli.cc
    foxglove_command.cc
    foxglove_protocol.cc
    robot_description.cc
  DEPS handpick_web handpick_telemetry handpick_kinematics handpick_config handpick_dds
       handpick_logging nlohmann_json::nlohmann_json fmt::fmt CLI11::CLI11)
