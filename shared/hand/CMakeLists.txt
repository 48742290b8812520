# Pure hand processing: palm filters, workspace mapping, gestures and the per-frame pipeline
# (no clocks, files or threads; time comes from frame stamps). The offline evaluation code (filter
# metrics, the centred LWLR reference) is in operator_station/tools.
handpick_library(handpick_hand
  SOURCES
    position_filter.cc
    deadband_filter.cc
    speed_gate_filter.cc
    weighted_line_fit.cc
    lwlr_filter.cc
    one_euro_filter.cc
    filter_chain.cc
    filter_chain_config.cc
    workspace_mapping.cc
    gesture_detector.cc
    hand_pipeline.cc
  DEPS handpick_config Eigen3::Eigen)
