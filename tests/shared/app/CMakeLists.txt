# shared/app: the data-file search and state folder, environment files, and sd_notify to systemd.
handpick_test(app_unit_test LABEL unit SOURCES data_paths_test.cc env_file_test.cc systemd_notify_test.cc DEPS handpick_app)
