# handpick_web: HTTP/1.1 + WebSocket server (Boost.Beast, header-only) on one I/O thread.
find_package(Boost 1.81 REQUIRED)
find_package(Threads REQUIRED)
handpick_library(handpick_web
  SOURCES
    client_handle.cc
    http_session.cc
    server_context.cc
    web_server.cc
    websocket_session.cc
  DEPS Boost::headers Threads::Threads handpick_logging)
