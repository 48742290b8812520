# The offline evaluation code (operator_station/tools): filter metrics, the centred LWLR reference
# and the filters measured with them.
handpick_test(filter_metrics_test LABEL unit SOURCES filter_metrics_test.cc DEPS handpick_hand_eval)
handpick_test(hand_eval_filters_test LABEL unit SANITIZE SOURCES hand_filters_eval_test.cc
  DEPS handpick_hand_eval)
# The hand pipeline's evaluation targets with the shipped defaults (scripted double taps, double
# taps injected into the real recordings found, no false double taps on real recordings, filter
# lag/jitter, target steps) and the handpick-hand program run as a binary.
handpick_test(hand_eval_targets_test LABEL unit SOURCES hand_eval_targets_test.cc
  DEPS handpick_hand_eval handpick_config)
handpick_test(handpick_hand_tool_test LABEL unit SOURCES handpick_hand_tool_test.cc
  DEPS nlohmann_json::nlohmann_json)
add_dependencies(handpick_hand_tool_test handpick-hand)
handpick_test(hand_eval_seed_centred_test LABEL unit SOURCES seed_centred_real_time_test.cc
  DEPS handpick_hand_eval)
# The tap injector of the real-hand tap evaluation (handpick-hand-eval --section taps).
handpick_test(hand_eval_tap_injection_test LABEL unit SOURCES tap_injection_test.cc
  DEPS handpick_hand_eval)
