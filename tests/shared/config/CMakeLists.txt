handpick_test(config_loader_test LABEL unit SANITIZE SOURCES config_loader_test.cc DEPS handpick_config)
