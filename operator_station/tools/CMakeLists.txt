# Where the shared real Leap recordings are when nothing else is said: a definition of this one
# file, since a clone's absolute path makes whatever it reaches miss the compile cache.
set_source_files_properties(hand_evaluation_report.cc PROPERTIES COMPILE_DEFINITIONS
  HANDPICK_DEFAULT_LEAP_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/leap")

# Offline hand tools: handpick-hand (the configured pipeline over recordings, JSON lines) and
# handpick-hand-eval (filter, gesture and robustness evaluation as markdown tables). The
# evaluation library is shared with tests/operator_station/tools, which asserts the shipped defaults.
handpick_library(handpick_hand_eval
  SOURCES
    captured_stream.cc
    hand_replay.cc
    evaluation_windows.cc
    lwlr_centered.cc
    seed_centred_real_time.cc
    filter_metrics.cc
    filter_evaluation.cc
    gesture_evaluation.cc
    tap_injection.cc
    target_steps.cc
    corrupted_copy.cc
    markdown_table.cc
    hand_evaluation_report.cc
  DEPS handpick_hand handpick_hand_sources handpick_config nlohmann_json::nlohmann_json fmt::fmt
    ZLIB::ZLIB)

handpick_program(handpick-hand SOURCES hand_main.cc
  DEPS handpick_hand_eval handpick_app CLI11::CLI11 nlohmann_json::nlohmann_json)
handpick_program(handpick-hand-eval SOURCES hand_eval_main.cc
  DEPS handpick_hand_eval handpick_app CLI11::CLI11)
