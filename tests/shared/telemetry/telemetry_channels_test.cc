// Channel catalog names and schemas, and self-contained FileDescriptorSets.
#include "shared/telemetry/telemetry_channels.h"

#include <google/protobuf/descriptor.pb.h>
#include <google/protobuf/dynamic_message.h>
#include <gtest/gtest.h>

#include <set>

#include "shared/telemetry/descriptor_set.h"

namespace handpick::telemetry {
namespace {

TEST(TelemetryChannels, EveryTopicHasAChannelSchemaAndReaderFactory) {
  ASSERT_EQ(AllChannelSpecs().size(), wire::kAllTopics.size() + 3);
  std::set<std::string_view> suffixes;
  for (wire::TopicId topic : wire::kAllTopics) {
    const ChannelSpec& spec = SpecOf(topic);
    EXPECT_EQ(spec.topic, topic);
    EXPECT_EQ(spec.suffix, wire::ShortTopicName(topic));
    EXPECT_EQ(spec.schema_name, spec.descriptor->full_name());
    EXPECT_EQ(spec.schema_name.substr(0, 19), "handpick.telemetry.");
    EXPECT_NE(spec.make_reader, nullptr);
    suffixes.insert(spec.suffix);
  }
  EXPECT_EQ(suffixes.size(), wire::kAllTopics.size());
  EXPECT_EQ(SpecOf(wire::TopicId::kJointState).schema_name, "handpick.telemetry.JointState");
  EXPECT_EQ(TransformsSpec().schema_name, "foxglove.FrameTransforms");
  EXPECT_EQ(LogSpec().schema_name, "foxglove.Log");
  EXPECT_EQ(VideoSpec().schema_name, "foxglove.CompressedVideo");
  EXPECT_EQ(ChannelName("arm1", VideoSpec()), "/arm1/video");
}

TEST(TelemetryChannels, ChannelNamesParseBack) {
  EXPECT_EQ(ChannelName("arm1", SpecOf(wire::TopicId::kJointState)), "/arm1/joint_state");
  EXPECT_EQ(ChannelName("orchard-3-left", TransformsSpec()), "/orchard-3-left/tf");
  const auto parsed = ParseChannelName("/orchard-3-left/hand_frame");
  ASSERT_TRUE(parsed.has_value());
  EXPECT_EQ(parsed->robot_id, "orchard-3-left");
  EXPECT_EQ(parsed->spec, &SpecOf(wire::TopicId::kHandFrame));
  EXPECT_FALSE(ParseChannelName("/arm1/unknown").has_value());
  EXPECT_FALSE(ParseChannelName("//joint_state").has_value());
  EXPECT_FALSE(ParseChannelName("arm1/joint_state").has_value());
}

// A reader with only the bytes (as Foxglove or protobufjs) can build every schema.
TEST(DescriptorSet, IsSelfContainedAndOrderedDependenciesFirst) {
  for (const ChannelSpec& spec : AllChannelSpecs()) {
    google::protobuf::FileDescriptorSet set;
    ASSERT_TRUE(set.ParseFromString(FileDescriptorSetBytes(spec.descriptor)));
    google::protobuf::DescriptorPool pool;
    for (const auto& file : set.file()) {
      ASSERT_NE(pool.BuildFile(file), nullptr) << file.name() << " for " << spec.schema_name;
    }
    const google::protobuf::Descriptor* found =
        pool.FindMessageTypeByName(std::string(spec.schema_name));
    ASSERT_NE(found, nullptr) << spec.schema_name;
    EXPECT_EQ(found->field_count(), spec.descriptor->field_count());
  }
  google::protobuf::FileDescriptorSet transforms;
  ASSERT_TRUE(transforms.ParseFromString(FileDescriptorSetBytes(TransformsSpec().descriptor)));
  std::set<std::string> names;
  for (const auto& file : transforms.file()) EXPECT_TRUE(names.insert(file.name()).second);
  EXPECT_TRUE(names.count("google/protobuf/timestamp.proto"));
  EXPECT_TRUE(names.count("foxglove/FrameTransform.proto"));
}

}  // namespace
}  // namespace handpick::telemetry
