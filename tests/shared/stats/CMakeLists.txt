handpick_test(sample_stats_test LABEL unit SOURCES sample_stats_test.cc DEPS handpick_stats)
