# The operator console in the browser: one self-contained page (console_page.html, embedded at
# build time), a live state model fed from DDS, snapshots over a WebSocket, and commands into
# the station's command path. handpick-monitor dashboard (operator_station/monitor/dashboard)
# serves the same page read-only.
handpick_embed_text(console_page_source ${CMAKE_CURRENT_SOURCE_DIR}/console_page.html
                    kConsolePageHtml)
handpick_library(handpick_console
  SOURCES
    camera_view.cc
    console_access.cc
    console_command.cc
    console_feed.cc
    console_options.cc
    console_page.cc
    console_service.cc
    console_state.cc
    hand_reading.cc
    joint_history.cc
    session_tally.cc
    video_message.cc
    video_relay.cc
    ${console_page_source}
  DEPS handpick_web handpick_wire handpick_harvest_figures handpick_harvest_log handpick_dds handpick_stats handpick_config handpick_app handpick_thread_priority
       handpick_logging nlohmann_json::nlohmann_json Eigen3::Eigen CLI11::CLI11)
