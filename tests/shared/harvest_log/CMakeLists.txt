# Tests of shared/harvest_log: the SQLite log (schema, refusals, retention), the rows built from
# the robot's samples, and the writer thread (kill -9 at any moment keeps every commit).
handpick_test(harvest_log_test LABEL unit SANITIZE
  SOURCES harvest_log_db_test.cc harvest_log_builder_test.cc harvest_log_writer_test.cc
  DEPS handpick_harvest_log handpick_dds handpick_config)
