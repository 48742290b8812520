handpick_library(handpick_stats SOURCES sample_stats.cc)
