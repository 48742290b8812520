#include "shared/wire/camera_signal.h"

#include "shared/dds/text_field.h"
#include "shared/dds/wire_version.h"

namespace handpick::wire {

std::optional<handpick_CameraSignal> MakeCameraSignal(std::string_view robot_id,
                                                      const CameraSignalFields& fields) {
  auto sample = dds::MakeSample<handpick_CameraSignal>(robot_id);
  if (!dds::SetText(sample.robot_id, robot_id) || !dds::SetText(sample.text, fields.text))
    return std::nullopt;
  sample.viewer_id = fields.viewer_id;
  sample.seq = fields.seq;
  sample.from_camera = fields.from_camera;
  sample.kind = fields.kind;
  sample.mline_index = fields.mline_index;
  sample.time_us = fields.time_us;
  return sample;
}

}  // namespace handpick::wire
