# handpick_web: HTTP/1.1 + WebSocket server (Boost.Beast) on one I/O thread. Every target that
# includes Asio or Beast links this library: it carries their separately compiled sources and
# the definitions that select them (mixing the two modes would break the one-definition rule).
find_package(Boost 1.81 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)
# The access rules alone (no sockets, no Boost): the sanitizer job tests them without compiling
# Beast.
handpick_library(handpick_web_access SOURCES access_policy.cc)
handpick_library(handpick_web NO_UNITY
  SOURCES
    beast_sources.cc
    client_handle.cc
    http_session.cc
    server_context.cc
    web_server.cc
    websocket_session.cc
    tls_identity.cc
    access_setup.cc
  DEPS handpick_web_access Boost::headers Threads::Threads OpenSSL::SSL OpenSSL::Crypto
       handpick_logging handpick_thread_priority)
target_compile_definitions(handpick_web PUBLIC BOOST_ASIO_SEPARATE_COMPILATION
                                                BOOST_BEAST_SEPARATE_COMPILATION)
