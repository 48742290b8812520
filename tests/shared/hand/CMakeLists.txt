# Unit tests and benchmark of the hand pipeline (shared/hand).
handpick_test(hand_filters_test LABEL unit SANITIZE SOURCES hand_filters_test.cc DEPS handpick_hand)
handpick_test(workspace_mapping_test LABEL unit SANITIZE SOURCES workspace_mapping_test.cc DEPS handpick_hand)
handpick_test(gesture_detector_test LABEL unit SANITIZE SOURCES gesture_detector_test.cc DEPS handpick_hand)
handpick_test(hand_pipeline_test LABEL unit SANITIZE SOURCES hand_pipeline_test.cc DEPS handpick_hand)
handpick_test(hand_speed_gate_filter_test LABEL unit SANITIZE SOURCES speed_gate_filter_test.cc DEPS handpick_hand)
# Its own binary: it replaces the global operator new to count allocations.
handpick_test(hand_pipeline_alloc_test LABEL unit SOURCES hand_pipeline_alloc_test.cc
  DEPS handpick_hand handpick_test_allocation_counter)
handpick_benchmark(hand_pipeline_bench
  SOURCES hand_pipeline_bench.cc
  DEPS handpick_hand benchmark::benchmark
  SMOKE_ARGS --benchmark_min_time=0.01)
handpick_test(hand_mapping_reachability_test LABEL unit SOURCES mapping_reachability_test.cc
  DEPS handpick_hand handpick_kinematics)
