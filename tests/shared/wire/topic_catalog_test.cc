#include "shared/wire/topic_catalog.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <string_view>
#include <type_traits>

#include "shared/dds/topic_traits.h"
#include "shared/wire/topic_dispatch.h"

namespace handpick::wire {
namespace {

TEST(TopicCatalog, ShortNamesAreTheDdsNamesWithoutTheProjectPrefix) {
  EXPECT_EQ(ShortTopicName(TopicId::kTargetPose), "target_pose");
  EXPECT_EQ(ShortTopicName(TopicId::kGestureEvent), "gesture_event");
  EXPECT_EQ(ShortTopicName(TopicId::kOperatorCommand), "operator_command");
  EXPECT_EQ(ShortTopicName(TopicId::kHandFrame), "hand_frame");
  EXPECT_EQ(ShortTopicName(TopicId::kJointState), "joint_state");
  EXPECT_EQ(ShortTopicName(TopicId::kRobotStatus), "robot_status");
  EXPECT_EQ(ShortTopicName(TopicId::kHarvestEvent), "harvest_event");
  EXPECT_EQ(ShortTopicName(TopicId::kFault), "fault");
  EXPECT_EQ(ShortTopicName(TopicId::kCameraStatus), "camera_status");
  EXPECT_EQ(ShortTopicName(TopicId::kCameraFrame), "camera_frame");
  EXPECT_EQ(ShortTopicName(TopicId::kCameraSignal), "camera_signal");
  for (TopicId topic : kAllTopics) {
    EXPECT_EQ(std::string(DdsTopicName(topic)), "handpick_" + std::string(ShortTopicName(topic)));
  }
}

TEST(TopicCatalog, EachTopicDispatchesToTheTypeWithItsDdsName) {
  for (TopicId topic : kAllTopics) {
    const std::string_view traits_name =
        VisitTopicType(topic, []<class T>(std::type_identity<T>) -> std::string_view {
          return dds::TopicTraits<T>::kName;
        });
    EXPECT_EQ(traits_name, DdsTopicName(topic));
  }
}

TEST(TopicCatalog, ParsesShortAndDdsNames) {
  std::set<TopicId> parsed;
  for (TopicId topic : kAllTopics) {
    EXPECT_EQ(ParseTopicName(ShortTopicName(topic)), topic);
    EXPECT_EQ(ParseTopicName(DdsTopicName(topic)), topic);
    parsed.insert(topic);
  }
  EXPECT_EQ(parsed.size(), 11u);
}

TEST(TopicCatalog, RejectsOtherNames) {
  EXPECT_FALSE(ParseTopicName(""));
  EXPECT_FALSE(ParseTopicName("jointstate"));
  EXPECT_FALSE(ParseTopicName("Joint_State"));
  EXPECT_FALSE(ParseTopicName("handpick_"));
  EXPECT_FALSE(ParseTopicName("handpick/joint_state"));
}

TEST(TopicCatalog, NameListHasEveryShortName) {
  const std::string list = TopicNameList();
  for (TopicId topic : kAllTopics) {
    EXPECT_NE(list.find(ShortTopicName(topic)), std::string::npos) << list;
  }
  EXPECT_EQ(list.rfind("target_pose, ", 0), 0u) << list;
}

}  // namespace
}  // namespace handpick::wire
