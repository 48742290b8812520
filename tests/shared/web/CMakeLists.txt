# Tests of shared/web over real loopback sockets (Beast clients in the test process).

handpick_test(web_server_test LABEL unit TIMEOUT 120
  SOURCES web_server_test.cc
  DEPS handpick_web_test_client)

handpick_test(web_access_test LABEL unit SANITIZE
  SOURCES access_policy_test.cc
  DEPS handpick_web_access)
