handpick_test(config_loader_test LABEL unit SOURCES config_loader_test.cc DEPS handpick_config)
