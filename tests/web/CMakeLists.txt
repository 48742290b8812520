# Tests of shared/web over real loopback sockets (Beast clients in the test process).
handpick_test(web_server_test LABEL unit TIMEOUT 120
  SOURCES web_server_test.cc web_test_client.cc
  DEPS handpick_web)
