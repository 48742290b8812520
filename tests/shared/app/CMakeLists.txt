# shared/app: the data-file search and state folder, environment files, sd_notify to systemd,
# and the control path's real-time class.
handpick_test(app_unit_test LABEL unit
  SOURCES data_paths_test.cc env_file_test.cc systemd_notify_test.cc thread_priority_test.cc
  DEPS handpick_app handpick_thread_priority)
